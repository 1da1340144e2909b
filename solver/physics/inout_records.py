"""Inlet/outlet bookkeeping: the counters of created, removed and converted particles per
zone (in total and per output interval) and the zone state a run continues from (PHYSICS.md
§8.4; part attributes ``inout_*``).

:class:`Counters` holds the per-zone counts; :class:`InOutRecords` is the part of
:class:`sphsolver.physics.inout.InOut` that writes them to parts and Run.json and restores
them on a restart.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError

STATE_PREFIX = "inout_"
COUNTER_NAMES = ("created", "removed", "removed_outflow", "removed_input", "removed_zsurf",
                 "to_buffer", "to_fluid")


@dataclass
class Counters:
    """Counts per zone ((nzones,) int64 arrays by name): since the start and in the output
    interval."""

    nzones: int
    total: dict = field(default_factory=dict)
    interval: dict = field(default_factory=dict)

    def __post_init__(self):
        for name in COUNTER_NAMES:
            self.total[name] = np.zeros(self.nzones, dtype=np.int64)
            self.interval[name] = np.zeros(self.nzones, dtype=np.int64)

    def add(self, counts: dict):
        for name, v in counts.items():
            self.total[name] += v
            self.interval[name] += v

    def reset_interval(self):
        for name in COUNTER_NAMES:
            self.interval[name][:] = 0


class InOutRecords:
    """Counters and zone state of :class:`sphsolver.physics.inout.InOut` (its attributes
    ``counters``, ``zones``, ``nz``, ``next_idp``, ``nstep``, ``start_count``,
    ``zsurf_current``, ``init_info``)."""

    def end_interval(self):
        """Start a new output interval (call after writing a part)."""
        self.counters.reset_interval()

    def part_attrs(self) -> dict:
        """Counters and zone state as part attributes (arrays have one entry per zone)."""
        a = {}
        for name in COUNTER_NAMES:
            a[f"{STATE_PREFIX}{name}_total"] = self.counters.total[name].copy()
            a[f"{STATE_PREFIX}{name}_interval"] = self.counters.interval[name].copy()
        a[f"{STATE_PREFIX}nzones"] = self.nz
        a[f"{STATE_PREFIX}next_idp"] = int(self.next_idp)
        a[f"{STATE_PREFIX}nstep"] = int(self.nstep)
        a[f"{STATE_PREFIX}start_count"] = int(self.start_count)
        a[f"{STATE_PREFIX}zsurf_current"] = np.asarray(self.zsurf_current, dtype=np.float64)
        a[f"{STATE_PREFIX}flow_to_vel"] = np.array([z.velocity.flow_to_vel for z in self.zones])
        return a

    def restore(self, attrs: dict, source: str = ""):
        """Continue from a part written with :meth:`part_attrs` (restart)."""
        key = f"{STATE_PREFIX}nzones"
        if key not in attrs:
            raise InputError("the part holds no inlet/outlet state", file=source,
                             valid="restart from a part written by a run with these zones")
        if int(attrs[key]) != self.nz:
            raise InputError(f"the part has {int(attrs[key])} inout zones, the case "
                             f"{self.nz}", file=source, valid="the same case as the run")
        for name in COUNTER_NAMES:
            self.counters.total[name] = np.asarray(
                attrs[f"{STATE_PREFIX}{name}_total"], dtype=np.int64).reshape(self.nz).copy()
            self.counters.interval[name] = np.zeros(self.nz, dtype=np.int64)
        self.next_idp = int(attrs[f"{STATE_PREFIX}next_idp"])
        self.nstep = int(attrs[f"{STATE_PREFIX}nstep"])
        self.start_count = int(attrs[f"{STATE_PREFIX}start_count"])
        self.zsurf_current = np.asarray(attrs[f"{STATE_PREFIX}zsurf_current"],
                                        dtype=np.float64).reshape(self.nz).copy()
        ftv = np.asarray(attrs[f"{STATE_PREFIX}flow_to_vel"], dtype=np.float64).reshape(self.nz)
        for z, f in zip(self.zones, ftv):
            z.velocity.flow_to_vel = float(f)

    def summary(self) -> dict:
        """Counters for Run.json."""
        return {"zones": [{"index": z.index, "line": z.line, "shape": z.shape,
                           "behaviour": ["inlet", "outlet", "reverse", "unknown"][z.behaviour],
                           **{name: int(self.counters.total[name][z.index])
                              for name in COUNTER_NAMES}} for z in self.zones],
                "created": int(self.counters.total["created"].sum()),
                "removed": int(self.counters.total["removed"].sum()),
                "start_count": int(self.start_count), "initial": dict(self.init_info)}
