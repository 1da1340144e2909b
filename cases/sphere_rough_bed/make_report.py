#!/usr/bin/env python3
"""Report of a sphere_rough_bed run: OUT/report.md, OUT/report_values.csv and PNG plots.

Reads what run.sh left in OUT (gencase's SphereRoughBed.json, the solver's Run.json,
measure/profiles*.csv from measuretool, flow/flow_means.csv from flowtool,
forces/sphere_*.csv from computeforces, iso/ from isosurface, steps_wall.csv) and puts our
values beside the paper's (Bartzke et al. 2021: Table 1, Sect. 3.1 and 3.3):

- particle counts (gencase) against Table 1 at the same dp;
- discharge Q and mean velocity U0 at the inlet and outlet boxes (flowtool ``Flux`` and
  ``VelX``, time means over --tstart .. end) against Q = 0.0544 m^3/s, U0 = 0.7559 m/s;
- drag and lift of the large sphere (computeforces, pressure integral -∮ p n dA over the
  sphere of D = 0.055 m, as the paper did), with C = 2F/(rho0 U^2 A), U = 0.40 m/s,
  A = pi D^2/4 = 2.376e-3 m^2 (the paper's convention: 0.1393 N <-> Cd = 0.73), and
  DualSPHysics's particle force sum for comparison;
- solver wall time and device against the paper's 120.4 h (dp = 2 mm, Tesla K20c);
- velocity profiles P2-P11 (time mean and last part) and the convergence of P10 over the
  resolutions run so far (sibling run folders holding SphereRoughBed.json and
  measure/profiles.csv, e.g. runs/dp4mm, runs/dp3mm, runs/dp2mm).

Usage: python3 make_report.py OUT [--tstart T]
"""

from __future__ import annotations

import argparse
import csv
import glob
import json
import math
import os
import sys

NAME = "SphereRoughBed"
RHO0 = 1000.0
D_SPHERE = 0.055
U_REF = 0.40
A_REF = math.pi * D_SPHERE ** 2 / 4
TABLE1 = {0.004: (1079323, 288958), 0.003: (2564971, 605193), 0.002: (8643956, 1898632)}
PAPER = {"Q": 0.0544, "U0": 0.7559, "F_drag": 0.1393, "Cd": 0.73, "F_lift": -1.2495,
         "Cl": -6.5687, "wall_h_2mm": 120.4}
PROFILES = ["P2", "P3", "P4", "P5", "P6", "P7", "P8", "P9", "P10", "P11"]


class ReportError(Exception):
    pass


def need(path, what):
    if not os.path.isfile(path):
        raise ReportError(f"{path} is missing ({what}); run run.sh first")
    return path


def read_json(path, what):
    with open(need(path, what), encoding="utf-8") as f:
        return json.load(f)


def read_rows(path, what):
    with open(need(path, what), encoding="utf-8") as f:
        return list(csv.DictReader(f))


def fnum(v):
    try:
        x = float(v)
    except (TypeError, ValueError):
        return math.nan
    return x


def fmt(v, digits=4):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    if isinstance(v, int):
        return f"{v:,}"
    a = abs(v)
    if a != 0 and (a < 1e-3 or a >= 1e5):
        return f"{v:.{digits - 1}e}"
    return f"{v:.{digits}g}"


def pct(ours, ref):
    if ref in (None, 0) or not math.isfinite(ours):
        return "—"
    return f"{100 * (ours / ref - 1):+.1f} %"


def read_profiles(path):
    """{label: {'z': [...], 'mean': [...], 'last': [...]}} from measuretool's long CSV.

    Rows with time 'mean' give the time mean; the numeric time rows give the parts (the
    last one is kept)."""
    out = {}
    last_t = {}
    with open(path, encoding="utf-8") as f:
        for row in csv.DictReader(f):
            if row["variable"] != "vel.x":
                continue
            lab = row["label"]
            d = out.setdefault(lab, {"z": {}, "mean": {}, "last": {}})
            z = float(row["z"])
            d["z"][z] = z
            t = row["time"]
            v = fnum(row["value"])
            if t == "mean":
                d["mean"][z] = v
            elif t == "std":
                continue
            else:
                tt = float(t)
                if tt >= last_t.get((lab, z), -1.0):
                    last_t[(lab, z)] = tt
                    d["last"][z] = v
    res = {}
    for lab, d in out.items():
        zs = sorted(d["z"])
        res[lab] = {"z": zs,
                    "mean": [d["mean"].get(z, math.nan) for z in zs],
                    "last": [d["last"].get(z, math.nan) for z in zs]}
    return res


def flow_means(path):
    rows = {r["zone"]: r for r in read_rows(path, "flowtool")}
    out = {}
    for zone in ("inlet", "outlet"):
        if zone not in rows:
            raise ReportError(f"{path}: no zone '{zone}'")
        r = rows[zone]
        out[zone] = {"Q": fnum(r["Flux"]), "Qcross": fnum(r["FluxCross"]),
                     "U0": fnum(r["VelX"]), "InVel": fnum(r["InVel"]),
                     "tstart": fnum(r["tstart"]), "tend": fnum(r["tend"]),
                     "parts": int(fnum(r["parts"]))}
    return out


def force_means(prefix):
    rows = read_rows(prefix + "_means.csv", "computeforces")
    r = rows[0]
    return {k: fnum(r[k]) for k in ("fx", "fy", "fz", "cd", "cl", "tstart", "tend", "parts")}


def force_series(prefix):
    return read_rows(prefix + ".csv", "computeforces")


def sibling_runs(out):
    """(dp, profiles) of every run folder beside OUT (and OUT itself) with a mean profile."""
    runs = []
    parent = os.path.dirname(os.path.abspath(out))
    for d in sorted(set(glob.glob(os.path.join(parent, "*"))) | {os.path.abspath(out)}):
        js = os.path.join(d, NAME + ".json")
        pr = os.path.join(d, "measure", "profiles.csv")
        if os.path.isfile(js) and os.path.isfile(pr):
            try:
                dp = float(read_json(js, "gencase")["dp"])
                runs.append((dp, d, read_profiles(pr)))
            except (ReportError, KeyError, ValueError, OSError):
                continue
    return sorted(runs, key=lambda r: -r[0])


def plots(out, prof_mean, runs, forces_p):
    """The PNGs of the report; returns {name: file} of those made (matplotlib optional)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return {}
    made = {}
    fig, axes = plt.subplots(2, 5, figsize=(15, 7), sharey=True)
    for ax, lab in zip(axes.ravel(), PROFILES):
        p = prof_mean.get(lab)
        if p:
            ax.plot(p["last"], p["z"], color="0.6", lw=1, label="last part")
            ax.plot(p["mean"], p["z"], color="k", lw=1.6, label="time mean")
        ax.set_title(lab)
        ax.set_xlabel("u (m/s)")
        ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("z (m)")
    axes[1, 0].set_ylabel("z (m)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("Streamwise velocity profiles P2-P11 (y = 0.15 m)")
    fig.tight_layout()
    f = os.path.join(out, "report_profiles.png")
    fig.savefig(f, dpi=110)
    plt.close(fig)
    made["profiles"] = os.path.basename(f)

    fig, ax = plt.subplots(figsize=(5, 5))
    for dp, d, prof in runs:
        p = prof.get("P10")
        if p:
            ax.plot(p["mean"], p["z"], lw=1.5, label=f"dp = {dp * 1000:g} mm (dp/D = {dp / D_SPHERE:.3f})")
    ax.set_xlabel("time-mean u (m/s)")
    ax.set_ylabel("z (m)")
    ax.set_title("P10 over the resolutions run")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    f = os.path.join(out, "report_convergence_P10.png")
    fig.savefig(f, dpi=110)
    plt.close(fig)
    made["convergence"] = os.path.basename(f)

    t = [fnum(r["time"]) for r in forces_p]
    fig, ax = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    ax[0].plot(t, [fnum(r["fx"]) for r in forces_p], "k-")
    ax[0].axhline(PAPER["F_drag"], color="r", ls="--", lw=1, label="paper mean")
    ax[0].set_ylabel("F_drag (N)")
    ax[0].legend(fontsize=8)
    ax[1].plot(t, [fnum(r["fz"]) for r in forces_p], "k-")
    ax[1].axhline(PAPER["F_lift"], color="r", ls="--", lw=1)
    ax[1].set_ylabel("F_lift (N)")
    ax[1].set_xlabel("t (s)")
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("Pressure force on the large sphere")
    fig.tight_layout()
    f = os.path.join(out, "report_forces.png")
    fig.savefig(f, dpi=110)
    plt.close(fig)
    made["forces"] = os.path.basename(f)
    return made


def build(out, tstart=None):
    r = read_results(out)
    made = plots(out, r["prof"], r["runs"], r["fser"])
    # a run continued with --resume has one sphsolver row per segment; Run.json holds the last
    solver_rows = [fnum(row["wall_s"]) for row in r["steps"] if row["step"] == "sphsolver"]
    wall_s = sum(solver_rows) if solver_rows else fnum(r["run"].get("wall_time_s"))
    device = r["run"].get("device_name") or r["run"].get("device") or "?"
    values = report_values(r, wall_s / 3600, device)
    with open(os.path.join(out, "report_values.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "ours", "paper", "unit", "note"])
        for q, o, p, u, n in values:
            w.writerow([q, o, "" if p is None else p, u, n])
    L = (summary_lines(out, r, wall_s, device) + values_lines(values)
         + profile_lines(r["prof"], made) + closing_lines(r, made))
    with open(os.path.join(out, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(L) + "\n")
    return values


def read_results(out) -> dict:
    """What the pipeline's steps wrote in ``out``: gencase's and sphsolver's JSON, flowtool's
    and computeforces's means, the force series, measuretool's profiles (with the last
    part's), the isosurface files, the step wall times and the sibling runs."""
    r = {"gc": read_json(os.path.join(out, NAME + ".json"), "gencase"),
         "run": read_json(os.path.join(out, "Run.json"), "sphsolver")}
    r["dp"] = float(r["gc"]["dp"])
    r["flow"] = flow_means(os.path.join(out, "flow", "flow_means.csv"))
    r["fp"] = force_means(os.path.join(out, "forces", "sphere_pressure"))
    r["fs"] = force_means(os.path.join(out, "forces", "sphere_sph"))
    r["fser"] = force_series(os.path.join(out, "forces", "sphere_pressure"))
    prof = read_profiles(need(os.path.join(out, "measure", "profiles.csv"), "measuretool"))
    last = read_profiles(need(os.path.join(out, "measure", "profiles_last.csv"), "measuretool"))
    for lab, p in last.items():
        if lab in prof:
            prof[lab]["last"] = p["last"]
    r["prof"] = prof
    r["iso"] = sorted(glob.glob(os.path.join(out, "iso", "Surface_*.vtp")))
    r["steps"] = []
    sw = os.path.join(out, "steps_wall.csv")
    if os.path.isfile(sw):
        r["steps"] = read_rows(sw, "run.sh")
    r["runs"] = sibling_runs(out)
    return r


def report_values(r, wall_h, device) -> list:
    """(quantity, ours, paper or None, unit, how) rows of report_values.csv."""
    dp, counts, flow, fp, fs = r["dp"], r["gc"]["counts"], r["flow"], r["fp"], r["fs"]
    t1 = TABLE1.get(round(dp, 6))
    return [
        ("nfluid", counts["fluid"], t1[0] if t1 else None, "-", "gencase, Table 1 at this dp"),
        ("nfixed", counts["fixed"], t1[1] if t1 else None, "-", "gencase, Table 1 at this dp"),
        ("ntotal", counts["fluid"] + counts["fixed"], sum(t1) if t1 else None, "-", "gencase"),
        ("Q_inlet", flow["inlet"]["Q"], PAPER["Q"], "m3/s", "flowtool Flux, inlet box"),
        ("Q_outlet", flow["outlet"]["Q"], PAPER["Q"], "m3/s", "flowtool Flux, outlet box"),
        ("U0_inlet", flow["inlet"]["U0"], PAPER["U0"], "m/s", "flowtool mean VelX, inlet box"),
        ("U0_outlet", flow["outlet"]["U0"], PAPER["U0"], "m/s", "flowtool mean VelX, outlet box"),
        ("F_drag", fp["fx"], PAPER["F_drag"], "N", "pressure integral over the sphere"),
        ("Cd", fp["cd"], PAPER["Cd"], "-", "U = 0.40 m/s, A = pi D^2/4"),
        ("F_lift", fp["fz"], PAPER["F_lift"], "N", "pressure integral over the sphere"),
        ("Cl", fp["cl"], PAPER["Cl"], "-", "U = 0.40 m/s, A = pi D^2/4"),
        ("F_drag_sph", fs["fx"], None, "N", "DualSPHysics particle force sum (mk 13)"),
        ("Cd_sph", fs["cd"], None, "-", "U = 0.40 m/s, A = pi D^2/4"),
        ("F_lift_sph", fs["fz"], None, "N", "DualSPHysics particle force sum (mk 13)"),
        ("Cl_sph", fs["cl"], None, "-", "U = 0.40 m/s, A = pi D^2/4"),
        ("solver_wall_h", wall_h, PAPER["wall_h_2mm"] if round(dp, 6) == 0.002 else None, "h",
         f"sphsolver on {device}; paper: dp 2 mm on a Tesla K20c"),
    ]


def summary_lines(out, r, wall_s, device) -> list:
    """The report's title and the run in a few lines."""
    gc, run, flow, dp = r["gc"], r["run"], r["flow"], r["dp"]
    ta = flow["inlet"]["tstart"]
    tb = flow["inlet"]["tend"]
    L = []
    L.append("# Flow past a sphere on a rough bed — FlumeSPH run report\n")
    L.append(f"Case `cases/sphere_rough_bed` (Bartzke et al. 2021, Comput. Part. Mech., "
             f"DOI 10.1007/s40571-021-00417-x). Run folder `{out}`.\n")
    L.append(f"- dp = {dp * 1000:g} mm (dp/D_s = {dp / D_SPHERE:.3f}), h = "
             f"{fnum(gc['constants'].get('h')):.5g} m, cs0 = {fnum(gc['constants'].get('cs0')):.4g} m/s")
    L.append(f"- simulated {fnum(run.get('time_simulated')):.4g} s in {run.get('total_steps', run.get('steps'))} steps, "
             f"{run.get('parts')} parts; solver wall time {wall_s:.1f} s "
             f"({fnum(run.get('ns_per_particle_step')):.4g} ns per particle-step) on **{device}**")
    L.append(f"- time means over t = {fmt(ta)} … {fmt(tb)} s ({flow['inlet']['parts']} parts)")
    exc = run.get("excluded", {})
    if exc:
        L.append("- particles excluded: " + ", ".join(f"{k} {v}" for k, v in exc.items()))
    if dp > 0.004:
        L.append(f"- **coarse check run** (dp = {dp * 1000:g} mm > 4 mm, {fnum(run.get('time_simulated')):.3g} s "
                 "simulated): the numbers below test the pipeline, they are not a validation")
    L.append("")
    return L


def values_lines(values) -> list:
    """Our values beside the paper's, as a table, and where the paper's come from."""
    L = []
    L.append("## Our values beside the paper's\n")
    L.append("| quantity | FlumeSPH | paper | difference | unit | how |")
    L.append("|---|---|---|---|---|---|")
    for q, o, p, u, n in values:
        ofmt = fmt(o) if not isinstance(o, int) else f"{o:,}"
        pfmt = "—" if p is None else (f"{p:,}" if isinstance(p, int) else fmt(p))
        L.append(f"| {q} | {ofmt} | {pfmt} | {pct(float(o), p) if p is not None else '—'} | {u} | {n} |")
    L.append("")
    L.append("Paper's values: counts from Table 1 (GenCase 4.0); Q, U0 (Sect. 3.1, FlowTool, "
             "means over 2.5–5 s) and the forces (Sect. 3.3, dp/D = 0.055, means over 2.5–5 s) "
             "are for dp = 3 mm; its wall time is 120.4 h for dp = 2 mm on an NVIDIA Tesla K20c. "
             f"Drag and lift coefficients: C = 2F/(ρ0 U² A) with ρ0 = {RHO0:g} kg/m³, "
             f"U = {U_REF} m/s (the characteristic velocity of Papanicolaou et al.) and "
             f"A = πD²/4 = {A_REF:.4e} m² (D = {D_SPHERE} m); the paper integrated the pressure "
             "over the sphere (x: drag, z: lift).\n")
    return L


def profile_lines(prof, made) -> list:
    """The velocity profiles P2-P11: the plot and a table of the time means."""
    L = []
    L.append("## Velocity profiles P2–P11\n")
    L.append("Streamwise velocity u (vel.x) on the centre line y = 0.15 m, x = 0.35 m + x_rel "
             "(Table 2; P6 over the sphere), z = 0 … 0.2 m every 1 mm (measuretool, Wendland "
             "interpolation of the fluid). Black: time mean; grey: last part.\n")
    if "profiles" in made:
        L.append(f"![profiles]({made['profiles']})\n")
    L.append("| profile | x (m) | mean u at z = 0.05 m | mean u at z = 0.10 m | mean u at z = 0.15 m | max mean u |")
    L.append("|---|---|---|---|---|---|")
    xs = {lab: 0.35 + xr for lab, xr in zip(PROFILES, [0.0, 0.06, 0.11, 0.17, 0.22, 0.28, 0.33, 0.39, 0.44, 0.50])}
    for lab in PROFILES:
        p = prof.get(lab)
        if not p:
            continue

        def at(zq):
            best = min(range(len(p["z"])), key=lambda i: abs(p["z"][i] - zq))
            return p["mean"][best]
        finite = [v for v in p["mean"] if math.isfinite(v)]
        L.append(f"| {lab} | {xs[lab]:.2f} | {fmt(at(0.05))} | {fmt(at(0.10))} | {fmt(at(0.15))} | "
                 f"{fmt(max(finite)) if finite else '—'} |")
    L.append("")
    return L


def closing_lines(r, made) -> list:
    """Convergence, forces, free surface and the pipeline's step times."""
    runs, iso, steps = r["runs"], r["iso"], r["steps"]
    L = []
    L.append("## Convergence (P10)\n")
    L.append("Time-mean profile P10 of every run folder beside this one (the paper's Fig. 4): "
             + ", ".join(f"dp = {dp_ * 1000:g} mm (`{os.path.basename(d_)}`)" for dp_, d_, _ in runs) + ".\n")
    if "convergence" in made:
        L.append(f"![convergence]({made['convergence']})\n")
    L.append("## Forces on the large sphere\n")
    if "forces" in made:
        L.append(f"![forces]({made['forces']})\n")
    L.append(f"Free surface of the last part: {len(iso)} file(s) `iso/{os.path.basename(iso[-1]) if iso else '—'}` "
             "(isosurface, kernel sum 0.5).\n")
    if steps:
        L.append("## Pipeline steps\n")
        L.append("| step | wall time (s) |")
        L.append("|---|---|")
        tot = 0.0
        for row in steps:
            L.append(f"| {row['step']} | {fnum(row['wall_s']):.1f} |")
            tot += fnum(row["wall_s"])
        L.append(f"| total (before this report) | {tot:.1f} |")
        L.append("")
    return L


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out", help="the run folder of run.sh")
    ap.add_argument("--tstart", type=float, default=None,
                    help="start of the time means (informative; the tools applied it)")
    a = ap.parse_args(argv)
    try:
        build(a.out, a.tstart)
    except ReportError as e:
        print(f"make_report.py: {e}", file=sys.stderr)
        return 1
    print(f"make_report.py: wrote {os.path.join(a.out, 'report.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
