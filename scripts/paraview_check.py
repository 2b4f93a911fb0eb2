# scripts/paraview_check.py — run by scripts/paraview-check under pvpython: opens RESULT.xdmf with each ParaView
# XDMF reader and checks it against the counts the HDF5 file holds; renders one PNG per reader.
# Arguments: XDMF (absolute path), points, cells, comma-separated snapshot times, field names, PNG prefix.
import sys

from paraview import servermanager as sm
from paraview.simple import (ColorBy, GetActiveViewOrCreate, ResetCamera, SaveScreenshot, Show, XDMFReader,
                             Xdmf3ReaderS, Xdmf3ReaderT)

xdmf, points, cells, times, fields, png = sys.argv[1:7]
points, cells = int(points), int(cells)
times = [float(t) for t in times.split(",")]
fields = [f for f in fields.split(",") if f]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("  FAIL", what)


for name, make in (("XDMFReader", lambda: XDMFReader(FileNames=[xdmf])),
                   ("Xdmf3ReaderS", lambda: Xdmf3ReaderS(FileName=[xdmf])),
                   ("Xdmf3ReaderT", lambda: Xdmf3ReaderT(FileName=[xdmf]))):
    print(name)
    reader = make()
    steps = list(reader.TimestepValues) if len(times) > 1 else times
    check(len(steps) == len(times), "%s: %d time steps, the HDF5 file has %d" % (name, len(steps), len(times)))
    # Times: the XDMF writes them with 17 digits, so they agree with the file's to round-off.
    for a, b in zip(steps, times):
        check(abs(a - b) <= 1e-12 * max(1.0, abs(b)), "%s: time %r, the HDF5 file has %r" % (name, a, b))
    for t in times:
        reader.UpdatePipeline(t)
        data = sm.Fetch(reader)
        check(data.GetNumberOfPoints() == points,
              "%s t=%g: %d points, the HDF5 file has %d" % (name, t, data.GetNumberOfPoints(), points))
        check(data.GetNumberOfCells() == cells,
              "%s t=%g: %d cells, the HDF5 file has %d" % (name, t, data.GetNumberOfCells(), cells))
        for f in fields:
            arr = data.GetCellData().GetArray(f)
            check(arr is not None and arr.GetNumberOfTuples() == cells, "%s t=%g: cell field %s" % (name, t, f))
    print("  %d steps, %d points, %d cells, fields %s" % (len(steps), points, cells, ",".join(fields)))
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [800, 500]
    view.ViewTime = times[-1]
    display = Show(reader, view)
    if "velocity" in fields:
        ColorBy(display, ("CELLS", "velocity", "Magnitude"))
    view.CameraPosition = [0.0, -8.0, 4.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera(view)
    SaveScreenshot("%s-%s.png" % (png, name), view)
    display.Visibility = 0

if failures:
    print("paraview-check: %d failure(s)" % len(failures))
    sys.exit(1)
print("paraview-check: all readers agree with the HDF5 file")
