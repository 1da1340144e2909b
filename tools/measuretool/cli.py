"""The ``measuretool`` command line: SPH values interpolated on points and profiles.

See ``measuretool --help``; the method is in :mod:`measuretool.measure` (with
:mod:`sphsolver.interpolate`), the files in
:mod:`measuretool.results`, the comparison with measurements in :mod:`measuretool.compare`.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
import time

from sphsolver.command_line import (DEVICE_ALIASES, Progress, add_device_argument, emit,
                                    make_parser, run_program)
from sphsolver.errors import InputError
from sphsolver.io import list_parts
from sphsolver.selection import (SELECTION_ALIASES, add_part_range_arguments,
                                 add_selection_arguments, parse_box)

EXAMPLES = """  measuretool out/ --points profiles.csv --savecsv out/profiles
      velocity, density and pressure on the points of profiles.csv (x,y,z,label), every part:
      out/profiles.csv (long: time,point,label,x,y,z,variable,value) and
      out/profiles_Vel.csv, _Rho.csv, _Press.csv (MeasureTool's layout)
  measuretool out/ --points profiles.csv --vars vel --tstart 2.5 --tend 5 --average \\
      --compare measured.csv --plot --savecsv out/prof --json
      time mean and std over 2.5-5 s, R² per profile (the paper's definition) in
      out/prof_compare.csv and the JSON summary, one PNG per profile (out/prof_<label>.png)
  measuretool out/ --points gauges.csv --vars press --height --savecsv out/gauges
      pressure and free-surface elevation above each gauge
  measuretool -dirin out -points fpoints.txt -onlytype:-all,+fluid -vars:-all,+vel -savecsv dataf
      MeasureTool's own options and points file (POINTS / POINTSLIST / POINTSENDLIST)

No value (NaN in every file) where no selected particle lies within the kernel support 2h
or the kernel sum is below --kclimit; MeasureTool wrote 0 there (--missing 0 does that).
Wide files (PREFIX_<Var>.csv) use MeasureTool's ';' separator (--csvsep comma to change);
every other file is comma separated."""

ALIASES = {
    **DEVICE_ALIASES,
    **SELECTION_ALIASES,
    "-dirdata": ["--dirin"],
    "-vars": ["--vars={}"],
    "-pointsdef": ["--points-def={}"],
    "-csvsep": ["--csvsep={}"],
    "-kcdummy": ["--missing={}"],
    "-kclimit": ["--kclimit={}"],
    "-threads": ["--threads={}"],
    "-createdirs": ["--createdirs={}"],
}


def build_parser():
    p = make_parser("measuretool", "SPH values (velocity, pressure, density, ...) "
                    "interpolated with the case's kernel on points and profiles, averaged in "
                    "time and compared with measurements.", EXAMPLES)
    p.add_argument("outdir", nargs="?", metavar="OUTDIR",
                   help="the run's folder (OUTDIR or OUTDIR/data with Part_NNNN.h5)")
    p.add_argument("--dirin", help="same as OUTDIR (MeasureTool's -dirin/-dirdata)")
    g = p.add_argument_group("points")
    g.add_argument("--points", metavar="POINTS",
                   help="CSV with header x,y,z[,label] (same label = one profile), or a "
                        "DualSPHysics points file (POINTS, POINTSLIST, POINTSENDLIST)")
    g.add_argument("--points-def", metavar="DEF",
                   help="points on the command line as MeasureTool's -pointsdef: "
                        "pt=x:y:z,ptls[x=x0:dx:nx,y=..,z=..],ptels[x=x0:dx:xend,...]")
    g = p.add_argument_group("what is measured")
    g.add_argument("--vars", metavar="LIST",
                   help="vel, press, rho, mass, vol, idp, type, mk, kcorr, all (default "
                        "vel,rho,press; DualSPHysics's +name/-name work, use --vars=-all,+vel)")
    add_selection_arguments(g, default="fluid", what="particles interpolated", box=True)
    g.add_argument("--height", action="store_true",
                   help="also the free-surface elevation above each point (kernel sum threshold, "
                        "MeasureTool's -height/-elevation)")
    g.add_argument("--height-limit", type=float, metavar="K",
                   help="kernel sum at the surface for --height (default 0.5 in 3D, 0.4 in 2D)")
    g.add_argument("--height-dz", type=float, metavar="DZ",
                   help="vertical sampling of --height in m (default dp/4)")
    g.add_argument("--kclimit", type=float, default=0.5, metavar="K",
                   help="minimum kernel sum sum(W m/rho) for a value (default 0.5, as MeasureTool)")
    g.add_argument("--missing", default="nan", metavar="V",
                   help="value written where there is none (default nan; 0 is MeasureTool's)")
    g.add_argument("--kernel", metavar="K",
                   help="override the kernel: wendland (2) or cubic (1); default: the case's")
    g = p.add_argument_group("parts")
    add_part_range_arguments(g)
    g.add_argument("--tstart", type=float, metavar="T", help="first time (s) of the parts used")
    g.add_argument("--tend", type=float, metavar="T", help="last time (s) of the parts used")
    g = p.add_argument_group("output")
    g.add_argument("--savecsv", metavar="PREFIX",
                   help="PREFIX.csv (long) and PREFIX_<Var>.csv (wide); default OUTDIR/measure "
                        "unless only --savevtk is given")
    g.add_argument("--savevtk", metavar="PREFIX",
                   help="PREFIX_NNNN.vtk per part (and PREFIX_mean.vtk with --average)")
    g.add_argument("--csvsep", default="semicolon",
                   help="separator of the wide files: semicolon (default, as MeasureTool; 0) "
                        "or comma (1)")
    g.add_argument("--average", action="store_true",
                   help="time mean and std over the parts: rows time=mean/std in PREFIX.csv, "
                        "PREFIX_<Var>_mean.csv")
    g.add_argument("--compare", metavar="MEASURED",
                   help="CSV label,z,value or label,x,y,z,variable,value: R² per profile "
                        "(paper's definition) of the time mean, PREFIX_compare.csv")
    g.add_argument("--compare-var", metavar="COL",
                   help="variable of a label,z,value file (default vel.x)")
    g.add_argument("--plot", action="store_true",
                   help="one PNG per profile, PREFIX_<label>.png (needs matplotlib)")
    g.add_argument("--plot-vars", metavar="COLS",
                   help="columns plotted (default: the compared ones, else vel.x or the first)")
    add_device_argument(p)
    # MeasureTool options accepted for its scripts and ignored: -threads (Warp uses every
    # core), -filexml (mk and types are in the parts), -createdirs (folders are created)
    for name in ("--threads", "--filexml", "--createdirs"):
        p.add_argument(name, help=argparse.SUPPRESS)
    return p


def _pre_translate(argv):
    """MeasureTool's options whose value is optional (``-height[:K]``, ``-elevation[:K]``)
    and its file names with extensions (``-savecsv dataf.csv``)."""
    out = []
    for tok in argv:
        m = re.fullmatch(r"-(height|elevation)(?::(.*))?", tok, flags=re.IGNORECASE)
        if m:
            out.append("--height")
            if m.group(2):
                out.append(f"--height-limit={m.group(2)}")
            continue
        out.append(tok)
    return out


def _missing_value(text):
    if str(text).strip().lower() in ("nan", ""):
        return float("nan")
    try:
        return float(text)
    except ValueError:
        raise InputError(f"--missing {text} is not a number", file="--missing",
                         valid="nan (default) or a number such as 0") from None


def _kernel_value(text):
    if text is None:
        return None
    low = str(text).strip().lower()
    table = {"2": 2, "wendland": 2, "1": 1, "cubic": 1, "cubicspline": 1}
    if low not in table:
        raise InputError(f"kernel '{text}' unknown", file="--kernel",
                         valid="wendland (2) or cubic (1)")
    return table[low]


def _csvsep(text):
    low = str(text).strip().lower()
    if low in ("semicolon", ";", "0"):
        return ";"
    if low in ("comma", ",", "1"):
        return ","
    raise InputError(f"--csvsep {text} unknown", file="--csvsep",
                     valid="semicolon (0) or comma (1)")



def _strip_ext(prefix, ext):
    return prefix[: -len(ext)] if prefix and prefix.lower().endswith(ext) else prefix


def run(args):
    from .measure import Measurer, measure_parts

    t0 = time.perf_counter()
    outdir = args.outdir or args.dirin
    if not outdir:
        raise InputError("no run folder given", valid="measuretool OUTDIR --points POINTS")
    if not os.path.isdir(outdir):
        raise InputError("run folder not found", file=outdir,
                         valid="the OUTDIR given to sphsolver (or OUTDIR/data)")
    points = _points(args)
    from .variables import parse_only_type, parse_vars
    variables = parse_vars(args.vars)
    selection = parse_only_type(args.only_type, args.only_mk)
    sep = _csvsep(args.csvsep)
    settings = _settings(args)
    columns = [c for v in variables for c in v.columns] + (["height"] if args.height else [])
    measured = _measured(args, points, columns)
    plot_cols = _plot_columns(args, points, columns, measured)
    selected = _selected_parts(args, outdir)

    csv_prefix = _strip_ext(args.savecsv, ".csv")
    vtk_prefix = _strip_ext(args.savevtk, ".vtk")
    if csv_prefix is None and vtk_prefix is None:
        csv_prefix = os.path.join(outdir, "measure")

    measurer = Measurer(points, variables, selection, settings, outdir)
    progress = Progress(len(selected), "measuretool", quiet=args.quiet or args.json,
                        unit=" parts")
    res = measure_parts(measurer, selected, progress)
    progress.close()
    t_measure = time.perf_counter() - t0
    need_stats = args.average or measured is not None or args.plot
    stats = res.stats() if need_stats else None
    files, comparisons = _write_results(args, res, stats, points, measured, plot_cols,
                                        csv_prefix, vtk_prefix, sep)
    summary = _summary(args, outdir, res, points, selection, settings, measurer, files,
                       comparisons)
    summary["wall_s"] = round(time.perf_counter() - t0, 3)
    summary["measure_s"] = round(t_measure, 3)
    if comparisons:
        summary["compare"] = [{k: v for k, v in c.items() if k != "pairs"} for c in comparisons]
    emit(args, summary, _summary_text(summary, res, measurer, selection, settings, files,
                                      comparisons))
    return 0


def _points(args):
    """The measurement points of --points (CSV or DualSPHysics points file) or --points-def."""
    from .points import points_from_def, read_points
    if args.points and args.points_def:
        raise InputError("--points and --points-def both given", valid="give one of them")
    if args.points:
        return read_points(args.points)
    if args.points_def:
        return points_from_def(args.points_def)
    raise InputError("no points given", file="--points",
                     valid="--points POINTS.csv (x,y,z[,label]) or a DualSPHysics points file")


def _settings(args):
    from .measure import Settings
    settings = Settings(kclimit=args.kclimit, missing=_missing_value(args.missing),
                        height=args.height, height_limit=args.height_limit,
                        height_dz=args.height_dz, kernel=_kernel_value(args.kernel),
                        device=args.device, only_pos=parse_box(args.only_pos, "--only-pos"))
    if args.height_dz is not None and not args.height_dz > 0:
        raise InputError(f"--height-dz {args.height_dz} is not positive", file="--height-dz",
                         valid="a spacing in m, e.g. 0.001")
    return settings


def _measured(args, points, columns):
    """The measured data of --compare (of --compare-var, default vel.x), or None."""
    if not args.compare:
        return None
    from .compare import check_measured, read_measured
    cvar = args.compare_var or ("vel.x" if "vel.x" in columns else columns[0])
    if cvar not in columns:
        raise InputError(f"--compare-var {cvar} is not measured", file="--compare-var",
                         valid="measured columns: " + ", ".join(columns))
    measured = read_measured(args.compare, cvar)
    check_measured(measured, points, columns)
    return measured


def _plot_columns(args, points, columns, measured):
    """The columns --plot draws (--plot-vars, else the compared ones, else vel.x), or None."""
    if not args.plot:
        return None
    from .plots import require_matplotlib
    require_matplotlib()
    if not points.profiles():
        raise InputError("--plot draws profiles but no point has a label",
                         file=points.source, valid="a label column in the points CSV")
    if args.plot_vars:
        plot_cols = [c.strip() for c in args.plot_vars.split(",") if c.strip()]
        for c in plot_cols:
            if c not in columns:
                raise InputError(f"--plot-vars: '{c}' is not measured", file="--plot-vars",
                                 valid="measured columns: " + ", ".join(columns))
        return plot_cols
    if measured is not None:
        return sorted({r[3] for r in measured.rows}, key=columns.index)
    return ["vel.x"] if "vel.x" in columns else [columns[0]]


def _selected_parts(args, outdir):
    """(path, index, time) of the parts in the part range and --tstart..--tend."""
    from .measure import part_times
    paths = list_parts(outdir, args.first, args.last, args.every)
    selected = part_times(paths)
    if args.tstart is not None:
        selected = [s for s in selected if s[2] >= args.tstart - 1e-9]
    if args.tend is not None:
        selected = [s for s in selected if s[2] <= args.tend + 1e-9]
    if not selected:
        raise InputError(f"no part between --tstart {args.tstart} and --tend {args.tend}",
                         file=outdir, valid=f"parts span {part_times(paths)[0][2]:g} to "
                                            f"{part_times(paths)[-1][2]:g} s")
    return selected


def _write_results(args, res, stats, points, measured, plot_cols, csv_prefix, vtk_prefix, sep):
    """CSV, VTK, comparison and plot files; returns (paths written, comparisons)."""
    from .compare import compare, write_compare_csv
    from .results import (vtk_payload, write_long_csv, write_mean_csv, write_vtk,
                          write_wide_csv)
    base = csv_prefix or vtk_prefix
    files = []
    if csv_prefix:
        files.append(write_long_csv(csv_prefix + ".csv", res, stats if args.average else None))
        files += write_wide_csv(csv_prefix, res, sep=sep)
        if args.average:
            files += write_mean_csv(csv_prefix, res, stats)
    if vtk_prefix:
        for p, (part, t) in enumerate(zip(res.parts, res.times)):
            vec, sca = vtk_payload(res, {c: res.values[c][p] for c in res.columns})
            files.append(write_vtk(f"{vtk_prefix}_{part:04d}.vtk", points, sca, vec,
                                   f"measuretool part {part} time {t:.9g} s"))
        if args.average:
            vec, sca = vtk_payload(res, {c: stats[c][0] for c in res.columns})
            vstd, sstd = vtk_payload(res, {c: stats[c][1] for c in res.columns}, "_std")
            files.append(write_vtk(f"{vtk_prefix}_mean.vtk", points, dict(sca, **sstd),
                                   dict(vec, **vstd), "measuretool time mean and std"))
    comparisons = []
    if measured is not None:
        comparisons = compare(measured, points, {c: stats[c][0] for c in res.columns},
                              res.columns)
        files.append(write_compare_csv(base + "_compare.csv", comparisons))
    if args.plot:
        from .plots import plot_profiles
        files += plot_profiles(base, res, stats, plot_cols, comparisons)
    return files, comparisons


def _summary(args, outdir, res, points, selection, settings, measurer, files, comparisons):
    from .measure import KERNEL_NAMES
    m = len(points)
    nparts = len(res.parts)
    return {
        "program": "measuretool",
        "outdir": os.fspath(outdir),
        "parts": nparts,
        "part_indices": [res.parts[0], res.parts[-1]],
        "time_range_s": [res.times[0], res.times[-1]],
        "points": m,
        "profiles": list(points.profiles()),
        "columns": res.columns,
        "particles": selection.text + (f" in {args.only_pos}" if args.only_pos else ""),
        "kernel": KERNEL_NAMES[measurer.kernel],
        "kernel_source": measurer.kernel_source,
        "h_m": measurer.h,
        "dim": measurer.dim,
        "kclimit": settings.kclimit,
        "missing": "nan" if math.isnan(settings.missing) else settings.missing,
        "no_value_fraction": measurer.no_value / max(1, m * nparts),
        "device": measurer.device,
        "files": files,
    }


def _summary_text(summary, res, measurer, selection, settings, files, comparisons) -> str:
    lines = [f"measuretool: {summary['parts']} part(s) {res.times[0]:g}-{res.times[-1]:g} s, "
             f"{summary['points']} points, "
             f"{', '.join(res.columns)}; {summary['kernel']} kernel h={measurer.h:g} m "
             f"({measurer.kernel_source}), on {measurer.device}",
             f"  no value (no {selection.text} particle within 2h or kernel sum < "
             f"{settings.kclimit:g}) at {100 * summary['no_value_fraction']:.1f}% of "
             f"(part, point): written as {summary['missing']}"]
    for c in comparisons:
        lines.append(f"  {c['label']:>12s} {c['variable']}: R² = {c['r2']:.4f} "
                     f"(n = {c['n']}, rmse = {c['rmse']:.4g}, bias = {c['bias']:+.4g}"
                     + (f", {c['excluded']} measured point(s) without a model value)"
                        if c["excluded"] else ")"))
    lines.append("  wrote " + (", ".join(files[:6]) + (f" and {len(files) - 6} more"
                                                        if len(files) > 6 else "")))
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    return run_program(run, build_parser(), _pre_translate(argv), aliases=ALIASES)


if __name__ == "__main__":
    sys.exit(main())
