"""Poiseuille flow between plates, started from rest (Morris, Fox & Zhu 1997, JCP 136:214):
2D, periodic in x, laminar viscosity (ViscoTreatment 3), DBC plates; the velocity profile at
steady state against the series solution ``poiseuille_startup_morris1997.csv``."""

import os

import numpy as np
import pytest

import casebuild as cb
from sphsolver.io import XmlNode, list_parts, read_part

pytestmark = pytest.mark.validation

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "validation", "analytic")
L, NU, F = 1.0e-3, 1.0e-6, 2.0e-4


def poiseuille_case(nz=20, nx=8, layers=3, coefh=1.0, kernel=2):
    """As DualSPHysics's main/15_Poiseuille (GenCase box faces top|bottom): the first
    boundary layer lies on the plates z = 0 and z = L, fluid nodes in between."""
    dp = L / nz
    xs = (np.arange(nx) + 0.5) * dp
    zf = np.arange(1, nz) * dp
    zb = np.concatenate([-np.arange(layers) * dp, L + np.arange(layers) * dp])
    fluid = np.array([[x, 0.0, z] for z in zf for x in xs])
    bound = np.array([[x, 0.0, z] for z in zb for x in xs])
    ctes = cb.constants(2, dp, hswl=L, coefh=coefh, gravity=(F, 0.0, 0.0), speedsound=0.05)
    prm = {"StepAlgorithm": 2, "Kernel": kernel, "ViscoTreatment": 3, "Visco": NU,
           "ViscoBoundFactor": 1.0, "DensityDT": 1, "DensityDTvalue": 0.1}
    case = cb.make_case("Poiseuille", ctes, bound, fluid, prm, hydrostatic=False,
                        blocks={"periodic": XmlNode(tag="periodic", attrib={"x": "true"})},
                        )
    return case


def lattice_viscosity_factor(coefh=1.0, kernel=2):
    """Effective/nominal viscosity of DualSPHysics's laminar term on a full square 2D
    lattice: -sum V F x^2 r^2/(r^2 + eta^2) (= 1 for the exact Laplacian).  Wendland at coefh
    1: 0.980 (the lattice sum is 0.992 and eta^2 = 0.01 h^2 takes 1.2 % more), a 2 % faster
    steady flow at any resolution; the cubic spline: 1.005 (its lattice sum, 1.016, makes up
    for eta^2)."""
    from sphsolver.kernels import kernel_fac_np
    h = coefh * np.sqrt(2.0)
    k = np.arange(-6, 7, dtype=float)
    x, z = [a.ravel() for a in np.meshgrid(k, k)]
    r2 = x * x + z * z
    m = r2 > 0
    f = kernel_fac_np(np.sqrt(r2[m]), h, kernel, 2)
    return float(-(f * x[m] ** 2 * r2[m] / (r2[m] + 0.01 * h * h)).sum())


# kernel: (lattice factor range, bound on the raw error, measured at nz 40 / 80).  Cubic:
# 0.92 % / 0.46 %.  Wendland: 2.69 % / 2.34 %, converging to the 2.0 % of its lattice factor
# (0.75 % against the series solution for nu_eff at nz 40), so 2 % of the raw profile is out
# of reach of the Wendland kernel with DualSPHysics's laminar term.
KERNEL_CASES = {1: ((1.000, 1.010), 0.02), 2: ((0.975, 0.985), 0.03)}


@pytest.mark.parametrize("kernel", sorted(KERNEL_CASES), ids=["cubic", "wendland"])
def test_poiseuille_steady_profile(tmp_path, kernel):
    nz = 40
    case = poiseuille_case(nz=nz, kernel=kernel)
    rc = cb.run_cli(case, tmp_path, "--tmax", "0.8", "--tout", "0.4")
    assert rc == 0
    ref = np.genfromtxt(os.path.join(DATA, "poiseuille_startup_morris1997.csv"), delimiter=",",
                        names=True)
    a, at = read_part(list_parts(tmp_path)[-1])
    fl = a["type"] == 3
    assert fl.sum() == 8 * (nz - 1)          # nothing left the channel
    z = a["pos"][fl, 2]
    u = a["vel"][fl, 0].astype(float)
    k = np.round(z / (L / nz)).astype(int)
    umax = ref["u_steady_m_s"].max()
    cfac = lattice_viscosity_factor(kernel=kernel)
    errs, errs_eff = [], []
    for j in np.unique(k):
        zm, um = z[k == j].mean(), u[k == j].mean()
        errs.append((um - np.interp(zm, ref["y_m"], ref["u_steady_m_s"])) / umax)
        errs_eff.append((um - np.interp(zm, ref["y_m"], ref["u_steady_m_s"]) / cfac) / umax)
    errs, errs_eff = np.abs(errs), np.abs(errs_eff)
    print(f"Poiseuille kernel {kernel} t={at['time']:.3f}: max error {100 * errs.max():.2f} % "
          f"of u_max; against nu_eff = {cfac:.4f} nu: {100 * errs_eff.max():.2f} %")
    (flo, fhi), raw_bound = KERNEL_CASES[kernel]
    assert flo < cfac < fhi
    assert errs.max() < raw_bound
    # against the series solution for the lattice's effective viscosity: within 2 %
    assert errs_eff.max() < 0.02
    # the profile is parabolic, not plug-like: centre/quarter-point ratio ~ 4/3
    uc = u[k == nz // 2].mean()
    uq = u[k == nz // 4].mean()
    assert uc / uq == pytest.approx(4.0 / 3.0, rel=0.03)
