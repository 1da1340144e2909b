"""Spectrum paddles against DualSPHysics 5.4: the ``random`` discretisation and the phases
of a seed, both from MT19937 (physics/mersenne_twister.py), and the frequency range at the
ends of the peak periods.

tests/data/dualsphysics/wave_spectrum_random/ and wave_spectrum_range/ (SOURCE.md there) say
how the files were made.
"""

import os

import numpy as np
import pytest

from gencase.xmlread import parse_file
from sphsolver.errors import InputError
from sphsolver.io import XmlNode
from sphsolver.physics import mersenne_twister as mt
from sphsolver.physics import wave_paddle as wpad
from sphsolver.physics import wave_spectrum as wsp

from test_wave_paddle import fake_case
from test_wave_spectrum import (PRM, _spectrum_node, assert_savemotion_as_dualsphysics,
                                assert_serie_as_dualsphysics)

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "dualsphysics",
                    "wave_spectrum_random")
RANGE_DATA = os.path.join(DATA, "..", "wave_spectrum_range")


@pytest.fixture(scope="module")
def paddles():
    root = parse_file(os.path.join(DATA, "SpectrumRandom2D_Def.xml"))
    node = root.find("execution").find("special").find("wavepaddles")
    return wpad.parse_wavepaddles(node, fake_case(range(1, 4)),
                                  {"TimeMax": 12.0, "TimeOut": 0.1})


def test_mersenne_twister_reference_outputs():
    """std::mt19937's defining values: the 10000th output of the default seed 5489 is
    4123659995 (C++11 [rand.predef]); seed 0 starts 2357136044, 2546248239."""
    assert int(mt.outputs(5489, 10000)[-1]) == 4123659995
    assert [int(v) for v in mt.outputs(0, 2)] == [2357136044, 2546248239]
    assert len(mt.outputs(1, 0)) == 0


def test_energy_files_equal_dualsphysics(paddles, tmp_path):
    """The random bins of seeds 5 and 0 and the regular bins of seed 2^32 - 1: the
    _Energy.csv files are identical, every printed digit."""
    assert [(p.discretization, p.seed) for p in paddles] == [
        ("random", 5), ("random", 0), ("regular", 4294967295)]
    for p in paddles:
        ours = wsp.write_energy(tmp_path, p)
        name = os.path.basename(ours)
        assert open(ours).read() == open(os.path.join(DATA, name)).read(), name


@pytest.mark.parametrize("mkbound", [1, 2, 3])
def test_series_and_motion_equal_dualsphysics(paddles, tmp_path, mkbound):
    """_Serie.csv (elevation to 2nd order and paddle series) to 1e-12 m, the savemotion
    columns (motion, elevations, velocities) to their 6 printed decimals: the random-phase
    piston of seed 5 (start, gain, ramp, serieini), the zero-phase flap of seed 0 with random
    bins and the random-phase flap of seed 2^32 - 1."""
    p = paddles[mkbound - 1]
    (path,) = wsp.write_series(tmp_path, p)
    assert_serie_as_dualsphysics(path, DATA)
    (path,) = wsp.write_savemotion(tmp_path, p, wpad.savemotion_name)
    assert_savemotion_as_dualsphysics(path, DATA)


def test_random_bins_follow_the_seed(paddles):
    """Each inner edge of the random bins lies within df / 2 of its regular edge, the bins
    fill [fmin, fmax], another seed moves them; seed 0 keeps zero phases."""
    p = paddles[0]
    n = len(p.freq)
    df = (p.fmax - p.fmin) / n
    edges = p.fmin + np.concatenate([[0.0], np.cumsum(p.width)])
    assert edges[-1] == pytest.approx(p.fmax, abs=1e-12)
    assert np.all(np.abs(edges[1:-1] - (p.fmin + np.arange(1, n) * df)) < df / 2)
    np.testing.assert_allclose(p.freq, 0.5 * (edges[:-1] + edges[1:]), rtol=0, atol=1e-12)
    other = wsp.random_discretization(p.fmin, p.fmax, n, 6)
    assert not np.allclose(other[1], p.width)
    assert not paddles[1].phase.any() and paddles[0].phase.any()


@pytest.mark.parametrize("seed", ["-1", "4294967296", "2.5"])
def test_seed_outside_the_generator_is_refused(seed):
    node = _spectrum_node([XmlNode("discretization", {"value": "random"})])
    node.children[0].children = [c for c in node.children[0].children
                                 if c.tag != "randomseed"]
    node.children[0].children.append(XmlNode("randomseed", {"value": seed}))
    with pytest.raises(InputError) as exc:
        wpad.parse_wavepaddles(node, fake_case([1]), PRM)
    assert "randomseed" in str(exc.value) and "4294967295" in str(exc.value)


def test_frequency_range_ends_as_in_dualsphysics(tmp_path):
    """Short periods: fmax stops at 5 Hz (Pierson-Moskowitz Tp 0.3, 0.5 s; JONSWAP 0.4 s)
    while Tp 0.7 and 0.55 s end below it; Tp 200 s starts at 0 Hz: the _Energy.csv files of
    all seven paddles equal DualSPHysics's (13 printed digits, last digit +-1)."""
    root = parse_file(os.path.join(RANGE_DATA, "SpectrumRange2D_Def.xml"))
    node = root.find("execution").find("special").find("wavepaddles")
    ps = wpad.parse_wavepaddles(node, fake_case(range(1, 8)), {"TimeMax": 0.001,
                                                                 "TimeOut": 0.001})
    assert [(p.fmin, p.fmax) for p in ps][:2] == [(2.08, 5.0), (1.245, 5.0)]
    assert ps[6].fmin == 0.0
    for p in ps:
        ours = open(wsp.write_energy(tmp_path, p)).read().splitlines()
        ref = open(os.path.join(RANGE_DATA, f"WavePaddle_mkb{p.mkbound:04d}_Energy.csv")
                   ).read().splitlines()
        assert ours[:10] == ref[:10]
        assert len(ours) == len(ref)
        for a, b in zip(ours[10:], ref[10:]):
            x = [float(v) for v in a.split(";") if v.strip()]
            y = [float(v) for v in b.split(";") if v.strip()]
            np.testing.assert_allclose(x, y, rtol=2e-12, atol=0)


def test_spectrum_above_the_range_is_refused():
    """Tp 0.1 s puts the whole spectrum above 5 Hz (DualSPHysics prints a range of 5 - 10 Hz
    there): exit 2 naming waveperiod."""
    node = _spectrum_node([XmlNode("discretization", {"value": "regular"})])
    node.children[0].children = [c for c in node.children[0].children
                                 if c.tag != "waveperiod"]
    node.children[0].children.append(XmlNode("waveperiod", {"value": "0.1"}))
    with pytest.raises(InputError) as exc:
        wpad.parse_wavepaddles(node, fake_case([1]), PRM)
    assert "waveperiod" in str(exc.value) and "5 Hz" in str(exc.value)
