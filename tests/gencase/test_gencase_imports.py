"""What gencase loads: numpy, h5py (the case file is HDF5) and its own modules, never the
solver's Warp kernels nor the large optional libraries (VTK, meshio, lxml, matplotlib,
SciPy), which would add their import time to every case; VTK is for the cases that read a
.vtp/.vtm mesh and is imported only there (gencase/meshes.py).  Checked in a fresh
interpreter, on import and after whole cases."""

import json
import os
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                        "dualsphysics", "examples")
HEAVY = {"warp", "vtk", "vtkmodules", "meshio", "lxml", "matplotlib", "scipy"}


def loaded_after(code, cwd):
    """Top-level names of the modules a fresh interpreter holds after running ``code``."""
    script = code + "\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", script], cwd=cwd, capture_output=True,
                         text=True, check=True)
    return {name.split(".")[0] for name in json.loads(out.stdout.splitlines()[-1])}


def test_import_loads_no_heavy_module(tmp_path):
    mods = loaded_after("import gencase.cli", tmp_path)
    assert {"numpy", "h5py", "gencase", "sphsolver"} <= mods
    assert not mods & HEAVY


def test_cases_load_no_heavy_module(tmp_path):
    """An mDBC case (normals from <boundnormal_plane>) and a 3-D inlet with a CSV mesh of
    velocities, each built to the end."""
    cases = [os.path.join(EXAMPLES, "mdbc__02_Poiseuille", "CasePoiseuilleLR_Def.xml"),
             os.path.join(EXAMPLES, "inletmesh__01_Basic", "CaseJet3dMeshVel1_Def.xml")]
    runs = "\n".join(f"assert main([{c!r}, {str(tmp_path / str(k))!r}, '--quiet']) == 0"
                     for k, c in enumerate(cases))
    mods = loaded_after("from gencase.cli import main\n" + runs, tmp_path)
    assert all((tmp_path / str(k)).is_dir() for k in range(len(cases)))
    assert not mods & HEAVY
