"""Inlet/outlet zones: the ``<special><inout>`` block parsed into dataclasses (PHYSICS.md §8.1-8.3).

:func:`parse_inout` turns the XmlNode tree that gencase stores under
``CaseData.blocks["inout"]`` into an :class:`InOutConfig`: global options and one
:class:`InOutZone` per ``<inoutzone>`` with its geometry (points of layer 0, direction
``n`` pointing from the buffer into the fluid, permeable plane, width, box limit) and its
imposed quantities (:class:`VelocitySpec`, :class:`DensitySpec`, :class:`ZsurfSpec`).
Every bad or unsupported input raises :class:`sphsolver.errors.InputError` naming the case
file, the XML line and what would be valid.

Units: SI (m, s, kg/m^3, m/s).  Positions float64; the profile coefficients are float32 as
in DualSPHysics (``JSphInOutVel``).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, closest_name

MAX_ZONES = 16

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
# ----------------------------------------------------------------------------------------

class _Reader:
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


# ----------------------------------------------------------------------------------------
# Imposed quantities
# ----------------------------------------------------------------------------------------

def parabola_coefficients(v, z):
    """(a, b, c) of v(z) = a z^2 + b z + c through three points, with the float32 3x3
    inverse of DualSPHysics (``fmath::InverseMatrix3x3``)."""
    z = np.asarray(z, dtype=np.float32)
    m = np.array([[z[0] * z[0], z[0], 1], [z[1] * z[1], z[1], 1], [z[2] * z[2], z[2], 1]],
                 dtype=np.float32)
    det = np.float32(np.linalg.det(m.astype(np.float64)))
    if det == 0:
        return None
    inv = np.linalg.inv(m.astype(np.float64)).astype(np.float32)
    return tuple(np.float32(x) for x in inv @ np.asarray(v, dtype=np.float32))


def profile_coefficients(profile: int, values) -> np.ndarray:
    """float32 (4,) coefficients: uniform (v,0,0), linear (m,b,0), parabolic (a,b,c)."""
    v = [np.float32(x) for x in values]
    if profile == PROFILE_UNIFORM:
        return np.array([v[0], 0, 0, 0], dtype=np.float32)
    if profile == PROFILE_LINEAR:
        v1, v2, z1, z2 = v
        m = np.float32((v2 - v1) / (z2 - z1))
        b = np.float32(v1 - m * z1)
        return np.array([m, b, 0, 0], dtype=np.float32)
    v1, v2, v3, z1, z2, z3 = v
    a, b, c = parabola_coefficients((v1, v2, v3), (z1, z2, z3))
    return np.array([a, b, c, 0], dtype=np.float32)


def eval_profile(profile: int, coefs, z) -> np.ndarray:
    """Speed (float32) of a profile with coefficients ``coefs`` at heights ``z``."""
    z = np.asarray(z, dtype=np.float32)
    c = np.asarray(coefs, dtype=np.float32)
    if profile == PROFILE_UNIFORM:
        return np.full(z.shape, c[0], dtype=np.float32)
    if profile == PROFILE_LINEAR:
        return (c[0] * z + c[1]).astype(np.float32)
    return (c[0] * z * z + c[1] * z + c[2]).astype(np.float32)


@dataclass
class TimeTable:
    """A table of values in time, linear interpolation, constant outside (JLinearValue)."""

    times: np.ndarray           # (nt,) s, increasing
    values: np.ndarray          # (nt, k)
    source: str = ""

    def bracket(self, t: float):
        """(i0, i1, f): the two rows around ``t`` and the fraction between them."""
        ts = self.times
        if t <= ts[0] or ts.size == 1:
            return 0, 0, 0.0
        if t >= ts[-1]:
            return ts.size - 1, ts.size - 1, 0.0
        i1 = int(np.searchsorted(ts, t, side="right"))
        i0 = i1 - 1
        span = ts[i1] - ts[i0]
        return i0, i1, (float((t - ts[i0]) / span) if span > 0 else 0.0)

    def at(self, t: float) -> np.ndarray:
        i0, i1, f = self.bracket(t)
        return self.values[i0] + (self.values[i1] - self.values[i0]) * f


def _read_table_file(reader, node, path, ncols, what):
    """A DualSPHysics data file (CSV with ';' or ',' separators, '#' comments and an
    optional header line): rows of ``ncols`` numbers."""
    if not os.path.exists(path):
        raise reader.error(node, f"{what} file '{path}' not found",
                           "give a path relative to the case XML's folder")
    rows = []
    with open(path, "r", encoding="utf-8", errors="replace") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            parts = [p for p in line.replace(",", ";").replace("\t", ";").split(";")
                     if p.strip() != ""]
            if len(parts) == 1 and " " in parts[0]:
                parts = parts[0].split()
            try:
                nums = [float(p) for p in parts]
            except ValueError:
                if not rows:          # a header line
                    continue
                raise InputError(f"{what}: line is not {ncols} numbers", file=path,
                                 line=lineno, valid=f"{ncols} numbers separated by ';'")
            if len(nums) < ncols:
                raise InputError(f"{what}: {len(nums)} values, expected {ncols}", file=path,
                                 line=lineno, valid=f"{ncols} numbers separated by ';'")
            rows.append(nums[:ncols])
    if not rows:
        raise reader.error(node, f"{what} file '{path}' holds no values",
                           f"rows of {ncols} numbers (time;value...)")
    arr = np.asarray(rows, dtype=np.float64)
    return arr


def _check_times(reader, node, times, what):
    if np.any(np.diff(times) < 0):
        raise reader.error(node, f"{what}: times are not increasing",
                           "list the values in increasing time")


@dataclass
class GridVelocity:
    """Velocity interpolated from a grid in x-z and time (``<gridveldata>`` CSV,
    JSphInOutGridData fmtversion 1): velx (and velz) on nx*nz nodes per time."""

    dpx: float
    dpz: float
    nx: int
    nz: int
    times: np.ndarray              # (nt,)
    velx: np.ndarray               # (nt, nx*nz), node index nz*cx + cz
    velz: np.ndarray | None
    posmin: np.ndarray             # (3,) grid origin
    reset_velz: bool = False
    source: str = ""

    def at_time(self, t: float):
        ts = self.times
        if t <= ts[0] or ts.size == 1:
            i0 = i1 = 0
            f = 0.0
        elif t >= ts[-1]:
            i0 = i1 = ts.size - 1
            f = 0.0
        else:
            i1 = int(np.searchsorted(ts, t, side="right"))
            i0 = i1 - 1
            f = (t - ts[i0]) / (ts[i1] - ts[i0])
        vx = (self.velx[i0] + (self.velx[i1] - self.velx[i0]) * f).astype(np.float32)
        vz = None
        if self.velz is not None:
            vz = (self.velz[i0] + (self.velz[i1] - self.velz[i0]) * f).astype(np.float32)
        return vx, vz

    def interpolate(self, t: float, pos: np.ndarray) -> np.ndarray:
        """Velocity (n,3) float32 at positions (bilinear in x-z as InterpolateVelCpu)."""
        vx, vz = self.at_time(t)
        px = pos[:, 0] - self.posmin[0]
        pz = pos[:, 2] - self.posmin[2]
        nx1, nz1 = self.nx - 1, self.nz - 1
        cx = np.clip((px / self.dpx).astype(np.int64), 0, nx1)
        cz = np.clip((pz / self.dpz).astype(np.int64), 0, nz1)
        fx = px / self.dpx - cx
        fz = pz / self.dpz - cz
        if self.nx == 1:
            fx = np.zeros_like(fx)

        def interp(v):
            cp = self.nz * cx + cz
            v00 = v[cp]
            v01 = np.where(cz < nz1, v[np.minimum(cp + 1, v.size - 1)], v00)
            v10 = np.where(cx < nx1, v[np.minimum(cp + self.nz, v.size - 1)], v00)
            v11 = np.where(cx < nx1, np.where(cz < nz1, v[np.minimum(cp + self.nz + 1,
                                                                       v.size - 1)], v10), v01)
            v0 = fz * (v01 - v00) + v00
            v1 = fz * (v11 - v10) + v10
            return (fx * (v1 - v0) + v0).astype(np.float32)

        out = np.zeros((pos.shape[0], 3), dtype=np.float32)
        out[:, 0] = interp(vx)
        if vz is not None and not self.reset_velz:
            out[:, 2] = interp(vz)
        return out


def read_grid_velocity(reader, node, path) -> GridVelocity:
    if not os.path.exists(path):
        raise reader.error(node, f"grid velocity file '{path}' not found",
                           "give a CSV path relative to the case XML's folder")
    if not path.lower().endswith(".csv"):
        raise reader.error(node, f"grid velocity file '{path}' is not a .csv file",
                           "a CSV file (the .bin form is not implemented by DualSPHysics)")
    lines = []
    with open(path, "r", encoding="utf-8", errors="replace") as f:
        for lineno, raw in enumerate(f, 1):
            s = raw.strip()
            if s and not s.startswith("#"):
                lines.append((lineno, [p.strip() for p in s.replace(",", ";").split(";")]))
    valid = "fmtversion;grid_dpx;grid_dpz;grid_nx;grid_nz;vars, their values, a time header, rows"
    if len(lines) < 3 or lines[0][1][:6] != ["fmtversion", "grid_dpx", "grid_dpz", "grid_nx",
                                             "grid_nz", "vars"]:
        raise InputError("first line is not the grid header", file=path,
                         line=lines[0][0] if lines else 1, valid=valid)
    lineno, head = lines[1]
    try:
        fmt = int(float(head[0]))
        dpx, dpz = float(head[1]), float(head[2])
        nx, nz = int(float(head[3])), int(float(head[4]))
        var = head[5]
    except (ValueError, IndexError):
        raise InputError("grid header values are invalid", file=path, line=lineno,
                         valid=valid) from None
    if fmt != 1:
        raise InputError(f"fmtversion {fmt} is not supported", file=path, line=lineno,
                         valid="fmtversion 1")
    if dpx <= 0 or dpz <= 0 or nx < 1 or nz < 1 or nx > 30 or nz > 1000:
        raise InputError("grid configuration is invalid", file=path, line=lineno,
                         valid="dpx, dpz > 0, 1 <= nx <= 30, 1 <= nz <= 1000")
    if var not in ("velx", "velx velz"):
        raise InputError(f"vars '{var}' is invalid", file=path, line=lineno,
                         valid="'velx' or 'velx velz'")
    usevelz = var == "velx velz"
    npt = nx * nz
    times, vx, vz = [], [], []
    for lineno, parts in lines[2:]:
        try:
            nums = [float(p) for p in parts if p != ""]
        except ValueError:
            if parts and parts[0].lower() == "time":
                continue
            raise InputError("grid data row is not numbers", file=path, line=lineno,
                             valid="time;velx...[;velz...]") from None
        need = 1 + npt * (2 if usevelz else 1)
        if len(nums) < need:
            raise InputError(f"grid data row has {len(nums)} values, expected {need}",
                             file=path, line=lineno, valid="time;velx...[;velz...]")
        if times and nums[0] <= times[-1]:
            raise InputError("grid data times are not increasing", file=path, line=lineno,
                             valid="rows in increasing time")
        times.append(nums[0])
        vx.append(nums[1:1 + npt])
        if usevelz:
            vz.append(nums[1 + npt:1 + 2 * npt])
    if not times:
        raise InputError("grid velocity file holds no data rows", file=path, valid=valid)
    return GridVelocity(dpx=dpx, dpz=dpz, nx=nx, nz=nz, times=np.asarray(times),
                        velx=np.asarray(vx, dtype=np.float32),
                        velz=np.asarray(vz, dtype=np.float32) if usevelz else None,
                        posmin=np.zeros(3), source=path)


@dataclass
class VelocitySpec:
    """``<imposevelocity>``: mode 0 fixed, 1 variable, 2 extrapolated, 3 interpolated.

    profile: uniform/linear/parabolic (modes 0, 1); values: the fixed numbers as written
    (uniform v; linear v,v2,z,z2; parabolic v,v2,v3,z,z2,z3); table: variable values
    (TimeTable with the same columns); flow_to_vel: the factor that turns a flow in l/s
    into m/s (1 when ``<flowvelocity>`` is off, set once the active points are known)."""

    mode: int = VEL_FIXED
    profile: int = PROFILE_UNIFORM
    values: tuple = (0.0,)
    table: TimeTable | None = None
    flow_active: bool = False
    flow_ratio: float = 1.0
    flow_units: float = 1.0
    flow_to_vel: float = 1.0
    grid: GridVelocity | None = None
    line: int = 0

    @property
    def analytic(self) -> bool:
        return self.mode in (VEL_FIXED, VEL_VARIABLE)

    def vel_range(self):
        """(vmin, vmax) of the prescribed speeds; (-inf, inf) when not known."""
        if self.mode == VEL_FIXED:
            nv = {0: 1, 1: 2, 2: 3}[self.profile]
            vs = [np.float32(x) for x in self.values[:nv]]
        elif self.mode == VEL_VARIABLE:
            nv = {0: 1, 1: 2, 2: 3}[self.profile]
            vs = [np.float32(x) for x in self.table.values[:, :nv].ravel()]
        else:
            return -math.inf, math.inf
        return float(min(vs)), float(max(vs))

    def behaviour(self) -> int:
        vmin, vmax = self.vel_range()
        if vmin >= 0 and vmax >= 0:
            return BEHAVIOUR_INLET
        if vmin <= 0 and vmax <= 0:
            return BEHAVIOUR_OUTLET
        if vmin < 0 <= vmax and math.isfinite(vmin) and math.isfinite(vmax):
            return BEHAVIOUR_REVERSE
        return BEHAVIOUR_UNKNOWN

    def coefficients(self, t: float):
        """(c0, c1, t0, t1): float32 profile coefficients at the two table times around
        ``t`` (c1 == c0 for fixed profiles); a flow is converted to m/s here."""
        ncols = {0: 1, 1: 4, 2: 6}[self.profile]
        if self.mode == VEL_FIXED:
            vals = list(self.values[:ncols])
            if self.profile == PROFILE_UNIFORM:
                vals[0] = np.float32(vals[0]) * np.float32(self.flow_to_vel)
            c = profile_coefficients(self.profile, vals)
            return c, c, 0.0, 0.0
        i0, i1, _f = self.table.bracket(t)
        cs = []
        for i in (i0, i1):
            vals = list(self.table.values[i, :ncols])
            if self.profile == PROFILE_UNIFORM:
                vals[0] = np.float32(vals[0]) * np.float32(self.flow_to_vel)
            cs.append(profile_coefficients(self.profile, vals))
        return cs[0], cs[1], float(self.table.times[i0]), float(self.table.times[i1])

    def speed(self, z, t: float) -> np.ndarray:
        """Prescribed speed along n (float32) at heights z and time t (modes 0 and 1):
        the two bracketing profiles evaluated at z, then linear in time."""
        c0, c1, t0, t1 = self.coefficients(t)
        v0 = eval_profile(self.profile, c0, z)
        if self.mode == VEL_FIXED or t1 <= t0:
            return v0
        v1 = eval_profile(self.profile, c1, z)
        f = np.float32((t - t0) / (t1 - t0))
        f = np.float32(min(max(f, 0.0), 1.0))
        return (v0 + (v1 - v0) * f).astype(np.float32)


def _read_velocity(reader, zone_node, base_dir, dim):
    node = zone_node.find("imposevelocity")
    if node is None or not reader.active(node):
        raise reader.error(zone_node, "<inoutzone> needs <imposevelocity mode=\"...\">",
                           "add <imposevelocity mode=\"0|1|2|3\"> (fixed, variable, "
                           "extrapolated, interpolated)")
    mode = reader.number(node, "mode", default=0, kind=int)
    if mode not in VEL_MODE_NAMES:
        raise reader.error(node, f"<imposevelocity mode=\"{mode}\"> is not valid",
                           "0 fixed, 1 variable, 2 extrapolated, 3 interpolated")
    spec = VelocitySpec(mode=mode, line=node.line)
    if mode == VEL_FIXED:
        kids = reader.children(node, ("velocity", "velocity2", "velocity3", "flowvelocity",
                                      "jetcircle"))
        tags = [k.tag for k in kids]
        if "jetcircle" in tags:
            jc = kids[tags.index("jetcircle")]
            raise reader.error(jc, "<jetcircle> is not supported (DualSPHysics v5.4 rejects "
                               "it too: JSphInOutVel accepts velocity, velocity2, velocity3)",
                               "use <velocity>, <velocity2> or <velocity3>")
        prof = [t for t in tags if t in ("velocity", "velocity2", "velocity3")]
        if len(prof) > 1:
            raise reader.error(node, "several definitions for velocity were found",
                               "give one of <velocity>, <velocity2>, <velocity3>")
        if not prof or prof[0] == "velocity":
            vn = node.find("velocity")
            if vn is None:
                raise reader.error(node, "fixed velocity needs <velocity v=\"...\">",
                                   "add <velocity v=\"...\"/>, <velocity2> or <velocity3>")
            spec.profile, spec.values = PROFILE_UNIFORM, (reader.number(vn, "v"),)
        elif prof[0] == "velocity2":
            vn = node.find("velocity2")
            spec.profile = PROFILE_LINEAR
            spec.values = tuple(reader.number(vn, k) for k in ("v", "v2", "z", "z2"))
            if np.float32(spec.values[2]) == np.float32(spec.values[3]):
                raise reader.error(vn, "<velocity2> needs z != z2", "two different heights")
        else:
            vn = node.find("velocity3")
            spec.profile = PROFILE_PARABOLIC
            spec.values = tuple(reader.number(vn, k)
                                for k in ("v", "v2", "v3", "z", "z2", "z3"))
            if parabola_coefficients(spec.values[:3], spec.values[3:]) is None:
                raise reader.error(vn, "<velocity3> heights z, z2, z3 must be different",
                                   "three different heights")
    elif mode == VEL_VARIABLE:
        kids = reader.children(node, ("velocitytimes", "velocitytimes2", "velocitytimes3",
                                      "velocityfile", "velocityfile2", "velocityfile3",
                                      "flowvelocity"))
        defs = [k for k in kids if k.tag != "flowvelocity"]
        if len(defs) > 1:
            raise reader.error(node, "several definitions for velocity were found",
                               "give one <velocitytimes|2|3> or <velocityfile|2|3>")
        if not defs:
            raise reader.error(node, "no definition of the variable velocity was found",
                               "add <velocitytimes> (list of <timevalue>) or <velocityfile>")
        d = defs[0]
        suffix = d.tag[-1] if d.tag[-1] in "23" else ""
        spec.profile = {"": PROFILE_UNIFORM, "2": PROFILE_LINEAR, "3": PROFILE_PARABOLIC}[suffix]
        keys = {"": ("v",), "2": ("v", "v2", "z", "z2"),
                "3": ("v", "v2", "v3", "z", "z2", "z3")}[suffix]
        if d.tag.startswith("velocitytimes"):
            rows = []
            for tv in reader.children(d, ("timevalue",)):
                extra = set(tv.attrib) - set(keys) - {"time", "comment", "units_comment"}
                if extra:
                    raise reader.error(tv, f"<timevalue> attribute '{sorted(extra)[0]}' is "
                                       "not valid here", "valid: time " + " ".join(keys))
                rows.append([reader.number(tv, "time")] + [reader.number(tv, k) for k in keys])
            if not rows:
                raise reader.error(d, f"<{d.tag}> holds no <timevalue>",
                                   "add <timevalue time=\"...\" v=\"...\"/>")
            arr = np.asarray(rows, dtype=np.float64)
            src = ""
        else:
            fname = d.get("file")
            if not fname:
                raise reader.error(d, f"<{d.tag}> needs file=\"...\"", "a CSV file name")
            src = os.path.join(base_dir, fname)
            arr = _read_table_file(reader, d, src, 1 + len(keys), d.tag)
        _check_times(reader, d, arr[:, 0], d.tag)
        spec.table = TimeTable(times=arr[:, 0].copy(), values=arr[:, 1:].copy(), source=src)
        if spec.profile == PROFILE_LINEAR and np.any(
                spec.table.values[:, 2].astype(np.float32) == spec.table.values[:, 3].astype(np.float32)):
            raise reader.error(d, "linear velocity needs z != z2 in every row",
                               "two different heights")
        if spec.profile == PROFILE_PARABOLIC:
            for row in spec.table.values:
                if parabola_coefficients(row[:3], row[3:]) is None:
                    raise reader.error(d, "parabolic velocity needs three different heights "
                                       "in every row", "z, z2, z3 different")
    elif mode == VEL_INTERPOLATED:
        kids = reader.children(node, ("gridveldata", "gridresetvelz", "gridposzero"))
        gd = node.find("gridveldata")
        if gd is None or not gd.get("file"):
            raise reader.error(node, "interpolated velocity needs <gridveldata file=\"...\">",
                               "a CSV grid velocity file")
        spec.grid = read_grid_velocity(reader, gd, os.path.join(base_dir, gd.get("file")))
        rz = node.find("gridresetvelz")
        if rz is not None and reader.active(rz):
            spec.grid.reset_velz = reader.boolean(rz, "value", rz.get("value", "false"))
        gz = node.find("gridposzero")
        if gz is not None and reader.active(gz):
            spec.grid.posmin = np.array([reader.number(gz, "x", 0.0), 0.0,
                                         reader.number(gz, "z", 0.0)])
        del kids
    else:   # extrapolated
        reader.children(node, ("velocity", "velocity2", "velocity3"))   # ignored values
    fv = node.find("flowvelocity")
    if fv is not None and reader.active(fv):
        extra = set(fv.attrib) - {"active", "units", "ratio", "comment"}
        if extra:
            raise reader.error(fv, f"<flowvelocity> attribute '{sorted(extra)[0]}' is not "
                               "valid", "valid: active, units, ratio")
        spec.flow_active = reader.boolean(fv, "active", fv.get("active", "false"))
        if spec.flow_active:
            if mode not in (VEL_FIXED, VEL_VARIABLE):
                raise reader.error(fv, "flow velocity is only supported by fixed or variable "
                                   "velocity", "imposevelocity mode 0 or 1")
            if spec.profile != PROFILE_UNIFORM:
                raise reader.error(fv, "flow velocity is only supported by a uniform profile",
                                   "use <velocity> or <velocitytimes>")
            spec.flow_ratio = reader.number(fv, "ratio", default=1.0)
            units = fv.get("units", "l/s").strip().lower()
            if units not in FLOW_UNITS:
                raise reader.error(fv, f"<flowvelocity units=\"{units}\"> is not valid",
                                   "l/s, gal/s or gal/min")
            spec.flow_units = FLOW_UNITS[units]
    return spec


@dataclass
class DensitySpec:
    """``<imposerhop mode>``: 0 rho0, 1 hydrostatic from zsurf, 2 extrapolated."""

    mode: int = RHO_CONSTANT
    line: int = 0


@dataclass
class ZsurfSpec:
    """``<imposezsurf mode>``: undefined (no element: +inf), 0 fixed, 1 variable in time,
    2 calculated from the fluid in front of the zone."""

    mode: int = ZSURF_UNDEFINED
    value: float = math.inf          # fixed value, or zsurf0 for calculated
    table: TimeTable | None = None
    zmin: float | None = None        # calculated: gauge bottom (None: zone bottom)
    fit: float = 0.0                 # calculated: <zsurffit> (m), read, not applied (v5.4)
    remove: bool = False             # delete buffer/fluid particles above zsurf
    savevtk: bool = False
    line: int = 0

    @property
    def defined(self) -> bool:
        return self.mode != ZSURF_UNDEFINED

    def at(self, t: float, current: float) -> float:
        if self.mode == ZSURF_UNDEFINED:
            return math.inf
        if self.mode == ZSURF_FIXED:
            return self.value
        if self.mode == ZSURF_VARIABLE:
            return float(self.table.at(t)[0])
        return current


def _read_zsurf(reader, zone_node, base_dir, dp):
    node = zone_node.find("imposezsurf")
    if node is None or not reader.active(node):
        return ZsurfSpec()
    mode = reader.number(node, "mode", default=0, kind=int)
    if mode not in (0, 1, 2):
        raise reader.error(node, f"<imposezsurf mode=\"{mode}\"> is not valid",
                           "0 fixed, 1 variable, 2 calculated")
    spec = ZsurfSpec(mode=mode, line=node.line)
    common = ("savevtk", "remove")
    if mode == ZSURF_FIXED:
        reader.children(node, ("zsurf",) + common)
        spec.value, _ = reader.value_element(node, "zsurf", required=True)
    elif mode == ZSURF_VARIABLE:
        kids = reader.children(node, ("zsurftimes", "zsurffile") + common)
        defs = [k for k in kids if k.tag in ("zsurftimes", "zsurffile")]
        if len(defs) != 1:
            raise reader.error(node, "variable zsurf needs one <zsurftimes> or <zsurffile>",
                               "a list of <timevalue time zsurf> or a file time;zsurf")
        d = defs[0]
        if d.tag == "zsurftimes":
            rows = [[reader.number(tv, "time"), reader.number(tv, "zsurf")]
                    for tv in reader.children(d, ("timevalue",))]
            if not rows:
                raise reader.error(d, "<zsurftimes> holds no <timevalue>",
                                   "add <timevalue time=\"...\" zsurf=\"...\"/>")
            arr = np.asarray(rows, dtype=np.float64)
            src = ""
        else:
            if not d.get("file"):
                raise reader.error(d, "<zsurffile> needs file=\"...\"", "a CSV file name")
            src = os.path.join(base_dir, d.get("file"))
            arr = _read_table_file(reader, d, src, 2, "zsurffile")
        _check_times(reader, d, arr[:, 0], d.tag)
        spec.table = TimeTable(times=arr[:, 0].copy(), values=arr[:, 1:].copy(), source=src)
        spec.value = float(spec.table.values[0, 0])
    else:
        reader.children(node, ("zsurf0", "zsurfmin", "zsurffit") + common)
        spec.value, _ = reader.value_element(node, "zsurf0", required=True)
        spec.zmin, _ = reader.value_element(node, "zsurfmin", default=None)
        fit = node.find("zsurffit")
        spec.fit = 0.5 * dp
        if fit is not None and reader.active(fit):
            if fit.get("value") is not None:
                spec.fit = reader.number(fit, "value")
            else:
                spec.fit = reader.number(fit, "valuedp", default=0.5) * dp
    rm = node.find("remove")
    if rm is not None and reader.active(rm):
        spec.remove = reader.boolean(rm, "value", rm.get("value", "false"))
    sv = node.find("savevtk")
    if sv is not None and reader.active(sv):
        spec.savevtk = reader.boolean(sv, "value", sv.get("value", "false"))
    return spec


# ----------------------------------------------------------------------------------------
# Geometry
# ----------------------------------------------------------------------------------------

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


@dataclass
class InOutZone:
    """One ``<inoutzone>``: geometry, options and imposed quantities.

    points: (np,3) float64 layer-0 positions; direction: unit n (buffer -> fluid);
    plane_point: a point of the permeable plane (points[0] + dp/2 n); width = layers*dp;
    box_min/box_max: the zone box limit (axis-aligned, m)."""

    index: int
    line: int
    shape: str
    points: np.ndarray
    direction: np.ndarray
    plane_point: np.ndarray
    layers: int
    width: float
    box_min: np.ndarray
    box_max: np.ndarray
    refilling: int
    input_treatment: int
    velocity: VelocitySpec
    density: DensitySpec
    zsurf: ZsurfSpec
    mkfluid: int = -1                 # the mkfluid of <particles>, -1 for geometric zones
    mk: int = 1                       # mk given to the particles this zone creates
    radius: float = 0.0               # circle zones
    transform_info: str = ""
    behaviour: int = BEHAVIOUR_UNKNOWN
    gauge_point: np.ndarray | None = None   # calculated zsurf: gauge base position
    gauge_top: float = 0.0                  # calculated zsurf: top of the gauge (m)

    def plane_distance(self, pos):
        """n.(x - x_plane): negative behind the plane (in the buffer)."""
        return (pos - self.plane_point) @ self.direction

    def in_box(self, pos):
        return np.all((pos >= self.box_min) & (pos <= self.box_max), axis=1)

    def in_zone(self, pos, use_box_limit=True):
        inside = self.plane_distance(pos) < 0
        if use_box_limit:
            inside &= self.in_box(pos)
        return inside

    def describe(self) -> list:
        v = self.velocity
        lines = [f"zone {self.index} (line {self.line}): {self.shape}"
                 + (f" mkfluid={self.mkfluid}" if self.mkfluid >= 0 else "")
                 + f", {self.points.shape[0]} points, direction ({self.direction[0]:g},"
                 f"{self.direction[1]:g},{self.direction[2]:g}), layers {self.layers}"
                 f" (width {self.width:g} m), {BEHAVIOUR_NAMES[self.behaviour]}",
                 f"  refilling {REFILL_NAMES[self.refilling]}, input treatment "
                 f"{INPUT_NAMES[self.input_treatment]}",
                 f"  velocity {VEL_MODE_NAMES[v.mode]}"
                 + (f" {PROFILE_NAMES[v.profile]} {v.values if v.mode == 0 else ''}"
                    if v.analytic else "")
                 + (" (flow)" if v.flow_active else ""),
                 f"  density {RHO_MODE_NAMES[self.density.mode]}, zsurf "
                 f"{ZSURF_MODE_NAMES[self.zsurf.mode]}"
                 + (f" {self.zsurf.value:g} m" if self.zsurf.defined else "")
                 + (" remove-above" if self.zsurf.remove else "")]
        if self.transform_info:
            lines.append("  " + self.transform_info)
        return lines


@dataclass
class InOutConfig:
    """The whole ``<inout>`` block (PHYSICS.md §8.1)."""

    zones: list
    use_box_limit: bool = True
    free_centre: np.ndarray | None = None
    determ_limit: float = 1e3
    extrapolate_mode: int = 1
    refilling_rate: int = 10
    memory_resize: tuple = (2.0, 4.0)
    resize_time: float = 0.0
    source: str = ""

    def describe(self) -> list:
        lines = [f"inout: {len(self.zones)} zones, determlimit {self.determ_limit:g} "
                 f"({'first' if self.determ_limit < 1 else 'zeroth'} order), extrapolatemode "
                 f"{self.extrapolate_mode}, refillingrate {self.refilling_rate}, useboxlimit "
                 f"{self.use_box_limit}"]
        for z in self.zones:
            lines += z.describe()
        return lines


@dataclass
class CaseGeometry:
    """What the parser needs from the case: dim, dp, h, constants, particles, limits."""

    dim: int
    dp: float
    h: float
    rho0: float
    B: float
    gamma: float
    gravity: np.ndarray
    pos: np.ndarray
    mk: np.ndarray
    type: np.ndarray
    domain_min: np.ndarray
    domain_max: np.ndarray
    fluid_mk_first: int = 1
    mkfluid_to_mk: dict = field(default_factory=dict)

    @classmethod
    def from_case(cls, case, domain=None):
        """``domain``: (pointmin, pointmax) of the simulation (the solver's, from the
        particle box and <simulationdomain>); default the case's pointmin/pointmax."""
        c = case.constants
        p = case.particles
        pos = np.asarray(p["pos"], dtype=np.float64)
        mkmap = {}
        for b in case.mk_blocks:
            if b.mkfluid >= 0:
                mkmap[int(b.mkfluid)] = int(b.mk)
        fluid_mks = sorted(mkmap.values())
        if domain is not None:
            dmin = np.asarray(domain[0], dtype=np.float64).reshape(3)
            dmax = np.asarray(domain[1], dtype=np.float64).reshape(3)
        elif "pointmin" in c and "pointmax" in c:
            dmin = np.asarray(c["pointmin"], dtype=np.float64).reshape(3)
            dmax = np.asarray(c["pointmax"], dtype=np.float64).reshape(3)
        elif pos.size:
            dmin, dmax = pos.min(axis=0), pos.max(axis=0)
        else:
            dmin = dmax = np.zeros(3)
        return cls(dim=int(c["dim"]), dp=float(c["dp"]), h=float(c["h"]),
                   rho0=float(c["rho0"]), B=float(c["B"]), gamma=float(c["gamma"]),
                   gravity=np.asarray(c.get("gravity", (0, 0, -9.81)), dtype=np.float64),
                   pos=pos, mk=np.asarray(p["mk"]), type=np.asarray(p["type"]),
                   domain_min=dmin, domain_max=dmax,
                   fluid_mk_first=fluid_mks[0] if fluid_mks else 1, mkfluid_to_mk=mkmap)


def _check_in_plane(reader, node, points, n, dp, dim):
    d = (points - points[0]) @ n
    if np.max(np.abs(d)) > 0.01 * dp:
        what = "line" if dim == 2 else "plane"
        raise reader.error(node, f"all inlet points must be on the same {what} orthogonal to "
                           f"the direction (largest distance {np.max(np.abs(d)):.3g} m)",
                           "points of one face of the fluid, or a direction normal to it")


def _box_limit(points, n, dp, layers, dim):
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


def _zone_points(reader, zone_node, geo: CaseGeometry, layers):
    """(shape, points, direction, mkfluid, radius, transform info) of a zone."""
    dim, dp = geo.dim, geo.dp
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
    if dim == 3 and znode.tag != "zone2d" and False:
        pass
    if dim == 3 and znode.tag == "zone2d":
        raise reader.error(znode, "<zone2d> in a 3-D case", "use <zone3d> with <box>, "
                           "<circle> or <particles>")
    allowed = ("particles", "line") if dim == 2 else ("particles", "box", "circle")
    shapes = reader.children(znode, allowed)
    if len(shapes) != 1:
        raise reader.error(znode, f"<{znode.tag}> needs exactly one shape "
                           f"({len(shapes)} given)", "one of " + ", ".join(allowed))
    sh = shapes[0]
    mkfluid = -1
    radius = 0.0
    if sh.tag == "particles":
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
        default_centre = np.zeros(3)
    elif sh.tag == "line":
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
        points = p1 + np.outer(np.arange(npt), unit * spacing)
        default_centre = p1
    elif sh.tag == "box":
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
        default_centre = np.zeros(3)
    else:   # circle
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
        points = np.concatenate(pts)
        default_centre = np.zeros(3)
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
    # Points and layers must lie inside the domain (CheckPoints).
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
    return sh.tag, points, n, mkfluid, radius, info


def parse_inout(node, geo: CaseGeometry, source: str = "", base_dir: str = "") -> InOutConfig:
    """The ``<inout>`` XmlNode parsed and checked (PHYSICS.md §8.1-8.2)."""
    reader = _Reader(source)
    if node is None:
        raise InputError("no <inout> block", file=source, valid="<special><inout>")
    if node.tag != "inout":
        raise reader.error(node, f"expected <inout>, found <{node.tag}>", "<inout>")
    extra = set(node.attrib) - {"active", "resizetime", "comment"}
    if extra:
        raise reader.error(node, f"<inout> attribute '{sorted(extra)[0]}' is not valid",
                           "valid: active, resizetime")
    legacy = ("userefilling", "convertfluid", "inputtreatment_old", "imposevel")
    for c in node.children:
        if c.tag in legacy or any(g.tag in ("userefilling", "convertfluid")
                                  for g in c.children):
            bad = c if c.tag in legacy else next(g for g in c.children
                                                 if g.tag in ("userefilling", "convertfluid"))
            raise reader.error(bad, f"<{bad.tag}> is a DualSPHysics v4 option that v5.4 rejects",
                               "use <refilling> and <inputtreatment> (see _FmtXML_InOut.xml)")
    kids = reader.children(node, ("memoryresize", "useboxlimit", "determlimit",
                                  "extrapolatemode", "refillingrate", "inoutzone"))
    cfg = InOutConfig(zones=[], source=source)
    cfg.resize_time = reader.number(node, "resizetime", default=0.0)
    for c in kids:
        if c.tag == "memoryresize":
            s0 = reader.number(c, "size0", default=2.0)
            s = reader.number(c, "size", default=4.0)
            if s0 < 0 or s < 0:
                raise reader.error(c, "memoryresize sizes must be >= 0", "size0, size >= 0")
            cfg.memory_resize = (s0, s)
        elif c.tag == "useboxlimit":
            cfg.use_box_limit = reader.boolean(c, "value", c.get("value", "true"))
            reader.children(c, ("freecentre",))
            fc = c.find("freecentre")
            if fc is not None and reader.active(fc):
                cfg.free_centre = reader.vec3(fc)
        elif c.tag == "determlimit":
            cfg.determ_limit = reader.number(c, "value")
            if cfg.determ_limit <= 0:
                raise reader.error(c, "determlimit must be positive",
                                   "1e-3 (first order) or 1e+3 (zeroth order)")
        elif c.tag == "extrapolatemode":
            cfg.extrapolate_mode = reader.number(c, "value", kind=int)
            if cfg.extrapolate_mode not in (1, 2, 3):
                raise reader.error(c, f"extrapolatemode {cfg.extrapolate_mode} is not valid",
                                   "1 fast-single, 2 single, 3 double")
        elif c.tag == "refillingrate":
            cfg.refilling_rate = reader.number(c, "value", kind=int)
            if cfg.refilling_rate < 1:
                raise reader.error(c, "refillingrate must be >= 1", "a positive integer")
    zone_nodes = [c for c in kids if c.tag == "inoutzone"]
    if not zone_nodes:
        raise reader.error(node, "<inout> has no active <inoutzone>", "add an <inoutzone>")
    if len(zone_nodes) > MAX_ZONES:
        raise reader.error(zone_nodes[MAX_ZONES], f"{len(zone_nodes)} zones, at most "
                           f"{MAX_ZONES} are allowed", f"at most {MAX_ZONES} <inoutzone>")
    base_dir = base_dir or (os.path.dirname(os.path.abspath(source)) if source else ".")
    centre = cfg.free_centre if cfg.free_centre is not None else \
        (geo.domain_min + geo.domain_max) / 2
    for i, zn in enumerate(zone_nodes):
        cfg.zones.append(_parse_zone(reader, zn, i, geo, base_dir, cfg.use_box_limit, centre))
    return cfg


def _parse_zone(reader, zn, index, geo, base_dir, use_box_limit, free_centre):
    reader.children(zn, ("refilling", "inputtreatment", "layers", "zone2d", "zone3d",
                         "imposevelocity", "imposerhop", "imposezsurf"))
    refilling, rn = reader.value_element(zn, "refilling", kind=int, required=True)
    if refilling not in REFILL_NAMES:
        raise reader.error(rn, f"refilling {refilling} is not valid",
                           "0 simple full, 1 simple below zsurf, 2 advanced")
    treatment, tn = reader.value_element(zn, "inputtreatment", kind=int, required=True)
    if treatment not in INPUT_NAMES:
        raise reader.error(tn, f"inputtreatment {treatment} is not valid",
                           "0 no changes, 1 convert fluid, 2 remove fluid")
    layers, ln = reader.value_element(zn, "layers", kind=int, required=True)
    if not 1 <= layers <= 250:
        raise reader.error(ln, f"layers {layers} is not valid", "1 to 250 layers")
    shape, points, n, mkfluid, radius, info = _zone_points(reader, zn, geo, layers)
    velocity = _read_velocity(reader, zn, base_dir, geo.dim)
    rh = zn.find("imposerhop")
    density = DensitySpec()
    if rh is not None and reader.active(rh):
        reader.children(rh, ())
        density.mode = reader.number(rh, "mode", default=0, kind=int)
        density.line = rh.line
        if density.mode not in RHO_MODE_NAMES:
            raise reader.error(rh, f"<imposerhop mode=\"{density.mode}\"> is not valid",
                               "0 constant, 1 hydrostatic, 2 extrapolated")
    zsurf = _read_zsurf(reader, zn, base_dir, geo.dp)
    width = layers * geo.dp
    bmin, bmax = _box_limit(points, n, geo.dp, layers, geo.dim)
    if use_box_limit:
        # Extend the box to infinity on the sides facing away from the free centre, so that
        # particles leaving the buffer sideways beyond the plane stay inside the zone.
        for ax in range(3):
            if geo.dim == 2 and ax == 1:
                continue
            if bmax[ax] < free_centre[ax] and n[ax] > 0.5:
                bmin[ax] = -np.inf
            if bmin[ax] > free_centre[ax] and n[ax] < -0.5:
                bmax[ax] = np.inf
    if geo.dim == 2:
        bmin[1], bmax[1] = -np.inf, np.inf
    zone = InOutZone(index=index, line=zn.line, shape=shape, points=points, direction=n,
                     plane_point=points[0] + n * geo.dp / 2, layers=layers, width=width,
                     box_min=bmin, box_max=bmax, refilling=refilling,
                     input_treatment=treatment, velocity=velocity, density=density,
                     zsurf=zsurf, mkfluid=mkfluid,
                     mk=geo.mkfluid_to_mk.get(mkfluid, geo.fluid_mk_first), radius=radius,
                     transform_info=info)
    zone.behaviour = velocity.behaviour()
    if velocity.mode == VEL_INTERPOLATED:
        grid = velocity.grid
        if not np.any(grid.posmin):
            grid.posmin = np.array([0.0, 0.0, 0.0])
    # Consistency checks (PHYSICS.md §8.2).
    if zone.behaviour in (BEHAVIOUR_OUTLET, BEHAVIOUR_REVERSE) and treatment in (0, 2):
        raise reader.error(tn, f"inputtreatment {treatment} ({INPUT_NAMES[treatment]}) is "
                           f"invalid for an {BEHAVIOUR_NAMES[zone.behaviour]} zone "
                           "(negative velocity)", "inputtreatment 1 (convert fluid)")
    if zone.behaviour == BEHAVIOUR_REVERSE and refilling in (0, 1):
        raise reader.error(rn, f"refilling {refilling} is invalid for a reverse zone "
                           "(velocity changes sign)", "refilling 2 (advanced)")
    if density.mode == RHO_HYDROSTATIC and not zsurf.defined:
        raise reader.error(rh, "hydrostatic density needs a zsurf",
                           "add <imposezsurf> or use imposerhop mode 0 or 2")
    if refilling == REFILL_SIMPLE_ZSURF and zsurf.mode in (ZSURF_VARIABLE, ZSURF_CALCULATED):
        raise reader.error(rn, "refilling 1 (simple below zsurf) is invalid with a "
                           f"{ZSURF_MODE_NAMES[zsurf.mode]} zsurf",
                           "refilling 0 or 2, or a fixed zsurf")
    if zsurf.mode == ZSURF_CALCULATED:
        # JSphInOutZsurf::ComputeZsurfLine: a vertical gauge 2h in front of the zone's
        # points (their centre in 3-D), from zsurfmin (at least the zone bottom) to the top
        # of the points; only for horizontal directions
        if abs(n[2]) > 1e-4:
            raise reader.error(zsurf_node_or(zn), "a calculated zsurf needs a horizontal "
                               "zone direction", "imposezsurf mode 0 or 1, or a direction "
                               "with z = 0")
        lo, hi = points.min(axis=0), points.max(axis=0)
        zone.gauge_point = (lo + hi) / 2 + n * (2 * geo.h)
        zone.gauge_top = float(hi[2])
        zsurf.zmin = float(lo[2]) if zsurf.zmin is None else max(float(zsurf.zmin),
                                                                 float(lo[2]))
    return zone


def zsurf_node_or(zone_node):
    node = zone_node.find("imposezsurf")
    return node if node is not None else zone_node


def flow_to_vel(dim: int, dp: float, ratio: float, npoints: int) -> float:
    """m/s per l/s for a uniform flow through ``npoints`` active points
    (JSphInOutVel::ConfigFlowToVel)."""
    volpart = (dp * dp if dim == 2 else dp ** 3) * ratio
    npartlitre = (0.01 if dim == 2 else 0.001) / volpart
    return float(np.float32(npartlitre / max(npoints, 1) * dp))


__all__ = ["InOutConfig", "InOutZone", "VelocitySpec", "DensitySpec", "ZsurfSpec",
           "TimeTable", "GridVelocity", "CaseGeometry", "parse_inout", "profile_coefficients",
           "eval_profile", "parabola_coefficients", "flow_to_vel", "rotation_matrix",
           "euler_matrix"]
