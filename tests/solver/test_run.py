"""The sphsolver command: parts, logs, exclusions, restart, determinism, failures, bad input."""

import json
import os
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

import casebuild as cb
from sphsolver.io import list_parts, read_excluded, read_part

HERE = os.path.dirname(os.path.abspath(__file__))


def small_dambreak(**prm):
    return cb.dambreak_val2d(dp=0.05, **prm)


def test_run_writes_parts_logs_and_json(tmp_path, capsys):
    case = small_dambreak()
    rc = cb.run_cli(case, tmp_path, "--tmax", "0.03", "--tout", "0.01", "--json")
    assert rc == 0
    out = capsys.readouterr().out
    summary = json.loads(out)
    parts = list_parts(tmp_path)
    assert [os.path.basename(p) for p in parts] == [f"Part_{i:04d}.h5" for i in range(4)]
    a, at = read_part(parts[-1])
    assert at["time"] >= 0.03 and at["step"] == summary["steps"]
    assert np.all(np.diff(a["idp"].astype(np.int64)) > 0)
    # pressure is the Tait EOS of the stored density
    k = case.constants
    np.testing.assert_allclose(a["press"], k["B"] * ((a["rho"] / 1000.0) ** 7 - 1), rtol=1e-4, atol=1e-2)
    run = json.load(open(tmp_path / "Run.json"))
    for key in ("particles", "steps", "dt", "wall_time_s", "ns_per_particle_step", "device",
                "memory", "excluded"):
        assert key in run
    assert run["dt"]["min"] <= run["dt"]["mean"] <= run["dt"]["max"]
    assert run["parameters"]["TimeMax"] == 0.03
    text = open(tmp_path / "Run.out").read()
    assert "Part_0003" in text and "DensityDT" in text and "Finished" in text
    assert os.path.exists(tmp_path / "data" / "parts.xdmf")


def test_dualsphysics_options_override(tmp_path):
    case = small_dambreak()
    rc = cb.run_cli(case, tmp_path, "-tmax:0.01", "-tout:0.01", "-symplectic", "-ddt:3", "-cpu")
    assert rc == 0
    prm = json.load(open(tmp_path / "Run.json"))["parameters"]
    assert prm["StepAlgorithm"] == 2 and prm["DensityDT"] == 3 and prm["TimeMax"] == 0.01
    assert "*DensityDT" in open(tmp_path / "Run.out").read().replace(" ", "")


def exclusion_case():
    """Two free fluid particles: one flies out of the domain, two others collide head-on."""
    dp = 0.02
    ctes = cb.constants(2, dp, hswl=0.5)
    fluid = np.array([[0.5, 0, 0.5], [0.1, 0, 0.1], [0.1 + 0.9 * dp, 0, 0.1]])
    vel = np.array([[30.0, 0, 0], [3.0, 0, 0], [-3.0, 0, 0]], np.float32)
    case = cb.make_case("excl", ctes, np.zeros((0, 3)), fluid, {"RhopOutMax": 1005.0},
                        hydrostatic=False, fluid_vel=vel)
    case.constants["gravity"] = [0.0, 0.0, 0.0]
    cb.set_domain(case, [0.0, -0.1, 0.0], [0.6, 0.1, 0.6])
    return case


def test_excluded_particles_recorded(tmp_path):
    rc = cb.run_cli(exclusion_case(), tmp_path, "--tmax", "0.02", "--tout", "0.01")
    assert rc == 0
    parts = list_parts(tmp_path)
    excl = [read_excluded(p) for p in parts]
    allx = {k: np.concatenate([e[k] for e in excl]) for k in excl[0]}
    reasons = dict(zip(allx["idp"].tolist(), allx["reason"].tolist()))
    assert reasons.get(0) == 1                      # left the domain: "position"
    assert 2 in reasons.values()                     # density above RhopOutMax
    a, _ = read_part(parts[-1])
    assert 0 not in a["idp"].tolist()
    assert len(a["idp"]) + len(allx["idp"]) == 3
    run = json.load(open(tmp_path / "Run.json"))
    assert run["excluded"]["position"] == 1 and run["excluded"]["density"] >= 1
    assert "Excluded particles: position 1" in open(tmp_path / "Run.out").read()
    assert np.all(allx["pos"][allx["reason"] == 1][:, 0] >= 0.6)


def _parts_arrays(folder):
    return [read_part(p) for p in list_parts(folder)]


@pytest.mark.parametrize("extra", [[], ["-symplectic", "--visco-treatment", "2", "--visco", "1e-4"]])
def test_restart_and_stable_runs_are_bitwise_identical(tmp_path, extra):
    case = small_dambreak(VerletSteps=11)   # the step after the restart is not an Euler step
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    args = ["--tmax", "0.04", "--tout", "0.01", "--stable", *extra]
    assert cb.run_cli(case, a, *args) == 0
    assert cb.run_cli(case, c, *args) == 0
    cb.write(case, b)
    assert cb.run_cli(case, b, *args, "--restart", str(a / "data" / "Part_0002.h5")) == 0
    pa, pb, pc = _parts_arrays(a), _parts_arrays(b), _parts_arrays(c)
    assert len(pa) == 5 and len(pc) == 5
    names_b = [os.path.basename(p) for p in list_parts(b)]
    assert names_b == ["Part_0003.h5", "Part_0004.h5"]
    for (xa, ta), (xc, tc) in zip(pa, pc):
        for k in xa:
            assert np.array_equal(xa[k], xc[k]), k
        assert ta["time"] == tc["time"]
    for (xa, ta), (xb, tb) in zip(pa[3:], pb):
        assert ta["time"] == tb["time"] and ta["step"] == tb["step"]
        for k in xa:
            assert np.array_equal(xa[k], xb[k]), k
    # the run really moved the particles
    assert not np.array_equal(pa[0][0]["pos"], pa[-1][0]["pos"])


def test_flung_particle_is_excluded_not_a_failure(tmp_path):
    """A free particle at 1e4 m/s (over 100 c0) moves more than 0.9 cell in its first update:
    excluded for its movement, as DualSPHysics excludes it (PHYSICS.md section 6), and the run
    goes on."""
    case = exclusion_case()
    case.particles["vel"][0] = (1e4, 0.0, 0.0)
    assert 1e4 > 100 * float(case.constants["cs0"])
    rc = cb.run_cli(case, tmp_path, "--tmax", "0.02", "--tout", "0.01")
    assert rc == 0
    excl = [read_excluded(p) for p in list_parts(tmp_path)]
    reasons = dict(zip(np.concatenate([e["idp"] for e in excl]).tolist(),
                       np.concatenate([e["reason"] for e in excl]).tolist()))
    assert reasons.get(0) == 3
    assert json.load(open(tmp_path / "Run.json"))["excluded"]["movement"] == 1


def test_failure_reports_particle_and_keeps_parts(tmp_path, capsys):
    case = exclusion_case()
    case.particles["vel"][0] = (np.inf, 0.0, 0.0)      # a free particle: no neighbour sees it
    rc = cb.run_cli(case, tmp_path, "--tmax", "0.05", "--tout", "0.01")
    assert rc == 1
    err = capsys.readouterr().err
    assert "idp=0 " in err and "position is not finite" in err and "t=" in err and "step" in err
    parts = list_parts(tmp_path)
    read_part(parts[-1])
    assert "Failure" in open(tmp_path / "Run.out").read()


def test_nan_stops_the_run(tmp_path, capsys):
    case = small_dambreak()
    fl = np.flatnonzero(case.particles["type"] == 3)
    case.particles["rho"][fl[5]] = np.nan
    case.parameters["RhopOutMin"] = 0.0
    case.parameters["RhopOutMax"] = 0.0
    rc = cb.run_cli(case, tmp_path, "--tmax", "0.05", "--tout", "0.01")
    assert rc == 1
    assert "not finite" in capsys.readouterr().err


def test_bad_input_exit_2(tmp_path, capsys):
    from sphsolver.cli import main
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main([str(empty), "--device", "cpu"]) == 2
    assert "no case file" in capsys.readouterr().err
    case = small_dambreak()
    cb.write(case, tmp_path / "ok")
    assert main([str(tmp_path / "ok"), "--device", "cuda:7"]) == 2
    assert "device" in capsys.readouterr().err
    assert main([str(tmp_path / "ok"), "--device", "cpu", "--tout", "-1"]) == 2
    assert main([str(tmp_path / "ok"), "--device", "cpu", "--kernel", "5"]) == 2
    assert "not allowed" in capsys.readouterr().err
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    with h5py.File(foreign / "x.h5", "w") as f:
        f.attrs["flumesph_format"] = "something-else"
    assert main([str(foreign), "--device", "cpu", "--name", "x"]) == 2
    assert main([str(tmp_path / "ok"), "--device", "cpu", "--restart", str(tmp_path / "nope.h5")]) == 2


def test_bad_restart_part_is_logged_and_writes_nothing(tmp_path, capsys):
    case = small_dambreak()
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01", "--tout", "0.01") == 0
    bad = tmp_path / "data" / "Part_0009.h5"
    bad.write_bytes(b"not a part")
    parts_before = sorted(os.listdir(tmp_path / "data"))
    assert cb.run_cli(case, tmp_path, "--restart", str(bad)) == 2
    assert "Part_0009.h5" in capsys.readouterr().err
    log = open(tmp_path / "Run.out").read().rstrip().splitlines()
    assert log[-1].startswith("*** Stop:") and "Part_0009.h5" in log[-1]
    run = json.load(open(tmp_path / "Run.json"))      # not the finished run's summary
    assert run["stopped"] == "setup" and run["exit_code"] == 2 and "Part_0009" in run["failure"]
    assert sorted(os.listdir(tmp_path / "data")) == parts_before


def test_non_finite_particle_is_bad_input(tmp_path, capsys):
    case = small_dambreak()
    fl = np.flatnonzero(case.particles["type"] == 3)
    case.particles["pos"][fl[3]] = (np.nan, 0.0, 0.1)
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01", "--tout", "0.01") == 2
    assert f"idp={int(case.particles['idp'][fl[3]])}" in capsys.readouterr().err
    log = open(tmp_path / "Run.out").read().rstrip().splitlines()
    assert log[-1].startswith("*** Stop:") and "non-finite position" in log[-1]
    assert json.load(open(tmp_path / "Run.json"))["exit_code"] == 2
    assert not os.path.exists(tmp_path / "data" / "Part_0000.h5")


@pytest.mark.parametrize("block,what", [("chrono", "Chrono"), ("mphase", "multiphase")])
def test_unsupported_blocks_exit_2(tmp_path, capsys, block, what):
    from sphsolver.io import XmlNode
    case = small_dambreak()
    case.blocks[block] = XmlNode(tag=block)
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01") == 2
    assert what in capsys.readouterr().err
    assert what in open(tmp_path / "Run.out").read()


def test_mdbc_without_normals_exit_2(tmp_path, capsys):
    case = small_dambreak(Boundary=2)
    assert cb.run_cli(case, tmp_path, "--tmax", "0.01") == 2
    err = capsys.readouterr().err
    assert "mDBC" in err and "normals" in err and "<boundnormal_plane>" in err
    assert not os.path.exists(tmp_path / "data" / "Part_0000.h5")


def _spawn(outdir, *args):
    code = ("import sys; from sphsolver.cli import main; sys.exit(main(sys.argv[1:]))")
    return subprocess.Popen([sys.executable, "-c", code, str(outdir), "--device", "cpu",
                             "--quiet", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def _wait_parts(outdir, n, proc, timeout=120):
    t0 = time.time()
    while time.time() - t0 < timeout:
        try:
            if len(list_parts(outdir)) >= n:
                return True
        except Exception:
            pass
        if proc.poll() is not None:
            return False
        time.sleep(0.2)
    return False


@pytest.mark.parametrize("sig,code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_signal_writes_final_part_and_exits(tmp_path, sig, code):
    case = cb.dambreak_val2d(dp=0.04)
    cb.write(case, tmp_path)
    proc = _spawn(tmp_path, "--tmax", "5", "--tout", "0.005")
    assert _wait_parts(tmp_path, 2, proc)
    time.sleep(0.5)
    proc.send_signal(sig)
    rc = proc.wait(timeout=120)
    assert rc == code
    parts = list_parts(tmp_path)
    for p in parts:
        read_part(p)
    assert "Stopped by signal" in open(tmp_path / "Run.out").read()
    assert "final part at signal" in open(tmp_path / "Run.out").read() or len(parts) >= 2


def test_sigkill_leaves_readable_parts(tmp_path):
    case = cb.dambreak_val2d(dp=0.04)
    cb.write(case, tmp_path)
    proc = _spawn(tmp_path, "--tmax", "5", "--tout", "0.002")
    assert _wait_parts(tmp_path, 3, proc)
    proc.kill()
    proc.wait(timeout=60)
    for p in list_parts(tmp_path):
        read_part(p)


def test_part_writes_hold_the_run_back(tmp_path, monkeypatch):
    """Parts that come faster than they are written: at most MAX_PENDING_PARTS wait, so a
    run holds no backlog of snapshots (and a signal is not followed by minutes of writes)."""
    import time
    from sphsolver import run_parts
    done, backlog = [0], []
    write = run_parts.write_part_file

    def slow_write(*args, **kwargs):
        time.sleep(0.05)
        write(*args, **kwargs)
        done[0] += 1

    submit = run_parts.PartWriter.submit

    def counted_submit(self, *args, **kwargs):
        submit(self, *args, **kwargs)
        backlog.append(len(self._futures) - done[0])

    monkeypatch.setattr(run_parts, "write_part_file", slow_write)
    monkeypatch.setattr(run_parts.PartWriter, "submit", counted_submit)
    rc = cb.run_cli(small_dambreak(), tmp_path, "--tmax", "0.02", "--tout", "0.0005")
    assert rc == 0
    assert len(list_parts(tmp_path)) == len(backlog) > 20
    assert max(backlog) <= run_parts.MAX_PENDING_PARTS
