"""How a run ends before TimeMax, and what it leaves.

- Bad input found while setting up: "*** Stop: ..." in Run.out, InputError (exit 2).
- SIGINT/SIGTERM: recorded, not raised, so the loop writes a final part (unless the step that
  stopped already wrote one) and returns exit code 130/143 (128 + the signal's number).
- A failure during the run (a particle's state, MinFluidStop, a failed part write):
  RunFailure (exit 1) after the summary; the parts written so far are kept.
"""

from __future__ import annotations

import contextlib
import signal

from .errors import InputError, RunFailure

EXIT_SIGNALS = {signal.SIGINT: 130, signal.SIGTERM: 143}


@contextlib.contextmanager
def stop_logged(log):
    """An InputError inside the block is logged as "*** Stop" and closes ``log``."""
    try:
        yield
    except InputError as exc:
        log(f"*** Stop: {exc.message()}")
        log.close()
        raise


class StopSignals:
    """SIGINT and SIGTERM recorded in ``sig`` from construction until ``restore()`` (which
    puts the previous handlers back); outside the main thread nothing is installed."""

    def __init__(self):
        self.sig = None
        self._previous = {}
        for s in EXIT_SIGNALS:
            try:
                self._previous[s] = signal.signal(s, self._record)
            except ValueError:      # not the main thread
                pass

    def _record(self, signum, frame):
        self.sig = signum

    def exit_code(self) -> int:
        return EXIT_SIGNALS[self.sig]

    def restore(self):
        for s, handler in self._previous.items():
            signal.signal(s, handler)


def check_min_fluid(prm: dict, n_particles: int, nbound: int, nfluid0: int, t_now: float):
    """RunFailure when the fluid particles fell below MinFluidStop (a fraction of the
    initial ``nfluid0``)."""
    nfl = n_particles - nbound
    mfs = float(prm.get("MinFluidStop", 0.0))
    if mfs > 0 and nfl < mfs * nfluid0:
        raise RunFailure(f"t={t_now:.9g} s: fluid particles {nfl} fell below "
                         f"MinFluidStop = {mfs} of the initial {nfluid0}")
