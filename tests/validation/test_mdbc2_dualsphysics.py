"""mDBC SlipMode 2 (no-slip) and 3 (free slip) against DualSPHysics 5.4.355 on the same XML,
CPU.

``tests/data/dualsphysics/mdbc54`` (SOURCE.md): DualSPHysics 5.4 ran GenCase 5.0's particles
with the normals written into the case by ``add_boundnor.py``.  Still water with SlipMode 2
(pressure by depth and the wall gaps within 0.2 %: SlipMode 1 and 3 differ from it by 0.5-3 %
there) and the 2-D dam break with SlipMode 2 and 3 (front within 1 % of the distance
travelled; the two modes are 6 % apart at 0.3 s); the same dam break with NoPenetration
(every fluid particle within 0.05 mm of DualSPHysics's at 0.4 s, where 20 of them moved
more than 0.1 mm through the correction, one by 3.4 mm); a floating disc with normals; the
sloshing tank moved by mvrectsinu with SlipMode 2 and 3 (the force on its right wall within
0.2 % of its largest value, where the two modes differ by 0.8 %); a floating disc spun by
angularvelini (its rotation within 1e-4 rad: its normals turn with it); still water with the
Verlet step, SlipMode 2 and 3 (pressures and gaps within 0.1 %, boundary densities).
"""

import os

import numpy as np
import pytest

from sphsolver.io import list_parts, read_part

from test_mdbc_dualsphysics import dam_front, read_csv, run, still_metrics, wall_force

pytestmark = pytest.mark.validation

FOLDER = "mdbc54"


def test_still_water_no_slip(tmp_path):
    out, parts = run(tmp_path, FOLDER, "StillNoSlip_Def.xml", "--tmax", "0.3")
    assert "mDBC (SlipMode 2)" in open(out / "Run.out").read()
    mine = still_metrics(parts, 0.2, 0.3)
    head, ref = read_csv(os.path.join(FOLDER, "still_water_dualsphysics54.csv"))
    rows = {int(r[0]): dict(zip(head[1:], r[1:])) for r in ref}
    for k, v in rows[2].items():
        assert mine[k] == pytest.approx(v, rel=0.002), k
    # the comparison tells the modes apart: SlipMode 1 and 3 are off by more
    for other in (1, 3):
        assert max(abs(mine[k] / rows[other][k] - 1) for k in rows[2]) > 0.005, other


@pytest.mark.parametrize("xml, slip", [("DamNoSlip2D_Def.xml", 2), ("DamFreeSlip2D_Def.xml", 3)])
def test_dambreak_front(tmp_path, xml, slip):
    out, parts = run(tmp_path, FOLDER, xml, "--tmax", "0.3")
    assert f"mDBC (SlipMode {slip})" in open(out / "Run.out").read()
    mine = dict((round(t, 2), x) for t, x in dam_front(parts))
    _, ref = read_csv(os.path.join(FOLDER, xml.replace("_Def.xml", "_dualsphysics54.csv")))
    _, other = read_csv(os.path.join(FOLDER, "DamFreeSlip2D_dualsphysics54.csv" if slip == 2
                                      else "DamNoSlip2D_dualsphysics54.csv"))
    checked = 0
    for (t, x), (_, xo) in zip(ref, other):
        if t < 0.1 or t > 0.3 + 1e-6:
            continue
        assert 2.0 - mine[round(t, 2)] == pytest.approx(2.0 - x, rel=0.01), t
        checked += 1
    assert checked >= 10
    assert abs((2.0 - xo) / (2.0 - x) - 1) > 0.05       # at 0.3 s: the other mode's front


def test_dambreak_no_penetration_particles(tmp_path):
    out, parts = run(tmp_path, FOLDER, "DamNoPen2D_Def.xml", "--tmax", "0.4")
    assert "NoPenetration" in open(out / "Run.out").read()
    head, ref = read_csv(os.path.join(FOLDER, "DamNoPen2D_dualsphysics54_part20.csv"))
    a = parts[20]
    assert a["time"] == pytest.approx(0.400117626, abs=1e-6)
    order = np.argsort(a["idp"])
    idx = order[np.searchsorted(a["idp"][order], ref[:, 0].astype(np.int64))]
    mine = a["pos"][idx][:, [0, 2]]
    err = np.hypot(*(mine - ref[:, 1:3]).T)
    moved = np.hypot(*(ref[:, 3:5] - ref[:, 1:3]).T)
    print("largest distance to DualSPHysics's particle:", err.max())
    assert err.max() < 5e-5
    assert (moved > 1e-4).sum() >= 15 and moved.max() > 2e-3


def test_floating_disc_with_normals(tmp_path):
    """A floating disc (rhopbody 500) with mDBC normals (<boundnormal_cylinder>) dropped into
    the still-water tank, SlipMode 2: its centre follows DualSPHysics 5.4's within 1 % of the
    distance it sank by 0.2 s (within 1e-6 m here; SlipMode 1, FloatMdbc_Def.xml, too); the
    same disc without body normals sinks 11 % less."""
    col = 3
    out, parts = run(tmp_path, FOLDER, "FloatNoSlip_Def.xml", "--tmax", "0.2", "--tout", "0.01")
    assert "mDBC" in open(out / "Run.out").read()
    _, ref = read_csv(os.path.join(FOLDER, "FloatMdbc_dualsphysics54.csv"))
    assert len(parts) == len(ref) == 21
    for a, row in zip(parts, ref):
        body = (a["idp"] >= 219) & (a["idp"] < 256)
        assert a["time"] == pytest.approx(row[col - 1], abs=1e-5)
        sunk, sunk_ref = 0.32 - a["pos"][body, 2].mean(), 0.32 - row[col]
        assert sunk == pytest.approx(sunk_ref, rel=0.01, abs=1e-6), a["time"]
    assert (0.32 - ref[-1, 5]) < 0.9 * (0.32 - ref[-1, col])


def disc_motion(idp, pos, first, count, ref_angles=None):
    """(mean x, mean z [m], per-particle angle about that point [rad]) of the body particles
    ids [first, first + count); with ``ref_angles`` (part 0's), the mean rotation since then
    over the particles farther than 0.015 m from the mean point instead of the angles."""
    order = np.argsort(idp)
    sel = (idp[order] >= first) & (idp[order] < first + count)
    xz = pos[order][sel][:, [0, 2]].astype(np.float64)
    rel = xz - xz.mean(axis=0)
    ang = np.arctan2(rel[:, 1], rel[:, 0])
    if ref_angles is None:
        return xz.mean(axis=0), ang
    far = np.linalg.norm(rel, axis=1) > 0.015
    return xz.mean(axis=0), float(np.angle(np.exp(1j * (ang - ref_angles)))[far].mean())


def test_spun_floating_disc_turns_its_normals(tmp_path):
    """A submerged floating disc (FloatSpin_Def.xml: rhopbody 500, normals from
    <boundnormal_cylinder>, SlipMode 2) spun by <angularvelini> 8 rad/s: it turns 0.30 rad by
    0.2 s while the water slows it; its rotation follows DualSPHysics 5.4's within 1e-4 rad
    and its centre within 2e-6 m.  With normals that do not turn with the body the rotation is
    1.8e-3 rad off by 0.2 s, with the particles started at the rigid velocities (not at rest,
    as GenCase writes them) 6.4e-3 rad."""
    out, parts = run(tmp_path, FOLDER, "FloatSpin_Def.xml", "--tmax", "0.2", "--tout", "0.01")
    assert "mDBC (SlipMode 2)" in open(out / "Run.out").read()
    _, ref = read_csv(os.path.join(FOLDER, "FloatSpin_dualsphysics54.csv"))
    assert len(parts) == len(ref) == 21
    _, angles0 = disc_motion(parts[0]["idp"], parts[0]["pos"], 219, 37)
    for a, (t, cx, cz, turned) in zip(parts, ref):
        assert a["time"] == pytest.approx(t, abs=1e-5)
        centre, angle = disc_motion(a["idp"], a["pos"], 219, 37, angles0)
        np.testing.assert_allclose(centre, [cx, cz], rtol=0, atol=2e-6)
        assert angle == pytest.approx(turned, abs=1e-4), t
    assert ref[-1, 3] > 0.25


@pytest.mark.parametrize("xml, slip, other", [
    ("SloshNoSlip_Def.xml", 2, "SloshFreeSlip_dualsphysics54.csv"),
    ("SloshFreeSlip_Def.xml", 3, "SloshNoSlip_dualsphysics54.csv")])
def test_moving_tank_wall_force(tmp_path, xml, slip, other):
    """The sloshing tank of ``mdbc_sloshing_2d`` (walls moved by mvrectsinu) with SlipMode 2
    and 3: the force of the fluid on the right wall, part by part (every 0.02 s), within
    0.2 % of its largest value; the two modes differ by 0.8 % there, SlipMode 1 by 8 %."""
    out, parts = run(tmp_path, FOLDER, xml, "--tmax", "0.6", "--tout", "0.02")
    assert f"mDBC (SlipMode {slip})" in open(out / "Run.out").read()
    _, at = read_part(list_parts(out)[0])
    consts = {"h": at["h"], "mass_fluid": at["mass_fluid"], "mass_bound": at["mass_bound"],
              "cs0": at["cs0"], "visco": 0.05}
    mine = dict((round(t, 3), fx) for t, fx, _ in wall_force(parts, consts, 12))
    _, ref = read_csv(os.path.join(FOLDER, xml.replace("_Def.xml", "_dualsphysics54.csv")))
    _, ref_other = read_csv(os.path.join(FOLDER, other))
    keep = [i for i, t in enumerate(ref[:, 0]) if 0.01 < t <= 0.6 + 1e-6 and round(t, 3) in mine]
    assert len(keep) >= 25
    got = np.array([mine[round(ref[i, 0], 3)] for i in keep])
    scale = np.abs(ref[keep, 1]).max()
    assert scale > 200      # rho0 g H^2 / 2 = 196 N/m plus the sloshing
    assert np.abs(got - ref[keep, 1]).max() <= 0.002 * scale
    assert np.abs(got - ref_other[keep, 1]).max() > 0.005 * scale


@pytest.mark.parametrize("xml, slip", [("StillNoSlipVerlet_Def.xml", 2),
                                       ("StillFreeSlipVerlet_Def.xml", 3)])
def test_still_water_verlet(tmp_path, xml, slip):
    """The still-water tank with SlipMode 2 and 3 and the Verlet step (StepAlgorithm 1):
    pressure by depth and the wall gaps within 0.1 % of DualSPHysics 5.4's (the two modes are
    1.6 % apart at 0.20 m depth), the boundary particles' densities at the last part within
    0.006 kg/m^3 (the modes: up to 0.018 apart; up to 3.1 above rho0)."""
    out, parts = run(tmp_path, FOLDER, xml, "--tmax", "0.3")
    log = open(out / "Run.out").read()
    assert f"mDBC (SlipMode {slip})" in log and "Verlet" in log
    mine = still_metrics(parts, 0.2, 0.3)
    head, ref = read_csv(os.path.join(FOLDER, "still_water_verlet_dualsphysics54.csv"))
    rows = {int(r[0]): dict(zip(head[1:], r[1:])) for r in ref}
    for k, v in rows[slip].items():
        assert mine[k] == pytest.approx(v, rel=0.001), k
    other = rows[5 - slip]
    assert max(abs(mine[k] / other[k] - 1) for k in other) > 0.005
    _, rho = read_csv(os.path.join(FOLDER, "still_water_verlet_boundary_rho_dualsphysics54.csv"))
    last = parts[-1]
    order = np.argsort(last["idp"])
    bound = last["type"][order] < 2
    np.testing.assert_array_equal(last["idp"][order][bound], rho[:, 0])
    got = last["rho"][order][bound].astype(np.float64)
    col = 1 if slip == 2 else 2
    assert np.abs(got - rho[:, col]).max() <= 0.006
    assert np.abs(got - rho[:, 3 - col]).max() > 0.006
