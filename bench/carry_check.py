"""Sizes of what each device call carries, against the 64 MiB a call may carry.

A GPU machine with no package registry gets only what a call carries: the working tree
(tracked and untracked-not-ignored files) plus the ignored paths named in the call.  Warp
takes two calls (``bench/pack_warp.sh --xz``: .whl/site_00, site_01) or three (the wheel
split: .whl/part_00..02); DualSPHysics 5.0's binaries (.oracle) ride with the first part,
the bench check's CPU result (.bench_cache) with the last, DualSPHysics 5.4's (.oracle54)
with the first call after them; each call is one of bench/README.md's table:

    call 1: the tree + .oracle + the first part           -> gpu_run.sh dsph
    call 2 (and 3): the tree + the next part [+ .bench_cache] -> card bench inout
    later: the tree + .oracle54                           -> dsphpaper8 paper8
    later calls: the tree alone (Warp stays installed while the machine is warm)

This prints each call's size and exits 1 when one is over the limit or a part is missing.

    python bench/carry_check.py
"""

from __future__ import annotations

import glob
import os
import subprocess
import sys

LIMIT = 64 * 2**20
REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def tree_bytes() -> int:
    names = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=REPO, check=True, capture_output=True).stdout.decode().split("\0")
    return sum(os.path.getsize(os.path.join(REPO, n)) for n in names
               if n and os.path.isfile(os.path.join(REPO, n)))


def path_bytes(pattern: str) -> tuple[int, list[str]]:
    found = sorted(glob.glob(os.path.join(REPO, pattern)))
    total = 0
    for path in found:
        if os.path.isdir(path):
            total += sum(os.path.getsize(os.path.join(d, f))
                         for d, _, files in os.walk(path) for f in files)
        else:
            total += os.path.getsize(path)
    return total, [os.path.relpath(p, REPO) for p in found]


def main() -> int:
    tree = tree_bytes()
    oracle, _ = path_bytes(".oracle")
    extra_last = {p: path_bytes(p)[0] for p in (".whl/mpi", ".bench_cache") if path_bytes(p)[0]}
    oracle54, _ = path_bytes(".oracle54")
    parts = path_bytes(".whl/site_0*")[1] or path_bytes(".whl/part_0*")[1]
    calls = []
    for k, part in enumerate(parts):
        items = {"tree": tree, part: path_bytes(part)[0]}
        if k == 0:
            items[".oracle"] = oracle
        if k == len(parts) - 1:
            items.update(extra_last)
        calls.append((str(k + 1), items))
    if oracle54:
        calls.append(("dsphpaper8", {"tree": tree, ".oracle54": oracle54}))
    calls.append(("later", {"tree": tree}))
    bad = [] if len(parts) in (2, 3) else ["the Warp parts (bash bench/pack_warp.sh)"]
    if not oracle:
        bad.append(".oracle")
    for name, items in calls:
        total = sum(items.values())
        detail = ", ".join(f"{k} {v / 2**20:.1f} MiB" for k, v in items.items())
        flag = "ok" if total <= LIMIT else "OVER THE LIMIT"
        print(f"call {name}: {total / 2**20:6.1f} MiB of {LIMIT / 2**20:.0f} ({detail}) {flag}")
        if total > LIMIT:
            bad.append(f"call {name}")
    if bad:
        print("missing or too large: " + ", ".join(bad) + " (bench/README.md)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
