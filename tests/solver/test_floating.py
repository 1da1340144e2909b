"""Floating rigid bodies (solver/physics/floating.py): free fall (DualSPHysics's discrete
solution, exactly), torque-free rotation (angular momentum and the rigid rotation), total
momentum of fluid + body, restart continuity, Archimedes (validation), input errors."""


import numpy as np
import pytest

import casebuild as cb
from sphsolver.errors import InputError
from sphsolver.io import CaseData, MkBlock, XmlNode, list_parts, read_part
from sphsolver.run import Simulation, resolved_parameters


def body_case(dp=0.02, body_lo=(0.24, 0.0, 0.28), body_n=(6, 6), rhob=500.0, tank=(0.6, 0.3),
              fluid=True, walls=True, speedsound=15.0, gravity=(0.0, 0.0, -9.81), params=None,
              floating_attrib=None, floating_children=(), fluid_vel=None, domain=None):
    """2-D: a tank (``walls``: 2 layers, W x 2D) with still water W x D (``fluid``) and a
    square body of body_n particles (type 2, mkbound 1, density ``rhob``) at body_lo."""
    W, D = tank
    fl = cb.nodes((dp, 0, dp), (W - dp, 0, D), dp, 2) if fluid else np.zeros((0, 3))
    bound = np.zeros((0, 3))
    if walls:
        b = []
        for k in range(2):
            b.append(cb.nodes((-k * dp, 0, -k * dp), (W + k * dp, 0, -k * dp), dp, 2))
            b.append(cb.nodes((-k * dp, 0, -k * dp + dp), (-k * dp, 0, 2 * D), dp, 2))
            b.append(cb.nodes((W + k * dp, 0, -k * dp + dp), (W + k * dp, 0, 2 * D), dp, 2))
        bound = np.unique(np.round(np.concatenate(b) / dp).astype(np.int64), axis=0) * dp
    hi = (body_lo[0] + (body_n[0] - 1) * dp, 0, body_lo[2] + (body_n[1] - 1) * dp)
    body = cb.nodes(body_lo, hi, dp, 2)
    if len(fl):
        kb = set(map(tuple, np.round(body / dp).astype(np.int64)))
        fl = fl[[tuple(k) not in kb for k in np.round(fl / dp).astype(np.int64)]]
    ctes = cb.constants(2, dp, D - dp, coefh=1.0, speedsound=speedsound, gravity=gravity)
    pos = np.concatenate([bound, body, fl])
    nb, nf, nw = len(bound), len(body), len(fl)
    types = np.concatenate([np.zeros(nb), np.full(nf, 2), np.full(nw, 3)]).astype(np.uint8)
    mk = np.concatenate([np.full(nb, 10), np.full(nf, 11), np.full(nw, 1)]).astype(np.uint16)
    rho = np.full(len(pos), ctes["rho0"], np.float32)
    if nw and gravity[2]:
        rho[nb + nf:] = cb.hydrostatic_rho(fl, ctes, dp)
    vel = np.zeros((len(pos), 3), np.float32)
    if fluid_vel is not None:
        vel[nb + nf:] = fluid_vel
    ctes = dict(ctes, pointmin=pos.min(0).tolist(), pointmax=pos.max(0).tolist())
    blocks = [MkBlock(mk=10, type=0, begin=0, count=nb, mkbound=0),
              MkBlock(mk=11, type=2, begin=nb, count=nf, mkbound=1),
              MkBlock(mk=1, type=3, begin=nb + nf, count=nw, mkfluid=0)]
    attrib = {"mkbound": "1", "rhopbody": repr(float(rhob))}
    attrib.update(floating_attrib or {})
    fb = XmlNode(tag="floatings", children=[XmlNode(tag="floating", attrib=attrib,
                                                    children=list(floating_children))])
    prm = {"StepAlgorithm": 2, "Kernel": 2, "ViscoTreatment": 1, "Visco": 0.05,
           "DensityDT": 1, "DensityDTvalue": 0.1}
    prm.update(params or {})
    parts = {"pos": pos, "vel": vel, "rho": rho, "idp": np.arange(len(pos), dtype=np.uint32),
             "mk": mk, "type": types}
    case = CaseData(name="Float", particles=parts, constants=ctes, parameters=prm,
                    mk_blocks=blocks, blocks={"floatings": fb})
    if domain is not None:
        cb.set_domain(case, *domain)
    return case


def parts_of(outdir):
    return [read_part(p) for p in list_parts(outdir)]


def body_rows(a, mk=11):
    sel = a["mk"] == mk
    return a["pos"][sel], a["vel"][sel]


@pytest.mark.parametrize("algo", [2, 1])
def test_free_fall_follows_dualsphysics_discrete_solution(tmp_path, algo):
    """No fluid, no walls, fixed dt: V^n = g t_n and (centre and every particle)
    z_n = z_0 + g dt^2 n(n-1)/2 = z_0 + g (t^2 - t dt)/2 (positions move with V^n over the
    step, Symplectic and Verlet alike); x unchanged, no rotation."""
    dt = 1e-3
    case = body_case(fluid=False, walls=False, body_n=(4, 3), rhob=700.0,
                     params={"StepAlgorithm": algo, "DtFixed": dt, "DtIni": dt, "VerletSteps": 40},
                     domain=([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]))
    assert cb.run_cli(case, tmp_path, "--tmax", "0.1", "--tout", "0.05") == 0
    parts = parts_of(tmp_path)
    (a0, at0), (a1, at1) = parts[0], parts[-1]
    n = at1["step"]
    t = at1["time"]
    assert n >= 100 and abs(t - n * dt) < 1e-12
    g = -9.81
    p0, _ = body_rows(a0)
    p1, v1 = body_rows(a1)
    dz = g * dt * dt * n * (n - 1) / 2
    np.testing.assert_allclose(p1[:, 2] - p0[:, 2], dz, rtol=2e-6, atol=1e-9)
    assert abs((p1[:, 2] - p0[:, 2]).mean() - g * t * t / 2) > 0.1 * abs(g) * t * dt  # not exact g t^2/2
    np.testing.assert_allclose(p1[:, 0], p0[:, 0], atol=1e-12)
    np.testing.assert_allclose(v1[:, 2], g * t, rtol=2e-5)
    np.testing.assert_allclose(v1[:, 0], 0.0, atol=1e-6)
    c0, c1 = at0["floating_center"][0], at1["floating_center"][0]
    np.testing.assert_allclose(c1[2] - c0[2], dz, rtol=2e-6)
    np.testing.assert_allclose(at1["floating_fvel"][0], [0.0, 0.0, g * t], rtol=2e-5, atol=1e-6)
    np.testing.assert_allclose(at1["floating_fomega"][0], 0.0, atol=1e-6)
    assert at1["floating_mass"][0] == pytest.approx(12 * 700.0 * 0.02 ** 2)
    log = (tmp_path / "Run.out").read_text()
    assert "Floating bodies: 1 (12 particles)" in log and "floating mkbound 1: centre" in log


def test_torque_free_rotation_keeps_angular_momentum(tmp_path):
    """No gravity, no fluid: a body spun with <angularvelini> about y and moving with
    <linearvelini> keeps omega (2-D: L = I_yy w_y) and V; as in DualSPHysics its particles
    start at rest (GenCase's velocities) and stay put over the first step while its centre
    moves with V, then follow the rigid motion x(t) = c0 + V (t - dt) + R_y(w (t - dt))
    (x0 - c0) (to the first-order drift of the update), c(t) = c0 + V t."""
    w0, v0, dt = 2.0, (0.1, 0.0, 0.05), 2e-4
    kids = [XmlNode(tag="angularvelini", attrib={"x": "0", "y": repr(w0), "z": "0"}),
            XmlNode(tag="linearvelini", attrib={"x": repr(v0[0]), "y": "0", "z": repr(v0[2])})]
    case = body_case(fluid=False, walls=False, body_n=(5, 3), rhob=800.0, gravity=(0, 0, 0),
                     floating_children=kids, params={"DtFixed": dt, "DtIni": dt},
                     domain=([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]))
    assert cb.run_cli(case, tmp_path, "--tmax", "0.2", "--tout", "0.1") == 0
    (a0, at0), _, (a1, at1) = parts_of(tmp_path)
    p0, vel0 = body_rows(a0)
    c0 = at0["floating_center"][0]
    np.testing.assert_allclose(vel0, 0.0)                  # GenCase's, not V0 + W0 x r
    np.testing.assert_allclose(at0["floating_fomega"][0], [0, w0, 0])
    r0 = p0 - c0
    t = at1["time"] - dt                            # the first step does not move the particles
    np.testing.assert_allclose(at1["floating_fomega"][0], [0, w0, 0], rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(at1["floating_fvel"][0], v0, rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(at1["floating_center"][0], c0 + np.array(v0) * at1["time"],
                               atol=1e-9)
    th = w0 * t
    # DualSPHysics's angles: the rotation is about +y: x' = x cos + z sin, z' = -x sin + z cos
    rot = np.array([[np.cos(th), 0, np.sin(th)], [0, 1, 0], [-np.sin(th), 0, np.cos(th)]])
    expect = c0 + np.array(v0) * t + r0 @ rot.T
    p1, v1 = body_rows(a1)
    assert np.abs(p1 - p0).max() > 0.02                      # it did turn
    np.testing.assert_allclose(p1, expect, atol=2e-5)
    np.testing.assert_allclose(at1["floating_angles"][0], [0, w0 * at1["time"], 0], rtol=5e-5,
                               atol=1e-7)
    # the body's angular momentum I_yy w_y is kept exactly (no torque: fomega above); the
    # particles carry the rigid velocity about the body's centre
    c1, V1, W1 = (np.asarray(at1[k][0], np.float64) for k in
                  ("floating_center", "floating_fvel", "floating_fomega"))
    np.testing.assert_allclose(v1, V1 + np.cross(W1, p1 - c1), atol=2e-6)


def test_total_momentum_with_fluid_is_conserved(tmp_path):
    """No gravity, no walls: a fluid block moving at 1 m/s hits a body twice as dense
    (particle mass 2 m_f); sum m_f v + M V is conserved while momentum goes to the body."""
    dp = 0.02
    fl = cb.nodes((0.0, 0, 0.0), (0.2, 0, 0.2), dp, 2)
    case = body_case(fluid=False, walls=False, body_n=(5, 5), body_lo=(0.26, 0, 0.14),
                     rhob=2000.0, gravity=(0, 0, 0),
                     params={"DensityDT": 1, "Shifting": 0, "ViscoTreatment": 1, "Visco": 0.1},
                     domain=([-1.0, -1.0, -1.0], [2.0, 1.0, 1.0]))
    P = case.particles
    nw = len(fl)
    for k, v in (("pos", fl), ("vel", np.tile([1.0, 0, 0], (nw, 1))),
                 ("rho", np.full(nw, 1000.0)), ("mk", np.full(nw, 1)), ("type", np.full(nw, 3))):
        P[k] = np.concatenate([P[k], np.asarray(v, P[k].dtype)])
    P["idp"] = np.arange(len(P["pos"]), dtype=np.uint32)
    case.mk_blocks[2] = MkBlock(mk=1, type=3, begin=case.mk_blocks[1].begin
                                + case.mk_blocks[1].count, count=nw, mkfluid=0)
    mf = 1000.0 * dp * dp
    assert cb.run_cli(case, tmp_path, "--tmax", "0.08", "--tout", "0.04") == 0

    def momentum(a, at):
        fl_ = a["type"] == 3
        return mf * a["vel"][fl_].astype(np.float64).sum(0) + at["floating_mass"][0] * \
            at["floating_fvel"][0].astype(np.float64)

    def angular_momentum(a, at):
        # central pair forces: sum m r x v (body particles: rigid velocities, mass M/N)
        m = np.where(a["type"] == 3, mf, at["floating_mass"][0] / np.sum(a["type"] == 2))
        return (m[:, None] * np.cross(a["pos"], a["vel"].astype(np.float64))).sum(0)

    parts = parts_of(tmp_path)
    p0 = momentum(*parts[0])
    L0 = angular_momentum(*parts[0])
    assert abs(p0[0] - nw * mf) < 1e-9
    for a, at in parts[1:]:
        np.testing.assert_allclose(momentum(a, at), p0, atol=2e-5 * abs(p0[0]))
        np.testing.assert_allclose(angular_momentum(a, at), L0, atol=2e-3 * np.abs(L0).max())
    # the body was pushed: a good part of the momentum went into it
    a, at = parts[-1]
    assert at["floating_mass"][0] * at["floating_fvel"][0][0] > 0.05 * p0[0]
    assert abs(at["floating_fomega"][0][1]) > 0.05          # off-centre impact: it spins
    # and the body's particle velocities are its rigid motion
    pos, vel = body_rows(a)
    rig = at["floating_fvel"][0] + np.cross(at["floating_fomega"][0],
                                            pos - at["floating_center"][0])
    np.testing.assert_allclose(vel, rig, atol=1e-6)


@pytest.mark.parametrize("algo", [2, 1])
def test_restart_continues_bitwise(tmp_path, algo):
    case = body_case(body_lo=(0.24, 0, 0.28), params={"StepAlgorithm": algo,
                                                       "VerletSteps": 7})
    a, b = tmp_path / "a", tmp_path / "b"
    args = ["--tmax", "0.03", "--tout", "0.01", "--stable"]
    assert cb.run_cli(case, a, *args) == 0
    cb.write(case, b)
    assert cb.run_cli(case, b, *args, "--restart", str(a / "data" / "Part_0001.h5")) == 0
    pa, pb = parts_of(a), parts_of(b)
    assert len(pa) == 4 and len(pb) == 2
    for (xa, ta), (xb, tb) in zip(pa[2:], pb):
        assert ta["step"] == tb["step"]
        for k in xa:
            assert np.array_equal(xa[k], xb[k]), k
        for k in ("floating_center", "floating_fvel", "floating_fomega", "floating_angles"):
            assert np.array_equal(ta[k], tb[k]), k
    assert not np.array_equal(pa[0][1]["floating_center"], pa[-1][1]["floating_center"])


@pytest.mark.parametrize("masspart", [None, "distributed_bodymass", "0.1"])
def test_floating_particle_mass(masspart):
    """A fluid particle next to a floating one sees the body's particle mass: GenCase's
    default masspart, rho0 dp^2 whatever the body's density (its output XML: masspart 0.4 kg
    for a body of rhopbody 500 at dp 0.02 m), M/N with <masspart
    value="distributed_bodymass"/>, or the value given.  The continuity sum of a fluid
    particle with one floating neighbour scales with it, and action = reaction with the two
    masses."""
    dp = 0.02
    out = []
    for rhob in (500.0, 2000.0):
        extra = [XmlNode(tag="masspart", attrib={"value": masspart})] if masspart else []
        r = _pair_sim(rhob, rho_fluid=1000.0, DensityDT=0, extra_children=extra)
        ace, arho = r["ace"], r["arho"]
        out.append((ace, arho))
        mf = 1000.0 * dp * dp
        mp = {None: mf, "distributed_bodymass": rhob * dp * dp, "0.1": 0.1}[masspart]
        np.testing.assert_allclose(mp * ace[0] + mf * ace[1], 0.0, atol=1e-6 * mf * np.abs(ace[1]).max())
        assert np.abs(ace[1]).max() > 0
    # the fluid particle's density rate: rho_a m_b/rho_b v_ab . grad W, proportional to m_b
    assert out[1][1][1] == pytest.approx((4.0 if masspart == "distributed_bodymass" else 1.0)
                                         * out[0][1][1], rel=1e-5)


def _pair_sim(rhob, rho_fluid=1010.0, extra_children=(), **over):
    """One floating particle (density ``rhob`` body, particle density 1000) and one fluid
    particle (density ``rho_fluid``, approaching it), evaluated once: ace, arho (and shift
    when computed) in idp order."""
    dp = 0.02
    case = body_case(fluid=False, walls=False, body_n=(1, 1), body_lo=(0.0, 0, 0.0), rhob=rhob,
                     gravity=(0, 0, 0), params=dict(over),
                     floating_children=[XmlNode(tag="inertia", attrib={"x": "1", "y": "1",
                                                                        "z": "1"}),
                                        *extra_children],
                     domain=([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]))
    P = case.particles
    for k, v in (("pos", [[0.8 * dp, 0, 0.3 * dp]]), ("vel", [[-0.5, 0, -0.1]]),
                 ("rho", [rho_fluid]), ("mk", [1]), ("type", [3])):
        P[k] = np.concatenate([P[k], np.asarray(v, P[k].dtype)])
    P["idp"] = np.arange(len(P["pos"]), dtype=np.uint32)
    case.mk_blocks[2] = MkBlock(mk=1, type=3, begin=1, count=1, mkfluid=0)
    sim = Simulation(case, "cpu", resolved_parameters(case, {}))
    sim.initialise()
    sim._interaction()
    n = sim.n()
    order = np.argsort(sim.p.idp.numpy()[:n])
    return {k: getattr(sim.d, k).numpy()[:n][order] for k in ("ace", "arho", "shift")
            if getattr(sim.d, k).shape[0] >= n}


@pytest.mark.parametrize("ddt,rhob,applies", [(1, 500.0, False), (1, 2000.0, True),
                                              (2, 2000.0, False), (3, 2000.0, False)])
def test_density_diffusion_rules_with_floating_neighbours(ddt, rhob, applies):
    """PHYSICS.md 3: DDT 1 is off for a particle with a floating neighbour of particle mass
    <= 1.2 m_f, DDT 2/3 skip floating pairs; a floating particle never gets DDT.  The body's
    particles weigh M/N here (distributed_bodymass; GenCase's default is m_f)."""
    kids = [XmlNode(tag="masspart", attrib={"value": "distributed_bodymass"})]
    d0 = _pair_sim(rhob, DensityDT=0, extra_children=kids)["arho"]
    d1 = _pair_sim(rhob, DensityDT=ddt, DensityDTvalue=0.1, extra_children=kids)["arho"]
    assert d0[0] == d1[0]                                    # the floating particle
    assert (d1[1] != d0[1]) == applies                       # the fluid particle


@pytest.mark.parametrize("mode,shifted", [(1, False), (2, True), (3, True)])
def test_shifting_rules_with_floating_neighbours(mode, shifted):
    """PHYSICS.md 7: mode 1 does not shift a particle with a floating neighbour; 2 and 3 sum
    it as fluid; a floating particle is never shifted."""
    sh = _pair_sim(2000.0, Shifting=mode, ShiftTFS=0.0)["shift"]
    assert np.all(sh[0] == 0)
    assert bool(np.any(sh[1] != 0)) == shifted


def _expect_input_error(case, text):
    with pytest.raises(InputError) as exc:
        Simulation(case, "cpu", resolved_parameters(case, {}))
    assert text in exc.value.message()


@pytest.mark.parametrize("tag", ["angularforce", "linearforce"])
def test_unbuilt_floating_options_are_input_errors(tag):
    case = body_case(fluid=False, floating_children=[XmlNode(tag=tag, attrib={"file": "x.csv"})])
    _expect_input_error(case, f"<floating><{tag}>")


@pytest.mark.parametrize("tag", ["linearvel", "angularvel"])
def test_imposed_velocity_file_missing_is_input_error(tag):
    case = body_case(fluid=False, floating_children=[XmlNode(tag=tag, attrib={"file": "x.csv"})])
    _expect_input_error(case, "'x.csv' not found")


def test_other_unsupported_floating_settings():
    case = body_case(fluid=False, params={"RigidAlgorithm": 2})
    _expect_input_error(case, "RigidAlgorithm=2")
    case = body_case(fluid=False, floating_children=[XmlNode(tag="masspart",
                                                             attrib={"value": "heavy"})])
    _expect_input_error(case, "<masspart value='heavy'>")


def test_dof_constraints_fix_the_body(tmp_path):
    """translationDOF z=0 holds a body in free fall; rotationDOF 0 stops the spin."""
    kids = [XmlNode(tag="translationDOF", attrib={"x": "1", "y": "1", "z": "0"}),
            XmlNode(tag="rotationDOF", attrib={"x": "0", "y": "0", "z": "0"}),
            XmlNode(tag="angularvelini", attrib={"x": "0", "y": "3", "z": "0"})]
    case = body_case(fluid=False, walls=False, body_n=(3, 3), floating_children=kids,
                     params={"DtFixed": 1e-3, "DtIni": 1e-3}, domain=([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]))
    assert cb.run_cli(case, tmp_path, "--tmax", "0.05", "--tout", "0.05") == 0
    (a0, at0), (a1, at1) = parts_of(tmp_path)
    np.testing.assert_array_equal(body_rows(a1)[0], body_rows(a0)[0])
    assert np.all(at1["floating_fvel"] == 0) and np.all(at1["floating_fomega"] == 0)


@pytest.mark.validation
def test_archimedes_half_immersion(tmp_path):
    """A box of density 500 in still water settles (time average over two heave periods)
    with half of its height below the free surface, within 4 % of its height (0.468 here,
    its 6 x 6 particles weighing a fluid particle's mass each, GenCase's default masspart;
    with these rules test_mdbc2_dualsphysics.py follows DualSPHysics 5.4's floating disc)."""
    dp, H = 0.02, 0.12
    case = body_case(dp=dp, body_lo=(0.24, 0, 0.28), body_n=(6, 6), rhob=500.0)
    assert cb.run_cli(case, tmp_path, "--tmax", "1.5", "--tout", "0.05") == 0
    zc, surf = [], []
    for a, at in parts_of(tmp_path):
        if at["time"] < 0.3:
            continue
        zc.append(at["floating_center"][0][2])
        fl = a["type"] == 3
        far = fl & ((a["pos"][:, 0] < 0.1) | (a["pos"][:, 0] > 0.5))
        surf.append(np.sort(a["pos"][far][:, 2])[-6:].mean() + dp / 2)
    immersed = (np.mean(surf) - (np.mean(zc) - H / 2)) / H
    assert immersed == pytest.approx(0.5, abs=0.04)


def test_floating_without_particles_exits_2(tmp_path, capsys):
    case = body_case(fluid=False)
    case.blocks["floatings"].children.append(XmlNode(tag="floating", attrib={"mkbound": "7",
                                                                             "rhopbody": "500"}))
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01") == 2
    assert "mkbound=7> has no floating particles" in capsys.readouterr().err


def test_ftpause_freezes_the_body(tmp_path):
    """FtPause: the body does not move while t^n < FtPause, then falls freely."""
    dt = 1e-3
    case = body_case(fluid=False, walls=False, body_n=(3, 3),
                     params={"DtFixed": dt, "DtIni": dt, "FtPause": 0.03},
                     domain=([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]))
    assert cb.run_cli(case, tmp_path, "--tmax", "0.06", "--tout", "0.0295") == 0
    (a0, _), (a1, at1), (a2, at2) = parts_of(tmp_path)[:3]
    assert at1["time"] < 0.03 + 0.5 * dt
    np.testing.assert_array_equal(body_rows(a1)[0], body_rows(a0)[0])
    assert np.all(at1["floating_fvel"] == 0)
    moving = round(at2["time"] / dt) - 30          # steps with t^n >= FtPause
    np.testing.assert_allclose(at2["floating_fvel"][0][2], -9.81 * moving * dt, rtol=1e-5)
    assert "FtPause 0.03 s" in (tmp_path / "Run.out").read_text()


def test_body_leaving_the_domain_stops_the_run(tmp_path, capsys):
    """PHYSICS.md 6: a floating particle leaving the domain aborts the run (exit 1)."""
    case = body_case(fluid=False, walls=False, body_n=(3, 3),
                     domain=([-1.0, -1.0, 0.2], [1.0, 1.0, 1.0]))
    assert cb.run_cli(case, tmp_path, "--tmax", "0.3", "--tout", "0.1") == 1
    assert "floating particle left the domain" in capsys.readouterr().err


def test_imposed_velocities_per_component(tmp_path):
    """No fluid, fixed dt: <linearvel> imposes x (a table, linear between rows) and leaves z
    free (none): z falls as the free fall, x follows the imposed velocity of the step before
    (c^{n+1} = c^n + dt V^n, V^n = U(t^{n-1})); <angularvel> from a file spins the body at the
    file's rate."""
    dt = 1e-3
    (tmp_path / "spin.csv").write_text("time,x,y,z\n0,0,2.0,0\n1,0,2.0,0\n")
    lin = XmlNode(tag="linearvel", children=[
        XmlNode(tag="vel", attrib={"time": "0", "x": "0.5", "y": "0", "z": "none"}),
        XmlNode(tag="vel", attrib={"time": "0.2", "x": "1.5", "y": "0", "z": "none"})])
    ang = XmlNode(tag="angularvel", attrib={"file": "spin.csv"})
    case = body_case(fluid=False, walls=False, body_n=(4, 3), rhob=700.0,
                     floating_children=[lin, ang],
                     params={"DtFixed": dt, "DtIni": dt}, domain=([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]))
    assert cb.run_cli(case, tmp_path, "--tmax", "0.1", "--tout", "0.05") == 0
    (a0, at0), _, (a1, at1) = parts_of(tmp_path)
    n = at1["step"]
    c0, c1 = at0["floating_center"][0], at1["floating_center"][0]
    ux = lambda t: 0.5 + 5.0 * t
    dx = sum(dt * ux((k - 1) * dt) for k in range(1, n))      # V^0 = 0 (no linearvelini)
    np.testing.assert_allclose(c1[0] - c0[0], dx, rtol=1e-6)
    np.testing.assert_allclose(c1[2] - c0[2], -9.81 * dt * dt * n * (n - 1) / 2, rtol=2e-6)
    np.testing.assert_allclose(at1["floating_fvel"][0][0], ux((n - 1) * dt), rtol=1e-6)
    np.testing.assert_allclose(at1["floating_fomega"][0], [0.0, 2.0, 0.0], rtol=1e-6)
    np.testing.assert_allclose(at1["floating_angles"][0][1], 2.0 * n * dt, rtol=1e-5)


def channel_case(dp=0.02, length=0.56, depth=0.2, body_lo=(0.44, 0.0, 0.08), body_n=(5, 3),
                 kids=(), rhob=1000.0):
    """2-D channel periodic in x: floor (2 layers) and water at rest over x in [0, length),
    a floating box (mkbound 1) in the water."""
    xs = (0.0, length - dp)
    floor = cb.nodes((xs[0], 0, -dp), (xs[1], 0, 0.0), dp, 2)
    hi = (body_lo[0] + (body_n[0] - 1) * dp, 0, body_lo[2] + (body_n[1] - 1) * dp)
    body = cb.nodes(body_lo, hi, dp, 2)
    fl = cb.nodes((xs[0], 0, dp), (xs[1], 0, depth), dp, 2)
    kb = set(map(tuple, np.round(body / dp).astype(np.int64)))
    fl = fl[[tuple(k) not in kb for k in np.round(fl / dp).astype(np.int64)]]
    ctes = cb.constants(2, dp, depth, coefh=1.0, speedsound=15.0)
    pos = np.concatenate([floor, body, fl])
    nb, nf, nw = len(floor), len(body), len(fl)
    ctes = dict(ctes, pointmin=pos.min(0).tolist(), pointmax=pos.max(0).tolist())
    rho = np.full(len(pos), ctes["rho0"], np.float32)
    rho[nb + nf:] = cb.hydrostatic_rho(fl, ctes, dp)
    parts = {"pos": pos, "vel": np.zeros((len(pos), 3), np.float32), "rho": rho,
             "idp": np.arange(len(pos), dtype=np.uint32),
             "mk": np.concatenate([np.full(nb, 10), np.full(nf, 11), np.full(nw, 1)]).astype(np.uint16),
             "type": np.concatenate([np.zeros(nb), np.full(nf, 2), np.full(nw, 3)]).astype(np.uint8)}
    blocks = [MkBlock(mk=10, type=0, begin=0, count=nb, mkbound=0),
              MkBlock(mk=11, type=2, begin=nb, count=nf, mkbound=1),
              MkBlock(mk=1, type=3, begin=nb + nf, count=nw, mkfluid=0)]
    fb = XmlNode(tag="floatings", children=[XmlNode(tag="floating", attrib={
        "mkbound": "1", "rhopbody": repr(rhob)}, children=list(kids))])
    prm = {"StepAlgorithm": 2, "Kernel": 2, "ViscoTreatment": 1, "Visco": 0.05,
           "DensityDT": 1, "DensityDTvalue": 0.1}
    return CaseData(name="Channel", particles=parts, constants=ctes, parameters=prm,
                    mk_blocks=blocks, blocks={"floatings": fb, "periodic": XmlNode(
                        tag="periodic", attrib={"x": "true"})})


def test_imposed_velocity_across_periodic_limit(tmp_path):
    """A periodic channel (x): a body moving with its imposed velocity U (linearvelini = U)
    crosses the periodic limit; its centre is c0 + U t exactly (wrapped by the period) and its
    particles keep their rigid shape, U dt_1 behind it (they start at rest, as GenCase writes
    them, and stay put over the first step, dt_1, as in DualSPHysics)."""
    U, dp, length = 0.5, 0.02, 0.56
    kids = [XmlNode(tag="linearvelini", attrib={"x": repr(U), "y": "0", "z": "0"}),
            XmlNode(tag="linearvel", children=[XmlNode(tag="vel", attrib={
                "time": "0", "x": repr(U), "y": "0", "z": "0"})]),
            XmlNode(tag="angularvel", children=[XmlNode(tag="vel", attrib={
                "time": "0", "x": "0", "y": "0", "z": "0"})])]
    case = channel_case(dp=dp, length=length, kids=kids)
    assert cb.run_cli(case, tmp_path, "--tmax", "0.3", "--tout", "0.05") == 0
    parts = parts_of(tmp_path)
    a0, at0 = parts[0]
    c0 = np.asarray(at0["floating_center"][0])
    p0 = body_rows(a0)[0]
    xlo = -dp / 2                       # the periodic domain: particle extent + dp/2
    dt1 = float(at0["dt"])
    for a, at in parts[1:]:
        c = at["floating_center"][0]
        want = c0[0] + U * at["time"]
        want -= length * np.floor((want - xlo) / length)
        np.testing.assert_allclose(c[0], want, rtol=0, atol=1e-9)
        np.testing.assert_allclose(c[2], c0[2], atol=1e-12)
        p = body_rows(a)[0]
        d = (p[:, 0] - c[0] + 0.5 * length) % length - 0.5 * length
        np.testing.assert_allclose(np.sort(d), np.sort(p0[:, 0] - c0[0]) - U * dt1, atol=1e-9)
        np.testing.assert_allclose(np.sort(p[:, 2]), np.sort(p0[:, 2]), atol=1e-9)
    assert c[0] < c0[0]                 # it crossed the limit
