"""Free-surface elevation at a vertical gauge line, the same measure for FlumeSPH's parts and
DualSPHysics's (tests/data/dualsphysics/*/: the DualSPHysics series were made with it)."""

import numpy as np

from sphsolver.kernels import kernel_w_np


def surface_elevation(pos, mass, rho0, h, dp, xg, zlo=-0.02, zhi=0.3):
    """Highest z on the line x = xg (2-D) where the kernel fluid fraction
    sum_b m_b W(r_ab) / (rho0 dp^2) falls through 0.5, linear between points dp/4 apart [m]."""
    p = np.asarray(pos, np.float64)[:, [0, 2]]
    q = p[np.abs(p[:, 0] - xg) < 2 * h]
    gz = np.arange(zlo, zhi, dp / 4)
    r = np.sqrt((xg - q[None, :, 0]) ** 2 + (gz[:, None] - q[None, :, 1]) ** 2)
    frac = (mass * kernel_w_np(r, h, 2, 2)).sum(axis=1) / (rho0 * dp * dp)
    k = np.flatnonzero(frac >= 0.5).max()
    return gz[k] + (frac[k] - 0.5) / (frac[k] - frac[k + 1]) * (gz[k + 1] - gz[k])
