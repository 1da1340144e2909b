"""The ``computeforces`` command line: the force of the fluid on a body, its moments, Cd, Cl.

Per part: the force F (N), the moment M = Σ (x - c) × f about the body's centre c (the
centroid of its particles, or ``--centre``), and with a reference speed and area
Cd = 2 F_x / (ρ U² A), Cl = 2 F_z / (ρ U² A).  ``--method sph`` sums the SPH interaction of
the body's boundary particles with the fluid as DualSPHysics's ComputeForces does;
``--method pressure`` integrates the interpolated fluid pressure over the sphere of
``--sphere-diameter`` (see :mod:`computeforces.forces`).  Outputs with ``--savecsv PREFIX``:
``PREFIX.csv`` (one row per part) and ``PREFIX_means.csv`` (time means over
--tstart..--tend); ``--plot`` adds ``PREFIX.png``.
"""

from __future__ import annotations

import math
import os
import sys

import numpy as np

from sphsolver.cli import pick_device
from sphsolver.command_line import (DEVICE_ALIASES, Progress, add_device_argument, csv_number, emit,
                                    make_parser, run_program)
from sphsolver.errors import InputError, RunFailure
from sphsolver.io import find_case, list_parts, part_index, read_case, read_part
from sphsolver.selection import add_part_range_arguments, mk_mask, parse_mk_ranges

EXAMPLES = """  computeforces out/ --mk 11 --savecsv out/forces/sphere       DualSPHysics's force sum
  computeforces out/ --mk 11 --method pressure --sphere-diameter 0.055 --u-ref 0.40 \\
      --tstart 2.5 --savecsv out/forces/drag --plot                the paper's Cd, Cl
  computeforces out/ --mk 11 --u-ref 0.4 --area 0.002376 --json
  computeforces -dirdata out/data -onlymk:11 -viscoart:0.01:1 -savecsv out/forces"""

ALIASES = {**DEVICE_ALIASES, "-dirdata": ["--dirdata"], "-onlymk": ["--mk", "{}"],
           "-savecsv": ["--savecsv"], "-viscoart": ["--viscoart", "{}"],
           "-viscolam": ["--viscolam", "{}"], "-viscoauto": []}

COLUMNS = ("fx", "fy", "fz", "mx", "my", "mz", "cx", "cy", "cz", "cd", "cl")


def build_parser():
    parser = make_parser("computeforces", "Forces of the fluid on a body: components, "
                         "moments, drag and lift coefficients.", EXAMPLES)
    parser.add_argument("outdir", nargs="?", help="run folder (OUTDIR or OUTDIR/data)")
    parser.add_argument("--dirdata", help="folder of the parts (same as OUTDIR)")
    parser.add_argument("--mk", metavar="LIST",
                        help="mk of the body's boundary particles: 11 or 11,12 or 11-13")
    parser.add_argument("--method", choices=("sph", "pressure"), default="sph",
                        help="sph: DualSPHysics's sum over the body particles (default); "
                             "pressure: -∮ p n dA over the sphere of --sphere-diameter")
    parser.add_argument("--sphere-diameter", type=float, metavar="D",
                        help="sphere diameter [m]: the surface of --method pressure and "
                             "A = π D²/4 for Cd/Cl")
    parser.add_argument("--u-ref", type=float, metavar="U", help="reference speed [m/s]")
    parser.add_argument("--area", type=float, metavar="A", help="reference area [m²]")
    parser.add_argument("--rho-ref", type=float, metavar="R",
                        help="reference density [kg/m³] (default the case's rho0)")
    parser.add_argument("--centre", metavar="X,Y,Z",
                        help="centre of moments and of the sphere (default the centroid of "
                             "the body's particles in each part)")
    parser.add_argument("--surface-points", type=int, default=48, metavar="N",
                        help="pressure method: N polar x 2N azimuthal points (default 48)")
    parser.add_argument("--viscoart", metavar="V[:VBF]",
                        help="artificial viscosity alpha and ViscoBoundFactor (default: the case's)")
    parser.add_argument("--viscolam", metavar="NU[:VBF]",
                        help="laminar viscosity nu [m²/s] and ViscoBoundFactor")
    parser.add_argument("--kernel", type=int, choices=(1, 2),
                        help="1 cubic, 2 Wendland (default: the case's Kernel)")
    parser.add_argument("--savecsv", metavar="PREFIX",
                        help="write PREFIX.csv and PREFIX_means.csv")
    parser.add_argument("--tstart", type=float, help="time means from this time [s]")
    parser.add_argument("--tend", type=float, help="time means up to this time [s]")
    parser.add_argument("--plot", action="store_true",
                        help="PREFIX.png of forces (and Cd, Cl) against time (needs matplotlib)")
    add_device_argument(parser)
    return add_part_range_arguments(parser)


def parse_mk(text):
    if not text:
        raise InputError("no body given", valid="--mk N (the mk of the body's boundary "
                                                "particles; partvtk --vars mk shows them)")
    return parse_mk_ranges(text, "--mk")


def parse_vec(text, option):
    try:
        v = np.array([float(x) for x in text.replace(":", ",").split(",") if x.strip()])
    except ValueError:
        v = np.zeros(0)
    if v.shape != (3,):
        raise InputError(f"{option} '{text}' is not x,y,z", valid="three numbers")
    return v


def parse_visco(text, option):
    parts = str(text).split(":")
    try:
        v = float(parts[0])
        vbf = float(parts[1]) if len(parts) > 1 and parts[1] else None
    except ValueError:
        raise InputError(f"{option} '{text}' is not V or V:VBF", valid="e.g. 0.01:1") from None
    return v, vbf


def case_parameters(outdir):
    """(parameters dict, case path) of the case in OUTDIR or its parent; ({}, None) if none."""
    for folder in (outdir, os.path.dirname(os.path.abspath(outdir))):
        try:
            path = find_case(folder)
        except (InputError, OSError):
            continue
        return read_case(path).parameters, path
    return {}, None


def plot(path, times, rows, has_coef):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise RunFailure("--plot needs matplotlib, which is not installed; "
                         "pip install 'flumesph[plot]' (or matplotlib)") from None
    t = np.asarray(times)
    fig, axes = plt.subplots(2 if has_coef else 1, 1, figsize=(7, 6 if has_coef else 3.5),
                             sharex=True, squeeze=False)
    ax = axes[0, 0]
    for key in ("fx", "fy", "fz"):
        ax.plot(t, [r[key] for r in rows], label=key.upper())
    ax.set_ylabel("force [N]")
    ax.legend()
    ax.grid(alpha=0.3)
    if has_coef:
        ax = axes[1, 0]
        ax.plot(t, [r["cd"] for r in rows], label="Cd")
        ax.plot(t, [r["cl"] for r in rows], label="Cl")
        ax.set_ylabel("coefficient")
        ax.legend()
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main_args(args):
    outdir = args.dirdata or args.outdir
    if outdir is None:
        raise InputError("no run folder given", valid="computeforces OUTDIR --mk N")
    mk_ranges = parse_mk(args.mk)
    centre_fixed = parse_vec(args.centre, "--centre") if args.centre else None
    area = reference_area(args)
    visco = viscosity(args, outdir)
    kernel = args.kernel or int(visco["params"].get("Kernel", 2))
    parts = list_parts(outdir, args.first, args.last, args.every)
    device = pick_device(args.device)

    progress = Progress(len(parts), "computeforces", quiet=args.quiet or args.json,
                        unit=" parts")
    rows, times, idxs = [], [], []
    rho_ref = None
    for i, path in enumerate(parts):
        row, t_part, rho_ref = part_forces(args, path, mk_ranges, centre_fixed, area, visco,
                                          kernel, device)
        rows.append(row)
        times.append(t_part)
        idxs.append(part_index(path))
        progress.update(i + 1)
    progress.close()

    t, sel = means_window(args, times)
    means = {k: float(np.mean([rows[i][k] for i in np.flatnonzero(sel)])) for k in COLUMNS}
    files = write_outputs(args, outdir, idxs, times, rows, t, sel, means)
    summary = {"program": "computeforces", "method": args.method, "mk": args.mk,
               "device": str(device), "kernel": kernel,
               "viscosity": {"treatment": visco["treatment"], "visco": visco["visco"],
                             "visco_bound_factor": visco["vbf"], "source": visco["source"],
                             "case": visco["case"]},
               "reference": {"u": args.u_ref, "area": area, "rho": rho_ref,
                             "sphere_diameter": args.sphere_diameter},
               "parts_in_means": int(sel.sum()), "means": means,
               "parts": [dict(r, part=k, time=tt) for k, tt, r in zip(idxs, times, rows)],
               "files": files}
    emit(args, summary, summary_text(args, len(parts), sel, means, rows, files))
    return 0


def reference_area(args):
    """The reference area [m²] for Cd/Cl (--area, else π D²/4 of --sphere-diameter, else
    None), with the checks of the options that go with it and with --method pressure."""
    if args.method == "pressure" and not args.sphere_diameter:
        raise InputError("--method pressure needs the body's surface",
                         valid="--sphere-diameter D (the sphere centred at the body's centroid "
                               "or --centre)")
    if args.sphere_diameter is not None and not args.sphere_diameter > 0:
        raise InputError("--sphere-diameter must be > 0", valid="a diameter in metres")
    if args.surface_points < 4:
        raise InputError("--surface-points must be at least 4", valid="e.g. 48")
    area = args.area if args.area is not None else (
        math.pi * args.sphere_diameter ** 2 / 4 if args.sphere_diameter else None)
    if args.u_ref is not None and area is None:
        raise InputError("--u-ref needs a reference area", valid="--area A or --sphere-diameter D")
    if area is not None and not area > 0:
        raise InputError("--area must be > 0", valid="an area in m²")
    return area


def viscosity(args, outdir) -> dict:
    """The viscosity of the force sum: the case's (treatment, visco, vbf = ViscoBoundFactor)
    unless --viscoart/--viscolam; with its source, the case path and the case's parameters."""
    params, case_path = case_parameters(os.fspath(outdir))
    treatment = int(params.get("ViscoTreatment", 1))
    visco = float(params.get("Visco", 0.01))
    vbf = float(params.get("ViscoBoundFactor", 1.0))
    visco_source = "case" if case_path else "defaults (no case file found)"
    for opt, tr in ((args.viscoart, 1), (args.viscolam, 3)):
        if opt:
            v, f = parse_visco(opt, "--viscoart" if tr == 1 else "--viscolam")
            treatment, visco = tr, v
            vbf = f if f is not None else vbf
            visco_source = "command line"
    return {"treatment": treatment, "visco": visco, "vbf": vbf, "source": visco_source,
            "case": case_path, "params": params}


def part_forces(args, path, mk_ranges, centre_fixed, area, visco, kernel, device):
    """(row of COLUMNS and counters, time [s], reference density [kg/m³]) of one part."""
    from .forces import FluidNeighbours, sphere_quadrature
    arrays, attrs = read_part(path)
    ptype, mk = arrays["type"], arrays["mk"]
    in_mk = mk_mask(mk_ranges, mk)
    body = in_mk & (ptype <= 2)
    if not body.any():
        present = sorted(set(mk[ptype <= 2].tolist()))
        raise InputError(f"no boundary particle with mk {args.mk}", file=path,
                         valid="boundary mk present: " + (", ".join(map(str, present))
                                                          or "none"))
    fluid = (ptype >= 3) | ((ptype == 2) & ~in_mk)
    rho = arrays["rho"].astype(np.float64)
    rho0, B, gamma = float(attrs["rho0"]), float(attrs["B"]), float(attrs["gamma"])
    press = arrays["press"].astype(np.float64) if "press" in arrays else \
        B * ((rho / rho0) ** gamma - 1.0)
    h, dim = float(attrs["h"]), int(attrs.get("dim", 3))
    if args.method == "pressure" and dim != 3:
        raise InputError("--method pressure integrates over a sphere: 3-D parts only",
                         file=path, valid="--method sph for 2-D cases")
    cs0 = math.sqrt(gamma * B / rho0)
    rho_ref = args.rho_ref or rho0
    mass = np.where(ptype[fluid] >= 3, float(attrs["mass_fluid"]), float(attrs["mass_bound"]))
    nb = FluidNeighbours(arrays["pos"][fluid], arrays["vel"][fluid], rho[fluid],
                         press[fluid], mass, h, kernel, dim, device)
    bpos = arrays["pos"][body]
    centre = centre_fixed if centre_fixed is not None else bpos.mean(axis=0)
    extra = {}
    if args.method == "sph":
        f, cnt = nb.body_forces(bpos, arrays["vel"][body], rho[body], press[body],
                                float(attrs["mass_bound"]), cs0, visco["visco"] * visco["vbf"],
                                visco["treatment"])
        force = f.sum(axis=0)
        moment = np.cross(bpos - centre, f).sum(axis=0)
        extra["interacting_particles"] = int((cnt > 0).sum())
    else:
        pts, normals, da = sphere_quadrature(centre, args.sphere_diameter,
                                             args.surface_points)
        p, mode = nb.pressure_at(pts)
        df = -(p * da)[:, None] * normals
        force = df.sum(axis=0)
        moment = np.cross(pts - centre, df).sum(axis=0)
        extra["surface_points"] = int(pts.shape[0])
        extra["points_shepard"] = int((mode == 1).sum())
        extra["points_without_fluid"] = int((mode == 0).sum())
    row = dict(zip(("fx", "fy", "fz"), force.tolist()))
    row.update(zip(("mx", "my", "mz"), moment.tolist()))
    row.update(zip(("cx", "cy", "cz"), np.asarray(centre, float).tolist()))
    if args.u_ref:
        q = 0.5 * rho_ref * args.u_ref ** 2 * area
        row["cd"], row["cl"] = force[0] / q, force[2] / q
    else:
        row["cd"] = row["cl"] = float("nan")
    row["body_particles"] = int(body.sum())
    row.update(extra)
    return row, float(attrs.get("time", 0.0)), rho_ref


def means_window(args, times):
    """(times as an array, mask of the parts within --tstart..--tend)."""
    t = np.asarray(times)
    sel = np.ones(t.size, dtype=bool)
    if args.tstart is not None:
        sel &= t >= args.tstart - 1e-12
    if args.tend is not None:
        sel &= t <= args.tend + 1e-12
    if not sel.any():
        raise InputError("no part within --tstart/--tend",
                         valid=f"times of the parts run from {t[0]:g} to {t[-1]:g} s")
    return t, sel


def write_outputs(args, outdir, idxs, times, rows, t, sel, means) -> list:
    """PREFIX.csv, PREFIX_means.csv (--savecsv) and PREFIX.png (--plot); the paths written."""
    files = []
    prefix = None
    if args.savecsv:
        prefix = args.savecsv[:-4] if args.savecsv.lower().endswith(".csv") else args.savecsv
    elif args.plot:
        prefix = os.path.join(os.fspath(outdir), "forces")
    if prefix:
        os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    if args.savecsv:
        with open(prefix + ".csv", "w") as fh:
            fh.write("part,time," + ",".join(COLUMNS) + ",body_particles\n")
            for k, tt, r in zip(idxs, times, rows):
                fh.write(f"{k},{tt:.9g}," + ",".join(csv_number(r[c]) for c in COLUMNS) +
                         f",{r['body_particles']}\n")
        with open(prefix + "_means.csv", "w") as fh:
            fh.write("method,mk,parts,tstart,tend," + ",".join(COLUMNS) + "\n")
            fh.write(f"{args.method},{args.mk},{int(sel.sum())},{t[sel][0]:.9g},"
                     f"{t[sel][-1]:.9g}," + ",".join(csv_number(means[c]) for c in COLUMNS) + "\n")
        files += [prefix + ".csv", prefix + "_means.csv"]
    if args.plot:
        plot(prefix + ".png", times, rows, bool(args.u_ref))
        files.append(prefix + ".png")
    return files


def summary_text(args, nparts, sel, means, rows, files) -> str:
    txt = (f"computeforces ({args.method}, mk {args.mk}): {nparts} parts, mean over "
           f"{int(sel.sum())}: F = ({means['fx']:.6g}, {means['fy']:.6g}, {means['fz']:.6g}) N, "
           f"M = ({means['mx']:.4g}, {means['my']:.4g}, {means['mz']:.4g}) N m")
    if args.u_ref:
        txt += f", Cd = {means['cd']:.4g}, Cl = {means['cl']:.4g}"
    if args.method == "pressure":
        empty = max(r["points_without_fluid"] for r in rows)
        shep = max(r["points_shepard"] for r in rows)
        if empty or shep:
            txt += (f"\n  note: up to {empty} of {rows[0]['surface_points']} surface points had "
                    f"no fluid within 2h (p = 0 taken there) and {shep} used Shepard's average "
                    "(singular linear fit)")
    txt += "".join(f"\n  wrote {f}" for f in files)
    return txt


def main(argv=None) -> int:
    return run_program(main_args, build_parser(), argv, aliases=ALIASES)


if __name__ == "__main__":
    sys.exit(main())
