"""The case file ``OUTDIR/<name>.h5`` written by gencase and read by sphsolver.

Layout (DESIGN.md "Case file"): ``/particles`` (the particle schema at time 0), ``/case``
attributes (name, dim, dp, rho0, gamma, cs0, B, h, coefh, hswl, gravity (3,), mass_fluid,
mass_bound, cflnumber, pointmin, pointmax, source_xml, source_sha256, ...),
``/case/parameters`` (every execution parameter after defaults, as attributes),
``/mk`` (one row per mk block) and ``/case/<block>`` (the parsed ``<execution><special>``
and ``<motion>`` blocks as XML trees: inout, motion, initials, floatings, gauges, ...).
``/constants`` repeats the constants under GenCase's own names (h, b, massbound,
massfluid, dp, gamma, rhop0, cflnumber, gravity, data2d) as ``<execution><constants>``
holds them, for users who compare with GenCase output.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import h5py
import numpy as np

from ..errors import InputError
from .hdf5 import (FORMAT_ATTR, XmlNode, atomic_h5, read_attrs, read_xml_tree, write_attrs,
                   write_xml_tree)
from .particles import PARTICLE_FIELDS, REQUIRED_FIELDS, conform

CASE_FORMAT = "flumesph-case/1"

MK_DTYPE = np.dtype([("mk", "u2"), ("mkbound", "i4"), ("mkfluid", "i4"), ("type", "u1"),
                     ("begin", "u4"), ("count", "u4")])

# design name -> GenCase's <execution><constants> name
GENCASE_CONSTANT_NAMES = {"h": "h", "B": "b", "mass_bound": "massbound",
                          "mass_fluid": "massfluid", "dp": "dp", "gamma": "gamma",
                          "rho0": "rhop0", "cflnumber": "cflnumber", "gravity": "gravity"}


@dataclass
class MkBlock:
    """One block of particles with the same mk, contiguous in idp order.
    ``mkbound``/``mkfluid`` is the number the XML used (-1 where not applicable)."""

    mk: int
    type: int
    begin: int
    count: int
    mkbound: int = -1
    mkfluid: int = -1


@dataclass
class CaseData:
    """Everything the solver needs from a case, read without re-parsing the XML.

    particles: the particle schema (pos (N,3) float64 m, vel (N,3) float32 m/s, rho (N,)
    float32 kg/m^3, idp (N,) uint32, mk (N,) uint16, type (N,) uint8), sorted by idp.
    constants: resolved constants in SI units (see module docstring).
    parameters: ``<execution><parameters>`` key -> value after defaults.
    mk_blocks: the blocks in idp order.
    blocks: parsed XML blocks by name (inout, motion, initials, floatings, gauges, ...).
    folder: the folder the case file was read from: data files named in the blocks (motion
    and acceleration time series) are looked for there, as DualSPHysics looks for them in
    the folder of the case it runs ("" for a case not read from a file: the working folder).
    """

    name: str
    particles: dict
    constants: dict
    parameters: dict = field(default_factory=dict)
    mk_blocks: list = field(default_factory=list)
    blocks: dict = field(default_factory=dict)
    folder: str = ""

    @property
    def dim(self) -> int:
        return int(self.constants["dim"])


def write_case(path, case: CaseData):
    """Write ``case`` atomically to ``path``."""
    particles = conform(case.particles, PARTICLE_FIELDS, REQUIRED_FIELDS, what=str(path))
    with atomic_h5(path, CASE_FORMAT) as f:
        g = f.create_group("particles")
        for name, arr in particles.items():
            g.create_dataset(name, data=arr)
        c = f.create_group("case")
        write_attrs(c, dict(case.constants, name=case.name))
        write_attrs(c.create_group("parameters"), case.parameters)
        for name, node in case.blocks.items():
            write_xml_tree(c, name, node)
        table = np.array([(b.mk, b.mkbound, b.mkfluid, b.type, b.begin, b.count)
                          for b in case.mk_blocks], dtype=MK_DTYPE)
        f.create_dataset("mk", data=table)
        gc = f.create_group("constants")
        for ours, theirs in GENCASE_CONSTANT_NAMES.items():
            if ours in case.constants:
                gc.attrs[theirs] = case.constants[ours]
        gc.attrs["data2d"] = int(case.constants.get("dim", 3)) == 2


def open_checked(path, expected_format: str, what: str):
    """Open an HDF5 file of ours for reading, or raise InputError naming the file."""
    path = os.fspath(path)
    if not os.path.exists(path):
        raise InputError(f"{what} not found", file=path,
                         valid=f"give the path of an existing {what}")
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise InputError(f"not a readable HDF5 {what} ({exc})", file=path,
                         valid="the file may be truncated; rewrite it") from None
    fmt = f.attrs.get(FORMAT_ATTR)
    fmt = fmt.decode() if isinstance(fmt, bytes) else fmt
    if fmt != expected_format:
        f.close()
        raise InputError(f"not a FlumeSPH {what} (format {fmt!r})", file=path,
                         valid=f"expected an HDF5 file with {FORMAT_ATTR}={expected_format!r}")
    return f


def read_case(path) -> CaseData:
    """Read a case file written by :func:`write_case`."""
    with open_checked(path, CASE_FORMAT, "case file") as f:
        try:
            particles = {name: f["particles"][name][()] for name in f["particles"]}
            constants = read_attrs(f["case"])
            name = constants.pop("name")
            parameters = read_attrs(f["case"]["parameters"])
            blocks = {k: read_xml_tree(f["case"][k]) for k in f["case"]
                      if k != "parameters"}
            mk_blocks = [MkBlock(mk=int(r["mk"]), type=int(r["type"]), begin=int(r["begin"]),
                                 count=int(r["count"]), mkbound=int(r["mkbound"]),
                                 mkfluid=int(r["mkfluid"])) for r in f["mk"][()]]
        except (KeyError, OSError) as exc:
            raise InputError(f"case file is incomplete ({exc})", file=os.fspath(path),
                             valid="run gencase again to rewrite it") from None
    return CaseData(name=name, particles=particles, constants=constants,
                    parameters=parameters, mk_blocks=mk_blocks, blocks=blocks,
                    folder=os.path.dirname(os.path.abspath(os.fspath(path))))


def find_case(outdir, name: str | None = None) -> str:
    """The case file in ``outdir``: ``<name>.h5``, or the only case file there."""
    outdir = os.fspath(outdir)
    if name:
        path = os.path.join(outdir, name + ".h5")
        if not os.path.exists(path):
            raise InputError(f"no case file {name}.h5", file=outdir,
                             valid="run gencase CASE.xml OUTDIR first or give --name")
        return path
    found = []
    if os.path.isdir(outdir):
        for entry in sorted(os.listdir(outdir)):
            if entry.endswith(".h5"):
                with h5py.File(os.path.join(outdir, entry), "r") as f:
                    if f.attrs.get(FORMAT_ATTR) in (CASE_FORMAT, CASE_FORMAT.encode()):
                        found.append(os.path.join(outdir, entry))
    if len(found) != 1:
        what = "no case file" if not found else f"{len(found)} case files"
        raise InputError(f"{what} in the folder", file=outdir,
                         valid="run gencase CASE.xml OUTDIR first, or pick one with --name")
    return found[0]


__all__ = ["CaseData", "MkBlock", "XmlNode", "write_case", "read_case", "find_case",
           "open_checked", "CASE_FORMAT"]
