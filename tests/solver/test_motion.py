"""Moving boundaries follow <motion> exactly: rectilinear, accelerated, rotation, accelerated
rotation, sinusoidal translation and rotation, in one chain (GenCase_CaseTemplate.xml)."""

import math

import numpy as np
import pytest

import casebuild as cb
from sphsolver.io import XmlNode, list_parts, read_part

AX1, AX2 = np.array([0.5, -1.0, 0.5]), np.array([0.5, 1.0, 0.5])


def X(tag, children=(), **attrib):
    return XmlNode(tag=tag, attrib={k: str(v) for k, v in attrib.items()}, children=list(children))


def motion_block():
    axis = [X("axisp1", x=AX1[0], y=AX1[1], z=AX1[2]), X("axisp2", x=AX2[0], y=AX2[1], z=AX2[2])]
    return X("motion", [X("objreal", [
        X("begin", mov=1, start=0.005),
        X("mvrect", [X("vel", x=1, y=0, z=0.5)], id=1, duration=0.01, next=2),
        X("mvrectace", [X("ace", x=10, y=0, z=0)], id=2, duration=0.01, next=3),
        X("mvrot", [X("vel", ang=900)] + axis, id=3, duration=0.01, next=4, anglesunits="degrees"),
        X("mvrotace", [X("ace", ang=1000), X("velini", ang=100)] + axis, id=4, duration=0.01,
          next=5, anglesunits="degrees"),
        X("mvrectsinu", [X("freq", x=20, y=0, z=0), X("ampl", x=0.01, y=0, z=0),
                         X("phase", x=90, y=0, z=0)], id=5, duration=0.01, next=6,
          anglesunits="degrees"),
        X("mvrotsinu", [X("freq", v=10), X("ampl", v=30), X("phase", v=0)] + axis, id=6,
          duration=10, anglesunits="degrees"),
    ], ref=1)])


def rot(p, th):
    """p turned by the movement angle th about AX1 -> AX2: DualSPHysics turns clockwise seen
    from AX2 towards AX1 (right-handed about AX1 - AX2)."""
    u = (AX1 - AX2) / np.linalg.norm(AX2 - AX1)
    r = p - AX1
    return AX1 + r * math.cos(th) + np.cross(u, r) * math.sin(th) + u * (u @ r) * (1 - math.cos(th))


def analytic(p, T):
    """Position and velocity at time T (host closed forms of each movement)."""
    d2r = math.pi / 180
    segs = [
        (0.005, 0.015, "lin", lambda s: np.array([1.0, 0, 0.5]) * s, lambda s: np.array([1.0, 0, 0.5])),
        (0.015, 0.025, "lin", lambda s: np.array([1.0, 0, 0.5]) * s + 0.5 * np.array([10.0, 0, 0]) * s * s,
         lambda s: np.array([1.0, 0, 0.5]) + np.array([10.0, 0, 0]) * s),
        (0.025, 0.035, "rot", lambda s: 900 * d2r * s, lambda s: 900 * d2r),
        (0.035, 0.045, "rot", lambda s: 100 * d2r * s + 0.5 * 1000 * d2r * s * s,
         lambda s: 100 * d2r + 1000 * d2r * s),
        (0.045, 0.055, "lin", lambda s: np.array([0.01 * math.sin(2 * math.pi * 20 * s + math.pi / 2), 0, 0]),
         lambda s: np.array([0.01 * 2 * math.pi * 20 * math.cos(2 * math.pi * 20 * s + math.pi / 2), 0, 0])),
        (0.055, math.inf, "rot", lambda s: 30 * d2r * math.sin(2 * math.pi * 10 * s),
         lambda s: 30 * d2r * 2 * math.pi * 10 * math.cos(2 * math.pi * 10 * s)),
    ]
    v = np.zeros(3)
    for t0, t1, kind, f, df in segs:
        if T <= t0:
            break
        te = min(T, t1)
        if kind == "lin":
            p = p + f(te - t0) - f(0.0)
        else:
            p = rot(p, f(te - t0) - f(0.0))
        if t0 <= T < t1:
            if kind == "lin":
                v = df(T - t0)
            else:
                u = (AX1 - AX2) / np.linalg.norm(AX2 - AX1)
                v = np.cross(u * df(T - t0), p - AX1)
    return p, v


def test_motion_chain_is_exact(tmp_path):
    dp = 0.01
    moving = cb.nodes((0.45, 0, 0.45), (0.55, 0, 0.55), dp, 2)
    fluid = cb.nodes((0.0, 0, 0.9), (0.05, 0, 0.95), dp, 2)
    floor = cb.nodes((0.0, 0, 0.85), (0.1, 0, 0.85), dp, 2)
    ctes = cb.constants(2, dp, hswl=0.1, gravity=(0, 0, 0), speedsound=10.0)
    case = cb.make_case("motion", ctes, floor, fluid, {"StepAlgorithm": 2}, moving=moving,
                        blocks={"motion": motion_block()}, hydrostatic=False)
    cb.set_domain(case, [-0.5, -0.1, -0.5], [1.5, 0.1, 1.5])
    assert cb.run_cli(case, tmp_path, "--tmax", "0.07", "--tout", "0.004") == 0
    mv = case.particles["type"] == 1
    p0 = case.particles["pos"][mv]
    checked = 0
    for path in list_parts(tmp_path):
        a, at = read_part(path)
        sel = a["type"] == 1
        assert np.array_equal(a["idp"][sel], case.particles["idp"][mv])
        for k in range(len(p0)):
            pe, ve = analytic(p0[k], at["time"])
            np.testing.assert_allclose(a["pos"][sel][k], pe, atol=1e-9)
            np.testing.assert_allclose(a["vel"][sel][k], ve, rtol=1e-5, atol=1e-5)
        checked += 1
    assert checked >= 15
    # it really moved: rectilinear part alone is 1 cm, rotations swing it round
    assert np.abs(a["pos"][sel] - p0).max() > 0.02


@pytest.mark.parametrize("move,text", [
    (X("mvspin", id=1, duration=1), "mvspin"),
    (X("mvrect", [X("velocity", x=1)], id=1, duration=1), "<mvrect><velocity>"),
])
def test_unknown_movement_exit_2(tmp_path, capsys, move, text):
    case = cb.dambreak_val2d(dp=0.05)
    case.blocks["motion"] = X("motion", [X("objreal", [X("begin", mov=1, start=0), move],
                                           ref=0)])
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01") == 2
    assert text in capsys.readouterr().err
