"""Inlet/outlet XML: the mode constants and the element reader of the ``<inout>`` block
(PHYSICS.md §8.1-8.3).

:class:`ZoneReader` reads numbers, booleans, vectors and value elements of XmlNodes and
raises :class:`sphsolver.errors.InputError` naming the case file, the XML line and what
would be valid; the constants are the option values of DualSPHysics v5.4's ``JSphInOut*``.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError, closest_name

# Velocity modes / profiles (JSphInOutVel)
VEL_FIXED, VEL_VARIABLE, VEL_EXTRAPOLATED, VEL_INTERPOLATED = 0, 1, 2, 3
VEL_MODE_NAMES = {0: "fixed", 1: "variable", 2: "extrapolated", 3: "interpolated"}
PROFILE_UNIFORM, PROFILE_LINEAR, PROFILE_PARABOLIC = 0, 1, 2
PROFILE_NAMES = {0: "uniform", 1: "linear", 2: "parabolic"}
# Density modes
RHO_CONSTANT, RHO_HYDROSTATIC, RHO_EXTRAPOLATED = 0, 1, 2
RHO_MODE_NAMES = {0: "constant", 1: "hydrostatic", 2: "extrapolated"}
# Zsurf modes (ZSURF_UNDEFINED: no <imposezsurf>)
ZSURF_UNDEFINED, ZSURF_FIXED, ZSURF_VARIABLE, ZSURF_CALCULATED = -1, 0, 1, 2
ZSURF_MODE_NAMES = {-1: "undefined", 0: "fixed", 1: "variable", 2: "calculated"}
# Refilling and input treatment
REFILL_SIMPLE_FULL, REFILL_SIMPLE_ZSURF, REFILL_ADVANCED = 0, 1, 2
REFILL_NAMES = {0: "simple-full", 1: "simple-zsurf", 2: "advanced"}
INPUT_NONE, INPUT_CONVERT, INPUT_REMOVE = 0, 1, 2
INPUT_NAMES = {0: "no change", 1: "convert", 2: "remove"}
# Behaviour from the velocity range
BEHAVIOUR_INLET, BEHAVIOUR_OUTLET, BEHAVIOUR_REVERSE, BEHAVIOUR_UNKNOWN = 0, 1, 2, 3
BEHAVIOUR_NAMES = {0: "inlet", 1: "outlet", 2: "reverse", 3: "unknown"}

DIRECTIONS = {"top": (0, 0, 1), "bottom": (0, 0, -1), "right": (1, 0, 0), "left": (-1, 0, 0),
              "back": (0, 1, 0), "front": (0, -1, 0)}
FLOW_UNITS = {"l/s": 1.0, "gal/s": 3.785411784, "gal/min": 3.785411784 / 60.0}


# ----------------------------------------------------------------------------------------
# XML helpers


class ZoneReader:
    """Reads attributes of XmlNodes with errors that name the case file and the line."""

    def __init__(self, source: str):
        self.source = source

    def error(self, node, what, valid=None):
        return InputError(what, file=self.source, line=getattr(node, "line", None) or None,
                          valid=valid)

    def children(self, node, allowed):
        """Active children (tags starting with '_' are comments), checked against allowed."""
        out = []
        for c in node.children:
            if c.tag.startswith("_"):
                continue
            if c.tag not in allowed:
                raise self.error(c, f"<{c.tag}> is not valid inside <{node.tag}>",
                                 closest_name(c.tag, allowed))
            if not self.active(c):
                continue
            out.append(c)
        return out

    def active(self, node) -> bool:
        v = node.get("active")
        if v is None:
            return True
        return self.boolean(node, "active", v)

    def boolean(self, node, key, text):
        t = str(text).strip().lower()
        if t in ("true", "1"):
            return True
        if t in ("false", "0"):
            return False
        raise self.error(node, f"<{node.tag} {key}=\"{text}\"> is not a boolean",
                         "true, false, 1 or 0")

    def number(self, node, key, default=None, kind=float):
        text = node.get(key)
        if text is None:
            if default is None:
                raise self.error(node, f"<{node.tag}> needs the attribute '{key}'",
                                 f"give {key}=\"...\" (a number)")
            return default
        try:
            value = float(str(text).strip())
        except ValueError:
            raise self.error(node, f"<{node.tag} {key}=\"{text}\"> is not a number",
                             "a number (variables written #name must be defined)") from None
        if not math.isfinite(value):
            raise self.error(node, f"<{node.tag} {key}=\"{text}\"> is not finite",
                             "a finite number")
        if kind is int:
            if value != int(value):
                raise self.error(node, f"<{node.tag} {key}=\"{text}\"> is not an integer",
                                 "an integer")
            return int(value)
        return value

    def vec3(self, node, default_y=0.0, dim=3):
        y = self.number(node, "y", default=default_y) if dim == 3 else 0.0
        return np.array([self.number(node, "x", default=0.0), y,
                         self.number(node, "z", default=0.0)], dtype=np.float64)

    def value_element(self, parent, tag, key="value", default=None, kind=float, required=False):
        node = parent.find(tag)
        if node is None or not self.active(node):
            if required:
                raise self.error(parent, f"<{parent.tag}> needs <{tag} {key}=\"...\"/>",
                                 f"add <{tag} {key}=\"...\"/>")
            return default, None
        return self.number(node, key, default=None if default is None else default,
                           kind=kind), node
