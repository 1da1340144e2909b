"""Every GenCase conformance probe: gencase's particles must match GenCase's (check.py)."""

import json
import os

import pytest

from gencase.cli import main

CONFORMANCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "conformance")

PROBES = sorted(d for d in os.listdir(CONFORMANCE)
                if os.path.exists(os.path.join(CONFORMANCE, d, "expected.json")))

# Probes whose GenCase rule is not reproduced yet (see the report / bench/RESULTS.md).
# strict: a probe that starts to pass must be removed from this list.
KNOWN_DIFFERENT = {"85_cylinder_oblique", "87_filestl_autofill_rotated"}


def test_all_probes_present():
    assert len(PROBES) == 86


PARAMS = [pytest.param(p, marks=pytest.mark.xfail(
    strict=True, reason="GenCase's rule for this feature is not reproduced yet"))
    if p in KNOWN_DIFFERENT else p for p in PROBES]


@pytest.mark.parametrize("probe", PARAMS)
def test_probe(probe, tmp_path, checker):
    pdir = os.path.join(CONFORMANCE, probe)
    args = [os.path.join(pdir, "case.xml"), str(tmp_path), "--name", "case", "--quiet"]
    assert main(args) == 0
    ours = checker.read_ours(str(tmp_path / "case.h5"))
    lines = []
    ok = checker.compare(pdir, ours, strict_idp=True, out=lines.append)
    assert ok, "\n".join(lines)


@pytest.mark.parametrize("probe", PROBES)
def test_printed_constants(probe, tmp_path):
    """hswl, speed of system and speed of sound as GenCase printed them (6 digits), and
    its particle summary (counts, idp ranges and mk lists per type)."""
    pdir = os.path.join(CONFORMANCE, probe)
    with open(os.path.join(pdir, "expected.json")) as f:
        exp = json.load(f)
    args = [os.path.join(pdir, "case.xml"), str(tmp_path), "--name", "case", "--quiet"]
    assert main(args) == 0
    with open(tmp_path / "case.json") as f:
        summary = json.load(f)
    if probe not in KNOWN_DIFFERENT:
        assert summary["gencase_summary"] == exp["gencase_summary"]
    ours = summary["gencase_stdout"]
    for key in ("hswl", "speedsystem", "speedsound"):
        e = exp["gencase_stdout"][key]
        assert ours[key]["how"] == e["how"], key
        assert abs(ours[key]["value"] - e["value"]) <= 5e-6 * max(abs(e["value"]), 1e-3), \
            (key, ours[key]["value"], e["value"])


FLOATING_PROBES = [p for p in PROBES if '"floating": {' in open(
    os.path.join(CONFORMANCE, p, "expected.json")).read()]


@pytest.mark.parametrize("probe", FLOATING_PROBES)
def test_floating_bodies(probe, tmp_path):
    """Mass, centre and inertia of every floating body as GenCase wrote them (one body per
    mk, also for an mkbound list or range: 61_mk_lists).  GenCase's <masspart> is rhop0 dp^3
    (dp^2 in 2-D) on any lattice unless <masspart> gives a value or distributed_bodymass
    (massbody per node), while the inertia takes massbody/count (75-77)."""
    import numpy as np
    pdir = os.path.join(CONFORMANCE, probe)
    with open(os.path.join(pdir, "expected.json")) as f:
        exp = {b["mkbound"]: b["floating"] for b in json.load(f)["blocks"] if "floating" in b}
    assert main([os.path.join(pdir, "case.xml"), str(tmp_path), "--name", "case",
                 "--quiet"]) == 0
    with open(tmp_path / "case.json") as f:
        ours = {b["mkbound"]: b for b in json.load(f)["floatings"]}
    assert sorted(ours) == sorted(exp)
    for mkb, e in exp.items():
        o = ours[mkb]
        assert abs(o["massbody"] - e["massbody"]) <= 1e-6 * e["massbody"], mkb
        assert abs(o["masspart"] - e["masspart"]) <= 1e-6 * e["masspart"], mkb
        assert np.allclose(o["center"], e["center"], rtol=0, atol=1e-9), mkb
        scale = np.abs(e["inertia"]).max()
        assert np.allclose(o["inertia"], e["inertia"], rtol=0, atol=6e-6 * scale), mkb   # GenCase prints 6 digits
