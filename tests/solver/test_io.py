"""Round trips of case and part files, atomic writes and clear errors on foreign files."""

import subprocess
import sys
import textwrap

import h5py
import numpy as np
import pytest

from sphsolver import io
from sphsolver.errors import InputError


def particles(n=7, seed=0):
    rng = np.random.default_rng(seed)
    return {"pos": rng.random((n, 3)), "vel": rng.random((n, 3)).astype(np.float32),
            "rho": (1000 + rng.random(n)).astype(np.float32),
            "press": rng.random(n).astype(np.float32),
            "idp": np.arange(n, dtype=np.uint32)[::-1].copy(),
            "mk": np.full(n, 10, np.uint16), "type": np.full(n, 3, np.uint8)}


def test_case_round_trip_keeps_every_dataset_and_attribute(tmp_path):
    p = particles()
    inout = io.XmlNode("inout", {"a": "1"}, [io.XmlNode("inoutzone", {"b": "x y"}, line=12)],
                       text="t", line=3)
    case = io.CaseData(name="probe", particles=p,
                       constants={"dim": 3, "dp": 0.01, "gravity": [0.0, 0.0, -9.81],
                                  "h": 0.0277, "B": 1.5e4, "rho0": 1000.0},
                       parameters={"TimeMax": 1.5, "DtFixedFile": "NONE"},
                       mk_blocks=[io.MkBlock(mk=10, type=3, begin=0, count=7, mkfluid=9)],
                       blocks={"inout": inout})
    path = tmp_path / "probe.h5"
    io.write_case(path, case)
    back = io.read_case(path)
    assert back.name == "probe"
    for key, value in p.items():
        np.testing.assert_array_equal(back.particles[key], value)
        assert back.particles[key].dtype == io.PARTICLE_FIELDS[key][0]
    assert back.constants["dp"] == 0.01
    np.testing.assert_array_equal(back.constants["gravity"], [0, 0, -9.81])
    assert back.parameters == {"TimeMax": 1.5, "DtFixedFile": "NONE"}
    assert back.mk_blocks == case.mk_blocks
    assert back.blocks["inout"] == inout
    with h5py.File(path) as f:    # GenCase's names, as the conformance checker reads them
        assert f["constants"].attrs["b"] == 1.5e4 and f["constants"].attrs["rhop0"] == 1000.0
    assert io.find_case(tmp_path) == str(path)


def test_part_round_trip_sorted_by_idp_with_empty_excluded(tmp_path):
    p = particles()
    path = tmp_path / "data" / io.part_name(3)
    io.write_part(path, p, {"time": 0.25, "step": 40, "dp": 0.01})
    arrays, attrs = io.read_part(path)
    order = np.argsort(p["idp"])
    for key, value in p.items():
        np.testing.assert_array_equal(arrays[key], value[order])
    assert attrs["time"] == 0.25 and attrs["step"] == 40
    assert attrs["program_version"]
    excluded = io.read_excluded(path)
    assert set(excluded) == set(io.EXCLUDED_FIELDS)
    assert all(len(v) == 0 for v in excluded.values())
    assert io.list_parts(tmp_path) == [str(path)]
    assert io.part_index(path) == 3


def test_part_excluded_rows_round_trip(tmp_path):
    excl = {"idp": np.array([5, 9], np.uint32), "pos": np.ones((2, 3)),
            "vel": np.zeros((2, 3), np.float32), "rho": np.array([650, 1400], np.float32),
            "reason": np.array([2, 2], np.uint8), "time": np.array([0.1, 0.2])}
    path = tmp_path / "Part_0001.h5"
    io.write_part(path, particles(), {"time": 0.2}, excluded=excl)
    back = io.read_excluded(path)
    for key, value in excl.items():
        np.testing.assert_array_equal(back[key], value)


def test_writer_killed_midway_leaves_no_part(tmp_path):
    child = textwrap.dedent(f"""
        import os, signal, h5py, numpy as np
        from sphsolver import io
        real = h5py.Group.create_dataset
        def dying(self, *a, **k):
            out = real(self, *a, **k)
            if a and a[0] == "rho":
                os.kill(os.getpid(), signal.SIGKILL)
            return out
        h5py.Group.create_dataset = dying
        n = 1000
        io.write_part({str(tmp_path / 'Part_0000.h5')!r},
            {{"pos": np.zeros((n, 3)), "vel": np.zeros((n, 3)), "rho": np.ones(n),
              "idp": np.arange(n), "mk": np.ones(n), "type": np.full(n, 3)}}, {{"time": 0.0}})
    """)
    proc = subprocess.run([sys.executable, "-c", child])
    assert proc.returncode == -9
    assert not list(tmp_path.glob("Part_*.h5"))
    with pytest.raises(InputError, match="no part files"):
        io.list_parts(tmp_path)


def test_truncated_and_foreign_files_name_the_file(tmp_path):
    path = tmp_path / "Part_0000.h5"
    io.write_part(path, particles(), {"time": 0.0})
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 3])
    with pytest.raises(InputError, match="Part_0000.h5"):
        io.read_part(path)
    foreign = tmp_path / "Part_0001.h5"
    with h5py.File(foreign, "w") as f:
        f["x"] = 1
    with pytest.raises(InputError, match="not a FlumeSPH part file"):
        io.read_part(foreign)
    with pytest.raises(InputError, match="not a FlumeSPH case file"):
        io.read_case(path.with_name("Part_0001.h5"))


def test_schema_rejects_wrong_shapes():
    p = particles()
    p["rho"] = p["rho"][:-1]
    with pytest.raises(ValueError, match="rho"):
        io.write_part("/nonexistent/never.h5", p, {})


def test_xdmf_lists_every_part(tmp_path):
    paths = []
    for i in range(3):
        path = tmp_path / io.part_name(i)
        io.write_part(path, particles(), {"time": 0.1 * i})
        paths.append(str(path))
    text = open(io.write_xdmf(tmp_path, paths)).read()
    assert text.count("<Grid Name=\"Part_") == 3
    assert 'Time Value="0.2"' in text
    assert "Part_0002.h5:/particles/pos" in text


def test_extra_groups_are_written_inside_the_atomic_part(tmp_path):
    path = tmp_path / "Part_0002.h5"
    state = {"vel_m1": np.ones((7, 3), np.float32)}
    io.write_part(path, particles(), {"time": 0.5},
                  extra_groups={"restart": (state, {"dt_next": 1e-4})})
    with h5py.File(path) as f:
        np.testing.assert_array_equal(f["restart"]["vel_m1"][()], state["vel_m1"])
        assert f["restart"].attrs["dt_next"] == 1e-4
    arrays, _ = io.read_part(path)
    assert "vel_m1" not in arrays
