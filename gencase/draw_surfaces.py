"""Points, lines, polygons and polyhedra of ``<commands>``: ``<drawpoint(s)>``,
``<drawline(s)>``, ``<drawlineto>``, triangles, quadrilaterals, polygons, strips and fans,
``<drawtriangles>``, ``<drawprism>``, ``<drawpyramid>``, ``<drawbeach>``, ``<drawextrude>``."""

from __future__ import annotations

import numpy as np

from . import extrude, shapes
from .attributes import missing_attribute
from .draw_solids import add_free, erase_near_free, mask_bits, mask_set, paint_solid
from .grid import FREE_COVERED


# --------------------------------------------------------------- points and lines
def h_drawpoint(self, node):
    self.check_attrs(node, {"x", "y", "z"})
    p = self.transform(self.xyz(node))
    if self.freedraw:
        return _free_points(self, p)
    self.paint(lambda g: shapes.points_mask(g, p))


def h_drawpoints(self, node):
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    if self.freedraw:
        return _free_points(self, p)
    self.paint(lambda g: shapes.points_mask(g, p))


def _free_points(self, p):
    """Free draw mode points: each drawn on its own, removing the points drawn before it
    closer than extrude.FREE_MIN_DIST*dp (in one <drawpoints> too), the lattice nodes
    near every point emptied as for a free extrusion."""
    kept, every = extrude.drawn_in_order([q[None, :] for q in np.atleast_2d(p)],
                                         self.canvas.dp)
    erase_near_free(self, every, 0)
    erase_near_free(self, kept, FREE_COVERED)
    return add_free(self, kept)


def _lines(self, pts):
    cte = self.dpctes["cteline"]
    self.paint(lambda g: shapes.union([shapes.segment_mask(g, a, b, cte)
                                       for a, b in zip(pts[:-1], pts[1:])]))


def h_drawline(self, node):
    self.check_children(node, {"point"})
    pts = self.transform(np.array(self.points(node)))
    _lines(self, pts)


def h_drawlines(self, node):
    h_drawline(self, node)


def h_setlinebegin(self, node):
    self.linebegin = self.transform(self.xyz(node))[0]


def h_drawlineto(self, node):
    p = self.transform(self.xyz(node))[0]
    if self.linebegin is None:
        raise self.err(node, "<drawlineto> before any <setlinebegin>",
                       "start the line with <setlinebegin x= y= z= />")
    _lines(self, np.array([self.linebegin, p]))
    self.linebegin = p


# --------------------------------------------------------------- polygons, polyhedra
def _surface(self, tris):
    tris = np.asarray(tris, dtype=np.float64)
    self.record(tris)
    self.paint(lambda g: shapes.triangles_surface_mask(g, tris))


def h_drawtriangle(self, node):
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    _surface(self, [p[:3]])


def h_drawquadri(self, node):
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    _surface(self, [p[[0, 1, 2]], p[[0, 2, 3]]])


def h_drawpolygon(self, node):
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    _surface(self, [p[[0, i, i + 1]] for i in range(1, len(p) - 1)])


def h_drawtrianglesstrip(self, node):
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    _surface(self, [p[i:i + 3] for i in range(len(p) - 2)])


def h_drawtrianglesfan(self, node):
    h_drawpolygon(self, node)


def h_drawtriangles(self, node):
    """<drawtriangles><points><point/>...</points><triangles><triangle x y z/>...
    </triangles>: triangles given by the (0-based) numbers of three of the points (x, y, z
    of <triangle>), drawn as the surface of those triangles (the rule of <drawtriangle>)."""
    self.check_attrs(node, {"objname"})
    self.check_children(node, {"points", "triangles"})
    pn, tn = node.find("points"), node.find("triangles")
    if pn is None or tn is None:
        raise self.err(node, "<drawtriangles> needs <points> and <triangles>",
                       "<points><point x y z/>...</points><triangles><triangle x=\"0\" "
                       "y=\"1\" z=\"2\"/>...</triangles>")
    self.check_children(pn, {"point"})
    self.check_children(tn, {"triangle"})
    pts = self.points(pn)
    tris = []
    for t in tn.children:
        self.check_attrs(t, {"x", "y", "z"})
        idx = []
        for k in ("x", "y", "z"):
            v = self.num(t, k, required=True)
            if v != int(v) or not 0 <= v < len(pts):
                raise self.err(t, f"<triangle {k}='{t.attrib[k]}'>: not the number of a "
                               f"point of <points> ({len(pts)} points)",
                               f"an integer from 0 to {len(pts) - 1}")
            idx.append(int(v))
        tris.append(idx)
    if not tris:
        return
    p = self.transform(np.array(pts))
    _surface(self, p[np.array(tris)])


def h_drawprism(self, node):
    self.check_attrs(node, {"mask", "objname"})
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    n = len(p) // 2
    faces = [list(range(n)), list(range(n, 2 * n))]
    faces += [[i, (i + 1) % n, n + (i + 1) % n, n + i] for i in range(n)]
    paint_solid(self, p, faces, node, mask_set(self, node))


def h_drawpyramid(self, node):
    self.check_attrs(node, {"mask", "objname"})
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    n = len(p) - 1
    faces = [list(range(1, n + 1))] + [[0, 1 + i, 1 + (i + 1) % n] for i in range(n)]
    paint_solid(self, p, faces, node, mask_set(self, node))


def h_drawbeach(self, node):
    """A polygon in x-z (the points; closed) extruded along y from y=0 to the points' y,
    drawn as its surface (16_beach): the side faces of every segment plus the two caps
    (front at y=0: mask bit 1, back: mask bit 2)."""
    self.check_attrs(node, {"mask", "objname"})
    self.check_children(node, {"point"})
    p = np.array(self.points(node))
    if len(p) < 3:
        raise self.err(node, "<drawbeach> needs at least 3 <point>", "the x-z outline")
    mask = mask_bits(self, node)
    y1 = float(p[:, 1].max())
    y0 = 0.0
    front = p.copy()
    front[:, 1] = y0
    back = p.copy()
    back[:, 1] = y1
    n = len(p)
    tris = []
    for i in range(n):
        j = (i + 1) % n
        tris += [np.array([front[i], front[j], back[j]]), np.array([front[i], back[j], back[i]])]
    if not mask & 1:
        tris += [np.array([front[0], front[i], front[i + 1]]) for i in range(1, n - 1)]
    if not mask & 2:
        tris += [np.array([back[0], back[i], back[i + 1]]) for i in range(1, n - 1)]
    t = self.transform(np.array(tris).reshape(-1, 3)).reshape(-1, 3, 3)
    _surface(self, t)


def _point_in_polygon(X, Z, poly):
    inside = np.zeros(X.shape, dtype=bool)
    n = len(poly)
    for i in range(n):
        x1, z1 = poly[i]
        x2, z2 = poly[(i + 1) % n]
        cond = (z1 > Z) != (z2 > Z)
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = x1 + (Z - z1) * (x2 - x1) / (z2 - z1)
        inside ^= cond & (X < xint)
    return inside


def _poly_edge_dist(X, Z, poly, closed=True):
    d = np.full(X.shape, np.inf)
    n = len(poly)
    for i in range(n if closed else n - 1):
        a = poly[i]
        b = poly[(i + 1) % n]
        e = b - a
        ee = e @ e
        t = np.clip(((X - a[0]) * e[0] + (Z - a[1]) * e[1]) / ee if ee > 0 else 0 * X, 0, 1)
        d = np.minimum(d, np.hypot(X - a[0] - t * e[0], Z - a[1] - t * e[1]))
    return d


def _free_extrusion_3d(self, node, p, v, closed, layers):
    """The free particles of a 3-D extrusion and its layers (extrude.free_points); a quad
    too sharp for GenCase is refused as GenCase refuses it."""
    dp = self.canvas.dp
    edges = np.diff(np.vstack([p, p[:1]]) if closed else p, axis=0)
    if layers != [0.0] and np.any(np.abs(edges @ v) > 1e-9 * np.linalg.norm(edges, axis=1)
                                  * np.linalg.norm(v)):
        raise self.err(node.find("layers"), "<layers> of <drawextrude> in free draw mode with "
                       "an extrusion not perpendicular to every segment are not supported "
                       "by this gencase (GenCase offsets their corners otherwise)",
                       "an <extrude> vector perpendicular to the polyline, or the layers on "
                       "the lattice (<setfrdrawmode auto=\"false\">)")
    polylines = [extrude.offset_polyline(p, v / np.linalg.norm(v), L * dp, closed)
                 for L in layers]
    if extrude.too_sharp(polylines, v, closed, dp):
        raise self.err(node, "<drawextrude> in free draw mode with a quad whose points would "
                       "lie closer than 0.75 dp (a side shorter than 1.5 dp, or a layer "
                       "shortened by a sharp corner): GenCase stops with \"Quad is a "
                       "rhomboid too sharp for FreeDrawMode\"",
                       "longer segments, fewer or outward layers, or the lattice "
                       "(<setfrdrawmode auto=\"false\">)")
    return extrude.free_points(polylines, v, closed, dp)


def h_drawextrude(self, node):
    self.check_attrs(node, {"closed", "objname"})
    self.check_children(node, {"point", "extrude", "layers"})
    p = self.transform(np.array(self.points(node)))
    ex = node.find("extrude")
    if ex is None:
        raise self.err(node, "<drawextrude> needs <extrude x= y= z= />", "the extrusion vector")
    v = self.transform(self.xyz(ex))[0] - self.transform(np.zeros(3))[0]
    if "closed" not in node.attrib:           # GenCase reads it without a default
        raise missing_attribute(self.file, node, "closed")
    closed = self.boolean(node, "closed", False)
    layers = self.layers(node) or [0.0]
    dp = self.canvas.dp
    if self.freedraw:
        if self.canvas.dim == 2 and layers != [0.0]:
            raise self.err(node.find("layers"), "<layers> of <drawextrude> in free draw mode "
                           "in a 2-D case are not supported by this gencase",
                           "draw the layers on the lattice (<setfrdrawmode auto=\"false\">)")
        if self.canvas.dim == 2:
            drawn = extrude.free_points_2d(p, v, closed, dp, self.canvas.pmin[1])
            if drawn is None:
                raise self.err(node, "<drawextrude> in free draw mode in a 2-D case with an "
                               "extrusion in the plane of the case (GenCase stops: \"Quad "
                               "is a rhomboid too sharp for FreeDrawMode\")",
                               "an <extrude> vector with a y component, across the plane")
            P, every = drawn
            if not len(every):
                self.warn(f"{self.file}:{node.line}: <drawextrude> in free draw mode does "
                          "not reach the plane of the 2-D case: no particle (as GenCase)")
        else:
            P, every = _free_extrusion_3d(self, node, p, v, closed, layers)
        erase_near_free(self, every, 0)
        erase_near_free(self, P, FREE_COVERED)
        return add_free(self, P)
    vn = v / np.linalg.norm(v)
    tris = []
    for L in layers:
        tris += extrude.surface_triangles(extrude.offset_polyline(p, vn, L * dp, closed), v,
                                          closed)
    _surface(self, tris)


HANDLERS = {
    "drawpoint": h_drawpoint, "drawpoints": h_drawpoints, "drawline": h_drawline,
    "drawlines": h_drawlines, "setlinebegin": h_setlinebegin, "drawlineto": h_drawlineto,
    "drawtriangle": h_drawtriangle, "drawquadri": h_drawquadri, "drawpolygon": h_drawpolygon,
    "drawtrianglesstrip": h_drawtrianglesstrip, "drawtrianglesfan": h_drawtrianglesfan,
    "drawtriangles": h_drawtriangles, "drawprism": h_drawprism, "drawpyramid": h_drawpyramid,
    "drawbeach": h_drawbeach, "drawextrude": h_drawextrude,
}
