"""The rough-bed case (Bartzke et al. 2021) at dp 20 mm against DualSPHysics 5.4.355 on the
same XML (issue "inlet/outlet: the same discharge, particle counts and surface as
DualSPHysics 5.4"; tests/data/dualsphysics/sphere_rough_bed_dp20/, see its SOURCE.md).

The 3-D case with its parabolic inlet (fixed zsurf, refilling 1, fluid entering removed)
and its outlet (extrapolated velocity, hydrostatic density, zsurf calculated from a row of
14 gauges across the outlet, advanced refilling; the outlet starts empty and fills by
refilling, as in DualSPHysics).  sphsolver runs it for 0.05 s (56 steps, parts every
0.01 s) and every part is compared with DualSPHysics's run of the same length: the
particles in the domain and those created by the zones (equal), the discharge through
the inlet and outlet boxes of ``flow_boxes.xml`` (within 2 %), the water level 2h in front
of both zones (same rule for both codes, within 1 %) and the outlet's calculated zsurf
(each of its 14 columns within 1 %).  The measures are defined here once and made the
reference numbers too.  Over 1 s (cases/sphere_rough_bed/README.md) the two runs stay as
close.
"""

import csv
import hashlib
import os

import numpy as np
import pytest

from sphsolver.io import list_parts, read_part
from sphsolver.kernels import kernel_w_np
from sphsolver.physics.inout_gauge import surface_from_gauge
from sphsolver.physics.inout_zsurf_line import gauge_line

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "dualsphysics",
                    "sphere_rough_bed_dp20")
DP = 0.02
H = 1.6 * np.sqrt(3.0) * DP
MASS = 1000.0 * DP ** 3
# FlowTool boxes of cases/sphere_rough_bed/flow_boxes.xml: (x0, x1), (y0, y1), (z0, z1) [m]
BOXES = {"inlet": ((0.10, 0.15), (0.003, 0.297), (0.019, 0.300)),
         "outlet": ((0.99, 1.04), (0.003, 0.297), (0.019, 0.300))}
# gauge lines 2h in front of the inlet (x = 0, n = +x) and outlet (x = 1.14, n = -x) points,
# placed as the outlet's own calculated-zsurf gauge (inout_zsurf_line) but reaching
# z = 0.28 m (that gauge stops at the top of the zone's points, 0.22 m, below the water)
ZONE_POINTS = {"inlet": ((0.0, 0.02, 0.04), (0.0, 0.28, 0.28), (1.0, 0.0, 0.0)),
               "outlet": ((1.14, 0.02, 0.04), (1.14, 0.28, 0.28), (-1.0, 0.0, 0.0))}
TMAX = 0.05
TOUT = 0.01


def box_discharge(pos, vel, rho, fluid, box):
    """Q [m^3/s] through a box: sum of u_x m / rho over the fluid in it, divided by its
    length in x."""
    (x0, x1), (y0, y1), (z0, z1) = box
    inside = fluid & (pos[:, 0] >= x0) & (pos[:, 0] <= x1) & (pos[:, 1] >= y0) & \
        (pos[:, 1] <= y1) & (pos[:, 2] >= z0) & (pos[:, 2] <= z1)
    return float(np.sum(vel[inside, 0] * MASS / rho[inside]) / (x1 - x0))


def surface_levels(pos, rho, fluid, zone):
    """Water level [m] on each gauge column 2h in front of a zone: the fill
    sum m/rho W of the fluid (normal and buffer) at points every dp, surface where it
    falls below 0.5 (sphsolver.physics.inout_gauge.surface_from_gauge)."""
    lo, hi, n = (np.array(v) for v in ZONE_POINTS[zone])
    cols, _, _ = gauge_line(lo, hi, n, 3, DP, 2 * H, lo[2])
    z = lo[2] + DP * np.arange(int((hi[2] - lo[2] + 0.01 * DP) / DP) + 1)
    p, r = pos[fluid], rho[fluid]
    near = np.abs(p[:, 0] - cols[0, 0]) < 2 * H
    p, r = p[near], r[near]
    levels = []
    for c in cols:
        pts = np.repeat(c[None, :], z.size, axis=0)
        pts[:, 2] = z
        d = np.linalg.norm(pts[:, None, :] - p[None, :, :], axis=2)
        w = np.where(d < 2 * H, kernel_w_np(d, H, 2, 3), 0.0)
        fill = (w * (MASS / r)[None, :]).sum(axis=1).astype(np.float32)
        levels.append(surface_from_gauge(z, fill, 0.5))
    return np.array(levels)


def measures(pos, vel, rho, fluid):
    """The compared quantities of one part (``pos`` m, ``vel`` m/s, ``rho`` kg/m^3)."""
    out = {f"q_{k}": box_discharge(pos, vel, rho, fluid, b) for k, b in BOXES.items()}
    for k in ZONE_POINTS:
        out[f"zs_{k}"] = float(np.mean(surface_levels(pos, rho, fluid, k)))
    return out


def reference(name):
    with open(os.path.join(DATA, name)) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    from gencase.cli import default_name, generate
    from sphsolver.run import run_case
    xml = os.path.join(DATA, "case_dp20mm.xml")
    case = generate(xml)
    with open(xml, "rb") as f:
        data = case.case_data(default_name(xml), os.path.abspath(xml),
                              hashlib.sha256(f.read()).hexdigest())
    out = tmp_path_factory.mktemp("rough_bed")
    code, _ = run_case(str(out), data, "cpu", {}, quiet=True, tmax=TMAX, tout=TOUT)
    assert code == 0
    rows = []
    for path in list_parts(str(out)):
        a, at = read_part(path)
        fluid = a["type"] >= 3
        row = {"time": float(at["time"]), "np": a["pos"].shape[0],
               "created": int(np.sum(at["inout_created_total"])),
               "zsurf_columns": np.asarray(at["inout_zsurf_columns"])}
        row.update(measures(a["pos"], a["vel"].astype(np.float64),
                            a["rho"].astype(np.float64), fluid))
        rows.append(row)
    return reference("dsph54_t0.06_tout0.01.csv")[:len(rows)], rows


pytestmark = pytest.mark.validation


def test_particle_counts_every_part(runs):
    ref, got = runs
    assert len(got) == round(TMAX / TOUT) + 1
    for r, g in zip(ref, got):
        assert g["time"] == pytest.approx(r["time"], abs=2e-3)
    # the same counts: the outlet's top row of refilling points (z = 0.22 m) stays
    # above its columns' level float32(0.22) = 0.2199999988 m, the float64 height against
    # the float32 level (inout_zsurf_line.below_zsurf; a float32 test refills that row)
    assert [(g["np"], g["created"]) for g in got] == [(r["np"], r["created"]) for r in ref]


def test_discharge_in_the_boxes(runs):
    ref, got = runs
    for r, g in zip(ref[1:], got[1:]):
        for k in BOXES:
            assert g[f"q_{k}"] == pytest.approx(r[f"q_{k}"], rel=0.02), (r["part"], k)


def test_surface_at_both_zones(runs):
    ref, got = runs
    for r, g in zip(ref[1:], got[1:]):
        for k in ZONE_POINTS:
            assert g[f"zs_{k}"] == pytest.approx(r[f"zs_{k}"], rel=0.01), (r["part"], k)
        cols = [r[f"zsurf_outlet_{c}"] for c in range(14)]
        np.testing.assert_allclose(g["zsurf_columns"], cols, rtol=0.01,
                                   err_msg=f"part {r['part']:g}")
