# Run by pvbatch (tests/validation/paraview_frames.sh, docs/howto-paraview.md): opens a collision
# run's collision.pvd as a new user would, draws the monomers as spheres coloured by the energy
# each has dissipated so far (dis_total_J) and the contacts as lines coloured by their state,
# steps through the snapshots and saves FRAMES evenly spaced frames as PNG.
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

# One camera for every frame: the union of the snapshots' bounds, seen along -z.
lo, hi = [float("inf")] * 3, [float("-inf")] * 3
for t in times:
    reader.UpdatePipeline(t)
    b = reader.GetDataInformation().GetBounds()
    lo = [min(lo[k], b[2 * k]) for k in range(3)]
    hi = [max(hi[k], b[2 * k + 1]) for k in range(3)]
reader.UpdatePipeline(times[-1])
top = reader.PointData["dis_total_J"].GetRange()[1]

view = CreateView("RenderView")
view.ViewSize = [480, 320]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
centre = [(lo[k] + hi[k]) / 2 for k in range(3)]
extent = max(hi[0] - lo[0], (hi[1] - lo[1]) * 1.5)
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0], centre[1], centre[2] + 4 * extent]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.55 * extent / 1.5

spheres = Glyph(Input=reader, GlyphType="Sphere")
spheres.OrientationArray = ["POINTS", "No orientation array"]
spheres.ScaleArray = ["POINTS", "radius"]
spheres.ScaleFactor = 2.0  # the glyph's unit sphere has diameter 1
spheres.GlyphMode = "All Points"
shown = Show(spheres, view)
ColorBy(shown, ("POINTS", "dis_total_J"))
lut = GetColorTransferFunction("dis_total_J")
lut.ApplyPreset("Inferno (matplotlib)", True)
lut.RescaleTransferFunction(0.0, top if top > 0 else 1.0)
lut.AutomaticRescaleRangeMode = "Never"

contacts = Threshold(Input=reader)
contacts.Scalars = ["CELLS", "contact_state"]
contacts.LowerThreshold = 0  # the monomers' vertex cells are -1
contacts.UpperThreshold = 10
lines = Show(contacts, view)
ColorBy(lines, ("CELLS", "contact_state"))
lines.LineWidth = 2.0
GetColorTransferFunction("contact_state").RescaleTransferFunction(0.0, 4.0)

os.makedirs(out, exist_ok=True)
for k in range(frames):
    t = times[round(k * (len(times) - 1) / (frames - 1))]
    view.ViewTime = t
    Render(view)
    SaveScreenshot(os.path.join(out, f"frame_{k}.png"), view, ImageResolution=[480, 320])
    print(f"frame {k}: t = {t:.4e} s")
