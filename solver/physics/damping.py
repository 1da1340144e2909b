"""Damping zones: the velocity of the fluid is reduced progressively beyond a plane, outside a
box or away from an axis (``<special><damping>``: ``<dampingzone>``, ``<dampingbox>``,
``<dampingcylinder>``; DualSPHysics ``JDsDamping``; _FmtXML_Damping.xml; Altomare et al. 2017,
Coastal Eng. 127, 37-54, section 2.3, after Altomare et al. 2015, Coastal Eng. 96, 1-12).

After each step of length dt (after the particle update, before the motion of the boundaries,
as DualSPHysics's RunDamping) a fluid particle with damping fraction f in the zone gets
    beta = dt f^2 ``redumax``,    v_i <- max(1 - beta c_i, 0) v_i,   c = ``factorxyz``.
Plane zone: through ``limitmin`` normal to n = (limitmax - limitmin)/L, L = |limitmax -
limitmin|; at s = n . (x - limitmin), 0 < s <= L + ``overlimit`` (and, with ``<domain>``,
zmin <= z <= zmax inside the quadrilateral of its four points in plan view), f = min(s/L, 1).
Box zone: free inside the box ``limitmin`` (pointini..pointend), damped out to the box
``limitmax`` grown by ``overlimit``; between the two boxes f = the largest of the distances
past the inner box over the gap in each active direction (``directions``: all, top, bottom,
left, right, front, back, with -name to remove one), f = 1 beyond the outer box.
Cylinder zone: radial distance r from the axis ``point1``-``point2``; s = r - R_min,
0 < s <= (R_max - R_min) + overlimit, f = min(s/(R_max - R_min), 1).
Units: m, s; redumax in 1/s.
"""

from __future__ import annotations

import math

import numpy as np
import warp as wp

from ..errors import InputError
from .wave_paddle import is_active, value, vector


PLANE, BOX, CYLINDER = 0, 1, 2


@wp.struct
class DampingZone:
    kind: int              # PLANE, BOX or CYLINDER
    origin: wp.vec3d       # plane: limitmin; cylinder: point1 (m)
    normal: wp.vec3d       # plane: unit vector towards limitmax; cylinder: unit axis
    length: wp.float64     # plane: L; cylinder: R_max - R_min (m)
    rmin: wp.float64       # cylinder: R_min (m)
    box_min1: wp.vec3d     # box: inner (free) box, m
    box_min2: wp.vec3d
    box_max1: wp.vec3d     # box: outer box (inactive directions collapsed onto the inner)
    box_max2: wp.vec3d
    box_over1: wp.vec3d    # box: outer box grown by overlimit
    box_over2: wp.vec3d
    gap1: wp.vec3d         # box: gaps below / above the inner box (0: no damping that way)
    gap2: wp.vec3d
    over: wp.float64       # overlimit, m
    redumax: wp.float64    # 1/s
    factor: wp.vec3d       # factorxyz
    use_domain: int
    zmin: wp.float64
    zmax: wp.float64
    planes: wp.mat44d      # rows: (a, b, c, d) of the 4 lateral planes, inside where <= 0


_OPTIONS = {"dampingzone": {"limitmin", "limitmax", "overlimit", "redumax", "factorxyz",
                            "domain"},
            "dampingbox": {"limitmin", "limitmax", "overlimit", "redumax", "factorxyz",
                           "directions"},
            "dampingcylinder": {"point1", "point2", "limitmin", "limitmax", "overlimit",
                                "redumax", "factorxyz"}}
# direction -> (axis, side): side 1 below the box (gap1), 2 above it (gap2)
_DIRECTIONS = {"left": (0, 1), "right": (0, 2), "front": (1, 1), "back": (1, 2),
               "bottom": (2, 1), "top": (2, 2)}
_ZERO3 = (0.0, 0.0, 0.0)


def _lateral_planes(points):
    """The four vertical planes (a, b, 0, d) through consecutive corners of a quadrilateral,
    the corners sorted by their angle about the first, oriented so that inside is <= 0."""
    pts = [np.asarray(p, np.float64) for p in points]
    ang = [math.degrees(math.atan2(pts[0][1] - p[1], pts[0][0] - p[0])) % 360.0 for p in pts[1:]]
    order = [0] + [1 + i for i in np.argsort(ang, kind="stable")]
    pts = [pts[i] for i in order]
    centre = np.mean(pts, axis=0)
    rows = []
    for i in range(4):
        a, b = pts[i], pts[(i + 1) % 4]
        nx, ny = b[1] - a[1], -(b[0] - a[0])
        d = -(nx * a[0] + ny * a[1])
        if nx * centre[0] + ny * centre[1] + d > 0:
            nx, ny, d = -nx, -ny, -d
        rows.append((nx, ny, 0.0, d))
    return rows


def _directions(c) -> set:
    d = c.find("directions")
    text = (d.get("value", "all") if d is not None else "all").replace(",", " ").lower().split()
    active = set()
    for word in text or ["all"]:
        add = not word.startswith("-")
        name = word.lstrip("+-")
        if name != "all" and name not in _DIRECTIONS:
            raise InputError(f"<dampingbox><directions>: '{name}' is not a direction", line=d.line,
                             valid="all, top, bottom, left, right, front, back (-name removes)")
        names = set(_DIRECTIONS) if name == "all" else {name}
        active = active | names if add else active - names
    if not active:
        raise InputError("<dampingbox><directions> leaves no direction", line=c.line,
                         valid="at least one of top, bottom, left, right, front, back")
    return active


def _box(c, z, over):
    pts = {}
    for tag in ("limitmin", "limitmax"):
        lim = c.find(tag)
        if lim is None:
            raise InputError(f"<dampingbox> needs <{tag}>", line=c.line,
                             valid=f"<{tag}><pointini .../><pointend .../></{tag}>")
        pts[tag] = (vector(lim, "pointini"), vector(lim, "pointend"))
    (lo1, lo2), (hi1, hi2) = pts["limitmin"], pts["limitmax"]
    if not (np.all(lo1 <= lo2) and np.all(hi1 <= lo1) and np.all(lo2 <= hi2)):
        raise InputError("<dampingbox>: the limitmin box must lie inside the limitmax box",
                         line=c.line, valid="pointini <= pointend, limitmax around limitmin")
    active = _directions(c)
    over1, over2 = hi1 - over, hi2 + over
    gap1, gap2 = lo1 - hi1, hi2 - lo2
    for name, (axis, side) in _DIRECTIONS.items():
        if name not in active:
            if side == 1:
                hi1[axis] = over1[axis] = lo1[axis]
                gap1[axis] = 0.0
            else:
                hi2[axis] = over2[axis] = lo2[axis]
                gap2[axis] = 0.0
    z.box_min1, z.box_min2 = wp.vec3d(*lo1), wp.vec3d(*lo2)
    z.box_max1, z.box_max2 = wp.vec3d(*hi1), wp.vec3d(*hi2)
    z.box_over1, z.box_over2 = wp.vec3d(*over1), wp.vec3d(*over2)
    z.gap1, z.gap2 = wp.vec3d(*np.maximum(gap1, 0.0)), wp.vec3d(*np.maximum(gap2, 0.0))


def _new_zone(kind):
    z = DampingZone()
    z.kind = kind
    z.origin = z.normal = wp.vec3d(*_ZERO3)
    z.length = z.rmin = 0.0
    for name in ("box_min1", "box_min2", "box_max1", "box_max2", "box_over1", "box_over2",
                 "gap1", "gap2"):
        setattr(z, name, wp.vec3d(*_ZERO3))
    z.use_domain = 0
    z.zmin = z.zmax = 0.0
    z.planes = wp.mat44d(*([0.0] * 16))
    return z


def _plane(c, z):
    lo, hi = vector(c, "limitmin"), vector(c, "limitmax")
    length = float(np.linalg.norm(hi - lo))
    if not length > 0:
        raise InputError("<dampingzone>: limitmin and limitmax coincide", line=c.line,
                         valid="two distinct points")
    z.origin = wp.vec3d(*lo)
    z.normal = wp.vec3d(*((hi - lo) / length))
    z.length = float(np.float32(length))     # DualSPHysics keeps the distance in float32
    dom = c.find("domain")
    if dom is not None:
        z.use_domain = 1
        z.zmin = value(c, "domain", "zmin")
        z.zmax = value(c, "domain", "zmax")
        corners = [(value(dom, f"point{i}", "x"), value(dom, f"point{i}", "y"))
                   for i in range(1, 5)]
        z.planes = wp.mat44d(*[v for row in _lateral_planes(corners) for v in row])


def _cylinder(c, z):
    p1, p2 = vector(c, "point1"), vector(c, "point2")
    axis = p2 - p1
    if not np.linalg.norm(axis) > 0:
        raise InputError("<dampingcylinder>: point1 and point2 coincide", line=c.line,
                         valid="two distinct points of the axis")
    rmin = value(c, "limitmin", "radius")
    rmax = value(c, "limitmax", "radius")
    if not rmax > rmin:
        raise InputError(f"<dampingcylinder>: limitmax radius {rmax} is not above limitmin "
                         f"radius {rmin}", line=c.line, valid="limitmin < limitmax")
    z.origin = wp.vec3d(*p1)
    z.normal = wp.vec3d(*(axis / np.linalg.norm(axis)))
    z.rmin = rmin
    z.length = float(np.float32(rmax - rmin))


def parse_damping(node) -> list:
    """The damping zones of a ``<damping>`` XmlNode."""
    if node is None or not is_active(node):
        return []
    zones = []
    kinds = {"dampingzone": PLANE, "dampingbox": BOX, "dampingcylinder": CYLINDER}
    for c in node.children:
        if c.tag.startswith("_") or not is_active(c):
            continue
        if c.tag not in kinds:
            raise InputError(f"<damping><{c.tag}> is not a known damping zone", line=c.line,
                             valid="<dampingzone>, <dampingbox> or <dampingcylinder>")
        for o in c.children:
            if not o.tag.startswith("_") and o.tag not in _OPTIONS[c.tag]:
                raise InputError(f"<{c.tag}><{o.tag}> is not a known option", line=o.line,
                                 valid="options: " + ", ".join(sorted(_OPTIONS[c.tag])))
        z = _new_zone(kinds[c.tag])
        over = float(np.float32(value(c, "overlimit", default=0.0)))
        if over < 0:
            raise InputError(f"<{c.tag}><overlimit value=\"{over}\"> is negative", line=c.line,
                             valid="overlimit >= 0 m")
        z.over = over
        z.redumax = float(np.float32(value(c, "redumax", default=10.0)))
        z.factor = wp.vec3d(*[float(np.float32(value(c, "factorxyz", k, 1.0))) for k in "xyz"])
        {PLANE: _plane, BOX: lambda cc, zz: _box(cc, zz, over), CYLINDER: _cylinder}[z.kind](c, z)
        zones.append(z)
    return zones


@wp.func
def _box_fraction(z: DampingZone, x: wp.vec3d) -> wp.float64:
    """Damping fraction of a box zone (-1: no damping)."""
    one = wp.float64(1.0)
    for a in range(3):
        if x[a] < z.box_over1[a] or x[a] > z.box_over2[a]:
            return wp.float64(-1.0)
    free = True
    for a in range(3):
        if x[a] < z.box_min1[a] or x[a] > z.box_min2[a]:
            free = False
    if free:
        return wp.float64(-1.0)
    inner = True
    for a in range(3):
        if x[a] < z.box_max1[a] or x[a] > z.box_max2[a]:
            inner = False
    if not inner:
        return one
    f = wp.float64(0.0)
    for a in range(3):
        if z.gap2[a] > wp.float64(0.0):
            f = wp.max(f, (x[a] - z.box_min2[a]) / z.gap2[a])
        if z.gap1[a] > wp.float64(0.0):
            f = wp.max(f, (z.box_min1[a] - x[a]) / z.gap1[a])
    return f


@wp.func
def _fraction(z: DampingZone, x: wp.vec3d) -> wp.float64:
    """Damping fraction f of a zone at x (-1: outside the zone)."""
    none = wp.float64(-1.0)
    if z.kind == 1:
        return _box_fraction(z, x)
    r = x - z.origin
    s = wp.dot(z.normal, r)
    if z.kind == 2:
        s = wp.length(r - z.normal * s) - z.rmin
    if s <= wp.float64(0.0) or s > z.length + z.over:
        return none
    if z.kind == 0 and z.use_domain != 0:
        if x[2] < z.zmin or x[2] > z.zmax:
            return none
        for j in range(4):
            if z.planes[j, 0] * x[0] + z.planes[j, 1] * x[1] + z.planes[j, 3] > wp.float64(0.0):
                return none
    return wp.min(s / z.length, wp.float64(1.0))


@wp.kernel
def apply_damping(zones: wp.array(dtype=DampingZone), nzones: int,
                  tctl: wp.array(dtype=wp.float64), ictl: wp.array(dtype=wp.int32),
                  pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                  ptype: wp.array(dtype=wp.uint8)):
    """Reduces the velocity of the fluid particles in the zones after a step of tctl[1]."""
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0] or ptype[i] != wp.uint8(3):
        return
    dt = tctl[1]
    x = pos[i]
    for k in range(nzones):
        z = zones[k]
        f = _fraction(z, x)
        if f >= wp.float64(0.0):
            beta = dt * f * f * z.redumax
            v = vel[i]
            cx = wp.max(wp.float64(1.0) - beta * z.factor[0], wp.float64(0.0))
            cy = wp.max(wp.float64(1.0) - beta * z.factor[1], wp.float64(0.0))
            cz = wp.max(wp.float64(1.0) - beta * z.factor[2], wp.float64(0.0))
            vel[i] = wp.vec3(float(cx * wp.float64(v[0])), float(cy * wp.float64(v[1])),
                             float(cz * wp.float64(v[2])))


class Damping:
    """The damping zones of a case on a device; ``launch`` applies them after a step."""

    def __init__(self, zones: list, device):
        self.zones = zones
        self.device = device
        self.dev = wp.array(zones, dtype=DampingZone, device=device)

    def launch(self, sim):
        wp.launch(apply_damping, dim=sim.capacity,
                  inputs=[self.dev, len(self.zones), sim.tctl, sim.ictl, sim.p.pos, sim.p.vel,
                          sim.p.type], device=self.device)

    def describe(self) -> list:
        names = {PLANE: "plane", BOX: "box", CYLINDER: "cylinder"}
        v = lambda a: "(" + ",".join(f"{float(x):g}" for x in a) + ")"
        lines = []
        for k, z in enumerate(self.zones):
            if z.kind == PLANE:
                where = f"from {v(z.origin)} along {v(z.normal)} over {z.length:g} m"
            elif z.kind == BOX:
                where = (f"free in {v(z.box_min1)}-{v(z.box_min2)}, full at "
                         f"{v(z.box_max1)}-{v(z.box_max2)}")
            else:
                where = f"axis {v(z.origin)} along {v(z.normal)}, radii {z.rmin:g}+{z.length:g} m"
            lines.append(f"Damping zone_{k} ({names[z.kind]}): {where}, overlimit {z.over:g} m, "
                         f"redumax {z.redumax:g} 1/s, factorxyz {v(z.factor)}"
                         + (", in a <domain>" if z.kind == PLANE and z.use_domain else ""))
        return lines
