"""Inlet/outlet geometry: the points of a zone (layer 0), its direction, rotation and box
limit (PHYSICS.md §8.1-8.2; DualSPHysics v5.4 ``JSphInOutPoints``).

:func:`zone_points` builds the points of ``<particles>``, ``<line>``, ``<box>`` or
``<circle>`` (with ``<rotate>``, ``<rotateaxis>``, ``<rotateadv>``) and checks them;
:func:`box_limit` is the zone's axis-aligned box.  Positions in m, float64.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .inout_reader import DIRECTIONS

def rotation_matrix(axis, angle_deg):
    """3x3 right-handed rotation about ``axis`` by ``angle_deg`` degrees (Rodrigues).
    DualSPHysics's ``JMatrix4d::MatrixRot(ang, p1, p2)`` (``<rotate>``, ``<rotateaxis>``) is
    ``rotation_matrix(p2 - p1, -ang)``; its ``MatrixRotX/Y/Z`` (``<rotateadv>``) turn by
    +ang."""
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    t = math.radians(angle_deg)
    c, s = math.cos(t), math.sin(t)
    x, y, z = a
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


AXES = {"X": (1, 0, 0), "Y": (0, 1, 0), "Z": (0, 0, 1)}


def euler_matrix(angles, axes: str, intrinsic: bool):
    """Rotation by three angles about ``axes`` (e.g. 'ZYZ'): intrinsic rotations compose
    R1 R2 R3 (each about the moved axes), extrinsic ones R3 R2 R1 (fixed axes)."""
    mats = [rotation_matrix(AXES[ax], ang) for ax, ang in zip(axes, angles)]
    if intrinsic:
        return mats[0] @ mats[1] @ mats[2]
    return mats[2] @ mats[1] @ mats[0]


def orthonormal_pair(n):
    """Two unit vectors orthogonal to n and to each other (v2, v3 = n x v2)."""
    n = np.asarray(n, dtype=np.float64)
    ref = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    v2 = np.cross(ref, n)
    v2 /= np.linalg.norm(v2)
    v3 = np.cross(n, v2)
    return v2, v3


@dataclass
class Transform:
    """An affine map x -> R (x - c) + c."""

    R: np.ndarray
    centre: np.ndarray
    info: str = ""

    def points(self, p):
        return (p - self.centre) @ self.R.T + self.centre

    def vector(self, v):
        return self.R @ v


def _read_rotation(reader, node, dim, default_centre):
    """The <rotate> (2D) or <rotateaxis>/<rotateadv> (3D) child of ``node``, or None."""
    if dim == 2:
        rot = node.find("rotate")
        if rot is None or not reader.active(rot):
            return None
        extra = set(rot.attrib) - {"angle", "centerx", "centerz", "anglesunits", "comment",
                                   "active"}
        if extra:
            raise reader.error(rot, f"<rotate> attribute '{sorted(extra)[0]}' is not valid",
                               "valid: angle centerx centerz anglesunits")
        ang = reader.number(rot, "angle", default=0.0)
        if ang == 0:
            return None
        ang = _angle_units(reader, rot, ang)
        c = np.array(default_centre, dtype=np.float64)
        if rot.get("centerx") is not None or rot.get("centerz") is not None:
            c = np.array([reader.number(rot, "centerx", 0.0), 0.0,
                          reader.number(rot, "centerz", 0.0)])
        # Axis from (cx,0,cz) to (cx,1,cz): +y.  JMatrix4d::MatrixRot turns by -angle
        # about its axis (clockwise looking along it), as GenCase does.
        return Transform(rotation_matrix((0, 1, 0), -ang), c, f"rotate {ang:g} deg")
    ra, rv = node.find("rotateaxis"), node.find("rotateadv")
    ra = ra if ra is not None and reader.active(ra) else None
    rv = rv if rv is not None and reader.active(rv) else None
    if ra is not None and rv is not None:
        raise reader.error(ra, "only one rotation is valid (<rotateaxis> or <rotateadv>)",
                           "remove one of them")
    if ra is not None:
        ang = reader.number(ra, "angle", default=0.0)
        if ang == 0:
            return None
        ang = _angle_units(reader, ra, ang)
        p1, p2 = ra.find("point1"), ra.find("point2")
        if p1 is None or p2 is None:
            raise reader.error(ra, "<rotateaxis> needs <point1> and <point2>",
                               "two points on the rotation axis")
        a, b = reader.vec3(p1), reader.vec3(p2)
        if np.allclose(a, b):
            raise reader.error(ra, "<rotateaxis> points are equal", "two different points")
        return Transform(rotation_matrix(b - a, -ang), a, f"rotateaxis {ang:g} deg")
    if rv is not None:
        angs = [reader.number(rv, k, default=0.0 if k != "angle1" else None)
                for k in ("angle1", "angle2", "angle3")]
        if not any(angs):
            return None
        angs = [_angle_units(reader, rv, a) for a in angs]
        axes = str(rv.get("axes", "")).strip().upper()
        if len(axes) != 3 or any(a not in AXES for a in axes):
            raise reader.error(rv, f"<rotateadv axes=\"{axes}\"> is invalid",
                               "three of X, Y, Z, e.g. ZYZ or XYZ")
        intrinsic = reader.boolean(rv, "intrinsic", rv.get("intrinsic", "false"))
        cn = rv.find("center")
        c = reader.vec3(cn) if cn is not None else np.zeros(3)
        return Transform(euler_matrix(angs, axes, intrinsic), c, f"rotateadv {angs} {axes}")
    return None


def _angle_units(reader, node, ang):
    units = str(node.get("anglesunits", "degrees")).strip().lower()
    if units == "radians":
        return math.degrees(ang)
    if units != "degrees":
        raise reader.error(node, f"anglesunits=\"{units}\" is not valid", "degrees or radians")
    return ang


def _check_in_plane(reader, node, points, n, dp, dim):
    d = (points - points[0]) @ n
    if np.max(np.abs(d)) > 0.01 * dp:
        what = "line" if dim == 2 else "plane"
        raise reader.error(node, f"all inlet points must be on the same {what} orthogonal to "
                           f"the direction (largest distance {np.max(np.abs(d)):.3g} m)",
                           "points of one face of the fluid, or a direction normal to it")


def box_limit(points, n, dp, layers, dim):
    """Axis-aligned box limit of a zone (JSphInOutPoints::ComputeDomainFromPoints): the
    points' bounding rectangle in the plane enlarged by dp/2, from the plane (dp/2 in front
    of the points) to layers*dp behind them."""
    if dim == 2:
        t = np.array([n[2], 0.0, -n[0]])
        t /= np.linalg.norm(t)
        s = points @ t
        lo, hi = points[np.argmin(s)], points[np.argmax(s)]
        near = [lo + n * dp / 2 - t * dp / 2, hi + n * dp / 2 + t * dp / 2]
        corners = np.array(near + [c - n * dp * (layers + 0.5) for c in near])
    else:
        v2, v3 = orthonormal_pair(n)
        best = None
        centre = points.mean(axis=0)
        rel = points - centre
        for k in range(180):       # minimal-area orientation, every half degree
            R = rotation_matrix(n, k / 2.0)
            a, b = R @ v2, R @ v3
            s2, s3 = rel @ a, rel @ b
            area = (s2.max() - s2.min()) * (s3.max() - s3.min())
            if best is None or area < best[0] - 1e-15:
                best = (area, a, b, s2.min(), s2.max(), s3.min(), s3.max())
        _, a, b, s2lo, s2hi, s3lo, s3hi = best
        s1 = rel @ n
        base = centre + n * (s1.max() + dp / 2)
        corners = []
        for x2 in (s2lo - dp / 2, s2hi + dp / 2):
            for x3 in (s3lo - dp / 2, s3hi + dp / 2):
                c = base + a * x2 + b * x3
                corners += [c, c - n * dp * (layers + 0.5)]
        corners = np.array(corners)
    return corners.min(axis=0), corners.max(axis=0)


def _shape_node(reader, zone_node, dim):
    """The one shape element of ``<zone2d>`` / ``<zone3d>`` (checked against the case)."""
    z2, z3 = zone_node.find("zone2d"), zone_node.find("zone3d")
    z2 = z2 if z2 is not None and reader.active(z2) else None
    z3 = z3 if z3 is not None and reader.active(z3) else None
    if z2 is not None and z3 is not None:
        raise reader.error(z3, "a zone has both <zone2d> and <zone3d>", "keep one")
    znode = z2 if z2 is not None else z3
    if znode is None:
        raise reader.error(zone_node, "<inoutzone> needs <zone2d> or <zone3d>",
                           "add <zone2d> (2-D case) or <zone3d> (3-D case)")
    if dim == 2 and znode.tag != "zone2d":
        raise reader.error(znode, "<zone3d> in a 2-D case", "use <zone2d> with <line> or "
                           "<particles>")
    if dim == 3 and znode.tag == "zone2d":
        raise reader.error(znode, "<zone2d> in a 3-D case", "use <zone3d> with <box>, "
                           "<circle> or <particles>")
    allowed = ("particles", "line") if dim == 2 else ("particles", "box", "circle")
    shapes = reader.children(znode, allowed)
    if len(shapes) != 1:
        raise reader.error(znode, f"<{znode.tag}> needs exactly one shape "
                           f"({len(shapes)} given)", "one of " + ", ".join(allowed))
    return shapes[0]


def _particles_points(reader, sh, geo, dim):
    """``<particles mkfluid direction>``: the GenCase fluid particles of that mkfluid.
    Returns (points, direction, mkfluid)."""
    reader.children(sh, ("direction", "rotate") if dim == 2 else
                    ("direction", "rotateaxis", "rotateadv"))
    mkfluid = reader.number(sh, "mkfluid", kind=int)
    strdir = str(sh.get("direction", "")).strip().lower()
    dnode = sh.find("direction")
    if strdir == "custom":
        if dnode is None:
            raise reader.error(sh, "direction=\"custom\" needs a <direction x y z> element",
                               "add <direction x=\"...\" y=\"...\" z=\"...\"/>")
        n = reader.vec3(dnode, dim=dim)
    elif strdir in DIRECTIONS:
        if dnode is not None:
            raise reader.error(dnode, "<direction> is valid for direction=\"custom\" only",
                               "remove it or write direction=\"custom\"")
        n = np.array(DIRECTIONS[strdir], dtype=np.float64)
    else:
        raise reader.error(sh, f"<particles direction=\"{strdir}\"> is not valid",
                           "left, right, front, back, top, bottom or custom")
    if mkfluid not in geo.mkfluid_to_mk:
        raise reader.error(sh, f"no fluid particles with mkfluid={mkfluid}",
                           "mkfluid values of the case: "
                           + (", ".join(map(str, sorted(geo.mkfluid_to_mk))) or "none"))
    mk = geo.mkfluid_to_mk[mkfluid]
    sel = (geo.mk == mk) & (geo.type == 3)
    points = geo.pos[sel].copy()
    if points.shape[0] == 0:
        raise reader.error(sh, f"mkfluid={mkfluid} has no particles",
                           "draw that face of the fluid with <setmkfluid>")
    return points, n, mkfluid


def _line_points(reader, sh, geo, dp):
    """2-D ``<line>``: points every dp from point to point2 (spacing stretched when the
    remainder exceeds 0.95 dp).  Returns (points, direction, rotation centre)."""
    reader.children(sh, ("point", "point2", "direction", "rotate"))
    p1n, p2n = sh.find("point"), sh.find("point2")
    if p1n is None or p2n is None:
        raise reader.error(sh, "<line> needs <point> and <point2>", "two end points")
    y = float(geo.pos[0, 1]) if geo.pos.size else 0.0
    p1 = np.array([reader.number(p1n, "x"), y, reader.number(p1n, "z")])
    p2 = np.array([reader.number(p2n, "x"), y, reader.number(p2n, "z")])
    dnode = sh.find("direction")
    if dnode is not None:
        n = np.array([reader.number(dnode, "x", 0.0), 0.0, reader.number(dnode, "z", 0.0)])
    else:
        v = p2 - p1
        n = np.array([-v[2], 0.0, v[0]])
    dist = float(np.linalg.norm(p2 - p1))
    npt, spacing = int(dist / dp), dp
    if dist - dp * npt > 0.95 * dp:
        npt += 1
        spacing = dist / npt
    npt += 1
    unit = (p2 - p1) / dist if dist > 0 else np.zeros(3)
    return p1 + np.outer(np.arange(npt), unit * spacing), n, p1


def _box_points(reader, sh, dp):
    """3-D ``<box>`` with one zero size: a plane grid of points every dp (stretched as for
    a line).  Returns (points, direction)."""
    reader.children(sh, ("point", "size", "direction", "rotateaxis", "rotateadv"))
    for t in ("point", "size", "direction"):
        if sh.find(t) is None:
            raise reader.error(sh, f"<box> needs <{t}>", "point, size and direction")
    p0 = reader.vec3(sh.find("point"))
    size = reader.vec3(sh.find("size"))
    if np.all(size != 0):
        raise reader.error(sh.find("size"), "one size of axis must be zero",
                           "a plane box: one of x, y, z is 0")
    if np.any(size < 0):
        raise reader.error(sh.find("size"), "box sizes must not be negative",
                           "sizes >= 0")
    n = reader.vec3(sh.find("direction"))
    counts, steps = [], []
    for s in size:
        k, d = int(s / dp), dp
        if s - dp * k > 0.95 * dp:
            k += 1
            d = s / k
        counts.append(k + 1)
        steps.append(d if s else 0.0)
    iz, iy, ix = np.meshgrid(np.arange(counts[2]), np.arange(counts[1]),
                             np.arange(counts[0]), indexing="ij")
    points = p0 + np.stack([ix.ravel() * steps[0], iy.ravel() * steps[1],
                            iz.ravel() * steps[2]], axis=1)
    return points, n


def _circle_points(reader, sh, dp):
    """3-D ``<circle>``: rings of points every about dp around the centre.  Returns
    (points, direction, radius)."""
    reader.children(sh, ("point", "radius", "direction", "rotateaxis", "rotateadv"))
    for t in ("point", "radius", "direction"):
        if sh.find(t) is None:
            raise reader.error(sh, f"<circle> needs <{t}>", "point, radius and direction")
    p0 = reader.vec3(sh.find("point"))
    radius = reader.number(sh.find("radius"), "v")
    if radius <= 0:
        raise reader.error(sh.find("radius"), "circle radius must be positive", "v > 0")
    n = reader.vec3(sh.find("direction"))
    if np.linalg.norm(n) == 0:
        raise reader.error(sh, "direction vector is null", "a non-zero vector")
    nu = n / np.linalg.norm(n)
    v2, v3 = orthonormal_pair(nu)
    nra = max(1, int((radius + dp * 0.25) / dp))
    pts = []
    for cr in range(nra + 1):
        ra = radius / nra * cr
        nang = max(1, int((2 * math.pi * ra + dp / 2) / dp))
        ang = 2 * math.pi / nang * np.arange(nang)
        pts.append(p0 + np.outer(ra * np.cos(ang), v2) + np.outer(ra * np.sin(ang), v3))
    return np.concatenate(pts), n, radius


def _check_layers_in_domain(reader, sh, points, n, geo, layers):
    """Points and layers must lie inside the domain (JSphInOutPoints::CheckPoints)."""
    dp, dim = geo.dp, geo.dim
    for k in range(layers + 1):
        ps = points - n * dp * k
        out = ~np.all((ps > geo.domain_min - 1e-9) & (ps < geo.domain_max + 1e-9), axis=1)
        if dim == 2:
            out = ~np.all((ps[:, [0, 2]] > geo.domain_min[[0, 2]] - 1e-9) &
                          (ps[:, [0, 2]] < geo.domain_max[[0, 2]] + 1e-9), axis=1)
        if np.any(out):
            bad = ps[np.argmax(out)]
            raise reader.error(sh, f"inlet point ({bad[0]:g},{bad[1]:g},{bad[2]:g}) of layer "
                               f"{k} is outside the domain",
                               f"keep the {layers} layers inside the simulation domain "
                               f"{np.round(geo.domain_min, 6).tolist()}..."
                               f"{np.round(geo.domain_max, 6).tolist()} (the particle box: "
                               "extend the boundaries behind the zone, use fewer layers or a "
                               "smaller dp, or enlarge it with <simulationdomain>)")


def zone_points(reader, zone_node, geo, layers):
    """(shape, points, direction, mkfluid, radius, transform info) of a zone."""
    dim, dp = geo.dim, geo.dp
    sh = _shape_node(reader, zone_node, dim)
    mkfluid = -1
    radius = 0.0
    default_centre = np.zeros(3)
    if sh.tag == "particles":
        points, n, mkfluid = _particles_points(reader, sh, geo, dim)
    elif sh.tag == "line":
        points, n, default_centre = _line_points(reader, sh, geo, dp)
    elif sh.tag == "box":
        points, n = _box_points(reader, sh, dp)
    else:
        points, n, radius = _circle_points(reader, sh, dp)
    norm = float(np.linalg.norm(n))
    if norm == 0:
        raise reader.error(sh, "direction vector is null", "a non-zero direction")
    n = n / norm
    tr = _read_rotation(reader, sh, dim, default_centre)
    info = ""
    if tr is not None:
        p0 = points[0].copy()
        points = tr.points(points)
        n = tr.points(p0 + n) - tr.points(p0)
        n = n / np.linalg.norm(n)
        info = tr.info
    if dim == 2:
        if abs(n[1]) > 1e-12:
            raise reader.error(sh, "direction has a y component in a 2-D case",
                               "a direction in the x-z plane")
        n[1] = 0.0
        n /= np.linalg.norm(n)
    _check_in_plane(reader, sh, points, n, dp, dim)
    _check_layers_in_domain(reader, sh, points, n, geo, layers)
    return sh.tag, points, n, mkfluid, radius, info


def pairs_within(a: np.ndarray, b: np.ndarray, r: float):
    """All pairs (i, j) with |a_i - b_j| < r (a: (na,k), b: (nb,k), k = 1..3), by cell
    hashing and sorting: no loop over points.  Returns (i, j, dist)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape[0] == 0 or b.shape[0] == 0:
        e = np.zeros(0, dtype=np.int64)
        return e, e, np.zeros(0)
    k = a.shape[1]
    lo = np.minimum(a.min(axis=0), b.min(axis=0)) - r
    ca = np.floor((a - lo) / r).astype(np.int64)
    cb = np.floor((b - lo) / r).astype(np.int64)
    dims = np.maximum(ca.max(axis=0), cb.max(axis=0)) + 3
    strides = np.cumprod(np.concatenate([[1], dims[:-1]]))
    kb = cb @ strides
    order = np.argsort(kb, kind="stable")
    kbs = kb[order]
    ii, jj = [], []
    offsets = np.array(np.meshgrid(*[[-1, 0, 1]] * k, indexing="ij")).reshape(k, -1).T
    for off in offsets:                       # 3^k cell offsets, not a loop over points
        key = (ca + off) @ strides
        start = np.searchsorted(kbs, key, side="left")
        end = np.searchsorted(kbs, key, side="right")
        cnt = end - start
        if not cnt.any():
            continue
        ia = np.repeat(np.arange(a.shape[0]), cnt)
        first = np.repeat(start - np.concatenate([[0], np.cumsum(cnt)[:-1]]), cnt)
        jb = order[first + np.arange(ia.size)]
        ii.append(ia)
        jj.append(jb)
    if not ii:
        e = np.zeros(0, dtype=np.int64)
        return e, e, np.zeros(0)
    ii = np.concatenate(ii)
    jj = np.concatenate(jj)
    d = np.linalg.norm(a[ii] - b[jj], axis=1)
    keep = d < r
    return ii[keep], jj[keep], d[keep]


def box_outside_distance_np(pos, lo, hi):
    below = np.where(pos < lo, lo - pos, 0.0)
    above = np.where(pos > hi, pos - hi, 0.0)
    d = np.where(np.isfinite(below), below, 0.0) + np.where(np.isfinite(above), above, 0.0)
    return np.sqrt(np.sum(d * d, axis=-1))
