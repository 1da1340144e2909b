"""DualSPHysics's own speed on the perftest dam break, the baseline of every sphsolver figure.

Runs DualSPHysics's GenCase and solver (Linux binaries, not part of FlumeSPH: copy them into
an ignored folder, see bench/README.md) on ``cases/perftest/Spheric2Dam_<size>.xml`` with the
settings of DualSPHysics's performance test (``-symplectic -ddt:3 -cellmode:h -sv:none``,
``-svres``) and a short ``--tmax``, then reads each ``Run.out``: particles, steps,
``Simulation Runtime``, memory.  ns per particle-step = runtime / (steps x particles).
Prints a markdown table and writes it, the Run.out files and one JSON line per size to
``--results``.  Nothing is asserted.

    python bench/dsph_perftest.py --oracle .oracle --sizes 01M,04M,13M --mode gpu --tmax 0.1
    python bench/dsph_perftest.py --oracle .oracle --sizes 100K --mode cpu --tmax 0.001 --dp 0.03

The oracle folder holds ``GenCase_linux64.xz`` and ``DualSPHysics5.0_linux64.xz`` (or the
unpacked binaries) and ``libgomp.so.1``; they are unpacked to ``--bin``.
"""

from __future__ import annotations

import argparse
import json
import lzma
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PERFTEST = os.path.join(HERE, "..", "cases", "perftest")
OPTIONS = ["-symplectic", "-ddt:3", "-cellmode:h", "-sv:none", "-svres"]


def unpack(oracle: str, name: str, bindir: str) -> str:
    """The executable ``name`` in ``bindir``, unpacked from ``oracle/name.xz`` once."""
    target = os.path.join(bindir, name)
    if os.access(target, os.X_OK):
        return target
    plain, packed = os.path.join(oracle, name), os.path.join(oracle, name + ".xz")
    os.makedirs(bindir, exist_ok=True)
    if os.path.exists(plain):
        shutil.copyfile(plain, target + ".tmp")
    elif os.path.exists(packed):
        with lzma.open(packed) as src, open(target + ".tmp", "wb") as dst:
            shutil.copyfileobj(src, dst)
    else:
        raise SystemExit(f"dsph_perftest: neither {plain} nor {packed} exists "
                         "(copy DualSPHysics's binaries there, see bench/README.md)")
    os.chmod(target + ".tmp", 0o755)
    os.replace(target + ".tmp", target)
    return target


def run_logged(cmd: list[str], log: str, cwd: str, env: dict, limit_s: float) -> float:
    t0 = time.perf_counter()
    with open(log, "w") as out:
        proc = subprocess.run(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT,
                              timeout=limit_s)
    if proc.returncode != 0:
        tail = open(log).read()[-2000:]
        raise RuntimeError(f"{os.path.basename(cmd[0])} exited {proc.returncode}:\n{tail}")
    return time.perf_counter() - t0


def read_run_out(path: str) -> dict:
    """Particles, steps, runtime and memory from a DualSPHysics Run.out."""
    text = open(path, errors="replace").read()

    def number(pattern, cast=float):
        m = re.search(pattern, text)     # v5.4 writes thousands separators: 14,428
        return cast(m.group(1).replace(",", "")) if m else None

    row = {"particles": number(r"Particles of simulation \(initial\): ([\d,]+)", int),
           "steps": number(r"Steps of simulation\.*: ([\d,]+)", int),
           "runtime_s": number(r"Simulation Runtime\.*: ([\d.eE+-]+)"),
           "gpu_memory_bytes": number(r"GPU Memory\.*: ([\d,]+)", int),
           "cpu_memory_bytes": number(r"CPU Memory\.*: ([\d,]+)", int)}
    card = re.search(r"NVIDIA[^\"\n]*", text)
    mode = re.search(r'RunMode="([^"]*)"', text)
    row["device"] = card.group(0).strip() if card else (mode.group(1) if mode else None)
    if row["particles"] and row["steps"] and row["runtime_s"]:
        row["ns_per_particle_step"] = row["runtime_s"] * 1e9 / (row["steps"] * row["particles"])
    return row


def bench_size(size: str, args, gencase: str, solver: str, env: dict) -> dict:
    xml = os.path.abspath(os.path.join(PERFTEST, f"Spheric2Dam_{size}.xml"))
    if not os.path.exists(xml):
        raise SystemExit(f"dsph_perftest: {xml} does not exist (sizes: 100K 200K 400K 01M 02M "
                         "04M 07M 13M)")
    work = os.path.join(args.work, size)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    name = os.path.join(work, "case", f"Spheric2Dam_{size}")
    gc_cmd = [gencase, xml[:-4], name, "-createdirs:1"] + ([f"-dp:{args.dp}"] if args.dp else [])
    gencase_s = run_logged(gc_cmd, os.path.join(work, "gencase.log"), os.path.dirname(xml), env,
                           args.limit)
    run_dir = os.path.join(work, "run")
    cmd = [solver, "-name", name, "-dirout", run_dir, "-dirdataout", "data",
           "-gpu" if args.mode == "gpu" else "-cpu", f"-tmax:{args.tmax}"] + OPTIONS
    wall_s = run_logged(cmd, os.path.join(work, "dsph.log"), work, env, args.limit)
    row = read_run_out(os.path.join(run_dir, "Run.out"))
    row.update(size=size, mode=args.mode, tmax=args.tmax, gencase_s=round(gencase_s, 2),
               wall_s=round(wall_s, 2), options=" ".join(OPTIONS))
    shutil.copyfile(os.path.join(run_dir, "Run.out"),
                    os.path.join(args.results, f"dsph_Run_{size}.out"))
    shutil.rmtree(os.path.join(work, "case"), ignore_errors=True)   # GB at 13M
    return row


def table(rows: list[dict]) -> str:
    lines = ["| case | mode | particles | steps | runtime (s) | ns/particle-step | memory |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        mem = r.get("gpu_memory_bytes") or r.get("cpu_memory_bytes")
        per_particle = f"{mem / r['particles']:.1f} B/p" if mem and r["particles"] else "-"
        lines.append(f"| Spheric2Dam_{r['size']} | {r['mode']} | {r['particles']} | {r['steps']} | "
                     f"{r['runtime_s']:.3f} | {r.get('ns_per_particle_step', float('nan')):.2f} | "
                     f"{per_particle} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--oracle", required=True, help="folder with DualSPHysics's binaries")
    ap.add_argument("--sizes", default="01M,04M,13M")
    ap.add_argument("--mode", choices=("gpu", "cpu"), default="gpu")
    ap.add_argument("--tmax", type=float, default=0.1, help="simulated time per run [s]")
    ap.add_argument("--dp", type=float, help="GenCase -dp: (a smaller case of the same XML)")
    ap.add_argument("--work", default="/tmp/dsph_perftest", help="scratch folder")
    ap.add_argument("--bin", default="/tmp/dsph_perftest/bin", help="unpacked binaries")
    ap.add_argument("--results", default=".", help="folder for the table and the Run.out files")
    ap.add_argument("--limit", type=float, default=600, help="seconds per program run")
    args = ap.parse_args(argv)
    os.makedirs(args.results, exist_ok=True)
    gencase = unpack(args.oracle, "GenCase_linux64", args.bin)
    solver = unpack(args.oracle, "DualSPHysics5.0_linux64", args.bin)
    libgomp = os.path.join(args.oracle, "libgomp.so.1")
    if os.path.exists(libgomp):
        shutil.copyfile(libgomp, os.path.join(args.bin, "libgomp.so.1"))
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = args.bin + (":" + env["LD_LIBRARY_PATH"]
                                         if env.get("LD_LIBRARY_PATH") else "")
    rows = []
    for size in args.sizes.split(","):
        try:
            row = bench_size(size.strip(), args, gencase, solver, env)
        except (RuntimeError, subprocess.TimeoutExpired) as exc:
            print(f"dsph_perftest: {size}: {exc}", file=sys.stderr, flush=True)
            continue
        rows.append(row)
        print("DSPHROW " + json.dumps(row), flush=True)
        with open(os.path.join(args.results, "dsph_perftest.jsonl"), "a") as f:
            f.write(json.dumps(row) + "\n")
    text = table(rows)
    print(text)
    with open(os.path.join(args.results, "dsph_perftest.md"), "w") as f:
        f.write(text + "\n")
    return 0 if len(rows) == len(args.sizes.split(",")) else 1


if __name__ == "__main__":
    sys.exit(main())
