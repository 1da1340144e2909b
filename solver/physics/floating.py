"""Floating rigid bodies (``<casedef><floatings>``), DualSPHysics v5.4 ``RigidAlgorithm`` 1
(SPH): Monaghan et al. (2003) J. Waterway Port Coastal Ocean Eng. 129:250 (rigid bodies made
of boundary-like particles that interact as fluid), Dominguez et al. (2022) Comp. Part. Mech.
9:867 (DualSPHysics v5, eqs. 45-50), as coded in ``JSphCpuSingle::RunFloating,
FtPartsSumAce, FtPartsUpdate`` and ``JSph::FtComputeAceVel, FtUpdateFloatings``.

Body k: particles P_k (type 2, ids contiguous), each of mass m_p = rho0 dp^dim (GenCase's
default masspart: a fluid particle's mass, whatever the body's density; M/N with
``<masspart value="distributed_bodymass"/>``; the value of ``<masspart value=X>``), body mass M [kg] (``massbody``, or N rho_body dp^dim with ``rhopbody`` or ``relativeweight``
rho0), centre c [m] (``<center>`` or the mean particle position), inertia tensor I0 [kg m^2]
about c (``<inertia>`` diagonal, ``<inertiafull>``, or sum_p (M/N) (|r|^2 1 - r r^T),
r = x_p - c, as GenCase computes it).

Interaction (solver/interaction.py): a floating particle is a fluid particle of mass m_p for
its neighbours (fluid, bound and other floating particles use m_p, its density and Tait
pressure); its own acceleration a_p (pressure + viscosity from all neighbours, gravity not
included) and density rate are computed like a fluid particle's, with no density diffusion
and no shifting (PHYSICS.md 3, 7).  Its density is integrated like a boundary's (clamped at
rho0); its velocity and position are not (the integrators copy them from t^n).

Per body, after each update (Symplectic: predictor with dt/2, corrector with dt; Verlet: dt):
    F  = m_p sum_p a_p,   T = m_p sum_p (x_p - c^n) x a_p          (float32 sums in idp order)
    A  = (F + M g)/M                                                   [m/s^2]
    I  = R(phi) I0 R(phi)^T,   alpha = I^-1 T                          [rad/s^2]
       (R(phi) = Rx(phi_x) Ry(phi_y) Rz(phi_z), phi = sum of omega dt: DualSPHysics's
       accumulated angles; no gyroscopic term)
    A, alpha: components with translationDOF / rotationDOF = 0 set to 0
    V' = V^n + dt A,   W' = W^n + dt alpha,   c' = c^n + dt V^n            (V', W' constrained)
    particles: x_p <- x_p^n + dt v_p^n,  v_p <- V' + W' x (x_p - c')
    corrector / Verlet only: (c, V, W)^{n+1} = (c', V', W'),  phi += dt W'.
So the body's centre (and its particles) move with the velocity at t^n over the step, as
DualSPHysics does: a free fall from rest gives V_n = g t_n and
z_n - z_0 = sum_k dt_k V_k = g (t_n^2 - sum_k dt_k^2)/2 (first order in dt, not g t^2/2).
The particles start with the velocities of the case (GenCase writes 0), whatever
``linearvelini``/``angularvelini`` give V^0, W^0: over the first step they stay where they
are while the centre moves with V^0, as in DualSPHysics v5.4 (a disc spun with
``angularvelini`` does not turn in step 1; with ``linearvelini`` U its particles lag its
centre by U dt_1 from then on).
``FtPause`` [s]: bodies are frozen while t^n < FtPause.

Imposed velocities (``<linearvel>``, ``<angularvel>``; JSphCpuSingle::FtApplyImposedVel):
the components of V' (W') given at the step's start time t^n replace the computed ones before
the DOF constraints; a table of ``<vel time x y z/>`` (a missing component 0, ``none``: that
component stays free) or a data file (``file``: columns time, x, y, z; physics/motion_files.py),
linear in time between rows and held outside them; in an interval next to a ``none`` the
component is free.  So the body's centre moves with the imposed velocity of the step before
(c^{n+1} = c^n + dt V^n): with ``linearvelini`` equal to a constant imposed U, c(t) = c0 + U t.

Periodic boundaries: the particles of a body are wrapped by the cell division as any other;
the body's centre is wrapped by the same period vectors after each update, and every
distance from the centre (torque arms, the rigid velocity W x (x - c)) is taken to the
nearest periodic image, so a body crossing a periodic limit moves on unchanged.

Units SI.  Not supported (exit 2, naming the tag): ``<linearforce>``, ``<angularforce>``
(imposed forces), RigidAlgorithm other
than 1 (DEM/Chrono), MPI ranks (a body's sums need all of its particles).
``<linearvelini>``/``<angularvelini>`` set the initial V, W (not the particles' velocities).

GPU shape: every kernel reads dt, t and the halt flag from the device control words; per
body one thread sums its particles (through ``ridp``, the particle index of each floating
id, rebuilt each update) in idp order -- deterministic, no atomics; no host synchronisation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import warp as wp

from ..errors import InputError
from ..state import Consts
from . import motion_files as mf
from .periodic import nearest_image, wrap_position

TYPE_FLOATING = 2

SUPPORTED_CHILDREN = {"center", "inertia", "inertiafull", "translationDOF", "rotationDOF",
                      "linearvelini", "angularvelini", "massbody", "rhopbody", "masspart",
                      "linearvel", "angularvel"}
UNSUPPORTED_CHILDREN = {"linearforce": "external linear force",
                        "angularforce": "external angular force"}
FREE = 1.0e30       # an imposed-velocity component that is not imposed ("none"; float32-safe)


@dataclass
class FloatingBodies:
    """Device state of the floating bodies (B bodies, F floating particles).

    per body (B,): begin/count int32 (range of the body's floating ids, index into ridp),
    mass float32 kg, massp float32 kg (particle mass), inertia0 mat33 kg m^2 (about the
    centre, initial orientation), dof_lin/dof_ang vec3 (1 free, 0 fixed), center vec3d m,
    fvel vec3 m/s, fomega vec3 rad/s, angles vec3 rad (accumulated omega dt), face vec3 m/s^2
    and fomegaace vec3 rad/s^2 (last accelerations), fto_center/fto_vel/fto_omega (the
    values of the current update, committed at the corrector);
    per floating particle (F,): body int32, ridp int32 (particle index, -1 none);
    mass_mk (max mk + 1,) float32: massp by mk (0 for other mk), read by the interaction;
    imposed (B,) vec4i: rows [lin0, lin1) and [ang0, ang1) of the imposed velocity tables
    imp_times (R,) float64 s and imp_values (R,) vec3d m/s or rad/s (FREE: not imposed).
    """

    begin: wp.array
    count: wp.array
    mass: wp.array
    massp: wp.array
    inertia0: wp.array
    dof_lin: wp.array
    dof_ang: wp.array
    center: wp.array
    fvel: wp.array
    fomega: wp.array
    angles: wp.array
    face: wp.array
    fomegaace: wp.array
    fto_center: wp.array
    fto_vel: wp.array
    fto_omega: wp.array
    body: wp.array
    ridp: wp.array
    mass_mk: wp.array
    imposed: wp.array
    imp_times: wp.array
    imp_values: wp.array


@dataclass
class BodySpec:
    """Host description of one body (SI units)."""

    mkbound: int
    mk: int
    begin: int          # first idp
    count: int
    mass: float
    massp: float
    center: np.ndarray
    inertia: np.ndarray
    dof_lin: np.ndarray
    dof_ang: np.ndarray
    vel0: np.ndarray
    omega0: np.ndarray
    linear_vel: np.ndarray | None = None     # (rows, 4): time, x, y, z (FREE: not imposed)
    angular_vel: np.ndarray | None = None


def _imposed_table(node, folder):
    """(rows, 4) float64 of a ``<linearvel>``/``<angularvel>``: from ``file`` or ``<vel>``."""
    if node.get("file"):
        path = mf.resolve(node.get("file"), folder, node.line)
        table = mf.read_table(path, 4)
        mf.check_times(table[:, 0], path)
        return table
    rows = []
    for v in node.findall("vel"):
        try:
            row = [float(v.get("time"))]
            for k in "xyz":
                text = str(v.get(k, "0")).strip()
                row.append(FREE if text.lower() == "none" else float(text))
        except (TypeError, ValueError):
            raise InputError(f"<{node.tag}><vel> needs a time and numbers (or none) x, y, z",
                             line=v.line, valid='<vel time="0" x="1" y="0" z="none"/>') from None
        rows.append(row)
    if not rows:
        raise InputError(f"<{node.tag}> has neither a file nor <vel> rows", line=node.line,
                         valid='<vel time="0" x="1" y="0" z="0"/> or file="vel.csv"')
    table = np.array(rows, np.float64)
    mf.check_times(table[:, 0], f"<{node.tag}> (line {node.line})")
    return table


def _vec(node, default=(0.0, 0.0, 0.0)):
    if node is None:
        return np.array(default, np.float64)
    try:
        return np.array([float(node.get(k, d)) for k, d in zip("xyz", default)], np.float64)
    except ValueError:
        raise InputError(f"<{node.tag}> needs numbers x, y, z", line=node.line,
                         valid=f'<{node.tag} x="0" y="0" z="0"/>') from None


def _floats(text, n, what, line):
    try:
        v = [float(x) for x in str(text).split()]
    except ValueError:
        v = []
    if len(v) != n:
        raise InputError(f"floating {what} '{text}' is not {n} numbers", line=line,
                         valid="rewrite the case with gencase")
    return np.array(v, np.float64)


def parse_floatings(case, prm, dim: int) -> list:
    """BodySpec per ``<floating>`` of the case (in idp order).  InputError for what is not
    built."""
    node = case.blocks.get("floatings")
    parts = case.particles
    types = np.asarray(parts["type"])
    if node is None:
        if np.any(types == TYPE_FLOATING):
            raise InputError("the case has floating particles (type 2) but no <floatings> block",
                             valid="rewrite the case with gencase")
        return []
    if int(prm.get("RigidAlgorithm", 1)) != 1:
        raise InputError(f"RigidAlgorithm={int(prm['RigidAlgorithm'])} is not supported for "
                         "floating bodies", valid="RigidAlgorithm 1 (SPH)")
    rho0 = float(case.constants["rho0"])
    dp = float(case.constants["dp"])
    vol = dp ** dim
    blocks = {b.mkbound: b for b in case.mk_blocks if int(b.type) == TYPE_FLOATING}
    idp = np.asarray(parts["idp"])
    pos = np.asarray(parts["pos"], np.float64)
    bodies = []
    for f in node.children:
        _check_floating_children(f)
        mkbound, blk, sel = _body_particles(f, blocks, idp, types)
        n = int(blk.count)
        mass = _body_mass(f, mkbound, n, rho0, vol)
        massp = _particle_mass(f, mass, n, rho0 * vol)
        center, inertia = _body_centre_inertia(f, mkbound, mass / n, pos[sel])
        dof_lin = np.ones(3)
        dof_ang = np.ones(3)
        for tag, dof in (("translationDOF", dof_lin), ("rotationDOF", dof_ang)):
            c = f.find(tag)
            if c is not None:
                v = _vec(c, (1.0, 1.0, 1.0))
                dof[:] = (v != 0).astype(float)
        vel0 = _vec(f.find("linearvelini")) * dof_lin
        omega0 = _vec(f.find("angularvelini")) * dof_ang
        imposed = {k: _imposed_table(f.find(k), case.folder) if f.find(k) is not None else None
                   for k in ("linearvel", "angularvel")}
        bodies.append(BodySpec(mkbound=mkbound, mk=int(blk.mk), begin=int(blk.begin), count=n,
                               mass=mass, massp=massp, center=center, inertia=inertia,
                               dof_lin=dof_lin, dof_ang=dof_ang, vel0=vel0, omega0=omega0,
                               linear_vel=imposed["linearvel"],
                               angular_vel=imposed["angularvel"]))
    floating_mk = {int(b.mk) for b in case.mk_blocks if int(b.type) == TYPE_FLOATING
                   and b.count > 0}
    missing = floating_mk - {b.mk for b in bodies}
    if missing:
        raise InputError(f"floating particles of mk {sorted(missing)} have no <floating> entry",
                         valid="rewrite the case with gencase")
    bodies.sort(key=lambda b: b.begin)
    for a, b in zip(bodies, bodies[1:]):
        if b.begin != a.begin + a.count:
            raise InputError("the floating particles' ids are not contiguous",
                             valid="rewrite the case with gencase (ids: fixed, moving, "
                             "floating, fluid)")
    return bodies


def _check_floating_children(f):
    """InputError for a child of <floatings> other than <floating>, or a child of
    <floating> this solver does not build."""
    if f.tag != "floating":
        raise InputError(f"<{f.tag}> in <floatings> is not supported", line=f.line,
                         valid="<floating mkbound=...>")
    for ch in f.children:
        if ch.tag in UNSUPPORTED_CHILDREN:
            raise InputError(f"<floating><{ch.tag}> ({UNSUPPORTED_CHILDREN[ch.tag]}) is "
                             "not supported by this solver", line=ch.line,
                             valid="remove it (free floating body)")
        if ch.tag not in SUPPORTED_CHILDREN:
            raise InputError(f"<floating><{ch.tag}> is not supported by this solver",
                             line=ch.line, valid=", ".join(sorted(SUPPORTED_CHILDREN)))


def _particle_mass(f, mass: float, n: int, fluid_mass: float) -> float:
    """The mass [kg] of each particle of a body, as DualSPHysics takes it from the case
    (GenCase's masspart, which gencase writes as ``computed_masspart``): by default a fluid
    particle's mass rho0 dp^dim, whatever the body's density (GenCase's output XML: massbody
    7.4, masspart 0.4 for 37 particles of rhopbody 500 at dp 0.02 m); ``<masspart value=X>``:
    X; ``distributed_bodymass``: M/N.  (The inertia spreads M over the particles.)"""
    if f.get("computed_masspart") is not None:
        return float(f.get("computed_masspart"))
    node = f.find("masspart")
    if node is None:
        return fluid_mass
    text = str(node.get("value", "")).strip()
    if text == "distributed_bodymass":
        return mass / n
    try:
        value = float(text)
    except ValueError:
        value = 0.0
    if not value > 0:
        raise InputError(f"<floating><masspart value='{text}'> is not a positive mass",
                         line=node.line, valid='a mass in kg or "distributed_bodymass"')
    return value


def _body_particles(f, blocks, idp, types):
    """(mkbound, its mk block, mask of its particles) of one <floating>."""
    try:
        mkbound = int(f.get("mkbound"))
    except (TypeError, ValueError):
        raise InputError(f"<floating mkbound='{f.get('mkbound')}'> is not one integer",
                         line=f.line, valid='mkbound="N"') from None
    blk = blocks.get(mkbound)
    if blk is None or blk.count == 0:
        raise InputError(f"<floating mkbound={mkbound}> has no floating particles",
                         line=f.line, valid="a mkbound drawn in the geometry")
    sel = (idp >= blk.begin) & (idp < blk.begin + blk.count)
    if int(sel.sum()) != blk.count or not np.all(types[sel] == TYPE_FLOATING):
        raise InputError(f"floating mkbound={mkbound}: ids {blk.begin}.. are not its "
                         "floating particles", valid="rewrite the case with gencase")
    return mkbound, blk, sel


def _body_mass(f, mkbound, n, rho0, vol) -> float:
    """The body's mass [kg]: what gencase computed, else from the XML as GenCase does
    (``n`` particles of volume ``vol`` [m^dim])."""
    if f.get("computed_massbody") is not None:
        mass = float(f.get("computed_massbody"))
    elif f.get("rhopbody") is not None:
        mass = n * float(f.get("rhopbody")) * vol
    elif f.get("relativeweight") is not None:
        mass = n * float(f.get("relativeweight")) * rho0 * vol
    elif f.find("massbody") is not None:
        mass = float(f.find("massbody").get("value"))
    elif f.find("rhopbody") is not None:
        mass = n * float(f.find("rhopbody").get("value")) * vol
    else:
        raise InputError(f"<floating mkbound={mkbound}> needs rhopbody, relativeweight or "
                         "<massbody>", line=f.line, valid='rhopbody="500"')
    if not mass > 0:
        raise InputError(f"floating mkbound={mkbound}: mass {mass} must be > 0", line=f.line,
                         valid="a positive massbody or density")
    return mass


def _body_centre_inertia(f, mkbound, massp, p):
    """(centre [m], inertia tensor [kg m^2] about it) of a body of particles at ``p`` of
    mass ``massp`` each: given in the XML or by gencase, else from the particles."""
    if f.get("computed_center") is not None:
        center = _floats(f.get("computed_center"), 3, "centre", f.line)
    elif f.find("center") is not None:
        center = _vec(f.find("center"))
    else:
        center = p.mean(axis=0)
    r = p - center
    inertia = massp * (np.eye(3) * (r * r).sum() - r.T @ r)
    if f.find("inertiafull") is not None:
        rows = f.find("inertiafull").findall("values")
        try:
            inertia = np.array([[float(rows[i].get(f"v{i + 1}{j + 1}")) for j in range(3)]
                                for i in range(3)], np.float64)
        except (IndexError, TypeError, ValueError):
            raise InputError("<inertiafull> needs three <values v11.. v33>",
                             line=f.find("inertiafull").line,
                             valid='<values v11="1" v12="0" v13="0"/> (three rows)') from None
    elif f.find("inertia") is not None:
        inertia = np.diag(_vec(f.find("inertia")))
    elif f.get("computed_inertia") is not None:
        inertia = _floats(f.get("computed_inertia"), 9, "inertia", f.line).reshape(3, 3)
    if abs(np.linalg.det(inertia)) <= 1e-30 * max(1.0, np.abs(inertia).max()) ** 3:
        raise InputError(f"floating mkbound={mkbound}: the inertia tensor is singular "
                         f"({inertia.ravel().tolist()})", line=f.line,
                         valid="a body with particles in two directions, or <inertia>")
    return center, inertia



# ------------------------------------------------------------------ kernels
@wp.func
def rot_matrix(a: wp.vec3) -> wp.mat33:
    """DualSPHysics fmath::RotMatrix3x3: Rx(a.x) Ry(a.y) Rz(a.z) (float32)."""
    cx = wp.cos(a[0])
    cy = wp.cos(a[1])
    cz = wp.cos(a[2])
    sx = wp.sin(a[0])
    sy = wp.sin(a[1])
    sz = wp.sin(a[2])
    return wp.mat33(cy * cz, -cy * sz, sy,
                    sx * sy * cz + cx * sz, -sx * sy * sz + cx * cz, -sx * cy,
                    -cx * sy * cz + sx * sz, cx * sy * sz + sx * cz, cx * cy)


@wp.func
def imposed_value(times: wp.array(dtype=wp.float64), vals: wp.array(dtype=wp.vec3d), r0: int,
                  r1: int, t: wp.float64) -> wp.vec3d:
    """An imposed velocity at t per component (FREE where it is not imposed: ``none`` at an
    end of the interval holding t)."""
    free = wp.vec3d(wp.float64(FREE), wp.float64(FREE), wp.float64(FREE))
    if r1 <= r0:
        return free
    if t <= times[r0]:
        return vals[r0]
    k = mf.table_row(times, r0, r1, t)
    if k >= r1:
        return vals[r1 - 1]
    a = vals[k - 1]
    b = vals[k]
    span = times[k] - times[k - 1]
    f = wp.float64(1.0)
    if span > wp.float64(0.0):
        f = (t - times[k - 1]) / span
    out = free
    for j in range(3):
        if a[j] < wp.float64(0.5 * FREE) and b[j] < wp.float64(0.5 * FREE):
            out[j] = a[j] + (b[j] - a[j]) * f
    return out


@wp.func
def with_imposed(v: wp.vec3d, imp: wp.vec3d) -> wp.vec3d:
    out = v
    for j in range(3):
        if imp[j] < wp.float64(0.5 * FREE):
            out[j] = imp[j]
    return out


@wp.func
def arm(c: Consts, x: wp.vec3d, centre: wp.vec3d) -> wp.vec3:
    """x - centre [m] to the nearest periodic image."""
    return wp.vec3(nearest_image(x - centre, c.dom_lo, c.dom_hi, c.per_axes, c.per_x, c.per_y,
                                 c.per_z))


@wp.kernel
def ft_ridp(ictl: wp.array(dtype=wp.int32), idp: wp.array(dtype=wp.uint32),
            ptype: wp.array(dtype=wp.uint8), idp0: int, nfp: int,
            ridp: wp.array(dtype=wp.int32)):
    """ridp[id - idp0] = the particle index of each floating id (after ``ridp`` = -1)."""
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0]:
        return
    if int(ptype[i]) == 2:
        k = int(idp[i]) - idp0
        if k >= 0 and k < nfp:
            ridp[k] = i


@wp.kernel
def ft_forces(c: Consts, ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
              dtfac: wp.float64, ftpause: wp.float64, ridp: wp.array(dtype=wp.int32),
              pos: wp.array(dtype=wp.vec3d), ace: wp.array(dtype=wp.vec3),
              begin: wp.array(dtype=wp.int32), count: wp.array(dtype=wp.int32),
              mass: wp.array(dtype=float), massp: wp.array(dtype=float),
              inertia0: wp.array(dtype=wp.mat33), dof_lin: wp.array(dtype=wp.vec3),
              dof_ang: wp.array(dtype=wp.vec3), center: wp.array(dtype=wp.vec3d),
              fvel: wp.array(dtype=wp.vec3), fomega: wp.array(dtype=wp.vec3),
              angles: wp.array(dtype=wp.vec3), face: wp.array(dtype=wp.vec3),
              fomegaace: wp.array(dtype=wp.vec3), fto_center: wp.array(dtype=wp.vec3d),
              fto_vel: wp.array(dtype=wp.vec3), fto_omega: wp.array(dtype=wp.vec3),
              imposed: wp.array(dtype=wp.vec4i), imp_times: wp.array(dtype=wp.float64),
              imp_values: wp.array(dtype=wp.vec3d)):
    """One thread per body: force and torque sums, accelerations, the new V, W (imposed
    components replaced) and centre (wrapped into a periodic domain)."""
    b = wp.tid()
    if ictl[1] != 0:
        return
    if tctl[0] < ftpause:
        return
    dt = tctl[1] * dtfac
    cen = center[b]
    sl = wp.vec3(0.0, 0.0, 0.0)
    sa = wp.vec3(0.0, 0.0, 0.0)
    k0 = begin[b]
    for k in range(k0, k0 + count[b]):
        p = ridp[k]
        if p >= 0:
            a = ace[p]
            d = arm(c, pos[p], cen)
            sl = sl + a
            sa = sa + wp.vec3(a[2] * d[1] - a[1] * d[2], a[0] * d[2] - a[2] * d[0],
                              a[1] * d[0] - a[0] * d[1])
    fm = mass[b]
    mp = massp[b]
    rot = rot_matrix(angles[b])
    inert = rot * inertia0[b] * wp.transpose(rot)
    acel = (sl * mp + fm * c.gravity) / fm
    aang = wp.inverse(inert) * (sa * mp)
    acel = wp.cw_mul(acel, dof_lin[b])
    aang = wp.cw_mul(aang, dof_ang[b])
    v0 = fvel[b]
    w0 = fomega[b]
    fto_center[b] = wrap_position(cen + dt * wp.vec3d(v0), c.dom_lo, c.dom_hi, c.per_axes,
                                  c.per_x, c.per_y, c.per_z)
    rows = imposed[b]
    vn = with_imposed(wp.vec3d(v0) + dt * wp.vec3d(acel),
                      imposed_value(imp_times, imp_values, rows[0], rows[1], tctl[0]))
    wn = with_imposed(wp.vec3d(w0) + dt * wp.vec3d(aang),
                      imposed_value(imp_times, imp_values, rows[2], rows[3], tctl[0]))
    fto_vel[b] = wp.cw_mul(wp.vec3(vn), dof_lin[b])
    fto_omega[b] = wp.cw_mul(wp.vec3(wn), dof_ang[b])
    face[b] = acel
    fomegaace[b] = aang


@wp.kernel
def ft_move(c: Consts, ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
            dtfac: wp.float64, ftpause: wp.float64, ridp: wp.array(dtype=wp.int32),
            body: wp.array(dtype=wp.int32), fto_center: wp.array(dtype=wp.vec3d),
            fto_vel: wp.array(dtype=wp.vec3), fto_omega: wp.array(dtype=wp.vec3),
            pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3)):
    """One thread per floating particle: x += dt v (v at t^n), v = V' + W' x (x - c')."""
    k = wp.tid()
    if ictl[1] != 0:
        return
    if tctl[0] < ftpause:
        return
    p = ridp[k]
    if p < 0:
        return
    b = body[k]
    dt = tctl[1] * dtfac
    pn = pos[p] + dt * wp.vec3d(vel[p])
    pos[p] = pn
    d = arm(c, pn, fto_center[b])
    w = fto_omega[b]
    v = fto_vel[b]
    vel[p] = wp.vec3(v[0] + (w[1] * d[2] - w[2] * d[1]), v[1] + (w[2] * d[0] - w[0] * d[2]),
                     v[2] + (w[0] * d[1] - w[1] * d[0]))


@wp.kernel
def ft_commit(ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
              ftpause: wp.float64, fto_center: wp.array(dtype=wp.vec3d),
              fto_vel: wp.array(dtype=wp.vec3), fto_omega: wp.array(dtype=wp.vec3),
              center: wp.array(dtype=wp.vec3d), fvel: wp.array(dtype=wp.vec3),
              fomega: wp.array(dtype=wp.vec3), angles: wp.array(dtype=wp.vec3)):
    """Corrector / Verlet: the body state for the next step (FtUpdateFloatings)."""
    b = wp.tid()
    if ictl[1] != 0:
        return
    if tctl[0] < ftpause:
        return
    dt = tctl[1]
    w = fto_omega[b]
    center[b] = fto_center[b]
    angles[b] = wp.vec3(wp.vec3d(angles[b]) + wp.vec3d(w) * dt)
    fvel[b] = fto_vel[b]
    fomega[b] = w


# ------------------------------------------------------------------ host side
STATE_KEYS = ("center", "fvel", "fomega", "angles", "face", "fomegaace")


class Floating:
    """The floating bodies of one run: set-up, the per-update launches, state I/O."""

    def __init__(self, bodies: list, device, ftpause: float, max_mk: int):
        self.bodies = bodies
        self.device = device
        self.ftpause = float(ftpause)
        self.nbody = len(bodies)
        self.idp0 = bodies[0].begin
        self.nfp = sum(b.count for b in bodies)
        dev = device
        f32 = lambda v: wp.array(np.asarray(v, np.float32), dtype=float, device=dev)
        v3 = lambda v: wp.array(np.asarray(v, np.float32).reshape(-1, 3), dtype=wp.vec3, device=dev)
        i32 = lambda v: wp.array(np.asarray(v, np.int32), dtype=wp.int32, device=dev)
        begin = np.array([b.begin - self.idp0 for b in bodies])
        body = np.concatenate([np.full(b.count, k) for k, b in enumerate(bodies)])
        mass_mk = np.zeros(max_mk + 1, np.float32)
        for b in bodies:
            mass_mk[b.mk] = np.float32(b.massp)
        zeros3 = np.zeros((self.nbody, 3))
        rows, tables, n = [], [], 0
        for b in bodies:
            r = []
            for table in (b.linear_vel, b.angular_vel):
                k = 0 if table is None else len(table)
                r += [n, n + k]
                if k:
                    tables.append(table)
                n += k
            rows.append(r)
        table = np.concatenate(tables) if tables else np.zeros((1, 4))
        self.s = FloatingBodies(
            begin=i32(begin), count=i32([b.count for b in bodies]),
            mass=f32([b.mass for b in bodies]), massp=f32([b.massp for b in bodies]),
            inertia0=wp.array(np.array([b.inertia for b in bodies], np.float32), dtype=wp.mat33,
                              device=dev),
            dof_lin=v3([b.dof_lin for b in bodies]), dof_ang=v3([b.dof_ang for b in bodies]),
            center=wp.array(np.array([b.center for b in bodies], np.float64), dtype=wp.vec3d,
                            device=dev),
            fvel=v3([b.vel0 for b in bodies]), fomega=v3([b.omega0 for b in bodies]),
            angles=v3(zeros3), face=v3(zeros3), fomegaace=v3(zeros3),
            fto_center=wp.zeros(self.nbody, dtype=wp.vec3d, device=dev),
            fto_vel=v3(zeros3), fto_omega=v3(zeros3), body=i32(body),
            ridp=wp.full(self.nfp, -1, dtype=wp.int32, device=dev),
            mass_mk=wp.array(mass_mk, dtype=float, device=dev),
            imposed=wp.array(np.array(rows, np.int32), dtype=wp.vec4i, device=dev),
            imp_times=wp.array(table[:, 0].copy(), dtype=wp.float64, device=dev),
            imp_values=wp.array(table[:, 1:].copy(), dtype=wp.vec3d, device=dev))

    def launch(self, sim, predictor: bool):
        """After the integrator's update (Symplectic predictor: dt/2; corrector, Verlet: dt)."""
        s, dev = self.s, self.device
        dtfac = 0.5 if predictor else 1.0
        s.ridp.fill_(-1)
        wp.launch(ft_ridp, dim=sim.capacity, inputs=[sim.ictl, sim.p.idp, sim.p.type,
                                                     self.idp0, self.nfp, s.ridp], device=dev)
        wp.launch(ft_forces, dim=self.nbody,
                  inputs=[sim.consts, sim.ictl, sim.tctl, dtfac, self.ftpause, s.ridp, sim.p.pos,
                          sim.d.ace, s.begin, s.count, s.mass, s.massp, s.inertia0, s.dof_lin,
                          s.dof_ang, s.center, s.fvel, s.fomega, s.angles, s.face, s.fomegaace,
                          s.fto_center, s.fto_vel, s.fto_omega, s.imposed, s.imp_times,
                          s.imp_values], device=dev)
        wp.launch(ft_move, dim=self.nfp,
                  inputs=[sim.consts, sim.ictl, sim.tctl, dtfac, self.ftpause, s.ridp, s.body, s.fto_center,
                          s.fto_vel, s.fto_omega, sim.p.pos, sim.p.vel], device=dev)
        if not predictor:
            wp.launch(ft_commit, dim=self.nbody,
                      inputs=[sim.ictl, sim.tctl, self.ftpause, s.fto_center, s.fto_vel,
                              s.fto_omega, s.center, s.fvel, s.fomega, s.angles], device=dev)

    def state(self) -> dict:
        """Host copy of the body state (one device read per array; output times only)."""
        return {k: getattr(self.s, k).numpy().copy() for k in STATE_KEYS}

    def restore(self, state: dict):
        """Set the body state from ``state`` (restart: arrays as :meth:`state` returns)."""
        for k in STATE_KEYS:
            if k in state:
                arr = getattr(self.s, k)
                arr.assign(np.asarray(state[k], dtype=arr.numpy().dtype).reshape(arr.shape + (3,)))

    def part_attrs(self) -> dict:
        """Attributes of a part (and of its restart group): ``floating_*`` arrays (B, 3)."""
        st = self.state()
        out = {f"floating_{k}": v for k, v in st.items()}
        out["floating_mkbound"] = np.array([b.mkbound for b in self.bodies], np.int32)
        out["floating_mass"] = np.array([b.mass for b in self.bodies], np.float64)
        return out

    def describe(self) -> list:
        lines = [f"Floating bodies: {self.nbody} ({self.nfp} particles), RigidAlgorithm 1 (SPH)"
                 + (f", FtPause {self.ftpause} s" if self.ftpause > 0 else "")]
        for b in self.bodies:
            lines.append(f"  mkbound {b.mkbound} (mk {b.mk}): {b.count} particles, mass "
                         f"{b.mass:.6g} kg (particle {b.massp:.6g} kg), centre "
                         f"{np.round(b.center, 9).tolist()} m")
            lines.append(f"    inertia {np.round(b.inertia, 9).tolist()} kg m^2; DOF "
                         f"translation {b.dof_lin.astype(int).tolist()} rotation "
                         f"{b.dof_ang.astype(int).tolist()}; v0 {b.vel0.tolist()} w0 "
                         f"{b.omega0.tolist()}")
            for name, table in (("linear", b.linear_vel), ("angular", b.angular_vel)):
                if table is not None:
                    lines.append(f"    imposed {name} velocity: {len(table)} rows "
                                 f"{table[0, 0]:.6g}..{table[-1, 0]:.6g} s")
        return lines

    def status_lines(self, state=None) -> list:
        st = state or self.state()
        out = []
        for k, b in enumerate(self.bodies):
            c = st["center"][k]
            v = st["fvel"][k]
            w = st["fomega"][k]
            out.append(f"  floating mkbound {b.mkbound}: centre ({c[0]:.6f}, {c[1]:.6f}, "
                       f"{c[2]:.6f}) m  vel ({v[0]:.5g}, {v[1]:.5g}, {v[2]:.5g}) m/s  omega "
                       f"({w[0]:.5g}, {w[1]:.5g}, {w[2]:.5g}) rad/s")
        return out
