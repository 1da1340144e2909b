"""Open boundaries in the solver: 2-D open channel (discharge, depth), 3-D parabolic inlet
profile, particle bookkeeping at every part and restart (PHYSICS.md §8, issue "open
boundaries").  Cases are built with numpy into sphsolver.io.CaseData and run on the CPU.

2-D channel: uniform inlet U = 0.5 m/s below zsurf = H = 0.2 m (hydrostatic density,
input treatment remove), extrapolated outlet (velocity and density from ghost nodes,
input treatment convert), 2 m long, DBC bed, dp = 0.02 m, Symplectic, artificial viscosity
0.01, Molteni DDT.  With DBC the bed must end before the outlet buffer's end (2h before):
buffer particles removed at the end of the buffer would otherwise compress the bed
particles there without limit (they see neighbours arrive and never leave).
"""

import math

import numpy as np
import pytest

from sphsolver.io import CaseData, MkBlock, XmlNode, list_parts, read_part

pytestmark = pytest.mark.validation

DP = 0.02
U = 0.5
H = 0.2


def X(tag, children=(), **attrib):
    return XmlNode(tag=tag, attrib={k: str(v) for k, v in attrib.items()},
                   children=list(children), line=1)


# zsurf of both zones: the free surface of a column whose top particles are at H (one half
# spacing above them); the inlet creates particles with centres below it (up to H) and the
# hydrostatic density of both zones then matches the fluid's.
ZSURF = H + DP / 2


def zone(mkfluid, direction, velocity, treatment, rho_mode, layers, refilling=1, zsurf=ZSURF):
    kids = [X("refilling", value=refilling), X("inputtreatment", value=treatment),
            X("layers", value=layers),
            X("zone3d" if direction in ("right+3d", "left+3d") else "zone2d",
              [X("particles", mkfluid=mkfluid, direction=direction.split("+")[0])]),
            velocity, X("imposerhop", mode=rho_mode),
            X("imposezsurf", [X("zsurf", value=zsurf)], mode=0)]
    return X("inoutzone", kids)


def channel_case(dim, length, inlet_velocity, outlet_layers, inlet_layers, width=0.2,
                 bed_end=None, init_u=None, determlimit=1e3, outlet_rho=1):
    """Fluid [0,length] x [0,width) x [dp,H] on a DBC bed; faces x=0 (mkfluid 1, inlet) and
    x=length (mkfluid 2, outlet); periodic in y in 3-D."""
    xs = np.arange(0, length + 1e-9, DP)
    zs = np.arange(DP, H + 1e-9, DP)
    ys = np.zeros(1) if dim == 2 else np.arange(0, width - DP / 2, DP)
    gx, gy, gz = np.meshgrid(xs, ys, zs, indexing="ij")
    fl = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    mkf = np.where(np.isclose(fl[:, 0], 0), 2, np.where(np.isclose(fl[:, 0], length), 3, 1))
    h = (math.sqrt(2) if dim == 2 else math.sqrt(3)) * 1.2 * DP
    w_out = outlet_layers * DP
    if bed_end is None:
        bed_end = length - DP / 2 + w_out - 2 * h - DP / 2   # 2h + dp/2 before the end
    bx = np.arange(-0.2, bed_end + 1e-9, DP)
    bgx, bgy, bgz = np.meshgrid(bx, ys, [0.0, -DP], indexing="ij")
    bd = np.stack([bgx.ravel(), bgy.ravel(), bgz.ravel()], axis=1)
    pos = np.concatenate([bd, fl])
    n = pos.shape[0]
    vel = np.zeros((n, 3), np.float32)
    if init_u is not None:
        vel[len(bd):, 0] = init_u(fl[:, 2])
    mass = 1000.0 * DP ** dim
    cs0 = 10 * math.sqrt(9.81 * H)
    B = cs0 ** 2 * 1000 / 7
    # hydrostatic initial fluid density (as gencase does for a column with its top at H)
    rho = np.full(n, 1000.0, np.float32)
    rho[len(bd):] = 1000 * (1 + 1000 * 9.81 * (H - fl[:, 2]) / B) ** (1 / 7)
    particles = dict(pos=pos, vel=vel, rho=rho, idp=np.arange(n, dtype=np.uint32),
                     mk=np.concatenate([np.full(len(bd), 10), mkf]).astype(np.uint16),
                     type=np.concatenate([np.zeros(len(bd)), np.full(len(fl), 3)]).astype(np.uint8))
    ylo, yhi = (-0.05, 0.05) if dim == 2 else (-DP / 2, width - DP / 2)
    const = dict(dim=dim, dp=DP, h=h, rho0=1000.0, B=B, gamma=7.0, cs0=cs0, coefh=1.2,
                 hswl=H, cflnumber=0.2, gravity=np.array([0.0, 0.0, -9.81]),
                 mass_fluid=mass, mass_bound=mass, source_xml="channel_Def.xml",
                 pointmin=np.array([-0.25, ylo, -0.05]),
                 pointmax=np.array([length + 0.3, yhi, 0.5]))
    blocks = [MkBlock(mk=10, type=0, begin=0, count=len(bd), mkbound=0),
              MkBlock(mk=1, type=3, begin=len(bd), count=int((mkf == 1).sum()), mkfluid=0),
              MkBlock(mk=2, type=3, begin=0, count=int((mkf == 2).sum()), mkfluid=1),
              MkBlock(mk=3, type=3, begin=0, count=int((mkf == 3).sum()), mkfluid=2)]
    d3 = "+3d" if dim == 3 else ""
    inout = X("inout", [X("determlimit", value=determlimit),
                        zone(1, "right" + d3, inlet_velocity, 2, 1, inlet_layers),
                        zone(2, "left" + d3, X("imposevelocity", mode=2), 1, outlet_rho,
                             outlet_layers)])
    # the solver's domain is the particle box: room for the outlet buffer beyond the bed's
    # end and for the free surface
    blocks_xml = {"inout": inout,
                  "simulationdomain": X("simulationdomain", [X("posmin", x="default"),
                                                             X("posmax", x="default+0.15",
                                                               z="default+0.3")])}
    if dim == 3:
        blocks_xml["periodic"] = X("periodic", y="true")
    # no viscous friction with the bed (ViscoBoundFactor 0): a uniform flow U, depth H
    params = {"StepAlgorithm": 2, "Visco": 0.01, "ViscoBoundFactor": 0.0, "DensityDT": 1,
              "Kernel": 2}
    return CaseData(name=f"channel{dim}d", particles=particles, constants=const,
                    parameters=params, mk_blocks=blocks, blocks=blocks_xml)


def run(case, outdir, tmax, tout, restart=None):
    from sphsolver.run import run_case
    code, summary = run_case(str(outdir), case, "cpu", {}, stable=True, quiet=True,
                             tmax=tmax, tout=tout, restart=restart)
    assert code == 0
    return summary


def check_bookkeeping(outdir):
    """particles = start + created - removed - excluded at every part, nothing lost."""
    parts = list_parts(outdir)
    first = None
    ids_seen = set()
    for path in parts:
        a, at = read_part(path)
        n = a["pos"].shape[0]
        if first is None:
            first = n
            assert at["inout_start_count"] == n
        created = int(np.sum(at["inout_created_total"]))
        removed = int(np.sum(at["inout_removed_total"]))
        excluded = int(at["excluded_position"] + at["excluded_density"] + at["excluded_movement"])
        assert n == first + created - removed - excluded, path
        assert int(at["excluded_outlet"]) == removed
        assert len(np.unique(a["idp"])) == n
        ids_seen.update(a["idp"].tolist())
    return first


@pytest.fixture(scope="module")
def channel2d(tmp_path_factory):
    out = tmp_path_factory.mktemp("channel2d")
    vel = X("imposevelocity", [X("velocity", v=U)], mode=0)
    case = channel_case(2, 2.0, vel, outlet_layers=6, inlet_layers=4, init_u=lambda z: U + 0 * z)
    run(case, out, tmax=2.5, tout=0.05)
    return out


def sections(path, xs, half=0.1):
    """(discharge per unit width, depth) in slabs |x - xs| < half (mass based)."""
    a, at = read_part(path)
    fl = a["type"] == 3
    x, u = a["pos"][fl, 0], a["vel"][fl, 0]
    m = at["mass_fluid"]
    q, d = [], []
    for s in xs:
        sel = np.abs(x - s) < half
        q.append(np.sum(m * u[sel]) / (1000.0 * 2 * half))
        d.append(np.sum(sel) * m / (1000.0 * 2 * half))
    return np.array(q), np.array(d), at["time"]


def test_channel_discharge_and_depth(channel2d):
    check_bookkeeping(channel2d)
    qs, ds = [], []
    for path in list_parts(channel2d):
        q, d, t = sections(path, [0.3, 0.6, 1.0, 1.4, 1.7])
        if t >= 1.0:
            qs.append(q)
            ds.append(d)
    q = np.mean(qs, axis=0)
    d = np.mean(ds, axis=0)
    err_q = np.abs(q / (U * H) - 1)
    err_d = np.abs(d / H - 1)
    print("discharge error %:", np.round(100 * err_q, 2), " depth error %:", np.round(100 * err_d, 2))
    assert err_q[[1, 3]].max() < 0.03          # two sections, within 3 % of U H
    assert err_d.max() < 0.05                   # depth within 5 % along the channel


def test_channel_counts_per_zone(channel2d):
    a, at = read_part(list_parts(channel2d)[-1])
    created = np.asarray(at["inout_created_total"])
    removed = np.asarray(at["inout_removed_total"])
    # the inlet creates, the outlet removes; both about U H t / dp^2 particles
    expected = U * H * at["time"] / DP ** 2
    assert created[1] == 0 and removed[0] == 0
    assert abs(created[0] / expected - 1) < 0.03
    assert abs(removed[1] / expected - 1) < 0.1


def test_parabolic_inlet_profile_3d(tmp_path):
    prof = (0.3, 0.45, 0.5, 0.0, 0.1, 0.2)
    vel = X("imposevelocity", [X("velocity3", v=prof[0], v2=prof[1], v3=prof[2], z=prof[3],
                                 z2=prof[4], z3=prof[5])], mode=0)
    A = np.array([[z * z, z, 1] for z in prof[3:]])
    a, b, c = np.linalg.solve(A, prof[:3])
    u_of = lambda z: a * z * z + b * z + c
    case = channel_case(3, 0.5, vel, outlet_layers=6, inlet_layers=5, init_u=u_of)
    run(case, tmp_path, tmax=0.4, tout=0.05)
    check_bookkeeping(tmp_path)
    h = case.constants["h"]
    from sphsolver.kernels import kernel_w_np
    x_m = DP / 2 + h                            # one h downstream of the inlet plane
    heights = np.arange(DP, H - DP / 2, DP)      # every particle layer below the surface
    samples = []
    for path in list_parts(tmp_path):
        arr, at = read_part(path)
        if at["time"] < 0.15:
            continue
        fl = arr["type"] == 3
        p, u = arr["pos"][fl], arr["vel"][fl, 0]
        row = []
        for z in heights:
            ys = np.arange(0, 0.2 - DP / 2, DP)
            vals = []
            for y in ys:
                r = np.linalg.norm(p - [x_m, y, z], axis=1)
                w = kernel_w_np(r, h, 2, 3)
                vals.append(np.sum(w * u) / np.sum(w))
            row.append(np.mean(vals))
        samples.append(row)
    measured = np.mean(samples, axis=0)
    rel = np.abs(measured / u_of(heights) - 1)
    print("profile error % by height:", np.round(100 * rel, 2))
    # the lowest row (z = dp) lies within h of the DBC bed, whose repulsion slows it: 4.4 %
    # there, under 1.6 % above (the outlet buffer starts with extrapolated values)
    assert rel[0] < 0.05
    assert rel[1:].max() < 0.02


@pytest.mark.parametrize("algorithm", [1, 2])
def test_restart_continues_bitwise(tmp_path, algorithm):
    """A run restarted from Part_0001 continues with the same zones and counters: its last
    part (particles and inout counters) is bitwise that of the uninterrupted run (Verlet
    and Symplectic)."""
    vel = X("imposevelocity", [X("velocity", v=U)], mode=0)

    def make():
        case = channel_case(2, 0.6, vel, outlet_layers=6, inlet_layers=4,
                            init_u=lambda z: U + 0 * z)
        case.parameters["StepAlgorithm"] = algorithm
        return case
    full, rest = tmp_path / "full", tmp_path / "restart"
    run(make(), full, tmax=0.3, tout=0.1)
    parts = list_parts(full)
    run(make(), rest, tmax=0.3, tout=0.1, restart=parts[1])
    a, at = read_part(parts[-1])
    b, bt = read_part(list_parts(rest)[-1])
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    for k in at:
        if k.startswith("inout_") and not k.endswith("_interval"):
            assert np.array_equal(np.asarray(at[k]), np.asarray(bt[k])), k
    assert np.sum(at["inout_created_total"]) > 0
