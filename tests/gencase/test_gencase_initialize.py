"""<execution><special><initialize><fluidvelocity>: DualSPHysics sets these velocities at
solver start (JDsInitializeOp_FluidVel); gencase applies them to the initial state it
writes (uniform, linear and parabolic profiles of _FmtXML_Initialize.xml), records them in
NAME.json and hands the solver only what it did not apply."""

import json
import os

import numpy as np
import pytest

from gencase.cli import main

from test_gencase_bad_input import BASE

DUALSPHYSICS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                            "dualsphysics")   # copied reference files, see its SOURCE.md
EXAMPLES = os.path.join(DUALSPHYSICS, "examples")


def build(tmp_path, special, capsys, extra_casedef=""):
    text = BASE.replace("<execution>", f"<execution><special>{special}</special>")
    text = text.replace("</casedef>", extra_casedef + "</casedef>")
    # a second fluid block (mkfluid 1) next to the first
    text = text.replace("@EXTRA@", '<setmkfluid mk="1" /><drawbox><boxfill>solid</boxfill>'
                        '<point x="0.6" y="0" z="0" /><size x="0.2" y="0.2" z="0.2" />'
                        "</drawbox>")
    xml = tmp_path / "I_Def.xml"
    xml.write_text(text)
    out = tmp_path / "out"
    code = main([str(xml), str(out), "--quiet", "--name", "i"])
    err = capsys.readouterr().err
    if code != 0:
        return code, err, None
    from sphsolver.io import read_case
    case = read_case(str(out / "i.h5"))
    summary = json.loads((out / "i.json").read_text())
    return code, case, summary


def fluid(case, mkfluid):
    p = case.particles
    return (p["type"] == 3) & (p["mk"] == mkfluid + 1)


def test_uniform_profile_along_a_direction(tmp_path, capsys):
    code, case, s = build(tmp_path, '<initialize><fluidvelocity mkfluid="0">'
                          '<direction x="3" y="0" z="4" /><velocity v="2" />'
                          "</fluidvelocity></initialize>", capsys)
    assert code == 0
    v = case.particles["vel"]
    a, b = fluid(case, 0), fluid(case, 1)
    assert np.allclose(v[a], [1.2, 0.0, 1.6], rtol=0, atol=1e-6)
    assert not v[b].any() and not v[case.particles["type"] != 3].any()
    rec, = s["initialize_fluidvelocity"]
    assert rec["profile"] == "uniform" and rec["count"] == int(a.sum())
    assert "initialize" not in case.blocks          # applied: nothing left for the solver


def test_linear_profile_is_extrapolated_in_float32(tmp_path, capsys):
    code, case, s = build(tmp_path, '<initialize><fluidvelocity mkfluid="1">'
                          '<direction x="1" y="0" z="0" />'
                          '<velocity2 v="1" v2="3" z="0.05" z2="0.1" /></fluidvelocity>'
                          "</initialize>", capsys)
    assert code == 0
    p = case.particles
    sel = fluid(case, 1)
    z = p["pos"][sel, 2].astype(np.float32)
    m = np.float32((np.float32(3) - np.float32(1)) / (np.float32(0.1) - np.float32(0.05)))
    b = np.float32(np.float32(1) - m * np.float32(0.05))
    assert np.array_equal(p["vel"][sel, 0], m * z + b)
    assert z.max() > 0.1 and p["vel"][sel, 0].max() > 3   # no clamping outside [z, z2]
    assert not p["vel"][fluid(case, 0)].any()


def test_parabolic_profile_through_three_points(tmp_path, capsys):
    code, case, s = build(tmp_path, '<initialize><fluidvelocity>'
                          '<direction x="0" y="1" z="0" />'
                          '<velocity3 v="0" v2="6" v3="8" z="0" z2="0.5" z3="1" />'
                          "</fluidvelocity></initialize>", capsys)
    assert code == 0
    p = case.particles
    sel = p["type"] == 3                         # no mkfluid: every fluid block
    z = p["pos"][sel, 2]
    assert np.allclose(p["vel"][sel, 1], -8 * z * z + 16 * z, atol=2e-6)
    assert not p["vel"][sel][:, [0, 2]].any()
    rec, = s["initialize_fluidvelocity"]
    assert rec["profile"] == "parabolic"
    assert (rec["a"], rec["b"], rec["c"]) == pytest.approx((-8, 16, 0), abs=1e-5)


def test_onlypos_order_and_mk_ranges(tmp_path, capsys):
    code, case, s = build(tmp_path, '<initialize>'
                          '<fluidvelocity mkfluid="0-1"><direction x="1" y="0" z="0" />'
                          '<velocity v="1" /></fluidvelocity>'
                          '<fluidvelocity mkfluid="0,5"><direction x="1" y="0" z="0" />'
                          '<velocity v="2" /><onlypos><posmin x="0.2" /><posmax x="0.3" />'
                          "</onlypos></fluidvelocity>"
                          '<fluidvelocity mkfluid="1" active="false"><direction x="1" y="0" '
                          'z="0" /><velocity v="9" /></fluidvelocity>'
                          "</initialize>", capsys)
    assert code == 0
    p = case.particles
    x = p["pos"][:, 0]
    inside = fluid(case, 0) & (x >= 0.2) & (x <= 0.3)
    assert inside.any()
    assert np.all(p["vel"][inside, 0] == 2)
    assert np.all(p["vel"][(p["type"] == 3) & ~inside, 0] == 1)
    assert [r["count"] for r in s["initialize_fluidvelocity"]] == \
        [int((p["type"] == 3).sum()), int(inside.sum())]


def test_applied_after_casedef_initials(tmp_path, capsys):
    code, case, s = build(tmp_path, '<initialize><fluidvelocity mkfluid="0">'
                          '<direction x="0" y="0" z="1" /><velocity v="-1" /></fluidvelocity>'
                          "</initialize>", capsys,
                          extra_casedef='<initials><velocity mkfluid="0" x="5" y="0" z="0" />'
                          '<velocity mkfluid="1" x="5" y="0" z="0" /></initials>')
    assert code == 0
    v = case.particles["vel"]
    assert np.all(v[fluid(case, 0)] == [0, 0, -1])
    assert np.all(v[fluid(case, 1)] == [5, 0, 0])


def test_switched_off_initialize_is_ignored(tmp_path, capsys):
    code, case, s = build(tmp_path, '<initialize active="false"><fluidvelocity>'
                          '<direction x="1" y="0" z="0" /><velocity v="2" /></fluidvelocity>'
                          "</initialize>", capsys)
    assert code == 0
    assert not case.particles["vel"].any() and s["initialize_fluidvelocity"] == []
    assert "initialize" not in case.blocks


def test_boundnormal_set_is_applied_by_gencase(tmp_path, capsys):
    """<boundnormal_*> become the case's normals (tests/gencase/test_gencase_normals.py):
    nothing of <initialize> is left for the solver."""
    code, case, s = build(tmp_path, '<initialize><fluidvelocity mkfluid="0">'
                          '<direction x="1" y="0" z="0" /><velocity v="2" /></fluidvelocity>'
                          '<boundnormal_set mkbound="0"><normal x="1" y="0" z="0" />'
                          "</boundnormal_set></initialize>", capsys)
    assert code == 0
    assert "initialize" not in case.blocks
    assert case.particles["normal"].shape == case.particles["pos"].shape


@pytest.mark.parametrize("special, needle", [
    ('<fluidvelocity><velocity v="1" /></fluidvelocity>', "<direction>"),
    ('<fluidvelocity><direction x="1" y="0" z="0" /></fluidvelocity>', "no <velocity>"),
    ('<fluidvelocity><direction x="1" y="0" z="0" /><velocity v="1" /><velocity2 v="1" '
     'v2="2" z="0" z2="1" /></fluidvelocity>', "several"),
    ('<fluidvelocity><direction x="1" y="0" z="0" /><velocity3 v="1" v2="2" v3="3" z="0" '
     'z2="0" z3="1" /></fluidvelocity>', "three different"),
    ('<fluidvelocity><direction x="1" y="0" z="0" /><velocity2 v="1" v2="2" z="0" />'
     "</fluidvelocity>", "z2"),
    ('<fluidvelocity><direction x="1" y="0" z="0" /><velocty v="1" /></fluidvelocity>',
     "velocity"),
])
def test_bad_fluidvelocity(tmp_path, capsys, special, needle):
    code, err, _ = build(tmp_path, f"<initialize>{special}</initialize>", capsys)
    assert code == 2 and needle in err and "I_Def.xml" in err, err


def test_open_channel_example_parabolic_inlet_profile(tmp_path):
    """inletoutlet__02_OpenChannel: v = -8 z^2 + 16 z (0 at z=0, 6 at 0.5, 8 at 1) along x
    for mkfluid 0; the inlet/outlet blocks (mkfluid 1, 2) stay at rest."""
    path = os.path.join(EXAMPLES, "inletoutlet__02_OpenChannel", "v5.4",
                        "CaseOpenChannel_Re100_Def.xml")
    out = tmp_path / "out"
    assert main([path, str(out), "--quiet", "--name", "oc"]) == 0
    from sphsolver.io import read_case
    case = read_case(str(out / "oc.h5"))
    p = case.particles
    sel = fluid(case, 0)
    z = p["pos"][sel, 2]
    assert sel.sum() > 1000
    assert np.allclose(p["vel"][sel, 0], -8 * z * z + 16 * z, atol=1e-5)
    assert p["vel"][sel, 0].max() == pytest.approx(8, abs=0.02)
    assert not p["vel"][(p["type"] == 3) & ~sel].any()
    s = json.loads((out / "oc.json").read_text())
    assert s["initialize_fluidvelocity"][0]["count"] == int(sel.sum())
    assert "initialize" not in case.blocks
