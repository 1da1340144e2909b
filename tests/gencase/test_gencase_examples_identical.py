"""The DualSPHysics example cases (tests/data/dualsphysics/examples), unchanged and at
their own dp, must give GenCase's particles: counts per mk block, a sha256 of every
position with its mk and type, sampled particles with density and velocity
(tests/data/dualsphysics/expected/<folder>__<case>/, see SOURCE.md there)."""

import os

import pytest

from gencase.cli import generate

HERE = os.path.dirname(os.path.abspath(__file__))
DUALSPHYSICS = os.path.join(HERE, "..", "data", "dualsphysics")
EXPECTED = os.path.join(DUALSPHYSICS, "expected")
CASES = sorted(d for d in os.listdir(EXPECTED) if os.path.isdir(os.path.join(EXPECTED, d)))
# GenCase's rule not reproduced yet: strict, a case that starts to match must leave the list
KNOWN_DIFFERENT = {}
# particles identical, idp order not: GenCase's order of the particles of a free-drawn
# cylinder (by x, in groups not reproduced yet) differs for 460 of 1298
IDP_DIFFERENT = {"mdbc__05_FlowCylinder__CaseFlowFrCylinder_Re200_Def",
                 "others__Variables__CaseFlowFrCylinder"}
LARGE = {"mdbc__04_Dambreak__CaseDamBreak3D_Def"}    # 1 million particles


def _xml(case):
    parts = case.split("__")
    return os.path.join(DUALSPHYSICS, "examples", "__".join(parts[:2]),
                        "__".join(parts[2:]) + ".xml")


def _param(case):
    marks = []
    if case in KNOWN_DIFFERENT:
        marks.append(pytest.mark.xfail(strict=True, reason=KNOWN_DIFFERENT[case]))
    if case in LARGE:
        marks.append(pytest.mark.validation)
    return pytest.param(case, marks=marks)


def test_expected_cases_present():
    assert len(CASES) == 22
    for case in CASES:
        assert os.path.exists(_xml(case)), case


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_example_identical_to_gencase(case, checker):
    built = generate(_xml(case))
    ours = {"pos": built.pos, "idp": built.idp.astype("int64"),
            "mk": built.mk.astype("int64"), "type": built.type.astype("int64"),
            "rhop": built.rho.astype("float64"), "vel": built.vel.astype("float64"),
            "constants": {"dp": built.dp, "h": built.h, "b": built.B, "gamma": built.gamma,
                          "rhop0": built.rhop0, "cflnumber": built.cflnumber,
                          "massbound": built.mass_bound, "massfluid": built.mass_fluid}}
    lines = []
    ok = checker.compare(os.path.join(EXPECTED, case), ours,
                         strict_idp=case not in IDP_DIFFERENT, out=lines.append)
    assert ok, "\n".join(lines)
