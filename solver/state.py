"""Simulation state: constants, particle arrays and device control words.

All arrays live on one Warp device and have a *capacity* ``C`` >= the number of particles
``n``; ``n`` is a device value (``ictl[NP]``) that may change between steps (exclusions,
inlets/outlets).  Entries ``[n, C)`` are inactive.  Arrays are kept in cell order (re-sorted
at every cell division, ``solver/division.py``); files store them sorted by idp.

``Particles`` (shape (C,), or (C,3)):
    pos  wp.vec3d   m       position (float64)
    vel  wp.vec3    m/s     velocity
    rho  float32    kg/m^3  density
    idp  uint32     -       permanent id
    mk   uint16     -       mk of the particle's block
    type uint8      -       0 fixed, 1 moving, 2 floating, 3 fluid, 4 inout buffer
    excl uint8      -       exclusion reason set during an update (0: none; 1 position,
                            2 density, 3 movement, 4 removed at an outlet), cleared at division
    zone int32      -       inout zone of a buffer particle (-1: none); only with inout
``Derivatives`` (shape (C,); press, ace and arho, with the packed neighbour records
``Simulation.posc``/``Simulation.velrho``, are views of one 52 B/particle buffer (posc 16 |
velrho 16 | ace 12 | arho 4 | press 4) that the cell division reuses for its radix-sort
keys/values and gather scratch, so they are valid from an interaction to the next division):
    posc  wp.vec4   m       (position relative to its cell corner (float32), +-(cell x + 1):
                            + fluid types 2, 3, 4, - bound), written with velrho and press
                            before each interaction by ``interaction.pack_kernel``
    velrho wp.vec4  m/s, kg/m^3  (velocity, density) copy read for neighbours
    press float32 Pa        Tait pressure, computed before each interaction
    ace   wp.vec3 m/s^2     acceleration without gravity
    arho  float32 kg/m^3/s  density rate
    shift wp.vec3 1/m       phi * grad C (shifting only; else length 1)
``Integrator`` buffers: Symplectic pos0/vel0/rho0 (state at t^n), Verlet vel_m1/rho_m1
(state at t^(n-1)), SPS tau/tau_new (wp.spatial_vector xx,xy,xz,yy,yz,zz, m^2/s^2 per
density... see physics/viscosity_laminar_sps.py).

Bytes per particle on the device (Symplectic, no shifting, 32-bit sort keys): particles 48
(pos 24, vel 12, rho 4, idp 4, mk 2, type 1, excl 1) + posc/velrho/ace/arho/press 52 (one
buffer, also the division's sort keys/values and scratch) + Symplectic t^n copies 40 (pos0
24, vel0 12, rho0 4) + exclusion log ~1.7 = ~142, plus 8 B per cell (cell_start/cell_end;
half cells of side h: ~3.5 B/particle for the dam break); Verlet 24 less; shifting +12,
SPS +48; stable (64-bit) keys fit in the same buffer.

Control words (device arrays, read by kernels, copied to the host only between batches):
``ictl`` int32 (see I_* indices), ``tctl`` float64 (T_* indices), ``fmax`` float32 (F_*; a
view of the int32 ``fmax_bits`` that the kernels use, see FMAX_SLOTS).
"""

from __future__ import annotations

from dataclasses import dataclass

import warp as wp

# ictl indices
I_NP, I_HALT, I_STEP, I_VERLET, I_DTMIN_ADJ, I_NLOG, I_FAIL, I_FAIL_IDX = range(8)
I_FAIL_WHAT, I_EXCL_POS, I_EXCL_RHO, I_EXCL_MOV, I_EXCL_OUT, I_NEXT_IDP, I_LOG_OVER = range(8, 15)
I_HALT_REASON, I_FAIL_IDP, I_CAP = 15, 16, 17
ICTL_SIZE = 32
# tctl indices
T_T, T_DT, T_DTP, T_NEXT_OUT, T_TMAX, T_DT_SUM, T_DT_MINS, T_DT_MAXS = range(8)
T_DTV, T_FAIL_T, T_FAIL_VAL, T_FAIL_X, T_FAIL_Y, T_FAIL_Z, T_NSTEPS_DT = range(8, 15)
TCTL_SIZE = 32
# fmax indices
F_ACE, F_VEL, F_VISC = range(3)
# each maximum is spread over FMAX_SLOTS int32 slots (quantity k, slot s at s * 4 + k; particle
# i uses slot i % FMAX_SLOTS) holding the bits of non-negative float32 values (their integer
# order is the float order): hardware integer atomic max on 64 addresses instead of a
# compare-and-swap loop on one; after the interaction ``fold_fmax`` puts the max over the
# slots (exact) in entry k, so a float32 view of entries 0..3 (``Simulation.fmax``, read by
# ``dt_variable``) holds the maxima
FMAX_SLOTS = 64
FMAX_SIZE = 4 * FMAX_SLOTS
# failure codes (ictl[I_FAIL_WHAT])
FAIL_NAMES = {1: "position is not finite", 2: "velocity is not finite",
              3: "density is not finite",
              5: "a boundary or floating particle left the domain", 6: "particle capacity exceeded",
              7: "acceleration is not finite", 8: "time step is not finite"}
FAIL_CAPACITY = 6
# halt reasons (bits of ictl[I_HALT_REASON]); HALT_CAPACITY: the inlet/outlet zones may create
# more particles in the next step than the capacity holds (the host grows the arrays)
HALT_OUTPUT, HALT_TMAX, HALT_FAIL, HALT_LOG, HALT_CAPACITY = 1, 2, 4, 8, 16


@wp.struct
class Consts:
    h: float
    h4sq: float          # (2h)^2 [m^2]
    dp: float
    rho0: float
    B: float
    gamma: float
    inv_gamma: float
    cs0: float
    mf: float
    mb: float
    eta2: float
    dim: int
    visco: float
    visco_bf: float
    ddt_khc: float       # 2 delta h c0
    ddtgz: float         # rho0 |gz| / B
    shift_coef: float
    shift_tfs: float
    gravity: wp.vec3
    cfl: float
    dtmin: wp.float64
    dtfixed: wp.float64
    rhopmin: float
    rhopmax: float
    rhop_check: int
    mov_limit: float     # 0.9 cell size [m]
    dom_lo: wp.vec3d
    dom_hi: wp.vec3d
    per_axes: wp.vec3i
    per_x: wp.vec3d
    per_y: wp.vec3d
    per_z: wp.vec3d
    wdeltap: float       # cubic tensile correction: W(h/1.5)
    sps_smag: float
    sps_blin: float
    dt_all: int


@dataclass
class Config:
    """Static switches the kernels are specialised on (one compiled variant each)."""

    kernel: int
    dim: int
    visco: int          # 1 artificial, 2 laminar+SPS, 3 laminar
    ddt: int
    shift: int
    periodic: bool
    stable: bool
    floating: bool = False   # floating bodies (type 2 particles interact as fluid)
    mdbc: bool = False       # Boundary=2: DDT 1 keeps the boundary pairs
    mdbc_slip: int = 1       # SlipMode 2/3 (mDBC2): boundary mode, motion and tangent velocity
    mdbc_nopen: bool = False  # NoPenetration with mDBC2: the fluid's velocity correction

    def key(self):
        return (self.kernel, self.dim, self.visco, self.ddt, self.shift, self.periodic,
                self.stable, self.floating, self.mdbc, self.mdbc_slip, self.mdbc_nopen)


@dataclass
class Particles:
    pos: wp.array
    vel: wp.array
    rho: wp.array
    idp: wp.array
    mk: wp.array
    type: wp.array
    excl: wp.array
    zone: wp.array | None = None


@dataclass
class Derivatives:
    press: wp.array
    ace: wp.array
    arho: wp.array
    shift: wp.array


@dataclass
class Integrator:
    pos0: wp.array | None = None
    vel0: wp.array | None = None
    rho0: wp.array | None = None
    vel_m1: wp.array | None = None
    rho_m1: wp.array | None = None
    tau: wp.array | None = None
    tau_new: wp.array | None = None


def alloc_particles(capacity: int, device, with_zone: bool) -> Particles:
    z = lambda dt: wp.zeros(capacity, dtype=dt, device=device)
    zone = None
    if with_zone:
        zone = wp.full(capacity, -1, dtype=wp.int32, device=device)
    return Particles(pos=z(wp.vec3d), vel=z(wp.vec3), rho=z(wp.float32), idp=z(wp.uint32),
                     mk=z(wp.uint16), type=z(wp.uint8), excl=z(wp.uint8), zone=zone)


def bytes_of(arrays) -> int:
    total = 0
    for a in arrays:
        if a is not None:
            total += a.capacity if hasattr(a, "capacity") else a.size * wp.types.type_size_in_bytes(a.dtype)
    return total
