"""Calculated zsurf of inlet/outlet zones (PHYSICS.md §8.3), measured on the device.

The water level in front of a zone comes from a vertical gauge of equally spaced points
z_k = zmin + k dp (bottom up, to the top of the zone box), 2h in front of the zone along
its normal, in the fluid: one gauge in 2-D, a row of them across a 3-D zone, each giving
the level of its column (:mod:`.inout_zsurf_line`).  At each point the fill fraction

    f_k = sum_b (m_f / rho_b) W(|x_k - x_b|, h)        [-]

over fluid and buffer particles (:func:`sphsolver.physics.inout_extrapolate.gauge_kernel`)
is compared with a limit (0.4 in 2-D, 0.5 in 3-D): going up, the first point whose fill is
below the limit after one above it sets the level between it and the point before,

    zsurf = z_{k-1} + dp (limit - f_a) / (f_k - f_a)    [m]

with f_a the last fill above the limit (DualSPHysics v5.4 ``JGaugeMesh::CalculeCpuT``,
Domínguez et al. 2022); no point above the limit: the gauge bottom; no crossing after one:
the gauge top.  :func:`surface_from_gauge` is the host form, :func:`surface_kernel` the
device form with the same float32/float64 arithmetic (bitwise the same result on the CPU;
:func:`column_surface_kernel` for the columns of a row), so the levels stay on the device
between output times.
"""

from __future__ import annotations

import numpy as np
import warp as wp

from ..state import I_HALT
from .inout_extrapolate import gauge_kernel
from .inout_reader import ZSURF_CALCULATED
from .inout_zsurf_line import ZsurfColumns, below_zsurf_np, column_levels_np


def surface_from_gauge(z: np.ndarray, fill: np.ndarray, limit: float) -> float:
    """Free-surface level on a vertical gauge of equally spaced points ``z`` (bottom up,
    float64 m) with float32 ``fill`` (module docstring).  ``<zsurffit>`` is not applied
    (v5.4 adds it only with its older gauge, JGaugeSwl)."""
    above = fill > limit
    if not above.any():
        return float(z[0])
    k0 = int(np.argmax(above))
    below = np.nonzero(fill[k0:] < limit)[0]
    if below.size == 0:
        return float(z[-1])
    k = k0 + int(below[0])
    f_a = fill[k0:k][above[k0:k]][-1]
    return float(z[k - 1] + (z[1] - z[0]) * (limit - f_a) / (fill[k] - f_a))


@wp.func
def gauge_level(z: wp.array(dtype=wp.float64), fill: wp.array(dtype=wp.float32), first: int,
                limit: wp.float32) -> wp.float64:
    """The level of the gauge whose fills are ``fill[first:first + len(z)]``, as
    :func:`surface_from_gauge`."""
    npts = z.shape[0]
    k0 = int(-1)
    for k in range(npts):
        if k0 < 0 and fill[first + k] > limit:
            k0 = k
    if k0 < 0:
        return z[0]
    kb = int(-1)
    f_a = fill[first + k0]
    for k in range(k0, npts):
        if kb < 0:
            if fill[first + k] < limit:
                kb = k
            elif fill[first + k] > limit:
                f_a = fill[first + k]
    if kb < 0:
        return z[npts - 1]
    # the host rule's order: float32 differences, then float64 (dz * a) / b
    a = wp.float64(limit - f_a)
    b = wp.float64(fill[first + kb] - f_a)
    step = (z[1] - z[0]) * a
    return z[kb - 1] + step / b


@wp.kernel
def surface_kernel(ictl: wp.array(dtype=wp.int32), z: wp.array(dtype=wp.float64),
                   fill: wp.array(dtype=wp.float32), limit: wp.float32, zone: int,
                   level: wp.array(dtype=wp.float64)):
    """One thread: level[zone] from the gauge (``z`` float64 m, ``fill`` [-]) as
    :func:`surface_from_gauge` (nothing when the step is halted, ``ictl[I_HALT]``)."""
    if ictl[I_HALT] != 0:
        return
    level[zone] = gauge_level(z, fill, 0, limit)


@wp.kernel
def column_surface_kernel(ictl: wp.array(dtype=wp.int32), z: wp.array(dtype=wp.float64),
                          fill: wp.array(dtype=wp.float32), limit: wp.float32, first: int,
                          col_level: wp.array(dtype=wp.float64)):
    """Thread c: the level of column c of a zone (fills ``fill[c*len(z):]``) into
    ``col_level[first + c]`` (nothing when the step is halted)."""
    c = wp.tid()
    if ictl[I_HALT] != 0:
        return
    col_level[first + c] = gauge_level(z, fill, c * z.shape[0], limit)


@wp.kernel
def column_mean_kernel(ictl: wp.array(dtype=wp.int32), col_level: wp.array(dtype=wp.float64),
                       first: int, ncol: int, zone: int, level: wp.array(dtype=wp.float64)):
    """level[zone]: the mean of the zone's column levels (what a part reports as the
    zone's zsurf; the buffer uses the columns; nothing when the step is halted)."""
    if ictl[I_HALT] != 0:
        return
    s = wp.float64(0.0)
    for c in range(ncol):
        s += col_level[first + c]
    level[zone] = s / wp.float64(ncol)


@wp.kernel
def zsurf_merge_kernel(ictl: wp.array(dtype=wp.int32), given: wp.array(dtype=wp.float64),
                       level: wp.array(dtype=wp.float64), calculated: wp.array(dtype=wp.int32),
                       zs64: wp.array(dtype=wp.float64), zs32: wp.array(dtype=wp.float32)):
    """zsurf of zone z for the step kernels: the measured level of a calculated zone, else
    the given (fixed, variable or undefined = inf) one; bounded to 1e300 (float64) and
    3e38 (float32) so that an undefined zsurf stays finite."""
    z = wp.tid()
    if ictl[I_HALT] != 0:
        return
    v = given[z]
    if calculated[z] == 1:
        v = level[z]
    zs64[z] = wp.min(v, wp.float64(1.0e300))
    zs32[z] = wp.float32(wp.min(v, wp.float64(3.0e38)))


class ZsurfGauges:
    """The gauges of the zones with a calculated zsurf and their levels on the device.

    ``level``: (nzones,) float64 device array [m], the current level of each calculated
    zone (other entries unused; for a zone with gauge columns the mean of its columns);
    ``calculated``: (nzones,) int32 device mask; ``columns``: :class:`ZsurfColumns`, the
    column levels [m] of the non-uniform zones (:mod:`.inout_zsurf_line`)."""

    def __init__(self, zones, dim: int, dp: float, device):
        self.device = device
        self.dp = float(dp)
        self.limit = 0.4 if dim == 2 else 0.5
        self.mask = np.array([z.zsurf.mode == ZSURF_CALCULATED for z in zones])
        self.level = wp.zeros(len(zones), dtype=wp.float64, device=device)
        self.calculated = wp.array(self.mask.astype(np.int32), dtype=wp.int32, device=device)
        # columns of calculated zones and of mesh-data levels (inout_meshdata)
        ncols = [z.zsurf_columns if self.mask[i] or z.zsurf.column_levels is not None else 0
                 for i, z in enumerate(zones)]
        self.col_first = np.concatenate([[0], np.cumsum(ncols)[:-1]]).astype(np.int32)
        self.col_count = np.asarray(ncols, dtype=np.int32)
        self.col_origin = [z.column_origin if n else np.zeros(3) for z, n in zip(zones, ncols)]
        self.col_axis = [z.column_axis if n else np.zeros(3) for z, n in zip(zones, ncols)]
        self.col_level = wp.zeros(max(1, int(sum(ncols))), dtype=wp.float64, device=device)
        cols = ZsurfColumns()
        cols.first = wp.array(self.col_first, dtype=wp.int32, device=device)
        cols.count = wp.array(self.col_count, dtype=wp.int32, device=device)
        cols.origin = wp.array(np.array(self.col_origin, dtype=np.float64).reshape(-1, 3),
                               dtype=wp.vec3d, device=device)
        cols.axis = wp.array(np.array(self.col_axis, dtype=np.float64).reshape(-1, 3),
                             dtype=wp.vec3d, device=device)
        cols.level = self.col_level
        self.single = not self.col_count.any()
        cols.single = int(self.single)
        self.columns = cols
        self._gauges = {i: self._gauge(z) for i, z in enumerate(zones) if self.mask[i]}

    def _gauge(self, z):
        top = float(z.gauge_top)
        zmin = float(z.zsurf.zmin)
        npts = max(2, int((top - zmin + 0.01 * self.dp) / self.dp) + 1)
        bases = z.gauge_columns[:max(1, z.zsurf_columns)]
        g = np.repeat(bases, npts, axis=0)
        g[:, 2] = np.tile(zmin + self.dp * np.arange(npts), bases.shape[0])
        d = self.device
        return (wp.array(g, dtype=wp.vec3d, device=d),
                wp.array(g[:npts, 2].copy(), dtype=wp.float64, device=d),
                wp.zeros(g.shape[0], dtype=wp.float32, device=d), z.zsurf_columns)

    def measure(self, ictl, grid, sorted_index: int, pos, ptype, rho, h, kernel, dim, mass,
                images, dom_lo, dom_hi):
        """Fill the gauges from the particles (cell list ``grid``) and set the levels
        (``ictl``: the control words whose halt flag the kernels honour)."""
        for i, (points, zk, fill, ncol) in self._gauges.items():
            wp.launch(gauge_kernel, dim=points.shape[0],
                      inputs=[ictl, grid, sorted_index, pos, ptype, rho, points, float(h),
                              kernel, dim, float(mass), images, int(images.shape[0]), dom_lo,
                              dom_hi, fill], device=self.device)
            if ncol == 0:
                wp.launch(surface_kernel, dim=1, inputs=[ictl, zk, fill, float(self.limit), i,
                                                         self.level], device=self.device)
                continue
            first = int(self.col_first[i])
            wp.launch(column_surface_kernel, dim=ncol,
                      inputs=[ictl, zk, fill, float(self.limit), first, self.col_level],
                      device=self.device)
            wp.launch(column_mean_kernel, dim=1,
                      inputs=[ictl, self.col_level, first, ncol, i, self.level],
                      device=self.device)

    def push(self, current: np.ndarray, columns: np.ndarray | None = None):
        """Set the device levels from the host ones (start, restart): ``current`` per
        zone; the columns from ``columns`` (flat, as :meth:`pull_columns`) or, without
        it, each zone's columns to its level."""
        self.level.assign(np.where(self.mask, current, 0.0).astype(np.float64))
        if columns is None:
            columns = np.repeat(np.asarray(current, dtype=np.float64), self.col_count)
        if self.col_count.sum():
            self.col_level.assign(np.asarray(columns, dtype=np.float64))

    def pull(self, current: np.ndarray):
        """Copy the device levels of the calculated zones into ``current`` (host read)."""
        if self.mask.any():
            current[self.mask] = self.level.numpy()[self.mask]

    def pull_columns(self) -> np.ndarray:
        """The column levels of all non-uniform zones (flat, zone by zone; host read)."""
        return self.col_level.numpy()[:int(self.col_count.sum())].copy()

    def levels_at(self, zone: int, pos, columns: np.ndarray, uniform: float) -> np.ndarray:
        """Host zsurf [m] at positions ``pos`` of ``zone``: its column levels (from
        ``columns`` as :meth:`pull_columns` gives them) or ``uniform``, rounded to float32
        (:func:`.inout_zsurf_line.column_level`)."""
        n = int(self.col_count[zone])
        if n == 0:
            return np.full(np.asarray(pos).shape[0], float(np.float32(uniform)))
        f = int(self.col_first[zone])
        return column_levels_np(columns[f:f + n], self.col_origin[zone], self.col_axis[zone],
                                pos)

    def below_at(self, zone: int, pos, columns: np.ndarray, uniform: float) -> np.ndarray:
        """Host test of positions ``pos`` of ``zone`` at or below its zsurf
        (:func:`.inout_zsurf_line.below_zsurf`; ``columns`` and ``uniform`` as
        :meth:`levels_at`)."""
        pos = np.asarray(pos, dtype=np.float64).reshape(-1, 3)
        return below_zsurf_np(pos[:, 2], self.levels_at(zone, pos, columns, uniform),
                              self.single)


__all__ = ["ZsurfGauges", "column_surface_kernel", "surface_from_gauge", "surface_kernel",
           "zsurf_merge_kernel"]
