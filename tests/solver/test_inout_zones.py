"""Inlet/outlet zones: XML parsing, checks, geometry and imposed profiles (PHYSICS.md §8.1-8.3)."""

import math

import numpy as np
import pytest
from lxml import etree

from sphsolver.errors import InputError
from sphsolver.io import XmlNode
from sphsolver.physics.inout_imposed import (TimeTable, VelocitySpec, eval_profile,
                                             profile_coefficients)
from sphsolver.physics.inout_points import euler_matrix, rotation_matrix
from sphsolver.physics.inout_reader import (BEHAVIOUR_INLET, BEHAVIOUR_OUTLET,
                                            BEHAVIOUR_REVERSE, BEHAVIOUR_UNKNOWN)
from sphsolver.physics.inout_zones import CaseGeometry, flow_to_vel, parse_inout

DP = 0.02


def xml_node(text: str) -> XmlNode:
    """XmlNode tree (as gencase stores it) from XML text, with source lines."""
    def conv(e):
        return XmlNode(tag=e.tag, attrib=dict(e.attrib),
                       children=[conv(c) for c in e if isinstance(c.tag, str)],
                       text=(e.text or "").strip(), line=e.sourceline or 0)
    return conv(etree.fromstring(text.strip().encode()))


def geometry(dim=2, with_faces=True):
    """A 2-m channel: fluid mkfluid 0 (mk 1) with faces mkfluid 1 (x=0) and 2 (x=2)."""
    xs = np.arange(0, 2.0 + 1e-9, DP)
    zs = np.arange(DP, 0.2 + 1e-9, DP)
    if dim == 2:
        gx, gz = np.meshgrid(xs, zs, indexing="ij")
        pos = np.stack([gx.ravel(), np.zeros(gx.size), gz.ravel()], axis=1)
    else:
        ys = np.arange(0, 0.1 + 1e-9, DP)
        gx, gy, gz = np.meshgrid(xs, ys, zs, indexing="ij")
        pos = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    mk = np.ones(pos.shape[0], dtype=np.uint16)
    if with_faces:
        mk[np.isclose(pos[:, 0], 0)] = 2
        mk[np.isclose(pos[:, 0], 2.0)] = 3
    h = (math.sqrt(2) if dim == 2 else math.sqrt(3)) * 1.2 * DP
    return CaseGeometry(dim=dim, dp=DP, h=h, rho0=1000.0, B=1000 * 14.0 ** 2 / 7, gamma=7.0,
                        gravity=np.array([0, 0, -9.81]), pos=pos, mk=mk,
                        type=np.full(pos.shape[0], 3, dtype=np.uint8),
                        domain_min=np.array([-0.5, -0.5, -0.1]),
                        domain_max=np.array([2.5, 0.6, 1.0]),
                        fluid_mk_first=1, mkfluid_to_mk={0: 1, 1: 2, 2: 3})


def zone_xml(shape, vel='<imposevelocity mode="0"><velocity v="0.5"/></imposevelocity>',
             extra="", refilling=1, treatment=2, layers=4, zone="zone2d"):
    return (f"<inoutzone><refilling value='{refilling}'/><inputtreatment value='{treatment}'/>"
            f"<layers value='{layers}'/><{zone}>{shape}</{zone}>{vel}{extra}</inoutzone>")


def parse(zones, dim=2, head="", source="case_Def.xml", base_dir=""):
    text = "<inout>\n" + head + "\n".join(zones) + "\n</inout>"
    return parse_inout(xml_node(text), geometry(dim), source=source, base_dir=base_dir)


PARTICLES_LEFT = "<particles mkfluid='1' direction='right'/>"
PARTICLES_RIGHT = "<particles mkfluid='2' direction='left'/>"


def test_particles_zone_points_plane_and_box():
    cfg = parse([zone_xml(PARTICLES_LEFT)])
    z = cfg.zones[0]
    assert z.points.shape == (10, 3)
    assert np.allclose(z.points[:, 0], 0.0)
    assert np.allclose(z.direction, [1, 0, 0])
    assert np.allclose(z.plane_point[0], DP / 2)
    assert z.width == pytest.approx(4 * DP)
    # box limit: dp/2 laterally around the points, back to layers*dp behind them (and
    # extended to -inf along -x, away from the free centre)
    assert z.box_max[0] == pytest.approx(DP / 2)
    assert z.box_min[2] == pytest.approx(DP - DP / 2)
    assert z.box_max[2] == pytest.approx(0.2 + DP / 2)
    assert z.behaviour == BEHAVIOUR_INLET
    x = np.array([[-0.01, 0, 0.1], [0.011, 0, 0.1], [-0.01, 0, 0.25]])
    assert z.in_zone(x).tolist() == [True, False, False]


def test_box_limit_without_free_centre_extension():
    cfg = parse([zone_xml(PARTICLES_LEFT)], head="<useboxlimit value='false'/>")
    z = cfg.zones[0]
    assert z.box_min[0] == pytest.approx(-4 * DP)        # not extended
    assert z.in_zone(np.array([[-0.01, 0, 0.5]]), use_box_limit=False).tolist() == [True]


def test_line_zone_spacing_stretched_and_default_direction():
    # length 0.1995: 9 dp + 0.0195 > 0.95 dp -> 10 intervals of 0.01995
    cfg = parse([zone_xml("<line><point x='0.5' z='0.01'/><point2 x='0.5' z='0.2095'/></line>")])
    z = cfg.zones[0]
    assert z.points.shape[0] == 11
    assert np.allclose(np.diff(z.points[:, 2]), 0.01995)
    # default direction: (-v.z, 0, v.x) with v = point2 - point1 -> (-1, 0, 0)
    assert np.allclose(z.direction, [-1, 0, 0])
    cfg = parse([zone_xml("<line><point x='0.5' z='0.01'/><point2 x='0.5' z='0.2'/>"
                          "<direction x='1' z='0'/></line>")])
    assert cfg.zones[0].points.shape[0] == 10
    assert np.allclose(cfg.zones[0].direction, [1, 0, 0])


def test_line_rotation_about_first_point():
    cfg = parse([zone_xml("<line><point x='1' z='0.1'/><point2 x='1' z='0.3'/>"
                          "<direction x='1' z='0'/><rotate angle='90' anglesunits='degrees'/>"
                          "</line>")])
    z = cfg.zones[0]
    # angle 90 about +y through (1, 0.1), clockwise as JMatrix4d::MatrixRot:
    # (dx, dz) -> (-dz, dx): the line now runs along -x, the direction (1,0,0) -> (0,0,1)
    assert np.allclose(z.points[:, 2], 0.1)
    assert np.allclose(z.points[-1, 0], 0.8)
    assert np.allclose(z.direction, [0, 0, 1], atol=1e-12)


def test_box_and_circle_zones_3d():
    box = ("<box><point x='0.3' y='0.0' z='0.02'/><size x='0' y='0.1' z='0.1'/>"
           "<direction x='1' y='0' z='0'/></box>")
    circle = ("<circle><point x='1.0' y='0.05' z='0.1'/><radius v='0.05'/>"
              "<direction x='0' y='0' z='-1'/></circle>")
    cfg = parse([zone_xml(box, zone="zone3d"), zone_xml(circle, zone="zone3d")], dim=3)
    b, c = cfg.zones
    assert b.points.shape[0] == 6 * 6
    assert np.allclose(b.points[:, 0], 0.3)
    assert b.box_min[1] == pytest.approx(-DP / 2) and b.box_max[1] == pytest.approx(0.1 + DP / 2)
    # circle: rings every dp (nra = int((r + dp/4)/dp) = 2), points every ~dp on each ring
    radii = np.linalg.norm(c.points[:, :2] - [1.0, 0.05], axis=1)
    assert set(np.round(radii, 6)) == {0.0, 0.025, 0.05}
    assert c.points.shape[0] == 1 + int((2 * math.pi * 0.025 + DP / 2) / DP) + \
        int((2 * math.pi * 0.05 + DP / 2) / DP)
    assert np.allclose(c.points[:, 2], 0.1)


def test_box_rotateaxis_rotates_points_and_direction():
    box = ("<box><point x='1.0' y='0.0' z='0.2'/><size x='0.1' y='0.1' z='0'/>"
           "<direction x='0' y='0' z='-1'/>"
           "<rotateaxis angle='90' anglesunits='degrees'><point1 x='1' y='0' z='0.2'/>"
           "<point2 x='1' y='1' z='0.2'/></rotateaxis></box>")
    z = parse([zone_xml(box, zone="zone3d")], dim=3).zones[0]
    # angle 90 about +y through (1, *, 0.2), clockwise: -z -> +x; points in the plane x = 1
    assert np.allclose(z.direction, [1, 0, 0], atol=1e-12)
    assert np.allclose(z.points[:, 0], 1.0)


def test_rotation_conventions():
    R = rotation_matrix((0, 0, 1), 90)
    assert np.allclose(R @ [1, 0, 0], [0, 1, 0])
    # the jet of DualSPHysics's CaseAngleInlet3D: direction (0,-1,0), rotateaxis 35 deg about
    # +x -> tilted upwards (so that it falls onto the plate in front of it)
    assert np.allclose(rotation_matrix((1, 0, 0), -35) @ [0, -1, 0],
                       [0, -math.cos(math.radians(35)), math.sin(math.radians(35))])
    # intrinsic ZYZ == extrinsic ZYZ with the angles reversed
    a = (30, 45, -10)
    assert np.allclose(euler_matrix(a, "ZYZ", True), euler_matrix(a[::-1], "ZYZ", False))


def test_custom_direction_and_plane_check():
    cfg = parse([zone_xml("<particles mkfluid='1' direction='custom'><direction x='1' z='0'/>"
                          "</particles>")])
    assert np.allclose(cfg.zones[0].direction, [1, 0, 0])
    with pytest.raises(InputError, match="same line orthogonal"):
        parse([zone_xml("<particles mkfluid='1' direction='top'/>")])


@pytest.mark.parametrize("zone,msg,line", [
    (zone_xml(PARTICLES_LEFT, treatment=5), "inputtreatment 5 is not valid", 2),
    (zone_xml(PARTICLES_LEFT, layers=0), "layers 0", 2),
    (zone_xml("<particles mkfluid='7' direction='right'/>"), "no fluid particles with mkfluid=7", 2),
    (zone_xml("<particles mkfluid='1' direction='up'/>"), "direction=\"up\"", 2),
    (zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='7'/>"), "mode=\"7\"", 2),
    (zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='0'><velocity v='-1'/>"
              "</imposevelocity>", treatment=2), "invalid for an outlet", 2),
    (zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='1'><velocitytimes>"
              "<timevalue time='0' v='1'/><timevalue time='1' v='-1'/></velocitytimes>"
              "</imposevelocity>", treatment=1, refilling=1), "invalid for a reverse", 2),
    (zone_xml(PARTICLES_LEFT, extra="<imposerhop mode='1'/>"), "hydrostatic density needs", 2),
    (zone_xml(PARTICLES_LEFT, extra="<imposezsurf mode='2'><zsurf0 value='0.2'/></imposezsurf>",
              refilling=1), "refilling 1", 2),
    (zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='0'><jetcircle v='1' distance='0.1' "
              "radius='0.1'/></imposevelocity>"), "jetcircle", 2),
    (zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='0'><velocity v='#vin'/>"
              "</imposevelocity>"), "is not a number", 2),
    (zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='0'><velocity3 v='0' v2='1' v3='2' "
              "z='0.1' z2='0.1' z3='0.2'/></imposevelocity>"), "heights", 2),
    (zone_xml(PARTICLES_LEFT, extra="<userefilling value='true'/>"), "v4 option", 2),
    (zone_xml(PARTICLES_LEFT, extra="<imposerhopp mode='0'/>"), "did you mean", 2),
    (zone_xml(PARTICLES_LEFT, zone="zone3d"), "<zone3d> in a 2-D case", 2),
    # DualSPHysics: "RefillingMode==SimpleZsurf is invalid with ZSurface==Variable"
    (zone_xml(PARTICLES_LEFT, extra="<imposezsurf mode='1'><zsurftimes>"
              "<timevalue time='0' zsurf='0.2'/><timevalue time='1' zsurf='0.25'/>"
              "</zsurftimes></imposezsurf>"), "is invalid with a variable zsurf", 1),
    (zone_xml("<line><point x='-0.45' z='0.1'/><point2 x='-0.45' z='0.2'/>"
              "<direction x='1' z='0'/></line>"), "outside the domain", 2),
])
def test_bad_input_names_file_line_and_valid(zone, msg, line):
    with pytest.raises(InputError) as info:
        parse([zone])
    err = info.value
    assert msg in str(err)
    assert err.file == "case_Def.xml"
    assert err.line is not None and err.line >= line
    assert err.valid


def test_required_elements():
    for tag in ("refilling", "inputtreatment", "layers"):
        text = zone_xml(PARTICLES_LEFT).replace(f"<{tag} ", f"<_{tag} ")
        with pytest.raises(InputError, match=f"needs <{tag}"):
            parse([text])
    with pytest.raises(InputError, match="needs <imposevelocity"):
        parse([zone_xml(PARTICLES_LEFT, vel="")])
    with pytest.raises(InputError, match="no active <inoutzone>"):
        parse([])


def test_global_options_and_inactive_zone():
    head = ("<memoryresize size0='3' size='5'/><determlimit value='1e-3'/>"
            "<extrapolatemode value='3'/><refillingrate value='4'/>"
            "<useboxlimit value='true'><freecentre x='1' y='0' z='0.1'/></useboxlimit>")
    off = zone_xml(PARTICLES_RIGHT).replace("<inoutzone>", "<inoutzone active='false'>")
    cfg = parse([zone_xml(PARTICLES_LEFT), off], head=head)
    assert len(cfg.zones) == 1
    assert cfg.determ_limit == 1e-3 and cfg.extrapolate_mode == 3
    assert cfg.refilling_rate == 4 and cfg.memory_resize == (3.0, 5.0)
    assert np.allclose(cfg.free_centre, [1, 0, 0.1])
    with pytest.raises(InputError, match="extrapolatemode 4"):
        parse([zone_xml(PARTICLES_LEFT)], head="<extrapolatemode value='4'/>")


def test_behaviour_from_velocity_range():
    mk = lambda v: parse([zone_xml(PARTICLES_LEFT, vel=v, treatment=1, refilling=2)]).zones[0]
    assert mk("<imposevelocity mode='0'><velocity v='-0.5'/></imposevelocity>").behaviour == \
        BEHAVIOUR_OUTLET
    assert mk("<imposevelocity mode='2'/>").behaviour == BEHAVIOUR_UNKNOWN
    assert mk("<imposevelocity mode='1'><velocitytimes><timevalue time='0' v='1'/>"
              "<timevalue time='1' v='-1'/></velocitytimes></imposevelocity>").behaviour == \
        BEHAVIOUR_REVERSE


def test_profiles_fixed():
    lin = profile_coefficients(1, (1.0, 3.0, 2.0, 3.0))
    assert eval_profile(1, lin, [2.0, 2.5, 3.0, 4.0]).tolist() == pytest.approx([1, 2, 3, 5])
    par = profile_coefficients(2, (0.0, 0.608, 3.0, 4.0, 4.5, 5.0))
    v = eval_profile(2, par, [4.0, 4.5, 5.0, 3.0])
    assert v[:3].tolist() == pytest.approx([0.0, 0.608, 3.0], abs=2e-5)
    # no clamping: extrapolated outside [z1, z3]
    a, b, c = (float(x) for x in par[:3])
    assert v[3] == pytest.approx(a * 9 + b * 3 + c, rel=1e-4)
    assert v.dtype == np.float32


def test_variable_velocity_interpolates_profiles_in_time(tmp_path):
    csv = tmp_path / "vel3.csv"
    csv.write_text("time;v;v2;v3;z;z2;z3\n0;0;1;2;0;0.1;0.2\n2;0;2;4;0;0.1;0.2\n")
    cfg = parse([zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='1'><velocityfile3 "
                          "file='vel3.csv'/></imposevelocity>")], base_dir=str(tmp_path))
    v = cfg.zones[0].velocity
    assert v.speed(np.array([0.1]), 1.0)[0] == pytest.approx(1.5, rel=1e-5)
    assert v.speed(np.array([0.2]), 5.0)[0] == pytest.approx(4.0, rel=1e-5)   # constant after
    assert v.speed(np.array([0.2]), -1.0)[0] == pytest.approx(2.0, rel=1e-5)  # before
    xmllist = ("<imposevelocity mode='1'><velocitytimes><timevalue time='0' v='2'/>"
               "<timevalue time='2' v='0'/><timevalue time='2.5' v='0'/>"
               "<timevalue time='4.5' v='2'/></velocitytimes></imposevelocity>")
    v = parse([zone_xml(PARTICLES_LEFT, vel=xmllist)]).zones[0].velocity
    assert [float(v.speed(np.array([0.1]), t)[0]) for t in (0, 1, 2.2, 3.5, 9)] == \
        pytest.approx([2, 1, 0, 1, 2])


def test_velocity_file_errors_name_the_file(tmp_path):
    (tmp_path / "bad.csv").write_text("time;v\n0;1\nx;y\n")
    with pytest.raises(InputError) as info:
        parse([zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='1'><velocityfile "
                        "file='bad.csv'/></imposevelocity>")], base_dir=str(tmp_path))
    assert info.value.file.endswith("bad.csv") and info.value.line == 3
    with pytest.raises(InputError, match="not found"):
        parse([zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='1'><velocityfile "
                        "file='none.csv'/></imposevelocity>")], base_dir=str(tmp_path))


def test_zsurf_modes(tmp_path):
    (tmp_path / "zs.csv").write_text("#time;zsurf\n0;0.1\n1;0.3\n")
    fixed = parse([zone_xml(PARTICLES_LEFT, extra="<imposerhop mode='1'/><imposezsurf mode='0'>"
                            "<zsurf value='0.15'/><remove value='true'/></imposezsurf>")])
    zs = fixed.zones[0].zsurf
    assert zs.value == 0.15 and zs.remove and zs.at(3.0, 0) == 0.15
    var = parse([zone_xml(PARTICLES_LEFT, refilling=0, extra="<imposezsurf mode='1'>"
                          "<zsurffile file='zs.csv'/></imposezsurf>")], base_dir=str(tmp_path))
    assert var.zones[0].zsurf.at(0.5, 0) == pytest.approx(0.2)
    calc = parse([zone_xml(PARTICLES_LEFT, refilling=2, extra="<imposezsurf mode='2'>"
                           "<zsurf0 value='0.2'/><zsurffit valuedp='1'/></imposezsurf>")])
    z = calc.zones[0]
    assert z.zsurf.value == 0.2 and z.zsurf.fit == pytest.approx(DP)
    assert z.zsurf.zmin == pytest.approx(DP)          # zone bottom by default
    assert z.gauge_point[0] > z.plane_point[0]          # in front of the zone, in the fluid
    undefined = parse([zone_xml(PARTICLES_LEFT)]).zones[0].zsurf
    assert not undefined.defined and undefined.at(0, 0) == math.inf


def test_flow_velocity_conversion():
    # 2D: one point carries dp^2*ratio per particle; 1 l/s through 10 points
    f = flow_to_vel(2, 0.02, 1.0, 10)
    # v * (10 points * dp per point) = Q in m^2/s per metre ... DualSPHysics: 0.01 m^2 per litre
    assert f == pytest.approx(np.float32(0.01 / (0.02 * 0.02) / 10 * 0.02))
    cfg = parse([zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='0'><flowvelocity "
                          "active='true' units='l/s' ratio='1'/><velocity v='2'/>"
                          "</imposevelocity>")])
    assert cfg.zones[0].velocity.flow_active
    with pytest.raises(InputError, match="uniform"):
        parse([zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='0'><flowvelocity "
                        "active='true'/><velocity2 v='1' v2='2' z='0' z2='1'/>"
                        "</imposevelocity>")])


def test_grid_velocity_file(tmp_path):
    lines = ["fmtversion;grid_dpx;grid_dpz;grid_nx;grid_nz;vars", "1;1;0.1;1;3;velx",
             "time;vx_x0_z0;vx_x0_z1;vx_x0_z2", "0;0;1;2", "1;0;2;4"]
    (tmp_path / "grid.csv").write_text("\n".join(lines) + "\n")
    cfg = parse([zone_xml(PARTICLES_LEFT, vel="<imposevelocity mode='3'><gridveldata "
                          "file='grid.csv'/></imposevelocity>")], base_dir=str(tmp_path))
    g = cfg.zones[0].velocity.grid
    v = g.interpolate(0.5, np.array([[0, 0, 0.05], [0, 0, 0.2], [0, 0, 0.5]]))
    assert v[:, 0].tolist() == pytest.approx([0.75, 3.0, 3.0])
    assert cfg.zones[0].behaviour == BEHAVIOUR_UNKNOWN


def test_time_table_bracket():
    t = TimeTable(times=np.array([0.0, 1.0, 3.0]), values=np.array([[0.0], [1.0], [5.0]]))
    assert t.at(2.0)[0] == pytest.approx(3.0)
    assert t.at(-1)[0] == 0 and t.at(10)[0] == 5
    spec = VelocitySpec(mode=1, profile=0, table=t)
    assert spec.vel_range() == (0.0, 5.0)


def test_calculated_zsurf_needs_horizontal_direction():
    line = ("<line><point x='0.5' z='0.3'/><point2 x='1.0' z='0.3'/>"
            "<direction x='0' z='-1'/></line>")
    with pytest.raises(InputError, match="horizontal"):
        parse([zone_xml(line, refilling=2, extra="<imposezsurf mode='2'><zsurf0 value='0.2'/>"
                        "</imposezsurf>")])
