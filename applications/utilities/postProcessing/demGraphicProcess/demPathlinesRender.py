"""Draw demPathlines' per-species pathlines (postProcessing/demPathlines/pathlines_<sp>.vtk)
in the graphic process's layout (end view and side view, the vessel's outline), in the
colours of the reference's Fig. 4 (A3 violet, N3/N6 orange): pathlines.png with every
species and pathlines_<sp>.png per species. Logs, per line, its points and how many loops it
completes (the angle it sweeps about its own mean point in the end view, / 2 pi).

Usage: demGraphicProcess pathlines [--case DIR]   (after demPathlines; needs the case
       description postProcessing/demGraphics/frames/demGraphics.json of a run with graphics)
"""
import argparse
import json
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from demGraphicsRender import VIEWS, Renderer

FIG4_COLOURS = {"A3": (0.55, 0.2, 0.8), "N3": (1.0, 0.55, 0.0), "N6": (1.0, 0.55, 0.0)}


def readLines(path):
    r = vtk.vtkPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def loops(poly, axis):
    """Points and loops (about the line's mean point, in the end view) of each line."""
    up, side = VIEWS[axis]
    pts = numpy_support.vtk_to_numpy(poly.GetPoints().GetData()) if poly.GetPoints() else None
    out = []
    lines = poly.GetLines()
    lines.InitTraversal()
    ids = vtk.vtkIdList()
    while lines.GetNextCell(ids):
        k = [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
        p = pts[k][:, [side, up]]
        c = p.mean(axis=0)
        a = np.unwrap(np.arctan2(p[:, 1] - c[1], p[:, 0] - c[0]))
        out.append((len(k), abs(a[-1] - a[0]) / (2 * np.pi)))
    return out


def main():
    ap = argparse.ArgumentParser(description="PNGs of demPathlines' pathlines")
    ap.add_argument("--case", default=".")
    ap.add_argument("--title", default=None)
    args = ap.parse_args()
    case = os.path.abspath(args.case)
    folder = os.path.join(case, "postProcessing", "demPathlines")
    descFile = os.path.join(case, "postProcessing", "demGraphics", "frames", "demGraphics.json")
    if not os.path.isfile(descFile):
        print("ERROR: no %s (run the solver with a 'graphics' entry)" % descFile)
        return 1
    desc = json.load(open(descFile))
    title = args.title or desc.get("case", "")
    species = [s["name"] for s in desc["species"]]
    lines = {}
    for sp in species:
        path = os.path.join(folder, "pathlines_%s.vtk" % sp)
        if os.path.isfile(path):
            poly = readLines(path)
            if poly.GetNumberOfLines():
                lines[sp] = poly
    if not lines:
        print("ERROR: no pathlines in %s (run demPathlines first)" % folder)
        return 1
    for sp, poly in lines.items():
        l = loops(poly, desc.get("axis", "z"))
        print("%s: %d lines; points and loops per line: %s" % (
            sp, len(l), ", ".join("%d/%.2f" % x for x in sorted(l, reverse=True))))

    for name, shown in [("pathlines", list(lines))] + [("pathlines_" + s, [s]) for s in lines]:
        r = Renderer(dict(desc, species=[]), title=title)
        r.title.SetInput("%s    pathlines of the time- and cell-averaged particle velocities: %s"
                         % (title, ", ".join(shown)))
        for sp in shown:
            tube = vtk.vtkTubeFilter()
            tube.SetInputData(lines[sp])
            tube.SetRadius(0.25e-3)
            tube.SetNumberOfSides(8)
            for view in r.views:
                m = vtk.vtkPolyDataMapper()
                m.SetInputConnection(tube.GetOutputPort())
                m.ScalarVisibilityOff()
                a = vtk.vtkActor()
                a.SetMapper(m)
                a.GetProperty().SetColor(*FIG4_COLOURS.get(sp, (0.2, 0.2, 0.2)))
                view.AddActor(a)
        r.window.Render()
        r.toImage.Modified()
        out = os.path.join(folder, name + ".png")
        r.png.SetFileName(out)
        r.png.Write()
        print("wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
