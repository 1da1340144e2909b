"""The ``flowtool`` command line: discharge and mean velocity through boxes and sections.

Outputs with ``--savecsv PREFIX``: ``PREFIX.csv`` (one row per part: part, time, then
``<zone>_<quantity>`` columns, see :mod:`flowtool.flow`), ``PREFIX_means.csv`` (one row per
zone: time means over --tstart..--tend), with several zones ``PREFIX_between.csv``
(``B_from_A``: flow from zone A into zone B between parts); ``--plot`` adds
``PREFIX_<zone>.png``.
"""

from __future__ import annotations

import os
import re
import sys

import numpy as np

from sphsolver.cli import pick_device
from sphsolver.command_line import (DEVICE_ALIASES, Progress, add_device_argument, csv_number, emit,
                                    make_parser, run_program)
from sphsolver.errors import InputError, RunFailure
from sphsolver.io import (list_parts, part_index, read_excluded, read_part, write_pvd,
                          write_vtk_dataset)
from sphsolver.selection import add_part_range_arguments

from .boxes import read_boxes
from .classify import Classifier
from .flow import QUANTITIES, UNITS, PartState, measure, scale_units, time_means

EXAMPLES = """  flowtool out/ --boxes boxes.xml --savecsv out/flow/flow        FlowTool boxes (XML)
  flowtool out/ --boxes sections.csv --savecsv out/flow/q --tstart 2.5 --plot
      sections.csv:  label,x0,y0,z0,x1,y1,z1,normal
                     inlet,0.10,0,0,0.11,0.5,0.3,x
  flowtool out/ --boxes boxes.txt --units l/s --json
  flowtool -dirdata out/data -fileboxes boxes.xml -savecsv out/flow.csv -units:1"""

ALIASES = {**DEVICE_ALIASES,
           "-savevtk": ["--savevtk"], "-templates": ["--templates", "."],
           "-dirdata": ["--dirdata"], "-fileboxes": ["--boxes"], "-savecsv": ["--savecsv"],
           "-units": ["--units", "{}"]}
DSPH_UNITS = {"0": "m3/s", "1": "l/s", "2": "gal/s", "3": "gal/min"}


def build_parser():
    parser = make_parser("flowtool", "Discharge and mean velocity through boxes and sections.",
                         EXAMPLES)
    parser.add_argument("outdir", nargs="?", help="run folder (OUTDIR or OUTDIR/data)")
    parser.add_argument("--dirdata", help="folder of the parts (same as OUTDIR)")
    parser.add_argument("--boxes", metavar="FILE",
                        help="FlowTool boxes (XML or text) or CSV of sections "
                             "label,x0,y0,z0,x1,y1,z1,normal")
    parser.add_argument("--normal", default="x",
                        help="flow normal of boxes that give none: x, -y, z or 'nx ny nz' "
                             "(default x)")
    parser.add_argument("--savecsv", metavar="PREFIX",
                        help="write PREFIX.csv (time series) and PREFIX_means.csv")
    parser.add_argument("--units", default="m3/s",
                        help="volume/flow units: m3/s (default), l/s, gal/s, gal/min "
                             "(DualSPHysics -units:0..3)")
    parser.add_argument("--tstart", type=float, help="time means from this time [s]")
    parser.add_argument("--tend", type=float, help="time means up to this time [s]")
    parser.add_argument("--savevtk", metavar="PREFIX",
                        help="write PREFIX_NNNN.vtp: the fluid particles inside the zones, with "
                             "their velocity and zone index, and PREFIX.pvd")
    parser.add_argument("--templates", metavar="FOLDER",
                        help="write example boxes files (boxes.xml, boxes.txt, sections.csv) "
                             "into FOLDER and stop")
    parser.add_argument("--plot", action="store_true",
                        help="one PNG per zone (needs matplotlib: pip install flumesph[plot])")
    add_device_argument(parser)
    return add_part_range_arguments(parser)


def _safe(name):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def write_series(path, zones, parts_idx, times, rows):
    head = ["part", "time"] + [f"{z.name}_{q}" for z in zones for q in QUANTITIES]
    with open(path, "w") as fh:
        fh.write(",".join(head) + "\n")
        for k, t, r in zip(parts_idx, times, rows):
            vals = [str(k), csv_number(t)] + [csv_number(r[z.name][q]) for z in zones for q in QUANTITIES]
            fh.write(",".join(vals) + "\n")


def write_means(path, zones, means, nparts, tstart, tend):
    head = ["zone", "boxes", "section_area", "parts", "tstart", "tend"] + list(QUANTITIES)
    with open(path, "w") as fh:
        fh.write(",".join(head) + "\n")
        for z in zones:
            area = sum(b.section_area for b in z.boxes)
            vals = [z.name, str(len(z.boxes)), csv_number(area), str(nparts), csv_number(tstart),
                    csv_number(tend)] + [csv_number(means[z.name][q]) for q in QUANTITIES]
            fh.write(",".join(vals) + "\n")


def plot_zone(path, zone, times, rows, unit_flow):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise RunFailure("--plot needs matplotlib, which is not installed; "
                         "pip install 'flumesph[plot]' (or matplotlib)") from None
    t = np.asarray(times)
    get = lambda q: np.array([r[zone.name][q] for r in rows], dtype=float)
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax[0].plot(t, get("Flux"), label="flux Σ u·n V / L")
    ax[0].plot(t, get("FluxCross"), "o-", ms=3, label="flux from crossings")
    ax[0].set_ylabel(f"discharge [{unit_flow}]")
    ax[0].legend()
    ax[0].grid(alpha=0.3)
    ax[1].plot(t, get("VelN"), label="mean u·n")
    ax[1].plot(t, get("VelX"), "--", label="mean u_x")
    ax[1].set_ylabel("velocity [m/s]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend()
    ax[1].grid(alpha=0.3)
    fig.suptitle(f"flowtool: {zone.name}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


TEMPLATE_XML = """<?xml version="1.0" encoding="UTF-8" ?>
<!-- flowtool boxes: box8pt (8 corners: bottom face p1..p4 with p2 the origin, then the top
     face p5..p8), box2pt (two opposite corners), boxsize (corner + size), boxangle (corner,
     rotation in degrees about x then y then z, size), boxanglediv (as boxangle, split in two
     halves along a local axis).  The optional normal attribute (x, -y, z or "nx ny nz") is
     the flow direction of the flux columns (default: flowtool's normal option). -->
<flowtool_boxes>
    <box2pt name="Inlet" normal="x">
        <point x="0.10" y="0.0" z="0.0" />
        <point x="0.12" y="0.5" z="0.3" />
    </box2pt>
    <boxsize name="Outlet">
        <point x="1.80" y="0.0" z="0.0" />
        <size x="0.02" y="0.5" z="0.3" />
    </boxsize>
    <boxangle name="Tilted">
        <point x="1.0" y="0.1" z="0.0" />
        <angle x="0" y="0" z="15" />
        <size x="0.05" y="0.3" z="0.3" />
    </boxangle>
    <boxanglediv name1="Lower" name2="Upper">
        <divide axis="z" />
        <point x="1.5" y="0.0" z="0.0" />
        <angle x="0" y="0" z="0" />
        <size x="0.02" y="0.5" z="0.3" />
    </boxanglediv>
</flowtool_boxes>
"""
TEMPLATE_TXT = """BOX @Inlet
0.10 0.5 0.0
0.10 0.0 0.0
0.12 0.0 0.0
0.12 0.5 0.0
0.10 0.5 0.3
0.10 0.0 0.3
0.12 0.0 0.3
0.12 0.5 0.3
"""
TEMPLATE_CSV = """label,x0,y0,z0,x1,y1,z1,normal
inlet,0.10,0.0,0.0,0.12,0.5,0.3,x
outlet,1.80,0.0,0.0,1.82,0.5,0.3,x
"""


def write_templates(folder):
    os.makedirs(folder, exist_ok=True)
    files = []
    for name, text in (("boxes.xml", TEMPLATE_XML), ("boxes.txt", TEMPLATE_TXT),
                       ("sections.csv", TEMPLATE_CSV)):
        path = os.path.join(folder, name)
        with open(path, "w") as fh:
            fh.write(text)
        files.append(path)
    return files


def write_zone_particles(path, cur, zones):
    """The fluid particles inside any zone as VTK polydata (vel, idp, zone index)."""
    import vtk
    from vtk.util import numpy_support as ns
    zone_idx = np.full(cur.pos.shape[0], -1, dtype=np.int32)
    for k, z in enumerate(zones):
        zone_idx[(zone_idx < 0) & cur.inside[z.name]] = k
    sel = zone_idx >= 0
    n = int(sel.sum())
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(ns.numpy_to_vtk(np.ascontiguousarray(cur.pos[sel]), deep=True))
    poly.SetPoints(pts)
    cells = vtk.vtkCellArray()
    cells.SetData(ns.numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=np.int64), deep=True),
                  ns.numpy_to_vtkIdTypeArray(np.arange(n, dtype=np.int64), deep=True))
    poly.SetVerts(cells)
    for name, arr in (("vel", cur.vel[sel].astype(np.float32)), ("idp", cur.idp[sel]),
                      ("zone", zone_idx[sel])):
        a = ns.numpy_to_vtk(np.ascontiguousarray(arr), deep=True)
        a.SetName(name)
        poly.GetPointData().AddArray(a)
    write_vtk_dataset(path, poly, "vtp")


def main_args(args):
    if args.templates:
        files = write_templates(args.templates)
        emit(args, {"program": "flowtool", "templates": files},
             "flowtool: wrote " + ", ".join(files))
        return 0
    outdir = args.dirdata or args.outdir
    if outdir is None:
        raise InputError("no run folder given", valid="flowtool OUTDIR --boxes FILE")
    if not args.boxes:
        raise InputError("no boxes given", valid="--boxes FILE (XML, text or CSV sections)")
    units = DSPH_UNITS.get(str(args.units), str(args.units))
    if units not in UNITS:
        raise InputError(f"--units {args.units} is not known",
                         valid="m3/s, l/s, gal/s, gal/min (or 0..3)")
    zones = read_boxes(args.boxes, args.normal)
    parts = list_parts(outdir, args.first, args.last, args.every)
    device = pick_device(args.device)
    classifier = Classifier([b for z in zones for b in z.boxes], device)
    progress = Progress(len(parts), "flowtool", quiet=args.quiet or args.json, unit=" parts")
    prev = None
    times, rows, idxs, betweens = [], [], [], []
    vtk_prefix = None
    vtk_series = []
    if args.savevtk:
        vtk_prefix = os.path.splitext(args.savevtk)[0] if args.savevtk.lower().endswith(
            (".vtk", ".vtp")) else args.savevtk
        os.makedirs(os.path.dirname(os.path.abspath(vtk_prefix)), exist_ok=True)
    for i, path in enumerate(parts):
        arrays, attrs = read_part(path, fields=("pos", "vel", "rho", "idp", "type"))
        cur = PartState(arrays, attrs, zones, classifier)
        excluded = read_excluded(path) if prev is not None else None
        r, between = measure(zones, cur, prev, excluded, classifier)
        rows.append({z: scale_units(v, units) for z, v in r.items()})
        f_units = UNITS[units][0]
        betweens.append({k: v * f_units for k, v in between.items()})
        times.append(cur.time)
        idxs.append(part_index(path))
        if vtk_prefix:
            f = f"{vtk_prefix}_{idxs[-1]:04d}.vtp"
            write_zone_particles(f, cur, zones)
            vtk_series.append((cur.time, f))
        prev = cur
        progress.update(i + 1)
    progress.close()
    means, nsel = time_means(times, rows, args.tstart, args.tend)
    if nsel == 0:
        raise InputError("no part within --tstart/--tend",
                         valid=f"times of the parts run from {times[0]:g} to {times[-1]:g} s")
    files = []
    if vtk_prefix:
        write_pvd(vtk_prefix + ".pvd", vtk_series)
        files += [f for _, f in vtk_series] + [vtk_prefix + ".pvd"]
    prefix = None
    if args.savecsv:
        prefix = args.savecsv[:-4] if args.savecsv.lower().endswith(".csv") else args.savecsv
    elif args.plot:
        prefix = os.path.join(os.fspath(outdir), "flowtool")
    if prefix:
        os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    if args.savecsv:
        write_series(prefix + ".csv", zones, idxs, times, rows)
        tsel = [t for t in times if (args.tstart is None or t >= args.tstart - 1e-12) and
                (args.tend is None or t <= args.tend + 1e-12)]
        write_means(prefix + "_means.csv", zones, means, nsel, tsel[0], tsel[-1])
        files += [prefix + ".csv", prefix + "_means.csv"]
        if len(zones) > 1:
            names = [f"{b.name}_from_{a.name}" for a in zones for b in zones if b is not a]
            with open(prefix + "_between.csv", "w") as fh:
                fh.write("part,time," + ",".join(names) + "\n")
                for k, t, bw in zip(idxs, times, betweens):
                    fh.write(f"{k},{csv_number(t)}," + ",".join(csv_number(bw.get(n, float("nan")))
                                                         for n in names) + "\n")
            files.append(prefix + "_between.csv")
    if args.plot:
        for z in zones:
            f = f"{prefix}_{_safe(z.name)}.png"
            plot_zone(f, z, times, rows, UNITS[units][2])
            files.append(f)
    summary = {"program": "flowtool", "parts": len(parts), "units": units,
               "device": str(device),
               "tstart": args.tstart, "tend": args.tend, "parts_in_means": nsel,
               "zones": [{"name": z.name, "boxes": len(z.boxes),
                          "section_area": sum(b.section_area for b in z.boxes),
                          "means": means[z.name]} for z in zones],
               "files": files}
    uf = UNITS[units][2]
    lines = [f"flowtool: {len(parts)} parts, means over {nsel} "
             f"(t {args.tstart if args.tstart is not None else times[0]:g} .. "
             f"{args.tend if args.tend is not None else times[-1]:g} s)"]
    for z in zones:
        m = means[z.name]
        lines.append(f"  {z.name}: N {m['Nok']:.1f}  Q {m['Flux']:.6g} {uf}  "
                     f"Q(cross) {m['FluxCross']:.6g} {uf}  u.n {m['VelN']:.4g} m/s")
    lines += [f"  wrote {f}" for f in files]
    emit(args, summary, "\n".join(lines))
    return 0



def main(argv=None) -> int:
    return run_program(main_args, build_parser(), argv, aliases=ALIASES)


if __name__ == "__main__":
    sys.exit(main())
