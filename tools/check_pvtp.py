"""Open a run's parallel VTK series (grains.pvd of .pvtp frames, written by rdem over MPI
ranks) with ParaView's readers, as one dataset, and compare its last frame with the frame
one process wrote of the same state (SERIAL.vtp): the numbers of points and cells, the
bounds and the range of every point array must be equal (the same grains, by id, with the
same Float32 values, only in another order).

    pvpython tools/check_pvtp.py DIR/grains.pvd SERIAL.vtp

Prints one line per check that failed and "check_pvtp: N failure(s)"; exits 1 if N > 0.
"""
import sys

from paraview.simple import PVDReader, XMLPolyDataReader, servermanager


def main(series_path, serial_path):
    failures = []
    reader = PVDReader(FileName=series_path)
    times = list(reader.TimestepValues) if len(reader.TimestepValues) else [0.0]
    reader.UpdatePipeline(times[-1])
    parallel = servermanager.Fetch(reader)
    serial = servermanager.Fetch(XMLPolyDataReader(FileName=[serial_path]))
    for what, a, b in [("points", parallel.GetNumberOfPoints(), serial.GetNumberOfPoints()),
                       ("cells", parallel.GetNumberOfCells(), serial.GetNumberOfCells()),
                       ("bounds", parallel.GetBounds(), serial.GetBounds())]:
        if a != b:
            failures.append(f"{what}: {a} in the parallel series, {b} in one process's frame")
    data = serial.GetPointData()
    for k in range(data.GetNumberOfArrays()):
        name = data.GetArrayName(k)
        theirs = parallel.GetPointData().GetArray(name)
        if theirs is None:
            failures.append(f"point array {name}: missing from the parallel series")
            continue
        for c in range(data.GetArray(k).GetNumberOfComponents()):
            if theirs.GetRange(c) != data.GetArray(k).GetRange(c):
                failures.append(f"point array {name}[{c}]: range {theirs.GetRange(c)} against "
                                f"{data.GetArray(k).GetRange(c)}")
    if parallel.GetNumberOfPoints() == 0:
        failures.append("the parallel series has no points")
    for f in failures:
        print("FAIL:", f)
    print(f"check_pvtp: {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
