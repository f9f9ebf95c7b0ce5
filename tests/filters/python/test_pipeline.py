#!/usr/bin/python3
"""The Penumbra pipeline from Python: source -> index -> update -> irradiance.

Steps through the frames of a scene (each frame change re-executes every
stage once and goes through the solution's update; a tolerance change
re-executes the irradiance only), and checks the exact Irradiance at mesh
vertices, and vtkPenumbraShadowState.Irradiance() at points inside
triangles, against `penumbra-batch probe --method reference` (the
independent exact oracle) to 1e-9 of the frame's maximum.

Usage: test_pipeline.py --batch PENUMBRA_BATCH --scene SCENE.scene.json
(with the build's python/ folder on PYTHONPATH).
"""

import argparse
import csv
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkCommand

from penumbra import (vtkPenumbraBackprojectionIrradiance, vtkPenumbraMeshUpdate,
                      vtkPenumbraSceneSource, vtkPenumbraSurfaceIndex)

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message, file=sys.stderr)


class Counter:
    """Executions of one algorithm (StartEvent)."""

    def __init__(self, algorithm):
        self.executions = 0
        algorithm.AddObserver(vtkCommand.StartEvent, self.on_start)

    def on_start(self, caller, event):
        self.executions += 1


def probe(batch, scene, frame, rows, folder):
    """penumbra-batch probe --method reference at rows [(x, y, z, polygon)]."""
    points = os.path.join(folder, "points_%d.csv" % frame)
    result = os.path.join(folder, "result_%d.csv" % frame)
    with open(points, "w", newline="") as f:
        f.write("x,y,z,polygon_id\n")
        for x, y, z, polygon in rows:
            f.write("%r,%r,%r,%d\n" % (x, y, z, polygon))
    subprocess.run([batch, "probe", scene, "--frame", str(frame), "--points", points,
                    "--out", result, "--method", "reference"], check=True)
    with open(result, newline="") as f:
        return [float(r["irradiance"]) for r in csv.DictReader(f)]


def sample(lit, count):
    """About `count` vertices and triangle centroids of the lit mesh, spread
    over its cells: [(x, y, z, polygon, value or None)]."""
    polygon_ids = lit.GetCellData().GetArray("PolygonId")
    irradiance = lit.GetPointData().GetArray("Irradiance")
    cells = lit.GetNumberOfCells()
    stride = max(1, cells // count)
    vertices, centroids = [], []
    for c in range(0, cells, stride):
        cell = lit.GetCell(c)
        polygon = int(polygon_ids.GetTuple1(c))
        ids = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
        corner = ids[c % len(ids)]
        x, y, z = lit.GetPoint(corner)
        vertices.append((x, y, z, polygon, irradiance.GetValue(corner)))
        p = [sum(lit.GetPoint(i)[a] for i in ids) / len(ids) for a in range(3)]
        centroids.append((p[0], p[1], p[2], polygon, None))
    return vertices, centroids


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--batch", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--points", type=int, default=60)
    args = parser.parse_args()

    source = vtkPenumbraSceneSource()
    source.SetFileName(args.scene)
    index = vtkPenumbraSurfaceIndex()
    index.SetInputConnection(source.GetOutputPort(0))
    update = vtkPenumbraMeshUpdate()
    update.SetInputConnection(index.GetOutputPort(0))
    irradiance = vtkPenumbraBackprojectionIrradiance()
    irradiance.SetInputConnection(update.GetOutputPort(0))
    counters = {name: Counter(a) for name, a in
                [("source", source), ("index", index), ("update", update), ("irradiance", irradiance)]}

    source.UpdateInformation()
    frames = source.GetNumberOfFrames()
    check(frames >= 2, "the test scene needs two frames or more, has %d" % frames)
    state = index.GetShadowState()
    sequence = list(range(frames)) + [frames - 2]  # forwards, then one step back
    with tempfile.TemporaryDirectory() as folder:
        for step, frame in enumerate(sequence):
            source.SetFrame(frame)
            irradiance.Update()
            for name, counter in counters.items():
                check(counter.executions == step + 1,
                      "frame %d: %s executed %d times, expected %d" % (frame, name, counter.executions, step + 1))
            check(update.GetFrame() == frame, "the mesh is at frame %d, not %d" % (update.GetFrame(), frame))
            check(state.GetNumberOfFullBuilds() == 1, "%d full builds" % state.GetNumberOfFullBuilds())
            check(state.GetNumberOfUpdates() == step, "%d updates after %d frame changes"
                  % (state.GetNumberOfUpdates(), step))
            if step > 0 and not update.GetLastUpdateIncremental():
                print("pending: frame %d: the update was not incremental: %s"
                      % (frame, update.GetLastUpdateReason()))

            lit = irradiance.GetOutput()
            check(lit.GetNumberOfCells() > 0, "frame %d: empty lit mesh" % frame)
            maximum = lit.GetPointData().GetArray("Irradiance").GetRange()[1]
            check(maximum > 0, "frame %d: maximum irradiance %r" % (frame, maximum))
            vertices, centroids = sample(lit, args.points)
            rows = vertices + centroids
            expected = probe(args.batch, args.scene, frame, [r[:4] for r in rows], folder)
            check(len(expected) == len(rows), "probe returned %d rows for %d" % (len(expected), len(rows)))
            worst_vertex = worst_point = 0.0
            for (x, y, z, polygon, value), exact in zip(rows, expected):
                if value is not None:  # a vertex of the lit mesh
                    worst_vertex = max(worst_vertex, abs(value - exact))
                # Anywhere: the state's exact evaluation.
                worst_point = max(worst_point, abs(state.Irradiance(x, y, z, polygon) - exact))
            print("frame %d: %d cells, max %.6g W/m2, worst |vertex - probe| %.3g, worst |state - probe| %.3g"
                  % (frame, lit.GetNumberOfCells(), maximum, worst_vertex, worst_point))
            check(worst_vertex <= 1e-9 * maximum, "frame %d: a vertex is off by %.3g" % (frame, worst_vertex))
            check(worst_point <= 1e-9 * maximum, "frame %d: a point is off by %.3g" % (frame, worst_point))

    # A tolerance change re-executes the irradiance only.
    before = {name: c.executions for name, c in counters.items()}
    irradiance.SetRefinementTolerance(0.005)
    irradiance.Update()
    for name, counter in counters.items():
        want = before[name] + (1 if name == "irradiance" else 0)
        check(counter.executions == want, "tolerance change: %s executed %d times, expected %d"
              % (name, counter.executions, want))

    if failures:
        print("%d failure(s)" % len(failures), file=sys.stderr)
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
