"""Calculated zsurf across a 3-D zone (inout_zsurf_line): the gauge columns where
DualSPHysics v5.4 puts them, a non-uniform zone starting empty, the column of a
position on the device as on the host, and the test of a height against zsurf (float32
without non-uniform zones, float64 with them)."""

import hashlib
import os

import numpy as np
import warp as wp

from gencase.cli import default_name, generate
from sphsolver.physics.inout import InOut
from sphsolver.physics.inout_zsurf_line import (ZsurfColumns, below_zsurf, column_level,
                                                column_levels_np)

DSPH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "dualsphysics")
DATA = os.path.join(DSPH, "sphere_rough_bed_dp20")
VEL1 = os.path.join(DSPH, "examples", "inletmesh__01_Basic", "CaseJet3dMeshVel1_Def.xml")


def rough_bed_inout(xml=os.path.join(DATA, "case_dp20mm.xml")):
    case = generate(xml)
    with open(xml, "rb") as f:
        data = case.case_data(default_name(xml), os.path.abspath(xml),
                              hashlib.sha256(f.read()).hexdigest())
    return data, InOut.from_case(data, device="cpu")


def test_outlet_gauge_points_and_empty_start_as_dualsphysics():
    data, io = rough_bed_inout()
    inlet, outlet = io.zones
    assert inlet.zsurf_columns == 0 and outlet.zsurf_columns == 14
    points = io.gauges._gauges[1][0].numpy()
    # DualSPHysics 5.4.355's CfgGauge_InitPoints.vtk of this case (float32)
    want = np.loadtxt(os.path.join(DATA, "outlet_gauge_points_dsph54.csv"), delimiter=",",
                      skiprows=1)
    key = lambda a: a[np.lexsort((a[:, 2], a[:, 1], a[:, 0]))]
    np.testing.assert_allclose(key(points), key(want), atol=2e-7)
    # Run.out: "Initial InOut particles: 840" (inlet), "0" (outlet, non-uniform zsurf)
    out = io.initial_particles(data.particles)
    assert io.init_info["buffer_created"] == 840
    assert np.sum(out["type"] == 4) == 840


@wp.kernel
def _levels(cols: ZsurfColumns, z: int, pos: wp.array(dtype=wp.vec3d),
            out: wp.array(dtype=wp.float64)):
    i = wp.tid()
    out[i] = column_level(cols, z, pos[i], wp.float64(-1.0))


def test_column_of_a_position():
    _, io = rough_bed_inout()
    g = io.gauges
    levels = 0.2 + 0.001 * np.arange(14)
    g.push(np.array([0.228, 0.2]), levels)
    y = np.array([-0.05, 0.0, 0.0099, 0.0101, 0.0299, 0.0301, 0.15, 0.2699, 0.2701, 0.35])
    pos = np.stack([np.full(y.size, 1.2), y, np.full(y.size, 0.1)], axis=1)
    col = np.array([0, 0, 0, 0, 0, 1, 7, 12, 13, 13])
    want = levels[col].astype(np.float32).astype(np.float64)
    np.testing.assert_array_equal(g.levels_at(1, pos, levels, 0.2), want)
    np.testing.assert_array_equal(column_levels_np(levels, g.col_origin[1], g.col_axis[1], pos),
                                  want)
    out = wp.zeros(y.size, dtype=wp.float64, device="cpu")
    wp.launch(_levels, dim=y.size, inputs=[g.columns, 1, wp.array(pos, dtype=wp.vec3d,
                                                                    device="cpu"), out],
              device="cpu")
    np.testing.assert_array_equal(out.numpy(), want)
    wp.launch(_levels, dim=y.size, inputs=[g.columns, 0, wp.array(pos, dtype=wp.vec3d,
                                                                    device="cpu"), out],
              device="cpu")
    assert np.all(out.numpy() == -1.0)          # the inlet: uniform, its own level


@wp.kernel
def _below(cols: ZsurfColumns, z: int, pos: wp.array(dtype=wp.vec3d), uniform: wp.float64,
           out: wp.array(dtype=wp.int32)):
    i = wp.tid()
    out[i] = int(below_zsurf(cols, z, pos[i], uniform))


def _below_device(g, zone, pos, uniform):
    out = wp.zeros(pos.shape[0], dtype=wp.int32, device="cpu")
    wp.launch(_below, dim=pos.shape[0], inputs=[g.columns, zone, wp.array(
        pos, dtype=wp.vec3d, device="cpu"), wp.float64(uniform), out], device="cpu")
    return out.numpy().astype(bool)


def test_height_below_zsurf_in_float32_without_nonuniform_zones():
    """CaseJet3dMeshVel1 (one zone, fixed zsurf 0.3 m): heights within float32 rounding of
    0.3 are below it (as DualSPHysics's float(z) <= Zsurf); the rough bed (an outlet with
    14 columns): the height in float64 against the float32 level, of a column or of the
    uniform inlet (0.35 m is above float32(0.35) = 0.34999999 m)."""
    _, io = rough_bed_inout(VEL1)
    g = io.gauges
    assert g.single
    z = np.array([0.3, 0.30000000000000004, 0.3 + 1e-8, 0.3 + 1e-7, 0.29])
    pos = np.stack([np.zeros(z.size), np.full(z.size, 1.0), z], axis=1)
    want = np.array([True, True, True, False, True])
    np.testing.assert_array_equal(g.below_at(0, pos, g.pull_columns(), 0.3), want)
    np.testing.assert_array_equal(_below_device(g, 0, pos, 0.3), want)

    _, io = rough_bed_inout()
    g = io.gauges
    assert not g.single
    levels = np.full(14, 0.3)
    g.push(np.array([0.3, 0.3]), levels)
    want64 = np.array([True, True, True, False, True])     # against float32(0.3) = 0.30000001
    pos[:, 0], pos[:, 1] = 1.2, 0.15
    np.testing.assert_array_equal(g.below_at(1, pos, levels, 0.3), want64)
    np.testing.assert_array_equal(_below_device(g, 1, pos, 0.3), want64)
    # the inlet, uniform: the same test against its float32 level
    np.testing.assert_array_equal(g.below_at(0, pos, levels, 0.3), want64)
    np.testing.assert_array_equal(_below_device(g, 0, pos, 0.3), want64)
    np.testing.assert_array_equal(g.below_at(0, pos, levels, 0.35), [True] * 5)
    pos[:, 2] = 0.35
    np.testing.assert_array_equal(g.below_at(0, pos[:1], levels, 0.35), [False])
    np.testing.assert_array_equal(_below_device(g, 0, pos[:1], 0.35), [False])
