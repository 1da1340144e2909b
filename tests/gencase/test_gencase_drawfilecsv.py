"""<drawfilecsv mode="bathymetry">: a CSV grid of heights (GenCase_Bathymetry.csv of the
v5.4 template) drawn as a surface with the rule of drawfilestl."""

import os
import shutil

import numpy as np
import pytest

from gencase import draw_files, shapes
from gencase.cli import generate, main

from xmlcase import case_xml

DUALSPHYSICS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                            "dualsphysics")   # copied reference files, see its SOURCE.md
TEMPLATE_CSV = os.path.join(DUALSPHYSICS, "xml_format", "GenCase_Bathymetry.csv")

CASE = case_xml("0.1", 'x="-0.5" y="@Y0@" z="-0.5"', 'x="7.5" y="@Y1@" z="3"', """\
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    @DRAW@
                    <setmkfluid mk="0" />
                    <drawbox><boxfill>solid</boxfill><point x="3" y="@Y0@" z="2.5" />
                        <size x="0.3" y="@YS@" z="0.3" /></drawbox>
""")


def case_file(tmp_path, draw, csv=None, dim=3, name="B_Def.xml"):
    y0, y1 = ("-0.5", "3.5") if dim == 3 else ("1", "1")
    text = CASE.replace("@DRAW@", draw).replace("@Y0@", y0).replace("@Y1@", y1)
    text = text.replace("@YS@", "0.3" if dim == 3 else "0")
    if csv is None:
        shutil.copy(TEMPLATE_CSV, tmp_path / "Bathymetry.csv")
    else:
        (tmp_path / "Bathymetry.csv").write_text(csv)
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def bound(case):
    return case.pos[case.type == 0]


def test_reads_the_template_csv():
    x, y, z = draw_files.read_bathymetry_csv(TEMPLATE_CSV)
    assert x.tolist() == [0, 1, 1.5, 3, 3.2, 3.5, 3.7, 4, 6, 6.5]
    assert y.tolist() == [0, 0.5, 1, 1.5, 2, 2.5, 3]
    assert z.shape == (7, 10) and z.max() == 2 and z[2, 4] == 2 and z[0, 4] == 1
    tris = draw_files.bathymetry_triangles(x, y, z)
    assert tris.shape == (2 * 6 * 9, 3, 3)
    # the triangles tile the x-y rectangle once
    e1, e2 = tris[:, 1, :2] - tris[:, 0, :2], tris[:, 2, :2] - tris[:, 0, :2]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    assert area.sum() == pytest.approx(6.5 * 3)


def test_template_terrain_is_a_closed_surface_near_the_heights(tmp_path):
    path = case_file(tmp_path, '<drawfilecsv file="Bathymetry.csv" mode="bathymetry" />')
    case = generate(path)
    b = bound(case)
    x, y, z = draw_files.read_bathymetry_csv(TEMPLATE_CSV)
    tris = draw_files.bathymetry_triangles(x, y, z)
    d = np.min([shapes.point_triangle_distance(b, t) for t in tris], axis=0)
    assert d.max() <= 0.6 * 0.1 * np.sqrt(3) + 1e-9
    # no hole: every lattice column over the grid has terrain nodes
    ix = np.rint((b[:, 0] + 0.5) / 0.1).astype(int)
    iy = np.rint((b[:, 1] + 0.5) / 0.1).astype(int)
    cols = set(zip(ix.tolist(), iy.tolist()))
    want = {(i, j) for i in range(5, 71) for j in range(5, 36)}
    assert want <= cols
    # the 2 m plateau (3.2 <= x <= 3.5, 1 <= y <= 2) is there
    top = b[(b[:, 2] > 1.95)]
    assert len(top) and np.all((top[:, 0] > 3.0) & (top[:, 0] < 3.7))


def test_flat_csv_equals_the_box_face(tmp_path):
    csv = "#flat\nY \\ X => Z;0;2;6.5\n0;0.3;0.3;0.3\n3;0.3;0.3;0.3\n"
    path = case_file(tmp_path, '<drawfilecsv file="Bathymetry.csv" mode="bathymetry" />', csv)
    a = bound(generate(path))
    path2 = case_file(tmp_path, '<drawbox><boxfill>top</boxfill><point x="0" y="0" z="0" />'
                      '<size x="6.5" y="3" z="0.3" /></drawbox>', csv, name="C_Def.xml")
    b = bound(generate(path2))
    key = lambda p: np.lexsort(np.rint(p / 0.01).T)
    assert len(a) == 66 * 31 and np.allclose(a[key(a)], b[key(b)])


def test_drawscale_and_drawmove(tmp_path):
    plain = bound(generate(case_file(
        tmp_path, '<drawfilecsv file="Bathymetry.csv" mode="bathymetry" />')))
    moved = bound(generate(case_file(
        tmp_path, '<drawfilecsv file="Bathymetry.csv" mode="bathymetry">'
        '<drawscale x="1" y="1" z="0.5" /><drawmove x="0.5" y="0" z="0.2" /></drawfilecsv>',
        name="M_Def.xml")))
    assert moved[:, 0].min() == pytest.approx(plain[:, 0].min() + 0.5)
    assert moved[:, 2].max() == pytest.approx(0.2 + 1.0, abs=0.061)


def test_two_d_case_draws_the_profile_in_its_plane(tmp_path):
    case = generate(case_file(tmp_path, '<drawfilecsv file="Bathymetry.csv" '
                              'mode="bathymetry" />', dim=2))
    assert case.dim == 2
    b = bound(case)
    assert np.all(b[:, 1] == 1.0)
    # at y = 1 the terrain reaches 2 m between x 3.2 and 3.5, and is 0 at x <= 1
    x, y, z = draw_files.read_bathymetry_csv(TEMPLATE_CSV)
    prof = np.c_[x, z[2]]                           # the row y = 1 of the grid
    P = b[:, [0, 2]]
    d = np.full(len(P), np.inf)
    for a, c in zip(prof[:-1], prof[1:]):
        e = c - a
        t = np.clip(((P - a) @ e) / (e @ e), 0, 1)
        d = np.minimum(d, np.linalg.norm(P - a - t[:, None] * e, axis=1))
    # within 0.6 dp of the profile whose vertices snapped to nodes (<= dp/sqrt(2) away)
    assert d.max() <= 0.06 + 0.0708
    assert b[:, 2].max() == pytest.approx(2.0)
    assert set(np.rint(b[:, 0] * 10).astype(int).tolist()) >= set(range(0, 66))


@pytest.mark.parametrize("draw, csv, needle", [
    ('<drawfilecsv file="Bathymetry.csv" />', None, "bathymetry"),
    ('<drawfilecsv file="Nope.csv" mode="bathymetry" />', None, "not found"),
    ('<drawfilecsv file="Bathymetry.csv" mode="bathymetry"><drawcenter x="1" y="1" z="0" />'
     "</drawfilecsv>", None, "drawcenter"),
    ('<drawfilecsv file="Bathymetry.csv" mode="bathymetry" />', "l;0;1\n0;0;0\n1;0\n",
     "Z values"),
    ('<drawfilecsv file="Bathymetry.csv" mode="bathymetry" />', "l;0;1\n0;0;a\n1;0;0\n",
     "not a row of numbers"),
    ('<drawfilecsv file="Bathymetry.csv" mode="bathymetry" />', "l;1;0\n0;0;0\n1;0;0\n",
     "increase"),
])
def test_bad_drawfilecsv(tmp_path, capsys, draw, csv, needle):
    path = case_file(tmp_path, draw, csv)
    code = main([path, str(tmp_path / "out"), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and "B_Def.xml" in err, err
    assert not os.path.exists(tmp_path / "out") or not os.listdir(tmp_path / "out")


def test_drawcenter_of_a_mesh_is_refused_not_ignored(tmp_path, capsys):
    path = case_file(tmp_path, '<drawfilestl file="x.stl"><drawcenter x="0" y="0" z="0" />'
                     "</drawfilestl>")
    # a one-triangle ASCII STL
    (tmp_path / "x.stl").write_text("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
                                    "endsolid s\n")
    code = main([path, str(tmp_path / "out"), "--quiet"])
    assert code == 2 and "drawcenter" in capsys.readouterr().err
