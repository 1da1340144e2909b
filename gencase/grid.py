"""The lattice of a case and the canvas GenCase draws on.

The lattice is anchored at ``<definition><pointmin>``: nodes at ``pointmin + k*dp`` with
``k = 0 .. n-1`` and ``n = floor((pointmax - pointmin)/dp)`` per axis (one node in y for a
2-D case).  A :class:`Grid` is one cubic lattice (GenCase's lattice 2 is two of them,
shifted by -dp/4 and +dp/4); a :class:`Canvas` holds, for each node of each grid, the mk
drawn there (0: void).  Later drawings overwrite earlier ones; fill commands flood-fill
the void.  Everything is vectorised numpy: no Python loop per node.
"""

from __future__ import annotations

import numpy as np

SNAP_EPS = 1e-6      # in units of dp: bounds of index ranges robust to binary rounding
# the code of a node taken by a particle drawn off the lattice (free draw mode): no particle
# of its own, but not void (it ends a hydrostatic column as a lid, fills do not enter it)
FREE_COVERED = np.iinfo(np.uint16).max


class Grid:
    """One cubic lattice: origin (3,), dp, n (3,) nodes per axis."""

    def __init__(self, origin, dp, n):
        self.origin = np.asarray(origin, dtype=np.float64)
        self.dp = float(dp)
        self.n = np.asarray(n, dtype=np.int64)
        self.codes = np.zeros(tuple(int(v) for v in self.n), dtype=np.uint16)

    # index <-> position
    def snap(self, p):
        """The index of the nearest node, not clipped: floor((p - origin)/dp + 1/2) in double
        precision with no tolerance, as GenCase rounds, so a position half way between two
        nodes goes the way its binary rounding takes it (0.475 from -0.3 by 0.05 is
        15.4999...: down; 69_half_nodes)."""
        p = np.asarray(p, dtype=np.float64)
        return np.floor((p - self.origin) / self.dp + 0.5).astype(np.int64)

    def index_floor(self, p):
        return np.floor((np.asarray(p, dtype=np.float64) - self.origin) / self.dp
                        + SNAP_EPS).astype(np.int64)

    def index_ceil(self, p):
        return np.ceil((np.asarray(p, dtype=np.float64) - self.origin) / self.dp
                       - SNAP_EPS).astype(np.int64)

    def pos(self, k):
        return self.origin + np.asarray(k, dtype=np.float64) * self.dp

    def clip_range(self, lo, hi):
        """lo, hi (inclusive) clipped to the grid; None when empty."""
        lo = np.maximum(np.asarray(lo, dtype=np.int64), 0)
        hi = np.minimum(np.asarray(hi, dtype=np.int64), self.n - 1)
        if np.any(hi < lo):
            return None
        return lo, hi

    def axes(self, lo, hi):
        """Node coordinates of the sub-box lo..hi (inclusive) as three broadcastable arrays."""
        xs = [self.origin[a] + np.arange(lo[a], hi[a] + 1, dtype=np.float64) * self.dp
              for a in range(3)]
        return xs[0][:, None, None], xs[1][None, :, None], xs[2][None, None, :]

    def paint(self, lo, hi, mask, code):
        """Set the nodes of mask (over lo..hi inclusive) to code (0 erases)."""
        if mask is None:
            return 0
        view = self.codes[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1]
        if mask is True:
            view[...] = code
            return view.size
        view[mask] = code
        return int(np.count_nonzero(mask))


class Canvas:
    """The grids of a case: grid 'c' (cubic, lattice 1) and 'a'/'b' (lattice 2)."""

    def __init__(self, pmin, pmax, dp, dim):
        self.pmin = np.asarray(pmin, dtype=np.float64)
        self.pmax = np.asarray(pmax, dtype=np.float64)
        self.dp = float(dp)
        self.dim = dim
        ext = (self.pmax - self.pmin) / self.dp
        n = np.floor(ext).astype(np.int64)     # GenCase: no tolerance (0.35/0.025 -> 13)
        if dim == 2:
            n[1] = 1
        self.n = np.maximum(n, 0)
        self._grids = {}

    def grid(self, lattice: int):
        """The grid GenCase draws on (one for both lattices: with lattice 2 each node
        gives two particles, at -dp/4 and +dp/4 on every axis, when gathered)."""
        keys = ("c",)
        out = []
        for key in keys:
            if key not in self._grids:
                shift = {"c": 0.0, "a": -0.25, "b": 0.25}[key]
                off = np.full(3, shift * self.dp)
                if self.dim == 2:
                    off[1] = 0.0
                self._grids[key] = Grid(self.pmin + off, self.dp, self.n)
            out.append(self._grids[key])
        return out

    def all_grids(self):
        return [self._grids[k] for k in ("c", "a", "b") if k in self._grids]

    def release(self):
        """Frees the node arrays once the particles are gathered."""
        for g in self._grids.values():
            g.codes = np.zeros((0, 0, 0), dtype=np.uint16)

    def nodes_total(self):
        return int(np.prod(self.n))


# ---------------------------------------------------------------------- flood fill
def _propagate_axis(allowed, filled, axis):
    """Fill every run (along axis) of allowed nodes that holds a filled node."""
    a = np.moveaxis(allowed, axis, -1)
    f = np.moveaxis(filled, axis, -1)
    shape = a.shape
    a2 = a.reshape(-1, shape[-1])
    f2 = f.reshape(-1, shape[-1])
    start = a2.copy()
    start[:, 1:] &= ~a2[:, :-1]
    run = np.cumsum(start.ravel()).reshape(a2.shape)
    nruns = int(run[-1, -1]) if run.size else 0
    hit = np.zeros(nruns + 1, dtype=bool)
    hit[run[f2 & a2]] = True
    hit[0] = False
    out = a2 & hit[run]
    return np.moveaxis(out.reshape(shape), -1, axis)


def flood(allowed: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """The nodes of ``allowed`` 6-connected to ``seeds`` (boolean arrays of one shape)."""
    filled = seeds & allowed
    if not filled.any():
        return filled
    count = int(filled.sum())
    while True:
        for axis in range(allowed.ndim):
            if allowed.shape[axis] > 1:
                filled = _propagate_axis(allowed, filled, axis)
        c = int(filled.sum())
        if c == count:
            return filled
        count = c
