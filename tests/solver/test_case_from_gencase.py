"""What the solver makes of cases gencase accepts as GenCase does: floating bodies given by an
mkbound list or range are the bodies GenCase made (one per mk); an execution parameter the
registry does not know (gencase copies it) stops the run with exit 2."""

import json
import os

import numpy as np
import pytest

from gencase.cli import main as gencase_main
from sphsolver.cli import main as solver_main
from sphsolver.errors import InputError
from sphsolver.io import read_case
from sphsolver.physics.floating import parse_floatings
from sphsolver.case_support import resolved_parameters

CONFORMANCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                           "conformance")


def test_floatings_of_an_mk_range_reach_the_solver_as_gencase_bodies(tmp_path):
    probe = os.path.join(CONFORMANCE, "61_mk_lists")
    assert gencase_main([os.path.join(probe, "case.xml"), str(tmp_path), "--name", "case",
                         "--quiet"]) == 0
    case = read_case(tmp_path / "case.h5")
    bodies = parse_floatings(case, resolved_parameters(case, {}), 3)
    with open(os.path.join(probe, "expected.json")) as f:
        exp = [b for b in json.load(f)["blocks"] if b["type"] == "floating"]
    assert [b.mkbound for b in bodies] == [b["mkbound"] for b in exp] == [1, 2, 3, 4]
    for b, e in zip(bodies, exp):
        assert (b.mk, b.begin, b.count) == (e["mk"], e["begin"], e["count"])
        assert abs(b.mass - e["floating"]["massbody"]) <= 1e-9 * b.mass
        assert np.allclose(b.center, e["floating"]["center"], atol=1e-9)


def test_unknown_parameter_stops_the_solver(tmp_path, capsys):
    text = open(os.path.join(CONFORMANCE, "01_box_solid", "case.xml")).read()
    text = text.replace("</parameters>",
                        '<parameter key="FlowType" value="2" /></parameters>')
    xml = tmp_path / "Flow_Def.xml"
    xml.write_text(text)
    assert gencase_main([str(xml), str(tmp_path / "g"), "--quiet"]) == 0
    err = capsys.readouterr().err
    assert "parameter key 'FlowType' is not known" in err
    case = read_case(tmp_path / "g" / "Flow.h5")
    assert case.parameters["FlowType"] == "2"
    with pytest.raises(InputError) as exc:
        resolved_parameters(case, {})
    assert "FlowType" in exc.value.message()
    before = sorted(os.listdir(tmp_path / "g"))
    code = solver_main([str(tmp_path / "g"), "--name", "Flow", "--quiet", "--device", "cpu"])
    assert code == 2
    assert "FlowType" in capsys.readouterr().err
    new = set(os.listdir(tmp_path / "g")) - set(before)
    assert new <= {"data"} and not any(os.scandir(tmp_path / "g" / "data"))   # no parts
