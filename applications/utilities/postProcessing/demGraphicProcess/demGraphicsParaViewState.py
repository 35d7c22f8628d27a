"""Write a ParaView state file for a graphic process's VTK series, so that
`paraview --state=postProcessing/demGraphics/demCloud.pvsm` opens a ready view: the series
(.pvd) as spheres of their diameters, coloured by species with the graphic process's colours
and the species names as categories, the camera on the end view.

Usage (ParaView's Python; the graphic process calls it at the end of a run):
    python3 demGraphicsParaViewState.py <demGraphics folder>
"""
import json
import os
import sys

from demGraphicsRender import VIEWS, speciesColours


def main(folder):
    from paraview import simple as pv

    desc = json.load(open(os.path.join(folder, "frames", "demGraphics.json")))
    pvd = os.path.join(os.path.abspath(folder), "vtk", desc["cloud"] + ".pvd")
    reader = pv.PVDReader(registrationName=desc["cloud"] + ".pvd", FileName=pvd)
    glyph = pv.Glyph(registrationName="particles", Input=reader, GlyphType="Sphere")
    glyph.OrientationArray = ["POINTS", "No orientation array"]
    glyph.ScaleArray = ["POINTS", "d"]
    glyph.ScaleFactor = 1.0
    glyph.GlyphMode = "All Points"
    glyph.GlyphType.Radius = 0.5
    glyph.GlyphType.ThetaResolution = 16
    glyph.GlyphType.PhiResolution = 12

    view = pv.GetActiveViewOrCreate("RenderView")
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    shown = pv.Show(glyph, view)
    pv.ColorBy(shown, ("POINTS", "speciesId"))
    lut = pv.GetColorTransferFunction("speciesId")
    lut.InterpretValuesAsCategories = 1
    names = [s["name"] for s in desc["species"]]
    lut.Annotations = [str(x) for i, n in enumerate(names) for x in (i, n)]
    lut.IndexedColors = [c for rgb in speciesColours(desc) for c in rgb]
    shown.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = "species", ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]

    lo, hi = desc["boundsMin"], desc["boundsMax"]
    axis = "xyz".index(desc.get("axis", "z"))
    up = [0.0, 0.0, 0.0]
    up[VIEWS[desc.get("axis", "z")][0]] = 1.0
    centre = [0.5 * (lo[i] + hi[i]) for i in range(3)]
    size = max(hi[i] - lo[i] for i in range(3))
    position = list(centre)
    position[axis] += 3 * size
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = position, centre, up
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.55 * max(hi[i] - lo[i] for i in range(3) if i != axis)

    state = os.path.join(folder, desc["cloud"] + ".pvsm")
    pv.SaveState(state + ".tmp")
    os.replace(state + ".tmp", state)
    print(state)


if __name__ == "__main__":
    main(sys.argv[1])
