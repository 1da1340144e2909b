"""Every DualSPHysics example case in the shared reference runs through gencase and gives
plausible counts; a case needing a file that is not shared fails with a clear message."""

import glob
import json
import os

import pytest

from gencase.cli import main

DUALSPHYSICS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                            "dualsphysics")   # copied reference files, see its SOURCE.md
EXAMPLES = os.path.join(DUALSPHYSICS, "examples")
FILES = sorted(glob.glob(os.path.join(EXAMPLES, "**", "*.xml"), recursive=True))
# coarser --dp for the big cases (keeps the suite fast on 2 cores)
COARSE = {"CaseDambreak_Def.xml": 0.02, "CaseDamBreak3D_Def.xml": 0.02,
          "CaseMeshdata_Def.xml": 0.05, "CaseFlowFrCylinder_Re200_Def.xml": 0.01,
          "CaseFlowFrCylinder.xml": 0.01, "RotatedBox.xml": 0.01}
MISSING_FILE = {"CaseCurrentHull_Def.xml": "Hull.vtk"}


@pytest.mark.parametrize("path", FILES, ids=[os.path.relpath(f, EXAMPLES) for f in FILES])
def test_example(path, tmp_path, capsys):
    name = os.path.basename(path)
    args = [path, str(tmp_path), "--quiet", "--name", "case"]
    if name in COARSE:
        args += ["--dp", str(COARSE[name])]
    code = main(args)
    err = capsys.readouterr().err
    if name in MISSING_FILE:
        assert code == 2 and MISSING_FILE[name] in err and "not found" in err
        assert not os.listdir(tmp_path)
        return
    assert code == 0, err
    s = json.loads((tmp_path / "case.json").read_text())
    assert s["np"] > 100
    c = s["counts"]
    has_inout = "<inout" in open(path, encoding="latin-1").read()
    assert c["fluid"] > 0 or has_inout


# ------------------------------------------------------------ identical to GenCase
# GenCase v5.0.229's particles for the 22 example cases it builds (counts per mk block, a
# hash of every position, sampled positions and densities, the constants), at their own
# dp; see tests/data/gencase_examples/SOURCE.md.  GenCase v5.0 stops on the other three
# (ReverseFlow and Waves2D: the v5.4 <densitydepth>; CurrentHull: Hull.vtk is missing).
# FlowFrCylinder_Re200 draws its cylinder in free draw mode (rings from +z, the fluid node at
# its centre kept; idp order by the conformance README's note 29).
IDENTICAL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                         "gencase_examples")
IDENTICAL_CASES = sorted(d for d in os.listdir(IDENTICAL)
                         if os.path.exists(os.path.join(IDENTICAL, d, "expected.json")))


LARGE = {"mdbc__04_Dambreak__CaseDamBreak3D_Def"}     # 1 million particles


def test_identical_examples_present():
    assert len(IDENTICAL_CASES) == 22


@pytest.mark.parametrize("key", [pytest.param(k, marks=pytest.mark.validation) if k in LARGE
                                 else k for k in IDENTICAL_CASES])
def test_example_identical_to_gencase(key, tmp_path, checker, capsys):
    pdir = os.path.join(IDENTICAL, key)
    with open(os.path.join(pdir, "expected.json")) as f:
        exp = json.load(f)
    assert main([os.path.join(EXAMPLES, exp["source_xml"]), str(tmp_path), "--name", "case",
                 "--quiet"]) == 0, capsys.readouterr().err
    lines = []
    ours = checker.read_ours(str(tmp_path / "case.h5"))
    assert checker.compare(pdir, ours, strict_idp=True,
                           out=lines.append), "\n".join(lines)
    summary = json.loads((tmp_path / "case.json").read_text())
    assert summary["gencase_summary"] == exp["gencase_summary"]
