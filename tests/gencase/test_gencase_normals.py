"""mDBC boundary normals made by gencase (gencase/normals.py): the vector from a boundary
particle to the boundary limit, from <initialize><boundnormal_*> (DualSPHysics 5.0) and
<casedef><normals><nor*> (GenCase 5.4), stored as the case's /particles/normal (N, 3) m."""

import os

import numpy as np
import pytest

from gencase.cli import main
from sphsolver.io import read_case

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data", "dualsphysics")
EXAMPLES = os.path.join(DATA, "examples")
STILL = os.path.join(DATA, "mdbc_still_water_2d", "StillMdbc_Def.xml")


def gen(tmp_path, xml, *args):
    out = tmp_path / "out"
    code = main([str(xml), str(out), "--quiet", "--name", "c", *args])
    return code, (read_case(str(out / "c.h5")) if code == 0 else None)


def by_mkbound(case, k):
    mks = [b.mk for b in case.mk_blocks if b.type < 3 and b.mkbound == k]
    return (case.particles["type"] < 3) & np.isin(case.particles["mk"], mks)


def test_plane_auto_points_half_dp_beyond_each_wall(tmp_path):
    """Still-water tank (dp 0.02, h = sqrt(2) 0.02): bottom, left and right walls of 3
    layers; the plane of each mk is 0.5 dp beyond its particles, so the normals are
    0.01, 0.03, 0.05 m long (all < 2h = 0.0566) and point into the fluid."""
    code, case = gen(tmp_path, STILL)
    assert code == 0
    p, n = case.particles["pos"], case.particles["normal"]
    bot, left, right = (by_mkbound(case, k) for k in (0, 1, 2))
    np.testing.assert_allclose(n[bot][:, 2], -0.01 - p[bot][:, 2], atol=1e-7)
    assert not n[bot][:, :2].any()
    np.testing.assert_allclose(n[left][:, 0], -0.01 - p[left][:, 0], atol=1e-7)
    np.testing.assert_allclose(n[right][:, 0], 0.41 - p[right][:, 0], atol=1e-7)
    assert np.all(n[right][:, 0] < 0) and not n[case.particles["type"] == 3].any()
    assert sorted(np.unique(np.round(np.abs(n[bot][:, 2]).astype(float), 6))) == [0.01, 0.03, 0.05]


def test_poiseuille_example_normals_as_dualsphysics_50(tmp_path):
    """mdbc__02_Poiseuille (LR, dp 0.04, h 0.05): DualSPHysics 5.0.112's Run.out on the
    same XML says "404 of 1010 fixed or moving boundary particles without normal data":
    3 of the 5 layers of each wall are within 2h of the wall."""
    code, case = gen(tmp_path, os.path.join(EXAMPLES, "mdbc__02_Poiseuille",
                                            "CasePoiseuilleLR_Def.xml"))
    assert code == 0
    n = case.particles["normal"]
    b = case.particles["type"] < 3
    assert b.sum() == 1010 and int(np.sum(~np.any(n[b] != 0, axis=1))) == 404
    top = by_mkbound(case, 0)
    assert np.all(n[top][:, 2] <= 0) and np.all(np.abs(n[top][:, :2]) == 0)


def test_cylinder_normals_end_on_the_cylinder(tmp_path):
    """mdbc__05_FlowCylinder: <boundnormal_cylinder inside=true> (the cylinder, mkbound 0)
    and planes for the channel walls: every normal of the cylinder ends on its surface."""
    code, case = gen(tmp_path, os.path.join(EXAMPLES, "mdbc__05_FlowCylinder",
                                            "CaseFlowFrCylinder_Re200_Def.xml"), "--dp", "0.01")
    assert code == 0
    p, n = case.particles["pos"], case.particles["normal"]
    cyl = by_mkbound(case, 0)
    has = np.any(n != 0, axis=1) & cyl
    assert has.sum() > 50
    centre = p[cyl][:, [0, 2]].mean(axis=0)
    end = (p + n)[has][:, [0, 2]]
    r = np.linalg.norm(end - centre, axis=1)
    assert np.ptp(r) < 1e-3
    assert np.linalg.norm(n[has], axis=1).max() <= 2.0 * case.constants["h"] + 1e-6


def test_v54_norplane_and_clear(tmp_path):
    """<casedef><normals><norplane> (GenCase 5.4) gives what <boundnormal_plane> gives; a
    second operation with clear="false" keeps the normals it does not reach, the default
    clear="true" replaces them."""
    text = open(STILL).read()
    ini = text[text.index("<special>"):text.index("</special>") + len("</special>")]
    v54 = ini.replace("<special>", "").replace("</special>", "").replace(
        "<initialize>", "<normals>").replace("</initialize>", "</normals>").replace(
        "boundnormal_plane", "norplane")
    xml = tmp_path / "N_Def.xml"
    xml.write_text(text.replace(ini, "").replace("</casedef>", v54 + "</casedef>"))
    code, c54 = gen(tmp_path, xml)
    assert code == 0
    code, c50 = gen(tmp_path / "b", STILL)
    np.testing.assert_array_equal(c54.particles["normal"], c50.particles["normal"])
    extra = ('<norset mkbound="0" ><normal x="0" y="0" z="7" /></norset>'
             '<norplane mkbound="0"><point auto="true" /><normal x="0" y="0" z="1" />'
             '<maxdisth v="1" /><clear v="false" /></norplane>')
    xml.write_text(text.replace(ini, "").replace("</casedef>", v54.replace(
        "</normals>", extra + "</normals>") + "</casedef>"))
    code, c = gen(tmp_path / "c", xml)
    n, bot = c.particles["normal"], by_mkbound(c, 0)
    z = np.abs(n[bot][:, 2])
    assert set(np.round(z.astype(float), 6).tolist()) == {0.01, 7.0}        # within h: the plane; beyond: kept


@pytest.mark.parametrize("folder, xml, dp, ref", [
    ("mdbc__04_Dambreak", "CaseDamBreak3D_Def.xml", "0.1", "CaseDamBreak3D_dp0.1_normals.csv"),
    ("inletmesh__02_Complex", "CaseMeshdata_Def.xml", "0.2", "CaseMeshdata_dp0.2_normals.csv"),
])
def test_geometry_normals_as_gencase(tmp_path, folder, xml, dp, ref):
    """Normals from the shapes (<normals><geometryfile> v5.2, <norgeometry> v5.4): every
    boundary particle's normal as GenCase 5.0's normal data gives it (tests/data/dualsphysics/
    mdbc_geometry_normals/SOURCE.md), to float32 rounding."""
    code, case = gen(tmp_path, os.path.join(EXAMPLES, folder, xml), "--dp", dp)
    assert code == 0 and not case.constants.get("normals_missing")
    data = np.loadtxt(os.path.join(DATA, "mdbc_geometry_normals", ref), delimiter=",",
                      skiprows=2)
    p = case.particles
    order = np.argsort(p["idp"])
    idp = p["idp"][order]
    nb = int((p["type"] < 3).sum())
    assert nb == len(data) and np.array_equal(idp[:nb], data[:, 0])
    mine = np.asarray(p["normal"])[order][:nb]
    np.testing.assert_allclose(mine, data[:, 1:], atol=2e-7)
    assert np.all(np.any(mine != 0, axis=1))


def test_particle_normals_are_recorded_as_missing(tmp_path, capsys):
    """<norparts> (normals from the particles) is not computed: the case says so and
    sphsolver refuses Boundary=2 naming it."""
    text = open(STILL).read()
    a = text.index("</geometry>") + len("</geometry>")
    xml = tmp_path / "P_Def.xml"
    xml.write_text(text[:a] + '<normals><norparts mkbound="0" /></normals>' + text[a:])
    code, case = gen(tmp_path, xml)
    assert code == 0
    assert "norparts" in case.constants["normals_missing"]
    from sphsolver.cli import main as solver
    rc = solver([str(tmp_path / "out"), "--device", "cpu", "--quiet", "--tmax", "0.001"])
    err = capsys.readouterr().err
    assert rc == 2 and "norparts" in err and "--boundary 1" in err


@pytest.mark.parametrize("op, needle", [
    ('<boundnormal_plane mkbound="0"><point auto="true" /></boundnormal_plane>', "<normal>"),
    ('<boundnormal_plane mkbound="0"><normal x="0" y="0" z="0" /></boundnormal_plane>',
     "zero <normal>"),
    ('<boundnormal_plan mkbound="0" />', "boundnormal_plane"),
    ('<boundnormal_plane mkbound="0"><normal x="0" y="0" z="1" /><pont /></boundnormal_plane>',
     "point"),
])
def test_bad_normals_exit_2(tmp_path, capsys, op, needle):
    text = open(STILL).read()
    a = text.index("<initialize>") + len("<initialize>")
    b = text.index("</initialize>")
    xml = tmp_path / "B_Def.xml"
    xml.write_text(text[:a] + op + text[b:])
    code, _ = gen(tmp_path, xml)
    err = capsys.readouterr().err
    assert code == 2 and needle in err and "B_Def.xml" in err, err


def test_sphere_normals_end_on_the_sphere(tmp_path):
    """<boundnormal_sphere inside="true"> on the tank bottom (centre 0.49 m below x = 0.2):
    particles inside within 2h of the surface get the vector to it, the others none."""
    text = open(STILL).read()
    a = text.index("<initialize>") + len("<initialize>")
    b = text.index("</initialize>")
    op = ('<boundnormal_sphere mkbound="0"><center x="0.2" y="0" z="-0.5" /><radius v="0.49" />'
          '<inside v="true" /><maxdisth v="2" /></boundnormal_sphere>')
    xml = tmp_path / "S_Def.xml"
    xml.write_text(text[:a] + op + text[b:])
    code, case = gen(tmp_path, xml)
    assert code == 0
    p, n = case.particles["pos"], case.particles["normal"]
    c = np.array([0.2, 0.0, -0.5])
    bot = by_mkbound(case, 0)
    r = np.linalg.norm(p - c, axis=1)
    d = 0.49 - r
    expect = bot & (d > 0) & (d <= 2 * case.constants["h"])
    has = np.any(n != 0, axis=1)
    assert expect.sum() > 10 and np.array_equal(has, expect)
    np.testing.assert_allclose(np.linalg.norm(p[has] + n[has] - c, axis=1), 0.49, atol=1e-6)


@pytest.mark.parametrize("order, expected", [((0, 1), 0.0), ((1, 0), 0.01)])
def test_geometry_normal_under_two_parallel_shapes(order, expected):
    """Two shapes with the same normal (+z) over a particle, 0.02 m and 0.01 m above it, the
    projection inside both: the nearer one counts only where it comes first; where the
    deeper one comes first, the nearer one's u is already taken and no pair is at the
    smallest depth, so the normal is 0 (JNormalsMarrone's rule), not a mean over none."""
    from gencase.normals_geometry import geometry_normals
    tri = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]])
    shapes = np.array([tri + [0, 0, 0.02], tri + [0, 0, 0.01]])[list(order)]
    pos = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.015]])
    n = geometry_normals(pos, shapes, 0.04, 0.01)
    np.testing.assert_allclose(n[0], [0.0, 0.0, expected], atol=1e-15)
    np.testing.assert_allclose(n[1], [0.0, 0.0, 0.005], atol=1e-15)    # only the upper one
