"""Mesh-data inlets against DualSPHysics 5.4.355 (CPU) on the ``inletmesh__01_Basic``
examples (tests/data/dualsphysics/inletmesh/SOURCE.md): the initial buffers of the three
cases, the buffer velocity imposed from the mesh data at DualSPHysics's part times and
positions, the particles CaseJet3dMeshVel1 creates part by part, and
``inletmesh__02_Complex`` stopping on its missing velocity file."""

import hashlib
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
import warp as wp

from gencase.cli import default_name, generate
from sphsolver.errors import InputError
from sphsolver.io import list_parts, read_part
from sphsolver.physics.inout import InOut
from sphsolver.state import ICTL_SIZE, T_T, TCTL_SIZE

DATA = Path(__file__).resolve().parents[1] / "data" / "dualsphysics"
BASIC = DATA / "examples" / "inletmesh__01_Basic"
REF = DATA / "inletmesh"


def _inout(xml):
    xml = os.path.abspath(xml)
    case = generate(xml)
    with open(xml, "rb") as f:
        data = case.case_data(default_name(xml), xml, hashlib.sha256(f.read()).hexdigest())
    return data, InOut.from_case(data, device="cpu")


@pytest.mark.parametrize("name", ["CaseJet3dMeshVel1_Def.xml", "CaseJet3dMeshVelDir_Def.xml",
                                  "CaseJet3dMeshZsurf_Def.xml"])
def test_initial_buffer_equals_dualsphysics(name):
    """The 2135 buffer particles of part 0: 5 layers behind the points at z <= 0.3 m (the
    zsurf at t = 0, compared in float32: the layer at z = 0.3 is in), as DualSPHysics."""
    data, io = _inout(BASIC / name)
    out = io.initial_particles(data.particles)
    ref = np.loadtxt(REF / "CaseJet3dMesh_part0_pos.csv", delimiter=";", skiprows=1)
    assert io.init_info["buffer_created"] == ref.shape[0] == out["pos"].shape[0] == 2135
    got = out["pos"].astype(np.float32).astype(np.float64)
    o = np.lexsort((got[:, 2], got[:, 1], got[:, 0]))
    np.testing.assert_allclose(got[o], ref, rtol=0, atol=1e-7)


@pytest.mark.parametrize("name, varying, across", [("CaseJet3dMeshVel1", (0,), True),
                                                   ("CaseJet3dMeshVelDir", (0, 1, 2), False)])
def test_buffer_velocity_equals_dualsphysics(name, varying, across):
    """DualSPHysics's buffer particles (positions, velocities) at its part times: the
    velocity the zone imposes there from the mesh data is DualSPHysics's to 1e-6 m/s
    (positions stored in float32 in the parts): Vel1 a speed along +x varying in time and
    across the zone, VelDir three components turning from +x (4 m/s up to 1 s) towards
    (1, 1, 0) and (1, 1, 1) between 1 and 2 s."""
    _data, io = _inout(BASIC / f"{name}_Def.xml")
    z = io.zones[0]
    ref = np.loadtxt(REF / f"{name}_buffer.csv", delimiter=";", skiprows=1)
    parts = np.unique(ref[:, 0])
    assert parts.size >= 3
    for k in parts:
        r = ref[ref[:, 0] == k]
        want = r[:, 6:9]
        got = z.velocity.mesh.velocity(float(r[0, 1]), r[:, 3:6], z.direction)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-6)
    # each compared component varies over the parts; Vel1's also across the zone
    assert all(np.ptp(ref[:, 6 + c]) > 0.1 for c in varying)
    last = ref[ref[:, 0] == parts[-1]]
    assert (np.ptp(last[:, 6:9], axis=0).max() > 0.1) == across


@pytest.mark.validation
@pytest.mark.parametrize("folder, name, tmax, per_part", [
    (BASIC, "CaseJet3dMeshVel1", 0.3, 854), (REF, "CaseJet3dMeshVel1Zsurf035", 0.2, 976),
    (BASIC, "CaseJet3dMeshZsurf", 0.1, 2562)])
def test_created_particles_per_part_equal_dualsphysics(tmp_path, folder, name, tmax, per_part):
    """The same steps, part times, particles and inlet particles created per part as
    DualSPHysics 5.4.355: CaseJet3dMeshVel1 over 0.3 s (advanced refilling below the
    fixed zsurf 0.3 m; 854 = 2 layers of the 7 x 61 points: the row at z = 0.3 m refills,
    its float32 height equal to the float32 zsurf); the same with a zsurf of 0.35 m over
    0.2 s (976 = 2 layers of 8 rows: the row at z = 0.35 m, 6e-9 m above float32(0.35) in
    float64, refills as its float32 height equals that level); CaseJet3dMeshZsurf over
    0.1 s (the zsurf from mesh data in 61 columns, 0.3 m in each up to 0.5 s; 2562 = 6
    layers of the 427 points: the row at z = 0.3 m is below its column's float32 level).
    The first two pin the uniform zone's test to float32 against float32: the float64
    height against the float64 zsurf misses the row at 0.30000000000000004 m, against the
    float32 zsurf the row at 0.35 m."""
    from sphsolver.run import run_case
    data, _io = _inout(folder / f"{name}_Def.xml")
    ref = np.loadtxt(REF / f"{name}_counts.csv", delimiter=";", skiprows=1)
    code, _ = run_case(str(tmp_path), data, "cpu", {}, quiet=True, tmax=tmax, tout=0.1)
    assert code == 0
    parts = list_parts(tmp_path)
    assert len(parts) == round(tmax / 0.1) + 1
    created_before = 0
    for k, path in enumerate(parts):
        a, at = read_part(path)
        created = int(np.sum(at["inout_created_total"]))
        assert at["time"] == pytest.approx(ref[k, 1], rel=1e-6, abs=1e-9)
        assert at["step"] == ref[k, 2]
        assert (a["pos"].shape[0], created - created_before) == (ref[k, 3], ref[k, 4] if k
                                                                 else 0)
        created_before = created
    assert ref[1:len(parts), 4].tolist() == [per_part] * (len(parts) - 1)


def test_inletmesh02_without_its_velocity_file_stops_naming_it(tmp_path):
    """DualSPHysics's package lacks MeshdataVel.csv: DualSPHysics 5.4 stops initialising
    the inlet ("Cannot open the file. File: .../MeshdataVel.csv", exit 1); sphsolver
    stops with an InputError (exit 2) naming the file and the XML line."""
    src = DATA / "examples" / "inletmesh__02_Complex"
    for f in ("CaseMeshdata_Def.xml", "MeshdataZsurf.csv"):
        shutil.copy(src / f, tmp_path / f)
    xml = tmp_path / "CaseMeshdata_Def.xml"
    case = generate(str(xml), dp=0.05)
    with open(xml, "rb") as f:
        data = case.case_data(default_name(str(xml)), str(xml),
                              hashlib.sha256(f.read()).hexdigest())
    with pytest.raises(InputError) as e:
        InOut.from_case(data, device="cpu")
    assert "MeshdataVel.csv' not found" in e.value.what
    assert (Path(e.value.file).name, e.value.line) == ("CaseMeshdata_Def.xml", 91)


def test_zsurf_columns_equal_dualsphysics():
    """CaseJet3dMeshZsurf: DualSPHysics's zsurf across the inlet (its InOut_Zsurf VTK of
    each part: 61 columns along y every dp) at the part times: the same column bases and,
    from InOut's device columns at that time, the same levels to 1e-6 m."""
    _data, io = _inout(BASIC / "CaseJet3dMeshZsurf_Def.xml")
    z = io.zones[0]
    ref = np.loadtxt(REF / "CaseJet3dMeshZsurf_columns.csv", delimiter=";", skiprows=1)
    parts = np.unique(ref[:, 0])
    assert parts.size >= 3
    for k in parts:
        r = ref[ref[:, 0] == k]
        np.testing.assert_allclose(z.gauge_columns[:, :2], r[:, 3:5], rtol=0, atol=1e-6)
        tctl = np.zeros(TCTL_SIZE)
        tctl[T_T] = r[0, 1]
        ictl = wp.zeros(ICTL_SIZE, dtype=wp.int32, device="cpu")
        io.mesh.set_levels(ictl, wp.array(tctl, dtype=wp.float64, device="cpu"), 0,
                           io.gauges.col_level)
        np.testing.assert_allclose(io.gauges.pull_columns(), r[:, 5], rtol=0, atol=1e-6)
    last = ref[ref[:, 0] == parts[-1]]
    assert np.ptp(last[:, 5]) > 0.05                 # the level varies across the zone
