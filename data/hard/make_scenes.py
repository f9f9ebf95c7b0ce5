#!/usr/bin/env python3
"""Writes the hard-case scenes of data/hard/ (issue 8, item 1).

Every scene is small: one square light 1 m wide at z = 1 facing down over a
4 m floor at z = 0, plus the occluders of the case. Coordinates are computed
here in doubles and written with 17 significant digits, so the files are the
exact inputs the tests see. Run from anywhere: python3 data/hard/make_scenes.py
"""

import importlib.util
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def rect(x0, y0, x1, y1, z, up):
    if up:
        return [[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]]
    return [[x0, y0, z], [x0, y1, z], [x1, y1, z], [x1, y0, z]]


def box(lo, hi):
    (ax, ay, az), (bx, by, bz) = lo, hi
    return [
        rect(ax, ay, bx, by, bz, True),
        rect(ax, ay, bx, by, az, False),
        [[ax, ay, az], [bx, ay, az], [bx, ay, bz], [ax, ay, bz]],
        [[bx, by, az], [ax, by, az], [ax, by, bz], [bx, by, bz]],
        [[ax, by, az], [ax, ay, az], [ax, ay, bz], [ax, by, bz]],
        [[bx, ay, az], [bx, by, az], [bx, by, bz], [bx, ay, bz]],
    ]


def rotated_z(polygons, radians, centre):
    c, s = math.cos(radians), math.sin(radians)
    cx, cy = centre
    return [[[cx + c * (x - cx) - s * (y - cy), cy + s * (x - cx) + c * (y - cy), z] for x, y, z in p]
            for p in polygons]


def mapped(polygons, f):
    return [[f(v) for v in p] for p in polygons]


LIGHT = rect(-0.5, -0.5, 0.5, 0.5, 1.0, False)
FLOOR = rect(-2, -2, 2, 2, 0.0, True)


def scene(name, description, objects, light=None, radiance=100.0):
    return {
        "format": "penumbra-scene/1",
        "name": name,
        "description": description,
        "lights": [{"name": "panel", "polygon": light or LIGHT, "radiance": radiance}],
        "objects": [{"name": n, **o} if isinstance(o, dict) else {"name": n, "polygons": o}
                    for n, o in objects],
    }


def translation(x, y, z):
    return {"translate": [x, y, z]}


def scaled_scene(s, factor, offset=(0.0, 0.0, 0.0)):
    """The scene with every coordinate multiplied by `factor`, then moved by `offset`."""
    f = lambda v: [v[0] * factor + offset[0], v[1] * factor + offset[1], v[2] * factor + offset[2]]
    s = json.loads(json.dumps(s))
    for light in s["lights"]:
        light["polygon"] = [f(v) for v in light["polygon"]]
    for o in s["objects"]:
        o["polygons"] = mapped(o["polygons"], f)
    return s


# The base of the size and translation cases: two boxes with overlapping
# shadows (EEE with a light edge), one resting on the floor (contact).
BASE = [
    ("floor", [FLOOR]),
    ("high-box", box((-0.35, -0.25, 0.55), (0.05, 0.15, 0.65))),
    ("low-box", box((-0.1, -0.05, 0.0), (0.3, 0.35, 0.38))),
]

SCENES = {}

SCENES["two-boxes"] = scene(
    "two-boxes", "The base of the size and translation cases at 1 m: two boxes with overlapping "
    "shadows, the low one resting on the floor.", BASE)

SCENES["collinear-light-edge"] = scene(
    "collinear-light-edge",
    "An occluder quad whose top edge lies on the line of the light's edge y = -0.5, z = 1 "
    "(x 0.5..0.9, touching the light's corner), sloping down and out to z = 0.6.",
    [("floor", [FLOOR]),
     ("sloped-quad", [[[0.5, -0.5, 1.0], [0.9, -0.5, 1.0], [0.9, -0.9, 0.6], [0.5, -0.9, 0.6]]])])

SCENES["occluder-in-light-edge-plane"] = scene(
    "occluder-in-light-edge-plane",
    "A vertical fin in the plane x = 0.5 that holds a light edge: the light's edge-on plane.",
    [("floor", [FLOOR]),
     ("fin", [[[0.5, -0.2, 0.7], [0.5, 0.3, 0.7], [0.5, 0.3, 0.95], [0.5, -0.2, 0.95]]])])

SCENES["vertex-in-light-plane"] = scene(
    "vertex-in-light-plane",
    "A pyramid whose apex (0.8, 0.1, 1) lies exactly in the light's plane beside the light; "
    "its base square is at z = 0.5.",
    [("floor", [FLOOR]),
     ("pyramid", [
         [[0.5, -0.2, 0.5], [0.5, 0.4, 0.5], [1.1, 0.4, 0.5], [1.1, -0.2, 0.5]],
         [[0.5, -0.2, 0.5], [1.1, -0.2, 0.5], [0.8, 0.1, 1.0]],
         [[1.1, -0.2, 0.5], [1.1, 0.4, 0.5], [0.8, 0.1, 1.0]],
         [[1.1, 0.4, 0.5], [0.5, 0.4, 0.5], [0.8, 0.1, 1.0]],
         [[0.5, 0.4, 0.5], [0.5, -0.2, 0.5], [0.8, 0.1, 1.0]]])])

SCENES["face-coplanar-with-light"] = scene(
    "face-coplanar-with-light",
    "A square in the light's plane overlapping the light's strip x -0.5..-0.3 (contract: a polygon "
    "lying in a light's plane does not occlude that light), over a small box.",
    [("floor", [FLOOR]),
     ("low-box", box((-0.2, -0.1, 0.3), (0.1, 0.2, 0.4))),
     ("square-in-light-plane", [rect(-0.7, -0.2, -0.3, 0.2, 1.0, False)])])

SCENES["box-up-to-light-plane"] = scene(
    "box-up-to-light-plane",
    "A box reaching up to the light's plane z = 1, its top face overlapping the light's strip "
    "x 0.3..0.5: its sides' top edges lie in the light's plane, across the light.",
    [("floor", [FLOOR]),
     ("box-to-ceiling", box((0.3, -0.3, 0.7), (0.9, 0.3, 1.0)))])

SCENES["shared-edge-and-vertex"] = scene(
    "shared-edge-and-vertex",
    "Three boxes at z 0.4..0.5: the first two share a whole edge (x = 0, y -0.3..0), the third "
    "touches the second at one vertex only (0.3, 0.3, 0.5).",
    [("floor", [FLOOR]),
     ("box-a", box((-0.3, -0.3, 0.4), (0.0, 0.0, 0.5))),
     ("box-b", box((0.0, -0.3, 0.5), (0.3, 0.3, 0.6))),
     ("box-c", box((0.3, 0.3, 0.3), (0.5, 0.5, 0.5)))])

SCENES["contact-on-receiver"] = scene(
    "contact-on-receiver",
    "A box resting on the floor (its bottom face in the floor's plane) and a thin slab leaning "
    "with one edge on the floor: contact edges (D0).",
    [("floor", [FLOOR]),
     ("resting-box", box((-0.3, -0.2, 0.0), (0.1, 0.2, 0.3))),
     ("leaning-slab", [[[0.4, -0.3, 0.0], [0.8, -0.3, 0.0], [0.8, 0.3, 0.4], [0.4, 0.3, 0.4]]])])

SCENES["interpenetrating"] = scene(
    "interpenetrating",
    "Two boxes whose volumes overlap (their faces cross each other), one of them also sunk 5 cm "
    "into the floor.",
    [("floor", [FLOOR]),
     ("box-a", box((-0.3, -0.3, 0.3), (0.1, 0.1, 0.6))),
     ("box-b", rotated_z(box((-0.05, -0.1, -0.05), (0.35, 0.25, 0.45)), 0.3, (0.15, 0.07)))])

SCENES["dynamic-through-static"] = scene(
    "dynamic-through-static",
    "A dynamic box passes through a static box over five frames: approaching, its face on the "
    "static box's face (coplanar to within rounding: x = -0.45 + 0.3), half inside, through the "
    "middle, out the other side.",
    [("floor", [FLOOR]),
     ("static-box", box((-0.15, -0.15, 0.3), (0.15, 0.15, 0.5))),
     ("moving-box", {"polygons": box((-0.6, -0.1, 0.35), (-0.45, 0.05, 0.45)), "dynamic": True,
                     "poses": [translation(0, 0, 0), translation(0.3, 0, 0), translation(0.375, 0, 0),
                               translation(0.55, 0.02, 0),
                               translation(0.9, 0.0, 0.01)]})])

SCENES["sliver-polygons"] = scene(
    "sliver-polygons",
    "Occluders of aspect ratio 1e4: a 1 m x 0.1 mm strip at z = 0.5 and a needle triangle "
    "0.5 m long and 50 µm wide, turned about z.",
    [("floor", [FLOOR]),
     ("strip", [rect(-0.5, 0.1, 0.5, 0.1001, 0.5, True)]),
     ("needle", rotated_z([[[-0.25, -0.2, 0.6], [0.25, -0.2, 0.6], [0.25, -0.19995, 0.6]]], 0.4,
                          (0.0, -0.2)))])

SCENES["nearly-parallel-edges"] = scene(
    "nearly-parallel-edges",
    "Two thin bars at different heights turned about z by 0.3 rad and by 0.3 + 1e-7 rad: their "
    "long edges are parallel to within 1e-7 rad, so the EEE quadrics they make with the light's "
    "edges are nearly degenerate.",
    [("floor", [FLOOR]),
     ("upper-bar", rotated_z(box((-0.4, -0.05, 0.6), (0.4, 0.0, 0.62)), 0.3, (0.0, 0.0))),
     ("lower-bar", rotated_z(box((-0.4, 0.02, 0.35), (0.4, 0.07, 0.37)), 0.3 + 1e-7, (0.0, 0.0)))])

SCENES["parallel-in-decimals"] = scene(
    "parallel-in-decimals",
    "A tilted bar (a quad at z = 1) and a plate nearer the light (z = 1.5) whose long edges are "
    "parallel as written in decimals but not as doubles (their directions' cross product is about "
    "1e-17): the EEE families of those edges with the light's edges come from a stretch of the "
    "light edge narrower than one double. Sampled at doubles, they were cast with no line (session "
    "10), so the floor lacked the event where the plate's edge comes out from behind the bar's.",
    [("floor", [FLOOR]),
     ("bar", [[[-0.03, -0.63, 1.0], [0.27, -0.57, 1.0], [0.03, 0.63, 1.0], [-0.27, 0.57, 1.0]]]),
     ("plate", [[[0.24, -1.2, 1.5], [1.5, -1.2, 1.5], [1.5, 1.2, 1.5], [-0.24, 1.2, 1.5]]])],
    light=rect(-0.5, -0.5, 0.5, 0.5, 2.0, False))

SCENES["four-events-one-point"] = scene(
    "four-events-one-point",
    "Two squares at z = 0.5 touching at one corner (0, 0, 0.5), a checkerboard: four occluder edges "
    "meet there, so for each light vertex four EV surfaces (and the EV surfaces of every light edge "
    "with that vertex) pass through one line, and four or more critical lines cross at one point of "
    "the floor.",
    [("floor", [FLOOR]),
     ("square-sw", [rect(-0.2, -0.2, 0.0, 0.0, 0.5, True)]),
     ("square-ne", [rect(0.0, 0.0, 0.2, 0.2, 0.5, True)])])

SCENES["receiver-perpendicular-to-light"] = scene(
    "receiver-perpendicular-to-light",
    "A vertical wall at x = 1.2 facing -x, perpendicular to the light (the light is in front of "
    "it, its plane clear of the light), with a box between the light and the wall.",
    [("floor", [FLOOR]),
     ("wall", [[[1.2, 1.0, 0.0], [1.2, -1.0, 0.0], [1.2, -1.0, 1.2], [1.2, 1.0, 1.2]]]),
     ("box", box((0.6, -0.2, 0.4), (0.8, 0.2, 0.6)))])

SCENES["wall-in-light-edge-plane"] = scene(
    "wall-in-light-edge-plane",
    "A vertical wall in the plane x = 0.5 of a light edge, facing -x (the light is in front of it "
    "and its edge x = 0.5 lies in the wall's plane), and a second wall at x = -1.2 facing +x, with a "
    "box between.",
    [("floor", [FLOOR]),
     ("wall-in-light-edge-plane", [[[0.5, 1.0, 0.0], [0.5, -1.0, 0.0], [0.5, -1.0, 1.2], [0.5, 1.0, 1.2]]]),
     ("far-wall", [[[-1.2, -1.0, 0.0], [-1.2, 1.0, 0.0], [-1.2, 1.0, 1.2], [-1.2, -1.0, 1.2]]]),
     ("box", box((-0.5, -0.2, 0.4), (-0.2, 0.2, 0.6)))])

SCENES["wall-cutting-light-moves"] = scene(
    "wall-cutting-light-moves",
    "A dynamic wall that reaches into the light: in the plane x = 0.3 facing -x, its side edge "
    "y = -0.25 piercing the light's interior, so it cuts the light from (0.3, -0.25) to the light "
    "edge y = 0.5. Over five frames it moves to x = 0.42, to x = 0 (the middle), out of the light (x = 0.65) "
    "and down until its top is below the light, with a box in front of it.",
    [("floor", [FLOOR]),
     ("wall", {"polygons": [[[0.3, 1.0, 0.0], [0.3, -0.25, 0.0], [0.3, -0.25, 1.3], [0.3, 1.0, 1.3]]],
               "dynamic": True,
               "poses": [translation(0, 0, 0), translation(0.12, 0, 0), translation(-0.3, 0, 0),
                         translation(0.35, 0, 0), translation(0.0, 0.0, -0.4)]}),
     ("box", box((-0.5, -0.2, 0.4), (-0.2, 0.2, 0.6)))])

def pyramid(apex, half, height):
    ax, ay, az = apex
    base = rect(ax - half, ay - half, ax + half, ay + half, az - height, False)
    ring = [[ax - half, ay - half], [ax + half, ay - half], [ax + half, ay + half], [ax - half, ay + half]]
    sides = [[[*ring[i], az - height], [*ring[(i + 1) % 4], az - height], list(apex)] for i in range(4)]
    return [base] + sides


SCENES["apex-touching-light-moves"] = scene(
    "apex-touching-light-moves",
    "A dynamic pyramid whose apex touches the light's plane inside the light at (0.3, 0.1, 1): "
    "seen from the floor its image has a corner there, a light vertex of what the floor sees, "
    "with two boxes on the floor catching its events. Over four frames the apex slides along the "
    "light to x = 0.1, drops 5 cm below it, and comes back up to touch it at (-0.1, 0.3).",
    [("floor", [FLOOR]),
     ("pyramid", {"polygons": pyramid((0.3, 0.1, 1.0), 0.3, 0.5), "dynamic": True,
                  "poses": [translation(0, 0, 0), translation(-0.2, 0, 0), translation(-0.2, 0, -0.05),
                            translation(-0.4, 0.2, 0)]}),
     ("box-a", box((-0.55, 0.15, 0.0), (-0.49, 0.21, 0.19))),
     ("box-b", box((0.75, -0.75, 0.0), (0.8125, -0.6875, 0.0625)))])

SCENES["light-below-horizon"] = scene(
    "light-below-horizon",
    "A receiver tilted 45 degrees whose plane z = 1 + y cuts the light along y = 0 (part of the "
    "light below its horizon) while the polygon stays below z = 0.85, turned about z so its horizon "
    "line is parallel to no light edge, with a box above it.",
    [("floor", [FLOOR]),
     ("tilted-panel", rotated_z([[[-0.6, -0.8, 0.2], [0.6, -0.8, 0.2], [0.6, -0.15, 0.85], [-0.6, -0.15, 0.85]]],
                                0.35, (0.0, 0.0))),
     ("box", box((-0.15, -0.45, 0.86), (0.15, -0.3, 0.92)))])

SCENES["room-1mm"] = scaled_scene(scene(
    "room-1mm", "The two-box base scene scaled by 1e-3: a 4 mm floor, a 1 mm light.", BASE), 1e-3)

SCENES["room-1km"] = scaled_scene(scene(
    "room-1km", "The two-box base scene scaled by 1e3: a 4 km floor, a 1 km light.", BASE), 1e3)

SCENES["translated-1e6"] = scaled_scene(scene(
    "translated-1e6", "The two-box base scene moved by (1e6, -1e6, 1e6) m.", BASE), 1.0,
    (1e6, -1e6, 1e6))


def stack():
    boxes = []
    z = 0.0
    for i in range(3):
        h = 0.08
        half = 0.22 - 0.03 * i
        polys = box((-half, -half, z), (half, half, z + h))
        boxes.append(("box-%d" % i, rotated_z(polys, 0.25 * i, (0.0, 0.0))))
        z += h
    return boxes


SCENES["box-stack"] = scene(
    "box-stack",
    "Three boxes stacked on the floor, each resting on the one below, each smaller and turned "
    "0.25 rad further about z: contacts between boxes and deep EEE interplay of their edges.",
    [("floor", [FLOOR])] + stack())


def stepped_tower():
    """Four boxes of clutter-dense-1500 (seed 10000) stacked on its floor, each smaller than the
    one below, where they stand in that scene (moved, they no longer show the case)."""
    sizes = [(1.119725, 1.243983, 2.619839, 2.733631, 0.0, 0.06),
             (1.152633, 1.227364, 2.64077, 2.720291, 0.06, 0.16),
             (1.158911, 1.221215, 2.655485, 2.713983, 0.16, 0.3),
             (1.162634, 1.213995, 2.668746, 2.708702, 0.3, 0.42)]
    # That scene's own face order and vertex order (tools/make_scenes.py): with
    # box()'s, the polylines end differently and the case is gone.
    spec = importlib.util.spec_from_file_location("clutter", os.path.join(HERE, "..", "..", "tools", "make_scenes.py"))
    clutter = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(clutter)
    # One object, as there (an object's own edges are never paired as crossing).
    return [("tower", [[list(v) for v in f] for x0, x1, y0, y1, z0, z1 in sizes
                       for f in clutter.box_faces((x0, y0, z0), (x1, y1, z1))])]


SCENES["stepped-tower"] = scene(
    "stepped-tower",
    "Four boxes of clutter-dense-1500 stacked on the floor, each smaller than the one below, under "
    "its 1 x 1 m ceiling light at z = 2.99: where the shadows of the bottom box's top edge, the "
    "third box's top edge and the top box's vertical edge cross, EEE curves of a light edge and of "
    "three occluder edges end at one EEEE line, their polylines a hair apart (session 25). Its own "
    "floor (5 x 4 m) and light, those of clutter-dense-1500.",
    [("floor", [rect(0.0, 0.0, 5.0, 4.0, 0.0, True)])] + stepped_tower(),
    light=[[2.0, 2.5, 2.99], [3.0, 2.5, 2.99], [3.0, 1.5, 2.99], [2.0, 1.5, 2.99]])


# Two stacks of two boxes of clutter-dense-1500 (seed 10000), their polygons
# as that scene writes them: a turned stack floating at z = 0.62 (on a table
# there) and a small box on a low box on the floor.
CLUTTER_TURNED_STACK = [
        [[3.455867, 1.032566, 0.62], [3.552957, 0.996243, 0.62], [3.552957, 0.996243, 0.73], [3.455867, 1.032566, 0.73]],
        [[3.552957, 0.996243, 0.62], [3.580457, 1.069751, 0.62], [3.580457, 1.069751, 0.73], [3.552957, 0.996243, 0.73]],
        [[3.580457, 1.069751, 0.62], [3.483367, 1.106074, 0.62], [3.483367, 1.106074, 0.73], [3.580457, 1.069751, 0.73]],
        [[3.483367, 1.106074, 0.62], [3.455867, 1.032566, 0.62], [3.455867, 1.032566, 0.73], [3.483367, 1.106074, 0.73]],
        [[3.483367, 1.106074, 0.62], [3.580457, 1.069751, 0.62], [3.552957, 0.996243, 0.62], [3.455867, 1.032566, 0.62]],
        [[3.455867, 1.032566, 0.73], [3.552957, 0.996243, 0.73], [3.580457, 1.069751, 0.73], [3.483367, 1.106074, 0.73]],
        [[3.468066, 1.035011, 0.73], [3.549198, 1.004658, 0.73], [3.549198, 1.004658, 0.8], [3.468066, 1.035011, 0.8]],
        [[3.549198, 1.004658, 0.73], [3.569489, 1.058898, 0.73], [3.569489, 1.058898, 0.8], [3.549198, 1.004658, 0.8]],
        [[3.569489, 1.058898, 0.73], [3.488358, 1.08925, 0.73], [3.488358, 1.08925, 0.8], [3.569489, 1.058898, 0.8]],
        [[3.488358, 1.08925, 0.73], [3.468066, 1.035011, 0.73], [3.468066, 1.035011, 0.8], [3.488358, 1.08925, 0.8]],
        [[3.488358, 1.08925, 0.73], [3.569489, 1.058898, 0.73], [3.549198, 1.004658, 0.73], [3.468066, 1.035011, 0.73]],
        [[3.468066, 1.035011, 0.8], [3.549198, 1.004658, 0.8], [3.569489, 1.058898, 0.8], [3.488358, 1.08925, 0.8]]]
CLUTTER_LOW_STACK = [
        [[3.767705, 0.816945, 0.06], [3.767705, 0.94709, 0.06], [3.767705, 0.94709, 0.0], [3.767705, 0.816945, 0.0]],
        [[3.859355, 0.816945, 0.0], [3.859355, 0.94709, 0.0], [3.859355, 0.94709, 0.06], [3.859355, 0.816945, 0.06]],
        [[3.859355, 0.816945, 0.0], [3.859355, 0.816945, 0.06], [3.767705, 0.816945, 0.06], [3.767705, 0.816945, 0.0]],
        [[3.767705, 0.94709, 0.0], [3.767705, 0.94709, 0.06], [3.859355, 0.94709, 0.06], [3.859355, 0.94709, 0.0]],
        [[3.767705, 0.94709, 0.0], [3.859355, 0.94709, 0.0], [3.859355, 0.816945, 0.0], [3.767705, 0.816945, 0.0]],
        [[3.767705, 0.816945, 0.06], [3.859355, 0.816945, 0.06], [3.859355, 0.94709, 0.06], [3.767705, 0.94709, 0.06]],
        [[3.778599, 0.822047, 0.13], [3.778599, 0.934788, 0.13], [3.778599, 0.934788, 0.06], [3.778599, 0.822047, 0.06]],
        [[3.834995, 0.822047, 0.06], [3.834995, 0.934788, 0.06], [3.834995, 0.934788, 0.13], [3.834995, 0.822047, 0.13]],
        [[3.834995, 0.822047, 0.06], [3.834995, 0.822047, 0.13], [3.778599, 0.822047, 0.13], [3.778599, 0.822047, 0.06]],
        [[3.778599, 0.934788, 0.06], [3.778599, 0.934788, 0.13], [3.834995, 0.934788, 0.13], [3.834995, 0.934788, 0.06]],
        [[3.778599, 0.934788, 0.06], [3.834995, 0.934788, 0.06], [3.834995, 0.822047, 0.06], [3.778599, 0.822047, 0.06]],
        [[3.778599, 0.822047, 0.13], [3.834995, 0.822047, 0.13], [3.834995, 0.934788, 0.13], [3.778599, 0.934788, 0.13]]]

SCENES["eee-island"] = scene(
    "eee-island",
    "Two stacks of two boxes of clutter-dense-1500 under its ceiling light, in that scene's "
    "coordinates: the lines meeting the top box's vertical edge, the edge under it and the low "
    "box's top edge (an EEE surface of three occluder edges) reach the floor unblocked only over "
    "a stretch of 5e-4 of their parameter between the light's edge and the small box's edge, "
    "narrower than the step of the initial samples (session 25). Its own floor (5 x 4 m) and "
    "light, those of clutter-dense-1500.",
    [("floor", [rect(0.0, 0.0, 5.0, 4.0, 0.0, True)]), ("turned-stack", CLUTTER_TURNED_STACK),
     ("low-stack", CLUTTER_LOW_STACK)],
    light=[[2.0, 2.5, 2.99], [3.0, 2.5, 2.99], [3.0, 1.5, 2.99], [2.0, 1.5, 2.99]])


def open_box(lo, hi):
    """A box without its side face at y = lo.y: an open surface."""
    faces = box(lo, hi)
    del faces[2]
    return faces


SCENES["open-box"] = scene(
    "open-box",
    "A box over the floor with its side face at y = -0.4 left out (session 27): seen from the plane of "
    "the missing face, the rim's edges line up as a face's would, and those events were not cast "
    "(session 25, an open surface's rim); two floor faces held two aspects.",
    [("floor", [FLOOR]), ("open-box", open_box((0.3, -0.4, 0.3), (0.7, 0.2, 0.6)))])

SCENES["open-box-moving"] = scene(
    "open-box-moving",
    "open-box moving over three frames (0.1 m along x, then turned 20 degrees about z): the rim's "
    "events move with it, and the incremental update casts them as a full build does.",
    [("floor", [FLOOR]),
     ("open-box", {"polygons": open_box((0.3, -0.4, 0.3), (0.7, 0.2, 0.6)), "dynamic": True,
                   "poses": [translation(0, 0, 0), translation(0.1, 0, 0),
                             {"translate": [0.1, 0, 0], "rotate": {"axis": [0, 0, 1], "degrees": 20.0}}]})])

def turned_about(polygons, axis, degrees, centre):
    """The polygons turned by `degrees` about `axis` through `centre` (Rodrigues' formula)."""
    length = math.sqrt(sum(a * a for a in axis))
    k = [a / length for a in axis]
    c, s_ = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))

    def turn(v):
        p = [v[i] - centre[i] for i in range(3)]
        d = sum(k[i] * p[i] for i in range(3))
        cross = [k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]]
        return [centre[i] + p[i] * c + cross[i] * s_ + k[i] * d * (1 - c) for i in range(3)]

    return mapped(polygons, turn)


SCENES["open-box-turned"] = scene(
    "open-box-turned",
    "open-box turned 15 degrees about the axis (1, 2, 3) through (0.5, -0.1, 0.45) (session 27): its "
    "rim's corners, rounded, are coplanar only to within rounding; like a polygon's, the missing "
    "face's events then come from each corner's triangle (without them three floor faces held two "
    "aspects).",
    [("floor", [FLOOR]),
     ("open-box", turned_about(open_box((0.3, -0.4, 0.3), (0.7, 0.2, 0.6)), (1, 2, 3), 15.0, (0.5, -0.1, 0.45)))])

def boxes_of(polygons):
    """The boxes of an object: its polygons joined by shared vertices, each a list of polygon
    indices, in the order of their first polygon."""
    parent = list(range(len(polygons)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    first = {}
    for i, p in enumerate(polygons):
        for v in p:
            parent[root(i)] = root(first.setdefault(tuple(v), i))
    boxes = {}
    for i in range(len(polygons)):
        boxes.setdefault(root(i), []).append(i)
    return list(boxes.values())


def holds(polygons, box, point):
    """Whether the bounds of the polygons `box` (indices) hold the 3D point."""
    corners = [v for i in box for v in polygons[i]]
    return all(min(v[k] for v in corners) <= point[k] <= max(v[k] for v in corners) for k in range(3))


def cut_out(name, description, path, x0, x1, y0, y1, leave_out=()):
    """A scene of the floor of a generated scene (its first polygon), its lights, and every static
    box of it (a set of polygons joined by shared vertices) that reaches over the window, as it
    stands there, but the boxes whose bounds hold any of the points `leave_out`."""
    with open(os.path.join(HERE, "..", path)) as f:
        whole = json.load(f)
    objects = [("floor", [whole["objects"][0]["polygons"][0]])]
    for o in whole["objects"][1:]:
        if "poses" in o:
            continue
        polygons = o["polygons"]
        near = [box for box in boxes_of(polygons)
                if any(max(v[0] for v in polygons[i]) >= x0 and min(v[0] for v in polygons[i]) <= x1 and
                       max(v[1] for v in polygons[i]) >= y0 and min(v[1] for v in polygons[i]) <= y1
                       for i in box)
                and not any(holds(polygons, box, point) for point in leave_out)]
        kept = [polygons[i] for i in sorted(i for box in near for i in box)]
        if kept:
            objects.append((o["name"], kept))
    cut = scene(name, description, objects)
    cut["lights"] = whole["lights"]
    return cut


def with_moving_box(cut, name, description, point, poses):
    """A copy of a cut-out in which the box whose bounds hold `point` is an object of its own, dynamic,
    with `poses`."""
    moved = json.loads(json.dumps(cut))
    moved["name"] = name
    moved["description"] = description
    for o in moved["objects"]:
        polygons = o["polygons"]
        for box in boxes_of(polygons):
            if holds(polygons, box, point):
                o["polygons"] = [p for i, p in enumerate(polygons) if i not in box]
                moved["objects"].append({"name": "moving-box", "dynamic": True, "poses": poses,
                                         "polygons": [polygons[i] for i in box]})
                return moved
    raise ValueError(name + ": no box holds " + str(point))


SCENES["clutter-1000-corner"] = cut_out(
    "clutter-1000-corner",
    "The floor, both lights and the boxes of clutter-1000 near x 2.3-5, y 0-1.2, as they stand "
    "there (109 polygons, session 26): on the floor a loop of light born across an EEE event is "
    "cut by an occluder edge that the neighbour's aspect names in its other loop only, and on a "
    "leg's side (polygon 8) a strip event (a seat edge parallel to a light edge) changes two "
    "stretches of the strip at once, on both sides of another leg's image.",
    "clutter-1000.scene.json", 2.3, 5.0, 0.0, 1.2)

SCENES["clutter-1000-legs"] = cut_out(
    "clutter-1000-legs",
    "The floor, both lights and the boxes of clutter-1000 near a chair leg and a table leg at "
    "x 8.85-9.2, y 3.6-3.8, as they stand there (25 polygons, session 26): the chair leg's top "
    "corner, under its seat, shadows no floor point, but the lines through it bound an EEE family "
    "of light 0's edge 1 with the chair leg's and the table leg's vertical edges, which shadows "
    "the floor. Asked for the floor alone (--receivers 0), the mesh lacked that family.",
    "clutter-1000.scene.json", 8.85, 9.2, 3.6, 3.8)

SCENES["clutter-dense-1500-stack"] = cut_out(
    "clutter-dense-1500-stack",
    "The floor, the light and the three boxes of clutter-dense-1500 near x 4.30-4.45, "
    "y 3.17-3.25, as they stand there (19 polygons, session 26): on the side of the bottom box "
    "towards the light (polygon 15) the trace of the EEE surface of the light's edge 1 with the "
    "box's top edge and the vertical edge of the box stacked on it runs down to where the side "
    "stands on the floor. The lines there are steep to the side: bisected until the two "
    "receivers' hits were close, the trace stopped 4.5e-7 m above the bottom edge, its overshoot "
    "past the floor's line refused as too long, and the faces on its two sides were one.",
    "clutter-dense-1500.scene.json", 4.30, 4.45, 3.17, 3.25)


SCENES["clutter-dense-1500-parallel"] = cut_out(
    "clutter-dense-1500-parallel",
    "The floor, the light and the boxes of clutter-dense-1500 near x 0.54-1.05, y 0.45-0.60, as "
    "they stand there (37 polygons, session 27): a low box's vertical edge A, the top edge C of a "
    "stacked box nearer the light and the top edge E of a taller stack behind it, C and E both "
    "along y. Every line meeting two parallel edges lies in their plane, so the lines meeting A, C "
    "and E are the pencil in that plane through the point where A pierces it; parametrised along "
    "A (the key's first edge) the family had no line at all, and on the floor near (0.566, 0.398) "
    "the curve where E's image takes over from C's was missing (one face held two aspects).",
    "clutter-dense-1500.scene.json", 0.54, 1.05, 0.45, 0.60)


SCENES["clutter-dense-1500-parallel-moving"] = with_moving_box(
    SCENES["clutter-dense-1500-parallel"], "clutter-dense-1500-parallel-moving",
    "clutter-dense-1500-parallel with the low box whose vertical edge A pierces the plane of the two "
    "parallel top edges moving along x and y over three frames (session 27): the pencil of A and "
    "the two parallel edges moves with it, and the incremental update must cast it as a full "
    "build does.",
    (0.62, 0.52, 0.1), [translation(0, 0, 0), translation(0.01, 0, 0), translation(0.01, 0.02, 0)])


SCENES["clutter-dense-1500-gap"] = cut_out(
    "clutter-dense-1500-gap",
    "The floor, the light and six boxes of clutter-dense-1500 near x 3.55-3.85, y 0.47-0.78, as "
    "they stand there (a table leg and one more box left out; 37 polygons, session 27): an EEE "
    "family of three occluder edges (a box's top edge F on the table, a hexagonal box's vertical "
    "edge G, the top edge H of the box it stands on) is visible only over 0.04 of its run, "
    "between where F crosses the plane of one of G's faces and where a box stacked on F's box "
    "starts to block it, narrower than the samples' step. The two samples around it are both "
    "blocked (one by the hexagonal box, edge-on, one by the stacked box), and a shared reason "
    "stopped the search: on the floor near (3.98, 0.30) the curve was missing.",
    "clutter-dense-1500.scene.json", 3.55, 3.85, 0.47, 0.78, leave_out=[(3.575, 0.49, 0.3), (3.81, 0.70, 0.1)])


# A small wall far from the light, in a vertical plane through it, and a turned rod near the
# light crossing that plane: the lines in the wall's plane from where its plane meets the light
# past the rod's edges (horizon events) reach the wall only 2.8 m past the rod.
FAR_WALL = [[2.5, 0, 0.0], [2.9, 0, 0.0], [2.9, 0, 0.2], [2.5, 0, 0.2]]
HIGH_LIGHT = rect(-0.5, -0.5, 0.5, 0.5, 3.0, False)
TURNED_ROD = rotated_z(box((1.0, -0.1, 2.35), (1.1, 0.1, 2.45)), math.radians(30), (1.05, 0.0))

SCENES["far-horizon"] = scene(
    "far-horizon",
    "A 0.4 x 0.2 m wall in the plane y = 0, which cuts the light, and a rod turned 30 degrees "
    "about z crossing that plane 2.8 m from the wall, near the light (session 28): the horizon "
    "line from where the plane meets the light's edge past the rod's edge was cast only four "
    "wall diagonals (1.8 m) past the rod, short of the wall, and one wall face held two aspects.",
    [("wall", [FAR_WALL]), ("rod", TURNED_ROD)], light=HIGH_LIGHT)

SCENES["far-horizon-moving"] = scene(
    "far-horizon-moving",
    "far-horizon with the rod moving over three frames (5 cm along x, then 3 cm down): the "
    "wall's horizon lines are recast from where the rod stands, as a full build casts them.",
    [("wall", [FAR_WALL]),
     ("rod", {"polygons": TURNED_ROD, "dynamic": True,
              "poses": [translation(0, 0, 0), translation(0.05, 0, 0), translation(0.05, 0, -0.03)]})],
    light=HIGH_LIGHT)


def main():
    for name, s in SCENES.items():
        path = os.path.join(HERE, name + ".scene.json")
        with open(path, "w") as out:
            out.write(json.dumps(s, indent=1) + "\n")


if __name__ == "__main__":
    main()
