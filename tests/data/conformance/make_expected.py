#!/usr/bin/env python3
"""Write a probe's expected files from what DualSPHysics's GenCase made of its case.

usage:
  make_expected.py GENCASE_OUT PROBE_DIR [--source-xml NAME] [--full-limit N] [--samples N]

GENCASE_OUT is the output path given to GenCase (``GenCase case out/case`` -> ``out/case``):
``out/case.bi4``, ``out/case.xml`` and GenCase's log ``out/case.out`` are read. PROBE_DIR gets
expected.json and, up to --full-limit particles (default 20000), every particle
(expected_points.csv.gz, plus expected_rhop.csv.gz / expected_vel.csv.gz where density or
velocity is not uniform); above it, a position hash (check.position_hash over all particles)
and --samples particles (default 2000, spread over every mk block, with their density and
velocity) in expected_samples.csv.gz. The layout is the one check.py reads (README.md).
"""
import argparse
import gzip
import json
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bi4  # noqa: E402
from check import TYPE_NAMES, position_hash  # noqa: E402

HASH_QUANTUM_DP = 1e-4     # positions hashed on a grid of dp/10^4 (check.position_hash)


def _g(x):
    return float(f"{float(x):.9g}")


def read_log(path):
    """GenCase's version line, particle summary and printed hswl / speeds / coefh."""
    text = open(path, encoding="latin-1").read() if os.path.exists(path) else ""
    lines = text.splitlines()
    out = {"summary": [], "stdout": {}}
    m = re.search(r"GenCase v[0-9.]+ \([0-9-]+\)", text)
    out["version"] = m.group(0) if m else "GenCase"
    for i, ln in enumerate(lines):
        if ln.startswith("Particle summary:"):
            block = [ln] + [x for x in lines[i + 1:i + 9] if x.strip()][:6]
            out["summary"] = [x.rstrip() for x in block]
    for key, label in (("hswl", "Maximum depth"), ("speedsystem", "Speed of system"),
                       ("speedsound", "Speed of sound")):
        for ln in lines:
            mm = re.match(label + r": ([-+0-9.eE]+) \((\w+)\)", ln)
            if mm:
                out["stdout"][key] = {"value": float(mm.group(1)), "how": mm.group(2)}
    mm = re.search(r"Coefh:([0-9.eE+-]+) \(hdp:([0-9.eE+-]+)\)", text)
    if mm:
        out["stdout"]["coefh"] = float(mm.group(1))
        out["stdout"]["hdp"] = float(mm.group(2))
    return out


def read_constants(xml_path):
    c = bi4.xml_section(xml_path, "constants")
    out = {}
    for el in c if c is not None else []:
        if el.tag == "gravity":
            out["gravity"] = [float(el.get(k)) for k in "xyz"]
        elif el.tag == "data2d":
            out["data2d"] = el.get("value") == "true"
        elif el.get("value") is not None:
            out[el.tag] = float(el.get("value"))
    return out


def read_floatings(xml_path):
    parts = bi4.xml_section(xml_path, "particles")
    out = {}
    for el in parts if parts is not None else []:
        if el.tag != "floating":
            continue
        f = {"massbody": float(el.find("massbody").get("value")),
             "masspart": float(el.find("masspart").get("value")),
             "center": [float(el.find("center").get(k)) for k in "xyz"],
             "inertia": [[float(v) for v in row.attrib.values()]
                         for row in el.find("inertia")]}
        out[int(el.get("mk"))] = f
    return out


def _write_csv(path, header, rows):
    with gzip.open(path, "wt") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(r) + "\n")


def _sample(idx_by_block, n):
    """About n indices spread evenly over the blocks (every block's first and last too)."""
    total = sum(len(ix) for ix in idx_by_block)
    picked = []
    for ix in idx_by_block:
        k = max(2, int(round(n * len(ix) / max(total, 1))))
        sel = np.unique(np.linspace(0, len(ix) - 1, min(k, len(ix))).round().astype(int))
        picked.append(ix[sel])
    return np.concatenate(picked) if picked else np.zeros(0, dtype=np.int64)


def make(gencase_out, probe_dir, source_xml="case.xml", full_limit=20000, samples=2000):
    d = bi4.read_case(gencase_out + ".bi4", gencase_out + ".xml")
    blocks, _ = bi4.read_blocks(gencase_out + ".xml")
    log = read_log(gencase_out + ".out")
    consts = read_constants(gencase_out + ".xml")
    floats = read_floatings(gencase_out + ".xml")
    order = np.argsort(d["idp"])
    pos, idp = d["pos"][order], d["idp"][order].astype(np.int64)
    mk, tp = d["mk"][order].astype(np.int64), d["type"][order].astype(np.int64)
    rhop, vel = d["rhop"][order], d["vel"][order]
    dp = consts.get("dp")
    exp = {"format": "gencase-expected/1", "gencase": log["version"], "source_xml": source_xml,
           "dp": dp, "data2d": consts.get("data2d", False), "np": int(len(pos)),
           "counts": {t: int((tp == i).sum()) for i, t in enumerate(TYPE_NAMES)}}
    with open(gencase_out + ".xml", encoding="latin-1") as f:
        vtk = re.findall(r'<vtkout mkboundfirst="(\d+)" mkfluidfirst="(\d+)"', f.read())
    if vtk:
        exp["mkboundfirst"], exp["mkfluidfirst"] = int(vtk[-1][0]), int(vtk[-1][1])
    for b in blocks:
        if b["mk"] in floats and b["type"] == "floating":
            b["floating"] = floats[b["mk"]]
    exp["blocks"] = blocks
    exp["limits"] = {"posmin": pos.min(0).tolist() if len(pos) else [0, 0, 0],
                     "posmax": pos.max(0).tolist() if len(pos) else [0, 0, 0]}
    exp["positions_stored_as"] = "double" if d["pos_double"] else "float"
    exp["constants"] = consts
    exp["gencase_stdout"] = log["stdout"]
    exp["gencase_summary"] = log["summary"]
    exp["bi4_periodic"] = {k: (list(v) if isinstance(v, tuple) else v)
                           for k, v in d["header"].items() if k.startswith("Peri")}
    exp["block_stats"] = []
    for b in blocks:
        sel = (mk == b["mk"]) & (tp == TYPE_NAMES.index(b["type"]))
        if sel.any():
            p = pos[sel]
            exp["block_stats"].append({"type": b["type"], "mk": b["mk"], "count": int(sel.sum()),
                                       "min": p.min(0).tolist(), "max": p.max(0).tolist(),
                                       "centroid": p.mean(0).tolist()})
    uniform = bool(len(rhop) == 0 or rhop.min() == rhop.max())
    still = bool(len(vel) == 0 or not np.any(vel))
    exp["rhop"] = {"uniform": uniform, "min": float(rhop.min()) if len(rhop) else 0.0,
                   "max": float(rhop.max()) if len(rhop) else 0.0}
    exp["velocity"] = {"all_zero": still, "max_abs": float(np.abs(vel).max()) if len(vel) else 0.0}
    os.makedirs(probe_dir, exist_ok=True)
    pts = lambda i: [str(idp[i]), *(f"{_g(v)}" for v in pos[i]), str(mk[i]), TYPE_NAMES[tp[i]]]
    if len(pos) <= full_limit:
        exp["points"] = {"mode": "full", "file": "expected_points.csv.gz"}
        _write_csv(os.path.join(probe_dir, "expected_points.csv.gz"),
                   ["idp", "x", "y", "z", "mk", "type"], (pts(i) for i in range(len(pos))))
        if not uniform:
            _write_csv(os.path.join(probe_dir, "expected_rhop.csv.gz"), ["idp", "rhop"],
                       ([str(idp[i]), f"{float(rhop[i]):.9g}"] for i in range(len(pos))))
        if not still:
            _write_csv(os.path.join(probe_dir, "expected_vel.csv.gz"), ["idp", "vx", "vy", "vz"],
                       ([str(idp[i]), *(f"{float(v):.9g}" for v in vel[i])]
                        for i in range(len(pos))))
    else:
        origin = pos.min(0)
        quantum = HASH_QUANTUM_DP * dp
        exp["points"] = {"mode": "hash", "hash": position_hash(pos, mk, tp, origin, quantum),
                         "hash_origin": origin.tolist(), "hash_quantum": quantum,
                         "samples_file": "expected_samples.csv.gz", "samples": 0}
        by_block = [np.nonzero((mk == b["mk"]) & (tp == TYPE_NAMES.index(b["type"])))[0]
                    for b in blocks]
        pick = _sample(by_block, samples)
        exp["points"]["samples"] = int(len(pick))
        header = ["idp", "x", "y", "z", "mk", "type", "rhop"] + (["vx", "vy", "vz"]
                                                                  if not still else [])
        _write_csv(os.path.join(probe_dir, "expected_samples.csv.gz"), header,
                   (pts(i) + [f"{float(rhop[i]):.9g}"]
                    + ([f"{float(v):.9g}" for v in vel[i]] if not still else []) for i in pick))
    with open(os.path.join(probe_dir, "expected.json"), "w") as f:
        json.dump(exp, f, indent=1)
    return exp


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("gencase_out")
    ap.add_argument("probe_dir")
    ap.add_argument("--source-xml", default="case.xml")
    ap.add_argument("--full-limit", type=int, default=20000)
    ap.add_argument("--samples", type=int, default=2000)
    a = ap.parse_args(argv)
    exp = make(a.gencase_out, a.probe_dir, a.source_xml, a.full_limit, a.samples)
    print(f"{a.probe_dir}: {exp['np']} particles, points {exp['points']['mode']}")


if __name__ == "__main__":
    main()
