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


def test_free_drawn_cylinder_of_the_mdbc_example(tmp_path):
    """mdbc__05_FlowCylinder draws its cylinder in free draw mode in a 2-D case: rings
    of particles of mk 10 around the centre, no fluid among them."""
    import numpy as np
    from gencase.cli import generate
    case = generate(os.path.join(EXAMPLES, "mdbc__05_FlowCylinder",
                                 "CaseFlowFrCylinder_Re200_Def.xml"))
    cyl = case.pos[case.mk == 10]
    assert len(cyl) > 1000
    c = cyl.mean(0)
    r = np.hypot(cyl[:, 0] - c[0], cyl[:, 2] - c[2])
    assert abs(r.max() - 0.0975) < 1e-6
    fl = case.pos[case.type == 3]
    rf = np.hypot(fl[:, 0] - c[0], fl[:, 2] - c[2])
    # inside the rings only the node at the centre, 0.975 dp from the inner ring, stays
    # (GenCase v5.0.229 keeps it too: tests/data/dualsphysics/expected)
    assert np.count_nonzero(rf <= r.max()) == 1 and rf.min() < 1e-12
