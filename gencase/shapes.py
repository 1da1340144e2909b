"""Which lattice nodes a GenCase shape gives (the rules the conformance probes showed).

Every function takes a :class:`gencase.grid.Grid` and returns ``(lo, hi, mask)``: the
inclusive index range of a sub-box of the grid and a boolean mask over it (or ``None``
when the shape gives no node).  Coordinates are already transformed by the current matrix.

Rules (tests/data/conformance/README.md and the probes):
- boxes (axis-aligned): corners snap to the nearest node (halves up); faces are closed;
  draw mode ``full`` gives every node of the snapped box, ``face`` the shell, ``solid``
  (GenCase's default) the nodes strictly inside plus the nodes of the boundary within half
  a node of the vertical plane through the diagonal (xmax, ymin)-(xmin, ymax), ``wire`` the
  12 edges plus the diagonals of top and bottom; a ``<layers>`` layer moves each face drawn
  along its normal and stretches it to meet the layers of the adjacent faces drawn (a solid
  box grows or shrinks); a position snaps by round((x - pointmin)/dp) in double precision,
  with no tolerance, so a corner that lies half way between nodes goes the way its binary
  rounding takes it;
- spheres: centre and radius snap to the lattice; the surface is the shell of nodes within
  0.6 dp of the radius; ``full`` = inside or on the surface, ``solid`` = within the radius
  (compared exactly), ``wire`` = the wire of the bounding box;
- cylinders: as spheres around the axis (ends snapped); a cylinder with a ``mask`` is
  hollow (side and the caps not masked);
- surfaces (triangles, polygons, meshes, extrusions, beaches, faces of prisms, pyramids and
  rotated boxes): vertices snap to nodes; a node belongs to the surface when it is within
  0.6 dp of a triangle's plane and its projection on the plane within 0.6 dp of the
  triangle; solids in full mode add the nodes inside; distances are computed in world
  coordinates without tolerance, so ties fall as the rounding of the positions takes them
  (GenCase works in single precision: the cylinder's axial test is done in float32);
- lines: the ends snap, N = max|dk| - min|dk| steps, every point snaps.
"""

from __future__ import annotations

import math

import numpy as np

SPHERE_SHELL = 0.6        # dp
SURF = 0.5                # dp: shell half-thickness of a general surface
SURF_DIST = 0.6          # dp: a surface is the nodes this close to its (snapped) triangles
EPS = 1e-9
EDGE_TIE = 1e-9          # dp: in-plane distances this close to the bound are ties (out)


def _sub(grid, lo_pos, hi_pos, pad=1):
    lo = grid.index_floor(lo_pos) - pad
    hi = grid.index_ceil(hi_pos) + pad
    return grid.clip_range(lo, hi)


# ---------------------------------------------------------------------- boxes
FACES = ("bottom", "top", "left", "right", "front", "back")
# face -> (axis, side 0 low / 1 high)
FACE_AXIS = {"left": (0, 0), "right": (0, 1), "front": (1, 0), "back": (1, 1),
             "bottom": (2, 0), "top": (2, 1)}


def box_layer_corners(point, size, faces, layer, dp):
    """The corners of one ``<layers>`` layer of a box given by its point and size, with
    GenCase's arithmetic (the rounding of halves depends on it: 09_box_layers,
    68_layers_faces): the box is moved out by ``layer`` dp on the side of each face drawn
    (every side of a solid box), so the layers of adjacent faces meet at their edges and
    corners; the far corner is the moved point plus the grown size.  None when the layer
    leaves nothing of a solid box."""
    point = np.asarray(point, dtype=np.float64)
    size = np.asarray(size, dtype=np.float64)
    lo = np.where(size < 0, point + size, point)
    size = np.abs(size)
    off = layer * dp
    low = np.full(3, off) if faces is None else np.zeros(3)
    high = low.copy()
    for f in faces or ():
        axis, side = FACE_AXIS[f]
        (high if side else low)[axis] = off
    lo = lo - low
    size = size + (low + high)
    if faces is None and np.any(size < 0):
        return None
    return lo, lo + size


def box_indices(grid, p0, p1):
    """Snapped inclusive index corners of the axis-aligned box with corners p0, p1."""
    a = grid.snap(np.minimum(p0, p1))
    b = grid.snap(np.maximum(p0, p1))
    return a, b


def box_mask(grid, p0, p1, mode, faces):
    """Nodes of an axis-aligned box with corners p0, p1 (a layer's corners come from
    :func:`box_layer_corners`). mode: full|face|solid|wire; faces: set of face names (used
    in face-like draws: when the boxfill is not solid)."""
    a, b = box_indices(grid, p0, p1)
    r = grid.clip_range(a, b)
    if r is None:
        return None
    lo, hi = r
    shape = tuple(hi - lo + 1)
    ix = [np.arange(lo[d], hi[d] + 1)[tuple(slice(None) if e == d else None
                                             for e in range(3))] for d in range(3)]
    if faces is None:        # a solid box
        if mode == "full":
            return lo, hi, np.ones(shape, dtype=bool)
        if mode == "face":
            faces = set(FACES)
        elif mode == "solid":
            inner = np.ones(shape, dtype=bool)
            for d in range(3):
                inner &= (ix[d] > a[d]) & (ix[d] < b[d])
            # GenCase splits the box by the vertical plane through the diagonal from
            # (xmax, ymin) to (xmin, ymax): boundary nodes within half a node (along x)
            # of that plane count as inside
            nx, ny = b[0] - a[0], b[1] - a[1]
            if ny > 0:
                xd = b[0] - (ix[1] - a[1]) * (nx / ny)
                ondiag = np.abs(ix[0] - xd) <= 0.5 + 1e-9
            else:
                ondiag = np.ones((1, 1, 1), dtype=bool)
            edge = ondiag & (ix[2] > a[2]) & (ix[2] < b[2])
            return lo, hi, np.broadcast_to(inner | edge, shape).copy()
        elif mode == "wire":
            on = [(ix[d] == a[d]) | (ix[d] == b[d]) for d in range(3)]
            m = (on[0] & on[1]) | (on[0] & on[2]) | (on[1] & on[2])
            # diagonals of top and bottom, from (xmax, ymin) to (xmin, ymax)
            nx, ny = b[0] - a[0], b[1] - a[1]
            if nx > 0 and ny > 0:
                t = (ix[0] - a[0]) / nx
                ydiag = np.floor(b[1] - t * ny + 0.5)
                m = m | ((ix[1] == ydiag) & on[2])
            return lo, hi, np.broadcast_to(m, shape).copy()
    m = np.zeros(shape, dtype=bool)
    for f in faces:
        axis, side = FACE_AXIS[f]
        if any(a[d] == b[d] for d in range(3) if d != axis):
            continue      # a face of no area once snapped draws nothing (74_flat_box_faces)
        m |= np.broadcast_to(ix[axis] == (a[axis] if side == 0 else b[axis]), shape)
    return lo, hi, m


def parse_boxfill(text, where):
    """'bottom | left', 'all^top', 'solid' -> None for solid, else a set of faces."""
    s = text.replace(" ", "").lower()
    if s in ("", "solid"):
        return None
    parts = s.split("^")
    def faceset(expr):
        out = set()
        for tok in expr.split("|"):
            if tok == "all":
                out |= set(FACES)
            elif tok == "solid":
                raise ValueError("solid")
            elif tok in FACE_AXIS:
                out.add(tok)
            else:
                raise KeyError(tok)
        return out
    faces = faceset(parts[0])
    for p in parts[1:]:
        faces -= faceset(p)
    return faces


# ---------------------------------------------------------------------- spheres
def sphere_mask(grid, centre, radius, mode, layers=None, shell=SPHERE_SHELL):
    """Sphere of the snapped centre and radius: in face mode (and each of ``layers``) the
    nodes closer than ``shell`` dp (<setdpctes ctesphere>) to it, in full mode also the
    nodes inside; compared in plain double precision, so which of the nodes exactly 1 dp
    off are in with ctesphere 1 follows the rounding of their distance (83_setdpctes_sphere)."""
    c = np.asarray(centre, dtype=np.float64)
    kc = grid.snap(c)
    cs = grid.pos(kc)
    if grid.n[1] == 1:
        cs[1] = c[1]
    # GenCase rounds the radius to whole spacings on its own, whatever the centre's offset
    # from the lattice (78_small_spheres: r = 0.475 dp gives one node, r = 0.5 dp nineteen)
    r_eff = np.floor(radius / grid.dp + 0.5 + 1e-6) * grid.dp
    t = shell * grid.dp
    shells = [r_eff + L * grid.dp for L in layers] if layers else None
    rmax = (max(shells) if shells else r_eff) + t + grid.dp
    r = _sub(grid, cs - rmax, cs + rmax, 0)
    if r is None:
        return None
    lo, hi = r
    x, y, z = grid.axes(lo, hi)
    d = np.sqrt((x - cs[0]) ** 2 + (y - cs[1]) ** 2 + (z - cs[2]) ** 2)
    if shells:
        m = np.zeros(d.shape, dtype=bool)
        for rr in shells:
            m |= np.abs(d - rr) < t
        return lo, hi, m
    if mode == "wire":
        # GenCase's wire sphere is the wire of its bounding box (26_drawmode)
        return box_mask(grid, cs - radius, cs + radius, "wire", None)
    if mode == "solid":
        # GenCase's solid sphere: the nodes within the radius of the snapped centre,
        # compared exactly (26_drawmode)
        return lo, hi, d <= radius
    return lo, hi, (d - r_eff < t) if mode == "full" else (np.abs(d - r_eff) < t)


def _by_mode(sd, mode, t, dp):
    """Mask from a signed distance (negative inside) for a draw mode."""
    tol = EPS * dp
    if mode == "full":
        return sd <= t + tol
    if mode == "face":
        return np.abs(sd) <= t + tol
    if mode == "solid":
        return sd < -tol
    # wire: approximated by the face
    return np.abs(sd) <= t + tol


# ---------------------------------------------------------------------- convex solids
def convex_mask(grid, planes, verts, mode, surf=SURF):
    """A convex polyhedron given by planes (normal n outward, offset o: n.x <= o inside)."""
    verts = np.asarray(verts, dtype=np.float64)
    t = surf * grid.dp
    r = _sub(grid, verts.min(0) - t, verts.max(0) + t, 1)
    if r is None:
        return None
    lo, hi = r
    x, y, z = grid.axes(lo, hi)
    sd = None
    for n, o in planes:
        s = n[0] * x + n[1] * y + n[2] * z - o
        sd = s if sd is None else np.maximum(sd, s)
    sd = np.broadcast_to(sd, tuple(hi - lo + 1))
    return lo, hi, _by_mode(sd, mode, t, grid.dp)


def convex_full_mask(grid, verts, faces_idx):
    """A convex solid in full mode: the nodes inside the solid of snapped vertices plus
    the surface of its faces (as triangles_surface_mask) (17_prism, 18_pyramid)."""
    V = np.floor((np.asarray(verts, dtype=np.float64) - grid.origin) / grid.dp + 0.5 + 1e-6)
    if grid.n[1] == 1:
        V[:, 1] = 0.0
    lo = np.maximum(V.min(0).astype(np.int64) - 1, 0)
    hi = np.minimum(V.max(0).astype(np.int64) + 1, grid.n - 1)
    if np.any(hi < lo):
        return None
    ax = [np.arange(lo[d], hi[d] + 1) for d in range(3)]
    P = np.stack(np.meshgrid(*ax, indexing="ij"), -1).reshape(-1, 3).astype(np.float64)
    Pw = grid.origin + P * grid.dp
    Vw = grid.origin + V * grid.dp
    inside = np.ones(len(P), dtype=bool)
    for n, o in planes_of_hull(Vw, faces_idx):
        inside &= Pw @ n - o <= 0
    m = inside.reshape(tuple(hi - lo + 1))
    fan = [V[[f[0], f[j], f[j + 1]]] for f in faces_idx for j in range(1, len(f) - 1)]
    _slab_triangles(np.array(fan), lo, hi, m, SURF_DIST, grid, SURF_DIST)
    return lo, hi, m


def planes_of_hull(verts, faces):
    """Outward planes of a convex polyhedron given vertex list and faces (index lists)."""
    verts = np.asarray(verts, dtype=np.float64)
    c = verts.mean(0)
    planes = []
    for f in faces:
        p = verts[list(f)]
        n = np.cross(p[1] - p[0], p[2] - p[0])
        nn = np.linalg.norm(n)
        if nn == 0:
            continue
        n = n / nn
        o = float(n @ p[0])
        if n @ c > o:
            n, o = -n, -o
        planes.append((n, o))
    return planes


# ---------------------------------------------------------------------- cylinders
def cylinder_mask(grid, p1, p2, radius, mode, mask_caps=0, layers=None, tube=SPHERE_SHELL,
                  cover=SPHERE_SHELL):
    """Cylinder from p1 to p2 (15_cylinder, 84_setdpctes_cylinder, 85_cylinder_oblique):
    axis ends and radius snap to the lattice as for spheres; the side is the shell of
    nodes within ``tube`` dp (<setdpctes ctecylindertube>) of the radius along the axis,
    a cap the nodes within
    ``cover`` dp of an end plane that lie within the given (unsnapped) radius, or on the
    side's reach (the end plane itself, or along the axis, up to the radius plus tube).
    ``mask`` bit 1 removes the cap at p1, bit 2 the cap at p2; a masked cylinder is drawn
    as its remaining faces (hollow), an unmasked one in full mode as its faces and inside.
    A layer of ``<layers>`` is the cylinder with its radius, and its ends where a cap is
    drawn, moved out by its offset."""
    p1 = np.asarray(p1, dtype=np.float64)
    p2 = np.asarray(p2, dtype=np.float64)
    q1 = grid.pos(grid.snap(p1))
    q2 = grid.pos(grid.snap(p2))
    if grid.n[1] == 1:
        q1[1], q2[1] = p1[1], p2[1]
    axis = q2 - q1
    L = np.linalg.norm(axis)
    if L == 0:
        return None
    u = axis / L
    # the radius snaps like a sphere's: along the axis of the lattice most normal to u
    cand = [a for a in range(3) if grid.n[a] > 1] or [0]
    ax = min(cand, key=lambda a: abs(u[a]))
    kx = np.floor((q1[ax] + radius - grid.origin[ax]) / grid.dp + 0.5 + 1e-6)
    r_eff = (kx - grid.snap(q1)[ax]) * grid.dp
    t, tc = tube * grid.dp, cover * grid.dp
    offsets = [Ld * grid.dp for Ld in layers] if layers else [0.0]
    ext = r_eff + max(offsets) + max(t, tc) + grid.dp
    r = _sub(grid, np.minimum(q1, q2) - ext, np.maximum(q1, q2) + ext, 0)
    if r is None:
        return None
    lo, hi = r
    x, y, z = grid.axes(lo, hi)
    dx, dy, dz = x - q1[0], y - q1[1], z - q1[2]
    sax = dx * u[0] + dy * u[1] + dz * u[2]
    rad = np.sqrt(np.maximum(dx * dx + dy * dy + dz * dz - sax * sax, 0.0))
    shape = tuple(hi - lo + 1)
    tol = EPS * grid.dp
    # GenCase works in single precision: the axial coordinate of a node is the float32
    # dot product of (node - end 1) with the axis (15_cylinder: which nodes on the plane of
    # an end belong to an oblique cylinder is decided by that rounding)
    f32 = np.float32
    a32 = q2.astype(f32).astype(np.float64) - q1.astype(f32).astype(np.float64)
    L64 = np.linalg.norm(a32)
    u32 = (a32 / L64).astype(f32)
    s32 = (x.astype(f32) - f32(q1[0])) * u32[0] + (y.astype(f32) - f32(q1[1])) * u32[1] \
        + (z.astype(f32) - f32(q1[2])) * u32[2]
    m = np.zeros(shape, dtype=bool)
    for off in offsets:
        rr = r_eff + off
        if mode == "solid":
            m |= np.broadcast_to((rad < rr - tol) & (sax > tol) & (sax < L - tol), shape)
            continue
        # a layer's ends move out with it where a cap is drawn (84_setdpctes_cylinder)
        ends = (0.0 if mask_caps & 1 else -off, L if mask_caps & 2 else L + off)
        along = ((s32 >= 0) & (s32 <= f32(L64))) if off == 0 else \
            ((sax >= ends[0] - tol) & (sax <= ends[1] + tol))
        reach = rad <= rr + t + tol
        face = (np.abs(rad - rr) <= t + tol) & along
        for bit, end in ((1, ends[0]), (2, ends[1])):
            if not mask_caps & bit:
                on_plane = np.abs(sax - end) <= tol
                face = face | ((np.abs(sax - end) <= tc + tol)
                               & ((rad <= radius + off + tol) | ((along | on_plane) & reach)))
        if mode == "full" and not mask_caps and not layers:
            face = face | (reach & along)
        m |= np.broadcast_to(face, shape)
    return lo, hi, m


# ---------------------------------------------------------------------- points, lines
def points_mask(grid, pts):
    pts = np.atleast_2d(np.asarray(pts, dtype=np.float64))
    k = grid.snap(pts)
    ok = np.all((k >= 0) & (k < grid.n), axis=1)
    k = k[ok]
    if len(k) == 0:
        return None
    lo = k.min(0)
    hi = k.max(0)
    m = np.zeros(tuple(hi - lo + 1), dtype=bool)
    m[tuple((k - lo).T)] = True
    return lo, hi, m


def segment_mask(grid, a, b, thickness=0.6):
    """The nodes of the segment a-b as GenCase draws it: the ends snap to nodes, and the
    line takes every node closer than thickness*dp to the snapped segment (thickness:
    <setdpctes cteline>, GenCase's default 0.6; 19_lines_points, 66_setdpctes_cteline)."""
    ka = grid.snap(a).astype(np.float64)
    kb = grid.snap(b).astype(np.float64)
    if grid.n[1] == 1:
        ka[1] = kb[1] = 0.0
    pad = int(np.ceil(thickness)) + 1
    r = grid.clip_range(np.minimum(ka, kb).astype(np.int64) - pad,
                        np.maximum(ka, kb).astype(np.int64) + pad)
    if r is None:
        return None
    lo, hi = r
    x, y, z = grid.axes(lo, hi)
    A, B = grid.pos(ka), grid.pos(kb)
    ab = B - A
    L2 = float(ab @ ab)
    if L2 == 0:
        return None                   # both ends on one node: GenCase draws nothing
    # strictly closer: a node at exactly thickness*dp (an axis-parallel line with
    # cteline 1) is not taken
    lim = (thickness * grid.dp) ** 2 * (1.0 - 1e-9)
    m = np.zeros((len(x), y.shape[1], z.shape[2]), dtype=bool)
    dy, dz = y - A[1], z - A[2]
    for i0 in range(0, len(x), 32):            # slabs of x: bounded temporaries
        dx = x[i0:i0 + 32] - A[0]
        t = np.clip((dx * ab[0] + dy * ab[1] + dz * ab[2]) / L2, 0.0, 1.0)
        m[i0:i0 + 32] = ((dx - t * ab[0]) ** 2 + (dy - t * ab[1]) ** 2
                         + (dz - t * ab[2]) ** 2) < lim
    return lo, hi, m


# ---------------------------------------------------------------------- triangles
def triangles_surface_mask(grid, tris, surf=None):
    """Nodes of a set of triangles (T,3,3), the rule the probes showed (16_beach,
    20_filestl, 21_extrude, 28_transforms, 43_triangles): the vertices snap to the nearest
    node; a node belongs to the surface when it is within 0.6 dp of the snapped triangle's
    plane and its projection on that plane is closer than 0.6 dp to the triangle (a slab
    around the triangle; a projection exactly 0.6 dp off an edge is out: 17_prism).  A
    triangle that degenerates to a segment (a face seen edge-on in a 2-D case) gives the
    nodes within 0.6 dp of it.  Vectorised per triangle."""
    tris = np.asarray(tris, dtype=np.float64).reshape(-1, 3, 3)
    if len(tris) == 0:
        return None
    # snapped to the nearest node, computed as GenCase does (no tolerance: a vertex exactly
    # half way goes as its binary rounding takes it; 86_filestl_scaled_torus)
    K = np.floor((tris - grid.origin) / grid.dp + 0.5)                # index units
    if grid.n[1] == 1:
        K[:, :, 1] = 0.0
    kmin = K.reshape(-1, 3).min(0).astype(np.int64) - 1
    kmax = K.reshape(-1, 3).max(0).astype(np.int64) + 1
    r = grid.clip_range(kmin, kmax)
    if r is None:
        return None
    lo, hi = r
    m = np.zeros(tuple(hi - lo + 1), dtype=bool)
    _slab_triangles(K, lo, hi, m, SURF_DIST, grid, SURF_DIST)
    if not m.any():
        return None
    return lo, hi, m


CANDIDATES_PER_BATCH = 2_000_000   # nodes tested at once by _slab_triangles (memory bound)


def _slab_triangles(Ts, lo, hi, m, t, grid, delta):
    """Marks the nodes of snapped triangles Ts (N,3,3, index units): those within t of a
    triangle's plane (world coordinates, no tolerance: ties go as the positions' rounding
    takes them) whose projection on the plane is closer than delta to the triangle
    (strictly: a projection exactly delta off an edge is out).  Vectorised over triangles
    and nodes, in batches of about CANDIDATES_PER_BATCH nodes."""
    Ts = np.asarray(Ts, dtype=np.float64).reshape(-1, 3, 3)
    # snapped triangles of a fine mesh repeat (the same three nodes in any order): each
    # gives its nodes once
    k = Ts.astype(np.int64) - Ts.reshape(-1, 3).min(0).astype(np.int64)
    key = np.sort((k[..., 0] << 42) + (k[..., 1] << 21) + k[..., 2], axis=1)
    _, first = np.unique(key, axis=0, return_index=True)
    Ts = Ts[np.sort(first)]
    nrm = np.cross(Ts[:, 1] - Ts[:, 0], Ts[:, 2] - Ts[:, 0])
    nn = np.sqrt(_rowdot(nrm, nrm))
    _slab_segments(Ts[nn == 0], lo, hi, m, t, grid, delta)
    Ts, nrm, nn = Ts[nn > 0], nrm[nn > 0], nn[nn > 0]
    if len(Ts) == 0:
        return
    # a marked node is within t of the plane and its projection within delta of the
    # triangle: within hypot(t, delta) of the triangle's box (the margin is far above the
    # rounding of index against world coordinates)
    r = math.hypot(t, delta) + 0.1
    tlo = np.maximum(np.floor(Ts.min(1) - r).astype(np.int64), lo)
    thi = np.minimum(np.ceil(Ts.max(1) + r).astype(np.int64), hi)
    ok = np.all(thi >= tlo, axis=1)
    Ts, nrm, nn, tlo, thi = Ts[ok], nrm[ok], nn[ok], tlo[ok], thi[ok]
    un = nrm / nn[:, None]
    # candidates: along the lattice axis c closest to the normal, the few nodes of each
    # column around the plane (the slab is at most t/|n_c| <= 1.04 nodes thick there), so
    # a large oblique triangle costs its area, not its bounding box
    c = np.argmax(np.abs(un), axis=1)
    ab = np.array([[1, 2], [0, 2], [0, 1]])[c]
    rows = np.arange(len(Ts))
    na = thi[rows, ab[:, 0]] - tlo[rows, ab[:, 0]] + 1
    nb = thi[rows, ab[:, 1]] - tlo[rows, ab[:, 1]] + 1
    # a column holds at most 2*t/|n_c| + 1 <= 3 candidates: batches by columns
    cum = np.cumsum(na * nb)
    per = max(1, CANDIDATES_PER_BATCH // 3)
    cuts = np.searchsorted(cum, np.arange(per, cum[-1], per), side="right")
    edges = np.unique(np.concatenate([[0], cuts, [len(Ts)]]))
    for s0, s1 in zip(edges[:-1], edges[1:]):
        sl = slice(int(s0), int(s1))
        _slab_batch(Ts[sl], un[sl], c[sl], ab[sl], tlo[sl], thi[sl], na[sl], nb[sl], lo, m,
                    t, grid, delta)


def _rowdot(u, v):
    """Row-wise dot product of (n,3) arrays, summed in x, y, z order."""
    return u[..., 0] * v[..., 0] + u[..., 1] * v[..., 1] + u[..., 2] * v[..., 2]


def _slab_batch(Ts, un, c, ab, tlo, thi, na, nb, lo, m, t, grid, delta):
    """_slab_triangles on a batch: un the unit normals, c the axis closest to each normal
    and ab the two others, tlo..thi the index boxes, na x nb the columns of each box."""
    ncol = na * nb
    tri = np.repeat(np.arange(len(Ts)), ncol)
    local = np.arange(tri.size) - np.repeat(np.cumsum(ncol) - ncol, ncol)
    a, b = ab[tri, 0], ab[tri, 1]
    cc = c[tri]
    ia = (tlo[tri, a] + local // nb[tri]).astype(np.float64)
    ib = (tlo[tri, b] + local % nb[tri]).astype(np.float64)
    T0 = Ts[tri, 0]
    ua, ub, uc = un[tri, a], un[tri, b], un[tri, cc]
    cval = T0[np.arange(tri.size), cc] - (ua * (ia - T0[np.arange(tri.size), a])
                                          + ub * (ib - T0[np.arange(tri.size), b])) / uc
    # the slab along c, widened by a margin far above the rounding of index vs world
    # coordinates (the exact test on sd below decides)
    half = t / np.abs(uc) + 1e-6
    k0 = np.maximum(np.ceil(cval - half), tlo[tri, cc]).astype(np.int64)
    k1 = np.minimum(np.floor(cval + half), thi[tri, cc]).astype(np.int64)
    span = np.maximum(k1 - k0 + 1, 0)
    rep = np.repeat(np.arange(span.size), span)
    kc = k0[rep] + (np.arange(rep.size) - np.repeat(np.cumsum(span) - span, span))
    P = np.empty((rep.size, 3))
    n = np.arange(rep.size)
    P[n, a[rep]] = ia[rep]
    P[n, b[rep]] = ib[rep]
    P[n, cc[rep]] = kc
    ptri = tri[rep]
    Tw = grid.origin + Ts * grid.dp
    nw = np.cross(Tw[:, 1] - Tw[:, 0], Tw[:, 2] - Tw[:, 0])
    nw = nw / np.sqrt(_rowdot(nw, nw))[:, None]
    Pw = grid.origin + P * grid.dp
    npt = nw[ptri]
    sd = _rowdot(Pw - Tw[ptri, 0], npt)
    near = np.abs(sd) <= t * grid.dp           # the in-plane test only for the slab's nodes
    P, Pw, W, npt, sd = P[near], Pw[near], Tw[ptri[near]], npt[near], sd[near]
    ed = point_triangle_distance(Pw - sd[:, None] * npt, W)
    # in the plane the bound is strict: a node exactly delta off an edge (a tie of the
    # lattice geometry, e.g. 0.6 dp from a 3-4-5 edge) is out, whatever the rounding of ed
    # (17_prism: the nodes in a cap 0.6 dp off the slanted edge follow the slanted face's
    # own plane test, as in the rows between the caps)
    sel = ed < (delta - EDGE_TIE) * grid.dp
    k = P[sel].astype(np.int64) - lo
    m[k[:, 0], k[:, 1], k[:, 2]] = True


def _slab_segments(Ts, lo, hi, m, t, grid, delta):
    """Triangles degenerate to a segment or a point (a face seen edge-on in a 2-D case, a
    small triangle of a fine mesh): the nodes within t of each, tested for all of them at
    once in batches of about CANDIDATES_PER_BATCH nodes."""
    if len(Ts) == 0:
        return
    r = t + 0.1                   # a marked node is within t of the segment's box
    tlo = np.maximum(np.floor(Ts.min(1) - r).astype(np.int64), lo)
    thi = np.minimum(np.ceil(Ts.max(1) + r).astype(np.int64), hi)
    keep = np.all(thi >= tlo, axis=1)
    Ts, tlo, thi = Ts[keep], tlo[keep], thi[keep]
    if len(Ts) == 0:
        return
    ext = thi - tlo + 1
    cum = np.cumsum(ext.prod(1))
    cuts = np.searchsorted(cum, np.arange(CANDIDATES_PER_BATCH, cum[-1],
                                          CANDIDATES_PER_BATCH), side="right")
    edges = np.unique(np.concatenate([[0], cuts, [len(Ts)]]))
    for s0, s1 in zip(edges[:-1], edges[1:]):
        T, b0, e = Ts[s0:s1], tlo[s0:s1], ext[s0:s1]
        count = e.prod(1)
        tri = np.repeat(np.arange(len(T)), count)
        local = np.arange(tri.size) - np.repeat(np.cumsum(count) - count, count)
        ez, ey = e[tri, 2], e[tri, 1]
        P = (b0[tri] + np.stack([local // (ey * ez), (local // ez) % ey, local % ez], 1)
             ).astype(np.float64)
        near = _near_line(P, T, tri, t)
        P, tri = P[near], tri[near]
        d = point_triangle_distance(grid.origin + P * grid.dp, grid.origin + T[tri] * grid.dp)
        k = P[d <= t * grid.dp].astype(np.int64) - lo
        m[k[:, 0], k[:, 1], k[:, 2]] = True


def _near_line(P, T, tri, t):
    """Which nodes P (n,3, index units) are within t (+ a margin far above rounding) of the
    line through the two farthest vertices of their degenerate triangle T[tri]: a node
    within t of the segment is, so only these need the exact test."""
    pairs = np.array([[0, 1], [1, 2], [2, 0]])
    ends = T[:, pairs]                                            # (k, 3 pairs, 2, 3)
    span = ends[:, :, 1] - ends[:, :, 0]
    far = np.argmax(_rowdot(span, span), axis=1)
    a = ends[np.arange(len(T)), far, 0][tri]
    ab = span[np.arange(len(T)), far][tri]
    ap = P - a
    ab2 = _rowdot(ab, ab)
    with np.errstate(divide="ignore", invalid="ignore"):
        along = np.where(ab2 > 0, _rowdot(ap, ab) ** 2 / ab2, 0.0)
    return _rowdot(ap, ap) - along <= (t + 1e-3) ** 2


def point_triangle_distance(P, tri):
    """Distance of points P (N,3) to a triangle (3,3), or each to its own triangle
    (N,3,3) (Ericson's closest point)."""
    tri = np.asarray(tri, dtype=np.float64)
    a, b, c = tri[..., 0, :], tri[..., 1, :], tri[..., 2, :]
    ab, ac = b - a, c - a
    ap = P - a
    d1, d2 = _rowdot(ap, ab), _rowdot(ap, ac)
    bp = P - b
    d3, d4 = _rowdot(bp, ab), _rowdot(bp, ac)
    cp = P - c
    d5, d6 = _rowdot(cp, ab), _rowdot(cp, ac)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    denom = va + vb + vc
    with np.errstate(divide="ignore", invalid="ignore"):
        v = np.where(denom != 0, vb / denom, 0.0)
        w = np.where(denom != 0, vc / denom, 0.0)
    closest = a + v[:, None] * ab + w[:, None] * ac
    inside = (va >= 0) & (vb >= 0) & (vc >= 0) & (denom > 0)
    q = P - closest
    dist = np.sqrt(_rowdot(q, q))
    out = np.flatnonzero(~inside)
    if out.size == 0:
        return dist
    # regions outside the triangle: the nearest of its edges
    Po = P[out]
    one = a.ndim == 1

    def seg_dist(p0, p1):
        p0, p1 = (p0, p1) if one else (p0[out], p1[out])
        e = p1 - p0
        ee = _rowdot(e, e)
        with np.errstate(divide="ignore", invalid="ignore"):
            tt = np.where(ee > 0, _rowdot(Po - p0, e) / ee, 0.0)
        qq = Po - (p0 + np.clip(tt, 0, 1)[..., None] * e)
        return np.sqrt(_rowdot(qq, qq))
    dist[out] = np.minimum(np.minimum(seg_dist(a, b), seg_dist(b, c)), seg_dist(c, a))
    return dist


def union(rs):
    rs = [r for r in rs if r is not None]
    if not rs:
        return None
    lo = np.min([r[0] for r in rs], axis=0)
    hi = np.max([r[1] for r in rs], axis=0)
    m = np.zeros(tuple(hi - lo + 1), dtype=bool)
    for l2, h2, mm in rs:
        sl = tuple(slice(l2[i] - lo[i], h2[i] - lo[i] + 1) for i in range(3))
        m[sl] |= mm
    return lo, hi, m


def rotation_matrix(axis, ang_deg):
    """GenCase's rotation by ang_deg degrees about axis: it turns by -ang (the right-hand
    rule reversed, 28_transforms)."""
    a = np.asarray(axis, dtype=np.float64)
    n = np.linalg.norm(a)
    if n == 0:
        return np.eye(3)
    u = a / n
    t = math.radians(ang_deg) * -1.0
    c, s = math.cos(t), math.sin(t)
    x, y, z = u
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])
