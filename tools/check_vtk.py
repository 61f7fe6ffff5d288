"""Open rdem's VTK series with ParaView's own readers and compare them with what the
simulation says they hold; then render the last frame to a PNG.

Run with ParaView's Python (tests/io/vtk/test_vtk_paraview.cpp does):
    pvpython tools/check_vtk.py EXPECTED.json
EXPECTED.json, written by the test from the Simulation:
    {"directory": ".../vtk", "png": ".../check.png", "relative_tolerance": 5.96e-08,
     "series": {"grains": [FRAME, ...], "contacts": [...], "boundary": [...]}}
    FRAME = {"time": t, "points": n, "cells": n, "cell_size": 3 | null,
             "bounds": [xmin, xmax, ymin, ymax, zmin, zmax] | null,
             "point_ranges" / "cell_ranges": {"name": [[min, max] per component]}}
Float32 values may differ from the simulation's doubles by the rounding to Float32, at most
relative_tolerance of their magnitude; integers and counts must match exactly.
Prints one line per check that failed and exits 1 if any did, else 0.
"""
import json
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
                             PVDReader, SaveScreenshot, Show, servermanager)


def main(expected_path):
    with open(expected_path) as f:
        expected = json.load(f)
    tolerance = expected["relative_tolerance"]
    failures = []

    def fail(message):
        failures.append(message)
        print("FAIL:", message)

    def close(actual, wanted):
        return abs(actual - wanted) <= tolerance * abs(wanted)

    readers = {}
    for series, frames in expected["series"].items():
        path = os.path.join(expected["directory"], series + ".pvd")
        reader = PVDReader(FileName=path)
        readers[series] = reader
        steps = reader.TimestepValues  # a plain number when the series has one frame
        times = list(steps) if hasattr(steps, "__len__") else [steps]
        if len(times) != len(frames):
            fail("%s: %d time steps in the .pvd, expected %d" % (series, len(times), len(frames)))
            continue
        for k, frame in enumerate(frames):
            where = "%s frame %d (t = %r)" % (series, k, frame["time"])
            if not close(times[k], frame["time"]):
                fail("%s: time %r in the .pvd" % (where, times[k]))
            reader.UpdatePipeline(frame["time"])
            info = reader.GetDataInformation()
            if info.GetNumberOfPoints() != frame["points"]:
                fail("%s: %d points, expected %d" % (where, info.GetNumberOfPoints(), frame["points"]))
            if info.GetNumberOfCells() != frame["cells"]:
                fail("%s: %d cells, expected %d" % (where, info.GetNumberOfCells(), frame["cells"]))
            if frame.get("bounds"):
                bounds = info.GetBounds()
                for axis in range(6):
                    if not close(bounds[axis], frame["bounds"][axis]):
                        fail("%s: bounds[%d] = %r, expected %r" % (where, axis, bounds[axis], frame["bounds"][axis]))
            # ParaView's data information lists no arrays for a data set without cells.
            for kind, arrays in (("point", reader.PointData), ("cell", reader.CellData)) if frame["cells"] else ():
                for name, ranges in frame.get(kind + "_ranges", {}).items():
                    if name not in arrays.keys():
                        fail("%s: no %s array '%s' (has %s)" % (where, kind, name, list(arrays.keys())))
                        continue
                    array = arrays[name]
                    if array.GetNumberOfComponents() != len(ranges):
                        fail("%s: '%s' has %d components, expected %d" % (where, name, array.GetNumberOfComponents(),
                                                                          len(ranges)))
                        continue
                    for c, (low, high) in enumerate(ranges):
                        got = array.GetRange(c)
                        if not (close(got[0], low) and close(got[1], high)):
                            fail("%s: '%s'[%d] ranges over %r, expected [%r, %r]" % (where, name, c, got, low, high))
            if frame.get("cell_size") and frame["cells"] > 0:
                data = servermanager.Fetch(reader)
                cells = data.GetPolys() if data.GetNumberOfPolys() else data.GetLines()
                if cells.GetMaxCellSize() != frame["cell_size"]:
                    fail("%s: cells of up to %d points, expected %d" % (where, cells.GetMaxCellSize(),
                                                                        frame["cell_size"]))

    render(readers, expected, fail)
    print("check_vtk: %d failure(s)" % len(failures))
    return 1 if failures else 0


def render(readers, expected, fail):
    last = expected["series"]["grains"][-1]["time"]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = last
    view = GetActiveViewOrCreate("RenderView")
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0  # ParaView >= 5.10 uses the palette otherwise
    except AttributeError:
        pass
    grains = Show(readers["grains"], view)
    ColorBy(grains, ("POINTS", "speed"))
    GetColorTransferFunction("speed").ApplyPreset("Viridis (matplotlib)", True)
    if "contacts" in readers:
        lines = Show(readers["contacts"], view)
        ColorBy(lines, ("CELLS", "normal_force"))
        lines.LineWidth = 3.0
    if "boundary" in readers:
        boundary = Show(readers["boundary"], view)
        boundary.Opacity = 0.15
    view.ResetCamera()
    png = expected["png"]
    SaveScreenshot(png, view, ImageResolution=[800, 600])
    from vtkmodules.vtkIOImage import vtkPNGReader
    image = vtkPNGReader()
    image.SetFileName(png)
    image.Update()
    pixels = image.GetOutput().GetPointData().GetScalars()
    if pixels is None or image.GetOutput().GetDimensions()[:2] != (800, 600):
        fail("the PNG %s was not written at 800 x 600" % png)
        return
    drawn = sum(1 for k in range(pixels.GetNumberOfTuples())
                if tuple(pixels.GetTuple(k))[:3] != (255.0, 255.0, 255.0))
    print("check_vtk: rendered %s, %d of %d pixels not background" % (png, drawn, pixels.GetNumberOfTuples()))
    if drawn == 0:
        fail("the PNG %s is blank" % png)


if __name__ == "__main__":
    code = main(sys.argv[1])
    # Leave without ParaView's teardown: under Xvfb it can fail on the GLX context
    # (GLXBadContext) after the work is done and turn a pass into exit code 1.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
