"""<drawfilevtm>: the surfaces of a VTK multiblock file (.vtm of .vtp PolyData), each
drawn as <drawfilestl> draws the same triangles; <onlysurfaces> selects and numbers them."""

import numpy as np
import pytest

from gencase.cli import main

from test_gencase_bad_input import assert_bad
from test_gencase_commands import HEAD, TAIL, run, same

FLUIDCOUNT = 9
# three boxes apart from each other (dp 0.05): corners on nodes
BOXES = {"Left": ((0.0, 0.0, 0.0), (0.2, 0.3, 0.2)),
         "Middle": ((0.35, 0.1, 0.1), (0.55, 0.4, 0.4)),
         "Right": ((0.7, 0.0, 0.2), (0.9, 0.25, 0.5))}
NAMES = list(BOXES)


def box_triangles(lo, hi):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    c = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [hi[0], hi[1], lo[2]],
                  [lo[0], hi[1], lo[2]], [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]],
                  [hi[0], hi[1], hi[2]], [lo[0], hi[1], hi[2]]])
    f = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6),
         (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    return c, np.array(f)


def write_vtp(path, pts, faces):
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    p = vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(pts, dtype=np.float64), deep=True))
    faces = np.asarray(faces, dtype=np.int64)
    n = faces.shape[1]
    offsets = np.arange(0, (len(faces) + 1) * n, n, dtype=np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(faces.ravel().copy(), deep=True))
    pd = vtkPolyData()
    pd.SetPoints(p)
    pd.SetPolys(cells)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(str(path))
    w.SetInputData(pd)
    assert w.Write() == 1


def write_stl(path, pts, faces):
    lines = ["solid s"]
    for f in faces:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += [f"vertex {x:.17g} {y:.17g} {z:.17g}" for x, y, z in pts[list(f)]]
        lines += ["endloop", "endfacet"]
    path.write_text("\n".join(lines + ["endsolid s"]) + "\n")


@pytest.fixture
def files(tmp_path):
    sets = []
    (tmp_path / "surf").mkdir()
    for k, name in enumerate(NAMES):
        pts, faces = box_triangles(*BOXES[name])
        write_vtp(tmp_path / "surf" / f"s{k}.vtp", pts, faces)
        write_stl(tmp_path / f"{name}.stl", pts, faces)
        sets.append(f'<DataSet index="{k}" name="{name}" file="surf/s{k}.vtp" />')
    (tmp_path / "S.vtm").write_text(
        '<?xml version="1.0"?>\n<VTKFile type="vtkMultiBlockDataSet" version="1.0">\n'
        "<vtkMultiBlockDataSet>\n" + "\n".join(sets) + "\n</vtkMultiBlockDataSet>\n"
        "</VTKFile>\n")
    return tmp_path


def shell(name):
    lo, hi = np.asarray(BOXES[name][0]), np.asarray(BOXES[name][1])
    n = np.rint((hi - lo) / 0.05).astype(int) + 1
    return int(np.prod(n) - np.prod(n - 2))


def test_all_surfaces_with_the_current_mk(files):
    a = run(files, '<setmkbound mk="2" /><drawfilevtm file="S.vtm" />', "a")
    b = run(files, '<setmkbound mk="2" />' + "".join(
        f'<drawfilestl file="{n}.stl" />' for n in NAMES), "b")
    assert same(a, b)
    assert len(a[0]) == sum(shell(n) for n in NAMES)      # the closed shells of the boxes
    assert set(a[1].tolist()) == {2 + FLUIDCOUNT + 1}


def test_vtp_file_is_drawn_as_the_stl(files):
    a = run(files, '<setmkbound mk="0" /><drawfilevtk file="surf/s1.vtp"><drawmove x="0.05" '
            'y="0" z="0" /></drawfilevtk>', "a")
    b = run(files, '<setmkbound mk="0" /><drawfilestl file="Middle.stl"><drawmove x="0.05" '
            'y="0" z="0" /></drawfilestl>', "b")
    assert same(a, b) and len(a[0]) == shell("Middle")


def test_onlysurfaces_by_index_with_mkbound_per_surface(files):
    a = run(files, '<setmkfluid mk="0" /><drawfilevtm file="S.vtm"><onlysurfaces '
            'index="0,2" mkbound="3-4" /></drawfilevtm>', "a")
    b = run(files, '<setmkbound mk="3" /><drawfilestl file="Left.stl" /><setmkbound mk="4" />'
            '<drawfilestl file="Right.stl" />', "b")
    assert same(a, b)
    assert len(a[0]) == shell("Left") + shell("Right")       # the middle box is not drawn
    # the current mk (fluid 0) is kept for what follows
    c = run(files, '<setmkfluid mk="0" /><drawfilevtm file="S.vtm"><onlysurfaces index="0" '
            'mkbound="3" /></drawfilevtm><drawfilestl file="Middle.stl" />', "c")
    assert set(c[1].tolist()) == {1, 3 + FLUIDCOUNT + 1}


def test_onlysurfaces_by_name_mixed_with_the_current_mk(files):
    a = run(files, '<setmkbound mk="5" /><drawfilevtm file="S.vtm"><onlysurfaces '
            'name="Right" mkfluid="2" /><onlysurfaces name="Left" /></drawfilevtm>', "a")
    b = run(files, '<setmkbound mk="5" /><drawfilestl file="Left.stl" /><setmkfluid mk="2" />'
            '<drawfilestl file="Right.stl" />', "b")
    assert same(a, b)


def test_later_surface_of_the_file_overwrites_at_shared_nodes(tmp_path):
    # two coincident squares (z = 0.2) of different mk: the second of the file wins
    sq = np.array([[0, 0, 0.2], [0.3, 0, 0.2], [0.3, 0.3, 0.2], [0, 0.3, 0.2]])
    for k in range(2):
        write_vtp(tmp_path / f"q{k}.vtp", sq, [(0, 1, 2, 3)])
    (tmp_path / "Q.vtm").write_text(
        '<VTKFile type="vtkMultiBlockDataSet"><vtkMultiBlockDataSet>'
        '<DataSet index="0" file="q0.vtp" /><DataSet index="1" file="q1.vtp" />'
        "</vtkMultiBlockDataSet></VTKFile>")
    a = run(tmp_path, '<drawfilevtm file="Q.vtm"><onlysurfaces index="1" mkbound="7" />'
            '<onlysurfaces index="0" mkbound="6" /></drawfilevtm>', "a")
    assert len(a[0]) == 7 * 7 and set(a[1].tolist()) == {7 + FLUIDCOUNT + 1}


@pytest.mark.parametrize("only,needle", [
    ('<onlysurfaces name="Centre" />', "no surface named 'Centre'"),
    ('<onlysurfaces index="0-2" mkbound="3,4" />', "2 mkbound numbers for 3 surfaces"),
    ('<onlysurfaces index="3" />', "surface 3 is not in"),
    ('<onlysurfaces index="0" /><onlysurfaces name="Left" />', "selected twice"),
    ('<onlysurfaces index="1" mkbound="240" />', "boundcount=240"),
    ('<onlysurfaces index="1-x" />', "'1-x' is not a number or a range"),
    ('<onlysurfaces index="0,1-" />', "'1-' is not a number or a range"),
    ('<onlysurfaces index="2-1" />', "'2-1' is not a number or a range"),
])
def test_bad_onlysurfaces(files, capsys, only, needle):
    xml = files / "Bad_Def.xml"
    xml.write_text(HEAD + f'<setmkbound mk="0" /><drawfilevtm file="S.vtm">{only}'
                   "</drawfilevtm>" + TAIL)
    out = files / "out"
    code = main([str(xml), str(out), "--quiet"])
    assert_bad(code, capsys.readouterr().err, out, str(xml), needle)


def test_missing_vtm(tmp_path, capsys):
    xml = tmp_path / "Bad_Def.xml"
    xml.write_text(HEAD + '<drawfilevtm file="None.vtm" />' + TAIL)
    out = tmp_path / "out"
    code = main([str(xml), str(out), "--quiet"])
    assert_bad(code, capsys.readouterr().err, out, str(xml), "None.vtm", "not found")
