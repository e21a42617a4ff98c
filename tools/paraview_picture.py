"""A ParaView picture of a converted SPH3D run (run with ParaView's pvbatch):

    xvfb-run -a pvbatch tools/paraview_picture.py RUN.pvd OUT.png [--time T] [--stl SOLID.stl] [--radius R]

The fluid particles of the frame nearest T (default: the last) drawn as
Point Gaussian splats of radius R (default 0.01 m) coloured by the speed, with
an STL solid drawn grey. Made for docs/scene.md's picture (examples/scene).
Needs Debian's paraview (not installed by make: only this picture uses it).
"""

import argparse

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
                             GetScalarBar, PVDReader, Render, SaveScreenshot, Show, STLReader)

ap = argparse.ArgumentParser()
ap.add_argument("pvd")
ap.add_argument("png")
ap.add_argument("--time", type=float, default=None)
ap.add_argument("--stl", default=None)
ap.add_argument("--radius", type=float, default=0.01)
a = ap.parse_args()

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 700]
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
view.OrientationAxesVisibility = 0
run = PVDReader(FileName=a.pvd)
run.UpdatePipelineInformation()
times = list(run.TimestepValues) if run.TimestepValues else [0.0]
t = times[-1] if a.time is None else min(times, key=lambda s: abs(s - a.time))
scene = GetAnimationScene()
scene.AnimationTime = t
d = Show(run, view)
d.SetRepresentationType("Point Gaussian")
d.GaussianRadius = a.radius
ColorBy(d, ("POINTS", "velocity", "Magnitude"))
lut = GetColorTransferFunction("velocity")
lut.ApplyPreset("Cool to Warm", True)
lut.RescaleTransferFunction(0.0, 3.0)
d.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title, bar.ComponentTitle = "speed", "(m/s)"
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
if a.stl:
    s = Show(STLReader(FileNames=[a.stl]), view)
    ColorBy(s, None)
    s.AmbientColor = s.DiffuseColor = [0.55, 0.55, 0.55]
view.CameraPosition = [1.35, -0.75, 0.8]
view.CameraFocalPoint = [0.5, 0.25, 0.12]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ViewTime = t
Render(view)
SaveScreenshot(a.png, view, ImageResolution=[1200, 700])
print("wrote %s at t = %g s" % (a.png, t))
