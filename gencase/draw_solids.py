"""Boxes, spheres and cylinders of ``<commands>``: ``<drawbox>``, ``<drawsphere>``,
``<drawcylinder>``, on the lattice and in free draw mode (particles off the lattice)."""

from __future__ import annotations

import numpy as np

from sphsolver.errors import closest_name

from . import extrude, shapes
from .grid import FREE_COVERED


# --------------------------------------------------------------- boxes
def h_drawbox(self, node):
    self.check_attrs(node, {"objname"})
    self.check_children(node, {"boxfill", "point", "size", "endpoint", "layers"})
    bf = node.find("boxfill")
    if bf is not None:
        self.check_attrs(bf, set())
    text = bf.text if bf is not None else "solid"
    try:
        faces = shapes.parse_boxfill(text, None)
    except (KeyError, ValueError) as exc:
        raise self.err(bf, f"<boxfill>{text}</boxfill>: unknown face '{exc.args[0]}'",
                       closest_name(str(exc.args[0]), list(shapes.FACES) + ["all", "solid"]))
    pn = node.find("point")
    if pn is None:
        raise self.err(node, "<drawbox> needs a <point>", "<point x= y= z= /> and <size>")
    p0 = self.xyz(pn)
    if node.find("size") is not None:
        size = self.xyz(node.find("size"))
    elif node.find("endpoint") is not None:
        size = self.xyz(node.find("endpoint")) - p0
    else:
        raise self.err(node, "<drawbox> needs <size> or <endpoint>",
                       "<size x= y= z= /> or <endpoint x= y= z= />")
    layers = self.layers(node)
    mode = self.drawmode
    dp = self.canvas.dp
    lo0, hi0 = shapes.box_layer_corners(p0, size, None, 0.0, dp)
    if self.freedraw:
        return _free_box(self, lo0, hi0, faces)
    for L in (layers if layers is not None else [0.0]):
        if self.keep_shapes:
            self.record(self.transform(_box_triangles(lo0, hi0, faces, L * self.canvas.dp)
                                       .reshape(-1, 3)).reshape(-1, 3, 3))
        corners = shapes.box_layer_corners(p0, size, faces, L, dp)
        if corners is None:
            continue
        a, b = corners
        if self.axis_aligned():
            ta, tb = self.transform(a)[0], self.transform(b)[0]
            self.paint(lambda g, ta=ta, tb=tb: shapes.box_mask(g, ta, tb, mode, faces))
            continue
        corners = np.array([[x, y, z] for x in (a[0], b[0]) for y in (a[1], b[1])
                            for z in (a[2], b[2])])
        v = self.transform(corners)
        quads = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4),
                 (1, 3, 7, 5)]
        names = ["left", "right", "front", "back", "bottom", "top"]
        if faces is None:
            # GenCase snaps the transformed corners to nodes, then takes the nodes of the
            # (closed) polyhedron they span (28_transforms)
            paint_solid(self, v, quads, node)
        else:
            tris = []
            for q, nm in zip(quads, names):
                if nm in faces:
                    tris += [v[[q[0], q[1], q[2]]], v[[q[0], q[2], q[3]]]]
            self.paint(lambda g, tris=tris: shapes.triangles_surface_mask(g, tris))


def _box_triangles(lo, hi, faces, off):
    """The actual faces of a box (all six when solid) as triangles, as GenCase's shapes: each
    drawn face moved by ``off`` along its outward normal and bounded by the moved planes of
    the other drawn faces (the box limits where a face is not drawn), each triangle's
    vertices counter-clockwise about the outward normal (GenCase's hdp shapes of
    mdbc__04_Dambreak: <layers vdp="-0.5"> of boxfill all^top^right gives a bottom face from
    x0 + dp/2 to the undrawn right side x1)."""
    lo = np.asarray(lo, dtype=np.float64).copy()
    hi = np.asarray(hi, dtype=np.float64).copy()
    names = list(shapes.FACES) if faces is None else sorted(faces)
    for f in names:
        ax, side = shapes.FACE_AXIS[f]
        if side:
            hi[ax] += off
        else:
            lo[ax] -= off
    out = []
    for f in names:
        ax, side = shapes.FACE_AXIS[f]
        a, b = [d for d in range(3) if d != ax]
        q = np.zeros((4, 3))
        for i, (ua, ub) in enumerate(((lo[a], lo[b]), (hi[a], lo[b]), (hi[a], hi[b]),
                                      (lo[a], hi[b]))):
            q[i, a], q[i, b], q[i, ax] = ua, ub, hi[ax] if side else lo[ax]
        # e_a x e_b is +e_ax for the cyclic orders (x: y, z; z: x, y), -e_ax for y
        outward_is_ab = (ax != 1) == bool(side)
        order = ([0, 1, 2], [0, 2, 3]) if outward_is_ab else ([0, 2, 1], [0, 3, 2])
        out += [q[order[0]], q[order[1]]]
    return np.array(out)


def _sphere_triangles(c, r, nside=24):
    th = np.linspace(0, np.pi, nside // 2 + 1)
    ph = np.linspace(0, 2 * np.pi, nside + 1)
    P = np.stack([np.outer(np.sin(th), np.cos(ph)), np.outer(np.sin(th), np.sin(ph)),
                  np.outer(np.cos(th), np.ones_like(ph))], -1) * r + c
    tris = []
    for i in range(len(th) - 1):
        for j in range(nside):
            a, b, cc, d = P[i, j], P[i, j + 1], P[i + 1, j + 1], P[i + 1, j]
            if i > 0:
                tris.append([a, b, cc])
            if i < len(th) - 2:
                tris.append([a, cc, d])
    return np.array(tris)


def _cylinder_triangles(p1, p2, r, mask, nside=24):
    w = p2 - p1
    L = np.linalg.norm(w)
    w = w / L
    tmp = np.array([1.0, 0, 0]) if abs(w[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(w, tmp)
    u /= np.linalg.norm(u)
    v = np.cross(w, u)
    ph = np.linspace(0, 2 * np.pi, nside + 1)
    ring = np.cos(ph)[:, None] * u + np.sin(ph)[:, None] * v
    A, B = p1 + r * ring, p2 + r * ring
    tris = []
    for j in range(nside):
        tris += [[A[j], A[j + 1], B[j + 1]], [A[j], B[j + 1], B[j]]]
        if not mask & 1:
            tris.append([p1, A[j + 1], A[j]])
        if not mask & 2:
            tris.append([p2, B[j], B[j + 1]])
    return np.array(tris)


def _free_box(self, lo, hi, faces):
    """Free draw mode box (80_freedraw_boxes): on every axis extrude.free_intervals(size)
    equal intervals from corner to corner (a size of 4 dp given as 0.1 to 0.1 + 0.2 with
    dp 0.05 gets 5); the faces drawn, or the whole grid if solid.
    Faces in a 2-D case: _free_box_faces_2d."""
    dp = self.canvas.dp
    if self.canvas.dim == 2 and faces is not None:
        return _free_box_faces_2d(self, lo, hi, faces)
    n = np.array([extrude.free_intervals(hi[d] - lo[d], dp) if hi[d] > lo[d] else 0
                  for d in range(3)])
    axes = [lo[d] + np.arange(n[d] + 1) * ((hi[d] - lo[d]) / n[d] if n[d] else 0)
            for d in range(3)]
    P = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    if faces is not None:
        keep = np.zeros(len(P), bool)
        for f in faces:
            ax, side = shapes.FACE_AXIS[f]
            keep |= np.isclose(P[:, ax], hi[ax] if side else lo[ax])
        P = P[keep]
    add_free_covering(self, self.transform(P))


def _free_box_faces_2d(self, lo, hi, faces):
    """Free draw mode box faces in a 2-D case (98_free_box_faces_2d): the sections of the
    bottom, top, right and left faces by the plane, drawn in that order as sections of a
    free extrusion (extrude.section_pieces: rint(L/dp) intervals, a face along z as two
    halves), the right face's second half from the middle up; later points remove earlier
    ones closer than extrude.FREE_MIN_DIST*dp (the corners drawn once)."""
    y0 = self.canvas.pmin[1]
    corner = {"bottom": ((lo[0], lo[2]), (hi[0], lo[2])),
              "top": ((lo[0], hi[2]), (hi[0], hi[2])),
              "right": ((hi[0], lo[2]), (hi[0], hi[2])),
              "left": ((lo[0], lo[2]), (lo[0], hi[2]))}
    pieces = []
    for face in ("bottom", "top", "right", "left"):
        if face in faces:
            (ax, az), (bx, bz) = corner[face]
            drawn = extrude.section_pieces(np.array([ax, y0, az]), np.array([bx, y0, bz]),
                                           self.canvas.dp)
            if face == "right" and len(drawn) == 2:
                drawn = [drawn[0], drawn[1][::-1]]
            pieces += drawn
    kept, every = extrude.drawn_in_order(pieces, self.canvas.dp)
    erase_near_free(self, self.transform(every), 0)
    erase_near_free(self, self.transform(kept), FREE_COVERED)
    add_free(self, self.transform(kept))


def drop_free_near(self, g, lo, hi, mask):
    """Lattice particles drawn after free ones remove the free particles closer than
    extrude.FREE_MIN_DIST*dp to them (45_freedrawmode: the bottom rings of a cylinder
    under a wall drawn later; 67_freedraw_over_fluid)."""
    r2 = (extrude.FREE_MIN_DIST * g.dp) ** 2
    full = np.broadcast_to(np.asarray(mask, dtype=bool), tuple(hi - lo + 1))
    for n, (P, code) in enumerate(self.free_points):
        if len(P) == 0:
            continue
        base = np.floor((P - g.origin) / g.dp - extrude.FREE_MIN_DIST).astype(np.int64)
        drop = np.zeros(len(P), dtype=bool)
        for off in np.ndindex(3, 3, 3):
            k = base + np.array(off)
            inside = np.all((k >= lo) & (k <= hi), axis=1)
            near = inside & (((g.pos(k) - P) ** 2).sum(1) < r2)
            kk = k[near] - lo
            hit = np.zeros(len(P), dtype=bool)
            hit[np.flatnonzero(near)] = full[kk[:, 0], kk[:, 1], kk[:, 2]]
            drop |= hit
        if drop.any():
            self.free_points[n] = (P[~drop], code)


def add_free_covering(self, P):
    """Free particles of a box, sphere or cylinder: they empty the lattice nodes closer
    than 0.75 dp to them (mdbc__05_FlowCylinder: the fluid node at the centre, 0.975 dp
    from the inner ring, stays; 80_freedraw_boxes), as those of a free-drawn extrusion."""
    erase_near_free(self, P, FREE_COVERED)
    add_free(self, P)


def add_free(self, P):
    """Adds the free particles P of one drawing; they remove the free particles of earlier
    drawings closer than extrude.FREE_MIN_DIST*dp to them, whatever their mk
    (80_freedraw_boxes: a free box over an earlier one)."""
    if not self.drawpoints or self.kind == "void" or len(P) == 0:
        return
    code = self.current_mk()
    self.used_mk[code] = (self.kind, self.mknum)
    lo = self.canvas.pmin
    hi = self.canvas.pmax
    ok = np.all((P >= lo - 1e-9) & (P <= hi + 1e-9), axis=1)
    r = extrude.FREE_MIN_DIST * self.canvas.dp
    self.free_points = [(Q[~extrude.near(Q, P[ok], r)], c) for Q, c in self.free_points]
    self.free_points.append((P[ok], code))


# --------------------------------------------------------------- round shapes
def h_drawsphere(self, node):
    self.check_attrs(node, {"radius", "objname"})
    self.check_children(node, {"point", "layers"})
    r = self.num(node, "radius", required=True)
    pts = self.points(node)
    if not pts:
        raise self.err(node, "<drawsphere> needs a <point> (the centre)", "<point x= y= z= />")
    c = self.transform(pts[0])[0]
    scale = abs(np.linalg.det(self.matrix[:3, :3])) ** (1 / 3)
    layers = self.layers(node)
    mode = self.drawmode
    for L in (layers or [0.0]) if self.keep_shapes else ():
        self.record(_sphere_triangles(c, r * scale + L * self.canvas.dp))
    if self.freedraw:
        return _free_sphere(self, c, r * scale)
    shell = self.dpctes["ctesphere"]
    self.paint(lambda g: shapes.sphere_mask(g, c, r * scale, mode, layers, shell))


def _ring(rho, z, centre, frame):
    """Points of a circle of radius rho at height z in frame (u, v, w): ceil(2 pi rho / dp)
    points from angle 0 (one point when rho is 0), as GenCase's free draw mode."""
    u, v, w = frame
    n = max(1, int(np.ceil(2 * np.pi * rho - 1e-9)))
    ph = 2 * np.pi * np.arange(n) / n
    return centre + z * w + rho * (np.cos(ph)[:, None] * u + np.sin(ph)[:, None] * v)


def _free_sphere(self, c, r):
    """Free draw mode sphere (45_freedrawmode): shells of radius R = r*i/nr (i = 1..nr, nr =
    extrude.free_intervals(r)), each with latitude rings every pi/m (m the even number
    >= pi*R, from the north pole down to, not including, the south pole), drawn ring
    after ring from the south: a ring's points remove those of the rings drawn before it
    closer than extrude.FREE_MIN_DIST*dp (radius not a multiple of dp: rings 0.734 dp
    apart on a shell of 0.959 dp; conformance README note 26)."""
    dp = self.canvas.dp
    frame = (np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0]))
    nr = extrude.free_intervals(r, dp)
    if self.canvas.dim == 2:
        # a 2-D case: the sphere's circles in the x-z plane of the domain
        _free_circles_2d(self, c, r, nr)
        return
    rings = []
    for i in range(1, nr + 1):
        R = r * i / nr
        Rd = R / dp
        m = int(2 * np.ceil(np.pi * Rd / 2 - 1e-9))
        for k in range(m - 1, -1, -1):
            th = np.pi * k / m
            rings.append(_ring(Rd * np.sin(th), R * np.cos(th) / dp, c / dp, frame) * dp)
    kept, every = extrude.drawn_in_order(rings, dp)
    erase_near_free(self, every, 0)
    erase_near_free(self, kept, FREE_COVERED)
    add_free(self, kept)


def _free_circles_2d(self, centre, r, nr, axis_y=1.0):
    """Free draw mode in a 2-D case: the rings of radius r*i/nr (i = 1..nr) about ``centre``
    in the x-z plane of the domain (a sphere, or a cylinder across that plane), each from
    the point straight above the centre, or below it for a cylinder drawn towards -y
    (``axis_y`` < 0), and on round towards -x (mdbc__05_FlowCylinder: a ring of n points
    has one at +z, so its first point is (n mod 4)/4 of a step past +x; the order of the
    points decides GenCase's idp order in 2-D, gencase.free_order)."""
    dp = self.canvas.dp
    c2 = centre.copy()
    c2[1] = self.canvas.pmin[1]
    fr = (np.array([0, 0, 1.0 if axis_y > 0 else -1.0]), np.array([1.0, 0, 0]),
          np.array([0, 1.0, 0]))
    pts = []
    for i in range(1, nr + 1):
        ring = _ring(r * i / nr / dp, 0.0, c2 / dp, fr) * dp
        # GenCase goes round from the first point towards -x
        pts.append(np.concatenate([ring[:1], ring[:0:-1]]))
    if pts:
        add_free_covering(self, np.vstack(pts))


def _free_cylinder(self, p1, p2, r):
    """Free draw mode cylinder: rings of radius r*i/nr (i = 1..nr) on every level L*j/nl
    above p1 (j = 0..nl, nr and nl from extrude.free_intervals; 67_freedraw_over_fluid, and
    45_freedrawmode where a wall drawn later on the lattice takes the place of the bottom
    level), each from the point of its start direction u (91_free_cylinder_axes)."""
    dp = self.canvas.dp
    axis = p2 - p1
    L = np.linalg.norm(axis)
    w = axis / L
    # the direction GenCase starts every ring from: +x along z (-x towards -z), x cross w
    # for an axis with no x component, w cross y otherwise (probes 91 and 96)
    if w[0] == 0 and w[1] == 0:
        u = np.array([np.sign(w[2]), 0, 0])
    else:
        u = np.cross([1.0, 0, 0], w) if w[0] == 0 else np.cross(w, [0, 1.0, 0])
        u /= np.linalg.norm(u)
    v = np.cross(w, u)
    nr, nl = extrude.free_intervals(r, dp), extrude.free_intervals(L, dp)
    pts = []
    if self.canvas.dim == 2 and abs(w[1]) > 0.999:
        # a 2-D case: the cylinder across the x-z plane is its circles in that plane
        _free_circles_2d(self, p1, r, nr, w[1])
        return
    for j in range(0, nl + 1):
        for i in range(1, nr + 1):
            pts.append(_ring(r * i / nr / dp, L * j / nl / dp, p1 / dp, (u, v, w)) * dp)
    if pts:
        add_free_covering(self, np.vstack(pts))


def mask_bits(self, node):
    text = str(self.attr(node, "mask", "0"))
    v = 0
    for tok in text.split("|"):
        tok = tok.strip()
        if tok:
            try:
                v |= int(float(tok))
            except ValueError:
                raise self.err(node, f"mask='{text}': '{tok}' is not a number",
                               "face numbers joined by |, e.g. mask=\"1|2\"") from None
    return v


def h_drawcylinder(self, node):
    self.check_attrs(node, {"radius", "mask", "objname"})
    self.check_children(node, {"point", "layers"})
    r = self.num(node, "radius", required=True)
    pts = self.points(node)
    if len(pts) != 2:
        raise self.err(node, "<drawcylinder> needs two <point> (the axis ends)",
                       "<point .../><point .../>")
    p = self.transform(np.array(pts))
    mask = mask_bits(self, node)
    layers = self.layers(node)
    mode = self.drawmode
    for L in (layers or [0.0]) if self.keep_shapes else ():
        self.record(_cylinder_triangles(p[0], p[1], r + L * self.canvas.dp, mask))
    if self.freedraw:
        return _free_cylinder(self, p[0], p[1], r)
    tube, cover = self.dpctes["ctecylindertube"], self.dpctes["ctecylindercover"]
    self.paint(lambda g: shapes.cylinder_mask(g, p[0], p[1], r, mode, mask, layers, tube, cover))


def mask_set(self, node):
    """mask="1 | 3": the (1-based) numbers of the faces not drawn."""
    text = str(self.attr(node, "mask", "0"))
    out = set()
    for tok in text.split("|"):
        tok = tok.strip()
        if tok:
            try:
                out.add(int(float(tok)))
            except ValueError:
                raise self.err(node, f"mask='{text}': '{tok}' is not a number",
                               "face numbers joined by |, e.g. mask=\"1|2\"") from None
    out.discard(0)
    return out


def paint_solid(self, verts, faces_idx, node, masked=frozenset()):
    """A convex solid given by faces (vertex index lists, face k+1 = faces_idx[k]): full
    mode = interior + rasterised faces, face mode = faces; a masked solid is hollow
    (only its remaining faces), as GenCase draws them (17_prism, 18_pyramid)."""
    v = np.asarray(verts, dtype=np.float64)
    mode = self.drawmode
    planes = shapes.planes_of_hull(v, faces_idx)
    tris = []
    for i, f in enumerate(faces_idx):
        if (i + 1) in masked:
            continue
        tris += [v[[f[0], f[j], f[j + 1]]] for j in range(1, len(f) - 1)]
    if node.tag != "drawbox":          # drawbox records its own faces
        self.record(np.array(tris))

    def fn(g):
        if mode == "solid":
            return shapes.convex_mask(g, planes, v, "solid")
        if mode == "full" and not masked:
            return shapes.convex_full_mask(g, v, faces_idx)
        return shapes.triangles_surface_mask(g, tris) if tris else None
    self.paint(fn)


def settle_free_lids(canvas, free_points):
    """The lids the final free particles leave on the lattice: GenCase marks the empty
    nodes closer than extrude.FREE_MIN_DIST*dp to the free particles kept once every
    drawing is done, so a free particle removed by a later drawing leaves no lid
    (97_free_points; the nodes it emptied stay empty)."""
    for g in canvas.all_grids():
        g.codes[g.codes == FREE_COVERED] = 0
        for P, _ in free_points:
            if len(P):
                _set_near(g, P, FREE_COVERED)


def _set_near(g, P, code):
    """Sets the nodes of grid g closer than extrude.FREE_MIN_DIST*dp to the points P to
    code."""
    base = np.floor((P - g.origin) / g.dp - extrude.FREE_MIN_DIST).astype(np.int64)
    r2 = (extrude.FREE_MIN_DIST * g.dp) ** 2
    for off in np.ndindex(3, 3, 3):
        k = base + np.array(off)
        hit = (((g.pos(k) - P) ** 2).sum(1) < r2) & np.all((k >= 0) & (k < g.n), axis=1)
        k = k[hit]
        g.codes[k[:, 0], k[:, 1], k[:, 2]] = code


def erase_near_free(self, P, code):
    """Sets the lattice nodes closer than extrude.FREE_MIN_DIST*dp to the free particles P
    to code: 0 (void) for every point drawn, then grid.FREE_COVERED for the points kept,
    whose nodes have no particle of their own but end the fluid column under them as a
    lid (64_extrude_freedraw)."""
    if not self.drawpoints or self.kind == "void" or len(P) == 0:
        return
    for g in self.canvas.all_grids() or self.grids():
        _set_near(g, P, code)


HANDLERS = {
    "drawbox": h_drawbox, "drawsphere": h_drawsphere, "drawcylinder": h_drawcylinder,
}
