"""Measured motions and forcings against DualSPHysics 5.4 on the same XML (cases and numbers in
tests/data/dualsphysics/<case>/, SOURCE.md there): gencase builds each case from the XML
(copying its data file next to the case), sphsolver runs it, and

- a tank rolled by a measured angle (<mvrotfile>) and one shaken by a measured frame
  acceleration (<accinputs>): the free-surface elevation at two wall gauges is within 3 % of
  DualSPHysics's at every part (and the surface does move: a still tank fails);
- a floating box moved by <linearvel> in a periodic channel: its centre follows the imposed
  path exactly across the periodic limit, and the fluid force on it, averaged after the start
  (t > 0.1 s), is within 5 % of DualSPHysics's in x (drag) and z.
"""

import os

import numpy as np
import pytest

from dsph_compare import surface_elevation
from sphsolver.io import list_parts, read_part

pytestmark = pytest.mark.validation

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "dualsphysics")
GAUGES = (0.04, 0.36)


def build_and_run(tmp_path, case, xml, *args):
    from gencase.cli import main as gencase_main
    from sphsolver.cli import main as sphsolver_main
    out = tmp_path / "out"
    assert gencase_main([os.path.join(DATA, case, xml), str(out), "--quiet"]) == 0
    assert sphsolver_main([str(out), "--device", "cpu", "--quiet", *args]) == 0
    return out


def elevations(out):
    rows = []
    for path in list_parts(out):
        a, at = read_part(path)
        fl = a["pos"][a["type"] == 3]
        rows.append([at["time"]] + [surface_elevation(fl, at["mass_fluid"], at["rho0"], at["h"],
                                                      at["dp"], x) for x in GAUGES])
    return np.array(rows)


def compare_elevation(out, case):
    ref = np.genfromtxt(os.path.join(DATA, case, "dualsphysics_elevation.csv"), delimiter=",",
                        skip_header=1)
    mine = elevations(out)
    assert mine.shape == ref.shape
    np.testing.assert_allclose(mine[:, 0], ref[:, 0], atol=3e-4)      # parts within a step
    err = np.abs(mine[:, 1:] - ref[:, 1:]) / ref[:, 1:]
    swing = (ref[:, 1:].max(axis=0) - ref[:, 1:].min(axis=0)) / ref[:, 1:].mean(axis=0)
    print(f"{case}: max |elevation error| {100 * err.max():.3f} % (mean {100 * err.mean():.4f} %),"
          f" the surface swings {np.round(100 * swing, 1)} % of its depth")
    assert err.max() < 0.03
    assert swing.min() > 0.15


def test_sloshing_mvrotfile_matches_dualsphysics(tmp_path):
    out = build_and_run(tmp_path, "sloshing_mvrotfile", "SloshRot_Def.xml")
    assert os.path.exists(out / "tank_angle.dat")
    compare_elevation(out, "sloshing_mvrotfile")


def test_sloshing_accinputs_matches_dualsphysics(tmp_path):
    out = build_and_run(tmp_path, "sloshing_accinputs", "SloshAcc_Def.xml")
    compare_elevation(out, "sloshing_accinputs")


def test_floating_linearvel_periodic_matches_dualsphysics(tmp_path):
    tmax, U, period, xlo = 0.9, 0.2, 0.56, -0.01
    out = build_and_run(tmp_path, "floating_periodic_linearvel", "FloatPeriodic_Def.xml",
                        "--tmax", str(tmax))
    ref = np.genfromtxt(os.path.join(DATA, "floating_periodic_linearvel",
                                     "dualsphysics_floating.csv"), delimiter=",", skip_header=1)
    rows = []
    for path in list_parts(out):
        a, at = read_part(path)
        c = at["floating_center"][0]
        face = np.asarray(at["floating_face"][0], np.float64)
        force = at["floating_mass"][0] * (face - np.array([0.0, 0.0, -9.81]))
        rows.append((at["time"], c[0], c[2], force[0], force[2]))
    mine = np.array(rows)
    n = len(mine)
    assert n >= 45 and np.allclose(mine[:, 0], ref[:n, 0], atol=3e-4)   # within a step
    c0 = mine[0, 1]
    want = c0 + float(np.float32(U)) * mine[:, 0]      # the body's velocity is float32
    want -= period * np.floor((want - xlo) / period)
    np.testing.assert_allclose(mine[:, 1], want, rtol=0, atol=1e-9)     # the imposed path
    np.testing.assert_allclose(mine[:, 2], mine[0, 2], rtol=0, atol=1e-12)
    assert mine[-1, 1] < c0                                              # crossed the limit
    sel = mine[:, 0] > 0.1
    fm, fr = mine[sel, 3:].mean(axis=0), ref[:n][sel, 3:].mean(axis=0)
    print(f"fluid force on the body, mean over 0.1..{tmax} s: FlumeSPH {np.round(fm, 3)} N, "
          f"DualSPHysics {np.round(fr, 3)} N ({np.round(100 * (fm / fr - 1), 2)} %)")
    np.testing.assert_allclose(fm, fr, rtol=0.05)
    assert abs(fr[0]) > 3.0        # a real drag: a body left at rest feels none
