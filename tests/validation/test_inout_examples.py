"""The DualSPHysics inlet/outlet examples (reference/dualsphysics/examples/inletoutlet__*/v5.4)
run through gencase -> sphsolver on the CPU at a coarse dp and a short tmax, unchanged
(the Boundary=2 cases with mDBC, their normals from <normals><norplane>).  Checked: both
programs succeed, the zones are logged in Run.out, buffer particles exist in every part and
the particle balance holds (particles = start + created - removed - excluded)."""

import os
import shutil
import subprocess

import numpy as np
import pytest

from sphsolver.io import list_parts, read_part

pytestmark = pytest.mark.validation

HERE = os.path.dirname(os.path.abspath(__file__))
DUALSPHYSICS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                            "dualsphysics")   # copied reference files, see its SOURCE.md
EXAMPLES = os.path.join(DUALSPHYSICS, "examples")

# (folder, case XML, coarse dp [m], tmax [s], extra solver options)
CASES = [
    # 8 layers behind x = 0 must fit in the particle box (the beach starts at x = -0.2)
    ("inletoutlet__04_Waves2D", "CaseWaves2D_Def.xml", 0.02, 0.02, []),
    ("inletoutlet__05_ShapesInlet3D", "CaseShapesInlet3D_Def.xml", 0.05, 0.01, []),
    ("inletoutlet__05_ShapesInlet3D", "CaseAngleInlet3D_Def.xml", 0.004, 0.002, []),
    ("inletoutlet__06_Box4Inlet3D", "CaseBox4Inlet3D_Def.xml", 0.07, 0.01, []),
    ("inletoutlet__08_ImpingingJet", "CaseJet2D_Def.xml", 0.002, 0.002, []),
    # gencase applies its <initialize><fluidvelocity>
    ("inletoutlet__02_OpenChannel", "CaseOpenChannel_Re100_Def.xml", 0.08, 0.01, []),
    # a floating box (relativeweight 0.9) between a reversing inlet and an outlet
    ("inletoutlet__03_ReverseFlow", "CaseReverseFlow_Def.xml", 0.05, 0.01, []),
    # periodic in x (XPeriodicIncZ present): the walls (mvrect 1 m/s) wrap around at the x
    # limits as in DualSPHysics; dp 0.02: at 0.04 the 4th inlet layer (x = -0.64) falls
    # outside the domain (walls from x = -0.6)
    ("inletoutlet__01_FlowCylinder", "CaseFlowCylinder_Re020_Def.xml", 0.02, 0.03, []),
    ("inletoutlet__01_FlowCylinder", "CaseFlowCylinder_Re200_Def.xml", 0.02, 0.03, []),
]
# Examples that other parts of the toolchain cannot run yet (strict: they fail when fixed)
NOT_YET = []


def _run(script, tmp_path, folder, xml, dp, tmax, extra):
    src = os.path.join(EXAMPLES, folder, "v5.4")
    work = tmp_path / "case"
    shutil.copytree(src, work)
    for f in os.listdir(os.path.join(EXAMPLES, folder)):        # data files (csv, txt)
        p = os.path.join(EXAMPLES, folder, f)
        if os.path.isfile(p) and f.endswith((".csv", ".txt", ".vtk", ".stl")):
            shutil.copy(p, work)
    out = work / "out"
    g = subprocess.run([script("gencase"), str(work / xml), str(out), "--dp", str(dp)],
                       capture_output=True, text=True, timeout=600)
    assert g.returncode == 0, g.stderr
    s = subprocess.run([script("sphsolver"), str(out), "--device", "cpu", "--tmax", str(tmax),
                        "--tout", str(tmax / 2), "--quiet"] + extra,
                       capture_output=True, text=True, timeout=900)
    assert s.returncode == 0, s.stderr[-2000:]
    return out


@pytest.mark.parametrize("folder,xml,dp,tmax,extra", CASES + NOT_YET)
def test_example_runs(script, tmp_path, folder, xml, dp, tmax, extra):
    out = _run(script, tmp_path, folder, xml, dp, tmax, extra)
    log = (out / "Run.out").read_text()
    assert "inout:" in log and "zone 0" in log
    parts = list_parts(out)
    assert len(parts) >= 2
    start = None
    for path in parts:
        a, at = read_part(path)
        n = a["pos"].shape[0]
        if start is None:
            start = n
        assert np.any(a["type"] == 4), path
        created = int(np.sum(at["inout_created_total"]))
        removed = int(np.sum(at["inout_removed_total"]))
        excluded = int(at["excluded_position"] + at["excluded_density"] +
                       at["excluded_movement"])
        assert n == start + created - removed - excluded, path
    if folder == "inletoutlet__01_FlowCylinder":
        # the walls moved at 1 m/s and wrapped at the periodic x limits (period: the
        # particle box + dp), keeping every particle
        (a0, _), (a1, at1) = read_part(parts[0]), read_part(parts[-1])
        lo, hi = a0["pos"][:, 0].min(), a0["pos"][:, 0].max()
        mv0, mv1 = a0["type"] == 1, a1["type"] == 1
        assert np.array_equal(a0["idp"][mv0], a1["idp"][mv1])
        x = a0["pos"][mv0, 0] + 1.0 * at1["time"]
        wrapped = x > hi + dp / 2
        x[wrapped] -= hi - lo + dp
        assert wrapped.sum() > 0
        np.testing.assert_allclose(a1["pos"][mv1, 0], x, atol=1e-6)
