"""<fillprism>: a flood fill (as <fillbox>) limited to a prism of 2n points."""

import json

import numpy as np
import pytest

from gencase.cli import generate, main

from xmlcase import case_xml

CASE = case_xml("0.1", 'x="-0.2" y="@Y0@" z="-0.2"', 'x="2.2" y="@Y1@" z="1.7"', """\
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox><boxfill>all</boxfill><point x="0" y="0" z="0" />
                        <size x="2" y="@YS@" z="1.5" /></drawbox>
                    <setmkfluid mk="0" />
                    @FILL@
""")

# a right prism over the triangle (0.2, 0.2) (1.8, 0.2) (0.2, 1.0) in x-y, from z 0.3 to 1.2
WEDGE = ('<point x="0.2" y="0.2" z="0.3" /><point x="1.8" y="0.2" z="0.3" />'
         '<point x="0.2" y="1.0" z="0.3" /><point x="0.2" y="0.2" z="1.2" />'
         '<point x="1.8" y="0.2" z="1.2" /><point x="0.2" y="1.0" z="1.2" />')


def build(tmp_path, fill, dim=3, name="P_Def.xml"):
    y0, y1, ys = ("-0.2", "1.4", "1.2") if dim == 3 else ("0.5", "0.5", "0")
    text = CASE.replace("@FILL@", fill).replace("@Y0@", y0).replace("@Y1@", y1)
    text = text.replace("@YS@", ys)
    p = tmp_path / name
    p.write_text(text)
    return generate(str(p))


def fluid(case):
    return case.pos[case.type == 3]


def test_fills_the_nodes_strictly_inside_the_prism(tmp_path):
    case = build(tmp_path, f'<fillprism x="0.5" y="0.4" z="0.6"><modefill>void</modefill>'
                 f"{WEDGE}</fillprism>")
    f = fluid(case)
    ix, iy, iz = (np.rint(f / 0.1).astype(int)).T      # the lattice is at multiples of dp
    # strictly inside: x > 2, y > 2, z in 4..11, and on the inner side of the slanted face
    # x + 2y < 18 + 2*2 (through (18, 2) and (2, 10) in nodes)
    want = {(i, j, k) for i in range(3, 18) for j in range(3, 10) for k in range(4, 12)
            if i + 2 * j < 22}
    assert set(zip(ix.tolist(), iy.tolist(), iz.tolist())) == want


def test_box_shaped_prism_equals_fillbox(tmp_path):
    box = ('<point x="0.3" y="0.2" z="0.1" /><point x="1.5" y="0.2" z="0.1" />'
           '<point x="1.5" y="0.9" z="0.1" /><point x="0.3" y="0.9" z="0.1" />'
           '<point x="0.3" y="0.2" z="1.0" /><point x="1.5" y="0.2" z="1.0" />'
           '<point x="1.5" y="0.9" z="1.0" /><point x="0.3" y="0.9" z="1.0" />')
    for limit in ("inner", "full"):
        a = fluid(build(tmp_path, f'<setboxlimitmode mode="{limit}" /><fillprism x="0.5" '
                        f'y="0.5" z="0.5"><modefill>void</modefill>{box}</fillprism>'))
        b = fluid(build(tmp_path, f'<setboxlimitmode mode="{limit}" /><fillbox x="0.5" '
                        'y="0.5" z="0.5"><modefill>void</modefill><point x="0.3" y="0.2" '
                        'z="0.1" /><size x="1.2" y="0.7" z="0.9" /></fillbox>',
                        name="B_Def.xml"))
        key = lambda p: np.lexsort(np.rint(p / 0.01).T)
        assert len(a) and len(a) == len(b)
        assert np.allclose(a[key(a)], b[key(b)])


def test_seed_outside_the_prism_fills_nothing(tmp_path, capsys):
    text_fill = f'<fillprism x="1.7" y="1.0" z="0.6"><modefill>void</modefill>{WEDGE}</fillprism>'
    p = tmp_path / "P_Def.xml"
    p.write_text(CASE.replace("@FILL@", text_fill).replace("@Y0@", "-0.2")
                 .replace("@Y1@", "1.4").replace("@YS@", "1.2"))
    code = main([str(p), str(tmp_path / "out"), "--quiet"])
    assert code == 0 and "no fluid" in capsys.readouterr().err
    summary = json.loads((tmp_path / "out" / "P.json").read_text())
    assert summary["counts"]["fluid"] == 0


def test_two_d_prism_section(tmp_path):
    # in a 2-D case (y = 0.5) a prism across y fills its x-z section
    tri = ('<point x="0.2" y="0" z="0.2" /><point x="1.8" y="0" z="0.2" />'
           '<point x="0.2" y="0" z="1.0" /><point x="0.2" y="1" z="0.2" />'
           '<point x="1.8" y="1" z="0.2" /><point x="0.2" y="1" z="1.0" />')
    case = build(tmp_path, f'<fillprism x="0.5" y="0.5" z="0.4"><modefill>void</modefill>'
                 f"{tri}</fillprism>", dim=2)
    f = fluid(case)
    assert case.dim == 2 and np.all(f[:, 1] == 0.5)
    ix, iz = np.rint(f[:, 0] / 0.1).astype(int), np.rint(f[:, 2] / 0.1).astype(int)
    want = {(i, k) for i in range(3, 18) for k in range(3, 10) if i + 2 * k < 22}
    assert set(zip(ix.tolist(), iz.tolist())) == want


@pytest.mark.parametrize("pts", [WEDGE[:WEDGE.index("<point", 10)], WEDGE + '<point x="1" y="1" z="1" />'])
def test_bad_point_count(tmp_path, capsys, pts):
    p = tmp_path / "P_Def.xml"
    p.write_text(CASE.replace("@FILL@", f'<fillprism x="0.5" y="0.4" z="0.6">{pts}</fillprism>')
                 .replace("@Y0@", "-0.2").replace("@Y1@", "1.4").replace("@YS@", "1.2"))
    code = main([str(p), str(tmp_path / "out"), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and "<fillprism>" in err and "P_Def.xml" in err
