"""The ``gencase`` command line: DualSPHysics case XML -> FlumeSPH case file."""

from __future__ import annotations

import hashlib
import os
import sys
import time

from sphsolver.command_line import emit, make_parser, run_program
from sphsolver.errors import InputError

from .build import Case
from .output import copy_data_files, data_files, write_all
from .xmlread import parse_file

EXAMPLES = """  gencase cases/dambreak/CaseDambreak_Def.xml out/
  gencase CaseDambreak_Def.xml out --name Dambreak --vtk
  gencase CaseDambreak_Def.xml out --dp 0.01          # coarser lattice than the XML's"""


def build_parser():
    parser = make_parser("gencase", "DualSPHysics case XML to particle lattice "
                         "(GenCase-compatible).", EXAMPLES)
    parser.add_argument("case", help="the DualSPHysics case XML (e.g. Case_Def.xml)")
    parser.add_argument("outdir", nargs="?", default="out", help="output folder (default out)")
    parser.add_argument("--name", help="case name (default: XML stem without _Def)")
    parser.add_argument("--dp", type=float, help="particle spacing overriding <definition dp>")
    parser.add_argument("--vtk", action="store_true", help="also write NAME.vtk of the particles")
    parser.add_argument("--save", metavar="WHAT", help=argparse_suppress())
    return parser


def argparse_suppress():
    import argparse
    return argparse.SUPPRESS      # GenCase's -save:all of DualSPHysics scripts: accepted


def default_name(path):
    stem = os.path.splitext(os.path.basename(path))[0]
    return stem[:-4] if stem.endswith("_Def") else stem


def generate(path, dp=None):
    """Parse and run a case; returns the Case object (raises InputError on bad input)."""
    root = parse_file(path)
    case = Case(root, path, dp_override=dp)
    case.run()
    return case


def _main(args):
    t0 = time.perf_counter()
    if args.dp is not None and not args.dp > 0:
        raise InputError(f"--dp {args.dp}: must be positive", valid="a spacing in metres")
    path = args.case
    if not os.path.exists(path) and os.path.exists(path + ".xml"):
        path = path + ".xml"          # GenCase's form: GenCase Case_Def out/Case
    case = generate(path, args.dp)
    name = args.name or default_name(path)
    with open(path, "rb") as f:
        sha = hashlib.sha256(f.read()).hexdigest()
    data = case.case_data(name, os.path.abspath(path), sha)
    for message in case.warnings:
        print(f"gencase: warning: {message}", file=sys.stderr)
    files_read = data_files(data.blocks)
    copy_data_files(files_read, case.casedir, args.outdir, path, check_only=True)
    summary = case.summary()
    summary.update({"name": name, "source_xml": os.path.abspath(path), "source_sha256": sha,
                    "constants": data.constants, "dp": case.dp, "dim": case.dim,
                    "warnings": list(case.warnings),
                    "seconds": round(time.perf_counter() - t0, 3)})
    files = write_all(args.outdir, name, data, case.resolve_tree(case.root), summary, args.vtk,
                      case.interp.shape_files)
    for k, dst in enumerate(copy_data_files(files_read, case.casedir, args.outdir, path)):
        files[f"data:{k}"] = dst
    summary["files"] = files
    c = summary["counts"]
    prose = (f"gencase: {summary['np']} particles (fixed {c['fixed']}, moving {c['moving']}, "
             f"floating {c['floating']}, fluid {c['fluid']}) in {len(case.mk_blocks)} mk "
             f"blocks; dp={case.dp:g} h={case.h:.6g} cs0={case.cs0:.6g} B={case.B:.6g}\n"
             f"  hswl={case.hswl:.6g} speedsystem={case.speedsystem:.6g}\n"
             + "\n".join("  " + ln for ln in summary["gencase_summary"])
             + "\n  wrote " + ", ".join(files.values()))
    emit(args, summary, prose)
    return 0


def main(argv=None) -> int:
    return run_program(_main, build_parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
