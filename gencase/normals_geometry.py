"""Boundary normals from the shapes of the case's geometry (GenCase ``<normals><geometryfile>``
of v5.0-v5.2 and ``<normals><norgeometry>`` of v5.4), for mDBC (English et al. 2022).

The shapes are those a ``<shapeout file="NAME">`` of the same case wrote (the
"GeometryForNormals" lists of DualSPHysics's examples: the walls drawn with
``<setactive drawpoints="0" drawshapes="1">``, ``<layers vdp="-0.5">`` at the boundary limit,
``<setnormalinvert>`` so that each shape's normal points into the fluid); the file named in
``<geometryfile file="[CaseName]_NAME_Actual.vtk">`` is looked up among them.  Each shape is a
planar triangle (x0, x1, x2) with the unit normal u = (x1 - x0) x (x2 - x0) / |...|.

For every boundary particle p and shape s (in the order of the shapes), as GenCase 5.0.229
writes them to its ``_NormalData.nbi4`` (checked particle by particle, tests/gencase):
    d = (x0 - p) . u   (the particle behind the shape: d > 0),  q = p + d u  (its projection),
    c = the point of the shape nearest to q,  e = |c - q|,  o = e if q is in the shape else -e;
    the pair is kept when 0 < d <= D and (q in the shape or e <= D),  D = H * distanceh
    (default 2), with (u, d, c - q, o).
The final normal, the vector from p to the boundary limit [m], combines them as DualSPHysics
does (``JNormalsMarrone::ComputeNormalsMarrone``, tolerance t = 1e-4 dp):
    - inside pairs (o >= -t) with d <= D exist: the smallest such d; if one pair has it,
      n = q - p of that pair, else the mean of d u over the pairs with that d (one per
      distinct u, the first inside pair of each u); none (the nearest pair's u belongs to a
      deeper pair before it, two parallel shapes): n = 0, as JNormalsMarrone leaves it;
    - else: per distinct u the pair whose corner c is nearest; the nearest corner over them
      gives n = c - p, unless three distinct corners tie, where n = (intersection of the
      three planes) - p;
    - no pair: n = 0.
Arithmetic in float64 (positions, shapes), the result rounded to float32 by the caller; the
rule runs for all particles at once, pair by pair in the order of the shapes.
Only 3-D cases: GenCase 5.0.229 stops on a 2-D one ("Exception (JComputeNormals::
LoadGeometry)" for a 2-D box drawn for normals), so there is nothing to match; gencase records
the operation as not computed.  Units: m.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TOL_DP = 1e-4


@dataclass
class ShapePairs:
    """The kept (particle, shape) pairs of the module doc, P of them grouped by particle
    (the shapes in their order within a particle): particle (P,) int64 row in ``pos``,
    u (P, 3) unit normal of the shape, d (P,) m depth behind it, cq (P, 3) m c - q,
    o (P,) m (e for q inside the shape, -e outside); rows, start, count (M,) int64: the M
    particles with pairs, where their pairs start and how many."""
    particle: np.ndarray
    u: np.ndarray
    d: np.ndarray
    cq: np.ndarray
    o: np.ndarray
    rows: np.ndarray
    start: np.ndarray
    count: np.ndarray


@dataclass
class PaddedPairs:
    """The pairs of M particles in K columns (K the most pairs of one): rows (M,) int64 in
    ``pos``, valid (M, K) bool, u (M, K, 3), d (M, K) m, cq (M, K, 3) m, o (M, K) m."""
    rows: np.ndarray
    valid: np.ndarray
    u: np.ndarray
    d: np.ndarray
    cq: np.ndarray
    o: np.ndarray


def shape_pairs(pos: np.ndarray, tris: np.ndarray, dist: float) -> ShapePairs | None:
    """The kept (shape, u, d, c - q, o) of the module doc per particle of ``pos`` (N, 3) m;
    ``tris`` (T, 3, 3) m; None where no particle has one."""
    parts = []
    columns = pos.T.copy()
    for tri in tris:
        u = np.cross(tri[1] - tri[0], tri[2] - tri[0])
        u = u / np.linalg.norm(u)
        box = near_box(columns, tri, 2 * dist)
        d = (tri[0] - pos[box]) @ u
        near = (d > 0) & (d <= dist)
        idx, d = box[near], d[near]
        if not len(idx):
            continue
        q = pos[idx] + d[:, None] * u
        c, inside = nearest_on_triangle(q, tri, u)
        e = np.linalg.norm(c - q, axis=1)
        keep = inside | (e <= dist)
        parts.append((idx[keep], np.broadcast_to(u, (int(keep.sum()), 3)), d[keep],
                      (c - q)[keep], np.where(inside, e, -e)[keep]))
    if not parts:
        return None
    particle, u, d, cq, o = (np.concatenate(a) for a in zip(*parts))
    order = np.argsort(particle, kind="stable")
    particle = particle[order]
    rows, start, count = np.unique(particle, return_index=True, return_counts=True)
    return ShapePairs(particle, u[order], d[order], cq[order], o[order], rows, start, count)


def padded(pr: ShapePairs, groups: np.ndarray) -> PaddedPairs:
    """The pairs of the particles ``pr.rows[groups]`` in columns."""
    start, count = pr.start[groups], pr.count[groups]
    group = np.repeat(np.arange(len(start)), count)
    col = np.arange(len(group)) - np.repeat(np.cumsum(count) - count, count)
    pair = start[group] + col
    m, k = len(start), int(count.max())
    valid = np.zeros((m, k), bool)
    valid[group, col] = True
    out = []
    for a in (pr.u, pr.d, pr.cq, pr.o):
        arr = np.zeros((m, k) + a.shape[1:])
        arr[group, col] = a[pair]
        out.append(arr)
    return PaddedPairs(pr.rows[groups], valid, *out)


def near_box(columns: np.ndarray, tri: np.ndarray, margin: float) -> np.ndarray:
    """Indices of the points ``columns`` (3, N) m within ``margin`` m of the triangle's
    bounding box: a kept pair has |p - c| <= d + e <= 2 D, so only these are tested."""
    lo, hi = tri.min(axis=0) - margin, tri.max(axis=0) + margin
    inside = np.ones(columns.shape[1], bool)
    for axis in range(3):
        inside &= columns[axis] >= lo[axis]
        inside &= columns[axis] <= hi[axis]
    return np.flatnonzero(inside)


def nearest_on_triangle(q: np.ndarray, tri: np.ndarray, u: np.ndarray):
    """(nearest point of the triangle's edges to each q (M, 3) in its plane, q inside)."""
    best = np.full(q.shape[0], np.inf)
    point = np.zeros_like(q)
    inside = np.ones(q.shape[0], bool)
    for k in range(3):
        a, b = tri[k], tri[(k + 1) % 3]
        edge = b - a
        t = np.clip((q - a) @ edge / (edge @ edge), 0.0, 1.0)
        cpt = a + t[:, None] * edge
        dd = np.linalg.norm(q - cpt, axis=1)
        closer = dd < best
        best[closer] = dd[closer]
        point[closer] = cpt[closer]
        inside &= np.cross(edge, q - a) @ u >= 0.0
    return point, inside


def row_norms(x: np.ndarray) -> np.ndarray:
    """|x| over the last axis, each as ``np.linalg.norm`` of one vector rounds it (a BLAS dot
    per row; a sum of squares can differ in the last bit and break a tie otherwise)."""
    return np.sqrt((x[..., None, :] @ x[..., :, None])[..., 0, 0])


@dataclass
class DistinctNormals:
    """Per particle the pairs kept with a distinct u (module doc), in S slots filled in
    order: u (M, S, 3) unit normal, d (M, S) m depth, corner (M, S, 3) m (q for inside
    pairs, else c), used (M, S) bool (slots 0 .. n-1 of each row)."""
    u: np.ndarray
    d: np.ndarray
    corner: np.ndarray
    used: np.ndarray

    def take(self, index) -> DistinctNormals:
        """The rows (or slots) ``index`` of every array."""
        return DistinctNormals(self.u[index], self.d[index], self.corner[index],
                               self.used[index])


def distinct_normals(p: np.ndarray, pr: PaddedPairs, use: np.ndarray, norin: np.ndarray,
                     tol: float) -> DistinctNormals:
    """The pairs ``use`` (M, K) of each particle ``p`` (M, 3) m, one per distinct u (within
    ``tol``): the first of them where ``norin``, else the one whose corner is nearest."""
    m, k = use.shape
    sel = DistinctNormals(np.zeros((m, k, 3)), np.zeros((m, k)), np.zeros((m, k, 3)),
                          np.zeros((m, k), bool))
    count = np.zeros(m, np.int64)
    for j in range(k):
        r = np.flatnonzero(use[:, j])
        u, d, rn = pr.u[r, j], pr.d[r, j], norin[r]
        proj = p[r] + u * d[:, None]
        corner = np.where(rn[:, None], proj, proj + pr.cq[r, j])
        match = sel.used[r, :j] & np.all(np.abs(sel.u[r, :j] - u[:, None, :]) <= tol, axis=2)
        same = np.argmax(match, axis=1) if j else np.zeros(len(r), np.int64)
        has = match[np.arange(len(r)), same] if j else np.zeros(len(r), bool)
        nearer = row_norms(corner - p[r]) < row_norms(sel.corner[r, same] - p[r])
        put = ~has | (~rn & nearer)
        rp, sp = r[put], np.where(has, same, count[r])[put]
        sel.u[rp, sp], sel.d[rp, sp], sel.corner[rp, sp] = u[put], d[put], corner[put]
        sel.used[rp, sp] = True
        count[r[~has]] += 1
    return sel.take(np.s_[:, :max(int(count.max()), 1)])


def inside_normals(p: np.ndarray, sel: DistinctNormals, dmin: np.ndarray, tol: float):
    """Normals (M, 3) m of particles with inside pairs: q - p of the one pair at the
    smallest depth ``dmin`` (M,), the mean of d u over several, 0 where none is kept."""
    near = sel.used & (np.abs(sel.d - dmin[:, None]) <= tol)
    n_near = near.sum(axis=1)
    total = np.zeros_like(p)
    for s in range(near.shape[1]):
        total = np.where(near[:, s, None], total + sel.u[:, s] * sel.d[:, s, None], total)
    first = sel.corner[np.arange(len(p)), np.argmax(near, axis=1)] - p
    mean = total / np.maximum(n_near, 1)[:, None]
    return np.where((n_near == 1)[:, None], first, mean)


def corner_normals(p: np.ndarray, sel: DistinctNormals, tol: float):
    """Normals (M, 3) m of particles without inside pairs: c - p of the nearest corner, or
    (intersection of the three planes) - p where three distinct corners tie."""
    dists = np.where(sel.used, row_norms(sel.corner - p[:, None, :]), np.inf)
    m = len(p)
    dmin = np.full(m, np.inf)
    count = np.zeros(m, np.int64)
    first = np.zeros_like(p)
    differ = np.zeros(m, bool)
    for s in range(dists.shape[1]):
        dd, corner = dists[:, s], sel.corner[:, s]
        tie = sel.used[:, s] & (np.abs(dd - dmin) <= tol)
        count += tie
        differ |= tie & ~np.all(np.abs(first - corner) <= tol, axis=1)
        lower = sel.used[:, s] & ~tie & (dd < dmin)
        dmin = np.where(lower, dd, dmin)
        count = np.where(lower, 1, count)
        first = np.where(lower[:, None], corner, first)
    out = sel.corner[np.arange(m), np.argmin(dists, axis=1)] - p
    for i in np.flatnonzero((count == 3) & differ):
        planes = np.flatnonzero(np.abs(dists[i] - dmin[i]) <= tol)[:3]
        u, d = sel.u[i, planes], sel.d[i, planes]
        rhs = np.array([u[k] @ (p[i] + u[k] * d[k]) for k in range(3)])
        out[i] = np.linalg.solve(u, rhs) - p[i]
    return out


def geometry_normals(pos: np.ndarray, tris: np.ndarray, dist: float, dp: float) -> np.ndarray:
    """(N, 3) float64 normals [m] of the particles ``pos`` from the shapes ``tris``."""
    tol = dp * TOL_DP
    out = np.zeros_like(pos)
    pairs = shape_pairs(pos, tris, dist)
    if pairs is None:
        return out
    # one pair (most particles): inside, q - p (its d <= D is the smallest); else c - p
    one = pairs.count == 1
    k, rows = pairs.start[one], pairs.rows[one]
    proj = pos[rows] + pairs.u[k] * pairs.d[k, None]
    out[rows] = np.where((pairs.o[k] >= -tol)[:, None], proj, proj + pairs.cq[k]) - pos[rows]
    if one.all():
        return out
    pr = padded(pairs, ~one)
    p = pos[pr.rows]
    ins = pr.valid & (pr.o >= -tol)
    dmin_in = np.min(np.where(ins, pr.d, np.inf), axis=1)
    norin = dmin_in <= dist
    sel = distinct_normals(p, pr, pr.valid & (ins | ~norin[:, None]), norin, tol)
    out[pr.rows[norin]] = inside_normals(p[norin], sel.take(norin), dmin_in[norin], tol)
    out[pr.rows[~norin]] = corner_normals(p[~norin], sel.take(~norin), tol)
    return out


def shapes_for_file(shape_files: dict, file: str):
    """The triangles a <shapeout> of the case wrote for the file name ``file`` (its
    ``NAME_Actual.vtk`` suffix, any [CaseName] prefix), or None."""
    base = file.replace("\\", "/").rsplit("/", 1)[-1]
    if base.lower().endswith(".vtk"):
        base = base[:-4]
    keys = [k for k in shape_files if base == k or base.endswith("_" + k)]
    return shape_files[max(keys, key=len)] if keys else None
