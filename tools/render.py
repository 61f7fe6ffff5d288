"""Draw a packing like the paper's Figure 3: on the left the grains seen from outside, on the
right a cut through the centre (the grains whose centre lies near the plane y = centre,
seen along +y), both coloured by one grain field with one colour scale.

Run by `rdem render` through pvpython:
    pvpython tools/render.py --grains ALL.vtp --cut SLAB.vtp --field speed \
        --centre X Y Z --width 1600 --out PICTURE.png
The .vtp files are rdem's grain surfaces (src/io/vtk_frame_content.hpp); vector fields
(velocity, angular_velocity) are coloured by their magnitude.
"""
import argparse
import os
import sys

from paraview.simple import (AssignViewToLayout, ColorBy, CreateLayout, CreateView, GenerateSurfaceNormals,
                             GetColorTransferFunction, GetScalarBar, Render, SaveScreenshot, Show, Text,
                             XMLPolyDataReader)

TITLES = {"speed": "speed", "contacts": "contacts", "shape_id": "shape id", "grain_id": "grain id",
          "velocity": "speed", "angular_velocity": "angular speed"}


def smooth(reader):
    # Per-point normals for smooth shading, split where pieces meet at a sharp angle (a
    # cylinder's rim, a slab's edge) but not between the facets of one sphere or cylinder.
    normals = GenerateSurfaceNormals(Input=reader)
    normals.FeatureAngle = 60.0
    return normals


def panel(view, source, field, label, vector, font):
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 0
    shown = Show(source, view)
    ColorBy(shown, ("POINTS", field, "Magnitude") if vector else ("POINTS", field))
    caption = Show(Text(Text=label), view)
    caption.Color = [0.0, 0.0, 0.0]
    caption.FontSize = font(16)
    caption.WindowLocation = "Upper Left Corner"
    return shown


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--grains", required=True)
    parser.add_argument("--cut", required=True)
    parser.add_argument("--field", default="speed")
    parser.add_argument("--centre", type=float, nargs=3, default=[0.0, 0.0, 0.0])
    parser.add_argument("--width", type=int, default=1600, help="pixels; the height is 0.4 times that")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    vector = args.field in ("velocity", "angular_velocity")

    everything = smooth(XMLPolyDataReader(FileName=[args.grains]))
    slab = smooth(XMLPolyDataReader(FileName=[args.cut]))
    layout = CreateLayout("rdem render")
    size = [args.width, int(0.4 * args.width)]
    layout.SetSize(*size)  # text is then drawn at its font size, not scaled to the image
    outside, cut = CreateView("RenderView"), CreateView("RenderView")
    AssignViewToLayout(view=outside, layout=layout, hint=0)
    layout.SplitHorizontal(0, 0.5)
    AssignViewToLayout(view=cut, layout=layout, hint=2)

    def font(points):  # sizes chosen for a 1000-pixel-wide picture, scaled with it
        return max(6, round(points * args.width / 1000))

    panel(outside, everything, args.field, "outside", vector, font)
    panel(cut, slab, args.field, "cut through the centre", vector, font)

    # One colour scale for both panels: the range over all grains.
    everything.UpdatePipeline()
    info = everything.PointData[args.field]
    low, high = info.GetRange(-1 if vector else 0)
    if high <= low:
        high = low + 1.0
    lut = GetColorTransferFunction(args.field)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    if vector:
        lut.VectorMode = "Magnitude"
    lut.RescaleTransferFunction(low, high)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = GetScalarBar(lut, cut)
    bar.Title = TITLES.get(args.field, args.field)
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    # In the cut panel's right margin (the panels are 1.25 times wider than high).
    bar.TitleFontSize = font(13)
    bar.LabelFontSize = font(12)
    bar.HorizontalTitle = 1
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [0.865, 0.08]
    bar.ScalarBarLength = 0.75
    bar.ScalarBarThickness = font(12)
    integer = args.field in ("contacts", "shape_id", "grain_id")
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = bar.RangeLabelFormat = "%.0f" if integer else "%.2g"
    bar.Visibility = 1

    # paraview.simple resets the camera of the first view rendered: render both first.
    Render(outside)
    Render(cut)
    # Both panels at the same scale, in parallel projection: the packing's largest distance
    # from the centre (from the bounds of all grains) fills the panel's half-height.
    cx, cy, cz = args.centre
    bounds = everything.GetDataInformation().GetBounds()
    reach = max(max(abs(bounds[2 * a] - c), abs(bounds[2 * a + 1] - c)) for a, c in enumerate(args.centre))
    for view, direction in ((outside, (1.0, -1.6, 0.9)), (cut, (0.0, -1.0, 0.0))):
        view.CameraFocalPoint = [cx, cy, cz]
        view.CameraPosition = [cx + 10 * reach * direction[0], cy + 10 * reach * direction[1],
                               cz + 10 * reach * direction[2]]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        view.CameraParallelProjection = 1
        view.CameraParallelScale = 1.1 * reach
        Render(view)
    SaveScreenshot(args.out, layout, SaveAllViews=1, ImageResolution=size, FontScaling="Do not scale fonts")
    return 0 if os.path.exists(args.out) else 1


if __name__ == "__main__":
    code = main()
    # Skip ParaView's teardown, which can fail on the GLX context under Xvfb after the work
    # is done (see tools/offscreen.sh).
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
