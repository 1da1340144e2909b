"""Advanced refilling of inlet/outlet zones (``<refilling value="2">``; PHYSICS.md §8.4
step 4; DualSPHysics v5.4 ``JSphInOut::ComputeStepFillingCpu``), on the host
(:func:`advanced_refill_points`, the reference) and on the device (:class:`AdvancedRefill`).

Every ``refillingrate`` steps (the 1st, the (1 + rate)th, ...: DualSPHysics's
``Nstep % RefillingRate == 0`` with its step count from 0), for each point p of a zone whose
plane point p' = p + n dp/2 is at or below the zone's zsurf (its column's level for a
non-uniform zsurf; in float32 or float64 as :func:`.inout_zsurf_line.below_zsurf`), the
depth behind the plane

    d_max = max_j ( d_j + sqrt(dp^2 - l_j^2) )                               [m]

over the zone's buffer particles j laterally closer than dp to p' (d_j = -(x_j - p') . n
their depth behind the plane, l_j their lateral distance from p', both m; d_j and the
square root in float32 as DualSPHysics) is where a new buffer particle would touch the
deepest of them; d_max = dp when the zone has no buffer particle at all.  When d_max is less
than the zone width (layers dp) a new buffer particle (type 4, velocity 0, density rho0, the
zone's mk) is put at p' - n d_max.  New particles are numbered in zone order, then point
order, after those of simple refilling in the same step.
"""

from __future__ import annotations

import numpy as np
import warp as wp

from ..state import I_HALT, I_NEXT_IDP, I_NP
from .inout_extrapolate import (C_CREATED, TYPE_BUFFER, halted_or_beyond, reserve_slots)
from .inout_points import orthonormal_pair, pairs_within
from .inout_reader import REFILL_ADVANCED
from .inout_zsurf_line import ZsurfColumns, below_zsurf


def scan_storage(count: int, device):
    """Temporary storage of a prefix sum of ``count`` int32 on ``device`` (None on the
    CPU), allocated once so that a captured graph holds no allocation."""
    if not wp.get_device(device).is_cuda:
        return None
    size = wp.utils.array_scan_temp_storage_size(count, wp.int32, device=device)
    return wp.empty(max(int(size), 1), dtype=wp.uint8, device=device)


def advanced_refill_points(z, bpos: np.ndarray, below_of, dp: float, dim: int) -> np.ndarray:
    """New buffer positions (k, 3) [m] of one zone ``z`` (module docstring) from the
    positions ``bpos`` of its buffer particles; ``below_of(positions)``: whether they are
    at or below the zone's zsurf (:func:`.inout_zsurf_line.below_zsurf_np`)."""
    plane_pts = z.points + z.direction * (dp / 2)
    act = np.nonzero(below_of(plane_pts))[0]
    if act.size == 0:
        return np.zeros((0, 3))
    pp = plane_pts[act]
    dmax = np.full(act.size, dp)
    if bpos.shape[0]:
        n = z.direction
        # lateral coordinates in the plane
        if dim == 2:
            t = np.array([n[2], 0.0, -n[0]])
            la, lb = (pp @ t)[:, None], (bpos @ t)[:, None]
        else:
            v2, v3 = orthonormal_pair(n)
            la = np.stack([pp @ v2, pp @ v3], axis=1)
            lb = np.stack([bpos @ v2, bpos @ v3], axis=1)
        # candidates in double, then DualSPHysics's float32 test and extent: a particle
        # whose extent reaches the width by rounding is created there or not as in
        # DualSPHysics
        ii, jj, _ = pairs_within(la, lb, dp * (1 + 1e-6))
        dj = -((bpos[jj] - pp[ii]) @ n)
        on_plane = bpos[jj] + dj[:, None] * n
        gap = (pp[ii] - on_plane).astype(np.float32)
        dist2 = np.sum(gap * gap, axis=1, dtype=np.float32)
        dp2 = np.float32(dp) * np.float32(dp)
        near = dist2 < dp2
        ext = dj[near].astype(np.float32) + np.sqrt(dp2 - dist2[near])
        best = np.full(act.size, -np.inf, dtype=np.float32)
        np.maximum.at(best, ii[near], ext)
        dmax = np.where(np.isfinite(best), best, np.float32(dp))
    ok = dmax < np.float32(z.width)
    return pp[ok] - z.direction * dmax[ok].astype(np.float64)[:, None]


@wp.func
def refilling_step(nstep: wp.array(dtype=wp.int32), rate: int) -> bool:
    """Whether the step ``nstep[0]`` (counted from 1) refills the advanced zones."""
    return (nstep[0] - 1) % rate == 0


@wp.kernel
def count_step_kernel(ictl: wp.array(dtype=wp.int32), nstep: wp.array(dtype=wp.int32)):
    """One thread: the zones' step count nstep[0] += 1 (at the start of their step)."""
    if ictl[I_HALT] != 0:
        return
    nstep[0] = nstep[0] + 1


@wp.kernel
def list_buffer_kernel(ictl: wp.array(dtype=wp.int32), nstep: wp.array(dtype=wp.int32),
                       rate: int, zone: wp.array(dtype=wp.int32),
                       refilling: wp.array(dtype=wp.int32), count: wp.array(dtype=wp.int32),
                       index: wp.array(dtype=wp.int32)):
    """On refilling steps: the indices of the buffer particles of advanced zones (any order:
    the depth is a maximum) in index[0, count[0])."""
    i = wp.tid()
    if halted_or_beyond(ictl, i) or not refilling_step(nstep, rate):
        return
    z = zone[i]
    if z >= 0:
        if refilling[z] == REFILL_ADVANCED:
            index[wp.atomic_add(count, 0, 1)] = i


# the buffer particles are split into this many runs, one thread per (point, run): a point
# scans about count/REACH_RUNS particles instead of all of them (the scan is latency-bound:
# one thread per point over ~10^4 particles took milliseconds per step on a GPU)
REACH_RUNS = wp.constant(128)


@wp.kernel
def refill_reach_kernel(ictl: wp.array(dtype=wp.int32), nstep: wp.array(dtype=wp.int32),
                        rate: int, plane_pts: wp.array(dtype=wp.vec3d),
                        point_zone: wp.array(dtype=wp.int32),
                        direction: wp.array(dtype=wp.vec3d),
                        zsurf: wp.array(dtype=wp.float64), columns: ZsurfColumns,
                        dp: wp.float64,
                        count: wp.array(dtype=wp.int32), index: wp.array(dtype=wp.int32),
                        pos: wp.array(dtype=wp.vec3d), zone: wp.array(dtype=wp.int32),
                        found: wp.array(dtype=wp.int32), reach: wp.array(dtype=wp.float32)):
    """One thread per (point of the advanced zones, run of the buffer list): over the run's
    buffer particles of the point's zone, found[k] = 1 and reach[k] = max(reach[k],
    d_j + sqrt(dp^2 - l_j^2)) for those laterally closer than dp (module docstring; a max
    is exact in any order)."""
    k, r = wp.tid()
    if ictl[I_HALT] != 0 or not refilling_step(nstep, rate):
        return
    z = point_zone[k]
    pp = plane_pts[k]
    if not below_zsurf(columns, z, pp, zsurf[z]):
        return
    nd = direction[z]
    dp32 = wp.float32(dp)
    dp2 = dp32 * dp32
    n = count[0]
    run = (n + REACH_RUNS - 1) // REACH_RUNS
    best = wp.float32(-wp.inf)
    hit = int(0)
    for m in range(r * run, wp.min(n, (r + 1) * run)):
        j = index[m]
        if zone[j] == z:
            hit = 1
            b = pos[j]
            dj = -wp.dot(b - pp, nd)
            gap = wp.vec3(pp - (b + nd * dj))
            dist2 = gap[0] * gap[0] + gap[1] * gap[1] + gap[2] * gap[2]
            if dist2 < dp2:
                best = wp.max(best, wp.float32(dj) + wp.sqrt(dp2 - dist2))
    if hit == 1:
        found[k] = 1
    if best > wp.float32(-wp.inf):
        wp.atomic_max(reach, k, best)


@wp.kernel
def refill_depth_kernel(ictl: wp.array(dtype=wp.int32), nstep: wp.array(dtype=wp.int32),
                        rate: int, plane_pts: wp.array(dtype=wp.vec3d),
                        point_zone: wp.array(dtype=wp.int32),
                        direction: wp.array(dtype=wp.vec3d), width: wp.array(dtype=wp.float64),
                        zsurf: wp.array(dtype=wp.float64), columns: ZsurfColumns,
                        dp: wp.float64, found: wp.array(dtype=wp.int32),
                        reach: wp.array(dtype=wp.float32),
                        flag: wp.array(dtype=wp.int32), new_pos: wp.array(dtype=wp.vec3d)):
    """One thread per point of the advanced zones: flag 1 and the new position when a
    particle is created there on this step (module docstring; d_max from
    :func:`refill_reach_kernel`), else flag 0."""
    k = wp.tid()
    if ictl[I_HALT] != 0:
        return
    flag[k] = 0
    if not refilling_step(nstep, rate):
        return
    z = point_zone[k]
    pp = plane_pts[k]
    if not below_zsurf(columns, z, pp, zsurf[z]):
        return
    dmax = dp
    if found[k] == 1:
        dmax = wp.float64(wp.float32(dp))
        if reach[k] > wp.float32(-wp.inf):
            dmax = wp.float64(reach[k])
    if dmax < wp.float64(wp.float32(width[z])):
        flag[k] = 1
        new_pos[k] = pp - direction[z] * dmax


@wp.kernel
def refill_create_kernel(ictl: wp.array(dtype=wp.int32), nstep: wp.array(dtype=wp.int32),
                         rate: int, flag: wp.array(dtype=wp.int32),
                         offset: wp.array(dtype=wp.int32), new_pos: wp.array(dtype=wp.vec3d),
                         point_zone: wp.array(dtype=wp.int32), zone_mk: wp.array(dtype=wp.int32),
                         rho0: float, pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                         rho: wp.array(dtype=float), idp: wp.array(dtype=wp.uint32),
                         mk: wp.array(dtype=wp.uint16), ptype: wp.array(dtype=wp.uint8),
                         excl: wp.array(dtype=wp.uint8), zone: wp.array(dtype=wp.int32),
                         created: wp.array(dtype=wp.int32)):
    """The flagged points' particles at n + (exclusive prefix sum of the flags), ids
    next_idp + the same offset; nothing when they do not all fit in the capacity (the
    commit records the failure)."""
    k = wp.tid()
    if ictl[I_HALT] != 0 or not refilling_step(nstep, rate) or flag[k] == 0:
        return
    last = flag.shape[0] - 1
    n = ictl[I_NP]
    if n + offset[last] + flag[last] > pos.shape[0]:
        return
    j = n + offset[k]
    z = point_zone[k]
    pos[j] = new_pos[k]
    vel[j] = wp.vec3(0.0, 0.0, 0.0)
    rho[j] = rho0
    idp[j] = wp.uint32(ictl[I_NEXT_IDP] + offset[k])
    mk[j] = wp.uint16(zone_mk[z])
    ptype[j] = wp.uint8(TYPE_BUFFER)
    excl[j] = wp.uint8(0)
    zone[j] = z
    wp.atomic_add(created, z, 1)


@wp.kernel
def refill_commit_kernel(ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
                         nstep: wp.array(dtype=wp.int32), rate: int,
                         flag: wp.array(dtype=wp.int32), offset: wp.array(dtype=wp.int32),
                         capacity: int, nzones: int, created: wp.array(dtype=wp.int32),
                         new_range: wp.array(dtype=wp.int32),
                         total: wp.array2d(dtype=wp.int64)):
    """One thread: the refilled particles join the count and the range of new particles of
    the step; their counts per zone join ``total``."""
    if ictl[I_HALT] != 0 or not refilling_step(nstep, rate):
        return
    last = flag.shape[0] - 1
    k = offset[last] + flag[last]
    if k == 0 or not reserve_slots(ictl, tctl, k, capacity):
        return
    new_range[1] = new_range[1] + k
    for z in range(nzones):
        total[z, C_CREATED] = total[z, C_CREATED] + wp.int64(created[z])


class AdvancedRefill:
    """The device form of advanced refilling for the zones of an :class:`InOut` (module
    docstring): the points of its advanced zones and the scratch arrays of a step."""

    def __init__(self, zones, dp: float, rate: int, device):
        self.device = device
        self.rate = int(rate)
        self.dp = float(dp)
        adv = [z for z in zones if z.refilling == REFILL_ADVANCED]
        self.active = bool(adv)
        if not adv:
            return
        pts = np.concatenate([z.points + z.direction * (dp / 2) for z in adv])
        pz = np.concatenate([np.full(z.points.shape[0], z.index, np.int32) for z in adv])
        self.npoints = pts.shape[0]
        self.plane_pts = wp.array(pts, dtype=wp.vec3d, device=device)
        self.point_zone = wp.array(pz, dtype=wp.int32, device=device)
        z = lambda dt, n: wp.zeros(n, dtype=dt, device=device)
        self.flag, self.offset = z(wp.int32, self.npoints), z(wp.int32, self.npoints)
        self.new_pos = z(wp.vec3d, self.npoints)
        self.found, self.reach = z(wp.int32, self.npoints), z(wp.float32, self.npoints)
        self.count = z(wp.int32, 1)
        self.created = z(wp.int32, len(zones))
        self.index = None
        self.scan_storage = scan_storage(self.npoints, device)

    def launch(self, io, A, ictl, tctl, nstep):
        """Refill the advanced zones of ``io`` (its zone arrays and zsurf) into the solver's
        arrays ``A`` after the step's other creations (every step is launched; the kernels
        act on refilling steps only)."""
        if not self.active:
            return
        dev, cap = self.device, A["pos"].shape[0]
        if self.index is None or self.index.shape[0] != cap:
            self.index = wp.zeros(cap, dtype=wp.int32, device=dev)
        self.count.zero_()
        self.created.zero_()
        wp.launch(list_buffer_kernel, dim=cap,
                  inputs=[ictl, nstep, self.rate, A["zone"], io.w_refill, self.count,
                          self.index], device=dev)
        self.found.zero_()
        self.reach.fill_(-np.inf)
        wp.launch(refill_reach_kernel, dim=(self.npoints, REACH_RUNS),
                  inputs=[ictl, nstep, self.rate, self.plane_pts, self.point_zone, io.w_dir,
                          io.zsurf64, io.gauges.columns, wp.float64(self.dp),
                          self.count, self.index, A["pos"], A["zone"], self.found,
                          self.reach], device=dev)
        wp.launch(refill_depth_kernel, dim=self.npoints,
                  inputs=[ictl, nstep, self.rate, self.plane_pts, self.point_zone, io.w_dir,
                          io.w_width, io.zsurf64, io.gauges.columns, wp.float64(self.dp),
                          self.found, self.reach, self.flag, self.new_pos], device=dev)
        wp.utils.array_scan(self.flag, self.offset, inclusive=False,
                            temp_storage=self.scan_storage)
        wp.launch(refill_create_kernel, dim=self.npoints,
                  inputs=[ictl, nstep, self.rate, self.flag, self.offset, self.new_pos,
                          self.point_zone, io.w_mk, float(io.rho0), A["pos"], A["vel"],
                          A["rho"], A["idp"], A["mk"], A["type"], A["excl"], A["zone"],
                          self.created], device=dev)
        wp.launch(refill_commit_kernel, dim=1,
                  inputs=[ictl, tctl, nstep, self.rate, self.flag, self.offset, cap, io.nz,
                          self.created, io.new_range, io.counts_total], device=dev)


__all__ = ["AdvancedRefill", "advanced_refill_points", "count_step_kernel", "scan_storage",
           "list_buffer_kernel", "refill_reach_kernel", "refill_depth_kernel",
           "refill_create_kernel", "refill_commit_kernel"]
