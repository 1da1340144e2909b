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

import os
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from .inout_imposed import (DensitySpec, TimeTable, VelocitySpec, ZsurfSpec, read_velocity,
                            read_zsurf)
from .inout_points import box_limit, zone_points
from .inout_reader import (BEHAVIOUR_NAMES, BEHAVIOUR_OUTLET, BEHAVIOUR_REVERSE,
                           BEHAVIOUR_UNKNOWN, INPUT_NAMES, PROFILE_NAMES, REFILL_NAMES,
                           REFILL_SIMPLE_ZSURF, RHO_HYDROSTATIC, RHO_MODE_NAMES,
                           VEL_MODE_NAMES, ZSURF_CALCULATED,
                           ZSURF_MODE_NAMES, ZSURF_VARIABLE, ZoneReader)
from .inout_zsurf_line import gauge_line

MAX_ZONES = 16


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
    gauge_point: np.ndarray | None = None   # calculated zsurf: base of the first gauge
    gauge_top: float = 0.0                  # calculated zsurf: top of the gauges (m)
    gauge_columns: np.ndarray | None = None  # calculated zsurf: (N,3) gauge bases (m)
    column_origin: np.ndarray | None = None  # origin (m) and axis (1/m) of the column index
    column_axis: np.ndarray | None = None    # (inout_zsurf_line)

    @property
    def zsurf_columns(self) -> int:
        """Gauge columns of a non-uniform calculated zsurf (0: one level per zone)."""
        n = 0 if self.gauge_columns is None else self.gauge_columns.shape[0]
        return n if n > 1 else 0

    def plane_distance(self, pos):
        """n.(x - x_plane): negative behind the plane (in the buffer)."""
        return (pos - self.plane_point) @ self.direction

    def plane_f32(self) -> np.ndarray:
        """(a, b, c, d) of the plane a x + b y + c z + d = 0 (n, -n.x_plane) rounded to
        float32, as DualSPHysics stores a zone's plane (``tplane3f``), in float64 [-, m]."""
        n = np.asarray(self.direction, dtype=np.float64)
        d = -float(np.dot(n, self.plane_point))
        return np.append(n, d).astype(np.float32).astype(np.float64)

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


def parse_inout(node, geo: CaseGeometry, source: str = "", base_dir: str = "") -> InOutConfig:
    """The ``<inout>`` XmlNode parsed and checked (PHYSICS.md §8.1-8.2)."""
    reader = ZoneReader(source)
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
    shape, points, n, mkfluid, radius, info = zone_points(reader, zn, geo, layers)
    velocity = read_velocity(reader, zn, base_dir, geo.dim)
    rh = zn.find("imposerhop")
    density = DensitySpec()
    if rh is not None and reader.active(rh):
        reader.children(rh, ())
        density.mode = reader.number(rh, "mode", default=0, kind=int)
        density.line = rh.line
        if density.mode not in RHO_MODE_NAMES:
            raise reader.error(rh, f"<imposerhop mode=\"{density.mode}\"> is not valid",
                               "0 constant, 1 hydrostatic, 2 extrapolated")
    zsurf = read_zsurf(reader, zn, base_dir, geo.dp)
    width = layers * geo.dp
    bmin, bmax = box_limit(points, n, geo.dp, layers, geo.dim)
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
    if velocity.grid is not None:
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
    if zsurf.mesh is not None:
        _mesh_zsurf_levels(reader, zn, zone, geo)
    if zsurf.mode == ZSURF_CALCULATED:
        # JSphInOutZsurf::ComputeZsurfLine: vertical gauges 2h in front of the zone's
        # points (one in 2-D, a row across the zone in 3-D: inout_zsurf_line), from
        # zsurfmin (at least the zone bottom) to the top of the points; only for
        # horizontal directions
        if abs(n[2]) > 1e-4:
            raise reader.error(zsurf_node_or(zn), "a calculated zsurf needs a horizontal "
                               "zone direction", "imposezsurf mode 0 or 1, or a direction "
                               "with z = 0")
        lo, hi = points.min(axis=0), points.max(axis=0)
        zone.gauge_top = float(hi[2])
        zsurf.zmin = float(lo[2]) if zsurf.zmin is None else max(float(zsurf.zmin),
                                                                 float(lo[2]))
        zone.gauge_columns, zone.column_origin, zone.column_axis = gauge_line(
            lo, hi, n, geo.dim, geo.dp, 2 * geo.h, zsurf.zmin)
        zone.gauge_point = zone.gauge_columns[0]
    return zone


def _mesh_zsurf_levels(reader, zone_node, zone, geo):
    """Levels of a mesh-data zsurf (:mod:`.inout_meshdata`): one per zone (2-D, or one
    point per mesh layer) at the centre of the points' box, else a row of columns across
    the zone at its bottom (JSphInOutZsurf::ComputeZsurfLine, not moved into the fluid);
    ``zsurf.table`` holds the zone's level (the columns' mean) in time."""
    zsurf = zone.zsurf
    table = zsurf.mesh.table
    lo, hi = zone.points.min(axis=0), zone.points.max(axis=0)
    if geo.dim == 2 or table.npt[0] * table.npt[1] == 1:
        times, levels = zsurf.mesh.levels(((lo + hi) / 2)[None, :])
    else:
        if abs(zone.direction[2]) > 1e-4:
            raise reader.error(zsurf_node_or(zone_node), "a zsurf from mesh data across a "
                               "3-D zone needs a horizontal zone direction",
                               "a direction with z = 0, or mesh data of one point per layer")
        zone.gauge_columns, zone.column_origin, zone.column_axis = gauge_line(
            lo, hi, zone.direction, geo.dim, geo.dp, 0.0, float(lo[2]))
        times, levels = zsurf.mesh.levels(zone.gauge_columns)
        if zone.zsurf_columns:
            zsurf.column_times, zsurf.column_levels = times, levels
    zsurf.table = TimeTable(times=times, values=levels.astype(np.float64).mean(
        axis=1, keepdims=True), source=table.source)
    zsurf.value = float(zsurf.table.values[0, 0])


def zsurf_node_or(zone_node):
    node = zone_node.find("imposezsurf")
    return node if node is not None else zone_node


def flow_to_vel(dim: int, dp: float, ratio: float, npoints: int) -> float:
    """m/s per l/s for a uniform flow through ``npoints`` active points
    (JSphInOutVel::ConfigFlowToVel)."""
    volpart = (dp * dp if dim == 2 else dp ** 3) * ratio
    npartlitre = (0.01 if dim == 2 else 0.001) / volpart
    return float(np.float32(npartlitre / max(npoints, 1) * dp))


__all__ = ["InOutConfig", "InOutZone", "CaseGeometry", "parse_inout", "flow_to_vel"]

