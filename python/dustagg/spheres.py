"""Rendered views of monomers as lit spheres, with VTK's offscreen rendering (python3-vtk9).

Debian's VTK renders through an X server's OpenGL: where there is no display (a server, CI, a
batch job) the scenes are drawn in a child process under xvfb-run (Debian's xvfb, Mesa's
software OpenGL), all of a figure's scenes in one child. Each scene is a dict: points (N, 3),
rgb (N, 3) floats in [0, 1], radius (one value, same units as points), and optional view
("z": looking down -z with x to the right, the default, or "iso"), size (w, h) in pixels.
"""
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np


def _draw(scene):
    import vtk
    from vtk.util import numpy_support

    pts = np.ascontiguousarray(scene["points"], dtype=np.float64)
    rgb = np.ascontiguousarray(np.clip(np.asarray(scene["rgb"]) * 255, 0, 255).astype(np.uint8))
    w, h = scene.get("size", (700, 560))
    poly = vtk.vtkPolyData()
    vp = vtk.vtkPoints()
    vp.SetData(numpy_support.numpy_to_vtk(pts, deep=True))
    poly.SetPoints(vp)
    colours = numpy_support.numpy_to_vtk(rgb, deep=True, array_type=vtk.VTK_UNSIGNED_CHAR)
    colours.SetName("rgb")
    poly.GetPointData().SetScalars(colours)
    ball = vtk.vtkSphereSource()
    ball.SetRadius(float(scene["radius"]))
    # Software rendering (xvfb's Mesa) costs per triangle: a picture of 10^4 or more monomers draws
    # each a few pixels wide, where 8 x 6 facets look as round as 14 x 10 and take a third of them.
    many = len(pts) > 10000
    ball.SetThetaResolution(8 if many else 14)
    ball.SetPhiResolution(6 if many else 10)
    mapper = vtk.vtkGlyph3DMapper()
    mapper.SetInputData(poly)
    mapper.SetSourceConnection(ball.GetOutputPort())
    mapper.ScalingOff()
    mapper.SetColorModeToDirectScalars()
    mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    # Some ambient light so that the spheres' rims keep their colour (body or coordination).
    actor.GetProperty().SetAmbient(0.25)
    actor.GetProperty().SetDiffuse(0.8)
    actor.GetProperty().SetSpecular(0.25)
    actor.GetProperty().SetSpecularPower(20)
    ren = vtk.vtkRenderer()
    ren.AddActor(actor)
    ren.SetBackground(1, 1, 1)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(int(w), int(h))
    cam = ren.GetActiveCamera()
    c = pts.mean(axis=0)
    if scene.get("view", "z") == "iso":
        cam.SetPosition(*(c + np.array([0.55, -0.75, 0.9])))
        cam.SetViewUp(0, 0, 1)
    else:
        cam.SetPosition(*(c + np.array([0.0, 0.0, 1.0])))
        cam.SetViewUp(0, 1, 0)
    cam.SetFocalPoint(*c)
    ren.ResetCamera()
    cam.Zoom(float(scene.get("zoom", 1.45)))
    win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    img = grab.GetOutput()
    nx, ny, _ = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(ny, nx, -1)[::-1, :, :3]
    win.Finalize()
    return a.copy()


def render(scenes):
    """Images (h, w, 3) uint8, one per scene, drawn in this process when it has a display and in
    one child under xvfb-run otherwise."""
    if not scenes:
        return []
    if os.environ.get("DISPLAY"):
        return [_draw(s) for s in scenes]
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        raise RuntimeError("no display and no xvfb-run for VTK's offscreen rendering: apt-get install xvfb xauth")
    with tempfile.TemporaryDirectory(prefix="dustagg-vtk-") as tmp:
        job = os.path.join(tmp, "scenes.npz")
        out = os.path.join(tmp, "images.npz")
        flat = {}
        for k, s in enumerate(scenes):
            for key, value in s.items():
                flat[f"{k}:{key}"] = np.asarray(value)
        np.savez(job, **flat)
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in [os.path.dirname(os.path.dirname(
            os.path.abspath(__file__))), os.environ.get("PYTHONPATH", "")] if p))
        # xvfb-run can start its client before the X server accepts connections (VTK then aborts):
        # a transient failure, so the scenes are tried up to three times.
        for _attempt in range(3):
            r = subprocess.run([xvfb, "-a", "-s", "-screen 0 1600x1200x24", sys.executable, "-m", "dustagg.spheres", job, out],
                               env=env, capture_output=True, text=True)
            if r.returncode == 0 and os.path.exists(out):
                break
        if r.returncode != 0 or not os.path.exists(out):
            tail = (r.stderr or r.stdout).strip().splitlines()[-1:] or ["no output"]
            raise RuntimeError(f"VTK rendering under xvfb-run failed (exit {r.returncode}): {tail[0]}")
        with np.load(out) as images:
            return [images[f"{k}"] for k in range(len(scenes))]


def _child(job, out):
    with np.load(job) as z:
        scenes = {}
        for key in z.files:
            k, name = key.split(":", 1)
            v = z[key]
            scenes.setdefault(int(k), {})[name] = v.item() if v.ndim == 0 else (tuple(v) if name == "size" else v)
    images = [_draw(scenes[k]) for k in sorted(scenes)]
    np.savez(out, **{f"{k}": im for k, im in enumerate(images)})


if __name__ == "__main__":
    _child(sys.argv[1], sys.argv[2])
