"""The parts of a run and restarts from them.

A part (``OUTDIR/data/Part_NNNN.h5``, :mod:`sphsolver.io.part`) holds the particles sorted by
idp, pressure from the equation of state p = B ((rho/rho0)^gamma - 1) [Pa], the particles
excluded since the previous part, the run's attributes (time [s], step, dt [s], constants,
exclusion counters, inout and floating-body counters) and a /restart group: the arrays and
control words from which a run continues bitwise (``--restart``).  Parts are written by a
background thread; ``parts.xdmf`` lists the series after each one.
"""

from __future__ import annotations

import concurrent.futures
import glob
import os
import time

import numpy as np

from .errors import InputError, RunFailure
from .io import empty_excluded, part_index, part_name, read_part, write_part, write_xdmf
from .io.case import open_checked
from .io.part import PART_FORMAT
from .simulation import RESTART_ARRAYS
from .state import (I_DTMIN_ADJ, I_EXCL_MOV, I_EXCL_OUT, I_EXCL_POS, I_EXCL_RHO, I_HALT,
                    I_HALT_REASON, I_NLOG, I_NP, I_STEP, T_DT, T_T, T_TMAX)


def fastest_particle_line(snap: dict) -> str:
    """Where the largest speed is: it sets the time step through max(c0, 10 max|v|), so a
    falling dt is traced to a particle (id, type, position) in Run.out."""
    speed = np.linalg.norm(snap["vel"].astype(np.float64), axis=1)
    if speed.size == 0:
        return "  fastest particle: none"
    i = int(np.argmax(speed))
    x, y, z = (float(v) for v in snap["pos"][i])
    return (f"  fastest particle: |v|={speed[i]:.4g} m/s idp={int(snap['idp'][i])} "
            f"type={int(snap['type'][i])} mk={int(snap['mk'][i])} at ({x:.4f}, {y:.4f}, {z:.4f}) m")


def write_part_file(path, snap: dict, attrs: dict, excluded: dict, restart_ctl: dict):
    """A part (sphsolver.io.write_part) with its /restart group (exact-restart state)."""
    particles = {k: snap[k] for k in ("pos", "vel", "rho", "press", "idp", "mk", "type")}
    restart_arrays = {k: snap[k] for k in RESTART_ARRAYS if k in snap}
    write_part(path, particles, attrs, excluded,
               extra_groups={"restart": (restart_arrays, restart_ctl)})


def read_restart(path):
    """(arrays incl. restart arrays sorted by idp, attrs, restart attrs) of a part."""
    arrays, attrs = read_part(path)
    with open_checked(path, PART_FORMAT, "part file") as f:
        if "restart" not in f:
            raise InputError("part has no /restart state", file=os.fspath(path),
                             valid="a part written by this sphsolver version")
        g = f["restart"]
        for k in g:
            arrays[k] = g[k][()]
        ratt = {k: g.attrs[k] for k in g.attrs}
    return arrays, attrs, ratt


def restore_from_part(sim, path, case_name: str):
    """Put the state of the part ``path`` (particles, restart arrays, control words, floating
    bodies) into ``sim`` (Simulation, before ``initialise``); returns its (ictl, tctl)."""
    arrays, attrs, ratt = read_restart(path)
    if attrs.get("case_name") not in (None, case_name):
        raise InputError(f"part belongs to case {attrs.get('case_name')!r}, not {case_name!r}",
                         file=os.fspath(path), valid="a part of this case")
    arrays["press"] = None
    if arrays["pos"].shape[0] > sim.capacity:      # inlets created particles
        sim._allocate(int(arrays["pos"].shape[0]))
    sim._upload({k: arrays[k] for k in ("pos", "vel", "rho", "idp", "mk", "type")},
                {k: arrays[k] for k in RESTART_ARRAYS if k in arrays})
    ictl = np.asarray(ratt["ictl"], np.int32)
    tctl = np.asarray(ratt["tctl"], np.float64)
    ictl[I_NP] = arrays["pos"].shape[0]
    tctl[T_TMAX] = sim.tmax
    ictl[I_HALT] = 0
    sim.set_control(ictl, tctl)
    if sim.floating is not None:
        if "floating_center" not in ratt:
            raise InputError("part has no floating-body state", file=os.fspath(path),
                             valid="a part written by this sphsolver version")
        sim.floating.restore({k[len("floating_"):]: v for k, v in ratt.items()
                              if k.startswith("floating_")})
    if sim.motion is not None:
        if "motion_world" not in ratt:
            raise InputError("part has no motion state", file=os.fspath(path),
                             valid="a part written by this sphsolver version")
        sim.motion.restore({k[len("motion_"):]: v for k, v in ratt.items()
                            if k.startswith("motion_")})
    # for the inout hook: it restores its zone state from the part's attributes
    sim.restart_attrs = attrs
    sim.restart_path = os.fspath(path)
    return ictl, tctl


def parts_before(folder, index: int) -> list:
    """The parts in ``folder`` numbered below ``index``, in order: a restart keeps them in the
    series (parts.xdmf)."""
    found = []
    for p in glob.glob(os.path.join(folder, "Part_*.h5")):
        try:
            if part_index(p) < index:
                found.append(p)
        except InputError:
            pass
    found.sort(key=part_index)
    return found


# parts submitted and not yet written at most: a run whose parts come faster than the disk
# takes them waits for the writer, instead of holding every snapshot in memory (and, at a
# signal, writing the whole backlog before it stops)
MAX_PENDING_PARTS = 2


class PartWriter:
    """The parts of one run, numbered from ``index``, written in ``folder`` by a background
    thread (at most ``MAX_PENDING_PARTS`` waiting), with a line per part in Run.out.

    ``sim``: the Simulation; ``ctl``: the run loop's view of it (``sim`` or its MPI
    decomposition: control words, snapshot and exclusion log over all ranks); ``written``: the
    parts already in the series; ``wall0``: the run's start (time.perf_counter) for the log."""

    def __init__(self, sim, ctl, case_name, folder, log, wall0, index: int, written: list):
        self.sim, self.ctl = sim, ctl
        self.case_name, self.folder, self.log, self.wall0 = case_name, folder, log, wall0
        self.index = index
        self.written = written
        self.excluded = []      # exclusion-log drains since the previous part
        self._writer = concurrent.futures.ThreadPoolExecutor(max_workers=1)
        self._futures = []

    def submit(self, reason: str = ""):
        """A part of the current state (``reason``: appended to its Run.out line)."""
        ictl, tctl = self.ctl.control()
        snap = self.ctl.snapshot()
        if snap is None:        # an MPI rank other than 0: rank 0 writes the part
            self.excluded.clear()
            self.index += 1
            return
        sim = self.sim
        snap["press"] = (sim.B * ((snap["rho"].astype(np.float32) / np.float32(sim.rho0)) **
                                  np.float32(sim.gamma) - 1.0)).astype(np.float32)
        ex = self._take_excluded()
        attrs = self._attributes(ictl, tctl)
        ft_attrs = sim.floating.part_attrs() if sim.floating is not None else {}
        attrs.update(ft_attrs)
        wave_attrs = sim.waves.part_attrs() if sim.waves is not None else {}
        attrs.update(wave_attrs)
        if sim.waves is not None and self.index > 0:
            sim.waves.at_part()
        c2 = ictl.copy()
        c2[I_HALT] = 0
        c2[I_HALT_REASON] = 0
        c2[I_NLOG] = 0
        rctl = {"ictl": c2, "tctl": tctl.copy(), **ft_attrs, **wave_attrs}
        if sim.motion is not None:
            rctl.update({f"motion_{k}": v for k, v in sim.motion.state().items()})
        path = os.path.join(self.folder, part_name(self.index))
        self.written.append(path)
        snapshot_paths = list(self.written)
        folder = self.folder

        def job():
            write_part_file(path, snap, attrs, ex, rctl)
            write_xdmf(folder, [p for p in snapshot_paths if os.path.exists(p)])
        if len(self._futures) >= MAX_PENDING_PARTS:
            # one writer thread, first in first out: the earlier parts are written too
            concurrent.futures.wait([self._futures[-MAX_PENDING_PARTS]])
        self._futures.append(self._writer.submit(job))
        self._log_part(ictl, tctl, snap, ft_attrs, reason)
        self.index += 1

    def _take_excluded(self) -> dict:
        """The particles excluded since the previous part, sorted by (time, idp)."""
        pending = self.excluded
        if pending:
            ex = {k: np.concatenate([e[k] for e in pending]) for k in pending[0]}
            order = np.lexsort((ex["idp"], ex["time"]))
            ex = {k: v[order] for k, v in ex.items()}
        else:
            ex = empty_excluded()
        pending.clear()
        return ex

    def _attributes(self, ictl, tctl) -> dict:
        sim = self.sim
        attrs = {"time": float(tctl[T_T]), "step": int(ictl[I_STEP]), "dt": float(tctl[T_DT]),
                 "part": self.index, "dp": sim.dp, "h": sim.h, "dim": sim.dim, "rho0": sim.rho0,
                 "cs0": sim.cs0, "B": sim.B, "gamma": sim.gamma, "mass_fluid": sim.mass_fluid,
                 "mass_bound": sim.mass_bound, "case_name": self.case_name,
                 "excluded_position": int(ictl[I_EXCL_POS]), "excluded_density": int(ictl[I_EXCL_RHO]),
                 "excluded_movement": int(ictl[I_EXCL_MOV]), "excluded_outlet": int(ictl[I_EXCL_OUT])}
        if sim.inout is not None and hasattr(sim.inout, "summary"):
            for k, v in (sim.inout.summary() or {}).items():
                attrs[f"inout_{k}"] = v
        return attrs

    def _log_part(self, ictl, tctl, snap, ft_attrs, reason):
        log = self.log
        elapsed = time.perf_counter() - self.wall0
        log(f"Part_{self.index:04d}  t={tctl[T_T]:12.6f} s  steps={int(ictl[I_STEP]):9d}  "
            f"particles={int(ictl[I_NP]):9d}  dt={tctl[T_DT]:.4e}  wall={elapsed:9.2f} s{reason}")
        if self.sim.floating is not None:
            for line in self.sim.floating.status_lines({k[len("floating_"):]: v
                                                        for k, v in ft_attrs.items()}):
                log(line)
        log(fastest_particle_line(snap) + f"; steps at DtMin so far: {int(ictl[I_DTMIN_ADJ])}")

    def close(self, failure):
        """Wait for the writes and stop the thread; returns ``failure`` or, when there was
        none and a write failed, that failure (a failed write is a run failure)."""
        for f in self._futures:
            try:
                f.result()
            except Exception as exc:
                failure = failure or RunFailure(f"writing a part failed: {exc}")
        self._writer.shutdown(wait=True)
        return failure
