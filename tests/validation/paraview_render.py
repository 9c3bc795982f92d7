# Run by pvbatch (tests/validation/paraview_frames.sh, docs/howto-paraview.md): opens a collision
# run's collision.pvd as a new user would, draws the monomers as spheres coloured by the energy
# each has dissipated so far (dis_total_J, log scale) and the contacts as lines coloured by their
# state (grey elastic, green new, blue rolling, red sliding, orange twisting), steps through the
# snapshots and saves FRAMES evenly spaced frames as PNG.
#   pvbatch paraview_render.py RUN_DIR OUT_DIR FRAMES
import os
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, Glyph, PVDReader, Render,
                             SaveScreenshot, Show, Threshold)

run, out, frames = sys.argv[1], sys.argv[2], int(sys.argv[3])
reader = PVDReader(FileName=os.path.join(run, "collision.pvd"))
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
if len(times) < frames:
    sys.exit(f"{run}: {len(times)} snapshots, fewer than the {frames} frames asked for")

# One camera for every frame: the two bodies at the start, seen along -z (fragments that fly off
# leave the picture).
reader.UpdatePipeline(times[0])
b = reader.GetDataInformation().GetBounds()
lo, hi = [b[0], b[2], b[4]], [b[1], b[3], b[5]]
reader.UpdatePipeline(times[-1])
top = reader.PointData["dis_total_J"].GetRange()[1]

view = CreateView("RenderView")
view.ViewSize = [480, 320]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
spheres = Glyph(Input=reader, GlyphType="Sphere")
spheres.OrientationArray = ["POINTS", "No orientation array"]
spheres.ScaleArray = ["POINTS", "radius"]
spheres.ScaleFactor = 1.2  # the glyph's unit sphere has diameter 1: spheres of 0.6 r1, the contacts show between
spheres.GlyphMode = "All Points"
shown = Show(spheres, view)
ColorBy(shown, ("POINTS", "dis_total_J"))
# Log colours from a thousandth of the most any monomer dissipated; grey: less (most of them: none).
lut = GetColorTransferFunction("dis_total_J")
lut.ApplyPreset("Turbo", True)
lut.AutomaticRescaleRangeMode = "Never"
top = top if top > 0 else 1.0
lut.RescaleTransferFunction(1e-3 * top, top)
lut.UseLogScale = 1
lut.UseBelowRangeColor = 1
lut.BelowRangeColor = [0.82, 0.82, 0.82]
lut.NanColor = [0.82, 0.82, 0.82]  # log scale: a monomer that dissipated nothing

contacts = Threshold(Input=reader)
contacts.Scalars = ["CELLS", "contact_state"]
contacts.LowerThreshold = 0  # the monomers' vertex cells are -1
contacts.UpperThreshold = 4
lines = Show(contacts, view)
ColorBy(lines, ("CELLS", "contact_state"))
lines.LineWidth = 3.0
states = GetColorTransferFunction("contact_state")
states.InterpretValuesAsCategories = 1
states.Annotations = ["0", "elastic", "1", "new", "2", "rolling", "3", "sliding", "4", "twisting"]
states.IndexedColors = [0.45, 0.45, 0.45, 0.1, 0.65, 0.2, 0.15, 0.35, 0.9, 0.9, 0.1, 0.1, 1.0, 0.6, 0.0]

# The camera after a first render, which resets it to the data shown.
Render(view)
centre = [(lo[k] + hi[k]) / 2 for k in range(3)]
half = 0.55 * max((hi[0] - lo[0]) / 1.5, hi[1] - lo[1])  # half the height; the width is 1.5 of it
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0], centre[1], centre[2] + 10 * half]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = half

os.makedirs(out, exist_ok=True)
for k in range(frames):
    t = times[round(k * (len(times) - 1) / (frames - 1))]
    view.ViewTime = t
    Render(view)
    SaveScreenshot(os.path.join(out, f"frame_{k}.png"), view, ImageResolution=[480, 320])
    print(f"frame {k}: t = {t:.4e} s")
