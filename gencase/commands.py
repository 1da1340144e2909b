"""The interpreter of ``<geometry><commands>``: GenCase's drawing state machine.

State: the current mk (fluid, bound or void), draw mode, box limit mode, the
transformation matrix (with save/load), active flags, variables and the named lists.
Each drawing command computes its node mask (``gencase.shapes``) on the grids of the
current kind's lattice and paints the current mk there (later drawings overwrite).
"""

from __future__ import annotations

import math
import os

import numpy as np

from sphsolver.errors import InputError, closest_name

from . import dpctes, extrude, meshes, shapes
from .grid import FREE_COVERED, flood

COMMON_ATTRS = {"comment", "units_comment", "if"}
# GenCase reads x, y and z of these without a default ("Attribute 'z' is missing"); of
# <drawscale> and <drawmove> it does not require them
XYZ_REQUIRED = {"point", "size", "endpoint", "move", "scale", "extrude", "setlinebegin",
                "drawpoint"}
XYZ_TAGS = {"point", "size", "endpoint", "move", "scale", "extrude", "drawscale", "drawmove",
            "direction", "setlinebegin", "drawlineto", "drawpoint"}


def warn_unused_attributes(file, node, allowed, warn):
    """GenCase ignores the attributes it does not read (``name`` on <setmkfluid>, ``cmt`` on
    <drawbox>, ``mask`` on <drawsphere>): each one is named in a warning, nothing more.
    '_name' and 'name0' (a disabled copy of an attribute) are GenCase's ways of switching an
    attribute off: silently ignored."""
    for k in node.attrib:
        if k.startswith("_") or k in allowed or k.rstrip("0123456789") in allowed:
            continue
        warn(f"{file}:{node.line}: attribute '{k}' of <{node.tag}> is not used (GenCase "
             f"ignores it; {closest_name(k, allowed)})")


def missing_attribute(file, node, key):
    """The error for an attribute GenCase requires; names a misspelt copy of it if given."""
    near = [k for k in node.attrib if closest_name(k, [key]).startswith("did you mean")]
    given = f" (the attribute '{near[0]}' given is not '{key}')" if near else ""
    return InputError(f"<{node.tag}> needs the attribute '{key}'{given}", file=file,
                      line=node.line, valid=f'write <{node.tag} {key}="..." />')


class Interpreter:
    def __init__(self, canvas, variables, file, mkconfig, lattice, lists, casedir,
                 warn=None):
        self.canvas = canvas
        self.vars = variables
        self.file = file
        self.fluidcount = mkconfig["fluidcount"]
        self.boundcount = mkconfig["boundcount"]
        self.lattice = lattice          # {"bound": 1|2, "fluid": 1|2}
        self.lists = lists
        self.casedir = casedir
        self.warn = warn or (lambda msg: None)
        self.kind = "bound"
        self.mknum = 0
        self.drawmode = "solid"
        self.boxlimit = "inner"
        self.matrix = np.eye(4)
        self.saved = []
        self.drawpoints = True
        self.freedraw = False
        self.nextbound = False
        self.nextfluid = False
        self.linebegin = None
        self.dpctes = dpctes.defaults()      # <setdpctes> constants
        self.dpctes_saved = []
        self.depth = 0
        self.used_mk = {}      # mk -> (kind, number)
        self.free_points = []  # (pos (N,3), mk) drawn off the lattice
        self.drawshapes = True
        self.keep_shapes = True   # False when the case has no <shapeout> (saves memory)
        self.shapemode_kinds = {"bound"}
        self.shapes = []       # (triangles (T,3,3), kind) of the shapes drawn (actual)
        self.shape_files = {}  # shapeout name -> triangles (T,3,3)

    # ------------------------------------------------------------ helpers
    def err(self, node, what, valid=None):
        return InputError(what, file=self.file, line=node.line, valid=valid)

    def attr(self, node, key, default=None, required=False):
        if key in node.attrib:
            return self.vars.substitute(node.attrib[key], self.file, node.line)
        if required:
            raise missing_attribute(self.file, node, key)
        return default

    def num(self, node, key, default=None, required=False):
        v = self.attr(node, key, None, required)
        if v is None:
            return default
        try:
            return float(v)
        except ValueError:
            raise self.err(node, f"<{node.tag} {key}='{v}'>: not a number",
                           "a number or a #expression") from None

    def boolean(self, node, key, default=False):
        v = self.attr(node, key, None)
        if v is None:
            return default
        s = str(v).strip().lower()
        if s in ("true", "1", "yes"):
            return True
        if s in ("false", "0", "no"):
            return False
        raise self.err(node, f"<{node.tag} {key}='{v}'>: not a boolean", "true or false")

    def check_attrs(self, node, allowed):
        warn_unused_attributes(self.file, node, set(allowed) | COMMON_ATTRS, self.warn)

    def check_children(self, node, allowed):
        for c in node.children:
            if c.tag not in allowed:
                raise self.err(c, f"unknown element <{c.tag}> in <{node.tag}>",
                               closest_name(c.tag, allowed))

    def xyz(self, node, default=0.0, keys=("x", "y", "z")):
        if node.tag in XYZ_TAGS:
            self.check_attrs(node, set(keys))
        required = node.tag in XYZ_REQUIRED
        return np.array([self.num(node, k, default, required) for k in keys], dtype=np.float64)

    def points(self, node, tag="point"):
        return [self.xyz(c) for c in node.children if c.tag == tag]

    def layers(self, node):
        c = node.find("layers")
        if c is None:
            return None
        self.check_attrs(c, {"vdp"})
        text = self.attr(c, "vdp", "0")
        out = []
        for tok in str(text).replace(";", ",").split(","):
            tok = tok.strip().rstrip("*")
            if not tok:
                continue
            try:
                out.append(float(tok))
            except ValueError:
                raise self.err(c, f"<layers vdp='{text}'>: '{tok}' is not a number",
                               "a list of offsets in dp such as 0,1,2 or -0.5") from None
        return out

    def transform(self, pts):
        pts = np.atleast_2d(np.asarray(pts, dtype=np.float64))
        return pts @ self.matrix[:3, :3].T + self.matrix[:3, 3]

    def axis_aligned(self):
        m = self.matrix[:3, :3]
        return np.allclose(m - np.diag(np.diag(m)), 0.0, atol=1e-12)

    # ------------------------------------------------------------ mk and painting
    def current_mk(self):
        if self.kind == "void":
            return 0
        if self.kind == "fluid":
            return self.mknum + 1
        return self.mknum + self.fluidcount + 1

    def grids(self, kind=None):
        kind = kind or self.kind
        if kind == "void":
            seen = []
            for k in ("bound", "fluid"):
                for g in self.canvas.grid(self.lattice[k]):
                    if g not in seen:
                        seen.append(g)
            return seen
        return self.canvas.grid(self.lattice[kind])

    def record(self, tris):
        """Keeps the actual geometry of a shape (for <shapeout>) when shapes are active."""
        if self.keep_shapes and self.drawshapes and self.kind != "void" and len(tris):
            self.shapes.append((np.asarray(tris, dtype=np.float64).reshape(-1, 3, 3),
                                self.kind))

    def paint(self, fn, node=None):
        """fn(grid) -> (lo, hi, mask) or None; paints the current mk on each grid."""
        if not self.drawpoints:
            return
        code = self.current_mk()
        if code:
            self.used_mk[code] = (self.kind, self.mknum)
        for g in self.grids():
            r = fn(g)
            if r is not None:
                g.paint(r[0], r[1], r[2], code)
                if code and self.free_points:
                    _drop_free_near(self, g, *r)
        self.after_draw()

    def after_draw(self):
        if self.nextbound and self.kind == "bound":
            self.mknum += 1
        if self.nextfluid and self.kind == "fluid":
            self.mknum += 1

    # ------------------------------------------------------------ running
    def run(self, commands):
        for node in commands:
            self.command(node)

    def command(self, node):
        # the IF option (v5.x): a command with if="expression" runs only when it holds
        if node.tag != "abort" and "if" in node.attrib:
            if not self.vars.evaluate(node.attrib["if"], self.file, node.line):
                return
        h = HANDLERS.get(node.tag)
        if h is None:
            raise self.err(node, f"unknown command <{node.tag}>",
                           closest_name(node.tag, HANDLERS))
        if h is NOT_BUILT:
            why = NOT_BUILT_WHY.get(node.tag.rstrip("0123456789"), NOT_BUILT_WHY.get(node.tag))
            raise self.err(node, f"command <{node.tag}> is not supported by this gencase "
                           "yet (no particles would be made for it)"
                           + (f": {why}" if why else ""),
                           "remove it, or switch it off by renaming it <_" + node.tag + ">")
        dpctes.check_drawing(self, node)
        if self.freedraw and node.tag.startswith(("draw", "fill")) and node.tag not in FREE_OK:
            raise self.err(node, f"<{node.tag}> in free draw mode (<setfrdrawmode "
                           "auto=\"true\">) is not supported by this gencase",
                           "free draw mode supports drawbox, drawsphere, drawcylinder, "
                           "drawpoint, drawpoints, drawextrude; switch it off before this "
                           "command")
        h(self, node)


NOT_BUILT = object()
# why a command is not built: GenCase's rule is not documented well enough to reproduce
# (GenCase_CaseTemplate.xml v5.4 shows the syntax only) and no probe shows it
_CLIP = ("which side of the clipping plane or box is kept, and whether it clips the "
         "shapes or the particles drawn after it, is not documented")
NOT_BUILT_WHY = {
    "drawellipsoid": "the template gives radius= and two <point> without saying what they "
                     "are (foci, axis ends, centre and semi-axes?)",
    "fillfigure": "how <points>/<triangles> bound the fill when the figure is not closed "
                  "(as in the template) is not documented",
    "setpattern": "how a <patterns> string maps onto the lattice (cell order, anchor) is not "
                  "documented",
    "clipdomain": _CLIP, "clipplane": _CLIP, "clipbox": _CLIP,
}
FREE_OK = {"drawbox", "drawsphere", "drawcylinder", "drawpoint", "drawpoints", "drawextrude"}
# GenCase turns by -ang about the axis (right-hand rule reversed), 28_transforms
ROT_SIGN = -1.0


# ====================================================================== handlers
def h_ignore(self, node):
    pass


def h_setshapemode(self, node):
    """'actual | bound': which shapes <shapeout> writes (kinds bound, fluid, void; the
    geometry is always the actual one)."""
    kinds = set()
    for tok in node.text.replace(" ", "").lower().split("|"):
        if tok in ("bound", "fluid", "void"):
            kinds.add(tok)
        elif tok and tok not in ("actual", "real", "dp"):
            raise self.err(node, f"<setshapemode>{node.text}</setshapemode>: unknown '{tok}'",
                           "valid: actual (or real), dp, bound, fluid, void (joined by |)")
    self.shapemode_kinds = kinds or {"bound"}


def h_setdrawmode(self, node):
    self.check_attrs(node, {"mode"})
    mode = str(self.attr(node, "mode", "full")).strip().lower()
    if mode not in ("full", "face", "solid", "wire"):
        raise self.err(node, f"<setdrawmode mode='{mode}'>: unknown mode",
                       "valid: full, face, solid, wire")
    self.drawmode = mode


def h_setboxlimitmode(self, node):
    self.check_attrs(node, {"mode"})
    mode = str(self.attr(node, "mode", "inner")).strip().lower()
    if mode not in ("inner", "full"):
        raise self.err(node, f"<setboxlimitmode mode='{mode}'>", "valid: inner, full")
    self.boxlimit = mode


def _mk_number(self, node, kind):
    self.check_attrs(node, {"mk"})
    v = self.num(node, "mk", required=True)
    if v != int(v) or v < 0:
        raise self.err(node, f"<{node.tag} mk='{v}'>: not a non-negative integer",
                       "an integer mk number")
    v = int(v)
    limit = self.fluidcount if kind == "fluid" else self.boundcount
    if v >= limit:
        raise self.err(node, f"<{node.tag} mk='{v}'> beyond <mkconfig> "
                       f"{'fluidcount' if kind == 'fluid' else 'boundcount'}={limit}",
                       f"an mk from 0 to {limit - 1}")
    return v


def h_setmkfluid(self, node):
    self.mknum = _mk_number(self, node, "fluid")
    self.kind = "fluid"


def h_setmkbound(self, node):
    self.mknum = _mk_number(self, node, "bound")
    self.kind = "bound"


def h_setmkvoid(self, node):
    self.check_attrs(node, set())
    self.kind = "void"


def h_setmknextbound(self, node):
    """next="true": the following drawings take the next mkbound (GenCase v5.0: one
    increment, 42_setactive_resetdraw)."""
    self.check_attrs(node, {"next"})
    if self.boolean(node, "next", True):
        self.mknum = self.mknum + 1 if self.kind == "bound" else 0
        self.kind = "bound"


def h_setmknextfluid(self, node):
    self.check_attrs(node, {"next"})
    if self.boolean(node, "next", True):
        self.mknum = self.mknum + 1 if self.kind == "fluid" else 0
        self.kind = "fluid"


def h_setactive(self, node):
    self.check_attrs(node, {"drawpoints", "drawshapes", "vtkout"})
    self.drawpoints = self.boolean(node, "drawpoints", True)
    self.drawshapes = self.boolean(node, "drawshapes", True)


def h_setfrdrawmode(self, node):
    self.check_attrs(node, {"auto"})
    self.freedraw = self.boolean(node, "auto", False)


# --------------------------------------------------------------- variables
def _vars_of(self, node):
    for k, v in node.attrib.items():
        if k in COMMON_ATTRS or k.startswith("_"):
            continue
        yield k, v


def h_newvar(self, node, const=False):
    for k, v in _vars_of(self, node):
        self.vars.define(k, self.vars.evaluate(v, self.file, node.line), const,
                         self.file, node.line)


def h_newvarcte(self, node):
    h_newvar(self, node, const=True)


def h_newvarstr(self, node):
    for k, v in _vars_of(self, node):
        self.vars.define(k, v, node.tag.endswith("cte"), self.file, node.line)


def h_setvar(self, node):
    for k, v in _vars_of(self, node):
        self.vars.set(k, self.vars.evaluate(v, self.file, node.line), self.file, node.line)


def h_delvar(self, node):
    """<delvar vars="a,b*,c" />: deletes variables (wildcards * and ? allowed)."""
    import fnmatch
    names = []
    if "vars" in node.attrib:
        names = [n.strip() for n in node.attrib["vars"].split(",") if n.strip()]
    names += [k for k, _ in _vars_of(self, node) if k != "vars"]
    for pat in names:
        for k in [k for k in self.vars.values if fnmatch.fnmatchcase(k, pat)]:
            self.vars.values.pop(k, None)
            self.vars.constant.discard(k)


def h_runlist(self, node):
    self.check_attrs(node, {"name", "times"})
    name = self.attr(node, "name", required=True)
    if name not in self.lists:
        raise self.err(node, f"<runlist name='{name}'>: no <list> of that name",
                       closest_name(name, self.lists) if self.lists else
                       "define <list name=...> inside <commands>")
    times = int(self.num(node, "times", 1))
    if self.depth > 50:
        raise self.err(node, "runlist nested too deeply (a list running itself?)",
                       "lists may run other lists, but not recursively")
    self.depth += 1
    for _ in range(times):
        self.run(self.lists[name].children)
    self.depth -= 1


# --------------------------------------------------------------- transforms
def _rot(axis, ang_deg):
    a = np.asarray(axis, dtype=np.float64)
    n = np.linalg.norm(a)
    if n == 0:
        return np.eye(3)
    u = a / n
    t = math.radians(ang_deg) * ROT_SIGN
    c, s = math.cos(t), math.sin(t)
    x, y, z = u
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


def _apply(self, m3=None, t=None):
    M = np.eye(4)
    if m3 is not None:
        M[:3, :3] = m3
    if t is not None:
        M[:3, 3] = t
    self.matrix = self.matrix @ M


def h_move(self, node):
    _apply(self, t=self.xyz(node))


def h_scale(self, node):
    _apply(self, m3=np.diag(self.xyz(node, 1.0)))


def h_rotate(self, node):
    self.check_attrs(node, {"ang", "x", "y", "z", "anglesunits"})
    ang = self.num(node, "ang", 0.0)
    if str(self.attr(node, "anglesunits", "degrees")).startswith("rad"):
        ang = math.degrees(ang)
    _apply(self, m3=_rot([self.num(node, k, required=True) for k in "xyz"], ang))


def h_rotateline(self, node):
    self.check_attrs(node, {"ang", "anglesunits"})
    ang = self.num(node, "ang", 0.0)
    p = self.points(node)
    if len(p) != 2:
        raise self.err(node, "<rotateline> needs two <point>", "the two points of the axis")
    _apply(self, t=p[0])
    _apply(self, m3=_rot(p[1] - p[0], ang))
    _apply(self, t=-p[0])


def h_matrixreset(self, node):
    self.matrix = np.eye(4)


def h_matrixsave(self, node):
    self.saved.append(self.matrix.copy())


def h_matrixload(self, node):
    if self.saved:
        self.matrix = self.saved[-1].copy()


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
        if faces is None:
            a, b = self.transform(lo0)[0], self.transform(hi0)[0]
            _erase_under_free(self, lambda g: _inbox_mask(g, np.minimum(a, b), np.maximum(a, b)))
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
            _solid(self, v, quads, node)
        else:
            tris = []
            for q, nm in zip(quads, names):
                if nm in faces:
                    tris += [v[[q[0], q[1], q[2]]], v[[q[0], q[2], q[3]]]]
            self.paint(lambda g, tris=tris: shapes.triangles_surface_mask(g, tris))


def _box_triangles(lo, hi, faces, off):
    """The actual faces of a box (all six when solid), each moved by off along its normal
    (a solid box grows by off), as triangles."""
    lo = np.asarray(lo, dtype=np.float64).copy()
    hi = np.asarray(hi, dtype=np.float64).copy()
    names = list(shapes.FACES) if faces is None else sorted(faces)
    if faces is None and off:
        lo, hi = lo - off, hi + off
        off = 0.0
    out = []
    for f in names:
        ax, side = shapes.FACE_AXIS[f]
        a, b = [d for d in range(3) if d != ax]
        c = hi[ax] + off if side else lo[ax] - off
        q = np.zeros((4, 3))
        for i, (ua, ub) in enumerate(((lo[a], lo[b]), (hi[a], lo[b]), (hi[a], hi[b]),
                                      (lo[a], hi[b]))):
            q[i, a], q[i, b], q[i, ax] = ua, ub, c
        out += [q[[0, 1, 2]], q[[0, 2, 3]]]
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
    dp = self.canvas.dp
    n = np.maximum(np.rint((hi - lo) / dp).astype(int), 0)
    axes = [lo[d] + np.arange(n[d] + 1) * ((hi[d] - lo[d]) / n[d] if n[d] else 0)
            for d in range(3)]
    P = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    if faces is not None:
        keep = np.zeros(len(P), bool)
        for f in faces:
            ax, side = shapes.FACE_AXIS[f]
            keep |= np.isclose(P[:, ax], hi[ax] if side else lo[ax])
        P = P[keep]
    _add_free(self, self.transform(P))


def _erase_under_free(self, fn):
    """A shape drawn off the lattice takes the place of the lattice nodes it covers
    (fn(grid) -> (lo, hi, mask)), so that no particle overlaps it."""
    if not self.drawpoints or self.kind == "void":
        return
    for g in self.canvas.all_grids() or self.grids():
        r = fn(g)
        if r is not None:
            g.paint(r[0], r[1], r[2], 0)


def _drop_free_near(self, g, lo, hi, mask):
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


def _add_round_free(self, P):
    """Free particles of a sphere or cylinder: they empty the lattice nodes closer than
    0.75 dp to them (mdbc__05_FlowCylinder: the fluid node at the centre, 0.975 dp from
    the inner ring, stays), as those of a free-drawn extrusion."""
    _erase_near_free(self, P, FREE_COVERED)
    _add_free(self, P)


def _add_free(self, P):
    if not self.drawpoints or self.kind == "void" or len(P) == 0:
        return
    code = self.current_mk()
    self.used_mk[code] = (self.kind, self.mknum)
    lo = self.canvas.pmin
    hi = self.canvas.pmax
    ok = np.all((P >= lo - 1e-9) & (P <= hi + 1e-9), axis=1)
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
    self.paint(lambda g: shapes.sphere_mask(g, c, r * scale, mode, layers))


def _inbox_mask(g, a, b):
    rr = g.clip_range(g.index_ceil(a), g.index_floor(b))
    if rr is None:
        return None
    lo, hi = rr
    return lo, hi, True


def _ring(rho, z, centre, frame):
    """Points of a circle of radius rho at height z in frame (u, v, w): ceil(2 pi rho / dp)
    points from angle 0 (one point when rho is 0), as GenCase's free draw mode."""
    u, v, w = frame
    n = max(1, int(np.ceil(2 * np.pi * rho - 1e-9)))
    ph = 2 * np.pi * np.arange(n) / n
    return centre + z * w + rho * (np.cos(ph)[:, None] * u + np.sin(ph)[:, None] * v)


def _free_sphere(self, c, r):
    """Free draw mode sphere (45_freedrawmode): shells at i*dp (i = 1..r/dp), each with
    latitude rings every pi/m (m the even number >= pi*R, from the north pole down to,
    not including, the south pole)."""
    dp = self.canvas.dp
    frame = (np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0]))
    pts = []
    nr = int(np.floor(r / dp + 0.5 + 1e-9))
    if self.canvas.dim == 2:
        # a 2-D case: the sphere's circles in the x-z plane of the domain
        _free_circles_2d(self, c, r, nr)
        return
    for i in range(1, nr + 1):
        R = r * i / nr
        Rd = R / dp
        m = int(2 * np.ceil(np.pi * Rd / 2 - 1e-9))
        for k in range(m):
            th = np.pi * k / m
            pts.append(_ring(Rd * np.sin(th), R * np.cos(th) / dp, c / dp, frame) * dp)
    if pts:
        _add_round_free(self, np.vstack(pts))


def _free_circles_2d(self, centre, r, nr):
    """Free draw mode in a 2-D case: the rings of radius r*i/nr (i = 1..nr) about ``centre``
    in the x-z plane of the domain (a sphere, or a cylinder across that plane), each from
    the point straight above the centre (mdbc__05_FlowCylinder: a ring of n points has
    one at +z, so its first point is (n mod 4)/4 of a step past +x)."""
    dp = self.canvas.dp
    c2 = centre.copy()
    c2[1] = self.canvas.pmin[1]
    fr = (np.array([0, 0, 1.0]), np.array([1.0, 0, 0]), np.array([0, 1.0, 0]))
    pts = [_ring(r * i / nr / dp, 0.0, c2 / dp, fr) * dp for i in range(1, nr + 1)]
    if pts:
        _add_round_free(self, np.vstack(pts))


def _free_cylinder(self, p1, p2, r):
    """Free draw mode cylinder: rings at i*dp (i = 1..r/dp) on every level j*dp above p1
    (j = 0..L/dp; 67_freedraw_over_fluid, and 45_freedrawmode where a wall drawn later on
    the lattice takes the place of the bottom level)."""
    dp = self.canvas.dp
    axis = p2 - p1
    L = np.linalg.norm(axis)
    w = axis / L
    tmp = np.array([1.0, 0, 0]) if abs(w[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(w, tmp)
    u /= np.linalg.norm(u)
    if abs(w[2]) > 0.9:
        u = np.array([1.0, 0, 0])
    v = np.cross(w, u)
    nr = int(np.floor(r / dp + 0.5 + 1e-9))
    nl = int(np.floor(L / dp + 0.5 + 1e-9))
    pts = []
    if self.canvas.dim == 2 and abs(w[1]) > 0.999:
        # a 2-D case: the cylinder across the x-z plane is its circles in that plane
        _free_circles_2d(self, p1, r, nr)
        return
    for j in range(0, nl + 1):
        for i in range(1, nr + 1):
            pts.append(_ring(r * i / nr / dp, L * j / nl / dp, p1 / dp, (u, v, w)) * dp)
    if pts:
        _add_round_free(self, np.vstack(pts))


def _mask_bits(self, node):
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
    mask = _mask_bits(self, node)
    layers = self.layers(node)
    mode = self.drawmode
    for L in (layers or [0.0]) if self.keep_shapes else ():
        self.record(_cylinder_triangles(p[0], p[1], r + L * self.canvas.dp, mask))
    if self.freedraw:
        return _free_cylinder(self, p[0], p[1], r)
    self.paint(lambda g: shapes.cylinder_mask(g, p[0], p[1], r, mode, mask, layers))


# --------------------------------------------------------------- points and lines
def h_drawpoint(self, node):
    self.check_attrs(node, {"x", "y", "z"})
    p = self.transform(self.xyz(node))
    if self.freedraw:
        return _add_free(self, p)
    self.paint(lambda g: shapes.points_mask(g, p))


def h_drawpoints(self, node):
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    if self.freedraw:
        return _add_free(self, p)
    self.paint(lambda g: shapes.points_mask(g, p))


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


def _mask_set(self, node):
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


def _solid(self, verts, faces_idx, node, masked=frozenset()):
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


def h_drawprism(self, node):
    self.check_attrs(node, {"mask", "objname"})
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    n = len(p) // 2
    faces = [list(range(n)), list(range(n, 2 * n))]
    faces += [[i, (i + 1) % n, n + (i + 1) % n, n + i] for i in range(n)]
    _solid(self, p, faces, node, _mask_set(self, node))


def h_drawpyramid(self, node):
    self.check_attrs(node, {"mask", "objname"})
    self.check_children(node, {"point"})
    p = self.transform(np.array(self.points(node)))
    n = len(p) - 1
    faces = [list(range(1, n + 1))] + [[0, 1 + i, 1 + (i + 1) % n] for i in range(n)]
    _solid(self, p, faces, node, _mask_set(self, node))


def h_drawbeach(self, node):
    """A polygon in x-z (the points; closed) extruded along y from y=0 to the points' y,
    drawn as its surface (16_beach): the side faces of every segment plus the two caps
    (front at y=0: mask bit 1, back: mask bit 2)."""
    self.check_attrs(node, {"mask", "objname"})
    self.check_children(node, {"point"})
    p = np.array(self.points(node))
    if len(p) < 3:
        raise self.err(node, "<drawbeach> needs at least 3 <point>", "the x-z outline")
    mask = _mask_bits(self, node)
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
        if self.canvas.dim == 2:
            raise self.err(node, "<drawextrude> in free draw mode in a 2-D case is not "
                           "supported by this gencase (GenCase's spacing of its particles "
                           "along the section there is not the 3-D rule)",
                           "draw it on the lattice (<setfrdrawmode auto=\"false\">)")
        if layers != [0.0]:
            raise self.err(node.find("layers"), "<layers> of <drawextrude> in free draw mode "
                           "is not supported by this gencase (GenCase draws the offset "
                           "layers as trapezoids and stops on sharp ones: \"Quad is a "
                           "rhomboid too sharp for FreeDrawMode\")",
                           "draw the layers on the lattice (<setfrdrawmode auto=\"false\">)")
        P, every = extrude.free_points(p, v, closed, dp)
        _erase_near_free(self, every, 0)
        _erase_near_free(self, P, FREE_COVERED)
        return _add_free(self, P)
    vn = v / np.linalg.norm(v)
    tris = []
    for L in layers:
        tris += extrude.surface_triangles(extrude.offset_polyline(p, vn, L * dp, closed), v,
                                          closed)
    _surface(self, tris)


def _erase_near_free(self, P, code):
    """Sets the lattice nodes closer than extrude.FREE_MIN_DIST*dp to the free particles P
    to code: 0 (void) for every point drawn, then grid.FREE_COVERED for the points kept,
    whose nodes have no particle of their own but end the fluid column under them as a
    lid (64_extrude_freedraw)."""
    if not self.drawpoints or self.kind == "void" or len(P) == 0:
        return
    for g in self.canvas.all_grids() or self.grids():
        base = np.floor((P - g.origin) / g.dp - extrude.FREE_MIN_DIST).astype(np.int64)
        r2 = (extrude.FREE_MIN_DIST * g.dp) ** 2
        for off in np.ndindex(3, 3, 3):
            k = base + np.array(off)
            hit = (((g.pos(k) - P) ** 2).sum(1) < r2) & np.all((k >= 0) & (k < g.n), axis=1)
            k = k[hit]
            g.codes[k[:, 0], k[:, 1], k[:, 2]] = code


def h_drawfilestl(self, node):
    _drawmesh(self, node, "stl")


def h_drawfileply(self, node):
    _drawmesh(self, node, "ply")


def h_drawfilevtk(self, node):
    _drawmesh(self, node, "vtk")


def int_list(text, file, node, key):
    """'0-3' / '4,8,6,9' / '40-42,49': the integers of a list of numbers and ranges (GenCase's
    form of an mk list, e.g. <floating mkbound="51-68">), in the order written."""
    text = str(text).replace(" ", "")
    out = []
    for tok in text.split(","):
        if not tok:
            continue
        a, dash, b = tok.partition("-")
        if not a.isdigit() or (dash and (not b.isdigit() or int(b) < int(a))):
            raise InputError(f"<{node.tag} {key}='{text}'>: '{tok}' is not a number or a "
                             "range", file=file, line=node.line, valid="non-negative numbers "
                             "and ranges joined by commas, e.g. \"0-3,7\"")
        out += list(range(int(a), int(b) + 1)) if b else [int(a)]
    return out


def _int_list(self, node, key):
    return int_list(self.attr(node, key, ""), self.file, node, key)


def h_drawfilevtm(self, node):
    """<drawfilevtm file="S.vtm">: the surfaces of a VTK multiblock file, each drawn as
    <drawfilevtk> draws one (the triangle surface rule).  Without <onlysurfaces> every
    surface is drawn with the current mk; with them only the surfaces they name, by
    number (index="0-3,7": the DataSets in file order, from 0) or by name
    (name="Solid1,Solid2": the DataSets' name), each with the current mk or with the
    mkbound= / mkfluid= numbers given one per surface, in the order listed (index="0-3"
    mkbound="12-15": surface 0 gets mkbound 12, ..., 3 gets 15), or one for all.  The
    surfaces are drawn in file order (later ones overwrite earlier ones at shared nodes).
    <drawscale>, <drawrotate>, <drawmove> act as in <drawfilevtk>."""
    self.check_attrs(node, {"file", "objname"})
    self.check_children(node, {"drawscale", "drawmove", "drawrotate", "drawcenter",
                               "onlysurfaces"})
    fname = self.attr(node, "file", required=True)
    path = fname if os.path.isabs(fname) else os.path.join(self.casedir, fname)
    blocks = meshes.read_vtm(path, self.file, node.line)
    sel = node.findall("onlysurfaces")
    chosen = {}                                  # surface number -> (kind, mknum) or None
    if not sel:
        chosen = {k: None for k, _, _ in blocks}
    names = {}
    for k, name, _ in blocks:
        names.setdefault(name, []).append(k)
    for c in sel:
        self.check_attrs(c, {"index", "name", "mkbound", "mkfluid"})
        nums = _int_list(self, c, "index") if "index" in c.attrib else []
        if "name" in c.attrib:
            for nm in str(self.attr(c, "name")).split(","):
                nm = nm.strip()
                if nm and nm not in names:
                    raise self.err(c, f"<onlysurfaces name='{c.attrib['name']}'>: no surface "
                                   f"named '{nm}' in '{fname}'",
                                   closest_name(nm, [n for n in names if n]))
                nums += names.get(nm, [])
        if not nums:
            raise self.err(c, "<onlysurfaces> names no surface",
                           'index="0-3" or name="Solid1,Solid2"')
        for k in nums:
            if not 0 <= k < len(blocks):
                raise self.err(c, f"<onlysurfaces>: surface {k} is not in '{fname}' "
                               f"({len(blocks)} surfaces)",
                               f"numbers from 0 to {len(blocks) - 1}")
        if "mkbound" in c.attrib and "mkfluid" in c.attrib:
            raise self.err(c, "<onlysurfaces> with both mkbound and mkfluid",
                           "one of them (or neither: the current mk)")
        kind = "bound" if "mkbound" in c.attrib else "fluid" if "mkfluid" in c.attrib else None
        mks = _int_list(self, c, "mk" + kind) if kind else []
        limit = self.fluidcount if kind == "fluid" else self.boundcount
        for m in mks:
            if not 0 <= m < limit:
                raise self.err(c, f"<onlysurfaces mk{kind}='{c.attrib['mk' + kind]}'>: {m} "
                               f"is beyond <mkconfig> {kind}count={limit}",
                               f"mk{kind} numbers from 0 to {limit - 1}")
        if kind and len(mks) not in (1, len(nums)):
            raise self.err(c, f"<onlysurfaces>: {len(mks)} mk{kind} numbers for "
                           f"{len(nums)} surfaces", "one number per surface, or one for all")
        for j, k in enumerate(nums):
            if k in chosen:
                raise self.err(c, f"<onlysurfaces>: surface {k} is selected twice",
                               "name each surface once")
            chosen[k] = (kind, mks[j if len(mks) > 1 else 0]) if kind else None
    saved = (self.kind, self.mknum)
    with_current = False
    for k, _, fpath in blocks:
        if k not in chosen:
            continue
        tris = _mesh_transform(self, node, meshes.read_triangles(fpath, self.file, node.line))
        if chosen[k] is None:
            with_current = True
        else:
            self.kind, self.mknum = chosen[k]
        self.record(tris)
        self.paint(lambda g, t=tris: shapes.triangles_surface_mask(g, t))
        self.kind, self.mknum = saved
    if with_current and self.drawpoints:
        # one drawing for setmknextbound / setmknextfluid, however many surfaces
        self.after_draw()


def _no_drawcenter(self, node):
    c = node.find("drawcenter")
    if c is not None:
        # v5.x <drawcenter>: what it centres (the shape's box, its centroid, or the point
        # about which drawrotate/drawscale act) is not documented; it is not guessed
        raise self.err(c, f"<drawcenter> in <{node.tag}> is not supported by this gencase "
                       "(its meaning is not documented)",
                       "place the shape with <drawmove> instead")


def _mesh_transform(self, node, tris):
    """drawscale, then drawrotate (about x, y, z in that order), then drawmove, then the
    current matrix (the order the probes showed for scale and move: 20_filestl)."""
    _no_drawcenter(self, node)
    sc = node.find("drawscale")
    if sc is not None:
        tris = tris * self.xyz(sc, 1.0)
    rt = node.find("drawrotate")
    if rt is not None:
        self.check_attrs(rt, {"angx", "angy", "angz", "anglesunits"})
        rad = str(self.attr(rt, "anglesunits", "degrees")).lower().startswith("rad")
        for ax, key in ((0, "angx"), (1, "angy"), (2, "angz")):
            ang = self.num(rt, key, 0.0)
            if ang and rad:
                ang = math.degrees(ang)
            if ang:
                axis = np.zeros(3)
                axis[ax] = 1
                tris = tris @ shapes_rot(axis, ang).T
    mv = node.find("drawmove")
    if mv is not None:
        tris = tris + self.xyz(mv)
    return self.transform(tris.reshape(-1, 3)).reshape(-1, 3, 3)


# options of <drawfile*> that GenCase_CaseTemplate.xml shows without saying what particles
# they give: refused (exit 2) rather than silently ignored
_MESH_UNBUILT = {
    "depth": "the advanced mode's depth (which nodes behind the surface, measured how) is "
             "not documented",
    "polyselec": "which cells each selection keeps (otherpolys, polygons) and how points "
                 "and lines are drawn is not documented",
    "onlysurfaces": "it selects the surfaces of a <drawfilevtm>",
}


def _drawmesh(self, node, fmt):
    self.check_attrs(node, {"file", "autofill", "objname", "advanced", "reverse"})
    self.check_children(node, {"drawscale", "drawmove", "drawrotate", "drawcenter",
                               "depth", "polyselec", "onlysurfaces"})
    for c in node.children:
        if c.tag in _MESH_UNBUILT:
            raise self.err(c, f"<{c.tag}> in <{node.tag}> is not supported by this gencase "
                           f"({_MESH_UNBUILT[c.tag]})",
                           f"remove it, or switch it off by renaming it <_{c.tag}>")
    for key in ("advanced", "reverse"):
        if self.boolean(node, key, False):
            raise self.err(node, f"<{node.tag} {key}=\"true\"> is not supported by this "
                           "gencase (the advanced mode's rule for the nodes near the surface "
                           "is not documented)", f"leave {key} out: the surface is drawn by "
                           "the rule of <drawfilestl>")
    fname = self.attr(node, "file", required=True)
    path = fname if os.path.isabs(fname) else os.path.join(self.casedir, fname)
    tris = meshes.read_triangles(path, self.file, node.line)
    tris = _mesh_transform(self, node, tris)
    self.record(tris)
    autofill = self.boolean(node, "autofill", False)
    def fn(g):
        r = shapes.triangles_surface_mask(g, tris)
        if autofill:
            allp = tris.reshape(-1, 3)
            rr = g.clip_range(g.index_floor(allp.min(0)) - 1, g.index_ceil(allp.max(0)) + 1)
            if rr is not None:
                lo, hi = rr
                ins = shapes.mesh_inside_grid(g, tris, lo, hi)
                r = shapes.union([r, (lo, hi, ins)])
        return r
    self.paint(fn)


def read_bathymetry_csv(path, file=None, line=None):
    """The grid of a GenCase bathymetry CSV (xml_format/GenCase_Bathymetry.csv): lines
    starting with '#' are comments; the first row is a label then the X values, every
    further row a Y value then the Z of each X; fields separated by ';' (or ',').
    Returns (x (nx,), y (ny,), z (ny, nx)) float64."""
    if not os.path.exists(path):
        raise InputError(f"bathymetry file '{path}' not found", file=file, line=line,
                         valid="give a path relative to the folder of the case XML")
    rows = []
    with open(path, encoding="latin-1") as f:
        for k, raw in enumerate(f, 1):
            t = raw.strip()
            if not t or t.startswith("#"):
                continue
            sep = ";" if ";" in t else ","
            cells = [c.strip() for c in t.split(sep)]
            while cells and cells[-1] == "":
                cells.pop()
            rows.append((k, cells))
    where = f"bathymetry file '{path}'"
    if len(rows) < 3:
        raise InputError(f"{where}: needs a row of X values and at least two rows of Y and "
                         "Z values", file=file, line=line,
                         valid="'label;x1;x2;...' then 'y;z1;z2;...' rows, as "
                         "GenCase_Bathymetry.csv")
    def nums(k, cells):
        try:
            return [float(c) for c in cells]
        except ValueError:
            raise InputError(f"{where}, line {k}: '{';'.join(cells)}' is not a row of "
                             "numbers", file=file, line=line,
                             valid="numbers separated by ';'") from None
    k0, head = rows[0]
    x = np.array(nums(k0, head[1:]))
    y, z = [], []
    for k, cells in rows[1:]:
        v = nums(k, cells)
        if len(v) != len(x) + 1:
            raise InputError(f"{where}, line {k}: {len(v) - 1} Z values for {len(x)} X "
                             "values", file=file, line=line,
                             valid="one Z value for every X of the first row")
        y.append(v[0])
        z.append(v[1:])
    y, z = np.array(y), np.array(z)
    if len(x) < 2 or np.any(np.diff(x) <= 0) or np.any(np.diff(y) <= 0):
        raise InputError(f"{where}: X and Y values must increase (and be at least two each)",
                         file=file, line=line, valid="increasing X in the first row and "
                         "increasing Y in the first column")
    return x, y, z


def bathymetry_triangles(x, y, z):
    """Two triangles per grid cell, split along the diagonal (x_i, y_j)-(x_i+1, y_j+1)."""
    X, Y = np.meshgrid(x, y)
    P = np.stack([X, Y, z], -1)                        # (ny, nx, 3)
    a, b = P[:-1, :-1], P[:-1, 1:]                     # (x_i, y_j), (x_i+1, y_j)
    c, d = P[1:, 1:], P[1:, :-1]                       # (x_i+1, y_j+1), (x_i, y_j+1)
    t1 = np.stack([a, b, c], -2).reshape(-1, 3, 3)
    t2 = np.stack([a, c, d], -2).reshape(-1, 3, 3)
    return np.concatenate([t1, t2])


def _slice_at_y(tris, y0):
    """Segments (as degenerate triangles a, b, b) where the triangles cross the plane y=y0."""
    out = []
    for T in tris:
        s = T[:, 1] - y0
        pts = []
        for i in range(3):
            j = (i + 1) % 3
            if s[i] == 0:
                pts.append(T[i])
            if s[i] * s[j] < 0:
                t = s[i] / (s[i] - s[j])
                pts.append(T[i] + t * (T[j] - T[i]))
        if len(pts) >= 2:
            pts = np.array(pts)
            o = np.lexsort((pts[:, 2], pts[:, 0]))
            out.append(np.array([pts[o[0]], pts[o[-1]], pts[o[-1]]]))
    return np.array(out).reshape(-1, 3, 3)


def h_drawfilecsv(self, node):
    """<drawfilecsv file mode="bathymetry">: the terrain of a CSV grid (X in the first
    row, Y in the first column, Z the heights; GenCase_Bathymetry.csv) drawn as a surface
    with the rule of drawfilestl (nodes within 0.6 dp of the snapped triangles), after
    <drawscale>, <drawrotate>, <drawmove> and the current matrix.  Each grid cell is two
    triangles split along its (x_i, y_j)-(x_i+1, y_j+1) diagonal: GenCase's split is not
    documented, so on a non-planar cell the nodes near the diagonal may differ from
    GenCase's.  In a 2-D case the terrain's profile along the plane of the case is drawn."""
    self.check_attrs(node, {"file", "mode", "objname"})
    self.check_children(node, {"drawscale", "drawmove", "drawrotate", "drawcenter"})
    mode = str(self.attr(node, "mode", "") or "").strip().lower()
    if mode != "bathymetry":
        raise self.err(node, f"<drawfilecsv mode='{mode}'> is not supported by this gencase",
                       'mode="bathymetry" (a CSV grid of heights)')
    fname = self.attr(node, "file", required=True)
    path = fname if os.path.isabs(fname) else os.path.join(self.casedir, fname)
    x, y, z = read_bathymetry_csv(path, self.file, node.line)
    tris = _mesh_transform(self, node, bathymetry_triangles(x, y, z))
    if self.canvas.dim == 2:
        tris = _slice_at_y(tris, float(self.canvas.pmin[1]))
        if not len(tris):
            self.warn(f"{self.file}:{node.line}: <drawfilecsv> does not reach the plane "
                      f"y={self.canvas.pmin[1]:g} of the 2-D case: nothing drawn")
            return
    self.record(tris)
    self.paint(lambda g: shapes.triangles_surface_mask(g, tris))


def shapes_rot(axis, ang):
    return _rot(axis, ang)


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


def h_mksave(self, node):
    self.mk_saved = (self.kind, self.mknum)


def h_mkload(self, node):
    if getattr(self, "mk_saved", None):
        self.kind, self.mknum = self.mk_saved


def h_varssave(self, node):
    self.vars_saved = (dict(self.vars.values), set(self.vars.constant))


def h_varsload(self, node):
    if getattr(self, "vars_saved", None):
        self.vars.values = dict(self.vars_saved[0])
        self.vars.constant = set(self.vars_saved[1])


def h_statesave(self, node):
    self.state_saved = (self.kind, self.mknum, self.drawmode, self.boxlimit,
                        self.matrix.copy(), self.drawpoints, self.freedraw)


def h_stateload(self, node):
    if getattr(self, "state_saved", None):
        (self.kind, self.mknum, self.drawmode, self.boxlimit, m, self.drawpoints,
         self.freedraw) = self.state_saved
        self.matrix = m.copy()


def h_rotateadv(self, node):
    """Three rotations ang1, ang2, ang3 about the axes named by ``axes`` (e.g. ZYZ),
    intrinsic (about the rotated axes) or extrinsic, optionally about <center>."""
    self.check_attrs(node, {"ang1", "ang2", "ang3", "axes", "intrinsic", "anglesunits"})
    self.check_children(node, {"center"})
    axes = str(self.attr(node, "axes", "XYZ")).upper()
    if len(axes) != 3 or any(a not in "XYZ" for a in axes):
        raise self.err(node, f"<rotateadv axes='{axes}'>", "three of X, Y, Z, e.g. ZYZ")
    angs = [self.num(node, k, 0.0) for k in ("ang1", "ang2", "ang3")]
    if str(self.attr(node, "anglesunits", "degrees")).startswith("rad"):
        angs = [math.degrees(a) for a in angs]
    unit = {"X": (1, 0, 0), "Y": (0, 1, 0), "Z": (0, 0, 1)}
    mats = [_rot(unit[a], ang) for a, ang in zip(axes, angs)]
    R = mats[0] @ mats[1] @ mats[2] if self.boolean(node, "intrinsic", True) \
        else mats[2] @ mats[1] @ mats[0]
    c = node.find("center")
    if c is not None:
        cc = self.xyz(c)
        _apply(self, t=cc)
        _apply(self, m3=R)
        _apply(self, t=-cc)
    else:
        _apply(self, m3=R)


def _shifted(a, d):
    out = np.zeros_like(a)
    src = tuple(slice(max(-s, 0), a.shape[i] - max(s, 0)) for i, s in enumerate(d))
    dst = tuple(slice(max(s, 0), a.shape[i] - max(-s, 0)) for i, s in enumerate(d))
    out[dst] = a[src]
    return out


# --------------------------------------------------------------- output-only commands
def h_shapeout(self, node):
    """Writes the shapes drawn so far (of the kinds of <setshapemode>) as a VTK surface,
    OUTDIR/NAME_<file>_Actual.vtk (as GenCase names it, e.g. for <normals><geometryfile>)."""
    self.check_attrs(node, {"file", "reset", "format", "savenormal"})
    name = self.attr(node, "file", "") or ""
    tris = [t for t, kind in self.shapes if kind in self.shapemode_kinds]
    tris = np.vstack(tris) if tris else np.zeros((0, 3, 3))
    key = (name + "_" if name else "") + "Actual"
    if key in self.shape_files:
        tris = np.vstack([self.shape_files[key], tris])
    self.shape_files[key] = tris
    if self.boolean(node, "reset", False):
        self.shapes = []


def h_resetdraw(self, node):
    # clears the drawn shapes and the drawing state: the draw mode is back to GenCase's
    # default (solid), as 42_setactive_resetdraw shows, and particles are drawn again
    # (the Spheric2Dam/mDBC cases draw shapes only inside a list, then resetdraw)
    self.drawmode = "solid"
    self.drawpoints = True
    self.shapes = []


def h_abort(self, node):
    self.check_attrs(node, {"if", "text"})
    cond = node.attrib.get("if")
    if cond is None or self.vars.evaluate(cond, self.file, node.line):
        raise self.err(node, "the case aborts: " + node.attrib.get("text", "<abort>"),
                       "the condition of <abort> is true; change the case parameters")


HANDLERS = {
    "setshapemode": h_setshapemode, "setdrawmode": h_setdrawmode,
    "setboxlimitmode": h_setboxlimitmode, "setmkfluid": h_setmkfluid,
    "setmkbound": h_setmkbound, "setmkvoid": h_setmkvoid,
    "setmknextbound": h_setmknextbound, "setmknextfluid": h_setmknextfluid,
    "setactive": h_setactive, "setfrdrawmode": h_setfrdrawmode,
    "setnormalinvert": h_ignore, "printf": h_ignore, "exportvar": h_ignore,
    "newvar": h_newvar, "newvarcte": h_newvarcte, "newvarstr": h_newvarstr,
    "newvarstrcte": h_newvarstr, "setvar": h_setvar, "setvarstr": h_newvarstr,
    "delvar": h_delvar, "runlist": h_runlist,
    "move": h_move, "scale": h_scale, "rotate": h_rotate, "rotateline": h_rotateline,
    "matrixreset": h_matrixreset, "matrixsave": h_matrixsave, "matrixload": h_matrixload,
    "drawbox": h_drawbox, "drawsphere": h_drawsphere, "drawcylinder": h_drawcylinder,
    "drawpoint": h_drawpoint, "drawpoints": h_drawpoints, "drawline": h_drawline,
    "drawlines": h_drawlines, "setlinebegin": h_setlinebegin, "drawlineto": h_drawlineto,
    "drawtriangle": h_drawtriangle, "drawquadri": h_drawquadri,
    "drawpolygon": h_drawpolygon, "drawtrianglesstrip": h_drawtrianglesstrip,
    "drawtrianglesfan": h_drawtrianglesfan, "drawtriangles": h_drawtriangles,
    "drawprism": h_drawprism,
    "drawpyramid": h_drawpyramid, "drawbeach": h_drawbeach, "drawextrude": h_drawextrude,
    "drawfilestl": h_drawfilestl, "drawfileply": h_drawfileply, "drawfilevtk": h_drawfilevtk,
    "fillbox": h_fillbox, "fillpoint": h_fillpoint, "fillvoidpoint": h_fillvoidpoint,
    "redraw": h_redraw, "redrawbox": h_redrawbox, "redrawnear": h_redrawnear,
    "shapeout": h_shapeout, "resetdraw": h_resetdraw,
    "drawellipsoid": NOT_BUILT, "drawcone": NOT_BUILT, "drawfilecsv": h_drawfilecsv,
    "drawfilevtm": h_drawfilevtm, "drawbathymetry": NOT_BUILT, "drawwave": NOT_BUILT,
    "drawfigure": NOT_BUILT, "fillprism": h_fillprism, "fillfigure": NOT_BUILT,
    "redrawnearbox": h_redrawnearbox, "setpattern": NOT_BUILT, "drawrotate": NOT_BUILT,
    "rotateadv": h_rotateadv, "rotateaxis": NOT_BUILT, "movecenter": NOT_BUILT,
    **dpctes.HANDLERS, "mksave": h_mksave, "mkload": h_mkload,
    "statesave": h_statesave, "stateload": h_stateload, "varssave": h_varssave,
    "varsload": h_varsload, "clipreset": h_ignore, "clipdomain": NOT_BUILT,
    "clipplane": NOT_BUILT, "clipbox": NOT_BUILT, "setmkbackvoid": NOT_BUILT, "setmkbackfluid": NOT_BUILT,
    "setmkbackbound": NOT_BUILT, "setmkbackclear": NOT_BUILT, "setmknextauto": NOT_BUILT,
    "abort": h_abort, "wait": h_ignore, "debugout": h_ignore, "cellsout": h_ignore,
    "savepoints": h_ignore, "savegrid": h_ignore, "svshapes": h_ignore,
    "pointsmkout": h_ignore,
}
