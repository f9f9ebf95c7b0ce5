#!/usr/bin/env python3
"""Writes the malformed inputs of tests/app/BadInput.cmake: each file breaks
the contract (shared/scene-format.md) in one way, everything else valid.
The base scene is a light over a floor with a 'box' object whose polygon 1
(PolygonId 2) is the one spoiled where a polygon is. Run from anywhere."""

import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
LIGHT = {"name": "panel", "polygon": [[1, 1, 3], [1, 2, 3], [2, 2, 3], [2, 1, 3]], "radiance": 10}
FLOOR = {"name": "floor", "polygons": [[[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]]]}
SQUARE = [[1, 1, 1], [2, 1, 1], [2, 2, 1], [1, 2, 1]]


def scene(lights=None, objects=None, **top):
    s = {"format": "penumbra-scene/1", "lights": [LIGHT] if lights is None else lights,
         "objects": [FLOOR, {"name": "box", "polygons": [SQUARE]}] if objects is None else objects}
    s.update(top)
    return s


def box_with_polygon(polygon):
    return scene(objects=[FLOOR, {"name": "box", "polygons": [SQUARE, polygon]}])


def box_with(**members):
    return scene(objects=[FLOOR, dict({"name": "box", "polygons": [SQUARE]}, **members)])


def light_with(**members):
    return scene(lights=[dict(LIGHT, **members)])


SCENES = {
    "wrong-format": scene(format="penumbra-scene/2"),
    "no-lights": {"format": "penumbra-scene/1", "objects": [FLOOR]},
    "empty-objects": scene(objects=[]),
    "radiance-negative": light_with(radiance=-2.5),
    "light-non-convex": light_with(polygon=[[0, 0, 3], [2, 0, 3], [2, 1, 3], [1, 1, 3], [1, 2, 3], [0, 2, 3]]),
    "light-non-planar": light_with(polygon=[[0, 0, 3], [1, 0, 3], [1, 1, 3.1], [0, 1, 3]]),
    "polygons-and-mesh": box_with(mesh="meshes/degenerate-second.obj"),
    "mesh-missing": scene(objects=[FLOOR, {"name": "desk", "mesh": "meshes/absent.obj"}]),
    "mesh-degenerate-polygon": scene(objects=[FLOOR, {"name": "desk", "mesh": "meshes/degenerate-second.obj"}]),
    "mesh-garbage": scene(objects=[FLOOR, {"name": "desk", "mesh": "meshes/garbage.ply"}]),
    "poses-on-static": box_with(poses=[{"translate": [1, 0, 0]}]),
    "dynamic-without-poses": box_with(dynamic=True),
    "scale-negative": box_with(transform={"scale": -1}),
    "rotate-zero-axis": box_with(transform={"rotate": {"axis": [0, 0, 0], "degrees": 30}}),
    "vertex-two-numbers": box_with_polygon([[0, 0, 1], [1, 0], [1, 1, 1]]),
    "null-coordinate": box_with_polygon([[0, 0, 1], [1, 0, None], [1, 1, 1]]),
    "too-few-vertices": box_with_polygon([[0, 0, 1], [1, 0, 1]]),
    "repeated-vertex": box_with_polygon([[0, 0, 1], [1, 0, 1], [1, 0, 1], [0, 1, 1]]),
    "degenerate-area": box_with_polygon([[0, 0, 1], [1, 0, 1], [0.5, 1e-13, 1]]),
    "non-planar": box_with_polygon([[0, 0, 1], [1, 0, 1], [1, 1, 1.01], [0, 1, 1]]),
    "self-intersecting": box_with_polygon([[0, 0, 1], [2, 2, 1], [2, 0, 1], [0, 1, 1]]),
    "non-planar-at-pose": scene(objects=[FLOOR, {
        "name": "box", "dynamic": True, "polygons": [SQUARE, [[0, 0, 1], [1, 0, 1], [1, 1, 1.00002], [0, 1, 1]]],
        "poses": [{}, {"scale": 3}]}]),
    "pose-not-an-object": box_with(dynamic=True, poses=[[1, 0, 0]]),
}

# Text that is not valid JSON, or JSON that no encoder writes.
RAW = {
    "malformed-json": '{"format": "penumbra-scene/1",\n  "lights": [ }\n',
    "number-overflow": '{"format": "penumbra-scene/1",\n"lights": [{"name": "panel", "polygon": '
                       '[[0,0,3],[1e999,0,3],[1,1,3]], "radiance": 1}], "objects": []}\n',
    "top-level-array": "[1, 2]\n",
}

# Points files for the base scene (polygon 0 the floor z = 0, polygon 1 the square at z = 1).
POINTS = {
    "bad-header": "x,y,z,polygon\n1,1,0,0\n",
    "nan-row2": "x,y,z,polygon_id\n1,1,0,0\n1,nan,0,0\n",
    "polygon-out-of-range-row1": "x,y,z,polygon_id\n1,1,0,7\n",
    "off-polygon-row2": "x,y,z,polygon_id\n1,1,0,0\n1.5,1.5,0.5,1\n",
    "columns-row3": "x,y,z,polygon_id\n1,1,0,0\n1.5,1.5,1,1\n2,2,0\n",
    "empty": "",
    "valid": "x,y,z,polygon_id\n1,1,0,0\n1.5,1.5,1,1\n",
}


def main():
    for name, s in SCENES.items():
        with open(os.path.join(HERE, name + ".scene.json"), "w") as out:
            out.write(json.dumps(s) + "\n")
    for name, text in RAW.items():
        with open(os.path.join(HERE, name + ".scene.json"), "w") as out:
            out.write(text)
    with open(os.path.join(HERE, "valid.scene.json"), "w") as out:
        out.write(json.dumps(scene()) + "\n")
    for name, text in POINTS.items():
        with open(os.path.join(HERE, name + ".points.csv"), "w") as out:
            out.write(text)
    with open(os.path.join(HERE, "meshes", "degenerate-second.obj"), "w") as out:
        out.write("# polygon 0 a triangle, polygon 1 three collinear vertices (degenerate)\n"
                  "v 0 0 1\nv 1 0 1\nv 0 1 1\nv 2 0 1\nf 1 2 3\nf 1 2 4\n")
    with open(os.path.join(HERE, "meshes", "garbage.ply"), "w") as out:
        out.write("this is not a PLY file\n")


if __name__ == "__main__":
    main()
