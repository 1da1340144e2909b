"""The solver's inlet/outlet hook (solver/run.py docstring "INOUT HOOK"; PHYSICS.md §8.4-8.5).

:func:`setup` builds :class:`sphsolver.physics.inout.InOut` for a ``Simulation`` and returns
a :class:`SolverHook` (or :class:`InactiveHook` for an ``<inout active="false">`` block),
whose calls the solver makes around its step: ``initial_values`` after the first division,
``step`` after the particle update, ``update_buffer`` after the division, ``summary`` at
every part.
"""

from __future__ import annotations

import numpy as np
import warp as wp

from ..errors import InputError
from .inout import TYPE_BUFFER, InOut
from .inout_reader import VEL_INTERPOLATED
from .inout_records import STATE_PREFIX

# steps of new particles (``InOut.buffer_bound`` each) the capacity holds beyond the count
# when it grows: the host reads the count at most once in that many steps
HEADROOM_STEPS = 16


def setup(sim):
    """Build the zones of ``sim.case`` on ``sim.device`` and set up the buffers (hook of
    ``Simulation.initialise``).  A restart (``sim.restart_attrs``: the attributes of the
    part restarted from) restores the zone state instead of creating the initial buffers."""
    node = sim.case.blocks.get("inout") if sim.case.blocks else None
    if node is None or str(node.get("active", "true")).strip().lower() in ("false", "0"):
        sim.log("inout: the <inout> block is inactive (active=\"false\"): no zones")
        return InactiveHook()
    return SolverHook(sim)


class InactiveHook:
    """The hook of a case whose <inout> block is switched off: does nothing."""

    needs_host_time = False

    def step(self, sim, t_next, dt):
        return None

    def update_buffer(self, sim, grid, t_next):
        return None

    def initial_values(self, sim, grid):
        return None

    def summary(self) -> dict:
        return {}


class SolverHook:
    """Adapter between :class:`InOut` and the solver's ``Simulation`` (see run.py)."""

    def __init__(self, sim):
        from ..state import I_NEXT_IDP, I_NP
        self._I_NP, self._I_NEXT_IDP = I_NP, I_NEXT_IDP
        self.sim = sim
        self.io = InOut.from_case(sim.case, device=sim.device, kernel=int(sim.cfg.kernel),
                                  domain=(sim.pointmin, sim.pointmax))
        self.verlet = not sim.symplectic
        # zones constant in time: the step's t_next and dt are not read from the device
        self.needs_host_time = self.io.time_dependent
        self._prev_positions = None
        self._restarted = False
        self.io.set_periodic(sim.images_np, sim.pointmin, sim.pointmax)
        restart = getattr(sim, "restart_attrs", None)
        if restart and f"{STATE_PREFIX}nzones" in restart:
            self.io.restore(restart, source=str(getattr(sim, "restart_path", "")))
            self._restarted = True
            # the buffers are in the part; refresh the zone array
            n = sim.n()
            self._write_zone(self.io.zone_of_particles(sim.p.pos[:n].numpy(),
                                                       sim.p.type[:n].numpy()), 0, n)
        elif restart:
            raise InputError("the part restarted from holds no inlet/outlet state",
                             file=str(getattr(sim, "restart_path", "")) or None,
                             valid="a part written by a run with these inout zones")
        else:
            self._initial_buffers()
        if self.io.needs_motion_constraint:
            n = sim.n()
            self.io.assign_zones(sim.p.pos, sim.p.type, n)
            self._remember_positions(sim, n)
        for line in self.io.config_lines():
            sim.log(line)
        self._n_bound = sim.n()

    # the solver's arrays -------------------------------------------------------------
    def _host(self, n, names):
        P = self.sim.p
        return {k: getattr(P, k)[:n].numpy() for k in names}

    def _write_zone(self, zone, start, stop):
        if self.sim.p.zone is not None and stop > start:
            self.sim.p.zone[start:stop].assign(np.asarray(zone, dtype=np.int32))

    def _initial_buffers(self):
        sim = self.sim
        n = sim.n()
        names = ("pos", "vel", "rho", "idp", "mk", "type")
        parts = self._host(n, names)
        out = self.io.initial_particles(parts)
        m = out["pos"].shape[0]
        if m > sim.capacity:
            sim.grow(self._capacity_for(m))
        sim.replace_particles(out)
        self.io.next_idp = int(sim.ictl.numpy()[self._I_NEXT_IDP])
        self._write_zone(self.io.zone_of_particles(out["pos"], out["type"]), 0, m)

    def _capacity_for(self, m):
        size = self.io.config.memory_resize[1] if self.sim.capacity > 1 else \
            self.io.config.memory_resize[0]
        nbuf = max(1, int(sum(z.points.shape[0] * z.layers for z in self.io.zones)))
        return int(m + max(size, 1.0) * nbuf + 16)

    # hook calls ----------------------------------------------------------------------
    def step(self, sim, t_next, dt):
        """After the particle update, before the division: create, remove, convert (on the
        device, :meth:`InOut.step_device`, which reads and advances the count in
        ``sim.ictl`` there)."""
        if self.io.needs_motion_constraint:
            n = sim.n()
            host = self._host(n, ("pos", "type"))
            self._constrain(sim, host, n, dt)
        P = sim.p
        self.io.measure_zsurf(P.pos, P.type, P.rho, sim.grid)
        self._ensure_capacity(sim)
        P, I = sim.p, sim.integ
        arrays = {"pos": P.pos, "vel": P.vel, "rho": P.rho, "idp": P.idp, "mk": P.mk,
                  "type": P.type, "excl": P.excl, "zone": P.zone,
                  "vel_m1": I.vel_m1 if self.verlet else None,
                  "rho_m1": I.rho_m1 if self.verlet else None, "tau": I.tau}
        self.io.step_device(t_next, arrays, sim.ictl)
        self._n_bound += self.io.buffer_bound()

    def _ensure_capacity(self, sim):
        """Room for the particles one step may create (``buffer_bound``), judged from a host
        bound of n: the count at its last host read plus ``buffer_bound`` per step since
        (the division only removes).  n is read only when that bound does not fit; a
        capacity too small for HEADROOM_STEPS more steps grows, so that the read comes
        back at most every HEADROOM_STEPS steps."""
        need = self.io.buffer_bound()
        if self._n_bound + need > sim.capacity:
            self._n_bound = sim.n()
            if self._n_bound + HEADROOM_STEPS * need > sim.capacity:
                # keeps particles, flags and zones
                sim.grow(self._capacity_for(self._n_bound + HEADROOM_STEPS * need))

    def _constrain(self, sim, host, n, dt):
        """Interpolated-velocity zones: buffer particles move along n only (§8.5).  The
        update moved them r += dt v; each one present at the previous step (matched by id)
        is put back on the line through its previous position along n."""
        prev = self._prev_positions
        if prev is None:
            return
        pidp, ppos, pzone = prev
        idp = sim.p.idp[:n].numpy()
        buf = np.nonzero(host["type"] == TYPE_BUFFER)[0]
        if buf.size == 0 or pidp.size == 0:
            return
        k = np.searchsorted(pidp, idp[buf])
        k = np.minimum(k, pidp.size - 1)
        found = pidp[k] == idp[buf]
        sel, k = buf[found], k[found]
        if sel.size == 0:
            return
        pos = host["pos"].copy()
        dirs = np.array([z.direction for z in self.io.zones])[pzone[k]]
        disp = pos[sel] - ppos[k]
        pos[sel] = ppos[k] + dirs * np.sum(disp * dirs, axis=1)[:, None]
        host["pos"] = pos
        sim.p.pos[:n].assign(pos)

    def _remember_positions(self, sim, n):
        """Positions of the buffer particles of interpolated-velocity zones (by id)."""
        zone = self.io._zone_buf[:n].numpy()
        normal_only = np.array([z.velocity.mode == VEL_INTERPOLATED for z in self.io.zones])
        sel = np.nonzero((zone >= 0) & normal_only[np.maximum(zone, 0)])[0]
        idp = sim.p.idp[:n].numpy()[sel]
        order = np.argsort(idp)
        self._prev_positions = (idp[order], sim.p.pos[:n].numpy()[sel][order],
                                zone[sel][order])

    def initial_values(self, sim, grid):
        """After the first division: the buffers' velocity and density at the start time
        (analytic and extrapolated values), as DualSPHysics sets them before its first
        step (``InOutInit``); a restart keeps the part's values.  A calculated zsurf is 0
        there: DualSPHysics v5.4 reads its mesh gauge before the gauge's first
        measurement (its Run.out shows "Z-Surface value (initial): 0"); the first step
        measures it."""
        if self._restarted:
            return
        from ..state import T_T
        self.io.zsurf_unmeasured()
        self.update_buffer(sim, grid, float(sim.tctl.numpy()[T_T]))

    def update_buffer(self, sim, grid, t_next):
        """After the division: buffer velocity/density (analytic, extrapolated), over the
        capacity with the count read on the device (``sim.ictl[I_NP]``)."""
        also = [(sim.integ.vel_m1, sim.integ.rho_m1)] if self.verlet else []
        count = sim.ictl[self._I_NP:self._I_NP + 1]
        self.io.update_buffer(t_next, sim.p.pos, sim.p.vel, sim.p.rho, sim.p.type, grid=grid,
                              sorted_index=False, also=also, count=count)
        if sim.p.zone is not None:
            wp.copy(sim.p.zone, self.io._zone_buf, count=sim.p.zone.shape[0])
        if self.io.needs_motion_constraint:
            self._remember_positions(sim, sim.n())

    def summary(self) -> dict:
        """Counters per zone (lists: one entry per zone) and the zone state; the counters
        "*_interval" cover the time since the previous call (one call per part).  Reads the
        device counters, the count and the calculated zsurf (output times only)."""
        self.io.sync_counters()
        self.io.pull_zsurf()
        self.io.next_idp = int(self.sim.ictl.numpy()[self._I_NEXT_IDP])
        self._n_bound = self.sim.n()
        a = self.io.part_attrs()
        out = {}
        for k, v in a.items():
            key = k[len(STATE_PREFIX):]
            out[key] = v.tolist() if isinstance(v, np.ndarray) else v
        c, tot = self.io.counters.interval, self.io.counters.total
        self.sim.log("  InOut " + "; ".join(
            f"zone {z.index}: new {int(c['created'][z.index])} out "
            f"{int(c['removed'][z.index])} (total {int(tot['created'][z.index])}/"
            f"{int(tot['removed'][z.index])})" for z in self.io.zones))
        self.io.end_interval()
        return out
