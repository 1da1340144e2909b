"""The output contract: case file, resolved XML, JSON summary, VTK."""

import json
import math
import os

import h5py
import meshio
import numpy as np

from gencase.cli import main
from sphsolver.io import read_case

DAMBREAK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases",
                        "dambreak", "CaseDambreak_Def.xml")
PROBES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "conformance")

KEYS = ("dim", "dp", "rho0", "gamma", "cs0", "B", "h", "coefh", "hswl", "gravity",
        "mass_fluid", "mass_bound", "cflnumber", "pointmin", "pointmax", "lattice_bound",
        "lattice_fluid", "source_xml", "source_sha256", "speedsystem", "coefsound")


def test_dambreak_case_file(tmp_path):
    assert main([DAMBREAK, str(tmp_path), "--quiet", "--vtk", "--dp", "0.02"]) == 0
    case = read_case(tmp_path / "CaseDambreak.h5")
    for k in KEYS:
        assert k in case.constants, k
    c = case.constants
    assert c["dim"] == 3 and c["dp"] == 0.02
    assert math.isclose(c["h"], c["coefh"] * math.sqrt(3) * 0.02)
    assert math.isclose(c["B"], c["cs0"] ** 2 * c["rho0"] / c["gamma"])
    p = case.particles
    n = len(p["idp"])
    assert np.array_equal(p["idp"], np.arange(n))
    # idp order: fixed, moving, floating, fluid; blocks by mk
    assert np.all(np.diff(p["type"].astype(int)) >= 0)
    assert sum(b.count for b in case.mk_blocks) == n
    for b in case.mk_blocks:
        assert np.all(p["mk"][b.begin:b.begin + b.count] == b.mk)
    fluid = p["type"] == 3
    assert p["rho"][fluid].min() == np.float32(c["rho0"]) and p["rho"][fluid].max() > c["rho0"]
    assert case.parameters["TimeMax"] == 1.5 or "TimeMax" in case.parameters
    summary = json.loads((tmp_path / "CaseDambreak.json").read_text())
    assert summary["np"] == n
    assert summary["counts"]["fluid"] == int(fluid.sum())
    assert (tmp_path / "CaseDambreak.xml").read_text().startswith("<?xml")
    mesh = meshio.read(tmp_path / "CaseDambreak.vtk")
    assert len(mesh.points) == n
    assert np.allclose(mesh.points, p["pos"])
    assert np.array_equal(np.ravel(mesh.point_data["mk"]), p["mk"].astype(np.int32))


def test_blocks_special_motion_floatings(tmp_path):
    probe = os.path.join(PROBES, "39_floating", "case.xml")
    assert main([probe, str(tmp_path), "--name", "case", "--quiet"]) == 0
    case = read_case(tmp_path / "case.h5")
    fl = case.blocks["floatings"]
    assert [f.tag for f in fl.children] == ["floating", "floating"]
    f0 = fl.children[0]
    assert math.isclose(float(f0.attrib["computed_massbody"]), 0.864, rel_tol=1e-9)
    centre = [float(v) for v in f0.attrib["computed_center"].split()]
    assert np.allclose(centre, [0.26, 0.2, 0.26])
    inertia = np.array([float(v) for v in f0.attrib["computed_inertia"].split()]).reshape(3, 3)
    assert np.allclose(inertia, np.diag([0.002016] * 3), atol=1e-12)
    probe = os.path.join(PROBES, "40_inout_channel", "case.xml")
    assert main([probe, str(tmp_path / "b"), "--name", "case", "--quiet"]) == 0
    case = read_case(tmp_path / "b" / "case.h5")
    assert "inout" in case.blocks
    assert case.blocks["inout"].line > 0
    probe = os.path.join(PROBES, "38_motion", "case.xml")
    assert main([probe, str(tmp_path / "c"), "--name", "case", "--quiet"]) == 0
    case = read_case(tmp_path / "c" / "case.h5")
    assert [o.tag for o in case.blocks["motion"].children][:1] == ["objreal"]
    with h5py.File(tmp_path / "c" / "case.h5") as f:
        assert "constants" in f and "h" in f["constants"].attrs


def test_dp_option_changes_resolution(tmp_path):
    assert main([DAMBREAK, str(tmp_path / "a"), "--quiet", "--dp", "0.04", "--json"]) == 0
    assert main([DAMBREAK, str(tmp_path / "b"), "--quiet", "--dp", "0.02"]) == 0
    a = json.loads((tmp_path / "a" / "CaseDambreak.json").read_text())
    b = json.loads((tmp_path / "b" / "CaseDambreak.json").read_text())
    assert 5 < b["np"] / a["np"] < 10


def test_vtk_and_ply_meshes_give_the_stl_particles(tmp_path):
    """drawfilevtk / drawfileply read through meshio give the same particles as the STL."""
    import meshio
    from gencase.meshes import read_triangles
    probe = os.path.join(PROBES, "20_filestl")
    tris = read_triangles(os.path.join(probe, "octahedron.stl"))
    pts, inv = np.unique(tris.reshape(-1, 3), axis=0, return_inverse=True)
    cells = [("triangle", inv.reshape(-1, 3))]
    text = open(os.path.join(probe, "case.xml")).read()
    results = {}
    for ext, tag in (("stl", "drawfilestl"), ("vtk", "drawfilevtk"), ("ply", "drawfileply")):
        d = tmp_path / ext
        d.mkdir()
        if ext != "stl":
            meshio.write_points_cells(str(d / f"octahedron.{ext}"), pts, cells)
        else:
            (d / "octahedron.stl").write_bytes(open(os.path.join(probe, "octahedron.stl"), "rb").read())
        xml = text.replace('drawfilestl file="octahedron.stl"', f'{tag} file="octahedron.{ext}"')
        xml = xml.replace("</drawfilestl>", f"</{tag}>")
        (d / "case.xml").write_text(xml)
        assert main([str(d / "case.xml"), str(d / "out"), "--quiet"]) == 0
        case = read_case(d / "out" / "case.h5")
        order = np.lexsort(case.particles["pos"].T)
        results[ext] = (case.particles["pos"][order], case.particles["mk"][order])
    for ext in ("vtk", "ply"):
        assert np.array_equal(results[ext][1], results["stl"][1])
        assert np.allclose(results[ext][0], results["stl"][0])


def test_shapeout_writes_the_actual_shapes(tmp_path):
    """<shapeout file="hdp"> after boxes drawn with drawpoints="0": a VTK surface of the
    actual box faces, named as GenCase does (NAME_hdp_Actual.vtk), particles unaffected."""
    import meshio
    probe = os.path.join(PROBES, "42_setactive_resetdraw", "case.xml")
    assert main([probe, str(tmp_path), "--name", "case", "--quiet"]) == 0
    mesh = meshio.read(tmp_path / "case_hdp_Actual.vtk")
    tri = mesh.cells_dict["triangle"]
    assert len(tri) == 12                      # one box, boxfill all: 6 faces x 2
    assert np.allclose(mesh.points.min(0), [0, 0, 0])
    assert np.allclose(mesh.points.max(0), [0.5, 0.3, 0.3])


def _cube_stl(path, lo, hi):
    """An ASCII STL of the box lo..hi (12 triangles)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    c = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                  for z in (lo[2], hi[2])])
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    lines = ["solid cube"]
    for q in quads:
        for tri in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
            lines += ["facet normal 0 0 0", "outer loop"]
            lines += [f"vertex {c[i][0]} {c[i][1]} {c[i][2]}" for i in tri]
            lines += ["endloop", "endfacet"]
    lines.append("endsolid cube")
    path.write_text("\n".join(lines) + "\n")


def test_stl_autofill_fills_the_inside(tmp_path):
    """drawfilestl autofill: every node inside the closed mesh is drawn (ray parity), none
    farther than the surface layer outside it."""
    from gencase.cli import generate
    _cube_stl(tmp_path / "cube.stl", [0.1, 0.1, 0.1], [0.6, 0.4, 0.4])
    text = open(os.path.join(PROBES, "20_filestl", "case.xml")).read()
    start = text.index("<setmkbound mk=\"0\" />")
    end = text.index("</mainlist>")
    body = ('<setmkbound mk="0" /><drawfilestl file="cube.stl" autofill="true" />'
            '<setmkfluid mk="0" /><drawpoint x="0.9" y="0.4" z="0.5" />')
    (tmp_path / "case.xml").write_text(text[:start] + body + text[end:])
    case = generate(str(tmp_path / "case.xml"))
    p = case.pos[case.mk == 10]
    dp = case.dp
    k = np.rint((p - case.pmin) / dp).astype(int)
    got = set(map(tuple, k))
    # nodes strictly inside the cube
    lo = np.ceil((np.array([0.1, 0.1, 0.1]) - case.pmin) / dp + 1e-9).astype(int)
    hi = np.floor((np.array([0.6, 0.4, 0.4]) - case.pmin) / dp - 1e-9).astype(int)
    inner = {(i, j, l) for i in range(lo[0], hi[0] + 1) for j in range(lo[1], hi[1] + 1)
             for l in range(lo[2], hi[2] + 1)}
    assert inner <= got
    assert np.all(p >= np.array([0.1, 0.1, 0.1]) - 0.6 * dp - 1e-12)
    assert np.all(p <= np.array([0.6, 0.4, 0.4]) + 0.6 * dp + 1e-12)


def test_gencase_style_invocation(tmp_path):
    """DualSPHysics scripts call 'GenCase Case_Def out/Case -save:all': the XML without its
    extension and the -save option are accepted."""
    stem = DAMBREAK[:-4]
    assert main([stem, str(tmp_path), "-save:all", "--dp", "0.04", "--quiet"]) == 0
    assert (tmp_path / "CaseDambreak.h5").exists()
