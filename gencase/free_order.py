"""The idp order GenCase gives the particles drawn off the lattice (free draw mode).

GenCase v5.0.229 numbers the free particles of one mk code (every shape drawn with that mk
in ``<setfrdrawmode auto="true">``, together) by a bucket key, not by their exact
positions: the bounding box [lo, hi] of those particles is cut into 1024 equal slices
along each axis, and a particle at p falls in slice

    k_a = min( floor( f32(p_a - lo_a) / f32(hi_a - lo_a) * 1024 ), 1023 )    a = x, y, z

(single precision; the particle at hi_a goes into the last slice).  The particles are
numbered by (k_x, k_y, k_z), x slowest, with a stable sort (particles in one bucket keep
their drawing order).  Particles whose x differ by less than a slice are therefore
numbered by y, not by x: two spheres of radius 1 dp drawn with the same mk, the second
0.1 m lower in y, are interleaved by y up to a gap along x of (extent_x + gap)/1024 =
0.001858 dp and numbered by x beyond it (a bisection on the gap with GenCase).

An axis on which all the particles lie in one plane (every axis y of a 2-D case) has
size 0, and 0/0 gives GenCase a slice that depends on how the key was computed: GenCase
keys the particles on its OpenMP threads (one thread up to 1000 particles), each thread
a contiguous share of the drawing order, four at a time (that slice is then 1023) and the
last (share mod 4) of its share one by one (slice 0).  Those few particles come first
of their x slice.  GenCase takes as many threads as the machine has cores (its log's
"OmpThreads"); GENCASE_THREADS is the 2 of the machine the conformance data were made on.

Conformance probes 45_freedrawmode, 67_freedraw_over_fluid, 88_free_order_spheres,
89_free_order_shapes (3-D), 79_extrude_freedraw_2d, 90_free_order_2d and the
FlowFrCylinder examples (2-D) show the rule.
"""


from __future__ import annotations

import numpy as np

SLICES = 1024
GENCASE_THREADS = 2     # OpenMP threads of the GenCase runs the probes come from
VECTOR_WIDTH = 4        # particles GenCase keys at a time
SERIAL_MAX = 1000       # up to this many particles GenCase keys them on one thread


def free_order(points: np.ndarray) -> np.ndarray:
    """Permutation putting the free particles ``points`` (N,3) [m] of one mk code, in
    drawing order, in GenCase's idp order (see the module docstring)."""
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    lo = points.min(0)
    extent = points.max(0) - lo
    flat = extent <= 0
    size = np.where(flat, 1.0, extent).astype(np.float32)
    key = np.floor((points - lo).astype(np.float32) / size * np.float32(SLICES))
    key = np.minimum(key.astype(np.int64), SLICES - 1)
    key[:, flat] = SLICES - 1
    key[np.ix_(_scalar_tail(len(points)), np.flatnonzero(flat))] = 0
    return np.lexsort((key[:, 2], key[:, 1], key[:, 0]))


def _scalar_tail(n: int) -> np.ndarray:
    """Indices of the particles whose key GenCase computes one at a time: each of its
    threads takes a contiguous share of the n particles (the first n mod threads shares
    one more) and keys them VECTOR_WIDTH at a time, the last (share mod VECTOR_WIDTH) one
    by one."""
    threads = 1 if n <= SERIAL_MAX else GENCASE_THREADS
    q, r = divmod(n, threads)
    out = []
    start = 0
    for t in range(threads):
        share = q + (1 if t < r else 0)
        end = start + share
        out.extend(range(end - share % VECTOR_WIDTH, end))
        start = end
    return np.array(out, dtype=np.int64)
