"""DualSPHysics v5.4 on the paper's case (flow past a sphere on a rough bed, inlet and outlet),
the reference for sphsolver's run of the same case on the same card.

Writes ``cases/sphere_rough_bed/case.xml`` in the form GenCase v5.0.229 reads (the spacing as
a number, the ``<simulationdomain>`` x limits as numbers: GenCase 5.0 evaluates no ``#``
expression there), builds it with DualSPHysics's GenCase, replaces the ``#`` expressions that
GenCase leaves in ``<execution>`` by their values (DualSPHysics 5.4 no longer evaluates them),
runs DualSPHysics 5.4 (``-svres``, parts every ``--tout``) and reads its ``Run.out`` and
``RunPARTs.csv``: steps, runtime, the steps at DtMin, the excluded particles and the particle
count per part.  A run that stops early (DualSPHysics's own failure or ``--limit``) is
reported as such, with what it had.  Nothing is asserted.

    python bench/dsph_paper.py --oracle .oracle54 --dp 0.008 --tmax 5 --tout 0.05 --mode gpu
    python bench/dsph_paper.py --oracle .oracle54 --dp 0.02 --tmax 0.01 --tout 0.005 --mode cpu

The oracle folder holds ``GenCase_linux64.xz``, ``DualSPHysics5.4_linux64.xz`` (or the
unpacked binaries) and ``libgomp.so.1`` (bench/README.md).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

from dsph_perftest import read_run_out, unpack

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "cases", "sphere_rough_bed", "case.xml")
BUFFER_LAYERS = 6     # the case's Nbuf: the simulation domain reaches (Nbuf + 1) dp past x = 0, Lx
LENGTH = 1.14         # the case's Lx (m)


def gencase50_xml(case_xml: str, dp: float) -> str:
    """The text of ``case_xml`` with ``dp`` and the x limits of the domain as numbers."""
    text = open(case_xml, encoding="utf-8").read()
    reach = (BUFFER_LAYERS + 1) * dp
    subs = [(r'<definition dp="[^"]*"', f'<definition dp="{dp!r}"'),
            (r'(<posmin x=)"#[^"]*"', rf'\g<1>"{-reach!r}"'),
            (r'(<posmax x=)"#[^"]*"', rf'\g<1>"{LENGTH + reach!r}"')]
    for pattern, value in subs:
        text, n = re.subn(pattern, value, text, count=1)
        if n != 1:
            raise SystemExit(f"dsph_paper: {case_xml}: no match for {pattern}")
    return text


def resolve_execution(xml_path: str) -> int:
    """Replaces each ``attr="#expr"`` inside ``<execution>`` of GenCase's output XML by the
    value of ``expr`` over the ``<uservars>`` GenCase wrote there; returns how many.  Text
    edits: GenCase's XML may hold a raw '<' inside attributes."""
    text = open(xml_path, encoding="utf-8").read()
    start, end = text.index("<execution>"), text.index("</execution>")
    block = text[start:end]
    names = {k: getattr(math, k) for k in ("sqrt", "log", "exp", "sin", "cos", "tan", "pi")}
    for name, value in re.findall(r'<varnum\s+name="([^"]+)"\s+value="([^"]+)"', block):
        names[name] = float(value)

    def value_of(match):
        v = float(eval(match.group(2), {"__builtins__": {}}, names))
        return f'{match.group(1)}="{int(v) if v.is_integer() else repr(v)}"'

    block, count = re.subn(r'(\w+)="#([^"]*)"', value_of, block)
    with open(xml_path, "w", encoding="utf-8") as out:
        out.write(text[:start] + block + text[end:])
    return count


def read_parts_csv(path: str) -> list[dict]:
    """RunPARTs.csv of DualSPHysics (``;``-separated, one row per part), or [] if absent."""
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:      # the rows, then '#' lines naming the columns
        lines = [line for line in f if not line.startswith("#")]
    return [dict(row) for row in csv.DictReader(lines, delimiter=";")]


def run_summary(run_dir: str) -> dict:
    """What DualSPHysics's Run.out says about the run (a failed or stopped run included)."""
    out = os.path.join(run_dir, "Run.out")
    text = open(out, errors="replace").read() if os.path.exists(out) else ""
    row = read_run_out(out) if text else {}

    def number(pattern, cast=float):
        m = re.search(pattern, text)
        return cast(m.group(1).replace(",", "")) if m else None

    row["dtmin_steps"] = number(r"DTs adjusted to DtMin\.*: ([\d,]+)", int)
    row["excluded"] = number(r"Excluded particles\.*: ([\d,]+)", int)
    row["particles_total"] = number(r"Particles of simulation \(total\)\.*: ([\d,]+)", int)
    row["finished"] = "Finished execution" in text
    errors = re.findall(r"\*\*\* (?:Exception|Error)[^\n]*(?:\n[^\n]+){0,3}", text)
    row["error"] = errors[-1] if errors else None
    parts = read_parts_csv(os.path.join(run_dir, "RunPARTs.csv"))
    row["parts"] = len(parts)
    if parts:
        count = lambda r, key: int(r[key].replace(",", ""))
        row["last_part_time"] = float(parts[-1]["TimeStep [s]"])
        row["per_part"] = [{"time": float(r["TimeStep [s]"]), "np": count(r, "NpSim"),
                            "new": count(r, "NpNew"), "out": count(r, "NpOut"),
                            "dtmin_steps": count(r, "DTsMin")} for r in parts]
    return row


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--oracle", required=True, help="folder with GenCase and DualSPHysics 5.4")
    ap.add_argument("--dp", type=float, default=0.008)
    ap.add_argument("--tmax", type=float, default=5.0)
    ap.add_argument("--tout", type=float, default=0.05)
    ap.add_argument("--mode", choices=("gpu", "cpu"), default="gpu")
    ap.add_argument("--work", default="/tmp/dsph_paper")
    ap.add_argument("--results", default="dsph_paper_results")
    ap.add_argument("--limit", type=float, default=540.0, help="seconds for the solver")
    args = ap.parse_args(argv)

    bindir = os.path.join(args.work, "bin")
    gencase = unpack(args.oracle, "GenCase_linux64", bindir)
    solver = unpack(args.oracle, "DualSPHysics5.4_linux64", bindir)
    shutil.copyfile(os.path.join(args.oracle, "libgomp.so.1"), os.path.join(bindir, "libgomp.so.1"))
    env = dict(os.environ, LD_LIBRARY_PATH=bindir)
    case_dir, run_dir = os.path.join(args.work, "case"), os.path.join(args.work, "run")
    for d in (case_dir, run_dir):
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(case_dir)
    os.makedirs(args.results, exist_ok=True)
    xml = os.path.join(case_dir, "SphereRoughBed.xml")
    with open(xml, "w", encoding="utf-8") as f:
        f.write(gencase50_xml(CASE, args.dp))
    name = os.path.join(case_dir, "out", "Srb")
    t0 = time.perf_counter()
    with open(os.path.join(args.results, "gencase.log"), "w") as log:
        rc = subprocess.run([gencase, xml[:-4], name, "-createdirs:1"], cwd=case_dir, env=env,
                            stdout=log, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        print(f"dsph_paper: GenCase exited {rc} (see {args.results}/gencase.log)")
        return 1
    gencase_s = time.perf_counter() - t0
    resolved = resolve_execution(name + ".xml")
    cmd = [solver, "-name", name, "-dirout", run_dir, "-dirdataout", "data",
           "-gpu" if args.mode == "gpu" else "-cpu", "-svres", f"-tmax:{args.tmax}",
           f"-tout:{args.tout}"]
    t0 = time.perf_counter()
    stopped = None
    with open(os.path.join(args.results, "dsph.log"), "w") as log:
        proc = subprocess.Popen(cmd, cwd=args.work, env=env, stdout=log, stderr=subprocess.STDOUT)
        try:
            rc = proc.wait(timeout=args.limit)
        except subprocess.TimeoutExpired:
            proc.terminate()
            rc = proc.wait()
            stopped = f"stopped at the limit of {args.limit:g} s"
    wall_s = time.perf_counter() - t0
    row = run_summary(run_dir)
    row.update(dp=args.dp, mode=args.mode, tmax=args.tmax, exit_code=rc, stopped=stopped,
               gencase_s=round(gencase_s, 2), wall_s=round(wall_s, 2),
               resolved_expressions=resolved, command=" ".join(os.path.basename(c) if i == 0 else c
                                                               for i, c in enumerate(cmd)))
    for f in ("Run.out", "RunPARTs.csv"):
        if os.path.exists(os.path.join(run_dir, f)):
            shutil.copyfile(os.path.join(run_dir, f), os.path.join(args.results, f))
    with open(os.path.join(args.results, "summary.json"), "w") as f:
        json.dump(row, f, indent=1)
    state = "finished" if row["finished"] else (stopped or f"exit {rc}: {row['error']}")
    print(f"DualSPHysics 5.4 {args.mode} ({row.get('device')}): paper's case dp {args.dp}: "
          f"{row.get('particles')} particles, {row.get('steps')} steps, {row['parts']} parts "
          f"to t = {row.get('last_part_time')} s; DtMin steps {row['dtmin_steps']}, excluded "
          f"{row['excluded']}; runtime {row.get('runtime_s')} s, "
          f"{row.get('ns_per_particle_step') or float('nan'):.2f} ns/particle-step; {state}")
    return 0 if row["finished"] else 1


if __name__ == "__main__":
    sys.exit(main())
