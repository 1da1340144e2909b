"""The ``cosstretched`` discretisation of spectrum paddles against DualSPHysics 5.4.

tests/data/dualsphysics/wave_spectrum_cosstretched/SOURCE.md says how the series were made.
"""

import math
import os

import numpy as np
import pytest

from gencase.xmlread import parse_file
from sphsolver.errors import InputError
from sphsolver.io import XmlNode
from sphsolver.physics import wave_paddle as wpad
from sphsolver.physics import wave_spectrum as wsp

from test_wave_paddle import fake_case
from test_wave_spectrum import (PRM, _spectrum_node, assert_savemotion_as_dualsphysics,
                                assert_serie_as_dualsphysics)

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "dualsphysics",
                    "wave_spectrum_cosstretched")
_COS = XmlNode("discretization", {"value": "cosstretched"})


@pytest.fixture(scope="module")
def paddles():
    root = parse_file(os.path.join(DATA, "CosStretched2D_Def.xml"))
    node = root.find("execution").find("special").find("wavepaddles")
    return wpad.parse_wavepaddles(node, fake_case(range(1, 6)), PRM)


def _energy_table(path):
    lines = open(path).read().splitlines()
    rows = [[float(v) if v.strip() else math.nan for v in line.split(";")]
            for line in lines[10:]]
    return lines[:10], np.array(rows)


def test_energy_files_equal_dualsphysics(paddles, tmp_path):
    """Frequencies, S(f_i), df_i and bars of all three paddles to 2e-12 relative (the 13
    printed digits, last digit +-1)."""
    assert [len(p.freq) for p in paddles] == [20, 12, 50]
    for p in paddles:
        ours = wsp.write_energy(tmp_path, p)
        head_ref, ref = _energy_table(os.path.join(DATA, os.path.basename(ours)))
        head, table = _energy_table(ours)
        assert head == head_ref
        assert table.shape == ref.shape
        np.testing.assert_array_equal(np.isnan(table), np.isnan(ref))
        known = ~np.isnan(ref)
        assert np.max(np.abs(table[known] - ref[known]) / np.abs(ref[known] + 1e-300)) < 2e-12


def test_series_and_motion_equal_dualsphysics(paddles, tmp_path):
    """Seed 0: _Serie.csv to 1e-12 (13 digits), the savemotion files to their 6 decimals."""
    for p in paddles[:2]:
        (path,) = wsp.write_series(tmp_path, p)
        assert_serie_as_dualsphysics(path, DATA)
    for p in paddles:
        (path,) = wsp.write_savemotion(tmp_path, p, wpad.savemotion_name)
        assert_savemotion_as_dualsphysics(path, DATA)


def test_points_cluster_at_the_peak(paddles):
    """fmin and fp = 1/Tp are components; the spacing grows away from fp on both sides;
    the bins cover [fmin, fmax] and give Hm0 = 4 sqrt(m0) within 5 % of Hs."""
    for p in paddles:
        fp = 1.0 / p.tp
        assert p.freq[0] == p.fmin
        assert np.min(np.abs(p.freq - fp)) < 1e-12
        assert math.isclose(p.width.sum(), p.fmax - p.fmin, rel_tol=1e-12)
        gaps = np.diff(p.freq)
        peak = int(np.argmin(np.abs(p.freq - fp)))
        assert np.all(np.diff(gaps[:peak]) < 0) and np.all(np.diff(gaps[peak:]) > 0)
        hm0 = 4.0 * math.sqrt(np.sum(p.density * p.width))
        assert abs(hm0 / p.hs - 1.0) < 0.05, (p.mkbound, hm0)


def test_too_few_waves_is_refused_with_the_least_count():
    node = _spectrum_node([_COS, XmlNode("waves", {"value": "5"})])
    with pytest.raises(InputError) as exc:
        wpad.parse_wavepaddles(node, fake_case([1]), PRM)
    msg = str(exc.value)
    assert "waves" in msg and "cosstretched" in msg
    least = int(msg.split("at least ")[1].split()[0])
    node = _spectrum_node([_COS, XmlNode("waves", {"value": str(least)})])
    (p,) = wpad.parse_wavepaddles(node, fake_case([1]), PRM)
    assert len(p.freq) == least and np.all(np.isfinite(p.amp))
    node = _spectrum_node([_COS, XmlNode("waves", {"value": str(least - 1)})])
    with pytest.raises(InputError):
        wpad.parse_wavepaddles(node, fake_case([1]), PRM)


def test_focused_paddles_keep_the_regular_discretisation():
    node = _spectrum_node([_COS])
    node.children[0].tag = "piston_focused"
    with pytest.raises(InputError) as exc:
        wpad.parse_wavepaddles(node, fake_case([1]), PRM)
    assert "cosstretched" in str(exc.value)
