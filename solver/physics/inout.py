"""Inlet/outlet open boundaries (PHYSICS.md §8; DualSPHysics v5 ``JSphInOut``, Tafuni et al. 2018).

The zones come from the ``<special><inout>`` block (:mod:`.inout_zones` parses it); this
module runs them:

``InOut.from_case(case, device="cpu", kernel=2)``
    builds the zones of a :class:`sphsolver.io.CaseData` (``case.blocks["inout"]``), or
    returns None when the case has no (active) inout block.
``inout.initial_particles(particles) -> dict``
    the particles at time 0: the GenCase fluid particles that define ``<particles>`` zones
    are removed, ``layers`` buffer layers are created behind each zone's points (type 4,
    new ids above the largest one, mk of the zone), and normal fluid closer than 0.7 dp to
    a buffer particle is removed (a bound particle or another zone's buffer particle that
    close is an InputError).  Buffer velocity/density get their analytic values.
``inout.step(time, particles) -> StepResult``  (§8.4 steps 1-4; call after the particle
    update and before the cell re-division)
    ``particles``: dict of host numpy arrays (pos (N,3) float64, vel (N,3) float32, rho (N,)
    float32, idp (N,) uint32, mk (N,) uint16, type (N,) uint8, and any other per-particle
    arrays of N rows, e.g. the Verlet n-1 arrays ``vel_m1``/``rho_m1``, which are carried
    along).  Returns the new arrays (removed particles dropped, converted ones retyped, new
    buffer particles appended at the end with velocity 0 and density rho0), the records of
    the removed particles (for ``/excluded``, reason 4) and the counts of this step.
``inout.step_device(time, arrays, ictl)``  (the same on the solver's Warp arrays, the
    count and next id read and advanced in the device control words ``ictl``:
    classification kernel, new particles' slots from an exclusive prefix sum of the
    creation flags, advanced refilling (:mod:`.inout_refill`) every ``refillingrate``
    steps, all on the device; ``time`` a :class:`DeviceTime` (the solver's ``tctl``) or a
    host float; used by the solver hook, :mod:`.inout_hook`; ``inout.sync_counters()``
    brings the counts and the step count to the host)
``inout.update_buffer(time, pos, vel, rho, ptype, grid, sorted_index=False, also=())``
    (§8.4 step 5; call after the re-division, Warp arrays on the solver's device; the
    values that change with time from :mod:`.inout_clock`)
    zone of each buffer particle, analytic velocity/density, calculated zsurf from a gauge,
    ghost-node extrapolation (with the solver's CellGrid), interpolated velocity; ``also``
    lists further (vel, rho) array pairs that receive the same buffer values (the Verlet
    n-1 arrays).
``inout.constrain_motion(pos_before, pos_after, ptype)``
    for zones with interpolated velocity: buffer particles move along n only (§8.5).
``inout.part_attrs()`` / ``inout.end_interval()`` / ``inout.restore(attrs)``
    the counters (per zone: created, removed, converted, totals and per output interval),
    the zone state needed to continue a run (next id, step count, calculated zsurf, flow
    factor) as part attributes, and the restore of that state from a part's attributes.
``inout.summary()``
    counters for Run.json.

Bookkeeping: for every step, ``N_after = N_before + created - removed`` exactly; the solver
adds its own exclusions (density, position, movement) so that at every part
``particles = start + created - removed - excluded``.

Deviations from DualSPHysics v5.4 and limits (deliberate, documented):

- Ghost-node sums are accumulated in float64 whatever ``extrapolatemode`` says (1, 2 and 3
  are accepted); the 3-D velocity extrapolation uses the gradient of v_y for v_y (the
  DualSPHysics code reuses the gradient of v_x there).
- ``<useboxlimit><freecentre>``: the zone box is extended to infinity along its normal on
  the side facing away from the free centre (particles far behind a zone stay in it); the
  DualSPHysics source of this option was not available.
- ``<jetcircle>`` is rejected, as DualSPHysics v5.4 does; ``<imposezsurf><savevtk>`` is
  read but no VTK of the zsurf is written (the level is in the parts' attributes,
  ``inout_zsurf_current``).
- The zone of a buffer particle is derived from its position (nearest zone box) instead of
  being stored in its code, so restarts need no extra per-particle data.
- A calculated zsurf in 3-D is a row of levels across the zone, each buffer particle and
  refilling point taking its column's (:mod:`.inout_zsurf_line`, as v5.4's non-uniform
  zsurf); ``inout_zsurf_current`` of such a zone is the mean of its columns and
  ``inout_zsurf_columns`` holds them.
- New buffer particles take ids in particle order; DualSPHysics numbers them in the order
  of its list of inout particles, so the same particles may carry other ids.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import warp as wp

from ..errors import InputError
from ..state import I_NP, ICTL_SIZE, T_T, TCTL_SIZE
from .inout_clock import ZoneClock
from .inout_points import box_outside_distance_np, pairs_within
from .inout_reader import (INPUT_CONVERT, INPUT_NONE, INPUT_REMOVE, REFILL_ADVANCED,
                           REFILL_SIMPLE_FULL, RHO_CONSTANT, RHO_EXTRAPOLATED, RHO_HYDROSTATIC,
                           VEL_EXTRAPOLATED, VEL_INTERPOLATED, ZSURF_CALCULATED,
                           ZSURF_UNDEFINED)
from .inout_gauge import ZsurfGauges, surface_from_gauge, zsurf_merge_kernel
from .inout_refill import (AdvancedRefill, advanced_refill_points, count_step_kernel,
                           scan_storage)
from .inout_records import COUNTER_NAMES, STATE_PREFIX, Counters, InOutRecords
from .inout_meshdata import MeshZones, initial_points_below
from .inout_zones import CaseGeometry, InOutConfig, flow_to_vel, parse_inout
from .inout_extrapolate import (C_CREATED, C_REM_INPUT, C_REM_OUT, C_REM_ZSURF, C_TO_BUFFER,
                                C_TO_FLUID, NCOUNT, assign_zones_kernel, buffer_analytic_kernel,
                                classify_kernel, constrain_motion_kernel, create_kernel,
                                creation_flags_kernel, extrapolate_kernel, fill_new_kernel,
                                commit_created_kernel, halted_or_beyond, zero_new_tau_kernel)

TYPE_FLUID = 3
TYPE_BUFFER = 4
REASON_INOUT = 4              # /excluded reason "removed at an outlet / inout zone"


@dataclass
class StepResult:
    """What :meth:`InOut.step` returns.

    ``remove`` (N,) bool: particles removed by the zones; ``new_type`` (N,) uint8: types
    after conversion (3 <-> 4); ``create_pos`` (k,3), ``create_zone`` (k,), ``create_idp``
    (k,) uint32 and ``create_mk`` (k,) uint16: new buffer particles (velocity 0, density
    rho0); ``zone`` (N,) int64: zone of every buffer particle after the step (-1 others);
    ``particles``: the compacted host arrays (removed dropped, new ones appended);
    ``removed``: /excluded records of the removed particles (reason 4)."""

    remove: np.ndarray
    new_type: np.ndarray
    create_pos: np.ndarray
    create_zone: np.ndarray
    create_idp: np.ndarray
    create_mk: np.ndarray
    zone: np.ndarray
    counts: dict                     # this step: name -> (nzones,) int64
    particles: dict | None = None
    removed: dict | None = None
    n_before: int = 0
    n_after: int = 0

    @property
    def created(self) -> int:
        return int(self.counts["created"].sum())

    @property
    def removed_count(self) -> int:
        return int(self.counts["removed"].sum())




class InOut(InOutRecords):
    """Runs the inlet/outlet zones of a case (see the module docstring)."""

    def __init__(self, config: InOutConfig, geo: CaseGeometry, kernel: int = 2,
                 device="cpu"):
        self.config = config
        self.zones = config.zones
        self.geo = geo
        self.dim = geo.dim
        self.dp = geo.dp
        self.h = geo.h
        self.kernel = int(kernel)
        self.device = wp.get_device(device)
        self.rho0 = geo.rho0
        self.mass = float(geo.rho0 * (geo.dp ** geo.dim))
        self.hydro_k = float(geo.rho0 * abs(geo.gravity[2]) / geo.B)
        self.inv_gamma = 1.0 / geo.gamma
        self.nz = len(self.zones)
        self.counters = Counters(self.nz)
        self.next_idp = 0
        self.nstep = 0
        self.start_count = 0
        self.init_info = {}
        self.zsurf_current = np.array([z.zsurf.at(0.0, z.zsurf.value) for z in self.zones],
                                      dtype=np.float64)
        self._zone_arrays()
        self.set_periodic(np.zeros((1, 3)), geo.domain_min, geo.domain_max)
        self._zone_buf = None
        self._step_buf = None
        self._scan_tmp = None

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_case(cls, case, device="cpu", kernel: int | None = None, domain=None):
        node = case.blocks.get("inout") if case.blocks else None
        if node is None:
            return None
        if node.get("active") is not None and str(node.get("active")).strip().lower() in (
                "false", "0"):
            return None
        source = str(case.constants.get("source_xml", "") or case.name)
        geo = CaseGeometry.from_case(case, domain=domain)
        config = parse_inout(node, geo, source=source,
                             base_dir=os.path.dirname(os.path.abspath(source)) if source else ".")
        if kernel is None:
            kernel = int(case.parameters.get("Kernel", 2)) if case.parameters else 2
        self = cls(config, geo, kernel=kernel, device=device)
        return self

    def set_periodic(self, images, dom_lo, dom_hi):
        """Periodic image shifts (k,3) m, the zero shift first (the solver's
        ``images_np``), and the domain limits: the ghost-node and gauge sums then visit the
        periodic images of their points, as the solver's interaction does."""
        self.w_images = wp.array(np.asarray(images, dtype=np.float64).reshape(-1, 3),
                                 dtype=wp.vec3d, device=self.device)
        lo = np.where(np.isfinite(dom_lo), dom_lo, -1e300)
        hi = np.where(np.isfinite(dom_hi), dom_hi, 1e300)
        self.w_dom = (wp.vec3d(*[float(v) for v in lo]), wp.vec3d(*[float(v) for v in hi]))

    def _zone_arrays(self):
        """Per-zone constants as Warp arrays for the kernels."""
        dev = self.device
        Z = self.zones
        v3 = lambda rows: wp.array(np.asarray(rows, dtype=np.float64).reshape(-1, 3),
                                   dtype=wp.vec3d, device=dev)
        i32 = lambda vals: wp.array(np.asarray(vals, dtype=np.int32), dtype=wp.int32, device=dev)
        self.w_dir = v3([z.direction for z in Z])
        self.w_plane = v3([z.plane_point for z in Z])
        self.w_plane32 = wp.array(np.array([z.plane_f32() for z in Z]), dtype=wp.vec4d,
                                  device=dev)
        lo = np.array([z.box_min for z in Z])
        hi = np.array([z.box_max for z in Z])
        self.w_lo = v3(np.where(np.isfinite(lo), lo, -1e300))
        self.w_hi = v3(np.where(np.isfinite(hi), hi, 1e300))
        self.w_vel_on = i32([1 if z.velocity.analytic else 0 for z in Z])
        self.w_profile = i32([z.velocity.profile for z in Z])
        self.w_refill = i32([z.refilling for z in Z])
        self.w_rho_mode = i32([z.density.mode for z in Z])
        self.w_do_rho = i32([1 if z.density.mode == RHO_EXTRAPOLATED else 0 for z in Z])
        self.w_do_vel = i32([1 if z.velocity.mode == VEL_EXTRAPOLATED else 0 for z in Z])
        self.w_normal_only = i32([1 if z.velocity.mode == VEL_INTERPOLATED else 0 for z in Z])
        self.w_width = wp.array(np.array([z.width for z in Z], dtype=np.float64),
                                dtype=wp.float64, device=dev)
        self.w_treat = i32([z.input_treatment for z in Z])
        self.w_remove_above = i32([1 if z.zsurf.remove else 0 for z in Z])
        self.w_mk = i32([z.mk for z in Z])
        nz = len(Z)
        # zsurf of every zone at the step's time: float64 for the step, float32 for the
        # buffer values
        self.zsurf64 = wp.zeros(nz, dtype=wp.float64, device=dev)
        self.zsurf32 = wp.zeros(nz, dtype=wp.float32, device=dev)
        self.clock = ZoneClock(Z, dev)
        self.gauges = ZsurfGauges(Z, self.dim, self.dp, dev)
        self.gauges.push(self.zsurf_current)
        self.mesh = MeshZones(Z, self.gauges.col_first, dev)
        self.refill = AdvancedRefill(Z, self.dp, self.config.refilling_rate, dev)
        self._w_counts = wp.zeros((nz, NCOUNT), dtype=wp.int32, device=dev)
        self.counts_total = wp.zeros((nz, NCOUNT), dtype=wp.int64, device=dev)
        # (first index, count) of the particles created in the last step
        self.new_range = wp.zeros(2, dtype=wp.int32, device=dev)
        self.w_nstep = wp.zeros(1, dtype=wp.int32, device=dev)
        self._uploaded = {}
        self._w_host_ictl = wp.zeros(ICTL_SIZE, dtype=wp.int32, device=dev)
        self._w_host_tctl = wp.zeros(TCTL_SIZE, dtype=wp.float64, device=dev)
        self.needs_motion_constraint = any(z.velocity.mode == VEL_INTERPOLATED for z in Z)
        self.needs_extrapolation = any(z.density.mode == RHO_EXTRAPOLATED or
                                       z.velocity.mode == VEL_EXTRAPOLATED for z in Z)

    # ------------------------------------------------------------------ zones on host
    def zone_of(self, pos: np.ndarray) -> np.ndarray:
        """Zone index of positions (nearest zone box, as assign_zones_kernel)."""
        if pos.shape[0] == 0:
            return np.zeros(0, dtype=np.int64)
        d = np.stack([box_outside_distance_np(pos, z.box_min, z.box_max) for z in self.zones])
        return np.argmin(d, axis=0)

    def zone_of_particles(self, pos, ptype) -> np.ndarray:
        """Zone of every particle (-1 for non-buffer particles)."""
        z = np.full(pos.shape[0], -1, dtype=np.int64)
        b = np.nonzero(np.asarray(ptype) == TYPE_BUFFER)[0]
        z[b] = self.zone_of(np.asarray(pos)[b])
        return z

    def zsurf_at(self, t: float) -> np.ndarray:
        return np.array([z.zsurf.at(t, self.zsurf_current[i]) for i, z in enumerate(self.zones)],
                        dtype=np.float64)

    def _analytic_np(self, t, pos, zone, vel, rho):
        """Host version of buffer_analytic_kernel (initial particles, interpolated mode)."""
        zs = self.zsurf_at(t)
        for i, z in enumerate(self.zones):          # loop over zones, vectorised inside
            sel = zone == i
            if not sel.any():
                continue
            pz = pos[sel, 2].astype(np.float32)
            if z.velocity.analytic:
                v = z.velocity.speed(pz, t)
                if z.refilling == REFILL_SIMPLE_FULL:
                    above = pos[sel, 2] > np.float64(np.float32(zs[i]))
                    v = np.where(above, np.float32(0), v)
                vel[sel] = (v[:, None] * z.direction[None, :].astype(np.float32))
            elif z.velocity.mesh is not None:
                vel[sel] = z.velocity.mesh.velocity(t, pos[sel], z.direction)
            elif z.velocity.mode == VEL_INTERPOLATED:
                vel[sel] = z.velocity.grid.interpolate(t, pos[sel])
            if z.density.mode == RHO_CONSTANT:
                rho[sel] = np.float32(self.rho0)
            elif z.density.mode == RHO_HYDROSTATIC:
                base = 1.0 + np.float32(self.hydro_k) * (np.float32(zs[i]) - pz)
                rho[sel] = np.where(base > 1, np.float32(self.rho0) *
                                    np.power(np.maximum(base, 1).astype(np.float32),
                                             np.float32(self.inv_gamma)),
                                    np.float32(self.rho0)).astype(np.float32)

    # ------------------------------------------------------------------ time 0
    def initial_particles(self, particles: dict) -> dict:
        """The particles at time 0 with the buffer layers (see the module docstring)."""
        p = {k: np.asarray(v) for k, v in particles.items()}
        n0 = p["pos"].shape[0]
        keep = np.ones(n0, dtype=bool)
        removed_mk = 0
        for z in self.zones:
            if z.mkfluid >= 0:
                sel = (p["mk"] == z.mk) & (p["type"] == TYPE_FLUID)
                removed_mk += int(sel.sum())
                keep &= ~sel
        p = {k: v[keep] for k, v in p.items()}
        next_id = int(particles["idp"].max()) + 1 if n0 else 0
        zs0 = self.zsurf_at(0.0)
        new_pos, new_zone, npoints_ok = [], [], []
        for i, z in enumerate(self.zones):
            active = np.ones(z.points.shape[0], dtype=bool)
            if z.zsurf.column_levels is not None:
                active = initial_points_below(z)
            elif z.refilling != REFILL_SIMPLE_FULL and z.zsurf.mode != ZSURF_UNDEFINED:
                # float32 as JSphInOutZsurf::SetInitialPoints; a zone with gauge columns
                # starts empty (inout_zsurf_line)
                active = (z.points[:, 2].astype(np.float32) <= np.float32(zs0[i])
                          if z.zsurf_columns == 0 else ~active)
            npoints_ok.append(int(active.sum()))
            pts = z.points[active]
            layers = [pts - z.direction * (k * self.dp) for k in range(z.layers)]
            if layers:
                q = np.concatenate(layers)
                new_pos.append(q)
                new_zone.append(np.full(q.shape[0], i))
            if z.velocity.flow_active:
                z.velocity.flow_to_vel = flow_to_vel(self.dim, self.dp, z.velocity.flow_ratio,
                                                     npoints_ok[-1]) * z.velocity.flow_units
        bpos = np.concatenate(new_pos) if new_pos else np.zeros((0, 3))
        bzone = np.concatenate(new_zone) if new_zone else np.zeros(0, dtype=np.int64)
        # Particles closer than 0.7 dp to an initial buffer particle.
        ii, jj, _ = pairs_within(p["pos"], bpos, 0.7 * self.dp)
        close_fluid = np.zeros(p["pos"].shape[0], dtype=bool)
        is_fluid = p["type"] == TYPE_FLUID
        close_fluid[ii[is_fluid[ii]]] = True
        bad = ii[~is_fluid[ii]]
        if bad.size:
            q = p["pos"][bad[0]]
            raise InputError(f"a {'bound' if p['type'][bad[0]] < 3 else 'buffer'} particle at "
                             f"({q[0]:g},{q[1]:g},{q[2]:g}) is closer than 0.7dp to the "
                             f"initial buffer of inout zone {bzone[jj[~is_fluid[ii]][0]]}",
                             file=self.config.source,
                             line=self.zones[bzone[jj[~is_fluid[ii]][0]]].line,
                             valid="keep boundaries at least dp from the buffer layers")
        bi, bj, _ = pairs_within(bpos, bpos, 0.7 * self.dp)
        clash = (bi != bj) & (bzone[bi] != bzone[bj])
        if clash.any():
            z1, z2 = bzone[bi[clash][0]], bzone[bj[clash][0]]
            raise InputError(f"the buffers of inout zones {z1} and {z2} overlap",
                             file=self.config.source, line=self.zones[z2].line,
                             valid="zones whose buffer layers are at least 0.7dp apart")
        removed_close = int(close_fluid.sum())
        p = {k: v[~close_fluid] for k, v in p.items()}
        nb = bpos.shape[0]
        extra = {}
        for k, v in p.items():
            extra[k] = np.zeros((nb,) + v.shape[1:], dtype=v.dtype)
        extra["pos"] = bpos.astype(np.float64)
        extra["idp"] = np.arange(next_id, next_id + nb, dtype=np.uint32)
        extra["type"] = np.full(nb, TYPE_BUFFER, dtype=p["type"].dtype)
        extra["mk"] = np.array([self.zones[i].mk for i in bzone], dtype=p["mk"].dtype) \
            if nb else np.zeros(0, dtype=p["mk"].dtype)
        extra["rho"] = np.full(nb, self.rho0, dtype=np.float32)
        vel = np.zeros((nb, 3), dtype=np.float32)
        rho = np.full(nb, self.rho0, dtype=np.float32)
        self._analytic_np(0.0, bpos, bzone, vel, rho)
        extra["vel"] = vel
        extra["rho"] = rho
        if "press" in extra:
            extra["press"] = (self.geo.B * ((rho / self.rho0) ** self.geo.gamma - 1)).astype(
                np.float32)
        out = {k: np.concatenate([p[k], extra[k]]) for k in p}
        self.next_idp = next_id + nb
        self.start_count = out["pos"].shape[0]
        self.clock.rebuild()            # the flow factors are known now
        self.init_info = {"removed_mkfluid": removed_mk, "removed_close": removed_close,
                          "buffer_created": nb, "points_active": npoints_ok}
        return out

    # ------------------------------------------------------------------ per step
    def step(self, time: float, particles: dict, compact: bool = True) -> StepResult:
        """§8.4 steps 1-4 on host numpy arrays (see the module docstring).  Particles with
        a non-zero ``particles["excl"]`` (already excluded by the solver in this step) are
        left alone.  With ``compact`` the result also holds the compacted arrays."""
        self.nstep += 1
        p = particles
        pos = np.asarray(p["pos"], dtype=np.float64)
        ptype = np.asarray(p["type"])
        n = pos.shape[0]
        live = np.ones(n, dtype=bool) if p.get("excl") is None else np.asarray(p["excl"]) == 0
        zs = self.zsurf_at(time)
        columns = self.mesh.host_levels(self.gauges.pull_columns(), time)
        below = lambda i, q: self.gauges.below_at(i, q, columns, zs[i])
        counts = {name: np.zeros(self.nz, dtype=np.int64) for name in COUNTER_NAMES}
        new_type = ptype.copy()
        remove = np.zeros(n, dtype=bool)
        create_from = []            # (positions, zone index)
        fluid = (ptype == TYPE_FLUID) & live
        buffer = (ptype == TYPE_BUFFER) & live
        bzone = np.full(n, -1, dtype=np.int64)
        bidx = np.nonzero(buffer)[0]
        bzone[bidx] = self.zone_of(pos[bidx])
        fidx = np.nonzero(fluid)[0]
        for i, z in enumerate(self.zones):                # loop over zones only
            # 2-3: normal fluid now in the zone
            if z.input_treatment != INPUT_NONE or z.zsurf.remove:
                fin = fidx[z.in_zone(pos[fidx], self.config.use_box_limit)]
                fin = fin[~remove[fin] & (new_type[fin] == TYPE_FLUID)]
                if fin.size:
                    above = (~below(i, pos[fin]) if z.zsurf.remove
                             else np.zeros(fin.size, bool))
                    rm = above | (z.input_treatment == INPUT_REMOVE)
                    conv = ~rm & (z.input_treatment == INPUT_CONVERT)
                    remove[fin[rm]] = True
                    counts["removed_zsurf"][i] += int(above.sum())
                    counts["removed_input"][i] += int((rm & ~above).sum())
                    new_type[fin[conv]] = TYPE_BUFFER
                    bzone[fin[conv]] = i
                    counts["to_buffer"][i] += int(conv.sum())
            # 4: buffer particles of the zone
            bi = bidx[bzone[bidx] == i]
            if bi.size == 0:
                continue
            d = -z.plane_distance(pos[bi])                # depth behind the plane
            out = d > z.width
            below_b = below(i, pos[bi])
            above = ~below_b if z.zsurf.remove else np.zeros(bi.size, bool)
            rm = out | above
            remove[bi[rm]] = True
            counts["removed_outflow"][i] += int(out.sum())
            counts["removed_zsurf"][i] += int((above & ~out).sum())
            cross = ~rm & (d < 0)
            new_type[bi[cross]] = TYPE_FLUID
            bzone[bi[cross]] = -1
            counts["to_fluid"][i] += int(cross.sum())
            if z.refilling != REFILL_ADVANCED:
                mk = cross.copy()
                if z.refilling != REFILL_SIMPLE_FULL:
                    mk &= below_b
                if mk.any():
                    create_from.append((pos[bi[mk]] - z.direction * z.width, i))
        bzone[remove] = -1
        # Advanced refilling every refillingrate steps, from the first one on (DualSPHysics
        # tests its 0-based step count: Nstep % RefillingRate == 0).
        if self._refilling_step():
            for i, z in enumerate(self.zones):
                if z.refilling != REFILL_ADVANCED:
                    continue
                sel = np.nonzero(bzone == i)[0]
                pts = advanced_refill_points(z, pos[sel], lambda q, i=i: below(i, q), self.dp,
                                             self.dim)
                if pts.shape[0]:
                    create_from.append((pts, i))
        counts["removed"] = counts["removed_outflow"] + counts["removed_input"] + \
            counts["removed_zsurf"]
        if create_from:
            cpos = np.concatenate([c[0] for c in create_from]).astype(np.float64)
            czone = np.concatenate([np.full(c[0].shape[0], c[1]) for c in create_from])
        else:
            cpos = np.zeros((0, 3))
            czone = np.zeros(0, dtype=np.int64)
        nc = cpos.shape[0]
        counts["created"] = np.bincount(czone, minlength=self.nz).astype(np.int64)
        cidp = np.arange(self.next_idp, self.next_idp + nc, dtype=np.uint32)
        self.next_idp += nc
        cmk = np.array([self.zones[i].mk for i in czone], dtype=np.uint16)
        self.counters.add(counts)
        res = StepResult(remove=remove, new_type=new_type, create_pos=cpos, create_zone=czone,
                         create_idp=cidp, create_mk=cmk, zone=bzone, counts=counts,
                         n_before=n, n_after=n - int(remove.sum()) + nc)
        assert int(remove.sum()) == res.removed_count
        if compact:
            self.apply(res, particles, time)
        return res

    def apply(self, res: StepResult, p: dict, time: float = 0.0):
        """Fill ``res.particles`` (compacted host arrays) and ``res.removed`` (records)."""
        remove = res.remove
        pos = np.asarray(p["pos"], dtype=np.float64)
        nrm = int(remove.sum())
        res.removed = {"idp": np.asarray(p["idp"])[remove].astype(np.uint32),
                       "pos": pos[remove].copy(),
                       "vel": np.asarray(p["vel"])[remove].astype(np.float32),
                       "rho": np.asarray(p["rho"])[remove].astype(np.float32),
                       "reason": np.full(nrm, REASON_INOUT, dtype=np.uint8),
                       "time": np.full(nrm, float(time))}
        keep = ~remove
        out = {k: (res.new_type if k == "type" else np.asarray(v))[keep] for k, v in p.items()}
        nc = res.create_pos.shape[0]
        if nc:
            add = {k: np.zeros((nc,) + v.shape[1:], dtype=v.dtype) for k, v in out.items()}
            add["pos"] = res.create_pos
            add["idp"] = res.create_idp
            add["type"] = np.full(nc, TYPE_BUFFER, dtype=out["type"].dtype)
            add["mk"] = res.create_mk.astype(out["mk"].dtype)
            for k in add:
                if k.startswith("rho"):
                    add[k] = np.full(nc, self.rho0, dtype=out[k].dtype)
            out = {k: np.concatenate([out[k], add[k]]) for k in out}
        res.particles = out
        assert out["pos"].shape[0] == res.n_after
        return out

    def buffer_bound(self) -> int:
        """An upper bound of the particles one step can create (capacity planning)."""
        return int(sum(z.points.shape[0] * (z.layers + 3) for z in self.zones))

    def step_device(self, time, arrays: dict, ictl) -> None:
        """§8.4 steps 1-4 on the device arrays (the solver's path).  ``time``: the time of
        the step's end, a :class:`DeviceTime` (the solver's) or a host float.  ``arrays``:
        Warp arrays pos, vel, rho, idp, mk, type, excl, zone, optional vel_m1/rho_m1
        (Verlet) and tau (SPS).  ``ictl``: the solver's int32 control words on the device,
        whose count n (``I_NP``) and next id (``I_NEXT_IDP``) the kernels read and advance
        there: every kernel is launched over the capacity, returns beyond n and when the
        step is halted (``I_HALT``), so nothing is read back and the launches can be
        captured in a CUDA graph.  Removals set excl = 4, conversions retype, new buffer
        particles are appended at [n, n + k) with ids next_idp.. (simple refilling: an
        exclusive prefix sum of the creation flags gives each its slot, in particle order;
        advanced refilling, :mod:`.inout_refill`, after them on the steps it runs).  More
        new particles than the capacity holds is the failure FAIL_CAPACITY (nothing
        created).  The counts and the step count accumulate on the device;
        :meth:`sync_counters` brings them to the host."""
        dev = self.device
        A = arrays
        tctl, with_dt = self._clock(time)
        cap = A["pos"].shape[0]
        wp.launch(count_step_kernel, dim=1, inputs=[ictl, self.w_nstep], device=dev)
        self._zone_values(ictl, tctl, with_dt)
        if self._step_buf is None or self._step_buf[0].shape[0] != cap:
            self._step_buf = tuple(wp.zeros(cap, dtype=wp.int32, device=dev) for _ in range(3))
            self._scan_tmp = scan_storage(cap, dev)
        create, flag, offset = self._step_buf
        counts = self._w_counts
        counts.zero_()
        wp.launch(classify_kernel, dim=cap,
                  inputs=[A["pos"], A["type"], A["excl"], ictl, self.nz, self.w_lo, self.w_hi,
                          self.w_plane, self.w_dir, self.w_width, self.w_treat,
                          self.w_refill, self.w_remove_above, self.zsurf64, self.gauges.columns,
                          1 if self.config.use_box_limit else 0, A["zone"], create, counts],
                  device=dev)
        wp.launch(creation_flags_kernel, dim=cap, inputs=[create, ictl, flag], device=dev)
        wp.utils.array_scan(flag, offset, inclusive=False, temp_storage=self._scan_tmp)
        wp.launch(create_kernel, dim=cap,
                  inputs=[create, flag, offset, ictl, self.w_dir, self.w_width, self.w_mk,
                          float(self.rho0), A["pos"], A["vel"], A["rho"],
                          A["idp"], A["mk"], A["type"], A["excl"], A["zone"], counts],
                  device=dev)
        wp.launch(commit_created_kernel, dim=1,
                  inputs=[counts, self.nz, ictl, tctl, cap, self.new_range,
                          self.counts_total], device=dev)
        self.refill.launch(self, A, ictl, tctl, self.w_nstep)
        if A.get("vel_m1") is not None:
            wp.launch(fill_new_kernel, dim=cap,
                      inputs=[ictl, self.new_range, A["vel_m1"], A["rho_m1"], float(self.rho0)],
                      device=dev)
        if A.get("tau") is not None and A["tau"].shape[0] == cap:
            wp.launch(zero_new_tau_kernel, dim=cap, inputs=[ictl, self.new_range, A["tau"]],
                      device=dev)

    def sync_counters(self) -> dict:
        """Adds the counts accumulated on the device since the last call to ``counters``,
        takes the step count ``nstep`` from there (host reads: at output times) and returns
        the counts (per zone, by name)."""
        c = self.counts_total.numpy().copy()
        self.counts_total.zero_()
        self.nstep = int(self.w_nstep.numpy()[0])
        step_counts = {name: np.zeros(self.nz, dtype=np.int64) for name in COUNTER_NAMES}
        step_counts["to_buffer"] += c[:, C_TO_BUFFER]
        step_counts["removed_input"] += c[:, C_REM_INPUT]
        step_counts["removed_zsurf"] += c[:, C_REM_ZSURF]
        step_counts["removed_outflow"] += c[:, C_REM_OUT]
        step_counts["to_fluid"] += c[:, C_TO_FLUID]
        step_counts["created"] += c[:, C_CREATED]
        step_counts["removed"] = step_counts["removed_outflow"] + \
            step_counts["removed_input"] + step_counts["removed_zsurf"]
        self.counters.add(step_counts)
        return step_counts

    def _refilling_step(self) -> bool:
        """Whether this step (``nstep``, counted from 1) refills advanced zones: the 1st,
        the (1 + refillingrate)th, ... as DualSPHysics's ``Nstep % RefillingRate == 0``
        with its step count from 0."""
        return (self.nstep - 1) % self.config.refilling_rate == 0

    # ------------------------------------------------------------------ buffer data
    def _ensure_zone_buffer(self, size):
        if self._zone_buf is None or self._zone_buf.shape[0] < size:
            self._zone_buf = wp.zeros(max(size, 16), dtype=wp.int32, device=self.device)
        return self._zone_buf

    def _launch_count(self, arr, n, ictl):
        """(launch dimension, device control words): the solver passes ``ictl``, its
        control words (count ``ictl[I_NP]``, halt flag), and the kernels run over the
        capacity ``arr.shape[0]`` without a host read; otherwise n (host, default the array
        length) is written to control words of the zones' own (only when it changes)."""
        if ictl is not None:
            return arr.shape[0], ictl
        n = arr.shape[0] if n is None else int(n)
        words = np.zeros(ICTL_SIZE, dtype=np.int32)
        words[I_NP] = n
        self._upload(self._w_host_ictl, words)
        return n, self._w_host_ictl

    def _clock(self, time):
        """(tctl, with_dt) of ``time``: a :class:`DeviceTime`, or a host float written to
        time words of the zones' own (only when it changes)."""
        if isinstance(time, DeviceTime):
            return time.tctl, int(time.plus_dt)
        words = np.zeros(TCTL_SIZE, dtype=np.float64)
        words[T_T] = float(time)
        self._upload(self._w_host_tctl, words)
        return self._w_host_tctl, 0

    def assign_zones(self, pos, ptype, n=None, ictl=None, out=None):
        """Zone index (int32 Warp array ``out``, default one of the zones' own; -1 for
        non-buffer particles) of the particles [0, n) (``ictl``: n on the device, see
        :meth:`_launch_count`)."""
        dim, ictl = self._launch_count(pos, n, ictl)
        zone = self._ensure_zone_buffer(dim) if out is None else out
        if dim:
            wp.launch(assign_zones_kernel, dim=dim,
                      inputs=[pos, ptype, ictl, self.nz, self.w_lo, self.w_hi, zone],
                      device=self.device)
        return zone

    def update_buffer(self, time, pos, vel, rho, ptype, grid=None, sorted_index=False,
                      also=(), n=None, ictl=None, zone_out=None):
        """§8.4 step 5 on the device (see the module docstring) for the particles [0, n)
        (``ictl``: n on the device, see :meth:`_launch_count`) at ``time`` (a
        :class:`DeviceTime` or a host float).  ``grid`` is the solver's CellGrid of the
        current positions; ``sorted_index``: True when the grid's ``sorted_index`` maps
        cell order to the arrays' order (arrays not physically sorted), False when the
        arrays are in cell order; ``zone_out``: the array that receives the particles'
        zones (default one of the zones' own)."""
        dim, ictl = self._launch_count(pos, n, ictl)
        if dim == 0:
            return
        tctl, with_dt = self._clock(time)
        zone = self.assign_zones(pos, ptype, ictl=ictl, out=zone_out)
        self._zone_values(ictl, tctl, with_dt)
        dev = self.device
        ck = self.clock
        wp.launch(buffer_analytic_kernel, dim=dim,
                  inputs=[pos, zone, ictl, self.w_dir, self.w_vel_on, self.w_profile, ck.c0,
                          ck.c1, ck.tfrac, self.w_refill, self.w_rho_mode, self.zsurf32,
                          self.gauges.columns, float(self.rho0), float(self.hydro_k),
                          float(self.inv_gamma), vel, rho], device=dev)
        if self.needs_extrapolation:
            if grid is None:
                raise ValueError("update_buffer needs the cell grid for extrapolated zones")
            wp.launch(extrapolate_kernel, dim=dim,
                      inputs=[grid, 1 if sorted_index else 0, pos, ptype, zone, ictl,
                              self.w_plane32, self.w_do_rho, self.w_do_vel,
                              wp.float64(self.config.determ_limit), float(self.h),
                              self.kernel, self.dim, float(self.mass), self.w_images,
                              int(self.w_images.shape[0]), self.w_dom[0], self.w_dom[1],
                              vel, rho], device=dev)
        self.mesh.set_velocity(ictl, tctl, with_dt, dim, pos, zone, self.w_dir, vel)
        if ck.has_grid:
            ck.grid_velocity(ictl, tctl, with_dt, dim, pos, zone, vel)
        for v2, r2 in also:
            wp.launch(_copy_buffer_kernel, dim=dim, inputs=[zone, ictl, vel, rho, v2, r2],
                      device=dev)

    def _upload(self, arr, values: np.ndarray):
        """Writes the host ``values`` to the device array ``arr`` only when they differ from
        the last ones written there."""
        last = self._uploaded.get(id(arr))
        if last is not None and last[0] is arr and last[1].tobytes() == values.tobytes():
            return
        arr.assign(values)
        self._uploaded[id(arr)] = (arr, values.copy())

    def constrain_motion(self, pos_before, pos_after, ptype, n=None, ictl=None):
        """Buffer particles of interpolated-velocity zones (their zone from ``pos_before``)
        move along n only (§8.5): pos_after = pos_before + n (n . (pos_after -
        pos_before))."""
        if not self.needs_motion_constraint:
            return
        dim, ictl = self._launch_count(pos_after, n, ictl)
        zone = self.assign_zones(pos_before, ptype, ictl=ictl)
        wp.launch(constrain_motion_kernel, dim=dim,
                  inputs=[pos_before, pos_after, zone, ictl, self.w_normal_only, self.w_dir],
                  device=self.device)

    def zsurf_unmeasured(self):
        """Calculated zsurf levels before their first measurement: 0 (m), as DualSPHysics
        v5.4's mesh gauge holds them until it first measures."""
        for i, z in enumerate(self.zones):
            if z.zsurf.mode == ZSURF_CALCULATED:
                self.zsurf_current[i] = 0.0
        self.gauges.push(self.zsurf_current)

    def measure_zsurf(self, pos, ptype, rho, grid, sorted_index=False, ictl=None):
        """Water level in front of zones with a calculated zsurf (§8.3, :mod:`.inout_gauge`),
        from the particles as they are, on the device: DualSPHysics measures it after the
        particle update and before the inout step (``RunGaugeSystem`` then
        ``InOutComputeStep``), with the cell list of the previous division, and the step
        and the buffer update use that level (:meth:`pull_zsurf` brings it to
        ``zsurf_current``).  ``ictl``: the solver's control words (the halt flag)."""
        _, ictl = self._launch_count(pos, None, ictl)
        self.gauges.measure(ictl, grid, 1 if sorted_index else 0, pos, ptype, rho, self.h,
                            self.kernel, self.dim, self.mass, self.w_images, self.w_dom[0],
                            self.w_dom[1])

    def pull_zsurf(self):
        """``zsurf_current`` of the calculated zones from the device (a host read)."""
        self.gauges.pull(self.zsurf_current)

    def _zone_values(self, ictl, tctl, with_dt):
        """The zones' velocity profiles and zsurf at the device time (:mod:`.inout_clock`):
        the given zsurf merged with the calculated levels into ``zsurf64`` (step kernels)
        and ``zsurf32`` (buffer kernel)."""
        self.clock.launch(ictl, tctl, with_dt)
        wp.launch(zsurf_merge_kernel, dim=self.nz,
                  inputs=[ictl, self.clock.zs_given, self.gauges.level, self.gauges.calculated,
                          self.zsurf64, self.zsurf32], device=self.device)
        self.mesh.set_levels(ictl, tctl, with_dt, self.gauges.col_level)

    def part_attrs(self) -> dict:
        """The records' attributes and the gauge columns' levels (m, flat, zone by zone;
        empty without non-uniform zones; a host read)."""
        a = super().part_attrs()
        a[f"{STATE_PREFIX}zsurf_columns"] = self.gauges.pull_columns()
        return a

    def restore(self, attrs: dict, source: str = ""):
        super().restore(attrs, source)
        cols = attrs.get(f"{STATE_PREFIX}zsurf_columns")
        self.gauges.push(self.zsurf_current,
                         None if cols is None else np.asarray(cols, dtype=np.float64))
        self.w_nstep.assign(np.array([self.nstep], dtype=np.int32))
        self.clock.rebuild()

    def config_lines(self) -> list:
        lines = self.config.describe()
        if self.init_info:
            lines.append(f"  initial buffer particles {self.init_info['buffer_created']}, fluid "
                         f"removed: {self.init_info['removed_mkfluid']} zone particles, "
                         f"{self.init_info['removed_close']} closer than 0.7dp")
        return lines


@dataclass(frozen=True)
class DeviceTime:
    """The simulated time on the device: ``tctl[T_T]`` [s], plus ``tctl[T_DT]`` [s] (the
    time at the end of the step) when ``plus_dt``; ``tctl``: the solver's float64 control
    words."""

    tctl: wp.array
    plus_dt: bool = True


@wp.kernel
def _copy_buffer_kernel(zone: wp.array(dtype=wp.int32), ictl: wp.array(dtype=wp.int32),
                        vel: wp.array(dtype=wp.vec3), rho: wp.array(dtype=float),
                        vel2: wp.array(dtype=wp.vec3), rho2: wp.array(dtype=float)):
    i = wp.tid()
    if halted_or_beyond(ictl, i):
        return
    if zone[i] >= 0:
        vel2[i] = vel[i]
        rho2[i] = rho[i]


__all__ = ["InOut", "StepResult", "DeviceTime", "pairs_within", "surface_from_gauge",
           "REASON_INOUT", "COUNTER_NAMES"]
