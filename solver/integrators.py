"""Time integration: Symplectic and Verlet, variable time step (PHYSICS.md section 6;
DualSPHysics ``JSphCpu.cpp: ComputeVerlet, ComputeSymplecticPre/Corr, DtVariable``).

Symplectic (Leimkuhler & Matthews 2016; density after Parshikov 2000), dt = min(dt_p, dt_c)
of the previous step (DtIni for the first):
  predictor  rho^{n+1/2} = rho^n + dt/2 Drho^n;  v^{n+1/2} = v^n + dt/2 (a^n + g);
             r^{n+1/2} = r^n + dt/2 v^n (no shifting); bound: rho clamped at rho0
  corrector  v^{n+1} = v^n + dt (a^{n+1/2} + g);  r^{n+1} = r^n + dt/2 (v^n + v^{n+1}) + dr_shift
             rho^{n+1} = rho^n (2 - eps)/(2 + eps), eps = -Drho^{n+1/2}/rho^{n+1/2} dt
Verlet (``VerletSteps`` Ns; every Ns-th step an Euler step), dt from the current interaction:
  v^{n+1} = v^{n-1} + 2 dt (a^n + g), rho^{n+1} = rho^{n-1} + 2 dt Drho^n,
  r^{n+1} = r^n + dt v^n + dt^2/2 (a^n + g) + dr_shift;  Euler: v^n + dt(a+g), rho^n + dt Drho.
Variable dt (Monaghan et al. 1999):
  dt_f = sqrt(h / max|a|) (fluid, without gravity), dt_cv = h / (max(c0, 10 max|v|) + h ViscDtMax),
  dt = CFL min(dt_f, dt_cv); DtFixed replaces it when > 0; finally dt = max(dt, DtMin).
Updates are computed in float64 from float32 inputs and rounded back (positions stay float64).
Floating particles (type 2): density as a boundary particle's (clamped at rho0); position and
velocity are those of t^n after the update (the rigid-body motion is applied afterwards by
``physics/floating.py``, as DualSPHysics's ComputeSymplecticPre/Corr and ComputeVerletVarsFluid).
Fluid exclusions (flagged in ``excl``, removed at the next division): density outside
[RhopOutMin, RhopOutMax] (reason 2), a displacement component > 0.9 cell size in one update
(reason 3).  Non-finite values are failures (``ictl[I_FAIL]``).  No speed is a failure: as in
DualSPHysics, a particle flung out fast moves more than 0.9 cell in an update and is excluded.
Units: SI (m, s, kg/m^3, m/s, m/s^2).
"""

from __future__ import annotations

import warp as wp

from .physics.boundary_dbc import bound_density
from .physics.shifting import shift_displacement
from .state import Consts


@wp.func
def _fail(ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64), i: int,
          idp: wp.uint32, what: int, value: float, p: wp.vec3d):
    if wp.atomic_add(ictl, 6, 1) == 0:
        ictl[8] = what
        ictl[7] = i
        ictl[16] = int(idp)
        tctl[10] = wp.float64(value)
        tctl[11] = p[0]
        tctl[12] = p[1]
        tctl[13] = p[2]


@wp.func
def _finite3(v: wp.vec3) -> bool:
    return wp.isfinite(v[0]) and wp.isfinite(v[1]) and wp.isfinite(v[2])


@wp.func
def _finite3d(v: wp.vec3d) -> bool:
    return wp.isfinite(v[0]) and wp.isfinite(v[1]) and wp.isfinite(v[2])


@wp.func
def _check_fluid(c: Consts, ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
                 excl: wp.array(dtype=wp.uint8), i: int, idp: wp.uint32, pold: wp.vec3d,
                 pnew: wp.vec3d, vnew: wp.vec3, rnew: float, ace: wp.vec3):
    if not _finite3(ace):
        _fail(ictl, tctl, i, idp, 7, wp.length(ace), pold)
        return
    if not _finite3d(pnew):
        _fail(ictl, tctl, i, idp, 1, 0.0, pold)
        return
    if not _finite3(vnew):
        _fail(ictl, tctl, i, idp, 2, wp.length(vnew), pnew)
        return
    if not wp.isfinite(rnew):
        _fail(ictl, tctl, i, idp, 3, rnew, pnew)
        return
    if c.rhop_check != 0:
        if rnew < c.rhopmin or rnew > c.rhopmax:
            excl[i] = wp.uint8(2)
            return
    d = wp.vec3(pnew - pold)
    lim = c.mov_limit
    if wp.abs(d[0]) > lim or wp.abs(d[1]) > lim or wp.abs(d[2]) > lim:
        excl[i] = wp.uint8(3)


@wp.kernel
def symplectic_pre(c: Consts, ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
                   pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                   rho: wp.array(dtype=float), ptype: wp.array(dtype=wp.uint8),
                   idp: wp.array(dtype=wp.uint32), excl: wp.array(dtype=wp.uint8),
                   ace: wp.array(dtype=wp.vec3), arho: wp.array(dtype=float),
                   pos0: wp.array(dtype=wp.vec3d), vel0: wp.array(dtype=wp.vec3),
                   rho0: wp.array(dtype=float)):
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0]:
        return
    dt = tctl[1]
    hdt = wp.float64(0.5) * dt
    t = int(ptype[i])
    p = pos[i]
    v = vel[i]
    r = rho[i]
    pos0[i] = p
    vel0[i] = v
    rho0[i] = r
    if t <= 2:
        # boundaries and floating particles: density only (floating positions and velocities:
        # the rigid-body update of physics/floating.py)
        rn = bound_density(wp.float64(r) + hdt * wp.float64(arho[i]), c.rho0)
        if not wp.isfinite(rn):
            _fail(ictl, tctl, i, idp[i], 3, rn, p)
        rho[i] = rn
        if t == 0:
            vel[i] = wp.vec3(0.0, 0.0, 0.0)
        return
    vd = wp.vec3d(v)
    if t == 4:
        pos[i] = p + hdt * vd
        return
    a = ace[i] + c.gravity
    rn = float(wp.float64(r) + hdt * wp.float64(arho[i]))
    vn = wp.vec3(vd + hdt * wp.vec3d(a))
    pn = p + hdt * vd
    rho[i] = rn
    vel[i] = vn
    pos[i] = pn
    _check_fluid(c, ictl, tctl, excl, i, idp[i], p, pn, vn, rn, ace[i])


@wp.func
def no_penetration_step(corr: wp.vec4, vbase: wp.vec3, vnew: wp.vec3d, pnew: wp.vec3d,
                        pbase: wp.vec3d, dt: wp.float64):
    """mDBC2 NoPenetration (DualSPHysics v5.4 ``ComputeSymplecticCorr``/
    ``ComputeVerletVarsFluid``): where the interaction flagged a correction (corr[3] > 5),
    each axis k with corr_k != 0 gets v_k = vbase_k + corr_k (float32; vbase: the velocity
    the update starts from) and the position pbase_k + v_k dt.  (vnew, pnew) otherwise."""
    if corr[3] > 5.0:
        for k in range(3):
            if corr[k] != 0.0:
                vk = vbase[k] + corr[k]
                vnew[k] = wp.float64(vk)
                pnew[k] = pbase[k] + wp.float64(vk) * dt
    return vnew, pnew


def make_symplectic_cor(shifting: bool, nopen: bool = False):
    SHIFT = shifting
    NOPEN = nopen

    @wp.kernel(enable_backward=False, module="unique")
    def symplectic_cor(c: Consts, ictl: wp.array(dtype=wp.int32),
                       tctl: wp.array(dtype=wp.float64), pos: wp.array(dtype=wp.vec3d),
                       vel: wp.array(dtype=wp.vec3), rho: wp.array(dtype=float),
                       ptype: wp.array(dtype=wp.uint8), idp: wp.array(dtype=wp.uint32),
                       excl: wp.array(dtype=wp.uint8), ace: wp.array(dtype=wp.vec3),
                       arho: wp.array(dtype=float), shift: wp.array(dtype=wp.vec3),
                       pos0: wp.array(dtype=wp.vec3d), vel0: wp.array(dtype=wp.vec3),
                       rho0: wp.array(dtype=float), nopen: wp.array(dtype=wp.vec4)):
        i = wp.tid()
        if ictl[1] != 0 or i >= ictl[0]:
            return
        dt = tctl[1]
        t = int(ptype[i])
        rh = wp.float64(rho[i])
        eps = -wp.float64(arho[i]) / rh * dt
        p0 = pos0[i]
        if t <= 2:
            # boundaries and floating particles: density only; floating ones restart from
            # their position and velocity of t^n (physics/floating.py moves them)
            rn = bound_density(wp.float64(rho0[i]) * (wp.float64(2.0) - eps) / (wp.float64(2.0) + eps), c.rho0)
            if not wp.isfinite(rn):
                fail_pos = pos[i]
                if t == 2:
                    fail_pos = p0
                _fail(ictl, tctl, i, idp[i], 3, rn, fail_pos)
            rho[i] = rn
            if t == 0:
                vel[i] = wp.vec3(0.0, 0.0, 0.0)
            if t == 2:
                pos[i] = p0
                vel[i] = vel0[i]
            return
        if t == 4:
            pos[i] = p0 + dt * wp.vec3d(vel[i])
            return
        v0 = wp.vec3d(vel0[i])
        a = ace[i] + c.gravity
        v1 = v0 + dt * wp.vec3d(a)
        pn = p0 + (wp.float64(0.5) * dt) * (v0 + v1)
        if wp.static(NOPEN):
            v1, pn = no_penetration_step(nopen[i], vel0[i], v1, pn, p0, dt)
        if wp.static(SHIFT):
            sd = shift_displacement(shift[i], c.shift_coef, c.h, wp.length(vel[i]), float(dt), c.dp)
            pn = pn + wp.vec3d(sd)
        rn = float(wp.float64(rho0[i]) * (wp.float64(2.0) - eps) / (wp.float64(2.0) + eps))
        vn = wp.vec3(v1)
        pos[i] = pn
        vel[i] = vn
        rho[i] = rn
        _check_fluid(c, ictl, tctl, excl, i, idp[i], p0, pn, vn, rn, ace[i])

    return symplectic_cor


def make_verlet(shifting: bool, nopen: bool = False):
    SHIFT = shifting
    NOPEN = nopen

    @wp.kernel(enable_backward=False, module="unique")
    def verlet_update(c: Consts, ictl: wp.array(dtype=wp.int32),
                      tctl: wp.array(dtype=wp.float64), verlet_steps: int,
                      pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                      rho: wp.array(dtype=float), ptype: wp.array(dtype=wp.uint8),
                      idp: wp.array(dtype=wp.uint32), excl: wp.array(dtype=wp.uint8),
                      ace: wp.array(dtype=wp.vec3), arho: wp.array(dtype=float),
                      shift: wp.array(dtype=wp.vec3), vel_m1: wp.array(dtype=wp.vec3),
                      rho_m1: wp.array(dtype=float), nopen: wp.array(dtype=wp.vec4)):
        i = wp.tid()
        if ictl[1] != 0 or i >= ictl[0]:
            return
        dt = tctl[1]
        euler = verlet_steps <= 0 or ictl[3] >= verlet_steps
        t = int(ptype[i])
        p = pos[i]
        v = vel[i]
        r = rho[i]
        vm1 = vel_m1[i]
        rm1 = rho_m1[i]
        vel_m1[i] = v
        rho_m1[i] = r
        if t <= 2:
            # boundaries and floating particles: density only (floating positions and
            # velocities: physics/floating.py)
            rb = wp.float64(0.0)
            if euler:
                rb = wp.float64(r) + dt * wp.float64(arho[i])
            else:
                rb = wp.float64(rm1) + wp.float64(2.0) * dt * wp.float64(arho[i])
            rn = bound_density(rb, c.rho0)
            if not wp.isfinite(rn):
                _fail(ictl, tctl, i, idp[i], 3, rn, p)
            rho[i] = rn
            if t == 0:
                vel[i] = wp.vec3(0.0, 0.0, 0.0)
            return
        vd = wp.vec3d(v)
        if t == 4:
            pos[i] = p + dt * vd
            return
        a = wp.vec3d(ace[i] + c.gravity)
        pn = p + dt * vd + (wp.float64(0.5) * dt * dt) * a
        if wp.static(SHIFT):
            sd = shift_displacement(shift[i], c.shift_coef, c.h, wp.length(v), float(dt), c.dp)
            pn = pn + wp.vec3d(sd)
        vnd = wp.vec3d(0.0, 0.0, 0.0)
        rn = float(0.0)
        if euler:
            vnd = vd + dt * a
            rn = float(wp.float64(r) + dt * wp.float64(arho[i]))
        else:
            vnd = wp.vec3d(vm1) + (wp.float64(2.0) * dt) * a
            rn = float(wp.float64(rm1) + wp.float64(2.0) * dt * wp.float64(arho[i]))
        if wp.static(NOPEN):
            vnd, pn = no_penetration_step(nopen[i], v, vnd, pn, p, dt)
        vn = wp.vec3(vnd)
        pos[i] = pn
        vel[i] = vn
        rho[i] = rn
        _check_fluid(c, ictl, tctl, excl, i, idp[i], p, pn, vn, rn, ace[i])

    return verlet_update


@wp.kernel
def verlet_count(ictl: wp.array(dtype=wp.int32)):
    """Counter incremented before each Verlet step (PHYSICS.md 6)."""
    if ictl[1] != 0:
        return
    ictl[3] = ictl[3] + 1


_FLOAT_BITS = """
    union { float f; int i; } u;
    u.f = v;
    return u.i;
"""


@wp.func_native(_FLOAT_BITS)
def float_bits(v: float) -> int:
    """The bits of a float32 as int32 (order-preserving for non-negative values)."""
    ...


@wp.func
def dt_formula(c: Consts, amax: float, vmax: float, viscmax: float) -> wp.float64:
    """CFL min(sqrt(h/max|a|), h/(max(c0, 10 max|v|) + h ViscDtMax)) [s], DtFixed, DtMin."""
    h = wp.float64(c.h)
    dtcv = h / (wp.float64(wp.max(c.cs0, 10.0 * vmax)) + h * wp.float64(viscmax))
    dt = dtcv
    if amax > 0.0:
        dtf = wp.sqrt(h / wp.float64(amax))
        dt = wp.min(dtf, dtcv)
    dt = wp.float64(c.cfl) * dt
    if c.dtfixed > wp.float64(0.0):
        dt = c.dtfixed
    return dt


@wp.kernel
def dt_variable(c: Consts, ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
                fmax: wp.array(dtype=float), slot: int):
    """tctl[slot] = the variable dt from the reductions of the last interaction (``fmax``:
    the float32 maxima F_*, the view of the folded bits, state.FMAX_SLOTS)."""
    if ictl[1] != 0:
        return
    dt = dt_formula(c, fmax[0], fmax[1], fmax[2])
    if not wp.isfinite(dt):
        if wp.atomic_add(ictl, 6, 1) == 0:
            ictl[8] = 8
            ictl[7] = -1
            ictl[16] = -1
            tctl[10] = dt
    if dt < c.dtmin:
        dt = c.dtmin
        ictl[4] = ictl[4] + 1
    tctl[slot] = dt


@wp.kernel
def finish_step(ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
                symplectic: int, verlet_steps: int, log_cap: int):
    """t += dt, statistics, the next dt (Symplectic), and the halt flags for the host."""
    if ictl[1] != 0:
        return
    dt = tctl[1]
    t = tctl[0] + dt
    tctl[0] = t
    ictl[2] = ictl[2] + 1
    tctl[5] = tctl[5] + dt
    tctl[14] = tctl[14] + wp.float64(1.0)
    if dt < tctl[6]:
        tctl[6] = dt
    if dt > tctl[7]:
        tctl[7] = dt
    if symplectic != 0:
        tctl[1] = wp.min(tctl[2], tctl[8])
    else:
        if verlet_steps <= 0 or ictl[3] >= verlet_steps:
            ictl[3] = 0
    halt = int(0)
    if ictl[6] != 0:
        halt = halt | 4
    if t >= tctl[3]:
        halt = halt | 1
    if t >= tctl[4]:
        halt = halt | 2
    if ictl[5] * 2 > log_cap:
        halt = halt | 8
    if halt != 0:
        ictl[15] = halt
        ictl[1] = 1
