#!/usr/bin/env python3
"""Write a probe's expected files from what DualSPHysics's GenCase made of its case.xml.

usage:
  expected_from_gencase.py [--hash [--samples N]] OUT_DIR GENCASE_OUT/NAME [SOURCE_XML]

GENCASE_OUT/NAME is the output name given to GenCase (``GenCase case GENCASE_OUT/NAME``):
NAME.bi4, NAME.xml and NAME.out (GenCase's printed log, saved by GenCase beside them) are
read. OUT_DIR receives expected.json in the format check.py reads (counts per type and
mk block, limits, constants, floating-body data, what GenCase printed), and either the
full point list (expected_points.csv.gz, expected_rhop.csv.gz, expected_vel.csv.gz) or,
with --hash (large cases), a sha256 of the sorted positions rounded to dp/1000
(check.position_hash) and N sampled particles with their density and, where GenCase set
one, velocity (expected_samples.csv.gz).
"""
import argparse
import gzip
import io
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bi4  # noqa: E402
from check import TYPE_NAMES, position_hash  # noqa: E402


def _stdout_facts(out_text):
    """hswl, speed of system and speed of sound as GenCase printed them, coefh/hdp and
    the particle summary."""
    facts = {}
    for key, label in (("hswl", "Maximum depth"), ("speedsystem", "Speed of system"),
                       ("speedsound", "Speed of sound")):
        m = re.findall(rf"^{label}: ([-+0-9.eE]+) \((\w+)\)", out_text, re.M)
        if m:
            facts[key] = {"value": float(m[-1][0]), "how": m[-1][1]}
    m = re.search(r"Coefh:([-+0-9.eE]+) \(hdp:([-+0-9.eE]+)\)", out_text)
    if m:
        facts["coefh"], facts["hdp"] = float(m.group(1)), float(m.group(2))
    lines = out_text.splitlines()
    summary = []
    if "Particle summary:" in lines:
        i = lines.index("Particle summary:")
        for ln in lines[i:]:
            if ln.strip():
                summary.append(ln.rstrip())
            if ln.startswith("Total MK blocks"):
                break
    return facts, summary


def _constants(xml_path):
    el = bi4.xml_section(xml_path, "constants")
    out = {}
    for c in el:
        if c.tag == "gravity":
            out[c.tag] = [float(c.get(k)) for k in "xyz"]
        elif c.get("value") is not None:
            v = c.get("value")
            out[c.tag] = v == "true" if v in ("true", "false") else float(v)
    return out


def _floatings(xml_path):
    """Floating-body data GenCase computed, from its <particles><floating> blocks."""
    out = {}
    for f in bi4.xml_section(xml_path, "particles").findall("floating"):
        d = {"massbody": float(f.find("massbody").get("value")),
             "masspart": float(f.find("masspart").get("value")),
             "center": [float(f.find("center").get(k)) for k in "xyz"]}
        rows = f.find("inertia").findall("values")
        d["inertia"] = [[float(r.get(f"v{i}{j}")) for j in "123"] for i, r in zip("123", rows)]
        out[int(f.get("mkbound"))] = d
    return out


def _write_csv(path, header, rows):
    # mtime 0: the same data give the same file
    with io.TextIOWrapper(gzip.GzipFile(path, "wb", mtime=0)) as f:
        f.write(header + "\n")
        for r in rows:
            f.write(",".join(r) + "\n")


def _g(v):
    return f"{v:.9g}"


def build(out_dir, base, source_xml="case.xml", hash_mode=False, nsamples=300):
    d = bi4.read_case(base + ".bi4", base + ".xml")
    with open(base + ".out", encoding="latin-1") as f:
        out_text = f.read()
    facts, summary = _stdout_facts(out_text)
    h = d["header"]
    order = np.argsort(d["idp"], kind="stable")
    idp = d["idp"][order].astype(np.int64)
    pos, mk, tp = d["pos"][order], d["mk"][order].astype(np.int64), d["type"][order]
    rhop, vel = d["rhop"][order], d["vel"][order]
    floats = _floatings(base + ".xml")
    blocks = []
    for b in d["blocks"]:
        b = dict(b)
        if b["type"] == "floating" and b.get("mkbound") in floats:
            b["floating"] = floats[b["mkbound"]]
        blocks.append(b)
    stats = []
    for b in d["blocks"]:
        sel = (mk == b["mk"]) & (tp == TYPE_NAMES.index(b["type"]))
        p = pos[sel]
        stats.append({"type": b["type"], "mk": b["mk"], "count": int(sel.sum()),
                      "min": p.min(0).tolist(), "max": p.max(0).tolist(),
                      "centroid": p.mean(0).tolist()})
    counts = {t: int((tp == i).sum()) for i, t in enumerate(TYPE_NAMES)}
    info = d["particles_info"]
    exp = {"format": "gencase-expected/1", "gencase": h["AppName"], "source_xml": source_xml,
           "dp": h["Dp"], "data2d": bool(h["Data2d"]), "np": int(len(idp)), "counts": counts,
           "mkboundfirst": int(info.get("mkboundfirst", 0)),
           "mkfluidfirst": int(info.get("mkfluidfirst", 0)), "blocks": blocks,
           "limits": {"posmin": list(h["CasePosMin"]), "posmax": list(h["CasePosMax"])},
           "positions_stored_as": "double" if d["pos_double"] else "float",
           "constants": _constants(base + ".xml"), "gencase_stdout": facts,
           "gencase_summary": summary,
           "bi4_periodic": {k: (list(h[k]) if isinstance(h[k], tuple) else h[k])
                            for k in ("PeriMode", "PeriXinc", "PeriYinc", "PeriZinc")},
           "block_stats": stats,
           "rhop": {"uniform": bool(rhop.min() == rhop.max()), "min": float(rhop.min()),
                    "max": float(rhop.max())},
           "velocity": {"all_zero": bool(not np.any(vel)), "max_abs": float(np.abs(vel).max())
                        if len(vel) else 0.0}}
    os.makedirs(out_dir, exist_ok=True)
    rows = lambda sel: ([str(i), _g(p[0]), _g(p[1]), _g(p[2]), str(m), TYPE_NAMES[t]]  # noqa
                        for i, p, m, t in zip(idp[sel], pos[sel], mk[sel], tp[sel]))
    if hash_mode:
        quantum = float(h["Dp"]) / 1000.0
        # lattice nodes fall on whole quanta; the origin is moved by 1/pi of a quantum so
        # that neither they nor round-valued off-lattice positions (free-drawn rings) lie
        # on a rounding boundary, where a last-bit difference would change the hash
        origin = [float(v) - quantum / np.pi for v in h["CasePosMin"]]
        step = max(1, len(idp) // nsamples)
        sel = np.zeros(len(idp), dtype=bool)
        sel[::step] = True
        for b in d["blocks"]:           # the first and last particle of every block
            sel[np.searchsorted(idp, [b["begin"], b["begin"] + b["count"] - 1])] = True
        header = "idp,x,y,z,mk,type,rhop"
        out = [r + [_g(float(v))] for r, v in zip(rows(sel), rhop[sel])]
        if not exp["velocity"]["all_zero"]:
            header += ",vx,vy,vz"
            out = [r + [_g(float(c)) for c in v] for r, v in zip(out, vel[sel])]
        _write_csv(os.path.join(out_dir, "expected_samples.csv.gz"), header, out)
        exp["points"] = {"mode": "hash", "hash": position_hash(pos, mk, tp, origin, quantum),
                         "hash_origin": origin, "hash_quantum": quantum,
                         "samples_file": "expected_samples.csv.gz",
                         "samples": int(sel.sum())}
    else:
        every = np.ones(len(idp), dtype=bool)
        _write_csv(os.path.join(out_dir, "expected_points.csv.gz"), "idp,x,y,z,mk,type",
                   rows(every))
        if not exp["rhop"]["uniform"]:
            _write_csv(os.path.join(out_dir, "expected_rhop.csv.gz"), "idp,rhop",
                       ([str(i), _g(float(v))] for i, v in zip(idp, rhop)))
        if not exp["velocity"]["all_zero"]:
            _write_csv(os.path.join(out_dir, "expected_vel.csv.gz"), "idp,vx,vy,vz",
                       ([str(i)] + [_g(float(c)) for c in v] for i, v in zip(idp, vel)))
        exp["points"] = {"mode": "full", "file": "expected_points.csv.gz"}
    with open(os.path.join(out_dir, "expected.json"), "w") as f:
        json.dump(exp, f, indent=1)
        f.write("\n")
    return exp


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hash", action="store_true", help="hash + samples instead of all points")
    ap.add_argument("--samples", type=int, default=300)
    ap.add_argument("out_dir")
    ap.add_argument("gencase_base")
    ap.add_argument("source_xml", nargs="?", default="case.xml")
    a = ap.parse_args(argv)
    exp = build(a.out_dir, a.gencase_base, a.source_xml, a.hash, a.samples)
    print(f"{a.out_dir}: {exp['np']} particles, {len(exp['blocks'])} blocks, "
          f"points {exp['points']['mode']}")


if __name__ == "__main__":
    main()
