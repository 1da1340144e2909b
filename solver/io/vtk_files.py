"""VTK files of the tools (ParaView output): a VTK dataset written as XML PolyData
(``.vtp``), XML unstructured grid (``.vtu``) or legacy VTK 4.2 (``.vtk``, the version most
readers, meshio among them, know), binary in all three.  VTK is imported only here and only
when a file is written."""

from __future__ import annotations

from ..errors import RunFailure


def write_vtk_dataset(path: str, dataset, kind: str = "vtp") -> str:
    """Write ``dataset`` (vtkPolyData for ``vtp``, vtkUnstructuredGrid for ``vtu`` and
    ``vtk``) to ``path``; a failed write is a RunFailure naming the file."""
    import vtk
    if kind == "vtu":
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetDataModeToBinary()
    elif kind == "vtp":
        writer = vtk.vtkXMLPolyDataWriter()
        writer.SetDataModeToBinary()
    elif kind == "vtk":
        writer = vtk.vtkUnstructuredGridWriter()
        writer.SetFileTypeToBinary()
        writer.SetFileVersion(42)
    else:
        raise ValueError(f"VTK file kind {kind!r}: vtp, vtu or vtk")
    writer.SetFileName(path)
    writer.SetInputData(dataset)
    if not writer.Write():
        raise RunFailure(f"VTK could not write {path}")
    return path
