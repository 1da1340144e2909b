"""gencase copies the data files a case names (motion files, acceleration files, imposed
floating velocities) next to the case it writes, as GenCase does, so that sphsolver finds them
in the case's folder; a missing one is exit 2 naming it and the XML line.  <objreal> inside
nested <obj> marks its boundary as moving."""

import os
import shutil

import numpy as np

from gencase.cli import main as gencase_main
from sphsolver.io import find_case, read_case

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "dualsphysics")
XML = os.path.join(DATA, "sloshing_mvrotfile", "SloshRot_Def.xml")


def test_data_file_is_copied_next_to_the_case(tmp_path):
    out = tmp_path / "out"
    assert gencase_main([XML, str(out), "--quiet"]) == 0
    assert (out / "tank_angle.dat").read_bytes() == \
        open(os.path.join(DATA, "sloshing_mvrotfile", "tank_angle.dat"), "rb").read()
    case = read_case(find_case(out))
    assert case.folder == str(out)
    assert [b.type for b in case.mk_blocks if b.mkbound == 0] == [1]


def test_missing_data_file_exit_2(tmp_path, capsys):
    shutil.copy(XML, tmp_path / "case_Def.xml")
    assert gencase_main([str(tmp_path / "case_Def.xml"), str(tmp_path / "out"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "tank_angle.dat" in err and "case_Def.xml:" in err
    assert not (tmp_path / "out" / "case.h5").exists()


def test_nested_objreal_is_moving(tmp_path):
    text = open(XML).read()
    text = text.replace('<objreal ref="0">', '<obj><begin mov="1" start="0" />'
                        '<mvnull id="1" /><objreal ref="0">')
    text = text.replace("</objreal>", "</objreal></obj>")
    shutil.copy(os.path.join(DATA, "sloshing_mvrotfile", "tank_angle.dat"), tmp_path)
    (tmp_path / "nested_Def.xml").write_text(text)
    assert gencase_main([str(tmp_path / "nested_Def.xml"), str(tmp_path / "out"), "--quiet"]) == 0
    case = read_case(find_case(tmp_path / "out"))
    assert [b.type for b in case.mk_blocks if b.mkbound == 0] == [1]
    assert np.count_nonzero(case.particles["type"] == 1) == 98       # the whole tank
    assert case.blocks["motion"].children[0].tag == "obj"
