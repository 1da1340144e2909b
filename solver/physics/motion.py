"""Prescribed motion of moving boundaries (``<motion>``; DualSPHysics ``JMotion``,
GenCase_CaseTemplate.xml; PHYSICS.md sections 5 and 6).

Movements (each with ``id``, ``duration`` [s] and optional ``next``; no duration: forever; a
negative duration -d: the movement of duration d is made at once, in the step that reaches
its start, and the chain goes on from there (``JMotionMovActive``'s Flash; its velocity is not
given to the particles)):
``wait``/``mvnull`` (no motion); ``mvrect`` (``vel`` [m/s]); ``mvrectace`` (``velini``
[m/s], ``ace`` [m/s^2]); ``mvrot`` (``vel ang``, axis ``axisp1``-``axisp2``); ``mvrotace``
(``ace ang``, ``velini ang``); ``mvcir``, ``mvcirace``, ``mvcirsinu`` (as the rotations, plus
``ref``: the object translates with the point ``ref`` as it circles the axis, without
turning); ``mvrectsinu`` (``freq`` [1/s], ``ampl`` [m], ``phase``, per axis); ``mvrotsinu``
(``freq v``, ``ampl v``, ``phase v``); ``mvrectfile``, ``mvrotfile``, ``mvrotadvfile``,
``mvpathfile`` (time series from a file, ``physics/motion_files.py``).  Angles in
``anglesunits`` (default degrees).  Without ``velini`` (``phase``) an accelerated (sinusoidal)
movement starts from the velocity (phase) its predecessor in the chain ended with, 0 when the
predecessor is of another family (``JMotionMovActive::NextMov``).

Objects: ``<objreal ref=k>`` moves the boundary of mkbound k; ``<obj>`` (no particles) and
``<objreal>`` nest: a child moves with its parent (its axes, ``ref`` points and centres are
carried by the parent's motion, see below) and by its own movements.  ``<begin mov start finish>``
starts movement ``mov`` at ``start`` [s] and stops the chain at ``finish``; several
``<begin>`` run several chains at once.  Chains (``next``) are unrolled on the host into
time segments [t0, t1) up to TimeMax.

Positions over a segment with local time tau = t - t0 (theta about the unit axis u through
axisp1, Rot(theta) that rotation):
    rect X = v tau;  rectace X = v0 tau + a tau^2/2;  rectsinu X_i = A_i sin(2 pi f_i tau + phi_i)
    rot theta = w tau;  rotace theta = w0 tau + alpha tau^2/2;
    rotsinu theta = A sin(2 pi f tau + phi) (increments only: theta - theta(0) is applied)
    cir*  X = Rot(theta(tau) - theta(0)) ref0 - ref0 (theta as the matching rotation)
    rectfile X = P(tau + T0) - P(T0);  rotfile theta = A(tau + T0) - A(T0)  (P, A the file's
          interpolated columns, T0 its first time; held after its last row)
    rotadvfile  x -> c + E(tau) E(tau')^T (x - c) between times tau' and tau (E: Euler rotation
          of the file's angles, centre c)
    pathfile    movecenter true:  x(tau) = c + D(tau) + E(tau) E(0)^T (x0 - c)
                movecenter false: each step x <- c + dE (x + dD - c) (translated, then turned
                about the fixed centre: dE = E(tau) E(tau')^T, dD = D(tau) - D(tau'))
                (D(tau) = P(tau + T0) - P(T0), the file's translation)
The sense of rotation is DualSPHysics's (checked against DualSPHysics 5.4 on moving blocks):
a movement angle theta about axisp1 -> axisp2 turns clockwise seen from axisp2 towards
axisp1 (mvrot*, mvcir*, mvrotfile), while the Euler angles of mvrotadvfile/mvpathfile are
right-handed about their axes (``physics/motion_files.py``).
Each step (after the particle update, as DualSPHysics's RunMotion) one thread composes, per
object in parent-first order, its step over [t, t + dt]: the parent's step, then the rigid
increments of its own segments; as in DualSPHysics (measured with 5.4 on a nested object)
the own rotations, circles and centres turn about axes and points carried by the parent's
transform A(t + dt) (an increment g becomes A g A^-1), while the own translations (mvrect*,
mvrectsinu, mvrectfile) are made along the world axes.  Each moving particle gets
x <- step x and the motion's velocity at t + dt (the parent's velocity field plus the own
one, carried the same way).  State: the world transform W of each object since t = 0
(float64), saved with each part for exact restarts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import warp as wp

from ..errors import InputError
from . import motion_files as mf

(K_NONE, K_RECT, K_RECTACE, K_ROT, K_ROTACE, K_RECTSINU, K_ROTSINU, K_CIR, K_CIRACE,
 K_CIRSINU, K_RECTFILE, K_ROTFILE, K_ROTADVFILE, K_PATHFILE) = range(14)

KINDS = {"wait": K_NONE, "mvnull": K_NONE, "mvrect": K_RECT, "mvrectace": K_RECTACE,
         "mvrot": K_ROT, "mvrotace": K_ROTACE, "mvrectsinu": K_RECTSINU,
         "mvrotsinu": K_ROTSINU, "mvcir": K_CIR, "mvcirace": K_CIRACE, "mvcirsinu": K_CIRSINU,
         "mvrectfile": K_RECTFILE, "mvrotfile": K_ROTFILE, "mvrotadvfile": K_ROTADVFILE,
         "mvpathfile": K_PATHFILE}
_ANGULAR = (K_ROT, K_ROTACE, K_ROTSINU, K_CIR, K_CIRACE, K_CIRSINU)
_FAMILY = {K_RECT: "lin", K_RECTACE: "lin", K_ROT: "ang", K_ROTACE: "ang", K_CIR: "ang",
           K_CIRACE: "ang", K_RECTSINU: "sinlin", K_ROTSINU: "sinang", K_CIRSINU: "sinang"}
OBJECT_TAGS = ("obj", "objreal")
_AXIS = {"axisp1", "axisp2"}
_CHILDREN = {K_NONE: set(), K_RECT: {"vel"}, K_RECTACE: {"velini", "ace"},
             K_ROT: {"vel"} | _AXIS, K_ROTACE: {"ace", "velini"} | _AXIS,
             K_CIR: {"vel", "ref"} | _AXIS, K_CIRACE: {"ace", "velini", "ref"} | _AXIS,
             K_RECTSINU: {"freq", "ampl", "phase"}, K_ROTSINU: {"freq", "ampl", "phase"} | _AXIS,
             K_CIRSINU: {"freq", "ampl", "phase", "ref"} | _AXIS, K_RECTFILE: {"file"},
             K_ROTFILE: {"file"} | _AXIS, K_ROTADVFILE: {"file", "center", "intrinsic", "axes"},
             K_PATHFILE: {"file", "center", "movecenter", "intrinsic", "axes"}}


@wp.struct
class MotionSeg:
    obj: int
    kind: int
    t0: wp.float64
    t1: wp.float64
    v: wp.vec3d      # rect: velocity; rectace: velini; rectsinu: amplitude; files: field mask
    a: wp.vec3d      # rectace: acceleration; rectsinu: frequency
    ph: wp.vec3d     # rectsinu: phase [rad]
    p1: wp.vec3d     # rotation axis point 1; rotadv/path: centre
    p2: wp.vec3d     # rotation axis point 2
    ref: wp.vec3d    # circular: the ref point at t0
    w: wp.float64    # rot/cir: angular velocity, *ace: w0, *sinu: amplitude [rad(/s)]
    al: wp.float64   # *ace: angular acceleration; *sinu: frequency
    phr: wp.float64  # *sinu: phase
    r0: int          # files: rows [r0, r1) of the tables
    r1: int
    axes: int        # rotadv/path: Euler axes code (motion_files.axes_code)
    flags: int       # rotadv/path: 1 intrinsic, 2 movecenter
    flash: wp.float64  # > 0: applied at once at t0 over this local time (negative duration)


@dataclass
class MotionTable:
    """Host description: segments, per object its parent (-1 root), the mk -> object map and
    the file tables (times [s], values: positions [m] or angles [rad] as vec3)."""

    segments: list
    mk_to_obj: np.ndarray          # int32 per mk (-1: not moving)
    nobj: int
    parent: list = field(default_factory=list)
    times: np.ndarray = field(default_factory=lambda: np.zeros(1))
    values: np.ndarray = field(default_factory=lambda: np.zeros((1, 3)))
    angles: np.ndarray = field(default_factory=lambda: np.zeros((1, 3)))


def _vec(node, tag, default=(0.0, 0.0, 0.0)):
    c = node.find(tag)
    if c is None:
        return np.array(default, np.float64)
    try:
        return np.array([float(c.get(k, 0.0)) for k in "xyz"], np.float64)
    except ValueError:
        raise InputError(f"<{tag}> needs numbers x, y, z", line=c.line,
                         valid=f'<{tag} x="0" y="0" z="0"/>') from None


def _flag(node, tag):
    c = node.find(tag)
    return c is not None and str(c.get("value", "false")).strip().lower() in ("true", "1")


def _angle_unit(m) -> float:
    """Radians per unit of the movement's ``anglesunits`` (default degrees)."""
    deg = str(m.get("anglesunits", "degrees")).strip().lower().startswith("deg")
    return math.pi / 180.0 if deg else 1.0


def _rot_np(p, p1, p2, th):
    """Host twin of ``_rot_axis``: p turned by the movement angle th about p1 -> p2."""
    u = (p1 - p2) / np.linalg.norm(p2 - p1)
    r = p - p1
    return p1 + r * math.cos(th) + np.cross(u, r) * math.sin(th) + u * (u @ r) * (1 - math.cos(th))


def _blank_seg(oid, kind, t0, t1):
    s = MotionSeg()
    s.obj, s.kind, s.t0, s.t1 = oid, kind, t0, t1
    zero = wp.vec3d(0.0, 0.0, 0.0)
    s.v = s.a = s.ph = s.p1 = s.p2 = s.ref = zero
    s.w = s.al = s.phr = 0.0
    s.r0 = s.r1 = s.axes = s.flags = 0
    s.flash = 0.0
    return s


def _angular_total(kind, s, tau):
    """Angle [rad] turned over a full segment of length tau (rotations and circles)."""
    if kind in (K_ROT, K_CIR):
        return s.w * tau
    if kind in (K_ROTACE, K_CIRACE):
        return s.w * tau + 0.5 * s.al * tau * tau
    return s.w * (math.sin(2 * math.pi * s.al * tau + s.phr) - math.sin(s.phr))


class _Chain:
    """What a chain carries from one movement to the next (``JMotionMovActive``)."""

    def __init__(self):
        self.kind = K_NONE
        self.vel = np.zeros(3)       # lin: velocity at the end [m/s]
        self.w = 0.0                 # ang: angular velocity at the end [rad/s]
        self.phase = np.zeros(3)     # sinlin: phase at the end [rad]
        self.phr = 0.0               # sinang: phase at the end [rad]


def _segment(m, kind, oid, t, t1, tau, chain, refs, tables):
    """One MotionSeg for movement node ``m`` over [t, t1) whose end state (``chain``,
    ``refs``) is the one after local time ``tau`` (0: never ends)."""
    ang = _angle_unit(m)
    s = _blank_seg(oid, kind, t, t1)
    prev = _FAMILY.get(chain.kind)
    new = _Chain()
    new.kind = kind
    if kind == K_RECT:
        s.v = wp.vec3d(*_vec(m, "vel"))
        new.vel = _vec(m, "vel")
    elif kind == K_RECTACE:
        v0 = _vec(m, "velini") if m.find("velini") is not None else \
            (chain.vel if prev == "lin" else np.zeros(3))
        a = _vec(m, "ace")
        s.v, s.a = wp.vec3d(*v0), wp.vec3d(*a)
        new.vel = v0 + a * tau
    elif kind == K_RECTSINU:
        f = _vec(m, "freq")
        ph = _vec(m, "phase") * ang if m.find("phase") is not None else \
            (chain.phase if prev == "sinlin" else np.zeros(3))
        s.v, s.a, s.ph = wp.vec3d(*_vec(m, "ampl")), wp.vec3d(*f), wp.vec3d(*ph)
        new.phase = ph + 2 * math.pi * f * tau
    elif kind in _ANGULAR:
        p1, p2 = _vec(m, "axisp1"), _vec(m, "axisp2", (0.0, 0.0, 1.0))
        if np.allclose(p1, p2):
            raise InputError("rotation axis points coincide", line=m.line,
                             valid="axisp1 and axisp2 must differ")
        s.p1, s.p2 = wp.vec3d(*p1), wp.vec3d(*p2)
        if kind in (K_ROT, K_CIR):
            s.w = mf.child_number(m, "vel", "ang", 0.0) * ang
            new.w = s.w
        elif kind in (K_ROTACE, K_CIRACE):
            w0 = mf.child_number(m, "velini", "ang", None)
            s.w = (chain.w if prev == "ang" else 0.0) if w0 is None else w0 * ang
            s.al = mf.child_number(m, "ace", "ang", 0.0) * ang
            new.w = s.w + s.al * tau
        else:
            s.w = mf.child_number(m, "ampl", "v", 0.0) * ang
            s.al = mf.child_number(m, "freq", "v", 0.0)
            p = mf.child_number(m, "phase", "v", None)
            s.phr = (chain.phr if prev == "sinang" else 0.0) if p is None else p * ang
            new.phr = s.phr + 2 * math.pi * s.al * tau
        if kind in (K_CIR, K_CIRACE, K_CIRSINU):
            if m.find("ref") is None:
                raise InputError(f"<{m.tag}> has no <ref x y z>", line=m.line,
                                 valid="the point that circles the axis")
            # each movement circles its own ref point (measured with DualSPHysics 5.4: a
            # circle after another starts from its own <ref>), carried on when the chain
            # comes back to the same movement
            key = id(m)
            r = refs.get(key, _vec(m, "ref"))
            s.ref = wp.vec3d(*r)
            if math.isfinite(t1):
                refs[key] = _rot_np(r, p1, p2, _angular_total(kind, s, tau))
    elif kind in (K_RECTFILE, K_ROTFILE, K_ROTADVFILE, K_PATHFILE):
        r0, r1, mask = tables.add(m, ang)
        s.r0, s.r1, s.v = r0, r1, wp.vec3d(*mask)
        if kind == K_ROTFILE:
            p1, p2 = _vec(m, "axisp1"), _vec(m, "axisp2", (0.0, 0.0, 1.0))
            if np.allclose(p1, p2):
                raise InputError("rotation axis points coincide", line=m.line,
                                 valid="axisp1 and axisp2 must differ")
            s.p1, s.p2 = wp.vec3d(*p1), wp.vec3d(*p2)
        elif kind in (K_ROTADVFILE, K_PATHFILE):
            s.p1 = wp.vec3d(*_vec(m, "center"))
            ax = m.find("axes")
            s.axes = mf.axes_code(ax.get("value") if ax is not None else "XYZ",
                                  ax.line if ax is not None else m.line)
            s.flags = (1 if _flag(m, "intrinsic") else 0) | \
                (2 if kind == K_PATHFILE and _flag(m, "movecenter") else 0)
    chain.__dict__.update(new.__dict__)
    return s


def _unroll(obj, oid, moves, begin, tmax, tables, refs):
    """The segments of one chain started by ``begin`` (None: the first movement at 0)."""
    segs = []
    if begin is not None:
        try:
            cur = int(float(begin.get("mov")))
            t = float(begin.get("start", 0.0))
            finish = float(begin.get("finish", math.inf))
        except (TypeError, ValueError):
            raise InputError("<begin> needs mov (a movement id) and numbers start/finish",
                             line=begin.line, valid='<begin mov="1" start="0"/>') from None
        if finish < 0:
            finish = math.inf
    else:
        cur = next(iter(moves)) if moves else None
        t, finish = 0.0, math.inf
    chain = _Chain()
    while cur is not None and t < min(tmax, finish) and len(segs) < 200000:
        if cur not in moves:
            raise InputError(f"motion id {cur} not defined", line=obj.line,
                             valid="ids: " + ", ".join(map(str, sorted(moves))))
        m = moves[cur]
        try:
            dur = float(m.get("duration")) if m.get("duration") is not None else math.inf
        except ValueError:
            raise InputError(f"<{m.tag} duration='{m.get('duration')}'> is not a number",
                             line=m.line, valid='duration="1.5" (s; negative: at once)') from None
        if dur < 0:         # JMotionMovActive's Flash: the movement of |duration| at once
            seg = _segment(m, KINDS[m.tag], oid, t, t, -dur, chain, refs, tables)
            seg.flash = -dur
            t1 = t
        else:
            t1 = min(t + dur, finish)
            seg = _segment(m, KINDS[m.tag], oid, t, t1, t1 - t if math.isfinite(t1) else 0.0,
                           chain, refs, tables)
        segs.append(seg)
        nxt = m.get("next")
        cur = int(float(nxt)) if nxt is not None else None
        if not math.isfinite(t1):
            break
        t = t1
    if len(segs) >= 200000 and cur is not None and t < min(tmax, finish):
        raise InputError(f"the movements of this object chain more than 200000 times before "
                         f"TimeMax (reached t = {t:.6g} s)", line=obj.line,
                         valid="movements of positive duration, or a chain that ends")
    return segs


def parse_motion(node, mk_blocks, tmax: float, folder: str = "") -> MotionTable:
    """The motion of a ``<motion>`` XmlNode for the moving mk blocks; data files are looked
    for in ``folder`` (the case's folder)."""
    mk_to_obj = np.full(65536, -1, np.int32)
    table = MotionTable([], mk_to_obj, 0)
    if node is None:
        return table
    tables = mf.FileTables(folder)
    seen_refs = {}

    def walk(obj, parent):
        oid = table.nobj
        table.nobj += 1
        table.parent.append(parent)
        moves = {}
        for c in obj.children:
            if c.tag in ("begin",) + OBJECT_TAGS:
                continue
            if c.tag not in KINDS:
                raise InputError(f"movement <{c.tag}> is not known", line=c.line,
                                 valid="movements: " + ", ".join(sorted(KINDS)))
            for k in c.children:
                if k.tag not in _CHILDREN[KINDS[c.tag]]:
                    raise InputError(f"<{c.tag}><{k.tag}> is not known", line=k.line,
                                     valid=f"<{c.tag}> takes " + (", ".join(
                                         sorted(_CHILDREN[KINDS[c.tag]])) or "no elements"))
            try:
                moves[int(float(c.get("id")))] = c
            except (TypeError, ValueError):
                raise InputError(f"<{c.tag}> needs a numeric id", line=c.line,
                                 valid='id="1"') from None
        if obj.tag == "objreal":
            try:
                ref = int(float(obj.get("ref")))
            except (TypeError, ValueError):
                raise InputError(f"<objreal ref='{obj.get('ref')}'> is not a number",
                                 line=obj.line, valid='ref="mkbound"') from None
            if ref in seen_refs:
                raise InputError(f"mkbound {ref} has two <objreal> (lines {seen_refs[ref]} "
                                 f"and {obj.line})", line=obj.line, valid="one object per ref")
            seen_refs[ref] = obj.line
            blocks = [b for b in mk_blocks if b.mkbound == ref]
            if not blocks:
                raise InputError(f"<objreal ref={ref}> names no boundary block", line=obj.line,
                                 valid="ref is the mkbound of a moving boundary")
            for b in blocks:
                if int(b.type) != 1:
                    raise InputError(f"<objreal ref={ref}>: mkbound {ref} is not a moving "
                                     "boundary", line=obj.line,
                                     valid="rewrite the case with gencase")
                mk_to_obj[b.mk] = oid
        for m in moves.values():      # every file is read, reached within TimeMax or not
            if KINDS[m.tag] in (K_RECTFILE, K_ROTFILE, K_ROTADVFILE, K_PATHFILE):
                tables.add(m, _angle_unit(m))
        refs = {}
        begins = obj.findall("begin") or [None]
        for b in begins:
            table.segments += _unroll(obj, oid, moves, b, tmax, tables, refs)
        for c in obj.children:
            if c.tag in OBJECT_TAGS:
                walk(c, oid)

    for obj in node.children:
        if obj.tag in OBJECT_TAGS:
            walk(obj, -1)
        else:
            raise InputError(f"<{obj.tag}> in <motion> is not known", line=obj.line,
                             valid="<objreal ref=...> or <obj>")
    if tables.n:
        table.times = np.concatenate(tables.times)
        table.values = np.concatenate(tables.values)
        table.angles = np.concatenate(tables.angles)
    return table


# ------------------------------------------------------------------ device side
TWO_PI = 2.0 * math.pi


@wp.func
def _rot_axis(p1: wp.vec3d, p2: wp.vec3d, th: wp.float64) -> wp.mat33d:
    """Rotation matrix of a movement angle th [rad] about the axis p1 -> p2: DualSPHysics
    turns by th clockwise seen from p2 towards p1, i.e. by -th in the right-handed sense
    about u = (p2 - p1)/|p2 - p1| (Rodrigues with -th)."""
    u = wp.normalize(p2 - p1)
    c = wp.cos(th)
    s = -wp.sin(th)
    k = wp.mat33d(wp.float64(0.0), -u[2], u[1], u[2], wp.float64(0.0), -u[0], -u[1], u[0],
                  wp.float64(0.0))
    return wp.identity(n=3, dtype=wp.float64) + k * s + (k * k) * (wp.float64(1.0) - c)


@wp.func
def _rotate(p: wp.vec3d, p1: wp.vec3d, p2: wp.vec3d, th: wp.float64) -> wp.vec3d:
    """p turned by th [rad] right-handed about p1 -> p2 (the wave paddles' flap sense)."""
    return p1 + _rot_axis(p1, p2, -th) * (p - p1)


@wp.func
def _theta(s: MotionSeg, tau: wp.float64, times: wp.array(dtype=wp.float64),
           angles: wp.array(dtype=wp.vec3d)) -> wp.float64:
    """Angle [rad] of a rotation or circular segment at local time tau (up to a constant)."""
    if s.kind == 3 or s.kind == 7:
        return s.w * tau
    if s.kind == 4 or s.kind == 8:
        return s.w * tau + wp.float64(0.5) * s.al * tau * tau
    if s.kind == 6 or s.kind == 9:
        return s.w * wp.sin(wp.float64(TWO_PI) * s.al * tau + s.phr)
    if s.kind == 11:
        return mf.table_value(times, angles, s.r0, s.r1, tau + times[s.r0])[0]
    return wp.float64(0.0)


@wp.func
def _theta_rate(s: MotionSeg, tau: wp.float64, times: wp.array(dtype=wp.float64),
                angles: wp.array(dtype=wp.vec3d)) -> wp.float64:
    if s.kind == 3 or s.kind == 7:
        return s.w
    if s.kind == 4 or s.kind == 8:
        return s.w + s.al * tau
    if s.kind == 6 or s.kind == 9:
        tp = wp.float64(TWO_PI)
        return s.w * tp * s.al * wp.cos(tp * s.al * tau + s.phr)
    if s.kind == 11:
        return mf.table_rate(times, angles, s.r0, s.r1, tau + times[s.r0])[0]
    return wp.float64(0.0)


@wp.func
def _lin_pos(s: MotionSeg, tau: wp.float64, times: wp.array(dtype=wp.float64),
             values: wp.array(dtype=wp.vec3d), angles: wp.array(dtype=wp.vec3d)) -> wp.vec3d:
    """Translation of a translating segment at local time tau (up to a constant)."""
    if s.kind == 1:
        return s.v * tau
    if s.kind == 2:
        return s.v * tau + s.a * (wp.float64(0.5) * tau * tau)
    if s.kind == 5:
        tp = wp.float64(TWO_PI)
        return wp.vec3d(s.v[0] * wp.sin(tp * s.a[0] * tau + s.ph[0]),
                        s.v[1] * wp.sin(tp * s.a[1] * tau + s.ph[1]),
                        s.v[2] * wp.sin(tp * s.a[2] * tau + s.ph[2]))
    if s.kind == 7 or s.kind == 8 or s.kind == 9:
        th = _theta(s, tau, times, angles) - _theta(s, wp.float64(0.0), times, angles)
        return _rot_axis(s.p1, s.p2, th) * (s.ref - s.p1) + s.p1
    if s.kind == 10:
        return wp.cw_mul(mf.table_value(times, values, s.r0, s.r1, tau + times[s.r0]), s.v)
    return wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))


@wp.func
def _lin_vel(s: MotionSeg, tau: wp.float64, times: wp.array(dtype=wp.float64),
             values: wp.array(dtype=wp.vec3d), angles: wp.array(dtype=wp.vec3d)) -> wp.vec3d:
    if s.kind == 1:
        return s.v
    if s.kind == 2:
        return s.v + s.a * tau
    if s.kind == 5:
        tp = wp.float64(TWO_PI)
        return wp.vec3d(s.v[0] * tp * s.a[0] * wp.cos(tp * s.a[0] * tau + s.ph[0]),
                        s.v[1] * tp * s.a[1] * wp.cos(tp * s.a[1] * tau + s.ph[1]),
                        s.v[2] * tp * s.a[2] * wp.cos(tp * s.a[2] * tau + s.ph[2]))
    if s.kind == 7 or s.kind == 8 or s.kind == 9:
        u = wp.normalize(s.p1 - s.p2)      # the sense of _rot_axis
        r = _lin_pos(s, tau, times, values, angles)
        return wp.cross(u * _theta_rate(s, tau, times, angles), r - s.p1)
    if s.kind == 10:
        return wp.cw_mul(mf.table_rate(times, values, s.r0, s.r1, tau + times[s.r0]), s.v)
    return wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))


@wp.func
def _is_rotation(kind: int) -> bool:
    return kind == 3 or kind == 4 or kind == 6 or kind == 11


@wp.func
def _euler_at(s: MotionSeg, tau: wp.float64, times: wp.array(dtype=wp.float64),
              angles: wp.array(dtype=wp.vec3d)) -> wp.mat33d:
    return mf.euler_matrix(mf.table_value(times, angles, s.r0, s.r1, tau + times[s.r0]),
                           s.axes, s.flags & 1)


@wp.func
def _path_d(s: MotionSeg, tau: wp.float64, times: wp.array(dtype=wp.float64),
            values: wp.array(dtype=wp.vec3d)) -> wp.vec3d:
    t0 = times[s.r0]
    return mf.table_value(times, values, s.r0, s.r1, tau + t0) - values[s.r0]


@wp.struct
class Rigid:
    """x -> R x + T (R rotation, T translation [m])."""

    R: wp.mat33d
    T: wp.vec3d


@wp.func
def _identity() -> Rigid:
    g = Rigid()
    g.R = wp.identity(n=3, dtype=wp.float64)
    g.T = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))
    return g


@wp.func
def _then(a: Rigid, b: Rigid) -> Rigid:
    """a, then b."""
    g = Rigid()
    g.R = b.R * a.R
    g.T = b.R * a.T + b.T
    return g


@wp.func
def _seg_increment(s: MotionSeg, ta: wp.float64, te: wp.float64,
                   times: wp.array(dtype=wp.float64), values: wp.array(dtype=wp.vec3d),
                   angles: wp.array(dtype=wp.vec3d)) -> Rigid:
    """The rigid motion of segment s from local time ta to te (its axes as the XML gives them)."""
    g = _identity()
    if _is_rotation(s.kind):
        g.R = _rot_axis(s.p1, s.p2, _theta(s, te, times, angles) - _theta(s, ta, times, angles))
        g.T = s.p1 - g.R * s.p1
    elif s.kind == 12 or s.kind == 13:
        ee = _euler_at(s, te, times, angles)
        g.R = ee * wp.transpose(_euler_at(s, ta, times, angles))
        c = s.p1
        g.T = c - g.R * c
        if s.kind == 13:
            da = _path_d(s, ta, times, values)
            de = _path_d(s, te, times, values)
            if (s.flags & 2) != 0:      # the centre moves with the path
                g.T = c + de - g.R * (c + da)
            else:                       # translated, then turned about the fixed centre
                g.T = g.T + g.R * (de - da)
    elif s.kind != 0:
        g.T = _lin_pos(s, te, times, values, angles) - _lin_pos(s, ta, times, values, angles)
    return g


@wp.struct
class Twist:
    """A rigid velocity field v(x) = w x x + v0 (w [rad/s], v0 [m/s])."""

    w: wp.vec3d
    v0: wp.vec3d


@wp.func
def _seg_velocity(s: MotionSeg, tau: wp.float64, times: wp.array(dtype=wp.float64),
                  values: wp.array(dtype=wp.vec3d), angles: wp.array(dtype=wp.vec3d)) -> Twist:
    """Velocity field of segment s at local time tau (its axes as the XML gives them)."""
    g = Twist()
    g.w = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))
    g.v0 = g.w
    if _is_rotation(s.kind):
        g.w = wp.normalize(s.p1 - s.p2) * _theta_rate(s, tau, times, angles)
        g.v0 = -wp.cross(g.w, s.p1)
    elif s.kind == 12 or s.kind == 13:
        t = tau + times[s.r0]
        ang = mf.table_value(times, angles, s.r0, s.r1, t)
        rate = mf.table_rate(times, angles, s.r0, s.r1, t)
        g.w = mf.euler_omega(ang, rate, s.axes, s.flags & 1)
        c = s.p1
        g.v0 = -wp.cross(g.w, c)
        if s.kind == 13:
            dv = mf.table_rate(times, values, s.r0, s.r1, t)
            if (s.flags & 2) != 0:
                g.v0 = dv - wp.cross(g.w, c + _path_d(s, tau, times, values))
            else:
                g.v0 = dv - wp.cross(g.w, c)
    elif s.kind != 0:
        g.v0 = _lin_vel(s, tau, times, values, angles)
    return g


@wp.func
def _world_frame(kind: int) -> bool:
    """Translations (mvrect*, mvrectsinu, mvrectfile) of a nested object are made along the
    world axes; everything else turns about axes, points and centres carried by the parent."""
    return kind == 1 or kind == 2 or kind == 5 or kind == 10


@wp.func
def _carried(a: Rigid, g: Rigid) -> Rigid:
    """g with its geometry carried by a: a g a^-1."""
    c = Rigid()
    c.R = a.R * g.R * wp.transpose(a.R)
    c.T = a.R * g.T + a.T - c.R * a.T
    return c


@wp.kernel
def motion_objects(segs: wp.array(dtype=MotionSeg), obj_first: wp.array(dtype=wp.int32),
                   obj_count: wp.array(dtype=wp.int32), parent: wp.array(dtype=wp.int32),
                   nobj: int, tctl: wp.array(dtype=wp.float64), ictl: wp.array(dtype=wp.int32),
                   times: wp.array(dtype=wp.float64), values: wp.array(dtype=wp.vec3d),
                   angles: wp.array(dtype=wp.vec3d), world: wp.array(dtype=Rigid),
                   step: wp.array(dtype=Rigid), twist: wp.array(dtype=Twist)):
    """One thread, objects parents first: the step over [t, t+dt] = the parent's step, then
    the object's own increments (their axes carried by the parent's transform at t + dt),
    W <- step W, and the world velocity field at t + dt (the parent's plus the own one)."""
    if ictl[1] != 0:
        return
    t = tctl[0]
    tb = t + tctl[1]
    for o in range(nobj):
        p = parent[o]
        a = _identity()
        st = _identity()
        tw = Twist()
        tw.w = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))
        tw.v0 = tw.w
        if p >= 0:
            a = world[p]
            st = step[p]
            tw = twist[p]
        for k in range(obj_first[o], obj_first[o] + obj_count[o]):
            s = segs[k]
            ta = wp.max(t, s.t0)
            te = wp.min(tb, s.t1)
            g = _identity()
            moved = False
            if s.flash > wp.float64(0.0):
                if t <= s.t0 and s.t0 < tb:
                    g = _seg_increment(s, wp.float64(0.0), s.flash, times, values, angles)
                    moved = True
            elif te > ta:
                g = _seg_increment(s, ta - s.t0, te - s.t0, times, values, angles)
                moved = True
            if moved:
                if p >= 0 and not _world_frame(s.kind):
                    g = _carried(a, g)
                st = _then(st, g)
            if tb >= s.t0 and tb < s.t1:
                sv = _seg_velocity(s, tb - s.t0, times, values, angles)
                if p >= 0 and not _world_frame(s.kind):
                    w = a.R * sv.w
                    sv.v0 = a.R * sv.v0 - wp.cross(w, a.T)
                    sv.w = w
                tw.w = tw.w + sv.w
                tw.v0 = tw.v0 + sv.v0
        world[o] = _then(world[o], st)
        step[o] = st
        twist[o] = tw


@wp.kernel
def apply_motion(step: wp.array(dtype=Rigid), twist: wp.array(dtype=Twist),
                 mk_to_obj: wp.array(dtype=wp.int32), ictl: wp.array(dtype=wp.int32),
                 pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                 ptype: wp.array(dtype=wp.uint8), mk: wp.array(dtype=wp.uint16)):
    """Moves type-1 particles by their object's step and gives them its velocity."""
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0]:
        return
    if ptype[i] != wp.uint8(1):
        return
    o = mk_to_obj[int(mk[i])]
    if o < 0:
        vel[i] = wp.vec3(0.0, 0.0, 0.0)
        return
    st = step[o]
    p = st.R * pos[i] + st.T
    pos[i] = p
    tw = twist[o]
    vel[i] = wp.vec3(wp.cross(tw.w, p) + tw.v0)


STATE_KEYS = ("world",)


class Motion:
    """Device tables and state of a case's motion; ``launch`` moves the moving particles."""

    def __init__(self, table: MotionTable, device):
        self.table = table
        self.device = device
        dev = device
        segs = sorted(table.segments, key=lambda s: (s.obj, s.t0))
        n = max(table.nobj, 1)
        first = np.zeros(n, np.int32)
        count = np.zeros(n, np.int32)
        for k, s in enumerate(segs):
            if count[s.obj] == 0:
                first[s.obj] = k
            count[s.obj] += 1
        if not segs:
            segs = [_blank_seg(0, K_NONE, 0.0, 0.0)]
        parent = np.full(n, -1, np.int32)
        parent[:len(table.parent)] = table.parent
        self.segs = wp.array(segs, dtype=MotionSeg, device=dev)
        self.first = wp.array(first, dtype=wp.int32, device=dev)
        self.count = wp.array(count, dtype=wp.int32, device=dev)
        self.parent = wp.array(parent, dtype=wp.int32, device=dev)
        self.mk_to_obj = wp.array(table.mk_to_obj, dtype=wp.int32, device=dev)
        self.times = wp.array(np.asarray(table.times, np.float64), dtype=wp.float64, device=dev)
        self.values = wp.array(np.asarray(table.values, np.float64).reshape(-1, 3),
                               dtype=wp.vec3d, device=dev)
        self.angles = wp.array(np.asarray(table.angles, np.float64).reshape(-1, 3),
                               dtype=wp.vec3d, device=dev)
        ident = Rigid()
        ident.R = wp.mat33d(np.eye(3))
        ident.T = wp.vec3d(0.0, 0.0, 0.0)
        self.world = wp.array([ident] * n, dtype=Rigid, device=dev)
        self.step = wp.array([ident] * n, dtype=Rigid, device=dev)
        self.twist = wp.zeros(n, dtype=Twist, device=dev)

    def launch(self, capacity, tctl, ictl, pos, vel, ptype, mk):
        wp.launch(motion_objects, dim=1,
                  inputs=[self.segs, self.first, self.count, self.parent, self.table.nobj,
                          tctl, ictl, self.times, self.values, self.angles, self.world,
                          self.step, self.twist], device=self.device)
        wp.launch(apply_motion, dim=capacity,
                  inputs=[self.step, self.twist, self.mk_to_obj, ictl, pos, vel, ptype, mk],
                  device=self.device)

    def state(self) -> dict:
        """The objects' transforms as float64 arrays (nobj, 12): R row-major, then T."""
        out = {}
        for key in STATE_KEYS:
            a = getattr(self, key).numpy()
            out[key] = np.concatenate([np.asarray(a["R"]).reshape(-1, 9),
                                       np.asarray(a["T"]).reshape(-1, 3)], axis=1)
        return out

    def restore(self, state: dict):
        for key in STATE_KEYS:
            arr = np.asarray(state[key], np.float64).reshape(-1, 12)
            items = []
            for row in arr:
                g = Rigid()
                g.R = wp.mat33d(row[:9].reshape(3, 3))
                g.T = wp.vec3d(*row[9:])
                items.append(g)
            getattr(self, key).assign(wp.array(items, dtype=Rigid, device=self.device))
