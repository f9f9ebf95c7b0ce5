#!/usr/bin/python3
"""Isolux lines of a Penumbra scene, in a pipeline of your own.

The Penumbra filters are ordinary VTK algorithms: this script connects the
exact irradiance of a scene (source -> index -> update -> irradiance) to
VTK's own vtkContourFilter and writes the isolines, one .vtp per frame.

    PYTHONPATH=build/python /usr/bin/python3 examples/isolux.py \\
        data/office-145.scene.json --frames 0:1 --levels 10 --out out/isolux

The scene's light values are taken as luminances (cd/m^2), so the values
are illuminances in lux (shared/scene-format.md §1); pass --radiance to
contour W/m^2 instead. Between frames only the moved objects' shadows are
recomputed: the pipeline keeps its solution and updates it.
"""

import argparse
import os
import sys

from vtkmodules.vtkFiltersCore import vtkContourFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from penumbra import (vtkPenumbraBackprojectionIrradiance, vtkPenumbraMeshUpdate,
                      vtkPenumbraSceneSource, vtkPenumbraSurfaceIndex)


def frame_range(text, count):
    if text is None:
        return range(count)
    first, _, last = text.partition(":")
    first, last = int(first), int(last or first)
    if not 0 <= first <= last < count:
        sys.exit("error: --frames %s: the scene has frames 0 to %d" % (text, count - 1))
    return range(first, last + 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", help="a contract scene file (*.scene.json)")
    parser.add_argument("--out", required=True, help="output folder (isolux_KKKK.vtp)")
    parser.add_argument("--frames", help="A:B, inclusive (default: all)")
    parser.add_argument("--levels", type=int, default=10, help="number of isolines (default 10)")
    parser.add_argument("--tolerance", type=float, default=0.01,
                        help="refinement tolerance, relative to the maximum (default 0.01)")
    parser.add_argument("--radiance", action="store_true", help="contour Irradiance (W/m^2), not lux")
    args = parser.parse_args()

    # The Penumbra part of the pipeline.
    source = vtkPenumbraSceneSource()
    source.SetFileName(args.scene)
    index = vtkPenumbraSurfaceIndex()
    index.SetInputConnection(source.GetOutputPort(0))
    update = vtkPenumbraMeshUpdate()
    update.SetInputConnection(index.GetOutputPort(0))
    lit = vtkPenumbraBackprojectionIrradiance()
    lit.SetInputConnection(update.GetOutputPort(0))
    lit.SetRefinementTolerance(args.tolerance)
    lit.SetLightsInLuminance(not args.radiance)
    quantity = "Irradiance" if args.radiance else "Illuminance"

    # Yours: plain VTK from here on.
    contour = vtkContourFilter()
    contour.SetInputConnection(lit.GetOutputPort())
    contour.SetInputArrayToProcess(0, 0, 0, 0, quantity)  # point data
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(contour.GetOutputPort())

    source.UpdateInformation()
    if source.GetNumberOfFrames() == 0:
        return 1  # the source reported why
    os.makedirs(args.out, exist_ok=True)
    for k in frame_range(args.frames, source.GetNumberOfFrames()):
        source.SetFrame(k)
        lit.Update()
        low, high = lit.GetOutput().GetPointData().GetArray(quantity).GetRange()
        # Levels strictly inside the range, evenly spaced.
        step = (high - low) / (args.levels + 1)
        contour.SetNumberOfContours(args.levels)
        for i in range(args.levels):
            contour.SetValue(i, low + (i + 1) * step)
        path = os.path.join(args.out, "isolux_%04d.vtp" % k)
        writer.SetFileName(path)
        writer.Write()
        how = "incremental" if update.GetLastUpdateIncremental() else update.GetLastUpdateReason()
        print("frame %d: %d isoline segments, %s %.4g to %.4g, mesh update %.3f s (%s) -> %s"
              % (k, contour.GetOutput().GetNumberOfCells(), quantity, low, high,
                 update.GetLastUpdateSeconds(), how, path))
    return 0


if __name__ == "__main__":
    sys.exit(main())
