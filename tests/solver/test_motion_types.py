"""Every movement of DualSPHysics's <motion> (GenCase_CaseTemplate.xml) moves its block exactly:
circular (mvcir, mvcirace, mvcirsinu, chained with the velocity carried over), file-driven
(mvrectfile with a time offset and past its last row, then a movement of negative duration,
made at once as DualSPHysics does, mvrotfile in radians, mvrotadvfile,
mvpathfile with and without movecenter) and nested objects (<obj> carrying an <objreal>
that moves on its own).  Positions at every part equal the closed forms below (written from
the template's definitions, independently of the solver) to 1e-9 m relative."""

import math

import numpy as np
import pytest

import casebuild as cb
from sphsolver.io import XmlNode, list_parts, read_part
from sphsolver.io.case import MkBlock

D2R = math.pi / 180


def X(tag, children=(), **attrib):
    return XmlNode(tag=tag, attrib={k: str(v) for k, v in attrib.items()}, children=list(children))


def P(tag, p):
    return X(tag, x=p[0], y=p[1], z=p[2])


def axis(p1, p2):
    return [P("axisp1", p1), P("axisp2", p2)]


def rot(u, th):
    """Rotation matrix by th about the unit vector u (Rodrigues)."""
    u = np.asarray(u, float) / np.linalg.norm(u)
    k = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + math.sin(th) * k + (1 - math.cos(th)) * k @ k


E = {"X": (1, 0, 0), "Y": (0, 1, 0), "Z": (0, 0, 1)}


def turn(p1, p2, th):
    """The rotation of a movement angle th about the axis p1 -> p2 in DualSPHysics's sense
    (clockwise seen from p2 towards p1; measured with DualSPHysics 5.4)."""
    return rot(np.subtract(p1, p2), th)


def euler(a, axes, intrinsic):
    """DualSPHysics 5.4's Euler rotation (measured): intrinsic false R1 R2 R3, true R3 R2 R1."""
    r = [rot(E[c], v) for c, v in zip(axes, a)]
    return r[2] @ r[1] @ r[0] if intrinsic else r[0] @ r[1] @ r[2]


A1, A2 = np.array([0.3, 0.0, 0.2]), np.array([0.3, 1.0, 0.2])     # an axis along y
REF = np.array([0.5, 0.0, 0.2])

# file time series (written next to the case; the solver reads them from the case's folder)
TF = np.linspace(0.5, 0.7, 9)                        # mvrectfile: times start at 0.5 s
XF = np.stack([TF, 0.2 * np.sin(6 * TF), 0 * TF, 0.1 * (TF - 0.5) ** 2], axis=1)
TR = np.linspace(0.0, 0.3, 7)
AR = 0.8 * np.sin(5 * TR)                            # mvrotfile [rad]
TA = np.linspace(0.0, 0.3, 13)
AA = np.stack([40 * TA, -25 * TA ** 2 * 10, 30 * np.sin(8 * TA)], axis=1)    # degrees
TP = np.linspace(0.0, 0.3, 7)
# translation until 0.15 s, rotation after it: movecenter false (translate, then turn about
# the fixed centre, step by step) then has the closed form c + R (x0 + D - c)
TT, TA2 = np.minimum(TP, 0.15), np.maximum(TP - 0.15, 0.0)
PP = np.stack([0.1 * TT, 0.05 * np.sin(4 * TT), 0.02 * TT, 60 * TA2 + 5, 20 * TA2,
               -45 * TA2 - 10], axis=1)


def write_files(folder):
    np.savetxt(folder / "rect.csv", XF, delimiter=",", header="time,x,unused,z")
    np.savetxt(folder / "rot.dat", np.stack([TR, AR], axis=1))
    np.savetxt(folder / "euler.txt", np.column_stack([TA, AA]))
    np.savetxt(folder / "path.txt", np.column_stack([TP, PP]), delimiter=";")


def motion_block():
    deg = dict(anglesunits="degrees")
    cir = X("objreal", [
        X("begin", mov=1, start=0.0),
        X("wait", id=1, duration=0.02, next=2),
        X("mvcir", [X("vel", ang=200), P("ref", REF)] + axis(A1, A2), id=2, duration=0.08,
          next=3, **deg),
        X("mvcirace", [X("ace", ang=-900)] + [P("ref", REF)] + axis(A1, A2), id=3,
          duration=0.08, next=4, **deg),
        X("mvcirsinu", [X("freq", v=4), X("ampl", v=25), X("phase", v=30), P("ref", REF)]
          + axis(A1, A2), id=4, duration=10, **deg)], ref=1)
    rectfile = X("objreal", [
        X("begin", mov=7, start=0.03),
        X("mvrectfile", [X("file", name="rect.csv", fields=4, fieldtime=0, fieldx=1, fieldz=3)],
          id=7, duration=0.25, next=8),
        X("mvrect", [X("vel", x=0, y=0, z=0.5)], id=8, duration=-0.1, next=9),
        X("mvrect", [X("vel", x=0, y=0, z=0.5)], id=9, duration=10)], ref=2)
    rotfile = X("objreal", [
        X("begin", mov=1, start=0.0),
        X("mvrotfile", [X("file", name="rot.dat")] + axis(A1, A2), id=1, duration=10,
          anglesunits="radians")], ref=3)
    advfile = X("objreal", [
        X("begin", mov=1, start=0.01),
        X("mvrotadvfile", [X("file", name="euler.txt", fields=4, fieldtime=0, fieldang1=1,
                             fieldang2=2, fieldang3=3), P("center", (0.3, 0.1, 0.2)),
                           X("intrinsic", value="true"), X("axes", value="ZYZ")],
          id=1, duration=10, **deg)], ref=4)
    paths = [X("objreal", [
        X("begin", mov=1, start=0.0),
        X("mvpathfile", [X("file", name="path.txt", fields=7, fieldtime=0, fieldx=1, fieldy=2,
                           fieldz=3, fieldang1=4, fieldang2=5, fieldang3=6),
                         P("center", (0.3, 0.0, 0.25)), X("movecenter", value=mc),
                         X("intrinsic", value="false"), X("axes", value="XYZ")],
          id=1, duration=10, **deg)], ref=ref) for ref, mc in ((5, "true"), (6, "false"))]
    nested = X("obj", [
        X("begin", mov=1, start=0.2),
        X("mvrot", [X("vel", ang=90)] + axis((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)), id=1,
          duration=10, **deg),
        X("objreal", [
            X("begin", mov=1, start=0.05),
            X("mvrect", [X("vel", x=0.3, y=0, z=0)], id=1, duration=0.1, next=2),
            X("mvrot", [X("vel", ang=-300)] + axis(A1, A2), id=2, duration=10, **deg)],
          ref=7)])
    return X("motion", [cir, rectfile, rotfile, advfile] + paths + [nested])


def expected(T):
    """{mkbound: x -> position at T} from the template's definitions."""
    def about(p, c, R):
        return c + (p - c) @ R.T

    def cir(p):
        # each movement circles its own ref point, from <ref> (DualSPHysics 5.4)
        w0 = 200 * D2R
        seg = [(0.02, 0.10, lambda s: w0 * s),
               (0.10, 0.18, lambda s: w0 * s - 0.5 * 900 * D2R * s * s),
               (0.18, 10.0, lambda s: 25 * D2R * (math.sin(2 * math.pi * 4 * s + 30 * D2R)
                                                  - math.sin(30 * D2R)))]
        for t0, t1, f in seg:
            if T > t0:
                p = p + A1 + turn(A1, A2, f(min(T, t1) - t0)) @ (REF - A1) - REF
        return p

    def rectfile(p):
        if T <= 0.03:
            return p
        tf = min(T, 0.28) - 0.03 + TF[0]
        d = np.array([np.interp(tf, TF, XF[:, 1]) - XF[0, 1], 0.0,
                      np.interp(tf, TF, XF[:, 3]) - XF[0, 3]])
        # a negative duration: the 0.1 s of movement 8 at once at 0.28 s, then movement 9
        return p + d + (np.array([0, 0, 0.05 + 0.5 * (T - 0.28)]) if T > 0.28 else 0)

    def rotfile(p):
        return about(p, A1, turn(A1, A2, np.interp(T, TR, AR) - AR[0]))

    def adv(p):
        tf = max(T - 0.01, 0.0)
        a = np.array([np.interp(tf, TA, AA[:, k]) for k in range(3)]) * D2R
        R = euler(a, "ZYZ", True) @ euler(AA[0] * D2R, "ZYZ", True).T
        return about(p, np.array([0.3, 0.1, 0.2]), R)

    def path(movecenter):
        def f(p):
            a = np.array([np.interp(T, TP, PP[:, k]) for k in (3, 4, 5)]) * D2R
            R = euler(a, "XYZ", False) @ euler(PP[0, 3:] * D2R, "XYZ", False).T
            d = np.array([np.interp(T, TP, PP[:, k]) - PP[0, k] for k in (0, 1, 2)])
            c = np.array([0.3, 0.0, 0.25])
            return c + d + (p - c) @ R.T if movecenter else c + (p + d - c) @ R.T
        return f

    def nested(p):
        # the child's translation (world axes) ends before the parent starts; from 0.2 s it
        # turns about its axis carried by the turning parent: x = A(t) O(t) x0
        own = p + np.array([0.3, 0, 0]) * min(max(T - 0.05, 0.0), 0.1)
        if T > 0.15:
            own = about(own, A1, turn(A1, A2, -300 * D2R * (T - 0.15)))
        return own @ turn((0, 0, 0), (0, 0, 1), 90 * D2R * max(T - 0.2, 0.0)).T

    return {1: cir, 2: rectfile, 3: rotfile, 4: adv, 5: path(True), 6: path(False), 7: nested}


def build_case(dp=0.05):
    blocks = [cb.nodes((0.25 + 0.4 * k, 0, 0.2), (0.3 + 0.4 * k, 0.05, 0.25), dp, 3)
              for k in range(7)]
    fluid = cb.nodes((3.0, 0, 0.05), (3.1, 0.1, 0.15), dp, 3)
    floor = cb.nodes((3.0, 0, 0.0), (3.1, 0.1, 0.0), dp, 3)
    ctes = cb.constants(3, dp, hswl=0.1, gravity=(0, 0, 0), speedsound=10.0)
    moving = np.concatenate(blocks)
    case = cb.make_case("motiontypes", ctes, floor, fluid, {"StepAlgorithm": 2},
                        moving=moving, blocks={"motion": motion_block()}, hydrostatic=False)
    nb = len(floor)
    mk = case.particles["mk"]
    mkb = [MkBlock(mk=10, type=0, begin=0, count=nb, mkbound=0)]
    start = nb
    for k, b in enumerate(blocks):
        mk[start:start + len(b)] = 11 + k
        mkb.append(MkBlock(mk=11 + k, type=1, begin=start, count=len(b), mkbound=k + 1))
        start += len(b)
    mkb.append(case.mk_blocks[-1])
    case.mk_blocks = mkb
    cb.set_domain(case, [-2.5, -2.5, -2.5], [4.0, 2.5, 2.5])
    return case


def test_every_movement_type_is_exact(tmp_path):
    write_files(tmp_path)
    case = build_case()
    assert cb.run_cli(case, tmp_path, "--tmax", "0.32", "--tout", "0.02") == 0
    p0 = case.particles["pos"]
    mkb = {b.mkbound: b for b in case.mk_blocks if b.type == 1}
    parts = list_parts(tmp_path)
    assert len(parts) >= 16
    moved = {}
    for path in parts:
        a, at = read_part(path)
        T = at["time"]
        f = expected(T)
        order = np.argsort(a["idp"])
        pos = a["pos"][order]
        for k, b in mkb.items():
            sel = slice(b.begin, b.begin + b.count)
            want = np.array([f[k](p) for p in p0[sel]])
            scale = max(1.0, np.abs(want).max())
            np.testing.assert_allclose(pos[sel], want, rtol=0, atol=1e-9 * scale,
                                       err_msg=f"mkbound {k} at t={T}")
            moved[k] = max(moved.get(k, 0.0), float(np.abs(pos[sel] - p0[sel]).max()))
    # every block really moved (a no-op implementation fails)
    assert min(moved.values()) > 0.01, moved


@pytest.mark.parametrize("content,where", [
    ("0 0\n0.1 x1\n", ":2:5:"),
    ("0 0\n0.1\n", ":2:"),
    ("# only a comment\n0 1\n", "rows"),
])
def test_bad_motion_file_exit_2(tmp_path, capsys, content, where):
    (tmp_path / "rot.dat").write_text(content)
    case = build_case()
    case.blocks["motion"] = X("motion", [X("objreal", [
        X("begin", mov=1, start=0),
        X("mvrotfile", [X("file", name="rot.dat")] + axis(A1, A2), id=1, duration=10)],
        ref=3)])
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01") == 2
    err = capsys.readouterr().err
    assert "rot.dat" in err and where in err, err


def test_missing_motion_file_exit_2(tmp_path, capsys):
    case = build_case()
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01") == 2
    err = capsys.readouterr().err
    assert "rect.csv" in err and "not found" in err, err


def test_restart_keeps_motion_and_acceleration_state(tmp_path):
    """--stable: a run restarted from its second part writes the same later parts, bit for
    bit, as the run without the restart (the objects' transforms are restored from the part;
    the accelerated fluid goes on with the same frame acceleration)."""
    a, b = tmp_path / "a", tmp_path / "b"
    for d in (a, b):
        d.mkdir()
        write_files(d)
    case = build_case()
    case.blocks["accinputs"] = X("accinputs", [X("accinput", [
        X("acccentre", x=3.05, y=0.05, z=0.1), X("globalgravity", value=1),
        X("acctimes", [X("timevalue", time=0, linx=1, angz=2), X("timevalue", time=1, linx=-1,
                                                                  angz=-2)])], mkfluid=0)])
    args = ["--tmax", "0.12", "--tout", "0.03", "--stable"]
    assert cb.run_cli(case, a, *args) == 0
    cb.write(case, b)
    assert cb.run_cli(case, b, *args, "--restart", str(a / "data" / "Part_0002.h5")) == 0
    pa = [read_part(p) for p in list_parts(a)]
    pb = [read_part(p) for p in list_parts(b)]
    assert len(pa) == 5 and len(pb) == 2
    for (xa, ta), (xb, tb) in zip(pa[3:], pb):
        assert ta["time"] == tb["time"] and ta["step"] == tb["step"]
        for k in xa:
            assert np.array_equal(xa[k], xb[k]), k
    fl = pa[-1][0]["type"] == 3
    assert np.abs(pa[-1][0]["vel"][fl][:, 0]).max() > 0.05      # the input moved the fluid
