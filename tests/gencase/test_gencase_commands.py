"""Commands beyond the conformance probes: each checked against an equivalent case."""

import numpy as np

from gencase.cli import generate

HEAD = """<case><casedef><constantsdef><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" />
<hswl value="0" auto="true" /><gamma value="7" /><speedsystem value="0" auto="true" />
<coefsound value="20" /><speedsound value="0" auto="true" /><coefh value="1.0" />
<cflnumber value="0.2" /></constantsdef><mkconfig boundcount="240" fluidcount="9" />
<geometry><definition dp="0.05"><pointmin x="-0.1" y="-0.1" z="-0.1" />
<pointmax x="1.0" y="1.0" z="1.0" /></definition><commands><mainlist>
<setdrawmode mode="full" />
"""
TAIL = "</mainlist></commands></geometry></casedef></case>"
BOX = ('<drawbox><boxfill>solid</boxfill><point x="{x}" y="0" z="0" />'
       '<size x="0.2" y="0.2" z="0.2" /></drawbox>')


def run(tmp_path, body, name="c"):
    path = tmp_path / f"{name}.xml"
    path.write_text(HEAD + body + TAIL)
    case = generate(str(path))
    order = np.lexsort(case.pos.T)
    return case.pos[order], case.mk[order]


def same(a, b):
    return len(a[0]) == len(b[0]) and np.allclose(a[0], b[0]) and np.array_equal(a[1], b[1])


def test_mksave_mkload(tmp_path):
    a = run(tmp_path, '<setmkfluid mk="0" /><mksave /><setmkbound mk="3" />' + BOX.format(x=0)
            + "<mkload />" + BOX.format(x=0.5), "a")
    b = run(tmp_path, '<setmkbound mk="3" />' + BOX.format(x=0) + '<setmkfluid mk="0" />'
            + BOX.format(x=0.5), "b")
    assert same(a, b)
    assert set(a[1].tolist()) == {1, 13}


def test_varssave_varsload(tmp_path):
    a = run(tmp_path, '<setmkfluid mk="0" /><newvar px="0" /><varssave /><setvar px="0.5" />'
            '<varsload />' + BOX.format(x="#px"), "a")
    b = run(tmp_path, '<setmkfluid mk="0" />' + BOX.format(x=0), "b")
    assert same(a, b)


def test_rotateadv_single_angle_is_rotate(tmp_path):
    body = '<setmkfluid mk="0" /><move x="0.5" y="0.5" z="0" />{rot}' + \
        '<drawbox><boxfill>solid</boxfill><point x="-0.15" y="-0.1" z="0" />' \
        '<size x="0.3" y="0.2" z="0.2" /></drawbox>'
    a = run(tmp_path, body.format(rot='<rotateadv ang1="30" ang2="0" ang3="0" axes="ZXZ" />'), "a")
    b = run(tmp_path, body.format(rot='<rotate ang="30" x="0" y="0" z="1" />'), "b")
    assert same(a, b)
    c = run(tmp_path, body.format(rot=""), "c")
    assert not same(a, c)


def test_redrawnearbox_limits_redrawnear(tmp_path):
    base = ('<setmkfluid mk="0" /><drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0" />'
            '<size x="0.8" y="0.4" z="0.3" /></drawbox><setmkbound mk="0" /><drawbox>'
            '<boxfill>bottom</boxfill><point x="0" y="0" z="0" /><size x="0.8" y="0.4" '
            'z="0.3" /></drawbox><setmkbound mk="1" />')
    near = run(tmp_path, base + '<redrawnear targettp="fluid" bordertp="bound" bordermk="0" />',
               "a")
    box = run(tmp_path, base + '<redrawnearbox targettp="fluid" bordertp="bound" bordermk="0">'
              '<point x="-0.01" y="-0.01" z="-0.01" /><size x="0.42" y="0.52" z="0.52" />'
              '</redrawnearbox>', "b")
    n_near = int(np.sum(near[1] == 11))
    n_box = int(np.sum(box[1] == 11))
    assert n_near == 17 * 9           # the whole fluid layer above the bottom
    assert 0 < n_box < n_near
    assert np.all(box[0][box[1] == 11][:, 0] < 0.41)
    twice = run(tmp_path, base + '<redrawnear targettp="fluid" bordertp="bound" times="2" />',
                "c")
    assert int(np.sum(twice[1] == 11)) == 2 * 17 * 9


def test_pointref_anchors_the_lattice(tmp_path):
    """v5.4 <pointref>: the lattice is fitted so that pointref is a node."""
    head = HEAD.replace('<pointmin x="-0.1" y="-0.1" z="-0.1" />',
                        '<pointref x="0.01" y="0.02" z="0.03" />'
                        '<pointmin x="-0.1" y="-0.1" z="-0.1" />')
    path = tmp_path / "ref.xml"
    path.write_text(head + '<setmkfluid mk="0" />' + BOX.format(x=0) + TAIL)
    case = generate(str(path))
    frac = (case.pos - np.array([0.01, 0.02, 0.03])) / 0.05
    assert np.allclose(frac, np.rint(frac), atol=1e-9)
    assert np.all(case.pos >= -0.1 - 0.05)


def test_if_option_and_delvar(tmp_path):
    a = run(tmp_path, '<setmkfluid mk="0" /><newvar big="0" />'
            + BOX.format(x=0).replace("<drawbox>", '<drawbox if="big>0">')
            + BOX.format(x=0.5), "a")
    b = run(tmp_path, '<setmkfluid mk="0" />' + BOX.format(x=0.5), "b")
    assert same(a, b)
    import pytest
    from sphsolver.errors import InputError
    with pytest.raises(InputError, match="undefined variable 'px1'"):
        run(tmp_path, '<setmkfluid mk="0" /><newvar px1="0" px2="0.1" /><delvar vars="px*" />'
            + BOX.format(x="#px1"), "c")


def test_inactive_parameter_is_ignored(tmp_path):
    text = HEAD + '<setmkfluid mk="0" />' + BOX.format(x=0) + TAIL
    text = text.replace("</casedef></case>", '</casedef><execution><parameters>'
                        '<parameter key="TimeMax" value="3" active="false" />'
                        '<parameter key="TimeOut" value="0.5" /></parameters></execution></case>')
    path = tmp_path / "p.xml"
    path.write_text(text)
    case = generate(str(path))
    params, _ = case.parameters()
    assert params["TimeMax"] == 1.5 and params["TimeOut"] == 0.5


# the 8 corners of a box and the 12 triangles of its faces, as <drawtriangles> gives them
CORNERS = [(0.1, 0.1, 0.1), (0.6, 0.1, 0.1), (0.6, 0.5, 0.1), (0.1, 0.5, 0.1),
           (0.1, 0.1, 0.4), (0.6, 0.1, 0.4), (0.6, 0.5, 0.4), (0.1, 0.5, 0.4)]
FACES = [(0, 1, 2), (0, 2, 3), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
         (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]


def _pts(idx):
    return "".join(f'<point x="{CORNERS[i][0]}" y="{CORNERS[i][1]}" z="{CORNERS[i][2]}" />'
                   for i in idx)


def test_drawtriangles_is_its_triangles(tmp_path):
    points = "<points>" + _pts(range(8)) + "</points>"
    tris = "".join(f'<triangle x="{a}" y="{b}" z="{c}" />' for a, b, c in FACES)
    a = run(tmp_path, f'<setmkbound mk="0" /><drawtriangles>{points}<triangles>{tris}'
            "</triangles></drawtriangles>", "a")
    b = run(tmp_path, '<setmkbound mk="0" />' + "".join(
        f"<drawtriangle>{_pts(f)}</drawtriangle>" for f in FACES), "b")
    assert same(a, b)
    # the closed shell of the 11 x 9 x 7 nodes of the box: 693 - 9*7*5 inner nodes
    assert len(a[0]) == 11 * 9 * 7 - 9 * 7 * 5
    # the same box with the matrix applied to the points
    c = run(tmp_path, '<setmkbound mk="0" /><move x="0.1" y="0" z="0" /><drawtriangles>'
            f"{points}<triangles>{tris}</triangles></drawtriangles>", "c")
    assert same((a[0] + [0.1, 0, 0], a[1]), c)


def test_drawtriangles_flat_triangle_count(tmp_path):
    # a right isosceles triangle with legs of 12 dp on the lattice: the nodes i, j >= 0,
    # i + j <= 12 of its plane ((13 * 14) / 2); the next row is 0.71 dp off the hypotenuse
    pts = ('<point x="0" y="0" z="0.2" /><point x="0.6" y="0" z="0.2" />'
           '<point x="0" y="0.6" z="0.2" />')
    a = run(tmp_path, f'<setmkfluid mk="0" /><drawtriangles><points>{pts}</points>'
            '<triangles><triangle x="0" y="1" z="2" /></triangles></drawtriangles>')
    assert len(a[0]) == 13 * 14 // 2
    assert np.allclose(a[0][:, 2], 0.2)


def test_triangle_node_exactly_0_6_dp_off_an_edge_is_out(tmp_path):
    # legs 16 dp (x) and 12 dp (y): the hypotenuse 3i + 4j = 48 (i, j in dp); the nodes of
    # the plane with 3i + 4j = 49, 50 (0.2, 0.4 dp off) are on the triangle, 51 (exactly
    # 0.6 dp: a tie, as in 17_prism) is not
    a = run(tmp_path, '<setmkfluid mk="0" /><drawtriangle><point x="0" y="0" z="0.2" />'
            '<point x="0.8" y="0" z="0.2" /><point x="0" y="0.6" z="0.2" /></drawtriangle>')
    ij = {tuple(v) for v in np.rint(a[0][:, :2] / 0.05).astype(int).tolist()}
    for i, j in [(1, 11), (2, 11), (3, 10), (6, 8), (11, 4)]:       # 3i + 4j = 47..50
        assert (i, j) in ij, (i, j)
    for i, j in [(1, 12), (5, 9), (9, 6), (13, 3)]:                  # 3i + 4j = 51
        assert (i, j) not in ij, (i, j)
