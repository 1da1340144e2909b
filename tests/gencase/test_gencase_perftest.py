"""The performance-test cases (cases/perftest/Spheric2Dam_*.xml, DualSPHysics's own speed
benchmark) must give GenCase's particles exactly: counts per mk block, a sha256 of every
position (rounded to dp/1000) with its mk and type, and sampled particles with their
density (tests/data/perftest/*/expected.json, see its SOURCE.md)."""

import os

import pytest

from gencase.cli import generate, main

HERE = os.path.dirname(os.path.abspath(__file__))
EXPECTED = os.path.join(HERE, "..", "data", "perftest")
CASES = os.path.join(HERE, "..", "..", "cases", "perftest")
SMALL = ["Spheric2Dam_100K", "Spheric2Dam_200K", "Spheric2Dam_400K"]
LARGE = ["Spheric2Dam_01M", "Spheric2Dam_02M", "Spheric2Dam_04M"]
# 7 and 13 million particles take 10-30 s each on 2 cores: bench/gencase_bench.py --check
HUGE = ["Spheric2Dam_07M", "Spheric2Dam_13M"]


def test_every_perftest_case_has_expected_particles():
    xmls = sorted(f[:-4] for f in os.listdir(CASES) if f.endswith(".xml"))
    assert xmls == sorted(SMALL + LARGE + HUGE)
    for name in xmls:
        assert os.path.exists(os.path.join(EXPECTED, name, "expected.json"))


def _check(name, tmp_path, checker):
    assert main([os.path.join(CASES, name + ".xml"), str(tmp_path), "--name", "case",
                 "--quiet"]) == 0
    ours = checker.read_ours(str(tmp_path / "case.h5"))
    lines = []
    ok = checker.compare(os.path.join(EXPECTED, name), ours, strict_idp=True,
                         out=lines.append)
    assert ok, "\n".join(lines)


@pytest.mark.parametrize("name", SMALL)
def test_perftest_case(name, tmp_path, checker):
    """The whole command, files included."""
    _check(name, tmp_path, checker)


@pytest.mark.validation
@pytest.mark.parametrize("name", LARGE)
def test_large_perftest_case(name, checker):
    """The particles as built (no files written: the command's output is tested above)."""
    case = generate(os.path.join(CASES, name + ".xml"))
    ours = {"pos": case.pos, "idp": case.idp.astype("int64"), "mk": case.mk.astype("int64"),
            "type": case.type.astype("int64"), "rhop": case.rho.astype("float64")}
    lines = []
    ok = checker.compare(os.path.join(EXPECTED, name), ours, strict_idp=True,
                         out=lines.append)
    assert ok, "\n".join(lines)
