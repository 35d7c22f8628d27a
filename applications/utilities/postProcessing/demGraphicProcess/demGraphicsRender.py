"""Drawing a frame with VTK, offscreen: the end view and the side view side by
side (the reference's Fig. 3 layout), particles as spheres of their diameter
coloured by species, the vessel's outline, the time stamp and, in coupled runs,
the liquid's speed on the slice plane behind the particles of the side view.

The scene is built once; each frame only replaces the data, so a frame costs
one render and one PNG encoding.
"""
import os

import numpy as np
import vtk
from vtk.util import numpy_support

# Reference colours: Fig. 3 (A3 blue, N3/N6 red), Fig. 5 (L green, S orange)
REFERENCE_COLOURS = {"A3": (0.1, 0.25, 0.9), "N3": (0.9, 0.15, 0.1),
                     "N6": (0.9, 0.15, 0.1), "L": (0.1, 0.65, 0.2),
                     "S": (1.0, 0.55, 0.0)}
PALETTE = [(0.1, 0.25, 0.9), (0.9, 0.15, 0.1), (0.1, 0.65, 0.2), (1.0, 0.55, 0.0),
           (0.55, 0.2, 0.7), (0.0, 0.6, 0.6)]

# axis of the end view -> (up, the axis the side view looks along)
VIEWS = {"z": (1, 0), "y": (2, 0), "x": (2, 1)}


def speciesColours(description):
    colours = []
    for i, s in enumerate(description["species"]):
        c = s.get("colour") or REFERENCE_COLOURS.get(s["name"]) or PALETTE[i % len(PALETTE)]
        colours.append(tuple(float(x) for x in c))
    return colours


def _unit(k):
    v = [0.0, 0.0, 0.0]
    v[k] = 1.0
    return v


def _outline(lo, hi, axis, cylinder, endView):
    """Polyline of the vessel's outline in one view (a circle or a rectangle)."""
    up, side = VIEWS[axis]
    a = "xyz".index(axis)
    centre = 0.5 * (np.array(lo) + np.array(hi))
    pts = vtk.vtkPoints()
    lines = vtk.vtkCellArray()
    if endView and cylinder:
        r = 0.5 * min(hi[up] - lo[up], hi[side] - lo[side])
        n = 96
        for i in range(n):
            p = centre.copy()
            p[up] += r * np.cos(2 * np.pi * i / n)
            p[side] += r * np.sin(2 * np.pi * i / n)
            p[a] = hi[a]
            pts.InsertNextPoint(p)
    else:
        h = side if endView else a       # the horizontal axis of the view
        for u, w in ((lo[h], lo[up]), (hi[h], lo[up]), (hi[h], hi[up]), (lo[h], hi[up])):
            p = centre.copy()
            p[h], p[up] = u, w
            if endView:
                p[a] = hi[a]
            else:
                p[side] = lo[side]
            pts.InsertNextPoint(p)
    n = pts.GetNumberOfPoints()
    lines.InsertNextCell(n + 1)
    for i in range(n + 1):
        lines.InsertCellPoint(i % n)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetLines(lines)
    return poly


class Renderer:
    def __init__(self, description, width=1280, height=560, title=None):
        self.d = description
        self.colours = np.array(speciesColours(description))
        self.axis = description.get("axis", "z")
        lo, hi = description["boundsMin"], description["boundsMax"]
        a = "xyz".index(self.axis)
        up, side = VIEWS[self.axis]
        cylinder = description.get("outline") == "cylinder"

        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(width, height)
        self.window.SetMultiSamples(0)

        # viewport widths in proportion to what each view shows
        endW, sideW = hi[side] - lo[side], hi[a] - lo[a]
        split = endW / (endW + sideW)
        self.points = vtk.vtkPolyData()
        self.slice = vtk.vtkPolyData()
        views = []
        for k, (x0, x1) in enumerate(((0.0, split), (split, 1.0))):
            r = vtk.vtkRenderer()
            r.SetViewport(x0, 0.07, x1, 0.88)
            r.SetBackground(1, 1, 1)
            self.window.AddRenderer(r)
            views.append(r)
        self.views = views

        sphere = vtk.vtkSphereSource()
        sphere.SetRadius(0.5)
        sphere.SetThetaResolution(12)
        sphere.SetPhiResolution(8)
        for r in views:
            m = vtk.vtkGlyph3DMapper()
            m.SetInputData(self.points)
            m.SetSourceConnection(sphere.GetOutputPort())
            m.SetScaleArray("d")
            m.SetScaleModeToScaleByMagnitude()
            m.SetScaleFactor(1.0)
            m.SetColorModeToDirectScalars()
            m.SetScalarModeToUsePointFieldData()
            m.SelectColorArray("colour")
            act = vtk.vtkActor()
            act.SetMapper(m)
            r.AddActor(act)

        # liquid speed on the slice plane, behind the particles of the side view
        self.sliceLut = vtk.vtkLookupTable()
        self.sliceLut.SetHueRange(0.6, 0.0)
        self.sliceLut.SetSaturationRange(0.6, 0.6)
        self.sliceLut.Build()
        tri = vtk.vtkDelaunay2D()
        tri.SetInputData(self.slice)
        tri.SetProjectionPlaneMode(2)       # best-fitting plane
        self.sliceMapper = vtk.vtkPolyDataMapper()
        self.sliceMapper.SetInputConnection(tri.GetOutputPort())
        self.sliceMapper.SetLookupTable(self.sliceLut)
        self.sliceMapper.SetScalarModeToUsePointFieldData()
        self.sliceMapper.SelectColorArray("magU")
        self.sliceActor = vtk.vtkActor()
        self.sliceActor.SetMapper(self.sliceMapper)
        self.sliceActor.GetProperty().SetOpacity(0.6)
        self.sliceActor.VisibilityOff()
        views[1].AddActor(self.sliceActor)
        self.sliceBar = vtk.vtkScalarBarActor()
        self.sliceBar.SetLookupTable(self.sliceLut)
        self.sliceBar.SetTitle("liquid speed [m/s]")
        self.sliceBar.SetOrientationToHorizontal()
        self.sliceBar.SetPosition(0.6, 0.1)
        self.sliceBar.SetWidth(0.38)
        self.sliceBar.SetHeight(0.85)
        self.sliceBar.SetNumberOfLabels(4)
        self.sliceBar.UnconstrainedFontSizeOn()
        self.sliceBar.SetBarRatio(0.3)
        self.sliceBar.SetTextPositionToPrecedeScalarBar()
        for t in (self.sliceBar.GetTitleTextProperty(), self.sliceBar.GetLabelTextProperty()):
            t.SetColor(0, 0, 0)
            t.ShadowOff()
            t.ItalicOff()
            t.BoldOff()
            t.SetFontSize(12)
        self.sliceBar.VisibilityOff()
        # a footer below the views: their names and the liquid's colour bar
        footer = vtk.vtkRenderer()
        footer.SetViewport(0.0, 0.0, 1.0, 0.07)
        footer.SetBackground(1, 1, 1)
        self.window.AddRenderer(footer)
        footer.AddActor2D(self.sliceBar)

        centre = [0.5 * (lo[i] + hi[i]) for i in range(3)]
        size = max(hi[i] - lo[i] for i in range(3))
        for k, r in enumerate(views):
            x0 = 0.0 if k == 0 else split
            ol = vtk.vtkPolyDataMapper()
            ol.SetInputData(_outline(lo, hi, self.axis, cylinder, k == 0))
            act = vtk.vtkActor()
            act.SetMapper(ol)
            act.GetProperty().SetColor(0.2, 0.2, 0.2)
            act.GetProperty().SetLineWidth(2)
            r.AddActor(act)

            look = a if k == 0 else side
            cam = r.GetActiveCamera()
            cam.ParallelProjectionOn()
            cam.SetFocalPoint(centre)
            pos = list(centre)
            # end view from the far end, side view from the low side
            pos[look] += (3 * size) * (1 if k == 0 else -1)
            cam.SetPosition(pos)
            cam.SetViewUp(_unit(up))
            hExtent = (hi[side] - lo[side]) if k == 0 else (hi[a] - lo[a])
            vExtent = hi[up] - lo[up]
            aspect = (split if k == 0 else 1 - split) * width / (0.81 * height)
            cam.SetParallelScale(0.54 * max(vExtent, hExtent / aspect))
            # fixed: the camera is 3 sizes away, the vessel within one size of its centre
            cam.SetClippingRange(size, 5 * size)
            label = vtk.vtkTextActor()
            label.SetInput("end view (along %s)" % self.axis if k == 0
                           else "side view (along %s)" % "xyz"[side])
            label.GetTextProperty().SetColor(0.3, 0.3, 0.3)
            label.GetTextProperty().SetFontSize(14)
            label.SetPosition(8 + x0 * width, 10)
            footer.AddActor2D(label)

        banner = vtk.vtkRenderer()
        banner.SetViewport(0.0, 0.88, 1.0, 1.0)
        banner.SetBackground(0.95, 0.95, 0.95)
        self.window.AddRenderer(banner)
        self.title = vtk.vtkTextActor()
        self.title.GetTextProperty().SetColor(0, 0, 0)
        self.title.GetTextProperty().SetFontSize(20)
        self.title.SetPosition(12, 18)
        banner.AddActor2D(self.title)
        self.legend = []
        for i, s in enumerate(description["species"]):
            t = vtk.vtkTextActor()
            t.GetTextProperty().SetColor(*self.colours[i])
            t.GetTextProperty().SetFontSize(20)
            t.GetTextProperty().BoldOn()
            banner.AddActor2D(t)
            self.legend.append((s["name"], t))
        self.caseTitle = title or description.get("case", "")
        self.toImage = vtk.vtkWindowToImageFilter()
        self.toImage.SetInput(self.window)
        self.toImage.ReadFrontBufferOff()
        self.toImage.ShouldRerenderOff()    # render() has just drawn it
        self.png = vtk.vtkPNGWriter()
        self.png.SetCompressionLevel(3)     # a third of the encoding time of 9, 10 % larger
        self.png.SetInputConnection(self.toImage.GetOutputPort())

    def _update(self, frame):
        pts = vtk.vtkPoints()
        pts.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(frame.position), deep=1))
        self.points.SetPoints(pts)
        pd = self.points.GetPointData()     # AddArray replaces by name
        d = numpy_support.numpy_to_vtk(np.ascontiguousarray(frame.d), deep=1)
        d.SetName("d")
        pd.AddArray(d)
        ids = np.clip(frame.speciesId, 0, len(self.colours) - 1)
        rgb = (255 * self.colours[ids]).astype(np.uint8) if len(ids) else \
            np.zeros((0, 3), np.uint8)
        c = numpy_support.numpy_to_vtk(rgb, deep=1)
        c.SetName("colour")
        pd.AddArray(c)
        self.points.Modified()

        if len(frame.sliceAlpha):
            sp = vtk.vtkPoints()
            # onto the plane (the cells' centres lie on both sides of it); cells on both
            # sides give twin centres there: one point each, their mean speed
            c = np.array(frame.sliceCentre)
            n = np.array(self.d.get("sliceNormal", [1.0, 0.0, 0.0]))
            c -= np.outer((c - c.mean(axis=0)) @ n, n)
            c, twin = np.unique(np.round(c, 7), axis=0, return_inverse=True)
            twin = twin.ravel()
            speed = np.bincount(twin, np.linalg.norm(frame.sliceU, axis=1)) / np.bincount(twin)
            sp.SetData(numpy_support.numpy_to_vtk(c, deep=1))
            self.slice.SetPoints(sp)
            mag = numpy_support.numpy_to_vtk(speed, deep=1)
            mag.SetName("magU")
            self.slice.GetPointData().AddArray(mag)
            self.slice.Modified()
            top = max(float(np.max(np.linalg.norm(frame.sliceU, axis=1))), 1e-6)
            self.sliceMapper.SetScalarRange(0, top)
            self.sliceLut.SetTableRange(0, top)
            self.sliceActor.VisibilityOn()
            self.sliceBar.VisibilityOn()
        else:
            self.sliceActor.VisibilityOff()
            self.sliceBar.VisibilityOff()

        self.title.SetInput("%s    t = %.4f s    (frame %d, DEM step %d, %d particles)"
                            % (self.caseTitle, frame.time, frame.index, frame.step,
                               frame.nParticles))
        # the species present, right-aligned (a case may define species it does not use)
        counts = np.bincount(frame.speciesId, minlength=len(self.legend))
        shown = [i for i in range(len(self.legend)) if counts[i]]
        width = self.window.GetSize()[0]
        for i, (name, t) in enumerate(self.legend):
            t.SetVisibility(i in shown)
            if i in shown:
                t.SetInput("%s: %d" % (name, counts[i]))
                t.SetPosition(width - 190 * (len(shown) - shown.index(i)), 18)

    def render(self, frame, path):
        """Draw the frame into the PNG file 'path' (written atomically)."""
        self._update(frame)
        self.window.Render()
        self.toImage.Modified()
        tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp.png")
        self.png.SetFileName(tmp)
        self.png.Write()
        os.replace(tmp, path)
