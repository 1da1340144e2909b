"""bench/gpu_run.sh in its CPU mode: every stage of the GPU run, with the same commands and
the same files, at the smallest size, so that no script error is found on a GPU machine.

The programs come from bench/gpu_env.sh (executables in a prefix of their own, importing this
checkout), as on the GPU machine; Warp is the test environment's.  The dsph and dsphpaper8
stages need DualSPHysics's binaries (bench/README.md): they are skipped where there are none.
"""

import json
import os
import re
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
ORACLE_CANDIDATES = [os.environ.get("DSPH_ORACLE", ""), REPO / ".oracle",
                     REPO.parent / "shared" / "oracle" / "dualsphysics"]

pytestmark = pytest.mark.slow


ORACLE54_CANDIDATES = [os.environ.get("DSPH54_ORACLE", ""), REPO / ".oracle54",
                      REPO.parent / "shared" / "oracle" / "dualsphysics"]


def oracle_dir(candidates=ORACLE_CANDIDATES, solver="DualSPHysics5.0_linux64.xz"):
    for candidate in candidates:
        if candidate and all((Path(candidate) / f).exists()
                             for f in ("GenCase_linux64.xz", solver)):
            return str(candidate)
    return None


def oracle54_dir():
    return oracle_dir(ORACLE54_CANDIDATES, "DualSPHysics5.4_linux64.xz")


@pytest.fixture(scope="module")
def gpu_run(tmp_path_factory):
    base = tmp_path_factory.mktemp("gpu_run")
    env = dict(os.environ, PYTHON=sys.executable, GPU_RUN_OUT=str(base / "out"),
               GPU_RUN_WORK=str(base / "work"), FLUMESPH_PREFIX=str(base / "prefix"),
               WARP_PARTS=str(base / "warp_parts"), ORACLE_DIR=oracle_dir() or str(base / "none"),
               ORACLE54_DIR=oracle54_dir() or str(base / "none"))

    def run(*stages, **extra_env):
        proc = subprocess.run(["bash", str(REPO / "bench" / "gpu_run.sh"), "--device", "cpu",
                               *stages], cwd=REPO, env=dict(env, **extra_env),
                              capture_output=True, text=True, timeout=900)
        return proc, base

    return run


def read_result(base: Path, name: str) -> str:
    with tarfile.open(base / "out" / "results.tar.gz") as tar:
        return tar.extractfile(f"results/{name}").read().decode()


def summary(base: Path) -> list[str]:
    return (base / "out" / "summary.txt").read_text().splitlines()


def check_ok(proc, base, stage):
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert f"{stage} rc=0 cpu" in summary(base)[-1]
    assert f"== {stage} (cpu" in (base / "out" / "gpu_run.log").read_text()


def test_unknown_stage_and_device_are_refused(gpu_run):
    proc, _ = gpu_run("benchh")
    assert proc.returncode == 2 and "unknown stage 'benchh'" in proc.stderr
    proc = subprocess.run(["bash", str(REPO / "bench" / "gpu_run.sh"), "--device", "tpu", "card"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "--device cuda or cpu" in proc.stderr


def test_card_puts_the_programs_on_path(gpu_run):
    proc, base = gpu_run("card")
    check_ok(proc, base, "card")
    assert "saxpy on 1048576 floats max error 0.00e+00" in proc.stdout
    for program in ("gencase", "sphsolver", "measuretool", "flowtool", "isosurface", "partvtk",
                    "computeforces"):
        exe = base / "prefix" / "bin" / program
        assert os.access(exe, os.X_OK)
        # a child process (as run.sh is) runs it
        out = subprocess.run([str(exe), "--version"], capture_output=True, text=True,
                             env=dict(os.environ, PYTHONPATH=f"{base / 'prefix' / 'pkgs'}"))
        assert out.returncode == 0 and "0.1.0" in out.stdout + out.stderr


def test_dsph(gpu_run):
    if oracle_dir() is None:
        pytest.skip("DualSPHysics's binaries are not here (bench/README.md)")
    proc, base = gpu_run("dsph")
    check_ok(proc, base, "dsph")
    table = read_result(base, "dsph/dsph_perftest.md")
    row = [line for line in table.splitlines() if line.startswith("| Spheric2Dam_100K | cpu")]
    assert row, table
    particles, steps = int(row[0].split("|")[3]), int(row[0].split("|")[4])
    assert particles > 10_000 and steps >= 1
    assert "Simulation Runtime" in read_result(base, "dsph/dsph_Run_100K.out")


def test_dsphpaper8_runs_dualsphysics_54_on_the_paper_case(gpu_run):
    if oracle54_dir() is None:
        pytest.skip("DualSPHysics 5.4's binaries are not here (bench/README.md)")
    proc, base = gpu_run("dsphpaper8")
    check_ok(proc, base, "dsphpaper8")
    result = json.loads(read_result(base, "dsphpaper8/summary.json"))
    # GenCase 5.0 builds the case as gencase does (tests/data/dualsphysics/sphere_rough_bed_dp20)
    assert result["particles"] == 14428 and result["finished"] and result["steps"] >= 1
    assert result["resolved_expressions"] == 10
    times = [p["time"] for p in result["per_part"]]
    assert times[0] == 0 and times[-1] == pytest.approx(0.01, abs=0.002)
    assert result["per_part"][0]["new"] == 840          # the initial inlet buffer
    assert "Simulation Runtime" in read_result(base, "dsphpaper8/Run.out")


def test_bench(gpu_run):
    proc, base = gpu_run("bench")
    check_ok(proc, base, "bench")
    text = read_result(base, "bench/solver_bench.txt")
    assert "PASS" in text                       # the CPU-vs-device check ran
    row = re.search(r"\| Spheric2Dam_100K.xml 100K \| (\d+) \| half \| ([\d.]+) \|", text)
    assert row and int(row.group(1)) > 100_000 and float(row.group(2)) > 0, text
    assert "interaction" in text and "division" in text


def test_measure(gpu_run):
    proc, base = gpu_run("measure")
    check_ok(proc, base, "measure")
    assert '"parts": 2' in read_result(base, "measure/measuretool_bench.txt")


def test_mdbc_times_each_slip_mode_against_dbc(gpu_run):
    proc, base = gpu_run("mdbc")
    check_ok(proc, base, "mdbc")
    text = read_result(base, "mdbc/mdbc_bench.txt")
    assert re.search(r"^DBC: [\d.]+ ms/step", text, re.M), text
    for mode in (1, 2, 3):
        assert re.search(rf"mDBC SlipMode {mode}: [\d.]+ ms/step .* correction pass alone", text)


def test_paper8_runs_the_pipeline_to_the_report(gpu_run):
    proc, base = gpu_run("paper8")
    check_ok(proc, base, "paper8")
    assert "| Q_inlet |" in read_result(base, "paper8/report.md")
    assert "Part_0002.h5" in read_result(base, "paper8/parts.txt")


def test_paper4_resumes_a_run_left_by_an_earlier_call(gpu_run):
    proc, base = gpu_run("paper4", PAPER4_TMAX="0.01")
    check_ok(proc, base, "paper4")
    first = read_result(base, "paper4/parts.txt").split()
    proc, base = gpu_run("paper4")
    check_ok(proc, base, "paper4")
    assert "--restart" in proc.stdout          # resumed, gencase not run again
    later = read_result(base, "paper4/parts.txt").split()
    assert set(first) < set(later) and "Part_0004.h5" in later


def test_paper2_estimates_the_wall_time(gpu_run):
    proc, base = gpu_run("paper2")
    check_ok(proc, base, "paper2")
    estimate = read_result(base, "paper2/estimate.txt")
    assert "particles:" in estimate and "5 s at this rate" in estimate


def test_ranks(gpu_run):
    proc, base = gpu_run("ranks")
    check_ok(proc, base, "ranks")
    table = read_result(base, "ranks/ranks.txt")
    assert "| 2K | 1 |" in table and "| 2K | 2 |" in table


def test_inout_compares_the_paper_case_with_itself_without_zones(gpu_run):
    proc, base = gpu_run("inout")
    check_ok(proc, base, "inout")
    text = read_result(base, "inout/inout_cost.txt")
    rows = re.findall(r": (\d+) particles, (\d+) steps, ([\d.]+) ns/particle-step", text)
    assert len(rows) == 2, text
    (n_paper, _, ns_paper), (n_plain, _, ns_plain) = rows
    assert "case.xml dp 0.02 without inout" in text
    check = read_result(base, "inout/check.txt")
    assert re.search(r"check cpu vs .*: \d+ particles in both .* PASS", check), check
    assert abs(int(n_plain) - int(n_paper)) < 0.1 * int(n_paper)     # as many particles
    ratio = float(re.search(r"without its zones: ([\d.]+)x", text).group(1))
    assert ratio == pytest.approx(float(ns_paper) / float(ns_plain), rel=0.01)


def test_flume_runs_the_wave_checks_resuming_a_run_left_by_an_earlier_call(gpu_run):
    proc, base = gpu_run("flume", FLUME_TMAX="5")      # too short for the checks' window
    assert "flume rc=1 cpu" in summary(base)[-1]
    assert "Steps:" in read_result(base, "flume/dp0.1_order1/Run.out")
    proc, base = gpu_run("flume")
    check_ok(proc, base, "flume")
    assert "Restart from" in read_result(base, "flume/dp0.1_order1/Run.out")
    checks = read_result(base, "flume/dp0.1_order1/checks.txt")
    assert re.search(r"L2 \(x = 5\.653 m\): H mean 0\.\d+ m", checks), checks
    assert "reflection" in checks and "Stokes-2 bound amplitude" in checks
    assert "Steps:" in read_result(base, "flume/dp0.1_order1/Run.out")
