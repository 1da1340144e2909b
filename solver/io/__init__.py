"""Case and part files (HDF5) and the readers every FlumeSPH tool uses.

Typical use::

    from sphsolver.io import read_part, list_parts
    for path in list_parts("out"):
        arrays, attrs = read_part(path)     # arrays["pos"] (N,3) float64 m, attrs["time"] s
"""

from .case import CASE_FORMAT, CaseData, MkBlock, find_case, read_case, write_case
from .hdf5 import XmlNode
from .part import (PART_FORMAT, data_dir, list_parts, part_index, part_name, read_excluded,
                   read_part, write_part)
from .particles import (EXCLUDED_FIELDS, EXCLUSION_REASONS, PARTICLE_FIELDS, TYPE_BUFFER,
                        TYPE_FIXED, TYPE_FLOATING, TYPE_FLUID, TYPE_MOVING, TYPE_NAMES,
                        empty_excluded)
from .pvd import write_pvd
from .vtk_files import write_vtk_dataset
from .xdmf import write_xdmf

__all__ = ["CASE_FORMAT", "CaseData", "MkBlock", "find_case", "read_case", "write_case",
           "XmlNode", "PART_FORMAT", "data_dir", "list_parts", "part_index", "part_name",
           "read_excluded", "read_part", "write_part", "EXCLUDED_FIELDS", "EXCLUSION_REASONS",
           "PARTICLE_FIELDS", "TYPE_BUFFER", "TYPE_FIXED", "TYPE_FLOATING", "TYPE_FLUID",
           "TYPE_MOVING", "TYPE_NAMES", "empty_excluded", "write_pvd", "write_vtk_dataset", "write_xdmf"]
