"""The movements' conventions are DualSPHysics's: four moving blocks (tests/data/dualsphysics/
moving_blocks, SOURCE.md there: mvrotadvfile then mvrect, mvpathfile, mvcir then mvcirsinu,
mvrot then mvrotfile) follow the closed forms below in DualSPHysics 5.4 (to its float32
positions) and in sphsolver, run on the same XML after gencase (to 1e-9 m relative).  The
closed forms fix the sense of rotation about axisp1 -> axisp2 (clockwise seen from axisp2),
DualSPHysics's Euler products, the file's time offset (rows from 0.2 s) and that each circle
starts from its own <ref>."""

import math
import os

import numpy as np

from gencase.cli import main as gencase_main
from sphsolver.cli import main as sphsolver_main
from sphsolver.io import list_parts, read_part

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "dualsphysics", "moving_blocks")
D2R = math.pi / 180
FIRST = 144             # idp of the first moving particle; 72 per block, mkbound 1..4


def rot(u, th):
    u = np.asarray(u, float) / np.linalg.norm(u)
    k = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + math.sin(th) * k + (1 - math.cos(th)) * k @ k


def turn(p1, p2, th):
    """A movement angle th about p1 -> p2: right-handed about p1 - p2."""
    return rot(np.subtract(p1, p2), th)


def euler(a, axes, intrinsic):
    r = [rot({"X": (1, 0, 0), "Y": (0, 1, 0), "Z": (0, 0, 1)}[c], v) for c, v in zip(axes, a)]
    return r[2] @ r[1] @ r[0] if intrinsic else r[0] @ r[1] @ r[2]


def tables():
    return [np.loadtxt(os.path.join(DATA, f)) for f in ("euler.dat", "path.dat", "rot.dat")]


def position(block, p, T, eu, pa, ro):
    """Where the particle at p (t = 0) of block 1..4 is at time T."""
    def about(q, c, R):
        return c + R @ (q - c)
    if block == 1:
        tf = min(max(T - 0.05, 0.0), 0.35)
        a = np.array([np.interp(tf, eu[:, 0], eu[:, k]) for k in (1, 2, 3)]) * D2R
        R = euler(a, "XYZ", False) @ euler(eu[0, 1:] * D2R, "XYZ", False).T
        return about(p, np.array([0.1, 0.2, 0.3]), R) + np.array([0, 0, 0.2 * max(T - 0.4, 0.0)])
    if block == 2:
        a = np.array([np.interp(T, pa[:, 0], pa[:, k]) for k in (4, 5, 6)]) * D2R
        R = euler(a, "ZYZ", True) @ euler(pa[0, 4:] * D2R, "ZYZ", True).T
        d = np.array([np.interp(T, pa[:, 0], pa[:, k]) - pa[0, k] for k in (1, 2, 3)])
        c = np.array([0.05, 0.02, 0.83])
        return c + d + R @ (p - c)
    if block == 3:
        c, ref, ax = np.array([0, 0, 1.2]), np.array([0.2, 0, 1.2]), ((0, -1, 1.2), (0, 1, 1.2))
        p = p + c + turn(*ax, 90 * D2R * min(T, 0.2)) @ (ref - c) - ref
        if T > 0.2:
            s = T - 0.2
            th = 20 * D2R * (math.sin(2 * math.pi * 2 * s + 10 * D2R) - math.sin(10 * D2R))
            p = p + c + turn(*ax, th) @ (ref - c) - ref
        return p
    q = turn((0, 0, 0), (0, 0, 1), 90 * D2R * min(T, 0.2)) @ p
    if T > 0.2:
        ang = np.interp(T - 0.2 + ro[0, 0], ro[:, 0], ro[:, 1]) - ro[0, 1]
        q = about(q, np.array([0.05, 0, 1.6]), turn((0.05, -1, 1.6), (0.05, 1, 1.6), ang))
    return q


def test_dualsphysics_positions_follow_the_closed_forms():
    ref = np.genfromtxt(os.path.join(DATA, "dualsphysics_positions.csv"), delimiter=",",
                        skip_header=1)
    eu, pa, ro = tables()
    t0 = ref[:, 0] == 0.0
    start = {int(r[1]): r[2:] for r in ref[t0]}
    assert len(start) == 24 and len(np.unique(ref[:, 0])) == 13
    for r in ref[~t0]:
        idp = int(r[1])
        want = position((idp - FIRST) // 72 + 1, start[idp], r[0], eu, pa, ro)
        np.testing.assert_allclose(r[2:], want, rtol=0, atol=3e-7, err_msg=f"idp {idp} t {r[0]}")


def test_sphsolver_blocks_follow_the_closed_forms(tmp_path):
    out = tmp_path / "out"
    assert gencase_main([os.path.join(DATA, "Blocks_Def.xml"), str(out), "--quiet"]) == 0
    assert sphsolver_main([str(out), "--device", "cpu", "--quiet", "--tout", "0.05"]) == 0
    eu, pa, ro = tables()
    parts = list_parts(out)
    a0, _ = read_part(parts[0])
    o0 = np.argsort(a0["idp"])
    p0 = a0["pos"][o0][FIRST:FIRST + 4 * 72]
    assert len(parts) == 13 and np.all(a0["type"][o0][FIRST:FIRST + 4 * 72] == 1)
    for path in parts[1:]:
        a, at = read_part(path)
        pos = a["pos"][np.argsort(a["idp"])][FIRST:FIRST + 4 * 72]
        want = np.array([position(k // 72 + 1, p, at["time"], eu, pa, ro)
                         for k, p in enumerate(p0)])
        np.testing.assert_allclose(pos, want, rtol=0, atol=2e-9, err_msg=f"t {at['time']}")
    assert np.abs(pos - p0).max() > 0.05


def test_nested_object_matches_dualsphysics(tmp_path):
    """An <objreal> inside a turning <obj>: its translation along the world x axis, then its
    turn about its own axis carried by the parent, as DualSPHysics 5.4 makes them (the result
    depends on the steps; both codes take the same ones here): positions within 1e-6 m."""
    out = tmp_path / "out"
    assert gencase_main([os.path.join(DATA, "Nested_Def.xml"), str(out), "--quiet"]) == 0
    assert sphsolver_main([str(out), "--device", "cpu", "--quiet", "--tout", "0.05"]) == 0
    ref = np.genfromtxt(os.path.join(DATA, "dualsphysics_nested_positions.csv"), delimiter=",",
                        skip_header=1)
    times = np.unique(ref[:, 0])
    parts = list_parts(out)
    assert len(parts) == len(times) == 9
    for path, t in zip(parts, times):
        a, at = read_part(path)
        assert abs(at["time"] - t) < 1e-6
        pos = a["pos"][np.argsort(a["idp"])]
        rows = ref[ref[:, 0] == t]
        np.testing.assert_allclose(pos[rows[:, 1].astype(int)], rows[:, 2:], rtol=0, atol=1e-6,
                                   err_msg=f"t {t}")
    assert np.abs(pos[144] - ref[ref[:, 0] == 0][0, 2:]).max() > 0.03      # it moved
