"""Writers of ``partvtk``: VTK XML (.vtu/.vtp), legacy .vtk, CSV per part, one temporal
VTKHDF file (.vtkhdf) or one HDF5 file plus its XDMF (.xdmf); the ParaView .pvd series is
:func:`sphsolver.io.write_pvd`."""

from __future__ import annotations

import os

import h5py
import numpy as np

from sphsolver.errors import RunFailure
from sphsolver.io import write_vtk_dataset


def variable_arrays(arrays: dict, attrs: dict, names) -> dict:
    """name -> numpy array (N,) or (N,3) for each chosen variable of a (filtered) part."""
    out = {}
    ptype = arrays["type"]
    rho = arrays["rho"].astype(np.float32)
    for name in names:
        if name in ("idp", "vel", "rho", "type", "mk"):
            out[name] = arrays[name]
        elif name == "press":
            if "press" in arrays:
                out[name] = arrays["press"].astype(np.float32)
            else:   # Tait equation of state from the part's constants
                out[name] = (float(attrs["B"]) * ((rho / float(attrs["rho0"]))
                             ** float(attrs["gamma"]) - 1.0)).astype(np.float32)
        elif name in ("mass", "vol"):
            mass = np.where(ptype >= 3, float(attrs["mass_fluid"]),
                            float(attrs["mass_bound"])).astype(np.float32)
            out[name] = mass if name == "mass" else (mass / rho).astype(np.float32)
    return out


def _vtk_array(name, arr):
    from vtk.util import numpy_support
    arr = np.ascontiguousarray(arr)
    if arr.dtype == np.uint32:
        # numpy_support maps uint32 well; keep the dtype so ids survive unchanged
        pass
    v = numpy_support.numpy_to_vtk(arr, deep=True)
    v.SetName(name)
    return v


def make_dataset(pos: np.ndarray, data: dict, kind: str):
    """A vtkUnstructuredGrid (kind 'vtu', 'vtk') or vtkPolyData (kind 'vtp') of vertices."""
    import vtk
    from vtk.util import numpy_support
    n = pos.shape[0]
    points = vtk.vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(pos, dtype=np.float64),
                                              deep=True))
    cells = vtk.vtkCellArray()
    cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=np.int64), deep=True),
                  numpy_support.numpy_to_vtkIdTypeArray(np.arange(n, dtype=np.int64), deep=True))
    if kind in ("vtu", "vtk"):
        ds = vtk.vtkUnstructuredGrid()
        ds.SetPoints(points)
        ds.SetCells(vtk.VTK_VERTEX, cells)
    else:
        ds = vtk.vtkPolyData()
        ds.SetPoints(points)
        ds.SetVerts(cells)
    for name, arr in data.items():
        ds.GetPointData().AddArray(_vtk_array(name, arr))
    return ds


def write_vtk_file(path: str, pos: np.ndarray, data: dict, kind: str):
    if kind == "vtk":   # legacy readers (meshio) lack unsigned_short: mk as int32, same values
        data = {k: (v.astype(np.int32) if v.dtype == np.uint16 else v) for k, v in data.items()}
    # legacy files hold an unstructured grid of vertices (meshio and ParaView read it)
    write_vtk_dataset(path, make_dataset(pos, data, kind), kind)


def write_csv_file(path: str, pos: np.ndarray, data: dict):
    cols = [pos[:, 0], pos[:, 1], pos[:, 2]]
    head = ["x", "y", "z"]
    for name, arr in data.items():
        if arr.ndim == 2:
            for c in range(arr.shape[1]):
                cols.append(arr[:, c])
                head.append(f"{name}.{'xyz'[c]}")
        else:
            cols.append(arr)
            head.append(name)
    with open(path, "w") as fh:
        fh.write(",".join(head) + "\n")
        table = np.column_stack([np.asarray(c, dtype=np.float64) for c in cols]) if cols[0].size \
            else np.zeros((0, len(cols)))
        np.savetxt(fh, table, delimiter=",", fmt="%.10g")


def write_vtkhdf(path: str, times, make):
    """One temporal VTKHDF file written by VTK's vtkHDFWriter: ``make(i)`` returns the
    vtkUnstructuredGrid of step ``i`` (times strictly increasing)."""
    import vtk
    from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
    sddp = vtk.vtkStreamingDemandDrivenPipeline
    times = [float(t) for t in times]
    if any(b <= a for a, b in zip(times, times[1:])):
        raise RunFailure("parts do not have strictly increasing times; VTKHDF needs them")

    class _Steps(VTKPythonAlgorithmBase):
        def __init__(self):
            super().__init__(nInputPorts=0, nOutputPorts=1, outputType="vtkUnstructuredGrid")

        def RequestInformation(self, request, in_info, out_info):
            info = out_info.GetInformationObject(0)
            info.Set(sddp.TIME_STEPS(), times, len(times))
            info.Set(sddp.TIME_RANGE(), [times[0], times[-1]], 2)
            return 1

        def RequestData(self, request, in_info, out_info):
            info = out_info.GetInformationObject(0)
            t = info.Get(sddp.UPDATE_TIME_STEP()) if info.Has(sddp.UPDATE_TIME_STEP()) \
                else times[0]
            i = int(np.argmin(np.abs(np.asarray(times) - t)))
            out = vtk.vtkUnstructuredGrid.GetData(out_info)
            out.ShallowCopy(make(i))
            return 1

    source = _Steps()
    tmp = path + f".{os.getpid()}.tmp.vtkhdf"
    w = vtk.vtkHDFWriter()
    w.SetInputConnection(source.GetOutputPort())
    w.SetFileName(tmp)
    w.SetWriteAllTimeSteps(True)
    w.SetCompressionLevel(4)
    w.Write()
    if not os.path.exists(tmp):
        raise RunFailure(f"VTK could not write {path}")
    os.replace(tmp, path)


_XDMF_TYPES = {np.dtype(np.float32): ("Float", 4), np.dtype(np.float64): ("Float", 8),
               np.dtype(np.uint32): ("UInt", 4), np.dtype(np.uint16): ("UInt", 2),
               np.dtype(np.uint8): ("UChar", 1), np.dtype(np.int32): ("Int", 4),
               np.dtype(np.int64): ("Int", 8)}


class XdmfSeries:
    """One HDF5 file (``/Part_NNNN/pos``, ``/Part_NNNN/<var>``) and an XDMF temporal
    collection of Polyvertex grids over it (ParaView: "XDMF Reader")."""

    def __init__(self, xdmf_path: str):
        self.xdmf_path = xdmf_path
        self.h5_path = os.path.splitext(xdmf_path)[0] + ".h5"
        self.tmp = self.h5_path + f".{os.getpid()}.tmp"
        self.f = h5py.File(self.tmp, "w")
        self.grids = []

    def add(self, name: str, time: float, pos: np.ndarray, data: dict):
        g = self.f.create_group(name)
        g.create_dataset("pos", data=np.asarray(pos, dtype=np.float64))
        n = pos.shape[0]
        h5name = os.path.basename(self.h5_path)
        lines = [f'      <Grid Name="{name}" GridType="Uniform">',
                 f'        <Time Value="{time:.9g}"/>',
                 f'        <Topology TopologyType="Polyvertex" NumberOfElements="{n}"/>',
                 '        <Geometry GeometryType="XYZ">',
                 f'          <DataItem Dimensions="{n} 3" NumberType="Float" Precision="8" '
                 f'Format="HDF">{h5name}:/{name}/pos</DataItem>',
                 '        </Geometry>']
        for var, arr in data.items():
            g.create_dataset(var, data=arr)
            ntype, prec = _XDMF_TYPES[np.dtype(arr.dtype)]
            kind = "Vector" if arr.ndim == 2 else "Scalar"
            dims = f"{n} {arr.shape[1]}" if arr.ndim == 2 else f"{n}"
            lines += [f'        <Attribute Name="{var}" AttributeType="{kind}" Center="Node">',
                      f'          <DataItem Dimensions="{dims}" NumberType="{ntype}" '
                      f'Precision="{prec}" Format="HDF">{h5name}:/{name}/{var}</DataItem>',
                      '        </Attribute>']
        lines.append('      </Grid>')
        self.grids.append("\n".join(lines))

    def close(self):
        self.f.close()
        os.replace(self.tmp, self.h5_path)
        text = ('<?xml version="1.0" ?>\n<Xdmf Version="3.0">\n  <Domain>\n'
                '    <Grid Name="parts" GridType="Collection" CollectionType="Temporal">\n'
                + "\n".join(self.grids) + '\n    </Grid>\n  </Domain>\n</Xdmf>\n')
        tmp = self.xdmf_path + f".{os.getpid()}.tmp"
        with open(tmp, "w") as fh:
            fh.write(text)
        os.replace(tmp, self.xdmf_path)
