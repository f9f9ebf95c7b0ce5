#!/usr/bin/python3
"""examples/isolux.py runs and writes isolines whose values are the levels.

Usage: test_isolux_example.py --example isolux.py --scene S --out DIR
"""

import argparse
import glob
import os
import shutil
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--example", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    subprocess.run([sys.executable, args.example, args.scene, "--out", args.out, "--levels", "5",
                    "--tolerance", "0.02"], check=True)
    files = sorted(glob.glob(os.path.join(args.out, "isolux_*.vtp")))
    if [os.path.basename(f) for f in files] != ["isolux_0000.vtp", "isolux_0001.vtp"]:
        print("FAIL: files %s" % files, file=sys.stderr)
        return 1
    for path in files:
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        lines = reader.GetOutput()
        values = lines.GetPointData().GetArray("Illuminance")
        if lines.GetNumberOfLines() == 0 or values is None:
            print("FAIL: %s: no isolines" % path, file=sys.stderr)
            return 1
        levels = sorted({round(values.GetValue(i), 9) for i in range(values.GetNumberOfTuples())})
        print("%s: %d segments, levels %s" % (path, lines.GetNumberOfLines(), levels))
        if not 1 <= len(levels) <= 5:
            print("FAIL: %s: %d distinct values, expected the 5 levels at most" % (path, len(levels)),
                  file=sys.stderr)
            return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
