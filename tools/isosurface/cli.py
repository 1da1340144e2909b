"""The ``isosurface`` command line: free surfaces of the parts as triangle meshes.

For each part: a regular grid over the selected particles (spacing ``--grid-dp`` x dp, the
grid reaching 2h + one spacing beyond them), the kernel sum Σ (m/ρ) W (``--field
kernelsum``, ≈ 1 in the bulk) or the kernel-interpolated mass density Σ m W (``--field
mass``, ≈ ρ0) at every node (Warp, the solver's kernel and cell list), the surface at
``--level`` (default half the bulk value: 0.5, or ρ0/2) by VTK's vtkFlyingEdges3D, the
``--vars`` Shepard-interpolated onto its vertices; written as ``PREFIX_NNNN.vtp`` and a
``PREFIX.pvd`` series.  In 2-D (x-z plane) the surface is a set of contour polylines by
vtkContourFilter; ``area`` is then their length and ``volume`` the area they enclose.
"""

from __future__ import annotations

import os
import sys

import numpy as np

from sphsolver.cli import pick_device
from sphsolver.command_line import (DEVICE_ALIASES, Progress, add_device_argument, emit,
                                    make_parser, run_program)
from sphsolver.errors import InputError, RunFailure, closest_name
from sphsolver.io import (find_case, list_parts, part_index, read_case, read_part, write_pvd,
                          write_vtk_dataset)
from sphsolver.selection import (SELECTION_ALIASES, add_part_range_arguments,
                                 add_selection_arguments, parse_box, parse_selection)

EXAMPLES = """  isosurface out/ --saveiso out/iso/surface                 fluid surface, velocity on it
  isosurface out/ --saveiso out/iso/s --vars vel,press --grid-dp 0.25
  isosurface out/ --saveiso out/iso/m --field mass --level 500 --first 10 --last 20
  isosurface -dirdata out/data -saveiso out/iso/s.vtk -onlytype:-all,+fluid -distnode_dp:0.5"""

ALIASES = {**DEVICE_ALIASES, **SELECTION_ALIASES, "-dirdata": ["--dirdata"],
           "-saveiso": ["--saveiso"], "-vars": ["--vars={}"],
           "-distnode_dp": ["--grid-dp", "{}"], "-distnode": ["--grid-spacing", "{}"],
           "-iso_limits": ["--limits={}"]}

VARS = {"vel": 3, "rho": 1, "press": 1}
VAR_ALIASES = {"rhop": "rho", "pressure": "press", "velocity": "vel"}


def build_parser():
    parser = make_parser("isosurface", "Free surfaces of the parts as triangle meshes (VTK).",
                         EXAMPLES)
    parser.add_argument("outdir", nargs="?", help="run folder (OUTDIR or OUTDIR/data)")
    parser.add_argument("--dirdata", help="folder of the parts (same as OUTDIR)")
    parser.add_argument("--saveiso", metavar="PREFIX",
                        help="write PREFIX_NNNN.vtp and PREFIX.pvd (default OUTDIR/iso/Surface)")
    add_selection_arguments(parser, default="fluid")
    parser.add_argument("--field", choices=("kernelsum", "mass"), default="kernelsum",
                        help="kernelsum: Σ (m/ρ)W (bulk 1, default); mass: Σ m W (bulk ρ0)")
    parser.add_argument("--level", metavar="L",
                        help="surface value(s), comma list (default half the bulk value)")
    parser.add_argument("--vars", metavar="LIST", default="vel",
                        help="variables on the vertices: vel, rho, press (default vel; "
                             "'none' for none)")
    parser.add_argument("--grid-dp", type=float, default=0.5,
                        help="grid spacing as a fraction of dp (default 0.5)")
    parser.add_argument("--grid-spacing", type=float, help="grid spacing in metres")
    parser.add_argument("--limits", metavar="BOX",
                        help="clip the grid to xmin,ymin,zmin,xmax,ymax,zmax")
    parser.add_argument("--kernel", type=int, choices=(1, 2),
                        help="1 cubic, 2 Wendland (default: the case's Kernel, else 2)")
    add_device_argument(parser)
    return add_part_range_arguments(parser)


def parse_vars(text):
    if text is None or text.strip().lower() in ("", "none", "-all"):
        return []
    names = []
    for tok in text.split(","):
        name = VAR_ALIASES.get(tok.strip().lstrip("+").lower(), tok.strip().lstrip("+").lower())
        if name == "all":
            names = list(VARS)
            continue
        if name not in VARS:
            raise InputError(f"--vars: unknown variable '{name}'",
                             valid=closest_name(name, list(VARS) + ["all", "none"]))
        if name not in names:
            names.append(name)
    return names


def case_kernel(outdir):
    """The Kernel parameter of the case in OUTDIR (or its parent when OUTDIR is .../data)."""
    for folder in (outdir, os.path.dirname(os.path.abspath(outdir))):
        try:
            return int(read_case(find_case(folder)).parameters.get("Kernel", 2))
        except (InputError, OSError, ValueError, KeyError):
            continue
    return 2


def surface(interp, field_name, lo, spacing, dims, levels, var_names, var_cols):
    """The isosurface polydata (vtkPolyData) of one part and its node field range."""
    import vtk
    from vtk.util import numpy_support as ns
    nx, ny, nz = (int(d) for d in dims)
    # node order of vtkImageData: x fastest, then y, then z; evaluated in slabs of z layers
    layer = nx * ny
    iy, ix = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
    base = lo[:2] + spacing * np.stack([ix.ravel(), iy.ravel()], axis=1)
    field = np.empty(layer * nz, dtype=np.float32)
    step = max(1, (1 << 22) // layer)
    for z0 in range(0, nz, step):
        z1 = min(nz, z0 + step)
        nodes = np.empty(((z1 - z0) * layer, 3))
        nodes[:, :2] = np.tile(base, (z1 - z0, 1))
        nodes[:, 2] = np.repeat(lo[2] + spacing * np.arange(z0, z1), layer)
        sums = interp.kernel_sums(nodes)
        field[z0 * layer:z1 * layer] = sums.wsum if field_name == "kernelsum" else sums.msum
    img = vtk.vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetOrigin(*lo)
    img.SetSpacing(spacing, spacing, spacing)
    arr = ns.numpy_to_vtk(field.astype(np.float32), deep=True)
    arr.SetName(field_name)
    img.GetPointData().SetScalars(arr)
    if ny > 1:
        fe = vtk.vtkFlyingEdges3D()
        fe.ComputeNormalsOn()
    else:        # 2-D (x-z plane): contour lines, joined into polylines
        fe = vtk.vtkContourFilter()
    fe.SetInputData(img)
    for i, lev in enumerate(levels):
        fe.SetValue(i, float(lev))
    fe.ComputeScalarsOn()
    fe.Update()
    poly = vtk.vtkPolyData()
    if ny > 1:
        poly.ShallowCopy(fe.GetOutput())
    else:
        st = vtk.vtkStripper()
        st.SetInputConnection(fe.GetOutputPort())
        st.JoinContiguousSegmentsOn()
        st.Update()
        poly.ShallowCopy(st.GetOutput())
    npts = poly.GetNumberOfPoints()
    if npts and var_names:
        verts = ns.vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
        vals = interp.shepard(verts).values.astype(np.float32)
        for name in var_names:
            a, b = var_cols[name]
            v = ns.numpy_to_vtk(np.ascontiguousarray(vals[:, a:b].squeeze(axis=1) if b - a == 1
                                                     else vals[:, a:b]), deep=True)
            v.SetName(name)
            poly.GetPointData().AddArray(v)
    return poly, float(field.max()) if field.size else 0.0


def measures(poly):
    """(area, enclosed volume) of a 3-D surface; (length, enclosed area) of 2-D contours
    (the shoelace sum over the closed polylines in the x-z plane)."""
    import vtk
    from vtk.util import numpy_support as ns
    if poly.GetNumberOfLines() and not poly.GetNumberOfPolys():
        pts = ns.vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
        lines = poly.GetLines()
        lines.InitTraversal()
        ids = vtk.vtkIdList()
        length = enclosed = 0.0
        while lines.GetNextCell(ids):
            p = pts[[ids.GetId(k) for k in range(ids.GetNumberOfIds())]]
            length += float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
            if ids.GetNumberOfIds() > 2 and ids.GetId(0) == ids.GetId(ids.GetNumberOfIds() - 1):
                x, z = p[:, 0], p[:, 2]
                enclosed += 0.5 * float(np.sum(x[:-1] * z[1:] - x[1:] * z[:-1]))
        return length, abs(enclosed)
    if poly.GetNumberOfPolys() == 0:
        return 0.0, 0.0
    tri = vtk.vtkTriangleFilter()
    tri.SetInputData(poly)
    mp = vtk.vtkMassProperties()
    mp.SetInputConnection(tri.GetOutputPort())
    mp.Update()
    return float(mp.GetSurfaceArea()), float(mp.GetVolume())


def main_args(args):
    outdir = args.dirdata or args.outdir
    if outdir is None:
        raise InputError("no run folder given", valid="isosurface OUTDIR [--saveiso PREFIX]")
    select = parse_selection(args.only_type, args.only_mk, default="fluid", signed_base="fluid")
    var_names = parse_vars(args.vars)
    limits = parse_box(args.limits, "--limits", strict=True)
    levels = parse_levels(args)
    parts = list_parts(outdir, args.first, args.last, args.every)
    prefix = args.saveiso or os.path.join(os.fspath(outdir), "iso", "Surface")
    stem, ext = os.path.splitext(prefix)
    if ext.lower() in (".vtk", ".vtp"):
        prefix = stem
    os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    kernel = args.kernel or case_kernel(os.fspath(outdir))
    device = pick_device(args.device)

    var_cols, col = {}, 0
    for name in var_names:
        var_cols[name] = (col, col + VARS[name])
        col += VARS[name]
    progress = Progress(len(parts), "isosurface", quiet=args.quiet or args.json, unit=" parts")
    series, per_part, files = [], [], []
    for i, path in enumerate(parts):
        arrays, attrs = read_part(path)
        m = select(arrays["type"], arrays["mk"])
        t = float(attrs.get("time", 0.0))
        bulk = 1.0 if args.field == "kernelsum" else float(attrs["rho0"])
        lv = levels or [0.5 * bulk]
        poly, fmax = part_surface(args, path, arrays, attrs, m, lv, limits, var_names, var_cols,
                                  kernel, device)
        area, volume = measures(poly)
        f = f"{prefix}_{part_index(path):04d}.vtp"
        write_vtk_dataset(f, poly, "vtp")
        series.append((t, f))
        files.append(f)
        per_part.append({"part": part_index(path), "time": t, "particles": int(m.sum()),
                         "levels": lv, "field_max": fmax,
                         "vertices": int(poly.GetNumberOfPoints()),
                         "triangles": int(poly.GetNumberOfPolys()),
                         "lines": int(poly.GetNumberOfLines()), "area": area,
                         "volume": volume, "file": f})
        progress.update(i + 1)
    progress.close()
    pvd = prefix + ".pvd"
    write_pvd(pvd, series)
    files.append(pvd)
    summary = {"program": "isosurface", "device": str(device), "kernel": kernel,
               "field": args.field, "variables": var_names, "parts": per_part, "pvd": pvd}
    last = per_part[-1]
    if last["lines"] and not last["triangles"]:
        shape = (f"{last['lines']} contour lines, length {last['area']:.6g} m, "
                 f"enclosed area {last['volume']:.6g} m^2")
    else:
        shape = (f"{last['triangles']} triangles, area {last['area']:.6g} m^2, "
                 f"enclosed volume {last['volume']:.6g} m^3")
    emit(args, summary, f"isosurface: {len(parts)} parts on {device}; last: {shape} "
                                 f"-> {pvd}")
    return 0


def parse_levels(args):
    """The levels of --level (None: half the bulk value of the field in each part), with the
    checks of the grid options."""
    levels = None
    if args.level is not None:
        try:
            levels = [float(x) for x in args.level.split(",") if x.strip()]
        except ValueError:
            levels = []
        if not levels:
            raise InputError(f"--level '{args.level}' is not a number list", valid="e.g. 0.5")
    if args.grid_spacing is not None and not args.grid_spacing > 0:
        raise InputError("--grid-spacing must be > 0", valid="a spacing in metres")
    if not args.grid_dp > 0:
        raise InputError("--grid-dp must be > 0", valid="e.g. 0.5")
    return levels


def part_surface(args, path, arrays, attrs, m, levels, limits, var_names, var_cols, kernel,
                 device):
    """(vtkPolyData of the surfaces at ``levels``, the field's maximum) of one part's
    particles ``m``, on a grid over them (+ 2h and one spacing, cut to --limits)."""
    import vtk
    from sphsolver.interpolate import PointInterpolator
    dim = int(attrs.get("dim", 3))
    pos = arrays["pos"][m]
    rho = arrays["rho"][m].astype(np.float64)
    ptype = arrays["type"][m]
    mass = np.where(ptype >= 3, float(attrs["mass_fluid"]), float(attrs["mass_bound"]))
    dp, h = float(attrs["dp"]), float(attrs["h"])
    spacing = args.grid_spacing or args.grid_dp * dp
    if pos.shape[0] == 0:
        return vtk.vtkPolyData(), 0.0
    values = []
    for name in var_names:
        if name == "vel":
            values.append(arrays["vel"][m].astype(np.float32))
        elif name == "rho":
            values.append(rho[:, None].astype(np.float32))
        else:
            p = arrays["press"][m] if "press" in arrays else \
                float(attrs["B"]) * ((rho / float(attrs["rho0"])) ** float(attrs["gamma"]) - 1)
            values.append(np.asarray(p, np.float32)[:, None])
    vals = np.concatenate(values, axis=1) if values else None
    interp = PointInterpolator(pos, rho, mass, vals, h=h, kernel=kernel, dim=dim, device=device)
    margin = 2.0 * h + spacing
    lo = pos.min(axis=0) - margin
    hi = pos.max(axis=0) + margin
    if limits is not None:
        lo, hi = np.maximum(lo, limits[0]), np.minimum(hi, limits[1])
        if np.any(hi <= lo):
            raise InputError("--limits do not overlap the particles", file=path,
                             valid=f"particles span {pos.min(axis=0)} .. {pos.max(axis=0)}")
    dims = np.floor((hi - lo) / spacing).astype(np.int64) + 1
    if dim == 2:       # one node row along y, at the particles' y
        lo[1] = float(pos[:, 1].mean())
        dims[1] = 1
    if int(np.prod(dims)) > 300_000_000:
        raise RunFailure(f"grid of {dims.tolist()} nodes is too large; raise --grid-dp "
                         "or restrict --limits")
    return surface(interp, args.field, lo, spacing, dims, levels, var_names, var_cols)



def main(argv=None) -> int:
    return run_program(main_args, build_parser(), argv, aliases=ALIASES)


if __name__ == "__main__":
    sys.exit(main())
