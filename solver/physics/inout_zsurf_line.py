"""Calculated zsurf across a 3-D zone: a row of water-level gauges (PHYSICS.md §8.3).

DualSPHysics v5.4 (``JSphInOutZsurf::ComputeZsurfLine``, ``GetCurrentZsurfNonUniform``)
measures the calculated zsurf of a 3-D zone on a horizontal line of gauge columns across
the zone, ``kernelsize = 2h`` in front of it along its normal n, and gives every buffer
particle (and every refilling point) the level of the column it faces:

- the line runs between two corners of the bounding box of the zone's points
  (``ZonePosMin``/``ZonePosMax``) chosen by the signs of n_x and n_y: n_x >= 0 and
  n_y <= 0: (min_x, min_y) -> (max_x, max_y); n_x >= 0, n_y > 0: (min_x, max_y) ->
  (max_x, min_y); n_x < 0, n_y <= 0: (max_x, min_y) -> (min_x, max_y); n_x < 0, n_y > 0:
  (max_x, max_y) -> (min_x, min_y); at z = zsurfmin, each end moved by 2h n;
- columns every dp along the line from its first end: N = int((L + 0.01 dp) / dp) + 1
  for a line L long; each column a vertical gauge from zsurfmin to the top of the points
  every dp (:mod:`.inout_gauge`);
- a position x takes column c = int(s) (0 when s <= 0, at most N - 1) with
  s = u.(x - (x_0 - u dp/2)) / dp  [-], u the unit vector of the line and x_0 its moved
  first end, s in float32 as in DualSPHysics.

With N = 1 (every 2-D zone, or a 3-D zone narrower than dp) the zsurf is uniform, one level
per zone.

A position z is at or below the zsurf level L of its zone (:func:`below_zsurf`) when

    float32(z) <= float32(L)     when no zone of the case has columns,
    z <= float64(float32(L))     otherwise (L: the level of z's column, or the zone's),

as DualSPHysics v5.4 tests its zones: with uniform levels only it compares the float32
position with the float32 level (``JSphInOut::ComputeStepCpu``, ``ComputeStepFillingCpu``);
once a zone is non-uniform it flags every particle and refilling point of every zone
against its level apart (``ComputeZsurfokPartCpu``, ``ComputeZsurfokPtosCpu``), taken here
in float64, the test that gives DualSPHysics's particle counts on the rough-bed case
exactly (tests/validation/test_rough_bed_dualsphysics.py: its outlet's top row of points at
0.22 m stays above the columns' level float32(0.22) = 0.2199999988 m; a float32 test
refills it).

A non-uniform zone starts with no buffer particle: v5.4 counts the initial points below
zsurf only for a uniform zsurf (``ComputeActivePoints``), so its buffer is filled by
refilling.  Levels in m, positions in m.
"""

from __future__ import annotations

import numpy as np
import warp as wp


def gauge_line(lo, hi, direction, dim: int, dp: float, kernel_size: float, zmin: float):
    """Columns of the gauge line of a zone whose points span ``lo``..``hi`` (m), normal
    ``direction``: (N,3) float64 column bases (at ``zmin``), the line's origin
    x_0 - u dp/2 and its axis u/dp (1/m), as the module docstring says."""
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    n = np.asarray(direction, dtype=np.float64)
    if dim == 2:
        p0, px = lo.copy(), lo.copy()
    elif n[0] >= 0:
        p0, px = ((np.array([lo[0], lo[1], lo[2]]), np.array([hi[0], hi[1], lo[2]]))
                  if n[1] <= 0 else
                  (np.array([lo[0], hi[1], lo[2]]), np.array([hi[0], lo[1], lo[2]])))
    else:
        p0, px = ((np.array([hi[0], lo[1], lo[2]]), np.array([lo[0], hi[1], lo[2]]))
                  if n[1] <= 0 else
                  (np.array([hi[0], hi[1], lo[2]]), np.array([lo[0], lo[1], lo[2]])))
    p0[2] = px[2] = zmin
    p0 = p0 + n * kernel_size
    px = px + n * kernel_size
    length = float(np.linalg.norm(px - p0))
    ncol = int((length + dp * 0.01) / dp) + 1
    if ncol == 1:
        return p0[None, :], p0, np.zeros(3)
    u = (px - p0) / length
    cols = p0[None, :] + (dp * np.arange(ncol))[:, None] * u[None, :]
    return cols, p0 - u * (dp / 2), u / dp


@wp.struct
class ZsurfColumns:
    """The gauge columns of every zone on the device: zone z has ``count[z]`` columns
    (0: a uniform zsurf, the zone's own level is used) whose levels [m] are
    ``level[first[z] + c]``; ``origin[z]`` [m] and ``axis[z]`` [1/m] give a position's
    column (module docstring); ``single`` 1 when no zone has columns (the zsurf tests in
    float32, :func:`below_zsurf`)."""

    first: wp.array(dtype=wp.int32)
    count: wp.array(dtype=wp.int32)
    origin: wp.array(dtype=wp.vec3d)
    axis: wp.array(dtype=wp.vec3d)
    level: wp.array(dtype=wp.float64)
    single: wp.int32


@wp.func
def column_level(cols: ZsurfColumns, z: int, p: wp.vec3d, uniform: wp.float64) -> wp.float64:
    """zsurf [m] at position p of zone z: its column's level, or ``uniform`` when the zone
    has no columns; the level rounded to float32 as DualSPHysics stores it."""
    n = cols.count[z]
    if n == 0:
        return wp.float64(wp.float32(uniform))
    s = wp.float32(wp.dot(p - cols.origin[z], cols.axis[z]))
    c = int(0)
    if s > wp.float32(0.0):
        c = int(s)
    if c > n - 1:
        c = n - 1
    return wp.float64(wp.float32(cols.level[cols.first[z] + c]))


@wp.func
def below_zsurf(cols: ZsurfColumns, z: int, p: wp.vec3d, uniform: wp.float64) -> bool:
    """Whether position p [m] of zone z is at or below its zsurf (:func:`column_level`),
    in float32 or float64 as the module docstring says."""
    level = column_level(cols, z, p, uniform)
    if cols.single != 0:
        return wp.float32(p[2]) <= wp.float32(level)
    return p[2] <= level


def below_zsurf_np(z, level, single: bool) -> np.ndarray:
    """Host form of :func:`below_zsurf`: heights ``z`` [m] against their zsurf ``level``
    [m] (from :func:`column_levels_np` or the zone's uniform level)."""
    z = np.asarray(z, dtype=np.float64)
    level = np.asarray(level, dtype=np.float64)
    if single:
        return z.astype(np.float32) <= level.astype(np.float32)
    return z <= level


def column_levels_np(levels, origin, axis, pos) -> np.ndarray:
    """Host form of :func:`column_level` for one zone: the zsurf [m] at positions
    ``pos`` (k,3) from that zone's column ``levels`` (N,)."""
    levels = np.asarray(levels, dtype=np.float64)
    s = ((np.asarray(pos, dtype=np.float64) - origin) @ axis).astype(np.float32)
    c = np.where(s > 0, s, 0).astype(np.int64)
    c = np.minimum(c, levels.size - 1)
    return levels[c].astype(np.float32).astype(np.float64)


__all__ = ["ZsurfColumns", "below_zsurf", "below_zsurf_np", "column_level", "column_levels_np",
           "gauge_line"]
