"""The idp order GenCase gives the particles drawn off the lattice (free draw mode).

GenCase v5.0.229 numbers the free particles of one mk code (every shape drawn with that mk
in ``<setfrdrawmode auto="true">``, together) by a bucket key, not by their exact
positions: the bounding box [lo, hi] of those particles is cut into 1024 equal slices
along each axis, and a particle at p falls in slice

    k_a = min( floor( f32(p_a - lo_a) * f32(1024 / f32(hi_a - lo_a)) ), 1023 )    a = x, y, z

(offset, scale and product in single precision; the particle at hi_a goes into the last
slice).  Particles are numbered by (k_x, k_y, k_z), x slowest, so particles whose x differ
by less than a slice are ordered by y, not by x: two spheres of radius 1 dp drawn with the
same mk, the second 0.1 m lower in y, are interleaved by y up to a gap along x of
(extent_x + gap)/1024 = 0.001858 dp and ordered by x beyond it (a bisection on the gap
with GenCase).  An axis on which all the particles lie in one plane has one slice.
Particles in one bucket keep their drawing order (the probes have none: a bucket holds two
particles only where the extent passes 768 dp along every axis that is not flat).
Conformance probes 45_freedrawmode, 67_freedraw_over_fluid, 88_free_order_spheres and
89_free_order_shapes show the rule.
"""

from __future__ import annotations

import numpy as np

SLICES = 1024


def free_order(points: np.ndarray) -> np.ndarray:
    """Permutation putting the free particles ``points`` (N,3) [m] of one mk code, in
    drawing order, in GenCase's idp order (see the module docstring)."""
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    lo = points.min(0)
    extent = points.max(0) - lo
    flat = extent <= 0
    scale = np.float32(SLICES) / np.where(flat, 1.0, extent).astype(np.float32)
    key = np.floor((points - lo).astype(np.float32) * np.where(flat, np.float32(0), scale))
    key = np.minimum(key.astype(np.int64), SLICES - 1)
    return np.lexsort((key[:, 2], key[:, 1], key[:, 0]))
