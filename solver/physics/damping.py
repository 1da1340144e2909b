"""Damping zones: the velocity of the fluid is reduced progressively beyond a plane
(``<special><damping><dampingzone>``, DualSPHysics ``JDsDamping``; _FmtXML_Damping.xml;
Altomare et al. 2017, Coastal Eng. 127, 37-54, section 2.3, after Altomare et al. 2015,
Coastal Eng. 96, 1-12).

A zone is given by ``limitmin`` (where the reduction starts) and ``limitmax`` (where it is
largest): the plane through limitmin normal to n = (limitmax - limitmin)/L, L = |limitmax -
limitmin|.  For a fluid particle at signed distance s = n . (x - limitmin) with
0 < s <= L + ``overlimit`` (and, with ``<domain>``, inside its prism: zmin <= z <= zmax and
inside the quadrilateral of its four points in plan view), after each step of length dt
    f = min(s / L, 1),    beta = dt f^2 ``redumax``
    v_i <- max(1 - beta c_i, 0) v_i,   c = ``factorxyz``
(applied after the particle update of the step, before the motion of the boundaries, as
DualSPHysics's RunDamping).  Units: m, s; redumax in 1/s.
Not supported (exit 2): ``<dampingbox>`` and ``<dampingcylinder>``.
"""

from __future__ import annotations

import math

import numpy as np
import warp as wp

from ..errors import InputError
from .wave_paddle import is_active, value, vector


@wp.struct
class DampingZone:
    origin: wp.vec3d       # limitmin, m
    normal: wp.vec3d       # unit vector towards limitmax
    length: wp.float64     # L, m
    over: wp.float64       # overlimit, m
    redumax: wp.float64    # 1/s
    factor: wp.vec3d       # factorxyz
    use_domain: int
    zmin: wp.float64
    zmax: wp.float64
    planes: wp.mat44d      # rows: (a, b, c, d) of the 4 lateral planes, inside where <= 0


_ZONE_OPTIONS = {"limitmin", "limitmax", "overlimit", "redumax", "factorxyz", "domain"}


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


def parse_damping(node) -> list:
    """The damping zones of a ``<damping>`` XmlNode."""
    if node is None or not is_active(node):
        return []
    zones = []
    for c in node.children:
        if c.tag.startswith("_") or not is_active(c):
            continue
        if c.tag in ("dampingbox", "dampingcylinder"):
            raise InputError(f"<damping><{c.tag}> is not supported", line=c.line,
                             valid="<dampingzone> (a plane zone)")
        if c.tag != "dampingzone":
            raise InputError(f"<damping><{c.tag}> is not a known damping zone", line=c.line,
                             valid="<dampingzone>")
        for o in c.children:
            if not o.tag.startswith("_") and o.tag not in _ZONE_OPTIONS:
                raise InputError(f"<dampingzone><{o.tag}> is not a known option", line=o.line,
                                 valid="options: " + ", ".join(sorted(_ZONE_OPTIONS)))
        lo, hi = vector(c, "limitmin"), vector(c, "limitmax")
        length = float(np.linalg.norm(hi - lo))
        if not length > 0:
            raise InputError("<dampingzone>: limitmin and limitmax coincide", line=c.line,
                             valid="two distinct points")
        z = DampingZone()
        z.origin = wp.vec3d(*lo)
        z.normal = wp.vec3d(*((hi - lo) / length))
        # DualSPHysics keeps the limits in float32
        z.length = float(np.float32(length))
        z.over = float(np.float32(value(c, "overlimit", what="the reach beyond limitmax in m")))
        z.redumax = float(np.float32(value(c, "redumax", default=10.0)))
        z.factor = wp.vec3d(*[float(np.float32(value(c, "factorxyz", k, 1.0))) for k in "xyz"])
        dom = c.find("domain")
        z.use_domain = 0
        z.zmin = z.zmax = 0.0
        z.planes = wp.mat44d(*([0.0] * 16))
        if dom is not None:
            z.use_domain = 1
            z.zmin = value(c, "domain", "zmin")
            z.zmax = value(c, "domain", "zmax")
            corners = [(value(dom, f"point{i}", "x"), value(dom, f"point{i}", "y"))
                       for i in range(1, 5)]
            z.planes = wp.mat44d(*[v for row in _lateral_planes(corners) for v in row])
        zones.append(z)
    return zones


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
        s = wp.dot(z.normal, x - z.origin)
        if s > wp.float64(0.0) and s <= z.length + z.over:
            inside = True
            if z.use_domain != 0:
                inside = x[2] >= z.zmin and x[2] <= z.zmax
                for j in range(4):
                    if z.planes[j, 0] * x[0] + z.planes[j, 1] * x[1] + z.planes[j, 3] > wp.float64(0.0):
                        inside = False
            if inside:
                f = wp.min(s / z.length, wp.float64(1.0))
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
        lines = []
        for k, z in enumerate(self.zones):
            o = np.array([float(v) for v in z.origin])
            n = np.array([float(v) for v in z.normal])
            hi = o + n * z.length
            lines.append(f"Damping zone_{k} (plane): limits ({o[0]:g},{o[1]:g},{o[2]:g})-"
                         f"({hi[0]:g},{hi[1]:g},{hi[2]:g}) overlimit {z.over:g} m, redumax "
                         f"{z.redumax:g} 1/s, factorxyz ({float(z.factor[0]):g},{float(z.factor[1]):g},"
                         f"{float(z.factor[2]):g})" + (", in a <domain>" if z.use_domain else ""))
        return lines
