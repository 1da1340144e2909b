"""The time loop of ``sphsolver``: set-up from a case, steps, parts, logs, restart, signals.

Order of one main-loop iteration (PHYSICS.md section 6, DualSPHysics ``JSphCpuSingle::Run``):
step (Verlet or Symplectic, with the mid-step cell division of Symplectic; the floating
bodies, ``physics/floating.py``, are updated after each particle update) -> motion of
moving boundaries -> [inout.step] -> cell division (periodic wrap, exclusions, sort) ->
[inout.update_buffer] -> t += dt -> a part when t >= the next output time.

GPU shape: every kernel of a step reads dt, t and the particle count from device arrays
(``ictl``/``tctl``, see :mod:`sphsolver.state`), so a step launches a fixed sequence of
kernels with no host synchronisation; on CUDA the step is captured once in a CUDA graph
(``wp.ScopedCapture``) and replayed.  The host only synchronises between *batches* of steps:
``finish_step`` sets a device halt flag when t reaches the next output time (or TimeMax, a
failure, a nearly full exclusion log); every kernel of later steps in the batch then returns
at once, so parts are written at exactly the first step with t >= output time, as
DualSPHysics does.  Parts are written by a background thread.

INOUT HOOK (open boundaries, ``solver/physics/inout.py``, PHYSICS.md section 8)
--------------------------------------------------------------------------------
Used only when the case has an ``inout`` block; then the step is not graph-captured and the
module is imported lazily (``from .physics import inout``).  The module provides::

    inout.setup(sim) -> obj            # once, after the initial particles are on the device
                                       # and before the first division; may call
                                       # sim.grow(capacity) and create buffer particles
    obj.step(sim, t_next, dt)          # every step, after the particle update and motion,
                                       # BEFORE the cell division: may create particles
                                       # (append at [n, n+k): bump sim.ictl[I_NP] and take ids
                                       # from sim.ictl[I_NEXT_IDP]), remove them (set
                                       # sim.p.excl[i] = 4: logged as "outlet" and compacted
                                       # by the division) and convert them (type 3 <-> 4,
                                       # mk, sim.p.zone)
    obj.update_buffer(sim, grid, t_next)   # AFTER the division: set buffer velocity/density
                                       # (analytic profiles, extrapolation from ghost nodes
                                       # with ``grid`` (CellGrid over sim.p.pos, arrays in cell
                                       # order, indices k of cell ranges are particle indices)).
                                       # With Verlet also write sim.integ.vel_m1/rho_m1.
    obj.summary() -> dict              # optional: counters for Run.out/Run.json/part attrs

``t_next`` = t^n + dt [s] and ``dt`` [s] are host floats.  ``sim.grow(capacity)`` re-allocates
with a larger capacity keeping particles, flags and zones; ``sim.replace_particles(dict)``
replaces the whole particle set (host arrays) keeping time and counters.  ``sim`` (:class:`Simulation`)
exposes: ``sim.p`` (Particles: pos vec3d, vel vec3, rho f32, idp u32, mk u16, type u8,
excl u8, zone int32 (-1 none) -- capacity ``sim.capacity``, active entries [0, n) in cell
order), ``sim.n()`` (host read of the count), ``sim.ictl``/``sim.tctl`` (device control
words, indices in :mod:`sphsolver.state`), ``sim.consts`` (Consts struct), ``sim.case``
(CaseData), ``sim.device``, ``sim.dim``, ``sim.h``, ``sim.dp``, ``sim.rho0``, ``sim.B``,
``sim.gamma``, ``sim.cs0``, ``sim.mass_fluid``, ``sim.gravity``, ``sim.integ`` (Verlet
vel_m1/rho_m1, SPS tau: new particles need tau = 0), ``sim.grid`` (last CellGrid),
``sim.cell_size``.  ``sim.d.ace/arho/press`` share one buffer with the division's scratch:
they are valid only between an interaction and the next division (not in update_buffer);
``sim.grid.sorted_index`` (the division's permutation) shares it too: valid only until the
next interaction.
Type 4 particles inside the solver follow PHYSICS.md 8.5: fluid
neighbours of everything; their own ace/arho/shifting ignored; updates keep v, rho and move
r += dt v (dt/2 in the Symplectic predictor); no RhopOut check; in max|v| but not max|a|.
Restart with inout: before ``inout.setup`` the solver sets ``sim.restart_attrs`` (the root
attributes of the part restarted from, which hold ``inout_*`` = ``obj.summary()`` written at
each part) and ``sim.restart_path``; the hook restores its zone state from them
(DualSPHysics refuses such restarts; FlumeSPH's inout module supports them).
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import glob
import json
import math
import os
import platform
import signal
import time

import numpy as np
import warp as wp

from . import __version__, params
from .command_line import Progress
from .division import Divider
from .errors import InputError, RunFailure
from .integrators import (dt_variable, finish_step, make_symplectic_cor, make_verlet,
                          symplectic_pre, verlet_count)
from .interaction import copy_tau, fold_fmax, make_interaction, pack_kernel
from .io import (TYPE_FLOATING, TYPE_FLUID, empty_excluded, part_index, part_name, read_part,
                 write_part, write_xdmf)
from .io.case import open_checked
from .io.part import PART_FORMAT
from .neighbours import grid_box
from .physics.motion import Motion, parse_motion
from .domain import simulation_domain
from .physics.periodic import periodic_axes, periodic_setup
from .physics.viscosity_laminar_sps import sps_constants
from .state import (FAIL_NAMES, HALT_OUTPUT, HALT_TMAX, I_DTMIN_ADJ, I_EXCL_MOV,
                    I_EXCL_OUT, I_EXCL_POS, I_EXCL_RHO, I_FAIL, I_FAIL_IDP, I_FAIL_WHAT, I_HALT,
                    I_HALT_REASON, I_LOG_OVER, I_NEXT_IDP, I_NLOG, I_NP, I_STEP,
                    ICTL_SIZE, T_DT, T_DT_MAXS, T_DT_MINS, T_DT_SUM, T_DTP, T_FAIL_VAL,
                    T_FAIL_X, T_NEXT_OUT, T_NSTEPS_DT, T_T, T_TMAX, TCTL_SIZE, Config, Consts,
                    Derivatives, FMAX_SIZE, FMAX_SLOTS, Integrator, alloc_particles)

# blocks of a case file and what the solver does with them
HANDLED_BLOCKS = {"motion", "inout", "periodic", "shifting", "simulationdomain", "floatings",
                  "accinputs"}
INFO_BLOCKS = {"initials": "applied by gencase to the initial particles",
               "gauges": "not computed during the run (use measuretool on the parts)",
               "normals": "used only by mDBC"}
UNSUPPORTED_BLOCKS = {"floating": "floating bodies (a <floating> outside <floatings>)",
                      "chrono": "Chrono coupling", "moordyn": "MoorDyn moorings",
                      "moordynplus": "MoorDyn moorings", "mphase": "multiphase flow",
                      "multiphase": "multiphase flow", "nnewtonian": "multiphase flow",
                      "wavepaddles": "wave paddles", "mlayerpistons": "multi-layer pistons",
                      "relaxationzones": "relaxation zones", "damping": "damping zones",
                      "initialize": "run-time initialize",
                      "flexstrucs": "flexible structures", "vres": "variable resolution",
                      "inoutmesh": "inlet mesh data", "dsphchrono": "Chrono coupling"}

EXIT_SIGNALS = {signal.SIGINT: 130, signal.SIGTERM: 143}


def resolved_parameters(case, overrides: dict) -> dict:
    """Registry defaults <- case parameters <- command-line overrides (already parsed)."""
    values = params.defaults()
    for k, v in (case.parameters or {}).items():
        if k in params.PARAMETERS:
            values[k] = params.PARAMETERS[k].parse(v) if isinstance(v, str) else v
    values.update(overrides)
    if values.get("DeltaSPH", 0) > 0 and "DensityDT" not in (case.parameters or {}) \
            and "DensityDT" not in overrides:
        values["DensityDT"] = 1
        values["DensityDTvalue"] = values["DeltaSPH"]
    return values


def check_supported(case, prm, notes: list):
    """Exit 2 (InputError) for what this solver does not do; notes for Run.out."""
    if int(prm["Boundary"]) == 2:
        raise InputError("Boundary=2 (mDBC) is not supported by this solver",
                         valid="use Boundary=1 (DBC)")
    if int(prm["Shifting"]) == 4:
        raise InputError("Shifting=4 (advanced shifting) is not supported",
                         valid="Shifting 0, 1, 2 or 3")
    if str(prm.get("DtFixedFile", "NONE")).upper() not in ("NONE", ""):
        raise InputError("DtFixedFile is not supported", valid="DtFixedFile NONE, or DtFixed")
    for name in case.blocks:
        lname = name.lower()
        if lname in HANDLED_BLOCKS:
            continue
        if lname in INFO_BLOCKS:
            notes.append(f"block <{name}>: {INFO_BLOCKS[lname]}")
            continue
        what = UNSUPPORTED_BLOCKS.get(lname, f"the <{name}> block")
        raise InputError(f"the case asks for {what} (block <{name}>), which this solver does "
                         "not support", valid="remove the block or use DualSPHysics for it")
    if "shifting" in case.blocks:
        node = case.blocks["shifting"]
        if node.findall("shiftingzone"):
            raise InputError("shifting zones (<shiftingzone>) are not supported",
                             valid="shift everywhere (no zones)")


def _shifting_from_block(prm, block):
    if block is None:
        return
    for tag, key, typ in (("mode", "Shifting", int), ("coefficient", "ShiftCoef", float),
                          ("fsthreshold", "ShiftTFS", float)):
        node = block.find(tag)
        if node is not None and node.get("value") is not None:
            prm[key] = typ(float(node.get("value")))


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
        _shifting_from_block(prm, case.blocks.get("shifting"))
        k = case.constants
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
        axes, _inc = periodic_axes(prm, case.blocks, self.dim)
        self.pointmin, self.pointmax = simulation_domain(
            case.particles["pos"], self.h, self.dp, axes, case.blocks.get("simulationdomain"))
        self.symplectic = int(prm["StepAlgorithm"]) == 2
        self.verlet_steps = int(prm["VerletSteps"])
        self.cell_size = 2.0 * self.h
        # neighbour grid: half cells of side h searched +-2 (DualSPHysics -cellmode:h; fewer
        # non-neighbour candidates than 2h cells searched +-1) unless FLUMESPH_CELLMODE=full.
        # cell_size (2h) still sets the exclusion threshold 0.9 cell_size (PHYSICS.md 6, 10)
        self.cell_mode = os.environ.get("FLUMESPH_CELLMODE", "half").strip().lower() or "half"
        if self.cell_mode not in ("half", "full"):
            raise InputError(f"FLUMESPH_CELLMODE={self.cell_mode!r}", valid="half or full")
        self.grid_cell = self.h if self.cell_mode == "half" else 2.0 * self.h
        self.grid_reach = 2 if self.cell_mode == "half" else 1
        self.tmax = float(prm["TimeMax"])
        self.tout = float(prm["TimeOut"])
        if not self.tout > 0:
            raise InputError(f"TimeOut {self.tout} must be > 0", valid="TimeOut > 0 s")
        if not self.tmax >= 0:
            raise InputError(f"TimeMax {self.tmax} must be >= 0", valid="TimeMax >= 0 s")
        for key in ("h", "dp", "rho0", "B", "gamma", "mass_fluid", "mass_bound"):
            if not float(k[key]) > 0:
                raise InputError(f"case constant {key} = {k[key]} must be > 0",
                                 valid="rewrite the case with gencase")
        self.per_axes, self.per_vec, self.images_np = periodic_setup(
            prm, case.blocks, self.dim, self.pointmin, self.pointmax, self.h)
        # floating bodies (physics/floating.py): imported only when the case has them
        self.floating = None
        if "floatings" in case.blocks or np.any(np.asarray(case.particles["type"]) == TYPE_FLOATING):
            from .physics import floating as ftmod
            bodies = ftmod.parse_floatings(case, prm, self.dim)
            if bodies:
                self.floating = ftmod.Floating(bodies, device, float(prm.get("FtPause", 0.0)),
                                               int(np.max(case.particles["mk"])))
        self._ft_mass = (self.floating.s.mass_mk if self.floating is not None
                         else wp.zeros(1, dtype=float, device=device))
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
        self._build_consts()
        parts = case.particles
        self.n0 = int(parts["pos"].shape[0])
        self.nbound = int(np.sum(np.asarray(parts["type"]) < 2))
        self.nfluid0 = self.n0 - self.nbound
        # fast math in the interaction kernel: on CUDA by default (DualSPHysics is built with
        # fast math), off on the CPU; FLUMESPH_FAST_MATH=0/1 forces it off/on
        fm = os.environ.get("FLUMESPH_FAST_MATH", "").strip()
        self.fast_math = (fm == "1") if fm else wp.get_device(device).is_cuda
        if self.floating is not None:      # <linearvelini>/<angularvelini>
            parts = dict(parts, vel=np.array(parts["vel"], np.float32))
            self.floating.initial_velocities(parts)
        self._allocate(max(self.n0, 1))
        self._upload(parts)
        self.graph = None
        self.phase_timer = None
        self.restart_attrs = None
        self.restart_path = None
        self.use_graph = wp.get_device(device).is_cuda and not self.has_inout \
            and os.environ.get("FLUMESPH_NO_GRAPH", "") == ""
        # with inout: the device segments of the step as CUDA graphs (FLUMESPH_NO_GRAPH=1 or
        # FLUMESPH_NO_SEGMENT_GRAPH=1: without)
        self.use_seg_graph = wp.get_device(device).is_cuda and self.has_inout \
            and os.environ.get("FLUMESPH_NO_GRAPH", "") == "" \
            and os.environ.get("FLUMESPH_NO_SEGMENT_GRAPH", "") == ""

    # ---------------------------------------------------------------- set-up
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
        c.vel_limit = 100.0 * self.cs0
        self.consts = c

    def _allocate(self, capacity: int):
        dev = self.device
        self.capacity = capacity
        self._seg_graphs = {}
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
        self._sym_cor = make_symplectic_cor(self.cfg.shift > 0)
        self._verlet = make_verlet(self.cfg.shift > 0)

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
        if self.motion is not None:
            saved = self.tctl.numpy().copy()     # on the CPU numpy() is a view
            tmp = saved.copy()
            tmp[T_DT] = 0.0
            self.tctl.assign(tmp)
            self.motion.launch(self.capacity, self.tctl, self.ictl, self.p.pos, self.p.vel,
                               self.p.type, self.p.mk)
            self.tctl.assign(saved)
        if self.has_inout:
            from .physics import inout
            self.inout = inout.setup(self)
        self.divide()
        self.check_failure()

    def grow(self, capacity: int):
        """Re-allocate every array with a larger capacity keeping the particles (host call,
        between steps; not with a captured graph)."""
        if capacity <= self.capacity:
            return
        snap = self.snapshot(sort=False)
        ictl, tctl = self.ictl.numpy(), self.tctl.numpy()
        n = int(ictl[I_NP])
        zone = self.p.zone[:n].numpy() if self.p.zone is not None else None
        excl = self.p.excl[:n].numpy().copy()
        self._allocate(capacity)
        restart = {k: snap[k] for k in ("vel_m1", "rho_m1", "tau") if k in snap}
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
        self._upload(parts, {k: parts[k] for k in ("vel_m1", "rho_m1", "tau") if k in parts})
        ictl[I_NP] = n
        ictl[I_NEXT_IDP] = max(int(ictl[I_NEXT_IDP]), int(np.max(parts["idp"])) + 1 if n else 0)
        self.set_control(ictl, tctl)
        self.graph = None
        self._seg_graphs = {}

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

    def _interaction(self):
        dev = self.device
        cap = self.capacity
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
                          self.integ.tau_new, self.fmax_bits, self.p.mk, self._ft_mass], device=dev)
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
                if self.floating is not None:
                    self.floating.launch(self, predictor=True)
            with tm("division"):
                self._divide_mid()
            with tm("interaction"):
                self._interaction()
            with tm("integration"):
                wp.launch(dt_variable, dim=1, inputs=[c, self.ictl, self.tctl, self.fmax, 8], device=dev)
                wp.launch(self._sym_cor, dim=cap,
                          inputs=[c, self.ictl, self.tctl, P.pos, P.vel, P.rho, P.type, P.idp, P.excl,
                                  D.ace, D.arho, D.shift, I.pos0, I.vel0, I.rho0], device=dev)
                if self.floating is not None:
                    self.floating.launch(self, predictor=False)
        else:
            with tm("interaction"):
                wp.launch(verlet_count, dim=1, inputs=[self.ictl], device=dev)
                self._interaction()
            with tm("integration"):
                wp.launch(dt_variable, dim=1, inputs=[c, self.ictl, self.tctl, self.fmax, T_DT], device=dev)
                wp.launch(self._verlet, dim=cap,
                          inputs=[c, self.ictl, self.tctl, self.verlet_steps, P.pos, P.vel, P.rho,
                                  P.type, P.idp, P.excl, D.ace, D.arho, D.shift, I.vel_m1, I.rho_m1],
                          device=dev)
                if self.floating is not None:
                    self.floating.launch(self, predictor=False)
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

    def _segment(self, name, fn):
        """``fn()`` (device work only, no host reads): eagerly, or -- on CUDA with an inout
        block, whose host hook prevents capturing the whole step -- as a CUDA graph captured
        at first use (one per segment; the warm-up with the halt flag set loads the modules
        and sizes the radix sort's storage outside the capture, as in ``run_steps``)."""
        if not self.use_seg_graph or self.phase_timer is not None:
            fn()
            return
        g = self._seg_graphs.get(name)
        if g is None:
            ictl = self.ictl.numpy()
            held = ictl.copy()
            held[I_HALT] = 1
            self.ictl.assign(held)
            fn()
            wp.synchronize_device(self.device)
            self.ictl.assign(ictl)
            try:
                with wp.ScopedCapture(device=self.device, force_module_load=True) as cap:
                    fn()
                g = cap.graph
            except Exception as exc:      # run without graphs rather than fail
                self.use_seg_graph = False
                self.log(f"Note: CUDA graph capture of the step segments failed ({exc}); "
                         "running without graphs")
                fn()
                return
            self._seg_graphs[name] = g
        wp.capture_launch(g)

    def step(self):
        """Launch one full step (no host synchronisation without an inout block; with one,
        the hook's host work sits between three device segments, graph-captured on CUDA)."""
        if self.inout is None:
            self._advance()
            self._divide_timed()
            self._finish()
            return
        tm = self._timed
        self._segment("advance", self._advance)
        with tm("inout.step"):
            t, dt = self.tctl.numpy()[[T_T, T_DT]]
            t_next, dt = float(t + dt), float(dt)
            self.inout.step(self, t_next, dt)
        self._segment("divide", self._divide_timed)
        with tm("inout.update_buffer"):
            # t and dt do not change before finish_step: no second device read
            self.inout.update_buffer(self, self.grid, t_next)
        self._segment("finish", self._finish)

    def run_steps(self, count: int):
        if self.use_graph:
            if self.graph is None:
                # warm-up with the halt flag set: every kernel returns at once but the
                # modules get loaded and the radix sort allocates its temporary storage
                # outside the capture
                ictl, tctl = self.control()
                held = ictl.copy()
                held[I_HALT] = 1
                self.ictl.assign(held)
                self.step()
                wp.synchronize_device(self.device)
                self.ictl.assign(ictl)
                with wp.ScopedCapture(device=self.device, force_module_load=True) as cap:
                    self.step()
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
        arrays += [dv.cell_start, dv.cell_end, dv.scratch, dv.log.idp,
                   dv.log.pos, dv.log.vel, dv.log.rho, dv.log.reason, dv.log.time]
        for a in arrays:
            if id(a) in seen:
                continue
            seen.add(id(a))
            total += a.size * wp.types.type_size_in_bytes(a.dtype)
        return total


# -------------------------------------------------------------------- parts and restart
def fastest_particle_line(snap: dict) -> str:
    """Where the largest speed is: it sets the time step through max(c0, 10 max|v|), so a
    falling dt is traced to a particle (id, type, position) in Run.out."""
    speed = np.linalg.norm(snap["vel"].astype(np.float64), axis=1)
    if speed.size == 0:
        return "  fastest particle: none"
    i = int(np.argmax(speed))
    x, y, z = (float(v) for v in snap["pos"][i])
    return (f"  fastest particle: |v|={speed[i]:.4g} m/s idp={int(snap['idp'][i])} "
            f"type={int(snap['type'][i])} mk={int(snap['mk'][i])} at ({x:.4f}, {y:.4f}, {z:.4f}) m")


def write_part_file(path, snap: dict, attrs: dict, excluded: dict, restart_ctl: dict):
    """A part (sphsolver.io.write_part) with its /restart group (exact-restart state)."""
    particles = {k: snap[k] for k in ("pos", "vel", "rho", "press", "idp", "mk", "type")}
    restart_arrays = {k: snap[k] for k in ("vel_m1", "rho_m1", "tau") if k in snap}
    write_part(path, particles, attrs, excluded,
               extra_groups={"restart": (restart_arrays, restart_ctl)})


def read_restart(path):
    """(arrays incl. restart arrays sorted by idp, attrs, restart attrs) of a part."""
    arrays, attrs = read_part(path)
    with open_checked(path, PART_FORMAT, "part file") as f:
        if "restart" not in f:
            raise InputError("part has no /restart state", file=os.fspath(path),
                             valid="a part written by this sphsolver version")
        g = f["restart"]
        for k in g:
            arrays[k] = g[k][()]
        ratt = {k: g.attrs[k] for k in g.attrs}
    return arrays, attrs, ratt


def _fmt_time(s):
    return time.strftime("%H:%M:%S", time.gmtime(s)) if s < 86400 else f"{s / 3600:.1f} h"


class RunLog:
    """OUTDIR/Run.out, written as the run goes (flushed per line)."""

    def __init__(self, path, append=False):
        self.fh = open(path, "a" if append else "w")

    def __call__(self, line=""):
        self.fh.write(line + "\n")
        self.fh.flush()

    def close(self):
        self.fh.close()


class _NoLog:
    """The log of an MPI rank other than 0 (rank 0 writes Run.out)."""

    def __call__(self, line=""):
        pass

    def close(self):
        pass


def run_case(outdir, case, device, overrides, stable=False, restart=None, quiet=False,
             tmax=None, tout=None, comm=None):
    """Run ``case``; returns (exit code, summary dict).  Raises InputError / RunFailure.
    ``comm``: an MPI communicator of more than one rank: the case is decomposed over its
    ranks (sphsolver.decomposition); rank 0 writes the log, the parts and Run.json."""
    is_root = comm is None or comm.Get_rank() == 0
    outdir = os.fspath(outdir)
    os.makedirs(outdir, exist_ok=True)
    folder = os.path.join(outdir, "data")
    os.makedirs(folder, exist_ok=True)
    prm = resolved_parameters(case, overrides)
    if tmax is not None:
        prm["TimeMax"] = float(tmax)
    if tout is not None:
        prm["TimeOut"] = float(tout)
    log = RunLog(os.path.join(outdir, "Run.out")) if is_root else _NoLog()
    wall0 = time.perf_counter()
    log(f"FlumeSPH sphsolver {__version__} (DualSPHysics v5.4 formulation, Warp {wp.__version__})")
    log(f"Case: {case.name}   started {time.strftime('%Y-%m-%d %H:%M:%S')}")
    log(f"Device: {device} ({wp.get_device(device).name})   host: {platform.node()}")
    try:
        sim = Simulation(case, device, prm, stable=stable, log=log)
    except InputError as exc:
        log(f"*** Stop: {exc.message()}")
        log.close()
        raise
    log("")
    log("Constants:")
    for key in ("dim", "dp", "h", "rho0", "gamma", "B", "mass_fluid", "mass_bound", "hswl"):
        if key in case.constants:
            log(f"  {key:12s} = {case.constants[key]}")
    log(f"  cs0 (sqrt(gamma B/rho0)) = {sim.cs0:.9g} m/s")
    log(f"  gravity      = {list(map(float, sim.gravity))}")
    log(f"  DtIni = {sim.dtini:.6g} s   DtMin = {sim.dtmin:.6g} s   cell size = {sim.cell_size:.6g} m")
    log(f"  domain {sim.pointmin.tolist()} .. {sim.pointmax.tolist()}  periodic axes "
        f"{''.join(a for a, on in zip('xyz', sim.per_axes) if on) or 'none'}")
    log("Parameters (run values; * = from the command line):")
    for key, value in prm.items():
        mark = "*" if key in overrides or (key == "TimeMax" and tmax is not None) or \
            (key == "TimeOut" and tout is not None) else " "
        log(f" {mark}{key:18s} = {value}")
    for note in sim.notes:
        log(f"Note: {note}")
    if sim.motion_table.nobj:
        log(f"Motion: {sim.motion_table.nobj} objects, {len(sim.motion_table.segments)} segments")
    if sim.acc_input is not None:
        for line in sim.acc_input.describe():
            log(line)
    log(f"Particles: {sim.n0} ({sim.nbound} bound, {sim.nfluid0} fluid); capacity {sim.capacity}")
    if sim.floating is not None:
        for line in sim.floating.describe():
            log(line)
    log(f"Step algorithm: {'Symplectic' if sim.symplectic else f'Verlet ({sim.verlet_steps})'}"
        f"   stable: {stable}   CUDA graph: {sim.use_graph}"
        + ("   (inout: the step's device segments as graphs)" if sim.use_seg_graph else ""))
    log("")

    part_idx = 0
    restart_from = None
    if restart:
        arrays, attrs, ratt = read_restart(restart)
        if attrs.get("case_name") not in (None, case.name):
            raise InputError(f"part belongs to case {attrs.get('case_name')!r}, not {case.name!r}",
                             file=os.fspath(restart), valid="a part of this case")
        arrays["press"] = None
        if arrays["pos"].shape[0] > sim.capacity:      # inlets created particles
            sim._allocate(int(arrays["pos"].shape[0]))
        sim._upload({k: arrays[k] for k in ("pos", "vel", "rho", "idp", "mk", "type")},
                    {k: arrays[k] for k in ("vel_m1", "rho_m1", "tau") if k in arrays})
        ictl = np.asarray(ratt["ictl"], np.int32)
        tctl = np.asarray(ratt["tctl"], np.float64)
        ictl[I_NP] = arrays["pos"].shape[0]
        tctl[T_TMAX] = sim.tmax
        ictl[I_HALT] = 0
        sim.set_control(ictl, tctl)
        if sim.floating is not None:
            if "floating_center" not in ratt:
                raise InputError("part has no floating-body state", file=os.fspath(restart),
                                 valid="a part written by this sphsolver version")
            sim.floating.restore({k[len("floating_"):]: v for k, v in ratt.items()
                                  if k.startswith("floating_")})
        if sim.motion is not None:
            if "motion_world" not in ratt:
                raise InputError("part has no motion state", file=os.fspath(restart),
                                 valid="a part written by this sphsolver version")
            sim.motion.restore({k[len("motion_"):]: v for k, v in ratt.items()
                                if k.startswith("motion_")})
        part_idx = part_index(restart) + 1
        restart_from = os.fspath(restart)
        # for the inout hook: it restores its zone state from the part's attributes
        sim.restart_attrs = attrs
        sim.restart_path = restart_from
        log(f"Restart from {restart_from} (t = {tctl[T_T]:.9g} s, step {int(ictl[I_STEP])})")
    if comm is not None and comm.Get_size() > 1:
        from .decomposition import attach
        try:
            if sim.floating is not None:    # the body sums need all of a body's particles
                raise InputError("floating bodies are not supported with MPI ranks",
                                 valid="run the case in one process")
            dec = attach(sim, comm)
        except InputError as exc:
            log(f"*** Stop: {exc.message()}")
            log.close()
            raise
        log(f"MPI: {dec.size} ranks, slabs along x, halo {dec.w:.6g} m, cuts "
            f"{dec.cuts_np[1:-1].tolist()}, devices {comm.allgather(str(device))}")
    ctl = sim.decomp if sim.decomp is not None else sim    # the run loop's view
    sim.initialise()
    writer = concurrent.futures.ThreadPoolExecutor(max_workers=1)
    futures = []
    written = []
    if restart_from is not None:
        # parts of this OUTDIR up to the restart point stay in the series (parts.xdmf)
        for p in glob.glob(os.path.join(folder, "Part_*.h5")):
            try:
                if part_index(p) < part_idx:
                    written.append(p)
            except InputError:
                pass
        written.sort(key=part_index)
    pending_excl = []
    stop_signal = {"sig": None}

    def on_signal(signum, frame):
        stop_signal["sig"] = signum

    old_handlers = {}
    for s in EXIT_SIGNALS:
        try:
            old_handlers[s] = signal.signal(s, on_signal)
        except ValueError:      # not the main thread
            pass

    def submit_part(t_now, reason=""):
        nonlocal part_idx
        ictl, tctl = ctl.control()
        snap = ctl.snapshot()
        if snap is None:        # an MPI rank other than 0: rank 0 writes the part
            pending_excl.clear()
            part_idx += 1
            return tctl
        snap["press"] = (sim.B * ((snap["rho"].astype(np.float32) / np.float32(sim.rho0)) **
                                  np.float32(sim.gamma) - 1.0)).astype(np.float32)
        if pending_excl:
            ex = {k: np.concatenate([e[k] for e in pending_excl]) for k in pending_excl[0]}
            order = np.lexsort((ex["idp"], ex["time"]))
            ex = {k: v[order] for k, v in ex.items()}
        else:
            ex = empty_excluded()
        pending_excl.clear()
        attrs = {"time": float(tctl[T_T]), "step": int(ictl[I_STEP]), "dt": float(tctl[T_DT]),
                 "part": part_idx, "dp": sim.dp, "h": sim.h, "dim": sim.dim, "rho0": sim.rho0,
                 "cs0": sim.cs0, "B": sim.B, "gamma": sim.gamma, "mass_fluid": sim.mass_fluid,
                 "mass_bound": sim.mass_bound, "case_name": case.name,
                 "excluded_position": int(ictl[I_EXCL_POS]), "excluded_density": int(ictl[I_EXCL_RHO]),
                 "excluded_movement": int(ictl[I_EXCL_MOV]), "excluded_outlet": int(ictl[I_EXCL_OUT])}
        if sim.inout is not None and hasattr(sim.inout, "summary"):
            for k, v in (sim.inout.summary() or {}).items():
                attrs[f"inout_{k}"] = v
        ft_attrs = sim.floating.part_attrs() if sim.floating is not None else {}
        attrs.update(ft_attrs)
        c2 = ictl.copy()
        c2[I_HALT] = 0
        c2[I_HALT_REASON] = 0
        c2[I_NLOG] = 0
        rctl = {"ictl": c2, "tctl": tctl.copy(), **ft_attrs}
        if sim.motion is not None:
            rctl.update({f"motion_{k}": v for k, v in sim.motion.state().items()})
        path = os.path.join(folder, part_name(part_idx))
        written.append(path)
        snapshot_paths = list(written)

        def job():
            write_part_file(path, snap, attrs, ex, rctl)
            write_xdmf(folder, [p for p in snapshot_paths if os.path.exists(p)])
        futures.append(writer.submit(job))
        elapsed = time.perf_counter() - wall0
        log(f"Part_{part_idx:04d}  t={tctl[T_T]:12.6f} s  steps={int(ictl[I_STEP]):9d}  "
            f"particles={int(ictl[I_NP]):9d}  dt={tctl[T_DT]:.4e}  wall={elapsed:9.2f} s{reason}")
        if sim.floating is not None:
            for line in sim.floating.status_lines({k[len("floating_"):]: v
                                                   for k, v in ft_attrs.items()}):
                log(line)
        log(fastest_particle_line(snap) + f"; steps at DtMin so far: {int(ictl[I_DTMIN_ADJ])}")
        part_idx += 1
        return tctl

    # the first part: the initial state (or nothing when restarting: that part exists)
    ictl, tctl = ctl.control()
    if restart_from is None:
        submit_part(0.0)
    t_start = float(tctl[T_T])
    step_start = int(ictl[I_STEP])
    progress = Progress(max(sim.tmax - t_start, 1e-30), "sphsolver", quiet=quiet or not is_root,
                        unit=" s")
    loop_wall0 = time.perf_counter()
    particle_steps = 0.0
    exit_code = 0
    failure = None
    batch = 1
    try:
        while True:
            if float(tctl[T_T]) >= sim.tmax:
                break
            n_before = int(ictl[I_NP])
            s_before = int(ictl[I_STEP])
            sim.run_steps(batch)
            ictl, tctl = ctl.control()
            particle_steps += (int(ictl[I_STEP]) - s_before) * 0.5 * (n_before + int(ictl[I_NP]))
            if ictl[I_NLOG] > 0:
                pending_excl.append(ctl.drain_log(int(ictl[I_NLOG])))
                if ictl[I_LOG_OVER]:
                    log(f"Warning: {int(ictl[I_LOG_OVER])} excluded particles were counted but "
                        "not recorded (exclusion log full)")
                    ictl[I_LOG_OVER] = 0
                ictl[I_NLOG] = 0
            if ictl[I_FAIL]:
                ctl.set_control(ictl, tctl)
                sim.check_failure()
            t_now = float(tctl[T_T])
            halt = int(ictl[I_HALT_REASON]) if ictl[I_HALT] else 0
            if halt:
                ictl[I_HALT] = 0
                ictl[I_HALT_REASON] = 0
            if halt & (HALT_OUTPUT | HALT_TMAX):
                nxt = float(tctl[T_NEXT_OUT])
                while nxt <= t_now:
                    nxt += sim.tout
                tctl[T_NEXT_OUT] = nxt
                ctl.set_control(ictl, tctl)
                submit_part(t_now)
            ctl.set_control(ictl, tctl)
            nfl = int(ictl[I_NP]) - sim.nbound
            mfs = float(prm.get("MinFluidStop", 0.0))
            if mfs > 0 and nfl < mfs * sim.nfluid0:
                raise RunFailure(f"t={t_now:.9g} s: fluid particles {nfl} fell below "
                                 f"MinFluidStop = {mfs} of the initial {sim.nfluid0}")
            if sim.decomp is not None:     # a signal to one rank stops them all
                stop_signal["sig"] = sim.decomp.agree_signal(stop_signal["sig"])
            if stop_signal["sig"] is not None:
                if not halt & (HALT_OUTPUT | HALT_TMAX):
                    submit_part(t_now, "  (final part at signal)")
                exit_code = EXIT_SIGNALS[stop_signal["sig"]]
                log(f"*** Stopped by signal {stop_signal['sig']} at t={t_now:.9g} s")
                break
            dt_now = max(float(tctl[T_DT]), 1e-30)
            est = int((float(tctl[T_NEXT_OUT]) - t_now) / dt_now) + 1
            batch = max(1, min(est, 64 if sim.use_graph else 16))
            if sim.decomp is not None:     # the host reduces the control words every step
                batch = 1
            wall = time.perf_counter() - loop_wall0
            steps_done = int(ictl[I_STEP]) - step_start
            progress.update(t_now - t_start, f"{steps_done / max(wall, 1e-9):7.1f} steps/s")
    except RunFailure as exc:
        failure = exc
        log(f"*** Failure: {exc}")
        log("    the parts written so far are kept; the last one is the last good state")
    finally:
        progress.close()
        for f in futures:
            try:
                f.result()
            except Exception as exc:   # a failed write is a run failure
                failure = failure or RunFailure(f"writing a part failed: {exc}")
        writer.shutdown(wait=True)
        for s, hnd in old_handlers.items():
            signal.signal(s, hnd)
    wall = time.perf_counter() - wall0
    loop_wall = time.perf_counter() - loop_wall0
    ictl, tctl = ctl.control()
    steps = int(ictl[I_STEP]) - step_start
    nsteps_dt = max(float(tctl[T_NSTEPS_DT]), 1.0)
    summary = {
        "case": case.name, "device": str(device), "device_name": wp.get_device(device).name,
        "particles": sim.n0, "particles_final": int(ictl[I_NP]), "bound": sim.nbound,
        "fluid": sim.nfluid0, "steps": steps, "total_steps": int(ictl[I_STEP]),
        "time_simulated": float(tctl[T_T]), "time_max": sim.tmax,
        "dt": {"min": float(tctl[T_DT_MINS]) if steps else None,
               "mean": float(tctl[T_DT_SUM]) / nsteps_dt if steps else None,
               "max": float(tctl[T_DT_MAXS]) if steps else None,
               "adjusted_to_dtmin": int(ictl[I_DTMIN_ADJ])},
        "wall_time_s": wall, "step_loop_wall_s": loop_wall,
        "ns_per_particle_step": (loop_wall * 1e9 / particle_steps) if particle_steps else None,
        "steps_per_second": steps / loop_wall if loop_wall > 0 else None,
        "memory": {"solver_arrays_bytes": sim.memory_bytes(),
                   "bytes_per_particle": sim.memory_bytes() / max(sim.capacity, 1),
                   "peak_device_bytes": _peak_memory(device)},
        "excluded": {"position": int(ictl[I_EXCL_POS]), "density": int(ictl[I_EXCL_RHO]),
                     "movement": int(ictl[I_EXCL_MOV]), "outlet": int(ictl[I_EXCL_OUT])},
        "parts": len(written), "stable": stable, "restart_from": restart_from,
        "step_algorithm": "symplectic" if sim.symplectic else "verlet",
        "parameters": prm, "exit_code": 1 if failure else exit_code,
        "failure": str(failure) if failure else None,
    }
    if sim.inout is not None and hasattr(sim.inout, "summary"):
        summary["inout"] = sim.inout.summary()
    if sim.decomp is not None:
        summary["mpi"] = sim.decomp.summary()
        log(f"MPI: {summary['mpi']['ranks']} ranks, owned per rank "
            f"{summary['mpi']['owned_per_rank']}, rebalances {summary['mpi']['rebalances']}, "
            f"exchange time {summary['mpi']['exchange_s_max']:.2f} s (MPI "
            f"{summary['mpi']['mpi_s_max']:.2f} s)")
    if sim.floating is not None:
        st = sim.floating.state()
        summary["floating"] = [{"mkbound": b.mkbound, "mass": b.mass, "center": st["center"][k],
                                "fvel": st["fvel"][k], "fomega": st["fomega"][k]}
                               for k, b in enumerate(sim.floating.bodies)]
    log("")
    log(f"Particles initial: {sim.n0}   final: {int(ictl[I_NP])}")
    log(f"Excluded particles: position {summary['excluded']['position']}, density "
        f"{summary['excluded']['density']}, movement {summary['excluded']['movement']}, "
        f"outlet {summary['excluded']['outlet']}")
    log(f"DTs adjusted to DtMin: {int(ictl[I_DTMIN_ADJ])}")
    if steps:
        log(f"dt min/mean/max: {summary['dt']['min']:.4e} / {summary['dt']['mean']:.4e} / "
            f"{summary['dt']['max']:.4e} s")
    log(f"Steps: {steps}   simulated time: {float(tctl[T_T]):.6g} s   parts: {len(written)}")
    log(f"Runtime: {wall:.2f} s ({_fmt_time(wall)})   steps/s: {summary['steps_per_second'] or 0:.1f}"
        f"   ns per particle-step: {summary['ns_per_particle_step'] or 0:.1f}")
    log(f"Memory: {summary['memory']['solver_arrays_bytes']} bytes of arrays "
        f"({summary['memory']['bytes_per_particle']:.1f} bytes/particle)")
    log("Finished" if not failure and not exit_code else
        ("Failed" if failure else "Interrupted"))
    log.close()
    if is_root:
        with open(os.path.join(outdir, "Run.json.tmp"), "w") as fh:
            json.dump(summary, fh, indent=1,
                      default=lambda v: v.tolist() if hasattr(v, "tolist") else str(v))
        os.replace(os.path.join(outdir, "Run.json.tmp"), os.path.join(outdir, "Run.json"))
    if failure:
        raise failure
    return exit_code, summary


def _peak_memory(device):
    dev = wp.get_device(device)
    if not dev.is_cuda:
        return None
    try:
        return int(wp.get_mempool_used_mem_high(dev))
    except Exception:
        return None
