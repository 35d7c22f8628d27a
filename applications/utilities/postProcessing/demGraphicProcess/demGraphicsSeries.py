"""The binary VTK series for ParaView: one .vtp per frame (raw appended binary,
all pieces of the frame in one file) and a .pvd collection listing them with
their times, rewritten atomically after every frame.
"""
import os

import numpy as np
import vtk
from vtk.util import numpy_support


def _array(a, name):
    v = numpy_support.numpy_to_vtk(np.ascontiguousarray(a), deep=1)
    v.SetName(name)
    return v


def framePolyData(frame):
    """The particles of a frame as vtkPolyData: one vertex per particle and its fields."""
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(_array(frame.position, "position"))
    poly.SetPoints(pts)
    n = frame.nParticles
    cells = vtk.vtkCellArray()
    conn = np.empty(2 * n, dtype=np.int64)
    conn[0::2], conn[1::2] = 1, np.arange(n)
    cells.SetCells(n, numpy_support.numpy_to_vtkIdTypeArray(conn, deep=1))
    poly.SetVerts(cells)
    pd = poly.GetPointData()
    for name in ("d", "U", "omega", "speciesId", "origId", "origProcId"):
        pd.AddArray(_array(getattr(frame, name), name))
    time = vtk.vtkDoubleArray()
    time.SetName("TimeValue")
    time.InsertNextValue(frame.time)
    poly.GetFieldData().AddArray(time)
    return poly


class Series:
    def __init__(self, folder, stem):
        self.folder, self.stem = folder, stem
        os.makedirs(folder, exist_ok=True)
        self.entries = {}       # index -> (time, file)
        self.writer = vtk.vtkXMLPolyDataWriter()
        self.writer.SetDataModeToAppended()
        self.writer.EncodeAppendedDataOff()     # raw binary

    def fileOf(self, index):
        return "%s_%08d.vtp" % (self.stem, index)

    def add(self, frame):
        name = self.fileOf(frame.index)
        tmp = os.path.join(self.folder, "." + name + ".tmp")
        self.writer.SetFileName(tmp)
        self.writer.SetInputData(framePolyData(frame))
        if not self.writer.Write():
            raise IOError("cannot write %s" % tmp)
        os.replace(tmp, os.path.join(self.folder, name))
        self.entries[frame.index] = (frame.time, name)
        self.writeCollection()

    def forget(self, index):
        """Drop a frame of an earlier run that a restart replaces."""
        if self.entries.pop(index, None):
            try:
                os.remove(os.path.join(self.folder, self.fileOf(index)))
            except FileNotFoundError:
                pass

    def writeCollection(self):
        path = os.path.join(self.folder, self.stem + ".pvd")
        with open(path + ".tmp", "w") as f:
            f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="1.0"'
                    ' byte_order="LittleEndian">\n<Collection>\n')
            for index in sorted(self.entries):
                t, name = self.entries[index]
                f.write('<DataSet timestep="%.12g" group="" part="0" file="%s"/>\n' % (t, name))
            f.write("</Collection>\n</VTKFile>\n")
        os.replace(path + ".tmp", path)
