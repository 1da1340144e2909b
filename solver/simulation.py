"""One run of a case on one device (:class:`Simulation`): the constants, the particle and
solver arrays, the kernels of a step (interaction, integration, motion, cell division, the
floating bodies and the inout hook in the order of PHYSICS.md section 6), its launch as a CUDA
graph, and the host reads the run loop (:mod:`sphsolver.run`) and the part writer use.

The attributes the inout hook uses are listed in :mod:`sphsolver.run` ("INOUT HOOK").
"""

from __future__ import annotations

import contextlib
import math
import os

import numpy as np
import warp as wp

from .case_support import check_supported, shifting_from_block
from .division import Divider
from .domain import simulation_domain
from .errors import InputError, RunFailure
from .integrators import (dt_variable, finish_step, make_symplectic_cor, make_verlet,
                          symplectic_pre, verlet_count)
from .interaction import copy_tau, fold_fmax, make_interaction, pack_kernel
from .io import TYPE_FLOATING, TYPE_FLUID
from .neighbours import grid_box
from .physics.boundary_mdbc import (case_normals_by_idp, check_mdbc, launch_correction,
                                    launch_floating_normals, launch_keep_corrected,
                                    launch_motion_copy,
                                    make_mdbc2_state,
                                    launch_rotation, make_correction)
from .physics.motion import Motion, parse_motion
from .physics.wave_tank import wave_tank
from .physics.periodic import periodic_axes, periodic_setup
from .physics.viscosity_laminar_sps import sps_constants
from .state import (FAIL_CAPACITY, FAIL_NAMES, I_FAIL, I_FAIL_IDP, I_FAIL_WHAT, I_HALT,
                    I_NEXT_IDP, I_NP, I_STEP, ICTL_SIZE, T_DT, T_DT_MAXS, T_DT_MINS, T_DTP,
                    T_FAIL_VAL, T_FAIL_X, T_NEXT_OUT, T_T, T_TMAX, TCTL_SIZE, Config, Consts,
                    Derivatives, FMAX_SIZE, FMAX_SLOTS, Integrator, alloc_particles)

# per-particle state beyond the particle schema that a restart or a re-allocation carries
RESTART_ARRAYS = ("vel_m1", "rho_m1", "tau", "normal", "mdbc_motvel", "mdbc_motace")


def _fast_math(device) -> bool:
    """Fast math in the interaction kernel: on CUDA by default (DualSPHysics is built with
    fast math), off on the CPU; FLUMESPH_FAST_MATH=0/1 forces it off/on."""
    fm = os.environ.get("FLUMESPH_FAST_MATH", "").strip()
    return (fm == "1") if fm else wp.get_device(device).is_cuda


def _check_particles_finite(particles: dict, case_file: str):
    """A particle at a NaN or infinite position has no cell: bad input (exit 2) naming the
    first one.  (A non-finite velocity or density stops the run at its first step, with the
    particle named, as one that arises during the run does.)"""
    pos = np.asarray(particles["pos"], np.float64)
    bad = np.flatnonzero(~np.isfinite(pos).all(axis=1))
    if bad.size:
        i = int(bad[0])
        raise InputError(f"{bad.size} particles have a non-finite position, the first is "
                         f"idp={int(particles['idp'][i])} at {pos[i].tolist()}",
                         file=case_file, valid="finite positions: rewrite the case with gencase")


class Simulation:
    """One run on one device: arrays, kernels, the step, and host access for output."""

    def __init__(self, case, device, prm: dict, stable: bool = False, log=None):
        self.case = case
        self.device = device
        self.prm = prm
        self.stable = stable
        self.log = log or (lambda s: None)
        self.notes = []
        check_supported(case, prm, self.notes)
        _check_particles_finite(case.particles, os.path.join(case.folder, f"{case.name}.h5"))
        shifting_from_block(prm, case.blocks.get("shifting"))
        self._read_constants(case.constants)
        self._set_domain_and_grid()
        self.symplectic = int(prm["StepAlgorithm"]) == 2
        self.verlet_steps = int(prm["VerletSteps"])
        self._check_times_and_constants()
        self.per_axes, self.per_vec, self.images_np = periodic_setup(
            prm, case.blocks, self.dim, self.pointmin, self.pointmax)
        self._set_floating()
        self.cfg = Config(kernel=int(prm["Kernel"]), dim=self.dim,
                          visco=int(prm["ViscoTreatment"]), ddt=int(prm["DensityDT"]),
                          shift=int(prm["Shifting"]), periodic=bool(self.per_axes.any()),
                          stable=stable, floating=self.floating is not None)
        self.has_inout = "inout" in case.blocks
        self.inout = None
        # the MPI domain decomposition (sphsolver.decomposition.attach) when run on ranks
        self.decomp = None
        self.motion_table = parse_motion(case.blocks.get("motion"), case.mk_blocks, self.tmax,
                                         case.folder)
        self.acc_input = None       # <accinputs> (physics/acceleration_input.py)
        if "accinputs" in case.blocks:
            from .physics import acceleration_input as accmod
            tables = accmod.parse_accinputs(case.blocks["accinputs"], case.mk_blocks,
                                            case.folder)
            if tables is not None:
                self.acc_input = accmod.AccelerationInput(tables, device)
        self._set_mdbc()
        # wave paddles, damping zones, gauges (physics/wave_tank.py): None without them
        self.waves = wave_tank(self, prm)
        self._build_consts()
        self.fast_math = _fast_math(device)
        self._place_initial_particles()
        self.graph = None
        self.phase_timer = None
        self.restart_attrs = None
        self.restart_path = None
        self._set_graph_modes()

    # ---------------------------------------------------------------- set-up
    def _read_constants(self, k):
        """The case's constants (GenCase's <constants>): SI units, h/dp in m, rho0 in kg/m^3."""
        self.dim = int(k["dim"])
        self.dp = float(k["dp"])
        self.h = float(k["h"])
        self.rho0 = float(k["rho0"])
        self.gamma = float(k["gamma"])
        self.B = float(k["B"])
        self.cs0 = math.sqrt(self.gamma * self.B / self.rho0)   # ConfigConstants1
        self.mass_fluid = float(k["mass_fluid"])
        self.mass_bound = float(k["mass_bound"])
        self.gravity = np.asarray(k["gravity"], np.float64).reshape(3)
        self.cfl = float(k.get("cflnumber", 0.2))

    def _set_domain_and_grid(self):
        """The simulation domain [m] and the neighbour grid's cell side and search reach."""
        case = self.case
        axes, _inc = periodic_axes(self.prm, case.blocks, self.dim)
        self.pointmin, self.pointmax = simulation_domain(
            case.particles["pos"], self.h, self.dp, axes, case.blocks.get("simulationdomain"))
        self.cell_size = 2.0 * self.h
        # neighbour grid: half cells of side h searched +-2 (DualSPHysics -cellmode:h; fewer
        # non-neighbour candidates than 2h cells searched +-1) unless FLUMESPH_CELLMODE=full.
        # cell_size (2h) still sets the exclusion threshold 0.9 cell_size (PHYSICS.md 6, 10)
        self.cell_mode = os.environ.get("FLUMESPH_CELLMODE", "half").strip().lower() or "half"
        if self.cell_mode not in ("half", "full"):
            raise InputError(f"FLUMESPH_CELLMODE={self.cell_mode!r}", valid="half or full")
        self.grid_cell = self.h if self.cell_mode == "half" else 2.0 * self.h
        self.grid_reach = 2 if self.cell_mode == "half" else 1

    def _check_times_and_constants(self):
        """TimeMax/TimeOut [s] and the case constants that must be positive (exit 2 if not)."""
        k = self.case.constants
        self.tmax = float(self.prm["TimeMax"])
        self.tout = float(self.prm["TimeOut"])
        if not self.tout > 0:
            raise InputError(f"TimeOut {self.tout} must be > 0", valid="TimeOut > 0 s")
        if not self.tmax >= 0:
            raise InputError(f"TimeMax {self.tmax} must be >= 0", valid="TimeMax >= 0 s")
        for key in ("h", "dp", "rho0", "B", "gamma", "mass_fluid", "mass_bound"):
            if not float(k[key]) > 0:
                raise InputError(f"case constant {key} = {k[key]} must be > 0",
                                 valid="rewrite the case with gencase")

    def _set_mdbc(self):
        """mDBC (physics/boundary_mdbc.py): the normals checked, the correction kernel."""
        self.mdbc = int(self.prm["Boundary"]) == 2
        self.mdbc_floating = False
        if not self.mdbc:
            return
        case = self.case
        normal = check_mdbc(self.prm, case)
        nb = int(np.sum(np.asarray(case.particles["type"]) < 2))
        nn = int(np.sum(np.any(normal != 0, axis=1)))
        slip = int(self.prm["SlipMode"])
        self.mdbc_floating = bool(np.any(np.any(normal != 0, axis=1)
                                         & (np.asarray(case.particles["type"]) == 2)))
        self.notes.append(f"mDBC (SlipMode {slip}): {nn} of {nb} fixed/moving boundary "
                          "particles have a normal (the others keep DBC)")
        self.cfg.mdbc = True
        self.cfg.mdbc_slip = slip
        self.cfg.mdbc_nopen = slip >= 2 and int(self.prm.get("NoPenetration", 0)) != 0
        if self.cfg.mdbc_nopen:
            self.notes.append("mDBC NoPenetration: the velocity of fluid particles moving "
                              "into the first wall layer is corrected")
        self.mdbc_kernel = make_correction(self.cfg.kernel, self.dim, self.cfg.periodic, slip)

    def _set_floating(self):
        """The floating bodies (physics/floating.py), imported only when the case has them."""
        case, prm, device = self.case, self.prm, self.device
        self.floating = None
        if "floatings" in case.blocks or np.any(np.asarray(case.particles["type"]) == TYPE_FLOATING):
            from .physics import floating as ftmod
            bodies = ftmod.parse_floatings(case, prm, self.dim)
            if bodies:
                self.floating = ftmod.Floating(bodies, device, float(prm.get("FtPause", 0.0)),
                                               int(np.max(case.particles["mk"])))
        self._ft_mass = (self.floating.s.mass_mk if self.floating is not None
                         else wp.zeros(1, dtype=float, device=device))

    def _place_initial_particles(self):
        """The case's particles counted, the arrays allocated and the particles uploaded."""
        parts = self.case.particles
        self.n0 = int(parts["pos"].shape[0])
        self.nbound = int(np.sum(np.asarray(parts["type"]) < 2))
        self.nfluid0 = self.n0 - self.nbound
        self._allocate(max(self.n0, 1))
        self._upload(parts)

    def _set_graph_modes(self):
        """CUDA graphs: the whole step, inlet/outlet zones included, unless a wave
        generator needs the host every step (FLUMESPH_NO_GRAPH=1: without)."""
        cuda = wp.get_device(self.device).is_cuda
        no_graph = os.environ.get("FLUMESPH_NO_GRAPH", "") != ""
        host_step = self.waves is not None and self.waves.needs_host_step
        self.use_graph = cuda and not host_step and not no_graph

    def _build_consts(self):
        prm = self.prm
        c = Consts()
        h = self.h
        c.h, c.h4sq, c.dp = h, 4.0 * h * h, self.dp
        c.rho0, c.B, c.gamma, c.inv_gamma = self.rho0, self.B, self.gamma, 1.0 / self.gamma
        c.cs0, c.mf, c.mb = self.cs0, self.mass_fluid, self.mass_bound
        c.eta2 = 0.01 * h * h
        c.dim = self.dim
        c.visco = float(prm["Visco"])
        c.visco_bf = float(prm["ViscoBoundFactor"])
        c.ddt_khc = 2.0 * float(prm["DensityDTvalue"]) * h * self.cs0
        c.ddtgz = self.rho0 * abs(self.gravity[2]) / self.B
        c.shift_coef = float(prm["ShiftCoef"])
        c.shift_tfs = float(prm["ShiftTFS"])
        c.gravity = wp.vec3(*self.gravity.astype(np.float32))
        c.cfl = self.cfl
        dtmin = float(prm["DtMin"]) or float(prm["CoefDtMin"]) * h / self.cs0
        self.dtmin = dtmin
        self.dtini = float(prm["DtIni"]) or h / self.cs0
        c.dtmin = dtmin
        c.dtfixed = float(prm["DtFixed"])
        c.rhopmin, c.rhopmax = float(prm["RhopOutMin"]), float(prm["RhopOutMax"])
        c.rhop_check = 1 if c.rhopmin < c.rhopmax else 0
        c.mov_limit = 0.9 * self.cell_size
        c.dom_lo = wp.vec3d(*self.pointmin)
        c.dom_hi = wp.vec3d(*self.pointmax)
        c.per_axes = wp.vec3i(*[int(a) for a in self.per_axes])
        c.per_x = wp.vec3d(*self.per_vec[0])
        c.per_y = wp.vec3d(*self.per_vec[1])
        c.per_z = wp.vec3d(*self.per_vec[2])
        from .kernels import kernel_w_np
        c.wdeltap = float(kernel_w_np(h / 1.5, h, 1, self.dim))
        smag, blin = sps_constants(self.dp, self.dim)
        c.sps_smag, c.sps_blin = smag, blin
        c.dt_all = int(prm["DtAllParticles"])
        self.consts = c

    def _allocate(self, capacity: int):
        dev = self.device
        self.capacity = capacity
        self.p = alloc_particles(capacity, dev, self.has_inout)
        z = lambda dt, n=capacity: wp.zeros(n, dtype=dt, device=dev)
        shift = z(wp.vec3) if self.cfg.shift > 0 else z(wp.vec3, 1)
        # posc (16 B) and velrho (16 B), the packed neighbour records, ace (12 B), arho (4 B)
        # and press (4 B) share one 52 B/particle buffer that the cell division also uses for
        # its sort keys/values and its gather scratch: all five are dead at a division
        # (rewritten by the pack kernel and the next interaction), so the sort and the
        # reordering cost no extra memory
        self._dbase = z(float, 13 * capacity)
        view = lambda off, dt: wp.array(ptr=self._dbase.ptr + off, dtype=dt, shape=(capacity,),
                                        device=dev, copy=False)
        self.posc = view(0, wp.vec4)
        self.velrho = view(16 * capacity, wp.vec4)
        self.d = Derivatives(press=view(48 * capacity, float), ace=view(32 * capacity, wp.vec3),
                             arho=view(44 * capacity, float), shift=shift)
        self.integ = Integrator()
        if self.symplectic:
            self.integ.pos0, self.integ.vel0, self.integ.rho0 = z(wp.vec3d), z(wp.vec3), z(float)
        else:
            self.integ.vel_m1, self.integ.rho_m1 = z(wp.vec3), z(float)
        self.normal = z(wp.vec3) if self.mdbc else None
        self.mdbc2 = make_mdbc2_state(capacity, dev, self.mdbc and self.cfg.mdbc_slip >= 2,
                                      self.cfg.mdbc_nopen)
        if self.cfg.visco == 2:
            self.integ.tau, self.integ.tau_new = z(wp.spatial_vector), z(wp.spatial_vector)
        else:
            self.integ.tau = self.integ.tau_new = z(wp.spatial_vector, 1)
        self.ictl = wp.zeros(ICTL_SIZE, dtype=wp.int32, device=dev)
        self.tctl = wp.zeros(TCTL_SIZE, dtype=wp.float64, device=dev)
        # the kernels use the int32 bits (state.FMAX_SLOTS); fmax is its float32 view
        self.fmax_bits = wp.zeros(FMAX_SIZE, dtype=wp.int32, device=dev)
        self.fmax = wp.array(ptr=self.fmax_bits.ptr, dtype=wp.float32, shape=(4,),
                             device=dev, copy=False)
        self.images = wp.array(self.images_np, dtype=wp.vec3d, device=dev)
        origin, inv, dims, ncells = grid_box(self.grid_cell, self.pointmin, self.pointmax)
        log_cap = int(min(max(1024, capacity // 32), 1 << 18))
        self.divider = Divider(capacity, origin, inv, dims, ncells, dev, self.stable, log_cap,
                               scratch=self._dbase, reach=self.grid_reach)
        self.grid = self.divider.grid
        if getattr(self, "motion", None) is None:      # its state survives a grow()
            self.motion = Motion(self.motion_table, dev) if self.motion_table.nobj else None
        self._interact = make_interaction(self.cfg, self.fast_math)
        self._sym_cor = make_symplectic_cor(self.cfg.shift > 0, self.cfg.mdbc_nopen)
        self._verlet = make_verlet(self.cfg.shift > 0, self.cfg.mdbc_nopen)

    def _upload(self, parts: dict, restart: dict | None = None):
        n = int(parts["pos"].shape[0])
        cap = self.capacity

        def put(arr, data, dtype, shape_tail=()):
            full = np.zeros((cap,) + shape_tail, dtype=dtype)
            full[:n] = np.asarray(data, dtype=dtype).reshape((n,) + shape_tail)
            arr.assign(full)

        put(self.p.pos, parts["pos"], np.float64, (3,))
        put(self.p.vel, parts["vel"], np.float32, (3,))
        put(self.p.rho, parts["rho"], np.float32)
        put(self.p.idp, parts["idp"], np.uint32)
        put(self.p.mk, parts["mk"], np.uint16)
        put(self.p.type, parts["type"], np.uint8)
        self.p.excl.zero_()
        rs = restart or {}
        if not self.symplectic:
            put(self.integ.vel_m1, rs.get("vel_m1", parts["vel"]), np.float32, (3,))
            put(self.integ.rho_m1, rs.get("rho_m1", parts["rho"]), np.float32)
        if self.cfg.visco == 2:
            put(self.integ.tau, rs.get("tau", np.zeros((n, 6))), np.float32, (6,))
        if self.mdbc:
            normal = rs.get("normal", parts.get("normal"))
            if normal is None:      # particles from the inout hook: the case's normals by idp
                normal = case_normals_by_idp(self.case, parts["idp"])
            put(self.normal, normal, np.float32, (3,))
        if self.cfg.mdbc_slip >= 2:
            # mDBC2's motion velocity and acceleration of moving and floating particles: from
            # the part restarted from; at the start the velocity is theirs, the acceleration 0
            v = np.asarray(parts["vel"], np.float32).reshape(n, 3).copy()
            v[np.asarray(parts["type"])[:n] == 0] = 0.0
            v[np.asarray(parts["type"])[:n] >= 3] = 0.0
            put(self.mdbc2.motvel, rs.get("mdbc_motvel", v), np.float32, (3,))
            put(self.mdbc2.motace, rs.get("mdbc_motace", np.zeros((n, 3))), np.float32, (3,))
        ictl = np.zeros(ICTL_SIZE, np.int32)
        tctl = np.zeros(TCTL_SIZE, np.float64)
        ictl[I_NP] = n
        ictl[I_NEXT_IDP] = int(np.max(parts["idp"])) + 1 if n else 0
        tctl[T_DT] = self.dtini
        tctl[T_DTP] = self.dtini
        tctl[T_NEXT_OUT] = self.tout
        tctl[T_TMAX] = self.tmax
        tctl[T_DT_MINS] = math.inf
        tctl[T_DT_MAXS] = 0.0
        self.ictl.assign(ictl)
        self.tctl.assign(tctl)

    def initialise(self):
        """Initial checks, motion velocity at t, inout set-up and the first division."""
        types = self.case.particles["type"]
        rho = np.asarray(self.case.particles["rho"])
        fl = np.asarray(types) == TYPE_FLUID
        c = self.consts
        if c.rhop_check and fl.any() and (rho[fl].min() < c.rhopmin or rho[fl].max() > c.rhopmax):
            raise InputError(f"initial fluid density {rho[fl].min():.6g}..{rho[fl].max():.6g} "
                             f"is outside RhopOutMin..RhopOutMax = {c.rhopmin}..{c.rhopmax}",
                             valid="fix the case or the RhopOut limits")
        if self.motion is not None or self.waves is not None:
            saved = self.tctl.numpy().copy()    # numpy() of a CPU array is a view
            tmp = saved.copy()
            tmp[T_DT] = 0.0
            self.tctl.assign(tmp)
            self._motion()
            self.tctl.assign(saved)
        if self.has_inout:
            from .physics import inout_hook
            self.inout = inout_hook.setup(self)
        self.divide()
        if self.inout is not None:
            self.inout.initial_values(self, self.grid)
        self.check_failure()

    def grow(self, capacity: int):
        """Re-allocate every array with a larger capacity keeping the particles and the cell
        lists (host call, between steps; a captured graph is dropped)."""
        if capacity <= self.capacity:
            return
        snap = self.snapshot(sort=False)
        ictl, tctl = self.ictl.numpy(), self.tctl.numpy()
        n = int(ictl[I_NP])
        zone = self.p.zone[:n].numpy() if self.p.zone is not None else None
        excl = self.p.excl[:n].numpy().copy()
        old = self.divider
        self._allocate(capacity)
        # the next step's first interaction (and the inout gauges) use the cell lists of the
        # last division; the grid does not depend on the capacity
        for name in ("cell_start", "cell_end", "bound_end"):
            wp.copy(getattr(self.divider, name), getattr(old, name))
        restart = {k: snap[k] for k in RESTART_ARRAYS if k in snap}
        self._upload(snap, restart)
        self.ictl.assign(ictl)
        self.tctl.assign(tctl)
        full = np.zeros(capacity, np.uint8)
        full[:n] = excl
        self.p.excl.assign(full)
        if zone is not None:
            full = np.full(capacity, -1, np.int32)
            full[: zone.size] = zone
            self.p.zone.assign(full)
        self.graph = None

    def replace_particles(self, parts: dict):
        """Replace the particles (host arrays pos, vel, rho, idp, mk, type; optional vel_m1,
        rho_m1, tau) keeping time and counters; grows the capacity when needed."""
        n = int(np.asarray(parts["pos"]).shape[0])
        ictl, tctl = self.control()
        if n > self.capacity:
            self._allocate(n)
        self._upload(parts, {k: parts[k] for k in RESTART_ARRAYS if k in parts})
        ictl[I_NP] = n
        ictl[I_NEXT_IDP] = max(int(ictl[I_NEXT_IDP]), int(np.max(parts["idp"])) + 1 if n else 0)
        self.set_control(ictl, tctl)
        self.graph = None

    # ---------------------------------------------------------------- the step
    def division_arrays(self, mid: bool = False) -> list:
        """The state arrays a cell division reorders with the particles (``mid``: the
        Symplectic mid-step division, which carries the t^n copies)."""
        extra = []
        if mid:
            extra += [self.integ.pos0, self.integ.vel0, self.integ.rho0]
        elif not self.symplectic:
            extra += [self.integ.vel_m1, self.integ.rho_m1]
        if self.cfg.visco == 2:
            extra.append(self.integ.tau)
        if self.mdbc:
            extra.append(self.normal)
        if self.cfg.mdbc_slip >= 2:
            extra += [self.mdbc2.motvel, self.mdbc2.motace]
        return extra

    def divide(self):
        if self.decomp is not None:     # migration and halo first (may grow the arrays)
            self.decomp.exchange(self, mid=False)
        self.grid = self.divider.divide(self.consts, self.ictl, self.tctl, self.p,
                                        self.division_arrays(False))
        return self.grid

    def _divide_mid(self):
        if self.decomp is not None:
            self.decomp.exchange(self, mid=True)
        self.grid = self.divider.divide(self.consts, self.ictl, self.tctl, self.p,
                                        self.division_arrays(True))

    def _interaction(self, mdbc_correct: bool = True):
        """Pack, (mDBC correction of the boundary densities unless ``mdbc_correct`` is
        False: the Symplectic corrector), interaction, dt maxima."""
        dev = self.device
        cap = self.capacity
        if self.mdbc and mdbc_correct:
            launch_correction(self)
        wp.launch(pack_kernel, dim=cap, inputs=[self.consts, self.grid, self.ictl, self.p.pos,
                                                self.p.vel, self.p.rho, self.p.type, self.posc,
                                                self.velrho, self.d.press],
                  device=dev)
        self.fmax_bits.zero_()
        wp.launch(self._interact, dim=cap,
                  inputs=[self.consts, self.grid, self.images, int(self.images.shape[0]),
                          self.ictl, self.p.pos, self.posc, self.velrho, self.p.vel, self.p.rho,
                          self.d.press,
                          self.p.type, self.integ.tau, self.d.ace, self.d.arho, self.d.shift,
                          self.integ.tau_new, self.fmax_bits, self.p.mk, self._ft_mass,
                          self.mdbc2.bmode, self.mdbc2.tangvel,
                          # any vec3 array where the kernel has no normals to read
                          self.normal if self.mdbc else self.mdbc2.tangvel,
                          self.mdbc2.motvel, self.mdbc2.nopen, self.divider.bound_end],
                  device=dev)
        if self.acc_input is not None:
            self.acc_input.launch(self)
        wp.launch(fold_fmax, dim=FMAX_SLOTS, inputs=[self.ictl, self.fmax_bits], device=dev)
        if self.cfg.visco == 2:
            # T is used by the next evaluation: copy (a Python-side swap would be frozen
            # into a captured graph)
            wp.launch(copy_tau, dim=cap, inputs=[self.ictl, self.integ.tau_new, self.integ.tau],
                      device=dev)
        if self.decomp is not None:     # drop the halo copies, reduce the dt maxima
            self.decomp.after_interaction(self)

    def _motion(self):
        if self.motion is not None:
            self.motion.launch(self.capacity, self.tctl, self.ictl, self.p.pos, self.p.vel,
                               self.p.type, self.p.mk)
            if self.mdbc:
                launch_rotation(self)
            if self.cfg.mdbc_slip >= 2:
                launch_motion_copy(self)
        if self.waves is not None:
            self.waves.after_motion(self)

    def _timed(self, name):
        """Phase timer hook (bench/solver_bench.py --kernels): a context manager per phase
        when ``self.phase_timer`` is set (never during a graph capture), else a no-op."""
        if self.phase_timer is None:
            return contextlib.nullcontext()
        return self.phase_timer(name)

    def _advance(self):
        """The device part of a step before the inout hook: interaction(s), update(s) (and
        the mid-step division of Symplectic), motion."""
        dev, cap, c = self.device, self.capacity, self.consts
        P, D, I = self.p, self.d, self.integ
        tm = self._timed
        if self.symplectic:
            with tm("interaction"):
                self._interaction()
            with tm("integration"):
                wp.launch(dt_variable, dim=1, inputs=[c, self.ictl, self.tctl, self.fmax, T_DTP], device=dev)
                wp.launch(symplectic_pre, dim=cap,
                          inputs=[c, self.ictl, self.tctl, P.pos, P.vel, P.rho, P.type, P.idp, P.excl,
                                  D.ace, D.arho, I.pos0, I.vel0, I.rho0], device=dev)
                if self.cfg.mdbc_slip >= 2:
                    launch_keep_corrected(self, I.vel0, I.rho0)
                if self.floating is not None:
                    self.floating.launch(self, predictor=True)
                    if self.mdbc_floating:
                        launch_floating_normals(self, predictor=True)
            with tm("division"):
                self._divide_mid()
            with tm("interaction"):
                # DualSPHysics's MdbcCorrector: on for SlipMode 2/3 only
                self._interaction(mdbc_correct=self.cfg.mdbc_slip >= 2)
            with tm("integration"):
                wp.launch(dt_variable, dim=1, inputs=[c, self.ictl, self.tctl, self.fmax, 8], device=dev)
                wp.launch(self._sym_cor, dim=cap,
                          inputs=[c, self.ictl, self.tctl, P.pos, P.vel, P.rho, P.type, P.idp, P.excl,
                                  D.ace, D.arho, D.shift, I.pos0, I.vel0, I.rho0, self.mdbc2.nopen],
                          device=dev)
                if self.cfg.mdbc_slip >= 2:
                    launch_keep_corrected(self, I.vel0, I.rho0)
                if self.floating is not None:
                    self.floating.launch(self, predictor=False)
                    if self.mdbc_floating:
                        launch_floating_normals(self, predictor=False)
        else:
            with tm("interaction"):
                wp.launch(verlet_count, dim=1, inputs=[self.ictl], device=dev)
                self._interaction()
            with tm("integration"):
                wp.launch(dt_variable, dim=1, inputs=[c, self.ictl, self.tctl, self.fmax, T_DT], device=dev)
                wp.launch(self._verlet, dim=cap,
                          inputs=[c, self.ictl, self.tctl, self.verlet_steps, P.pos, P.vel, P.rho,
                                  P.type, P.idp, P.excl, D.ace, D.arho, D.shift, I.vel_m1, I.rho_m1,
                                  self.mdbc2.nopen],
                          device=dev)
                if self.cfg.mdbc_slip >= 2:
                    launch_keep_corrected(self, I.vel_m1, I.rho_m1)
                if self.floating is not None:
                    self.floating.launch(self, predictor=False)
                    if self.mdbc_floating:
                        launch_floating_normals(self, predictor=False)
        if self.waves is not None:
            self.waves.after_update(self)
        with tm("motion"):
            self._motion()

    def _finish(self):
        with self._timed("integration"):
            wp.launch(finish_step, dim=1,
                      inputs=[self.ictl, self.tctl, int(self.symplectic), self.verlet_steps,
                              self.divider.log.cap], device=self.device)

    def _divide_timed(self):
        with self._timed("division"):
            self.divide()

    def step(self):
        """Launch one full step: device work only (with an inout block too, whose hook
        launches its kernels between the solver's), so that it can be captured in a CUDA
        graph."""
        inout, tm = self.inout, self._timed
        self._advance()
        if inout is not None:
            with tm("inout.step"):
                inout.step(self)
        self._divide_timed()
        if inout is not None:
            with tm("inout.update_buffer"):
                inout.update_buffer(self, self.grid)
        self._finish()
        if inout is not None:
            inout.end_step(self)
        if self.waves is not None:
            self.waves.after_step(self)

    def run_steps(self, count: int):
        """``count`` steps (a batch: the device halts it early at an output time, ...),
        replaying the captured step on CUDA; an inout hook first makes room for the
        particles its zones may create (host work between batches, may grow the arrays)."""
        if self.inout is not None:
            self.inout.reserve(self, count)
        if self.use_graph:
            if self.graph is None:
                # warm-up with the halt flag set: every kernel returns at once but the
                # modules get loaded and the radix sort allocates its temporary storage
                # outside the capture (copies: on the CPU device numpy() is a view)
                ictl = self.ictl.numpy().copy()
                held = ictl.copy()
                held[I_HALT] = 1
                self.ictl.assign(held)
                self.step()
                wp.synchronize_device(self.device)
                self.ictl.assign(ictl)
                try:
                    with wp.ScopedCapture(device=self.device, force_module_load=True) as cap:
                        self.step()
                except Exception as exc:     # run without the graph rather than fail
                    self.use_graph = False
                    self.log(f"Note: the CUDA graph capture of the step failed ({exc}); "
                             "running without a graph")
                    for _ in range(count):
                        self.step()
                    return
                self.graph = cap.graph
            for _ in range(count):
                wp.capture_launch(self.graph)
        else:
            for _ in range(count):
                self.step()

    # ---------------------------------------------------------------- host side
    def n(self) -> int:
        return int(self.ictl.numpy()[I_NP])

    def control(self):
        return self.ictl.numpy(), self.tctl.numpy()

    def set_control(self, ictl, tctl):
        self.ictl.assign(ictl)
        self.tctl.assign(tctl)

    def drain_log(self, nlog: int) -> dict:
        lg = self.divider.log
        k = min(nlog, lg.cap)
        out = {"idp": lg.idp[:k].numpy().copy(), "pos": lg.pos[:k].numpy().copy(),
               "vel": lg.vel[:k].numpy().copy(), "rho": lg.rho[:k].numpy().copy(),
               "reason": lg.reason[:k].numpy().copy(), "time": lg.time[:k].numpy().copy()}
        return out

    def snapshot(self, sort=True) -> dict:
        """Active particles as numpy (sorted by idp), with the restart arrays."""
        n = self.n()
        arr = {"pos": self.p.pos[:n].numpy(), "vel": self.p.vel[:n].numpy(),
               "rho": self.p.rho[:n].numpy(), "idp": self.p.idp[:n].numpy(),
               "mk": self.p.mk[:n].numpy(), "type": self.p.type[:n].numpy()}
        if not self.symplectic:
            arr["vel_m1"] = self.integ.vel_m1[:n].numpy()
            arr["rho_m1"] = self.integ.rho_m1[:n].numpy()
        if self.cfg.visco == 2:
            arr["tau"] = self.integ.tau[:n].numpy().reshape(n, 6)
        if self.mdbc:
            arr["normal"] = self.normal[:n].numpy()
        if self.cfg.mdbc_slip >= 2:
            arr["mdbc_motvel"] = self.mdbc2.motvel[:n].numpy()
            arr["mdbc_motace"] = self.mdbc2.motace[:n].numpy()
        if sort:
            order = np.argsort(arr["idp"], kind="stable")
            arr = {k: v[order] for k, v in arr.items()}
        return arr

    def check_failure(self):
        msg = self.failure_message()
        if self.decomp is not None:     # the same answer on every rank
            msg = self.decomp.agree_failure(msg)
        if msg:
            raise RunFailure(msg)

    def failure_message(self):
        """The failure recorded on the device, or None."""
        ictl, tctl = self.control()
        if not ictl[I_FAIL]:
            return None
        what = FAIL_NAMES.get(int(ictl[I_FAIL_WHAT]), "failure")
        if int(ictl[I_FAIL_WHAT]) == FAIL_CAPACITY:
            return (f"t={tctl[T_T]:.9g} s, step {int(ictl[I_STEP])}: the inlet/outlet zones "
                    f"needed {int(tctl[T_FAIL_VAL])} particles, more than the capacity "
                    f"{self.capacity} ({what}; nothing was created in that step)")
        idp = int(ictl[I_FAIL_IDP])
        pos = tctl[T_FAIL_X:T_FAIL_X + 3]
        return (f"t={tctl[T_T]:.9g} s, step {int(ictl[I_STEP])}: particle idp={idp} "
                f"at ({pos[0]:.6g}, {pos[1]:.6g}, {pos[2]:.6g}) m: {what} "
                f"(value {tctl[T_FAIL_VAL]:.6g})")

    def memory_bytes(self) -> int:
        seen = set()
        total = 0
        objs = [self.p.__dict__, self.integ.__dict__]
        arrays = [a for d in objs for a in d.values() if isinstance(a, wp.array)]
        arrays += [self.d.shift, self._dbase]       # ace/arho/press are views of _dbase
        dv = self.divider
        if not dv.work_in_scratch:      # else views of _dbase
            arrays += [dv.keys, dv.values]
        arrays += [dv.cell_start, dv.cell_end, dv.bound_end, dv.scratch, dv.log.idp,
                   dv.log.pos, dv.log.vel, dv.log.rho, dv.log.reason, dv.log.time]
        for a in arrays:
            if id(a) in seen:
                continue
            seen.add(id(a))
            total += a.size * wp.types.type_size_in_bytes(a.dtype)
        return total

