"""Fills and redraws of ``<commands>``: ``<fillbox>``, ``<fillprism>``, ``<fillpoint>``,
``<fillvoidpoint>`` (flood fills from a seed, bounded by what is drawn) and ``<redraw>``,
``<redrawbox>``, ``<redrawnear>``, ``<redrawnearbox>`` (repainting what is drawn)."""

from __future__ import annotations

import numpy as np

from . import shapes
from .grid import FREE_COVERED, flood


# --------------------------------------------------------------- fills
def _modefill(self, node):
    c = node.find("modefill")
    if c is not None:
        self.check_attrs(c, set())
    text = c.text if c is not None else "void"
    kinds = set()
    for tok in text.replace(" ", "").lower().split("|"):
        if tok in ("void", "bound", "fluid", "border"):
            kinds.add(tok)
        elif tok:
            raise self.err(c, f"<modefill>{text}</modefill>: unknown '{tok}'",
                           "valid: void, bound, fluid, border (joined by |)")
    return kinds


def _allowed(self, codes, kinds):
    fc = self.fluidcount
    m = np.zeros(codes.shape, dtype=bool)
    if "void" in kinds:
        m |= codes == 0
    if "fluid" in kinds:
        m |= (codes >= 1) & (codes <= fc)
    if "bound" in kinds:
        m |= (codes > fc) & (codes != FREE_COVERED)
    return m


def _fill(self, node, seed, region, kinds, code=None, inside=None):
    """Flood fill from seed through nodes of the given kinds inside region (index box)
    and, with ``inside(g, lo, hi)`` (a mask over that box), only through those nodes."""
    if not self.drawpoints:
        return
    code = self.current_mk() if code is None else code
    if code:
        self.used_mk[code] = (self.kind, self.mknum)
    for g in self.grids():
        k = g.snap(seed)
        if np.any(k < 0) or np.any(k >= g.n):
            raise self.err(node, f"<{node.tag}>: the seed point {tuple(seed)} is outside "
                           "the domain", "a point inside <definition> pointmin..pointmax")
        if region is None:
            lo, hi = np.zeros(3, np.int64), g.n - 1
        else:
            r = g.clip_range(*region(g))
            if r is None:
                continue
            lo, hi = r
        if np.any(k < lo) or np.any(k > hi):
            continue
        sub = g.codes[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1]
        allowed = _allowed(self, sub, kinds)
        if inside is not None:
            allowed &= inside(g, lo, hi)
        seeds = np.zeros(sub.shape, dtype=bool)
        seeds[tuple(k - lo)] = True
        filled = flood(allowed, seeds)
        sub[filled] = code


def h_fillbox(self, node):
    self.check_attrs(node, {"x", "y", "z", "objname"})
    self.check_children(node, {"modefill", "point", "size", "endpoint"})
    seed = self.transform(self.xyz(node))[0]
    p0 = self.xyz(node.find("point")) if node.find("point") is not None else None
    if p0 is None:
        raise self.err(node, "<fillbox> needs a <point>", "<point .../> and <size .../>")
    if node.find("size") is not None:
        p1 = p0 + self.xyz(node.find("size"))
    elif node.find("endpoint") is not None:
        p1 = self.xyz(node.find("endpoint"))
    else:
        raise self.err(node, "<fillbox> needs <size> or <endpoint>", "<size x= y= z= />")
    a, b = self.transform(np.minimum(p0, p1))[0], self.transform(np.maximum(p0, p1))[0]
    a, b = np.minimum(a, b), np.maximum(a, b)
    inner = self.boxlimit == "inner"
    def region(g):
        ka, kb = g.snap(a), g.snap(b)
        if inner:
            ka, kb = ka + 1, kb - 1
            if g.n[1] == 1:
                ka[1], kb[1] = 0, 0
        return ka, kb
    kinds = _modefill(self, node)
    if "border" in kinds:
        # GenCase v5.0 made no particle for a 'border' fill (12_fillbox_modes)
        return
    _fill(self, node, seed, region, kinds)


def h_fillprism(self, node):
    """<fillprism x y z><point/> x 2n<modefill/>: as <fillbox>, with the prism of the
    points (n base points, then the n top points, as <drawprism>) as the region.  The
    vertices snap to nodes as a fillbox's corners do; with setboxlimitmode inner (the
    default) the region is the nodes strictly inside the prism, with full the nodes inside
    or on its faces.  This extends fillbox's rule (11_fillbox_void, 44_boxlimitmode): no
    GenCase probe checks a slanted face."""
    self.check_attrs(node, {"x", "y", "z", "objname"})
    self.check_children(node, {"modefill", "point"})
    seed = self.transform(self.xyz(node))[0]
    pts = self.points(node)
    if len(pts) < 6 or len(pts) % 2:
        raise self.err(node, f"<fillprism> has {len(pts)} <point>",
                       "an even number, at least 6: the base points then the top points")
    p = self.transform(np.array(pts))
    n = len(p) // 2
    faces = [list(range(n)), list(range(n, 2 * n))]
    faces += [[i, (i + 1) % n, n + (i + 1) % n, n + i] for i in range(n)]
    inner = self.boxlimit == "inner"

    def snapped(g):
        V = np.floor((p - g.origin) / g.dp + 0.5 + 1e-6)
        if g.n[1] == 1:        # 2-D: y kept as it is; the region is the prism's section
            V[:, 1] = (p[:, 1] - g.origin[1]) / g.dp
        return V

    def region(g):
        V = snapped(g)
        lo, hi = V.min(0).astype(np.int64), V.max(0).astype(np.int64)
        if g.n[1] == 1:
            lo[1] = hi[1] = 0
        return lo, hi

    def inside(g, lo, hi):
        V = snapped(g)
        planes = shapes.planes_of_hull(V, faces)
        ax = [np.arange(lo[d], hi[d] + 1, dtype=np.float64) for d in range(3)]
        X, Y, Z = np.meshgrid(*ax, indexing="ij")
        m = np.ones(X.shape, dtype=bool)
        for nv, o in planes:
            sd = nv[0] * X + nv[1] * Y + nv[2] * Z - o
            m &= (sd < -1e-9) if inner else (sd <= 1e-9)
        return m
    kinds = _modefill(self, node)
    if "border" in kinds:
        return                 # as fillbox: GenCase v5.0 made no particle (12_fillbox_modes)
    _fill(self, node, seed, region, kinds, inside=inside)


def h_fillpoint(self, node):
    self.check_attrs(node, {"x", "y", "z", "mkfluid", "mkbound"})
    self.check_children(node, {"modefill"})
    seed = self.transform(self.xyz(node))[0]
    kinds = _modefill(self, node)
    # GenCase v5.0 ignores the mkfluid/mkbound attributes: the current mk fills
    _fill(self, node, seed, None, kinds)


def h_fillvoidpoint(self, node):
    self.check_attrs(node, {"x", "y", "z", "mkfluid", "mkbound"})
    seed = self.transform(self.xyz(node))[0]
    _fill(self, node, seed, None, {"void"})


# --------------------------------------------------------------- redraw
def _select_codes(self, node, codes):
    fc = self.fluidcount
    # without an mk filter a redraw changes the particles of the current kind
    if self.kind == "fluid":
        sel = (codes >= 1) & (codes <= fc)
    elif self.kind == "bound":
        sel = codes > fc
    else:
        sel = codes > 0
    if "mkfluid" in node.attrib:
        sel = codes == int(self.num(node, "mkfluid")) + 1
    elif "mkbound" in node.attrib:
        sel = codes == int(self.num(node, "mkbound")) + fc + 1
    elif "mk" in node.attrib:
        sel = codes == int(self.num(node, "mk"))
    tp = self.attr(node, "tp") or self.attr(node, "targettp")
    if tp:
        tp = tp.lower()
        if tp == "fluid":
            sel &= (codes >= 1) & (codes <= fc)
        elif tp == "bound":
            sel &= codes > fc
        elif tp == "void":
            sel = codes == 0
    return sel


def h_redraw(self, node):
    self.check_attrs(node, {"mkfluid", "mkbound", "mk", "tp"})
    code = self.current_mk()
    if code:
        self.used_mk[code] = (self.kind, self.mknum)
    for g in self.canvas.all_grids():
        sel = _select_codes(self, node, g.codes)
        g.codes[sel] = code


def h_redrawbox(self, node):
    self.check_attrs(node, {"mkfluid", "mkbound", "mk", "tp"})
    self.check_children(node, {"point", "size", "endpoint"})
    p0 = self.xyz(node.find("point"))
    p1 = p0 + self.xyz(node.find("size")) if node.find("size") is not None else \
        self.xyz(node.find("endpoint"))
    a, b = self.transform(np.minimum(p0, p1))[0], self.transform(np.maximum(p0, p1))[0]
    code = self.current_mk()
    if code:
        self.used_mk[code] = (self.kind, self.mknum)
    for g in self.canvas.all_grids():
        ka, kb = g.snap(np.minimum(a, b)), g.snap(np.maximum(a, b))
        if self.boxlimit == "inner":     # as fillbox: only nodes strictly inside
            ka, kb = ka + 1, kb - 1
            if g.n[1] == 1:
                ka[1], kb[1] = 0, 0
        r = g.clip_range(ka, kb)
        if r is None:
            continue
        lo, hi = r
        sub = g.codes[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1]
        sel = _select_codes(self, node, sub)
        sub[sel] = code


def h_redrawnear(self, node, region=None):
    """Nodes of the target kind (and mk) next to (26 neighbours) nodes of the border kind
    (and mk) take the current mk; ``times`` repeats it (a thicker layer)."""
    self.check_attrs(node, {"targettp", "targetmk", "bordertp", "bordermk", "maxdist",
                            "times"})
    if node.find("dirfilter") is not None:
        raise self.err(node.find("dirfilter"), "<dirfilter> of <redrawnearbox> is not "
                       "supported by this gencase", "remove it (all directions are used)")
    for _ in range(max(1, int(self.num(node, "times", 1)))):
        _redrawnear_once(self, node, region)


def _redrawnear_once(self, node, region):
    code = self.current_mk()
    if code:
        self.used_mk[code] = (self.kind, self.mknum)
    fc = self.fluidcount
    for g in self.canvas.all_grids():
        c = g.codes
        tt = (self.attr(node, "targettp", "fluid") or "fluid").lower()
        target = (c >= 1) & (c <= fc) if tt == "fluid" else (c > fc if tt == "bound" else c == 0)
        if "targetmk" in node.attrib:
            target &= c == int(self.num(node, "targetmk")) + (1 if tt == "fluid" else fc + 1)
        bt = (self.attr(node, "bordertp", "bound") or "bound").lower()
        border = (c >= 1) & (c <= fc) if bt == "fluid" else (c > fc if bt == "bound" else c == 0)
        if "bordermk" in node.attrib:
            border &= c == int(self.num(node, "bordermk")) + (1 if bt == "fluid" else fc + 1)
        near = np.zeros(c.shape, dtype=bool)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    if dx == dy == dz == 0:
                        continue
                    near |= _shifted(border, (dx, dy, dz))
        sel = target & near
        if region is not None:
            ka, kb = region(g)
            inbox = np.zeros(c.shape, dtype=bool)
            r = g.clip_range(ka, kb)
            if r is not None:
                inbox[r[0][0]:r[1][0] + 1, r[0][1]:r[1][1] + 1, r[0][2]:r[1][2] + 1] = True
            sel &= inbox
        c[sel] = code


def h_redrawnearbox(self, node):
    self.check_children(node, {"point", "size", "endpoint", "dirfilter"})
    p0 = self.xyz(node.find("point"))
    p1 = p0 + self.xyz(node.find("size")) if node.find("size") is not None else \
        self.xyz(node.find("endpoint"))
    a, b = self.transform(np.minimum(p0, p1))[0], self.transform(np.maximum(p0, p1))[0]
    inner = self.boxlimit == "inner"

    def region(g):
        ka, kb = g.snap(np.minimum(a, b)), g.snap(np.maximum(a, b))
        if inner:
            ka, kb = ka + 1, kb - 1
            if g.n[1] == 1:
                ka[1], kb[1] = 0, 0
        return ka, kb
    h_redrawnear(self, node, region)


def _shifted(a, d):
    out = np.zeros_like(a)
    src = tuple(slice(max(-s, 0), a.shape[i] - max(s, 0)) for i, s in enumerate(d))
    dst = tuple(slice(max(s, 0), a.shape[i] - max(-s, 0)) for i, s in enumerate(d))
    out[dst] = a[src]
    return out


HANDLERS = {
    "fillbox": h_fillbox, "fillpoint": h_fillpoint, "fillvoidpoint": h_fillvoidpoint,
    "redraw": h_redraw, "redrawbox": h_redrawbox, "redrawnear": h_redrawnear,
    "fillprism": h_fillprism, "redrawnearbox": h_redrawnearbox,
}
