"""Cell-linked list sorted by cell (PHYSICS.md section 10; DualSPHysics ``JCellDivCpu``).

Points are binned into cubic cells of side ``cell_size`` (the solver uses 2h, the kernel
support, so a gather over the 3x3x3 adjacent cells -- 3x3 in 2D, where the grid has one
cell along y -- finds every neighbour within 2h).  The cell keys are radix sorted (stable,
``wp.utils.radix_sort_pairs``) and ``cell_start``/``cell_end`` give each cell's range
``[start, end)`` in sorted order.

API (stable; used by the solver and by the tools):

``CellList(cell_size, device, origin=None, upper=None)``
    ``origin``/``upper`` (3 floats, m) fix the grid box; without them ``build`` takes the
    bounding box of the points it is given.  Points outside the box are clamped into the
    edge cells (still found, just less efficiently).
``CellList.build(pos: wp.array(dtype=wp.vec3d), count=None) -> CellGrid``
    bins the first ``count`` points (default all).  Buffers are reused between builds of
    the same or smaller size (no allocation per build).
``CellGrid`` (``wp.struct``): ``origin`` (vec3d, m), ``inv_cell`` (vec3d, 1/m), ``dims``
    (vec3i, cells per axis), ``ncells`` (int), ``cell_start``/``cell_end`` (int32 arrays,
    ``ncells`` (+1 in the solver, whose last entry holds inactive particles); an empty cell
    has start = end = 0), ``sorted_index`` (int32: k-th point in cell order -> index in the
    ``pos`` given to build), ``cell_size`` (float32, m), ``reach`` (int: cells searched on
    each side by ``cell_lo``/``cell_hi``; 1 for ``CellList`` (cells >= 2h), 2 for the
    solver's half cells of side h, DualSPHysics ``-cellmode:h``).
Warp functions:
    ``cell_coord(grid, p) -> vec3i``       cell of a point, clamped into the grid
    ``cell_linear(grid, cx, cy, cz) -> int``  linear index ``cx + nx (cy + ny cz)``
    ``cell_lo(grid, p) -> vec3i``, ``cell_hi(grid, p) -> vec3i``
        the inclusive range of cells within ``grid.reach`` cells of ``p`` that exist
        (empty, lo > hi, when ``p`` is more than ``reach`` cells outside the grid): loop
        over them for a gather.

Gather-loop pattern (any kernel; query points may lie outside the particle box)::

    @wp.kernel
    def density_at(grid: CellGrid, pos: wp.array(dtype=wp.vec3d),
                   rho: wp.array(dtype=float), pts: wp.array(dtype=wp.vec3d),
                   h: float, mass: float, out: wp.array(dtype=float)):
        i = wp.tid()
        p = pts[i]
        lo = cell_lo(grid, p)
        hi = cell_hi(grid, p)
        s = float(0.0)
        for cz in range(lo[2], hi[2] + 1):
            for cy in range(lo[1], hi[1] + 1):
                for cx in range(lo[0], hi[0] + 1):
                    c = cell_linear(grid, cx, cy, cz)
                    for k in range(grid.cell_start[c], grid.cell_end[c]):
                        j = grid.sorted_index[k]          # original particle index
                        d = wp.vec3(p - pos[j])             # float64 difference -> float32
                        s += mass * kernel_w(wp.length(d), h, 2, 3)
        out[i] = s

The solver keeps its particle arrays physically in cell order, so it uses ``k`` directly
(``sorted_index`` is then the permutation that was applied).
"""

from __future__ import annotations

import numpy as np
import warp as wp


@wp.struct
class CellGrid:
    origin: wp.vec3d
    inv_cell: wp.vec3d
    dims: wp.vec3i
    ncells: int
    cell_start: wp.array(dtype=wp.int32)
    cell_end: wp.array(dtype=wp.int32)
    sorted_index: wp.array(dtype=wp.int32)
    cell_size: float     # side of a cell [m] (float32; 1/inv_cell)
    reach: int           # cells searched on each side: 1 when cell_size >= 2h, 2 when >= h


@wp.func
def _axis_cell(x: wp.float64, o: wp.float64, inv: wp.float64, n: int) -> int:
    f = (x - o) * inv
    # keep the float->int conversion in range for points far outside
    if f < wp.float64(-2.0):
        return -2
    if f > wp.float64(float(n + 1)):
        return n + 1
    return int(wp.floor(f))


@wp.func
def cell_coord(grid: CellGrid, p: wp.vec3d) -> wp.vec3i:
    """Cell of point ``p`` clamped into the grid."""
    cx = wp.clamp(_axis_cell(p[0], grid.origin[0], grid.inv_cell[0], grid.dims[0]), 0, grid.dims[0] - 1)
    cy = wp.clamp(_axis_cell(p[1], grid.origin[1], grid.inv_cell[1], grid.dims[1]), 0, grid.dims[1] - 1)
    cz = wp.clamp(_axis_cell(p[2], grid.origin[2], grid.inv_cell[2], grid.dims[2]), 0, grid.dims[2] - 1)
    return wp.vec3i(cx, cy, cz)


@wp.func
def cell_linear(grid: CellGrid, cx: int, cy: int, cz: int) -> int:
    return cx + grid.dims[0] * (cy + grid.dims[1] * cz)


@wp.func
def cell_ref(grid: CellGrid, p: wp.vec3d) -> wp.vec3i:
    """Cell of ``p`` without clamping into the grid (within [-2, dims+1]): the reference cell
    of a query point in ``cell_lo``/``cell_hi`` and in the packed relative positions."""
    return wp.vec3i(_axis_cell(p[0], grid.origin[0], grid.inv_cell[0], grid.dims[0]),
                    _axis_cell(p[1], grid.origin[1], grid.inv_cell[1], grid.dims[1]),
                    _axis_cell(p[2], grid.origin[2], grid.inv_cell[2], grid.dims[2]))


@wp.func
def cell_lo(grid: CellGrid, p: wp.vec3d) -> wp.vec3i:
    """Lowest adjacent existing cell (per axis) of point ``p``."""
    r = grid.reach
    return wp.vec3i(wp.max(_axis_cell(p[0], grid.origin[0], grid.inv_cell[0], grid.dims[0]) - r, 0),
                    wp.max(_axis_cell(p[1], grid.origin[1], grid.inv_cell[1], grid.dims[1]) - r, 0),
                    wp.max(_axis_cell(p[2], grid.origin[2], grid.inv_cell[2], grid.dims[2]) - r, 0))


@wp.func
def cell_hi(grid: CellGrid, p: wp.vec3d) -> wp.vec3i:
    """Highest adjacent existing cell (per axis) of point ``p`` (inclusive)."""
    r = grid.reach
    return wp.vec3i(wp.min(_axis_cell(p[0], grid.origin[0], grid.inv_cell[0], grid.dims[0]) + r, grid.dims[0] - 1),
                    wp.min(_axis_cell(p[1], grid.origin[1], grid.inv_cell[1], grid.dims[1]) + r, grid.dims[1] - 1),
                    wp.min(_axis_cell(p[2], grid.origin[2], grid.inv_cell[2], grid.dims[2]) + r, grid.dims[2] - 1))


@wp.kernel
def _point_keys(grid: CellGrid, pos: wp.array(dtype=wp.vec3d), keys: wp.array(dtype=wp.int32),
                values: wp.array(dtype=wp.int32)):
    i = wp.tid()
    c = cell_coord(grid, pos[i])
    keys[i] = cell_linear(grid, c[0], c[1], c[2])
    values[i] = i


@wp.kernel
def cell_ranges_kernel(keys: wp.array(dtype=wp.int32), n: int, cell_start: wp.array(dtype=wp.int32),
                       cell_end: wp.array(dtype=wp.int32)):
    """cell_start/cell_end from sorted int32 cell keys (arrays zeroed before)."""
    i = wp.tid()
    k = keys[i]
    if i == 0:
        cell_start[k] = i
    elif keys[i - 1] != k:
        cell_start[k] = i
    if i == n - 1:
        cell_end[k] = i + 1
    elif keys[i + 1] != k:
        cell_end[k] = i + 1


def grid_box(cell_size: float, origin, upper):
    """(origin vec3d, inv_cell vec3d, dims vec3i, ncells) of a box of cubic cells."""
    origin = np.asarray(origin, dtype=np.float64)
    upper = np.asarray(upper, dtype=np.float64)
    dims = np.maximum(1, np.ceil((upper - origin) / cell_size - 1e-9).astype(np.int64))
    if int(np.prod(dims)) >= 2 ** 31 - 2:
        raise ValueError(f"cell grid of {dims.tolist()} cells is too large for int32 cell keys")
    inv = np.full(3, 1.0 / cell_size)
    return origin, inv, dims.astype(np.int32), int(np.prod(dims))


class CellList:
    """Builds :class:`CellGrid` s for points on one device (see the module docstring)."""

    def __init__(self, cell_size: float, device=None, origin=None, upper=None):
        if not cell_size > 0:
            raise ValueError(f"cell_size must be > 0, got {cell_size}")
        self.cell_size = float(cell_size)
        self.device = wp.get_device(device)
        self.fixed_box = origin is not None and upper is not None
        self.origin = None if origin is None else np.asarray(origin, np.float64)
        self.upper = None if upper is None else np.asarray(upper, np.float64)
        self._keys = self._values = None
        self._start = self._end = None
        self._ncap = -1

    def _grid_for(self, pos_np_bbox):
        if self.fixed_box:
            lo, up = self.origin, self.upper
        else:
            lo, up = pos_np_bbox
            up = np.maximum(up, lo + 1e-12)
        origin, inv, dims, ncells = grid_box(self.cell_size, lo, up)
        grid = CellGrid()
        grid.origin = wp.vec3d(*origin)
        grid.inv_cell = wp.vec3d(*inv)
        grid.dims = wp.vec3i(*[int(d) for d in dims])
        grid.ncells = ncells
        grid.cell_size = self.cell_size
        grid.reach = 1
        return grid

    def build(self, pos, count=None) -> CellGrid:
        n = pos.shape[0] if count is None else int(count)
        bbox = None
        if not self.fixed_box:
            p = pos[:n].numpy() if n else np.zeros((1, 3))
            bbox = (p.min(axis=0) if n else np.zeros(3), p.max(axis=0) if n else np.ones(3))
        grid = self._grid_for(bbox)
        if self._keys is None or self._keys.shape[0] < 2 * max(n, 1):
            self._keys = wp.zeros(2 * max(n, 1), dtype=wp.int32, device=self.device)
            self._values = wp.zeros(2 * max(n, 1), dtype=wp.int32, device=self.device)
        if self._start is None or self._ncap < grid.ncells:
            self._start = wp.zeros(grid.ncells, dtype=wp.int32, device=self.device)
            self._end = wp.zeros(grid.ncells, dtype=wp.int32, device=self.device)
            self._ncap = grid.ncells
        self._start.zero_()
        self._end.zero_()
        grid.cell_start = self._start
        grid.cell_end = self._end
        grid.sorted_index = self._values
        if n > 0:
            wp.launch(_point_keys, dim=n, inputs=[grid, pos, self._keys, self._values],
                      device=self.device)
            wp.utils.radix_sort_pairs(self._keys, self._values, n)
            wp.launch(cell_ranges_kernel, dim=n, inputs=[self._keys, n, self._start, self._end],
                      device=self.device)
        return grid


__all__ = ["CellGrid", "CellList", "cell_coord", "cell_linear", "cell_lo", "cell_hi", "cell_ref",
           "cell_ranges_kernel", "grid_box"]
