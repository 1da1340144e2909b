"""A 2-D piston wave flume against DualSPHysics 5.4.355 on the same XML
(``tests/data/dualsphysics/piston_flume``, see SOURCE.md there): depth 0.3 m, regular
first-order waves H = 0.05 m, T = 1 s with a one-period ramp, a damping zone at the far end.

Checked over the first 1.2 s (the run is kept short for the CPU; the wave reaches the gauge at
0.5 m after about half a period): the paddle series ``WavePaddle_mkb0001.csv`` equal to 1e-6
m, the free-surface elevation at x = 0.5 m and 1.0 m within 5 % of H of DualSPHysics's at
every output time, the velocity gauge and the max-z gauge close to DualSPHysics's."""

import os

import numpy as np
import pytest

from gencase.cli import main as gencase_main
from sphsolver.io import read_case
from sphsolver.run import run_case

pytestmark = pytest.mark.validation

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "dualsphysics", "piston_flume")
TMAX = 1.2
H = 0.05


def _csv(path):
    return np.loadtxt(path, delimiter=";", skiprows=1, ndmin=2)


def _paddle(path):
    lines = open(path).read().splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith("Time [s]"))
    return np.array([[float(v) for v in line.split(";")] for line in lines[i + 1:] if line])


@pytest.fixture(scope="module")
def flume(tmp_path_factory):
    out = tmp_path_factory.mktemp("flume") / "run"
    assert gencase_main([os.path.join(DATA, "PistonFlume2D_Def.xml"), str(out), "--quiet"]) == 0
    case = read_case(out / "PistonFlume2D.h5")
    code, _ = run_case(out, case, "cpu", {}, quiet=True, tmax=TMAX)
    assert code == 0
    return out


def test_paddle_series_equal_dualsphysics(flume):
    ours = _paddle(flume / "WavePaddle_mkb0001.csv")
    ref = _paddle(os.path.join(DATA, "WavePaddle_mkb0001.csv"))
    assert ours.shape == ref.shape
    assert np.max(np.abs(ours[:, :2] - ref[:, :2])) <= 1.0000001e-6
    # the theoretical columns end at TimeMax (DualSPHysics ran to 2 s, this run to 1.2 s)
    early = ref[:, 0] <= TMAX
    assert np.max(np.abs(ours[early] - ref[early])) <= 1.0000001e-6


@pytest.mark.parametrize("name", ["Swl_x05", "Swl_x10"])
def test_surface_elevation_within_5_percent_of_dualsphysics(flume, name):
    ours = _csv(flume / f"GaugesSWL_{name}.csv")
    ref = _csv(os.path.join(DATA, f"GaugesSWL_{name}.csv"))
    ref = ref[ref[:, 0] <= ours[-1, 0] + 1e-9]
    assert abs(ours[0, 3] - ref[0, 3]) < 1e-6      # the same still-water level
    eta_ref = np.interp(ours[:, 0], ref[:, 0], ref[:, 3]) - ref[0, 3]
    eta = ours[:, 3] - ours[0, 3]
    assert np.ptp(eta_ref) > 0.1 * H                # the wave is there
    assert np.max(np.abs(eta - eta_ref)) <= 0.05 * H


def test_velocity_and_maxz_gauges_close_to_dualsphysics(flume):
    ours = _csv(flume / "GaugesVel_Vel_x10.csv")
    ref = _csv(os.path.join(DATA, "GaugesVel_Vel_x10.csv"))
    u_ref = np.interp(ours[:, 0], ref[:, 0], ref[:, 1])
    scale = np.max(np.abs(u_ref))
    assert scale > 0.01
    assert np.max(np.abs(ours[:, 1] - u_ref)) <= 0.1 * scale
    ours = _csv(flume / "GaugesMaxZ_MaxZ_x10.csv")
    ref = _csv(os.path.join(DATA, "GaugesMaxZ_MaxZ_x10.csv"))
    z_ref = np.interp(ours[:, 0], ref[:, 0], ref[:, 1])
    assert np.max(np.abs(ours[:, 1] - z_ref)) <= 0.05 * H + 0.02   # one particle layer
