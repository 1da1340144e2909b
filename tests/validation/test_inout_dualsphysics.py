"""Inlet/outlet against DualSPHysics 5.4.355 on the same XML (issue "inlet/outlet: the same
discharge, particle counts and surface as DualSPHysics 5.4"; PHYSICS.md §8).

2-D channel 2 m long, 0.2 m deep at dp 0.02 m (tests/data/dualsphysics/inout_channel/, see
its SOURCE.md), Symplectic, Wendland, artificial viscosity, DBC:

- ``base``: uniform inlet 0.5 m/s (fixed zsurf, hydrostatic density, refilling 0, fluid
  entering removed) at x = 0; outlet at x = 2 m with extrapolated velocity and density,
  zsurf calculated from the fluid in front of it, refilling 0, fluid entering converted;
- ``tallout``: parabolic inlet, refilling 1; outlet with hydrostatic density below its
  calculated zsurf and advanced refilling, its points 3 dp above the water so that its
  gauge finds the surface (which then sets the buffer density and the refilling).

sphsolver runs each XML through gencase for 0.6 s (13 parts; the reference files hold 3 s)
and is compared part by part with DualSPHysics's numbers: the particles in the domain,
created and removed by the zones equal at every part, the outlet's calculated zsurf within
0.1 % and the discharge per unit width at x = 0.5, 1 and 1.5 m (sum u V / 4dp in a slab 4dp
wide) averaged over t = 0.3-0.6 s within 0.5 % (DualSPHysics's own spread there, its
neighbour cells of side h against 2h: the same counts, zsurf within 1.4e-5, Q within
0.36 %; sphsolver: Q within 1.3e-5, zsurf within 3.1e-5).  DualSPHysics's CPU runs are
deterministic here (1 and 2 OpenMP threads give the same numbers).

Run step by step, the two codes now first differ in ``tallout`` at t = 0.802 s (step
1852: an outlet buffer particle 2e-5 m deeper in sphsolver leaves the buffer one step
earlier), by when the positions of the two runs are as far apart as DualSPHysics's h-cell
and 2h-cell runs (median 8e-6 m against 7e-6 m at 0.8 s): round-off amplified by the flow.
The earlier divergence (t = 0.40 s, an outlet refilling particle created 1.75e-5 m inside
the buffer width by sphsolver only) came from the outlet's extrapolated velocity: the
ghost node of a buffer particle on the lattice falls on a fluid particle, and
DualSPHysics's float32 plane puts it 1e-8 m off that particle, which it counts (sphsolver
left it out: 0.384 instead of 0.372 m/s at the bottom at t = 0, see
``test_outlet_buffer_initial_velocity``).  The reference files hold 3 s; SOURCE.md has the
comparison over 3 s, where sphsolver drifts from DualSPHysics about as far as DualSPHysics
does from itself.
"""

import csv
import hashlib
import os

import numpy as np
import pytest

from sphsolver.io import list_parts, read_part

pytestmark = pytest.mark.validation

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "dualsphysics",
                    "inout_channel")
DP = 0.02
STATIONS = (0.5, 1.0, 1.5)
TMAX = 0.6
Q_FROM = 0.3
TOUT = 0.05


def reference_full(name):
    with open(os.path.join(DATA, f"{name}_dsph54.csv")) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def reference(name):
    return [r for r in reference_full(name) if r["time"] <= TMAX + TOUT / 2]


def discharge(pos, vel, rho, fluid, mass):
    x = pos[:, 0]
    return [float(np.sum((mass / rho * vel[:, 0])[fluid & (np.abs(x - s) < 2 * DP)]) / (4 * DP))
            for s in STATIONS]


def run_channel(name, out, tmax=TMAX):
    from gencase.cli import default_name, generate
    from sphsolver.run import run_case
    xml = os.path.join(DATA, f"{name}_Def.xml")
    case = generate(xml)
    with open(xml, "rb") as f:
        data = case.case_data(default_name(xml), os.path.abspath(xml),
                              hashlib.sha256(f.read()).hexdigest())
    code, _ = run_case(str(out), data, "cpu", {}, quiet=True, tmax=tmax, tout=TOUT)
    assert code == 0
    rows = []
    for path in list_parts(str(out)):
        a, at = read_part(path)
        fluid = a["type"] >= 3
        rows.append({"time": float(at["time"]), "np": a["pos"].shape[0],
                     "created": int(np.sum(at["inout_created_total"])),
                     "removed": int(np.sum(at["inout_removed_total"])),
                     "q": discharge(a["pos"], a["vel"], a["rho"], fluid, at["mass_fluid"]),
                     "zsurf_outlet": float(np.asarray(at["inout_zsurf_current"])[1])})
    return rows


@pytest.fixture(scope="module", params=["base", "tallout"])
def channel(request, tmp_path_factory):
    name = request.param
    return name, reference(name), run_channel(name, tmp_path_factory.mktemp(name))


def test_particle_counts_every_part(channel):
    name, ref, got = channel
    assert len(got) == len(ref)
    for r, g in zip(ref, got):
        assert g["time"] == pytest.approx(r["time"], abs=2e-5)   # the same step (dt ~4.5e-4 s)
        for key in ("np", "created", "removed"):
            assert g[key] == r[key], (name, r["part"], key, g[key], r[key])


def test_discharge_at_stations(channel):
    name, ref, got = channel
    window = [k for k, r in enumerate(ref) if Q_FROM - 1e-6 <= r["time"] <= TMAX + 1e-6]
    for s, x in enumerate(STATIONS):
        q_ref = np.mean([ref[k][f"q_x{x:g}"] for k in window])
        q_got = np.mean([got[k]["q"][s] for k in window])
        assert q_got == pytest.approx(q_ref, rel=0.005), (name, x, q_got, q_ref)


def test_outlet_zsurf_every_part(channel):
    name, ref, got = channel
    for r, g in zip(ref[1:], got[1:]):
        assert g["zsurf_outlet"] == pytest.approx(r["zsurf_outlet"], rel=1e-3), (name, r["part"])


def test_outlet_buffer_initial_velocity(tmp_path):
    """``tallout`` at t = 0: the extrapolated velocity of each of the 40 outlet buffer
    particles (Shepard sums at the ghost node, zeroth order with determlimit 1e+3) equals
    DualSPHysics's ``Part_0000`` (``tallout_outlet_part0_dsph54.csv``) to 1e-6 m/s.  The
    buffer particles sit on the lattice, their ghost nodes on fluid particles: from the
    zone's float32 plane the ghost node lands ~1e-8 m off that particle, which counts in
    the sums as in DualSPHysics (left out, the bottom row would get 0.384 m/s instead of
    0.372)."""
    with open(os.path.join(DATA, "tallout_outlet_part0_dsph54.csv")) as f:
        ref = {int(r["idp"]): r for r in csv.DictReader(f)}
    run_channel("tallout", tmp_path, tmax=0.001)
    a, at = read_part(list_parts(str(tmp_path))[0])
    assert float(at["time"]) == 0.0
    buf = np.nonzero((a["type"] == 4) & (a["pos"][:, 0] > 1.99))[0]
    assert sorted(int(i) for i in a["idp"][buf]) == sorted(ref)
    for i in buf:
        r = ref[int(a["idp"][i])]
        assert a["pos"][i, 0] == pytest.approx(float(r["x"]), abs=1e-6)
        assert a["pos"][i, 2] == pytest.approx(float(r["z"]), abs=1e-6)
        assert a["vel"][i, 0] == pytest.approx(float(r["u"]), abs=1e-6), int(a["idp"][i])
        assert a["vel"][i, 2] == pytest.approx(float(r["w"]), abs=1e-6)


def test_variable_inlet_velocity_file_and_zsurf_times():
    """``vardata``: ``base`` with the inlet's velocity from a file (``<velocityfile>``,
    time;v: 0.5 -> 0.8 m/s over 0.3 s, held, down to 0.6 m/s at 1 s) and a variable zsurf
    (``<zsurftimes>``: 0.2 -> 0.23 m over 0.4 s, particles above it removed; advanced
    refilling, as DualSPHysics refuses simple-zsurf refilling with a variable zsurf) over the
    full 1 s: the inlet buffer's velocity at every part equals DualSPHysics's (the file's
    value at the part's time, in both codes) to 1e-6 m/s, the density of its lowest row
    (hydrostatic below the zsurf of the time) DualSPHysics's to 0.005 kg/m^3, and the particles in the domain, created and
    removed within 1 % (the particles created: DualSPHysics's at every part to 0.65 s and at
1 s, elsewhere at most one inlet column of 10 apart).  (The discharge
    in the 4 dp slabs is not compared here: the bore the ramp sends down the channel passes
    the stations, and the slab sums differ part by part by up to 8 % as it passes.)"""
    import tempfile
    ref_rows = reference_full("vardata")
    with open(os.path.join(DATA, "vardata_inlet_dsph54.csv")) as f:
        inlet = [{k: float(v) for k, v in r.items()}
                 for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    table = np.loadtxt(os.path.join(DATA, "inlet_velocity.csv"), delimiter=";", skiprows=1)
    file_u = lambda t: float(np.interp(t, table[:, 0], table[:, 1]))
    out = tempfile.mkdtemp()
    got = run_channel("vardata", out, tmax=1.0)
    assert len(got) == len(ref_rows) == len(inlet) == 21
    for k, path in enumerate(list_parts(out)):
        a, at = read_part(path)
        sel = (a["type"] >= 3) & (a["pos"][:, 0] < 0)
        r, g = ref_rows[k], got[k]
        assert g["time"] == pytest.approx(r["time"], abs=2e-3)
        if k >= 1:
            # both codes impose the file's value at the part's own time
            assert inlet[k]["u_mean"] == pytest.approx(file_u(inlet[k]["time"]), abs=1e-6)
            assert sel.sum() >= 30
            # the hydrostatic density below the zsurf of the part's time (1.57 kg/m^3 more
            # at the bottom when it has risen by 0.03 m)
            z = a["pos"][sel, 2]
            bottom = np.abs(z - inlet[k]["z_bottom"]) < 1e-6
            assert bottom.any()
            np.testing.assert_allclose(a["rho"][sel][bottom], inlet[k]["rho_bottom"], rtol=0,
                                       atol=5e-3)
            np.testing.assert_allclose(a["vel"][sel, 0], file_u(float(at["time"])), rtol=0,
                                       atol=1e-6)
        assert abs(g["np"] - r["np"]) <= 0.01 * r["np"], (k, g["np"], r["np"])
        # the inlet creates a column of 10 particles at a time: at most one column apart
        assert abs(g["created"] - r["created"]) <= 10, (k, g["created"], r["created"])
        assert abs(g["removed"] - r["removed"]) <= 0.02 * ref_rows[-1]["removed"], k
    assert [g["created"] for g in got[:14]] == [r["created"] for r in ref_rows[:14]]
    assert got[-1]["created"] == ref_rows[-1]["created"] == 360
