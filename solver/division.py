"""Cell division: periodic wrapping, exclusion of flagged particles, radix sort by cell and
reordering of every particle array (PHYSICS.md sections 6 (exclusion), 9 (periodic), 10).

Per division, all on the device and capturable in a CUDA graph:
1. ``_keys``: for each entry i < capacity: inactive (i >= n) -> sentinel key; active ones are
   wrapped across periodic limits; a fluid particle flagged in ``excl`` or outside the domain
   is appended to the exclusion log (atomic append; the log is drained by the host between
   batches) and gets the sentinel key; a bound or floating particle outside the domain is a failure.
   Key = 2 cell + f (int32; f = 1 for the particles that interact as fluid: floating, fluid,
   buffer), or with ``stable`` ((2 cell + f) << 32 | idp) (int64) so that the order inside
   a cell does not depend on the previous order (bitwise identical restarts).
2. ``wp.utils.radix_sort_pairs`` (stable) over the whole capacity.
3. ``_ranges``: cell_start/cell_end, and bound_end: a cell's boundary particles (types 0, 1)
   come first, [cell_start, bound_end), then the others, [bound_end, cell_end), so that a
   boundary particle, which needs only its fluid neighbours, reads only those (DualSPHysics
   keeps them apart in the same way, ``JCellDivGpu``); the first sentinel entry gives the new
   count n.
4. gather of each array through the permutation into a scratch buffer and copy back.
"""


import warp as wp

from .neighbours import CellGrid, cell_coord, cell_linear
from .physics.periodic import wrap_position
from .state import Consts


@wp.struct
class ExclLog:
    idp: wp.array(dtype=wp.uint32)
    pos: wp.array(dtype=wp.vec3d)
    vel: wp.array(dtype=wp.vec3)
    rho: wp.array(dtype=float)
    reason: wp.array(dtype=wp.uint8)
    time: wp.array(dtype=wp.float64)
    cap: int


@wp.func
def _outside(c: Consts, p: wp.vec3d) -> bool:
    # written so that a NaN coordinate is outside: it has no cell
    for k in range(3):
        if c.per_axes[k] == 0:
            if not (p[k] >= c.dom_lo[k] and p[k] < c.dom_hi[k]):
                return True
        elif not wp.isfinite(p[k]):
            return True
    return False


@wp.func
def _classify(c: Consts, grid: CellGrid, i: int, ictl: wp.array(dtype=wp.int32),
              tctl: wp.array(dtype=wp.float64), pos: wp.array(dtype=wp.vec3d),
              vel: wp.array(dtype=wp.vec3), rho: wp.array(dtype=float),
              ptype: wp.array(dtype=wp.uint8), idp: wp.array(dtype=wp.uint32),
              excl: wp.array(dtype=wp.uint8), log: ExclLog) -> int:
    """Cell of particle i, or -1 when it leaves the simulation (logged)."""
    p = pos[i]
    if c.per_axes[0] != 0 or c.per_axes[1] != 0 or c.per_axes[2] != 0:
        # wrapped across the periodic limits (no write without periodic axes)
        p = wrap_position(p, c.dom_lo, c.dom_hi, c.per_axes, c.per_x, c.per_y, c.per_z)
        pos[i] = p
    reason = int(excl[i])
    t = int(ptype[i])
    if _outside(c, p):
        if t < 3:       # a bound or floating particle leaving stops the run (PHYSICS.md 6)
            if wp.atomic_add(ictl, 6, 1) == 0:
                ictl[8] = 5
                ictl[7] = i
                ictl[16] = int(idp[i])
                tctl[10] = wp.float64(0.0)
                tctl[11] = p[0]
                tctl[12] = p[1]
                tctl[13] = p[2]
            return cell_linear(grid, 0, 0, 0)
        if reason == 0:
            reason = 1
    if reason != 0:
        excl[i] = wp.uint8(0)
        k = wp.atomic_add(ictl, 5, 1)
        if k < log.cap:
            log.idp[k] = idp[i]
            log.pos[k] = p
            log.vel[k] = vel[i]
            log.rho[k] = rho[i]
            log.reason[k] = wp.uint8(reason)
            log.time[k] = tctl[0] + tctl[1]
        else:
            wp.atomic_add(ictl, 14, 1)
        if reason == 1:
            wp.atomic_add(ictl, 9, 1)
        elif reason == 2:
            wp.atomic_add(ictl, 10, 1)
        elif reason == 3:
            wp.atomic_add(ictl, 11, 1)
        else:
            wp.atomic_add(ictl, 12, 1)
        return -1
    cc = cell_coord(grid, p)
    return cell_linear(grid, cc[0], cc[1], cc[2])


@wp.func
def _block_key(cell: int, ptype: wp.uint8) -> int:
    """2 cell + 1 for a particle that interacts as fluid, 2 cell for a boundary one."""
    if int(ptype) >= 2:
        return 2 * cell + 1
    return 2 * cell


@wp.func
def _set_range(ictl: wp.array(dtype=wp.int32), i: int, k: int, prev: int, nxt: int,
               sentinel: int, cell_start: wp.array(dtype=wp.int32),
               cell_end: wp.array(dtype=wp.int32), bound_end: wp.array(dtype=wp.int32)):
    """The ranges entry i (sorted key k, its neighbours' keys prev/nxt, -1 at the ends: no
    cell) starts or ends."""
    cell = k >> 1
    if (prev >> 1) != cell:
        cell_start[cell] = i
        if cell == sentinel:
            ictl[0] = i
    if (k & 1) == 1 and prev != k:
        bound_end[cell] = i
    if (nxt >> 1) != cell:
        cell_end[cell] = i + 1
        if (k & 1) == 0:
            bound_end[cell] = i + 1


@wp.kernel
def keys32(c: Consts, grid: CellGrid, ictl: wp.array(dtype=wp.int32),
           tctl: wp.array(dtype=wp.float64), pos: wp.array(dtype=wp.vec3d),
           vel: wp.array(dtype=wp.vec3), rho: wp.array(dtype=float),
           ptype: wp.array(dtype=wp.uint8), idp: wp.array(dtype=wp.uint32),
           excl: wp.array(dtype=wp.uint8), log: ExclLog,
           keys: wp.array(dtype=wp.int32), values: wp.array(dtype=wp.int32)):
    i = wp.tid()
    if ictl[1] != 0:
        return
    values[i] = i
    if i >= ictl[0]:
        keys[i] = 2 * grid.ncells
        return
    k = _classify(c, grid, i, ictl, tctl, pos, vel, rho, ptype, idp, excl, log)
    if k < 0:
        keys[i] = 2 * grid.ncells
    else:
        keys[i] = _block_key(k, ptype[i])


@wp.kernel
def keys64(c: Consts, grid: CellGrid, ictl: wp.array(dtype=wp.int32),
           tctl: wp.array(dtype=wp.float64), pos: wp.array(dtype=wp.vec3d),
           vel: wp.array(dtype=wp.vec3), rho: wp.array(dtype=float),
           ptype: wp.array(dtype=wp.uint8), idp: wp.array(dtype=wp.uint32),
           excl: wp.array(dtype=wp.uint8), log: ExclLog,
           keys: wp.array(dtype=wp.int64), values: wp.array(dtype=wp.int32)):
    i = wp.tid()
    if ictl[1] != 0:
        return
    values[i] = i
    k = 2 * grid.ncells
    if i < ictl[0]:
        cell = _classify(c, grid, i, ictl, tctl, pos, vel, rho, ptype, idp, excl, log)
        if cell >= 0:
            k = _block_key(cell, ptype[i])
    keys[i] = wp.int64(k) * wp.int64(4294967296) + wp.int64(idp[i])


@wp.kernel
def set_count(ictl: wp.array(dtype=wp.int32), capacity: int):
    if ictl[1] != 0:
        return
    ictl[0] = capacity


@wp.kernel
def ranges32(ictl: wp.array(dtype=wp.int32), keys: wp.array(dtype=wp.int32), n: int,
             sentinel: int, cell_start: wp.array(dtype=wp.int32),
             cell_end: wp.array(dtype=wp.int32), bound_end: wp.array(dtype=wp.int32)):
    i = wp.tid()
    if ictl[1] != 0:
        return
    prev = int(-1)
    nxt = int(-1)
    if i > 0:
        prev = keys[i - 1]
    if i < n - 1:
        nxt = keys[i + 1]
    _set_range(ictl, i, keys[i], prev, nxt, sentinel, cell_start, cell_end, bound_end)


@wp.kernel
def ranges64(ictl: wp.array(dtype=wp.int32), keys: wp.array(dtype=wp.int64), n: int,
             sentinel: int, cell_start: wp.array(dtype=wp.int32),
             cell_end: wp.array(dtype=wp.int32), bound_end: wp.array(dtype=wp.int32)):
    i = wp.tid()
    if ictl[1] != 0:
        return
    prev = int(-1)
    nxt = int(-1)
    if i > 0:
        prev = int(keys[i - 1] >> wp.int64(32))
    if i < n - 1:
        nxt = int(keys[i + 1] >> wp.int64(32))
    _set_range(ictl, i, int(keys[i] >> wp.int64(32)), prev, nxt, sentinel, cell_start,
               cell_end, bound_end)


@wp.kernel
def clear_ranges(ictl: wp.array(dtype=wp.int32), cell_start: wp.array(dtype=wp.int32),
                 cell_end: wp.array(dtype=wp.int32), bound_end: wp.array(dtype=wp.int32)):
    i = wp.tid()
    if ictl[1] != 0:
        return
    cell_start[i] = 0
    cell_end[i] = 0
    bound_end[i] = 0


def _gather_kernel(dtype):
    @wp.kernel(enable_backward=False, module="unique")
    def gather(ictl: wp.array(dtype=wp.int32), perm: wp.array(dtype=wp.int32),
               src: wp.array(dtype=dtype), dst: wp.array(dtype=dtype)):
        i = wp.tid()
        if ictl[1] != 0:
            return
        dst[i] = src[perm[i]]

    @wp.kernel(enable_backward=False, module="unique")
    def copy(ictl: wp.array(dtype=wp.int32), src: wp.array(dtype=dtype), dst: wp.array(dtype=dtype)):
        i = wp.tid()
        if ictl[1] != 0:
            return
        dst[i] = src[i]
    return gather, copy


_GATHER = {}


def gather_kernel(dtype):
    key = wp.types.type_repr(dtype)
    if key not in _GATHER:
        _GATHER[key] = _gather_kernel(dtype)
    return _GATHER[key]


class Divider:
    """Owns the sort buffers, cell ranges and scratch of one simulation."""

    def __init__(self, capacity, grid_origin, grid_inv, dims, ncells, device, stable: bool,
                 log_cap: int, scratch=None, reach: int = 1):
        self.capacity = capacity
        self.device = device
        self.stable = stable
        kdt = wp.int64 if stable else wp.int32
        # ``scratch`` of >= 32 B/particle (dead at every division): the radix sort's keys
        # (2C x 4 or 8 B at offset 0) and values (2C x 4 B at offset 24 C) live in it too;
        # the gathers use [0, 24 C) once the keys are dead, the values (the permutation)
        # stay intact until the caller reuses the buffer
        self.work_in_scratch = scratch is not None and \
            scratch.size * wp.types.type_size_in_bytes(scratch.dtype) >= 32 * capacity
        if self.work_in_scratch:
            self.keys = wp.array(ptr=scratch.ptr, dtype=kdt, shape=(2 * capacity,),
                                 device=device, copy=False)
            self.values = wp.array(ptr=scratch.ptr + 24 * capacity, dtype=wp.int32,
                                   shape=(2 * capacity,), device=device, copy=False)
        else:
            self.keys = wp.zeros(2 * capacity, dtype=kdt, device=device)
            self.values = wp.zeros(2 * capacity, dtype=wp.int32, device=device)
        if 2 * int(ncells) + 1 >= 2 ** 31:
            raise ValueError(f"{ncells} cells are too many for the int32 keys 2 cell + 1")
        self.cell_start = wp.zeros(ncells + 1, dtype=wp.int32, device=device)
        self.cell_end = wp.zeros(ncells + 1, dtype=wp.int32, device=device)
        self.bound_end = wp.zeros(ncells + 1, dtype=wp.int32, device=device)
        self.grid = CellGrid()
        self.grid.origin = wp.vec3d(*grid_origin)
        self.grid.inv_cell = wp.vec3d(*grid_inv)
        self.grid.dims = wp.vec3i(*[int(d) for d in dims])
        self.grid.ncells = int(ncells)
        self.grid.cell_start = self.cell_start
        self.grid.cell_end = self.cell_end
        self.grid.sorted_index = self.values
        self.grid.cell_size = float(1.0 / float(grid_inv[0]))
        self.grid.reach = int(reach)
        # one scratch buffer of (at least) 24 bytes per particle (vec3d), viewed with each
        # dtype; the caller may lend one whose contents are dead at every division
        self.scratch = scratch if scratch is not None else wp.zeros(capacity, dtype=wp.vec3d,
                                                                    device=device)
        self._views = {}
        self.log = ExclLog()
        self.log.cap = int(log_cap)
        z = lambda dt: wp.zeros(max(log_cap, 1), dtype=dt, device=device)
        self.log.idp, self.log.pos, self.log.vel = z(wp.uint32), z(wp.vec3d), z(wp.vec3)
        self.log.rho, self.log.reason, self.log.time = z(float), z(wp.uint8), z(wp.float64)

    def view(self, dtype):
        key = wp.types.type_repr(dtype)
        if key not in self._views:
            self._views[key] = wp.array(ptr=self.scratch.ptr, dtype=dtype, shape=(self.capacity,),
                                        device=self.device, copy=False)
        return self._views[key]

    def divide(self, c, ictl, tctl, parts, extra_arrays):
        """Division of ``parts`` (Particles) and the arrays in ``extra_arrays`` (same order)."""
        cap = self.capacity
        dev = self.device
        kern = keys64 if self.stable else keys32
        wp.launch(kern, dim=cap, inputs=[c, self.grid, ictl, tctl, parts.pos, parts.vel,
                                         parts.rho, parts.type, parts.idp, parts.excl, self.log,
                                         self.keys, self.values], device=dev)
        wp.utils.radix_sort_pairs(self.keys, self.values, cap)
        wp.launch(clear_ranges, dim=self.grid.ncells + 1,
                  inputs=[ictl, self.cell_start, self.cell_end, self.bound_end], device=dev)
        wp.launch(set_count, dim=1, inputs=[ictl, cap], device=dev)
        rk = ranges64 if self.stable else ranges32
        wp.launch(rk, dim=cap, inputs=[ictl, self.keys, cap, self.grid.ncells,
                                       self.cell_start, self.cell_end, self.bound_end],
                  device=dev)
        arrays = [parts.pos, parts.vel, parts.rho, parts.idp, parts.mk, parts.type, parts.excl]
        if parts.zone is not None:
            arrays.append(parts.zone)
        arrays += [a for a in extra_arrays if a is not None]
        for a in arrays:
            tmp = self.view(a.dtype)
            gk, ck = gather_kernel(a.dtype)
            wp.launch(gk, dim=cap, inputs=[ictl, self.values, a, tmp], device=dev)
            wp.launch(ck, dim=cap, inputs=[ictl, tmp, a], device=dev)
        return self.grid
