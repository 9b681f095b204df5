# SPDX-License-Identifier: GPL-3.0-or-later
# render.py FILE.h5 OUT.png [FRAME] (pvbatch, under an X server: render.sh runs it in Xvfb): a
# frame of an output file (the last by default) opened with ParaView's default reader from its
# .xmf side file, the particles drawn as spheres of their radius, coloured by species.
import os
import re
import subprocess
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar,
                             Glyph, OpenDataFile, SaveScreenshot, Show, UpdatePipeline)

h5 = os.path.abspath(sys.argv[1])
png = sys.argv[2]
base = h5[:-3] if h5.endswith(".h5") else h5
reader = OpenDataFile(base + ".xmf")
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
time = times[int(sys.argv[3]) if len(sys.argv) > 3 else -1]


def species_names():
    """The species' names in the order of their 1-based index (h5ls and h5dump read them)."""
    groups = subprocess.run(["h5ls", h5 + "/particles"], check=True, capture_output=True,
                            text=True).stdout.split()[::2]
    index = {}
    for g in groups:
        out = subprocess.run(["h5dump", "-y", "-d", "/particles/%s/species[0;;1;1]" % g, h5],
                             check=True, capture_output=True, text=True).stdout
        index[int(re.findall(r"DATA \{\s*([0-9]+)", out)[0])] = g
    return [index[k] for k in sorted(index)]


names = species_names()
view = CreateView("RenderView")
view.ViewSize = [1200, 900]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0  # ParaView 5.10 and later
except AttributeError:
    pass
view.ViewTime = time
spheres = Glyph(Input=reader, GlyphType="Sphere")
spheres.OrientationArray = ["POINTS", "No orientation array"]
spheres.ScaleArray = ["POINTS", "radius"]
spheres.ScaleFactor = 2.0  # the sphere glyph's diameter is 1: scaled by 2 r
spheres.GlyphMode = "All Points"
spheres.GlyphType.ThetaResolution = 16
spheres.GlyphType.PhiResolution = 16
UpdatePipeline(time=time, proxy=spheres)
shown = Show(spheres, view)
ColorBy(shown, ("POINTS", "species"))
lut = GetColorTransferFunction("species")
lut.InterpretValuesAsCategories = 1
lut.Annotations = sum(([str(k + 1), n] for k, n in enumerate(names)), [])
lut.IndexedColors = [0.80, 0.15, 0.15, 0.15, 0.35, 0.85, 0.2, 0.6, 0.2, 0.9, 0.6, 0.1]
shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)  # the legend names the species
bar.Title = "species"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.TitleFontSize = bar.LabelFontSize = 20
view.CameraPosition = [0.5, -1.3, 0.9]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
view.GetActiveCamera().Dolly(1.3)  # the layer fills the picture, not a third of it
view.CameraParallelProjection = 0
SaveScreenshot(png, view, ImageResolution=[1200, 900])
print("wrote %s (t = %g s)" % (png, time))
