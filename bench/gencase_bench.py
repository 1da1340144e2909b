#!/usr/bin/env python3
"""Speed and peak memory of gencase on the DualSPHysics perftest cases (Spheric2Dam, 100K-13M).

Each case runs in its own process (``python -m gencase.cli CASE OUT --quiet``); the wall time
and the peak resident memory of that process (``os.wait4`` rusage, imports and HDF5 writing
included) are reported as a Markdown table.  Reference (issue): GenCase v5 makes the 4M case
(Spheric2Dam_04M) in 1.5 s using 280 MB; the target is within 2x (3 s, 560 MB).

With --check each output is also compared with GenCase's particles for that case
(tests/data/perftest/, by tests/data/conformance/check.py: counts, position hash, samples).

usage: python bench/gencase_bench.py [--cases 100K,04M] [--repeat 2] [--out /tmp/gcbench] [--check]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
PERFTEST = os.path.join(ROOT, "cases", "perftest")
EXPECTED = os.path.join(ROOT, "tests", "data", "perftest")
SIZES = ["100K", "200K", "400K", "01M", "02M", "04M", "07M", "13M"]


def run_one(xml, out):
    shutil.rmtree(out, ignore_errors=True)
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "gencase.cli", xml, out, "--quiet"],
                            stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    err = proc.stderr.read().decode()
    if status != 0:
        raise SystemExit(f"gencase failed on {xml}: {err}")
    name = os.path.splitext(os.path.basename(xml))[0]
    with open(os.path.join(out, name + ".json")) as f:
        summary = json.load(f)
    return wall, usage.ru_maxrss / 1024.0, summary


def matches_gencase(name, out):
    """True when the particles in OUT/NAME.h5 are GenCase's (tests/data/perftest/NAME)."""
    sys.path.insert(0, os.path.join(ROOT, "tests", "data", "conformance"))
    import check
    ours = check.read_ours(os.path.join(out, name + ".h5"))
    lines = []
    ok = check.compare(os.path.join(EXPECTED, name), ours, strict_idp=True, out=lines.append)
    if not ok:
        print("\n".join(lines), file=sys.stderr)
    return ok


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", default=",".join(SIZES), help="sizes to run (default all)")
    ap.add_argument("--repeat", type=int, default=2, help="runs per case (best wall kept)")
    ap.add_argument("--out", default="/tmp/gencase_bench")
    ap.add_argument("--check", action="store_true",
                    help="compare each case with GenCase's particles (tests/data/perftest)")
    a = ap.parse_args(argv)
    rows = []
    for size in a.cases.split(","):
        xml = os.path.join(PERFTEST, f"Spheric2Dam_{size}.xml")
        best = None
        for _ in range(a.repeat):
            wall, mem, s = run_one(xml, os.path.join(a.out, size))
            best = (wall, mem, s) if best is None or wall < best[0] else best
        wall, mem, s = best
        if a.check:
            ok = matches_gencase(f"Spheric2Dam_{size}", os.path.join(a.out, size))
            print(f"{size}: {'identical to' if ok else 'DIFFERS from'} GenCase", file=sys.stderr)
        inproc = s.get("seconds", float("nan"))
        rows.append((size, s["np"], s["counts"]["fluid"], wall, inproc, mem,
                     mem * 1048576 / max(s["np"], 1)))
        print(f"{size}: {s['np']} particles, {wall:.2f} s wall ({inproc:.2f} s in gencase), "
              f"{mem:.0f} MB peak", file=sys.stderr)
    print("| case | particles | fluid | wall (s) | generation before writing (s) | peak RSS (MB) | bytes/particle |")
    print("|---|---|---|---|---|---|---|")
    for size, n, nf, wall, inproc, mem, bpp in rows:
        print(f"| Spheric2Dam_{size} | {n:,} | {nf:,} | {wall:.2f} | {inproc:.2f} | {mem:.0f} | "
              f"{bpp:.0f} |".replace(",", " "))
    shutil.rmtree(a.out, ignore_errors=True)


if __name__ == "__main__":
    main()
