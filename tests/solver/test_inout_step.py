"""Inlet/outlet per-step algorithm (§8.4), buffer data and ghost-node extrapolation (§8.6)."""

import math

import numpy as np
import pytest
import warp as wp
from lxml import etree

from sphsolver.errors import InputError
from sphsolver.io import CaseData, MkBlock, XmlNode
from sphsolver.kernels import kernel_w_np
from sphsolver.neighbours import CellList
from sphsolver.physics.inout import InOut, surface_from_gauge
from sphsolver.physics.inout_points import pairs_within
from sphsolver.state import I_NEXT_IDP, I_NP, ICTL_SIZE

DP = 0.02
H = 0.2


def xml_node(text: str) -> XmlNode:
    def conv(e):
        return XmlNode(tag=e.tag, attrib=dict(e.attrib),
                       children=[conv(c) for c in e if isinstance(c.tag, str)],
                       text=(e.text or "").strip(), line=e.sourceline or 0)
    return conv(etree.fromstring(text.strip().encode()))


def channel_case(inout_xml, dim=2, length=1.0, depth=H, width=0.1, bed=True):
    """Fluid box [0,length] x [0,width] x [dp,depth] (mkfluid 0), faces x=0 (mkfluid 1) and
    x=length (mkfluid 2), a flat bed of bound particles at z=0 (mkbound 0 = mk 10)."""
    xs = np.arange(0, length + 1e-9, DP)
    zs = np.arange(DP, depth + 1e-9, DP)
    ys = np.zeros(1) if dim == 2 else np.arange(0, width + 1e-9, DP)
    gx, gy, gz = np.meshgrid(xs, ys, zs, indexing="ij")
    fl = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    mkf = np.where(np.isclose(fl[:, 0], 0), 2, np.where(np.isclose(fl[:, 0], length), 3, 1))
    bx = np.arange(-0.2, length + 0.2 + 1e-9, DP)
    bgx, bgy = np.meshgrid(bx, ys, indexing="ij")
    bd = np.stack([bgx.ravel(), bgy.ravel(), np.zeros(bgx.size)], axis=1) if bed else \
        np.zeros((0, 3))
    pos = np.concatenate([bd, fl])
    n = pos.shape[0]
    particles = dict(pos=pos, vel=np.zeros((n, 3), np.float32),
                     rho=np.full(n, 1000.0, np.float32), idp=np.arange(n, dtype=np.uint32),
                     mk=np.concatenate([np.full(len(bd), 10), mkf]).astype(np.uint16),
                     type=np.concatenate([np.zeros(len(bd)), np.full(len(fl), 3)]).astype(np.uint8))
    h = (math.sqrt(2) if dim == 2 else math.sqrt(3)) * 1.2 * DP
    cs0 = 10 * math.sqrt(9.81 * depth)
    const = dict(dim=dim, dp=DP, h=h, rho0=1000.0, B=cs0 ** 2 * 1000 / 7, gamma=7.0, cs0=cs0,
                 gravity=np.array([0.0, 0.0, -9.81]), source_xml="channel_Def.xml",
                 pointmin=np.array([-0.25, -0.05, -0.05]),
                 pointmax=np.array([length + 0.25, width + 0.05, 0.6]))
    blocks = [MkBlock(mk=10, type=0, begin=0, count=len(bd), mkbound=0),
              MkBlock(mk=1, type=3, begin=len(bd), count=int((mkf == 1).sum()), mkfluid=0),
              MkBlock(mk=2, type=3, begin=0, count=int((mkf == 2).sum()), mkfluid=1),
              MkBlock(mk=3, type=3, begin=0, count=int((mkf == 3).sum()), mkfluid=2)]
    return CaseData(name="channel", particles=particles, constants=const,
                    parameters={"Kernel": 2}, mk_blocks=blocks,
                    blocks={"inout": xml_node(inout_xml),
                            "simulationdomain": xml_node(
                                "<simulationdomain><posmax z='default+0.3'/></simulationdomain>")})


def zone(mkfluid, direction, vel, treatment, refilling=1, layers=4, extra=""):
    return (f"<inoutzone><refilling value='{refilling}'/><inputtreatment value='{treatment}'/>"
            f"<layers value='{layers}'/><zone2d><particles mkfluid='{mkfluid}' "
            f"direction='{direction}'/></zone2d>{vel}{extra}</inoutzone>")


ZS = f"<imposezsurf mode='0'><zsurf value='{H}'/></imposezsurf>"
INLET = zone(1, "right", "<imposevelocity mode='0'><velocity v='0.5'/></imposevelocity>", 2,
             extra="<imposerhop mode='1'/>" + ZS)
OUTLET = zone(2, "left", "<imposevelocity mode='2'/>", 1, extra="<imposerhop mode='2'/>" + ZS)


def channel(*zones, head="", **kw):
    case = channel_case("<inout>" + head + "".join(zones) + "</inout>", **kw)
    io = InOut.from_case(case)
    return case, io, io.initial_particles(case.particles)


def test_initial_buffer_layers_ids_and_removal():
    case, io, p = channel(INLET, OUTLET)
    n0 = case.particles["pos"].shape[0]
    face = 10                                  # particles per face (z = dp..H)
    assert io.init_info["removed_mkfluid"] == 2 * face
    assert io.init_info["buffer_created"] == 2 * 4 * face
    assert p["pos"].shape[0] == n0 - 2 * face + 8 * face
    buf = p["type"] == 4
    assert buf.sum() == 8 * face
    assert p["idp"][buf].min() == n0 and len(np.unique(p["idp"])) == p["idp"].size
    inlet_buf = buf & (p["pos"][:, 0] < 0.5)
    assert np.allclose(np.unique(np.round(p["pos"][inlet_buf, 0], 9)), [-0.06, -0.04, -0.02, 0.0])
    assert set(p["mk"][inlet_buf]) == {2}
    # analytic data at t=0: inlet speed 0.5 along +x, hydrostatic density below zsurf
    assert np.allclose(p["vel"][inlet_buf], [0.5, 0, 0])
    z = p["pos"][inlet_buf, 2]
    expect = 1000 * (1 + 1000 * 9.81 * (H - z) / case.constants["B"]) ** (1 / 7)
    assert np.allclose(p["rho"][inlet_buf], expect, rtol=1e-6)
    assert io.start_count == p["pos"].shape[0]


def test_fluid_closer_than_07dp_removed_and_bound_is_an_error():
    case = channel_case("<inout>" + INLET + "</inout>")
    parts = {k: v.copy() for k, v in case.particles.items()}
    # a fluid particle 0.5 dp behind the zone's layer 1 is removed at start
    extra = np.array([[-0.03, 0.0, 0.1]])
    parts = {k: np.concatenate([v, v[-1:]]) for k, v in parts.items()}
    parts["pos"][-1] = extra
    parts["idp"][-1] = parts["idp"].max() + 1
    parts["mk"][-1] = 1
    io = InOut.from_case(case)
    out = io.initial_particles(parts)
    assert io.init_info["removed_close"] == 1
    assert not np.any(np.all(np.isclose(out["pos"], extra), axis=1))
    parts["type"][-1] = 0
    io = InOut.from_case(case)
    with pytest.raises(InputError, match="closer than 0.7dp"):
        io.initial_particles(parts)


def _moved(p, dx):
    q = {k: v.copy() for k, v in p.items()}
    m = q["type"] >= 3
    q["pos"][m, 0] += dx
    return q


def test_step_creates_converts_and_removes():
    case, io, p = channel(INLET, OUTLET)
    n = p["pos"].shape[0]
    q = _moved(p, 0.012)           # every fluid/buffer particle moves 0.6 dp downstream
    r = io.step(0.01, q)
    out = r.particles
    # inlet: layer 0 (x=0 -> 0.012) crosses the plane (0.01): 10 become fluid, 10 new buffer
    assert r.counts["to_fluid"].tolist() == [10, 0]
    assert r.counts["created"].tolist() == [10, 0]
    new = out["idp"] >= io.next_idp - 10
    assert np.allclose(out["pos"][new, 0], 0.012 - 4 * DP)
    assert np.all(out["type"][new] == 4) and np.all(out["rho"][new] == 1000)
    # outlet (plane at 2.0-0.01... wait length 1): the fluid in front of it enters and is
    # converted; its deepest layer leaves the zone (d > w) and is removed
    assert r.counts["to_buffer"].tolist() == [0, 10]
    assert r.counts["removed_outflow"].tolist() == [0, 10]
    assert r.n_after == n + 10 - 10
    assert r.removed["reason"].tolist() == [4] * 10
    assert np.all(r.removed["pos"][:, 0] > 1.0 + 3 * DP)
    assert len(np.unique(out["idp"])) == out["idp"].size


def test_input_treatment_remove_and_zsurf_remove():
    case, io, p = channel(INLET, OUTLET)
    q = _moved(p, -0.015)          # everything moves upstream: fluid enters the inlet zone
    r = io.step(0.01, q)
    assert r.counts["removed_input"][0] == 10          # treatment 2 removes it
    rm_zs = zone(1, "right", "<imposevelocity mode='0'><velocity v='0.5'/></imposevelocity>",
                 2, extra="<imposezsurf mode='0'><zsurf value='0.1'/><remove value='true'/>"
                 "</imposezsurf>", refilling=0)
    case, io, p = channel(rm_zs)
    r = io.step(0.0, p)
    # refilling 0 made all layers; remove drops the buffer particles above zsurf 0.1
    assert r.counts["removed_zsurf"][0] == 4 * 5
    assert r.particles["pos"].shape[0] == p["pos"].shape[0] - 20


def test_refilling_below_zsurf_only():
    low = zone(1, "right", "<imposevelocity mode='0'><velocity v='0.5'/></imposevelocity>", 2,
               extra="<imposezsurf mode='0'><zsurf value='0.1'/></imposezsurf>", refilling=1)
    case, io, p = channel(low)
    assert io.init_info["buffer_created"] == 4 * 5        # only points with z <= 0.1
    q = _moved(p, 0.012)
    q["pos"][(q["type"] == 3) & (q["pos"][:, 0] < 0.02), 0] -= 0.0  # no change
    # put fluid-column particles above zsurf in the buffer: they cross and are not refilled
    r = io.step(0.01, q)
    assert r.counts["to_fluid"][0] == 5 and r.counts["created"][0] == 5
    full = low.replace("refilling value='1'", "refilling value='0'")
    case, io, p = channel(full)
    assert io.init_info["buffer_created"] == 4 * 10        # refilling 0: every point


def test_advanced_refilling_fills_behind_deepest_particle():
    adv = zone(1, "right", "<imposevelocity mode='0'><velocity v='0.5'/></imposevelocity>", 2,
               refilling=2)
    case, io, p = channel(adv, head="<refillingrate value='1'/>")
    buf = p["type"] == 4
    # full buffer (4 layers, deepest at -0.06): next extent -0.06-dp... d_max=0.085 > w=0.08
    r = io.step(0.0, p)
    assert r.counts["created"][0] == 0
    # move the buffer 0.6 dp downstream: the layer that crosses is not refilled by simple
    # refilling; advanced refilling creates one particle per point behind the deepest one
    q = _moved(p, 0.012)
    r = io.step(0.01, q)
    assert r.counts["to_fluid"][0] == 10
    assert r.counts["created"][0] == 10
    new = r.particles["idp"] >= io.next_idp - 10
    # deepest at -0.06+0.012 = -0.048: d = 0.058 from the plane (x=0.01); + dp -> 0.078
    assert np.allclose(r.particles["pos"][new, 0], 0.01 - 0.078)
    # empty zone: particles at d_max = dp (first creation next to the plane)
    q = {k: v[~buf] for k, v in p.items()}
    r = io.step(0.02, q)
    new = r.particles["idp"] >= io.next_idp - 10
    assert r.counts["created"][0] == 10
    assert np.allclose(r.particles["pos"][new, 0], 0.01 - DP)


def test_bookkeeping_random_motion_exact():
    case, io, p = channel(INLET, OUTLET)
    rng = np.random.default_rng(1)
    n_start = p["pos"].shape[0]
    created = removed = 0
    for step in range(40):
        q = {k: v.copy() for k, v in p.items()}
        m = q["type"] >= 3
        q["pos"][m, 0] += 0.004 + rng.normal(0, 0.004, m.sum())
        q["pos"][m, 2] += rng.normal(0, 0.002, m.sum())
        r = io.step(0.001 * step, q)
        created += r.created
        removed += r.removed_count
        p = r.particles
        assert p["pos"].shape[0] == n_start + created - removed
        assert len(np.unique(p["idp"])) == p["idp"].size
        assert r.removed["idp"].size == r.removed_count
    assert created > 0 and removed > 0
    s = io.summary()
    assert s["created"] == created and s["removed"] == removed
    attrs = io.part_attrs()
    assert attrs["inout_created_total"].sum() == created
    assert attrs["inout_created_interval"].sum() == created
    io.end_interval()
    assert io.part_attrs()["inout_created_interval"].sum() == 0


def test_restore_continues_identically():
    case, io, p = channel(INLET, OUTLET)
    for t in range(5):
        p = io.step(0.01 * t, _moved(p, 0.007)).particles
    attrs = io.part_attrs()
    io2 = InOut.from_case(case)
    io2.restore(attrs)
    a = io.step(0.1, _moved(p, 0.007))
    b = io2.step(0.1, _moved(p, 0.007))
    for k in a.particles:
        assert np.array_equal(a.particles[k], b.particles[k])
    assert io.part_attrs()["inout_created_total"].tolist() == \
        io2.part_attrs()["inout_created_total"].tolist()
    with pytest.raises(InputError, match="no inlet/outlet state"):
        io2.restore({})


def test_pairs_within_matches_brute_force():
    rng = np.random.default_rng(3)
    a = rng.uniform(0, 1, (200, 3))
    b = rng.uniform(0, 1, (300, 3))
    i, j, d = pairs_within(a, b, 0.1)
    dd = np.linalg.norm(a[:, None] - b[None], axis=2)
    bi, bj = np.nonzero(dd < 0.1)
    assert sorted(zip(i.tolist(), j.tolist())) == sorted(zip(bi.tolist(), bj.tolist()))
    i, j, d = pairs_within(a[:, :1], b[:, :1], 0.01)
    assert len(i) == int((np.abs(a[:, :1] - b[:, 0][None]) < 0.01).sum())


# ---------------------------------------------------------------- device-side buffer data

def _device_arrays(p):
    dev = "cpu"
    return (wp.array(p["pos"], dtype=wp.vec3d, device=dev),
            wp.array(p["vel"], dtype=wp.vec3, device=dev),
            wp.array(p["rho"], dtype=float, device=dev),
            wp.array(p["type"], dtype=wp.uint8, device=dev))


def _grid(pos, h):
    cl = CellList(2 * h, "cpu")
    return cl.build(pos)


def test_update_buffer_parabolic_profile_and_variable_time():
    par = zone(1, "right", "<imposevelocity mode='0'><velocity3 v='0' v2='0.4' v3='0.5' "
               "z='0' z2='0.1' z3='0.2'/></imposevelocity>", 2)
    var = zone(2, "left", "<imposevelocity mode='1'><velocitytimes><timevalue time='0' v='0'/>"
               "<timevalue time='1' v='-1'/></velocitytimes></imposevelocity>", 1)
    case, io, p = channel(par, var)
    pos, vel, rho, typ = _device_arrays(p)
    io.update_buffer(0.25, pos, vel, rho, typ, grid=_grid(pos, io.h), sorted_index=True)
    v = vel.numpy()
    b0 = (p["type"] == 4) & (p["pos"][:, 0] < 0.5)
    z = p["pos"][b0, 2]
    a, bb, c = np.linalg.solve([[0, 0, 1], [0.01, 0.1, 1], [0.04, 0.2, 1]], [0, 0.4, 0.5])
    assert np.allclose(v[b0, 0], a * z * z + bb * z + c, atol=2e-6)
    assert np.allclose(v[b0, 1:], 0)
    b1 = (p["type"] == 4) & (p["pos"][:, 0] > 0.5)
    # -0.25 m/s along n = (-1,0,0): +0.25 in x
    assert np.allclose(v[b1], [0.25, 0, 0], atol=1e-7)
    assert np.allclose(rho.numpy()[p["type"] == 4], 1000.0)
    nb = ~(p["type"] == 4)
    assert np.array_equal(v[nb], p["vel"][nb])        # others untouched


def _linear_field_case(dim, determlimit):
    ext = zone(2, "left", "<imposevelocity mode='2'/>", 1, extra="<imposerhop mode='2'/>")
    if dim == 3:
        ext = ext.replace("zone2d", "zone3d")
    head = f"<determlimit value='{determlimit}'/>"
    case, io, p = channel(ext, head=head, dim=dim, length=0.4, bed=False,
                          width=0.12 if dim == 3 else 0.1)
    x, z = p["pos"][:, 0], p["pos"][:, 2]
    y = p["pos"][:, 1]
    fl = p["type"] == 3
    p["rho"][fl] = (1000 + 5 * x + 20 * z)[fl].astype(np.float32)
    p["vel"][fl, 0] = (0.3 + 0.5 * z)[fl]
    p["vel"][fl, 1] = (0.1 * y if dim == 3 else 0 * y)[fl]
    p["vel"][fl, 2] = (0.2 * x)[fl]
    return case, io, p


@pytest.mark.parametrize("dim", [2, 3])
def test_extrapolation_first_order_reproduces_linear_fields(dim):
    case, io, p = _linear_field_case(dim, 1e-3)
    pos, vel, rho, typ = _device_arrays(p)
    io.update_buffer(0.0, pos, vel, rho, typ, grid=_grid(pos, io.h), sorted_index=True)
    buf = p["type"] == 4
    x, y, z = p["pos"][buf].T
    # interior of the buffer (away from the free surface and the bottom edge, where the
    # ghost node's support is truncated the linear fit still holds)
    inner = (z > 2 * DP) & (z < H - 3 * DP)
    if dim == 3:
        inner &= (y > 2 * DP) & (y < 0.12 - 2 * DP)
    assert inner.sum() > 5
    r = rho.numpy()[buf]
    v = vel.numpy()[buf]
    assert np.allclose(r[inner], (1000 + 5 * x + 20 * z)[inner], atol=2e-3)
    assert np.allclose(v[inner, 0], (0.3 + 0.5 * z)[inner], atol=2e-4)
    assert np.allclose(v[inner, 2], (0.2 * x)[inner], atol=2e-4)
    if dim == 3:
        assert np.allclose(v[inner, 1], (0.1 * y)[inner], atol=2e-4)
    else:
        assert np.all(v[:, 1] == 0)


def ghost_node(zone, xp):
    """x_p + 2 d n with d the distance of x_p to the zone's float32 plane (a, b, c, d)."""
    plane = zone.plane_f32()
    return xp + 2 * abs(xp @ plane[:3] + plane[3]) / np.linalg.norm(plane[:3]) * plane[:3]


def test_extrapolation_zeroth_order_is_shepard_at_ghost_node():
    """Shepard sums at the ghost node x_g = x_p + 2 d n, d the distance to the zone's plane
    kept in float32 as DualSPHysics keeps it: on the lattice x_g lands ~1e-8 m off the
    fluid particle mirrored there, and that particle counts (only rr2 < 1e-18 m^2 is left
    out)."""
    case, io, p = _linear_field_case(2, 1e3)
    pos, vel, rho, typ = _device_arrays(p)
    io.update_buffer(0.0, pos, vel, rho, typ, grid=_grid(pos, io.h), sorted_index=True)
    buf = np.nonzero(p["type"] == 4)[0]
    z0 = io.zones[0]
    assert z0.plane_f32()[3] != -(z0.plane_point @ z0.direction)
    fl = np.nonzero(p["type"] == 3)[0]
    coincident = 0
    for i in buf[::7]:
        xg = ghost_node(z0, p["pos"][i])
        r = np.linalg.norm(xg - p["pos"][fl], axis=1)
        coincident += int(np.any(r < 1e-6))
        w = kernel_w_np(r, io.h, 2, 2) * (r * r >= 1e-18)
        vol = io.mass / p["rho"][fl]
        expect = np.sum(io.mass * w) / np.sum(vol * w)
        assert rho.numpy()[i] == pytest.approx(expect, rel=1e-5)
        expect_vx = np.sum(vol * w * p["vel"][fl, 0]) / np.sum(vol * w)
        assert vel.numpy()[i, 0] == pytest.approx(expect_vx, rel=1e-5)
    assert coincident > 0


def test_update_buffer_also_copies_into_previous_step_arrays():
    case, io, p = channel(INLET, OUTLET)
    pos, vel, rho, typ = _device_arrays(p)
    vel_m1 = wp.zeros_like(vel)
    rho_m1 = wp.zeros_like(rho)
    io.update_buffer(0.0, pos, vel, rho, typ, grid=_grid(pos, io.h), sorted_index=True, also=[(vel_m1, rho_m1)])
    buf = p["type"] == 4
    assert np.array_equal(vel_m1.numpy()[buf], vel.numpy()[buf])
    assert np.array_equal(rho_m1.numpy()[buf], rho.numpy()[buf])
    assert np.all(rho_m1.numpy()[~buf] == 0)


def test_calculated_zsurf_from_gauge():
    calc = zone(2, "left", "<imposevelocity mode='2'/>", 1, refilling=2,
                extra="<imposerhop mode='1'/><imposezsurf mode='2'><zsurf0 value='0.5'/>"
                "</imposezsurf>")
    case, io, p = channel(calc)
    assert io.zsurf_at(0.0)[0] == 0.5
    z = io.zones[0]
    # gauge 2h in front of the zone's points, from the zone bottom to the points' top
    assert z.gauge_point[0] == pytest.approx(1.0 - 2 * io.h)
    assert z.zsurf.zmin == pytest.approx(DP) and z.gauge_top == pytest.approx(H)
    pos, vel, rho, typ = _device_arrays(p)
    io.measure_zsurf(pos, typ, rho, _grid(pos, io.h), sorted_index=True)
    assert io.zsurf_at(0.0)[0] == 0.5          # measured on the device, not yet pulled
    io.pull_zsurf()
    # water up to the zone's top: the gauge never dries, level = its top (no zsurffit)
    assert io.zsurf_at(0.0)[0] == pytest.approx(H)
    # lower water in front of the zone (top row z = 0.12): the 0.4 crossing of the fill
    # fraction lies between the top row and dp above it
    low = ~((p["type"] == 3) & (p["pos"][:, 0] > 0.5) & (p["pos"][:, 2] > 0.12 + 1e-9))
    q = {k: v[low] for k, v in p.items()}
    pos, vel, rho, typ = _device_arrays(q)
    io.measure_zsurf(pos, typ, rho, _grid(pos, io.h), sorted_index=True)
    io.pull_zsurf()
    assert 0.12 < io.zsurf_at(0.0)[0] < 0.12 + DP
    # crossing between points 3 and 4, interpolated from the last fill above the limit
    assert surface_from_gauge(np.arange(5.0), np.array([0.2, 1, 1, 0.5, 0]), 0.4) == \
        pytest.approx(3 + 0.1 / 0.5)
    assert surface_from_gauge(np.arange(3.0), np.zeros(3), 0.4) == 0.0
    assert surface_from_gauge(np.arange(3.0), np.ones(3), 0.4) == 2.0


def _device_state(p, cap):
    n = p["pos"].shape[0]

    def put(a, dtype, tail=()):
        full = np.zeros((cap,) + tail, dtype=a.dtype)
        full[:n] = a
        return wp.array(full, dtype=dtype, device="cpu")
    return {"pos": put(p["pos"], wp.vec3d, (3,)), "vel": put(p["vel"], wp.vec3, (3,)),
            "rho": put(p["rho"], float), "idp": put(p["idp"], wp.uint32),
            "mk": put(p["mk"], wp.uint16), "type": put(p["type"], wp.uint8),
            "excl": put(np.zeros(n, np.uint8), wp.uint8),
            "zone": wp.full(cap, -1, dtype=wp.int32, device="cpu"),
            "vel_m1": put(p["vel"], wp.vec3, (3,)), "rho_m1": put(p["rho"], float), "tau": None}


@pytest.mark.parametrize("refilling", [0, 1, 2])
def test_device_step_matches_host_step(refilling):
    zsurf = "<imposezsurf mode='0'><zsurf value='0.15'/><remove value='true'/></imposezsurf>"
    inlet = zone(1, "right", "<imposevelocity mode='0'><velocity v='0.5'/></imposevelocity>",
                 2, extra=zsurf, refilling=refilling)
    outlet = zone(2, "left", "<imposevelocity mode='2'/>", 1, refilling=refilling)
    head = "<refillingrate value='2'/>"
    case, io_h, p = channel(inlet, outlet, head=head)
    io_d = InOut.from_case(case)
    io_d.initial_particles(case.particles)
    rng = np.random.default_rng(7)
    for step in range(6):
        q = {k: v.copy() for k, v in p.items()}
        m = q["type"] >= 3
        q["pos"][m, 0] += 0.006 + rng.normal(0, 0.006, m.sum())
        q["pos"][m, 2] += rng.normal(0, 0.003, m.sum())
        n = q["pos"].shape[0]
        A = _device_state(q, n + io_d.buffer_bound())
        next_idp = io_h.next_idp
        ictl = np.zeros(ICTL_SIZE, dtype=np.int32)
        ictl[I_NP], ictl[I_NEXT_IDP] = n, next_idp
        ictl = wp.array(ictl, dtype=wp.int32, device="cpu")
        res = io_h.step(0.01 * step, q)
        io_d.step_device(0.01 * step, A, ictl)
        k = int(ictl.numpy()[I_NP]) - n
        assert k == res.created
        assert int(ictl.numpy()[I_NEXT_IDP]) == next_idp + k
        counts = io_d.sync_counters()
        for name in ("created", "removed", "to_fluid", "to_buffer", "removed_input",
                     "removed_outflow", "removed_zsurf"):
            assert np.array_equal(counts[name], res.counts[name]), name
        excl = A["excl"].numpy()[:n]
        assert np.array_equal(excl == 4, res.remove)
        assert np.array_equal(A["type"].numpy()[:n], res.new_type)
        zone_d = A["zone"].numpy()[:n]
        assert np.array_equal(zone_d, np.where(res.remove, -1, res.zone))
        new_d = A["pos"].numpy()[n:n + k]
        key = lambda a: a[np.lexsort((a[:, 2], a[:, 0]))]
        assert np.allclose(key(new_d), key(res.create_pos))
        assert np.array_equal(np.sort(A["idp"].numpy()[n:n + k]), res.create_idp)
        assert np.all(A["type"].numpy()[n:n + k] == 4)
        assert np.all(A["rho_m1"].numpy()[n:n + k] == 1000)
        p = res.particles
    assert io_d.counters.total["created"].sum() == io_h.counters.total["created"].sum() > 0


def test_flow_velocity_converted_with_active_points():
    flow = zone(1, "right", "<imposevelocity mode='0'><flowvelocity active='true' units='l/s' "
                "ratio='1'/><velocity v='2'/></imposevelocity>", 2,
                extra="<imposezsurf mode='0'><zsurf value='0.1'/></imposezsurf>")
    case, io, p = channel(flow)
    # 5 active points (z <= 0.1); 2-D: 0.01 m^2 per "litre" per metre of width
    f = np.float32(0.01 / (DP * DP) / 5 * DP)
    assert io.zones[0].velocity.flow_to_vel == pytest.approx(f)
    buf = p["type"] == 4
    assert np.allclose(p["vel"][buf, 0], 2 * f, rtol=1e-6)
    # the discharge the buffer carries, 5 points x dp x v: in 2-D DualSPHysics counts a
    # "litre" as 0.01 m^2 (JSphInOutVel::ConfigFlowToVel), so 2 l/s -> 0.02 m^2/s
    assert 5 * DP * 2 * f == pytest.approx(0.02, rel=1e-6)
    pos, vel, rho, typ = _device_arrays(p)
    io.update_buffer(0.0, pos, vel, rho, typ, grid=_grid(pos, io.h), sorted_index=True)
    assert np.allclose(vel.numpy()[buf, 0], 2 * f, rtol=1e-6)


def test_extrapolation_visits_periodic_images():
    """3-D, periodic in y: the ghost-node sums of a buffer particle at the y edge include
    the fluid across the periodic boundary (Shepard value = brute force with images)."""
    ext = zone(2, "left", "<imposevelocity mode='2'/>", 1,
               extra="<imposerhop mode='2'/>").replace("zone2d", "zone3d")
    case = channel_case("<inout>" + ext + "</inout>", dim=3, length=0.3, bed=False,
                        width=0.18)
    W = 0.2                                  # y nodes 0 .. 0.18: period 10 dp
    io = InOut.from_case(case)
    p = io.initial_particles(case.particles)
    fl = p["type"] == 3
    p["rho"][fl] = (1000 + 5 * np.cos(2 * np.pi * p["pos"][fl, 1] / W)).astype(np.float32)
    images = np.array([[0, 0, 0], [0, W, 0], [0, -W, 0]], dtype=float)
    io.set_periodic(images, np.array([-0.25, -DP / 2, -0.05]), np.array([0.55, W - DP / 2, 0.6]))
    pos, vel, rho, typ = _device_arrays(p)
    io.update_buffer(0.0, pos, vel, rho, typ, grid=_grid(pos, io.h), sorted_index=True)
    z0 = io.zones[0]
    buf = np.nonzero((p["type"] == 4) & (np.abs(p["pos"][:, 2] - 0.1) < 1e-9))[0]
    fpos = p["pos"][fl]
    checked = 0
    for i in buf:
        xg = ghost_node(z0, p["pos"][i])
        num = den = 0.0
        for s in images:
            r = np.linalg.norm(xg + s - fpos, axis=1)
            w = kernel_w_np(r, io.h, 2, 3) * (r * r >= 1e-18)
            num += np.sum(io.mass * w)
            den += np.sum(io.mass / p["rho"][fl] * w)
        assert rho.numpy()[i] == pytest.approx(num / den, rel=2e-6)
        checked += 1
    edge = buf[np.isclose(p["pos"][buf, 1], 0.0)]
    assert checked > 10 and edge.size > 0
    # at the edge the value is the symmetric one (cos is even about y = 0): ~ the maximum
    assert np.all(rho.numpy()[edge] > 1003)
