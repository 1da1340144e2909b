"""Reading triangle meshes (STL binary/ASCII, PLY and VTK unstructured grids through meshio,
VTK PolyData, legacy .vtk and XML .vtp, and multiblock .vtm through VTK) for
drawfilestl/ply/vtk/vtm."""

from __future__ import annotations

import os

import numpy as np

from sphsolver.errors import InputError


def _read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) >= 84:
        n = int(np.frombuffer(data[80:84], dtype="<u4")[0])
        if 84 + 50 * n == len(data):
            rec = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
            arr = np.frombuffer(data, dtype=rec, count=n, offset=84)
            return arr["v"].astype(np.float64)
    text = data.decode("latin-1")
    if "facet" not in text:
        raise ValueError("neither a binary STL nor an ASCII STL")
    vals = [ln.split()[1:4] for ln in text.splitlines() if ln.strip().startswith("vertex")]
    v = np.array(vals, dtype=np.float64)
    if len(v) % 3:
        raise ValueError("ASCII STL with a vertex count not a multiple of 3")
    return v.reshape(-1, 3, 3)


def _read_polydata(path):
    """Triangles of the polygons and triangle strips of a VTK PolyData file, XML (.vtp) or
    legacy (.vtk, ASCII or binary, as GenCase's own shape files and the DualSPHysics
    examples' hulls are), read with VTK (a dependency; imported only here): polygons
    fan-triangulated as meshio's polygons are, strips as their n - 2 triangles."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkObject
    vtkObject.GlobalWarningDisplayOff()     # a bad file is reported by the checks below
    if path.lower().endswith(".vtp"):
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        r = vtkXMLPolyDataReader()
    else:
        from vtkmodules.vtkIOLegacy import vtkPolyDataReader
        r = vtkPolyDataReader()
        r.SetFileName(path)
        if not r.IsFilePolyData():
            raise ValueError("not a VTK PolyData file")
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    if pd is None or pd.GetPoints() is None:
        raise ValueError("not a VTK PolyData file (or no points)")
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)[:, :3]
    idx = []
    for arr, strip in ((pd.GetPolys(), False), (pd.GetStrips(), True)):
        if arr is None or arr.GetNumberOfCells() == 0:
            continue
        off = vtk_to_numpy(arr.GetOffsetsArray()).astype(np.int64)
        con = vtk_to_numpy(arr.GetConnectivityArray()).astype(np.int64)
        for a, b in zip(off[:-1], off[1:]):
            c = con[a:b]
            if strip:
                idx += [c[j:j + 3] for j in range(len(c) - 2)]
            else:
                idx += [c[[0, j, j + 1]] for j in range(1, len(c) - 1)]
    if not idx:
        raise ValueError("no polygons in the PolyData")
    return pts[np.array(idx)]


def _is_legacy_polydata(path):
    with open(path, "rb") as f:
        head = f.read(1024)
    return head.startswith(b"# vtk DataFile") and b"POLYDATA" in head


def read_vtm(path, file=None, line=None):
    """The surfaces of a VTK multiblock file (.vtm): [(number, name, path)] of its
    <DataSet file=...> entries in document order (nested <Block>s flattened), number
    0, 1, ... in that order, name the DataSet's name attribute ('' if none), path
    relative to the .vtm's folder."""
    import xml.etree.ElementTree as ET
    if not os.path.exists(path):
        raise InputError(f"multiblock file '{path}' not found", file=file, line=line,
                         valid="give a path relative to the folder of the case XML")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise InputError(f"cannot read multiblock file '{path}' ({exc})", file=file,
                         line=line, valid="a VTK XML vtkMultiBlockDataSet (.vtm)") from None
    if root.get("type") != "vtkMultiBlockDataSet":
        raise InputError(f"'{path}' is not a VTK multiblock file (type "
                         f"'{root.get('type')}')", file=file, line=line,
                         valid='<VTKFile type="vtkMultiBlockDataSet"> (.vtm)')
    out = []
    base = os.path.dirname(path)
    for ds in root.iter("DataSet"):
        f = ds.get("file")
        if not f:
            continue
        out.append((len(out), ds.get("name", ""), os.path.join(base, f)))
    if not out:
        raise InputError(f"multiblock file '{path}' lists no <DataSet file=...>", file=file,
                         line=line, valid="a .vtm naming the surface files of its blocks")
    return out


def read_triangles(path, file=None, line=None):
    """Triangles (T,3,3) float64 of a mesh file; InputError when it cannot be read."""
    if not os.path.exists(path):
        raise InputError(f"mesh file '{path}' not found", file=file, line=line,
                         valid="give a path relative to the folder of the case XML")
    try:
        if path.lower().endswith(".stl"):
            tris = _read_stl(path)
        elif path.lower().endswith(".vtp") or _is_legacy_polydata(path):
            tris = _read_polydata(path)
        else:
            import meshio
            m = meshio.read(path)
            cells = []
            for block in m.cells:
                c = block.data
                if block.type == "triangle":
                    cells.append(c)
                elif block.type in ("quad", "polygon") or c.shape[1] > 3:
                    for j in range(1, c.shape[1] - 1):
                        cells.append(c[:, [0, j, j + 1]])
            if not cells:
                raise ValueError("no triangles or polygons in the mesh")
            idx = np.vstack(cells)
            tris = np.asarray(m.points, dtype=np.float64)[:, :3][idx]
    except InputError:
        raise
    except Exception as exc:  # noqa: BLE001 - any reader failure is bad input
        raise InputError(f"cannot read mesh file '{path}' ({exc})", file=file, line=line,
                         valid="a binary or ASCII STL, a VTK PolyData (.vtp), or a PLY/VTK "
                         "surface meshio reads") \
            from None
    if len(tris) == 0:
        raise InputError(f"mesh file '{path}' holds no triangle", file=file, line=line,
                         valid="a surface mesh with at least one triangle")
    return tris
