#!/usr/bin/env python3
"""Wall and CPU time of gencase and of DualSPHysics's GenCase on the same case files: the
example cases of tests/data/dualsphysics/examples (each run in its own folder, as the
examples' scripts run GenCase), the perftest cases of cases/perftest and the STL body case
of bench/stl_case.py.  Each case runs once per program, one after the other, in its own
process with OMP_NUM_THREADS=1:

    GENCASE CASE OUT/CASE -save:all          (GenCase, also writing its VTK files)
    python -m gencase.cli CASE.xml OUT --quiet

Wall time by the clock, CPU time as user + system of the child (os.wait4); "load" is the
1-minute load average when the case started.  With --repeat N each case runs N times per
program (GenCase, gencase, GenCase, ...) and the table gives the least wall and the least
CPU time of each.  Prints a Markdown table (case, particles by gencase, GenCase wall,
gencase wall, ratio, GenCase CPU, gencase CPU, ratio, load).  Whether the particles are
GenCase's is checked by tests/gencase/, not here.  gencase's bytecode is compiled first (as
``pip install`` leaves it), so that no run compiles its modules where
PYTHONDONTWRITEBYTECODE is set.

--floor first times what every gencase run pays before its case: the interpreter, numpy,
numpy and h5py, and ``import gencase.cli``, each in a fresh process, best of N.

usage: python bench/gencase_vs_genCase.py GENCASE_BINARY [--only NAME,...] [--out DIR]
                                          [--repeat N] [--floor]
"""

from __future__ import annotations

import argparse
import compileall
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
EXAMPLES = os.path.join(ROOT, "tests", "data", "dualsphysics", "examples")
PERFTEST = os.path.join(ROOT, "cases", "perftest")


def timed(cmd, cwd, env):
    """(exit status, wall s, CPU s) of one child process."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    return status, time.perf_counter() - t0, usage.ru_utime + usage.ru_stime


def floor(work, env, repeat):
    """Prints the start-up's table: each step in a fresh process, least wall and CPU s."""
    print("| start-up step | wall (s) | CPU (s) |\n|---|---|---|")
    for label, code in (("python -c pass", "pass"), ("import numpy", "import numpy"),
                        ("import numpy, h5py", "import numpy, h5py"),
                        ("import gencase.cli", "import gencase.cli")):
        _, wall, cpu = best_of([timed([sys.executable, "-c", code], work, env)
                                for _ in range(repeat)])
        print(f"| {label} | {wall:.3f} | {cpu:.3f} |", flush=True)
    print()


def cases(work):
    """(label, xml path) of every case timed."""
    out = []
    for xml in sorted(glob.glob(os.path.join(EXAMPLES, "*", "*.xml"))):
        folder = os.path.basename(os.path.dirname(xml))
        out.append((f"{folder}/{os.path.splitext(os.path.basename(xml))[0]}", xml))
    stl_dir = os.path.join(work, "stl")
    subprocess.run([sys.executable, os.path.join(ROOT, "bench", "stl_case.py"), stl_dir],
                   check=True, stdout=subprocess.DEVNULL)
    out.append(("bench/stl_case.py TorusTank_Def", os.path.join(stl_dir, "TorusTank_Def.xml")))
    for size in ("100K", "200K", "400K", "01M", "02M", "04M", "07M", "13M"):
        out.append((f"perftest/Spheric2Dam_{size}",
                    os.path.join(PERFTEST, f"Spheric2Dam_{size}.xml")))
    return out


def best_of(runs):
    """(last exit status, least wall s, least CPU s) of timed() runs."""
    return runs[-1][0], min(r[1] for r in runs), min(r[2] for r in runs)


def row(label, xml, gencase_bin, work, env, repeat):
    name = os.path.splitext(os.path.basename(xml))[0]
    out = os.path.join(work, "out", label.replace("/", "__").replace(" ", "_"))
    load = os.getloadavg()[0]
    genc, ours = [], []
    for _ in range(repeat):
        shutil.rmtree(out, ignore_errors=True)
        genc.append(timed([gencase_bin, xml[:-4], os.path.join(out, "GenCase", name),
                           "-save:all"], os.path.dirname(xml), env))
        ours.append(timed([sys.executable, "-m", "gencase.cli", xml,
                           os.path.join(out, "gencase"), "--quiet", "--name", name],
                          os.path.dirname(xml), env))
    (st_g, wall_g, cpu_g), (st_o, wall_o, cpu_o) = best_of(genc), best_of(ours)
    summary = os.path.join(out, "gencase", name + ".json")
    n = json.load(open(summary))["np"] if st_o == 0 and os.path.exists(summary) else None
    both = st_g == 0 and st_o == 0
    return (f"| {label} | {n if n is not None else '-'} | {wall_g:.2f} | {wall_o:.2f} | "
            f"{wall_o / wall_g:.1f} | {cpu_g:.2f} | {cpu_o:.2f} | "
            f"{cpu_o / cpu_g if both and cpu_g > 0 else float('nan'):.1f} | {load:.2f} |"
            + ("" if both else f" GenCase exit {st_g >> 8}, gencase exit {st_o >> 8} |"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("gencase_bin", help="GenCase_linux64 (libgomp on LD_LIBRARY_PATH)")
    ap.add_argument("--only", help="comma-separated parts of case labels to time")
    ap.add_argument("--out", help="work folder (default: a temporary one, removed)")
    ap.add_argument("--repeat", type=int, default=1, help="runs per case and program (best)")
    ap.add_argument("--floor", action="store_true", help="time the start-up first")
    a = ap.parse_args()
    work = a.out or tempfile.mkdtemp(prefix="gencase_vs_")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    for package in ("gencase", "solver"):
        compileall.compile_dir(os.path.join(ROOT, package), quiet=1)
    if a.floor:
        floor(work, env, a.repeat)
    print("| case | particles | GenCase wall (s) | gencase wall (s) | ratio wall | "
          "GenCase CPU (s) | gencase CPU (s) | ratio CPU | load |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, xml in cases(work):
        if a.only and not any(k in label for k in a.only.split(",")):
            continue
        print(row(label, xml, os.path.abspath(a.gencase_bin), work, env, a.repeat),
              flush=True)
    if not a.out:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
