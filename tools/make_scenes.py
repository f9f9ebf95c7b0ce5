#!/usr/bin/env python3
"""Deterministic generator of Penumbra's test scenes (standard library only).

Run from the repository root:

    python3 tools/make_scenes.py

It rewrites every file under data/ that it owns (the *.scene.json files, the
known-answer scenes under data/known/ and data/README.md) and prints the
polygon count of each scene.  The scenes follow /work/shared/scene-format.md
("penumbra-scene/1").

Conventions used throughout:

* lengths in metres; the z axis points up; lights face down (-z);
* every axis-aligned box is 6 quads with outward normals, ordered -x, +x, -y,
  +y, -z, +z; a box turned about z and a hexagonal prism list their side
  faces counter-clockwise (seen from above), then the bottom, then the top;
* every room is 6 quads with inward normals, ordered floor, ceiling, x=0 wall,
  x=max wall, y=0 wall, y=max wall (so the floor is polygon 0);
* objects only touch where one rests on another (legs on floors, books on
  boards, a screen on its base ...); nothing touches or is coplanar with a
  light; the dynamic box keeps a clearance from everything in all its poses
  and along the straight motion between consecutive poses.

The generator checks all of this before it writes anything and re-checks the
files it wrote after reading them back.
"""

import json
import math
import os
import random
import sys

FORMAT = "penumbra-scene/1"
RADIANCE = 100.0
DECIMALS = 6

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(REPO, "data")


# --------------------------------------------------------------------------
# Small vector helpers
# --------------------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def mul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def newell(poly):
    """Newell's normal; its length is twice the polygon's area."""
    nx = ny = nz = 0.0
    n = len(poly)
    for i in range(n):
        x0, y0, z0 = poly[i]
        x1, y1, z1 = poly[(i + 1) % n]
        nx += (y0 - y1) * (z0 + z1)
        ny += (z0 - z1) * (x0 + x1)
        nz += (x0 - x1) * (y0 + y1)
    return (nx, ny, nz)


def centroid(poly):
    n = float(len(poly))
    return (sum(p[0] for p in poly) / n,
            sum(p[1] for p in poly) / n,
            sum(p[2] for p in poly) / n)


def rotate_z_about(p, pivot, degrees):
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    x, y = p[0] - pivot[0], p[1] - pivot[1]
    return (pivot[0] + c * x - s * y, pivot[1] + s * x + c * y, p[2])


# --------------------------------------------------------------------------
# Geometry builders
# --------------------------------------------------------------------------

def axis_rect(k, coord, u0, u1, v0, v1, sign):
    """Axis-aligned rectangle in the plane x_k = coord whose normal is sign*e_k.

    (u, v) are the axes (k+1)%3 and (k+2)%3, so u x v = +e_k and the order
    (u0,v0) (u1,v0) (u1,v1) (u0,v1) is counter-clockwise about +e_k.
    """
    ku, kv = (k + 1) % 3, (k + 2) % 3
    pts = []
    for (u, v) in ((u0, v0), (u1, v0), (u1, v1), (u0, v1)):
        p = [0.0, 0.0, 0.0]
        p[k], p[ku], p[kv] = coord, u, v
        pts.append(tuple(p))
    if sign < 0:
        pts.reverse()
    return pts


def box_faces(lo, hi, inward=False):
    """6 quads of the axis-aligned box [lo, hi]: -x, +x, -y, +y, -z, +z."""
    faces = []
    s = -1 if inward else 1
    for k in range(3):
        ku, kv = (k + 1) % 3, (k + 2) % 3
        for side, c in ((-1, lo[k]), (1, hi[k])):
            faces.append(axis_rect(k, c, lo[ku], hi[ku], lo[kv], hi[kv], side * s))
    return faces


def room_faces(size):
    """Closed room [0,L]^3 with inward normals: floor, ceiling, x0, x1, y0, y1."""
    lx, ly, lz = size
    f = box_faces((0.0, 0.0, 0.0), (lx, ly, lz), inward=True)
    # box_faces order is -x, +x, -y, +y, -z, +z; reorder to floor first.
    return [f[4], f[5], f[0], f[1], f[2], f[3]]


def rotated_box_faces(cx, cy, hx, hy, z0, z1, degrees):
    """Box with footprint centre (cx, cy), half sizes (hx, hy), turned about z."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    ex, ey = (c * hx, s * hx), (-s * hy, c * hy)
    corners = []
    for (i, j) in ((-1, -1), (1, -1), (1, 1), (-1, 1)):   # counter-clockwise
        corners.append((cx + i * ex[0] + j * ey[0], cy + i * ex[1] + j * ey[1]))
    return prism_faces(corners, z0, z1)


def hex_prism_faces(cx, cy, r, z0, z1, degrees):
    corners = []
    for k in range(6):
        a = math.radians(degrees + 60.0 * k)
        corners.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return prism_faces(corners, z0, z1)


def prism_faces(corners, z0, z1):
    """Vertical prism over a convex footprint given counter-clockwise from above.

    Faces: one side quad per footprint edge (outward), then bottom, then top.
    A side quad has two (x, y) points at two heights, so it stays exactly
    planar after coordinates are rounded.
    """
    n = len(corners)
    faces = []
    for i in range(n):
        (xa, ya), (xb, yb) = corners[i], corners[(i + 1) % n]
        faces.append([(xa, ya, z0), (xb, yb, z0), (xb, yb, z1), (xa, ya, z1)])
    faces.append([(x, y, z0) for (x, y) in reversed(corners)])
    faces.append([(x, y, z1) for (x, y) in corners])
    return faces


def light_square(cx, cy, z, sx, sy):
    """Rectangle light at height z facing down (-z)."""
    return axis_rect(2, z, cx - sx / 2, cx + sx / 2, cy - sy / 2, cy + sy / 2, -1)


# --------------------------------------------------------------------------
# Solids: a footprint (centre, half sizes, angle about z) and a z range.
# They carry the polygons and are what the overlap checks work on.
# --------------------------------------------------------------------------

class Solid:
    def __init__(self, label, cx, cy, hx, hy, z0, z1, degrees=0.0, kind="box"):
        self.label = label
        self.cx, self.cy, self.hx, self.hy = cx, cy, hx, hy
        self.z0, self.z1 = z0, z1
        self.degrees = degrees
        self.kind = kind

    @staticmethod
    def from_box(label, lo, hi):
        return Solid(label, (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2,
                     (hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, lo[2], hi[2])

    def faces(self):
        if self.kind == "hex":
            return hex_prism_faces(self.cx, self.cy, min(self.hx, self.hy),
                                   self.z0, self.z1, self.degrees)
        if self.degrees == 0.0:
            return box_faces((self.cx - self.hx, self.cy - self.hy, self.z0),
                             (self.cx + self.hx, self.cy + self.hy, self.z1))
        return rotated_box_faces(self.cx, self.cy, self.hx, self.hy,
                                 self.z0, self.z1, self.degrees)

    def moved(self, dx, dy, dz, ddeg):
        return Solid(self.label, self.cx + dx, self.cy + dy, self.hx, self.hy,
                     self.z0 + dz, self.z1 + dz, self.degrees + ddeg, self.kind)

    def corners2d(self):
        a = math.radians(self.degrees)
        c, s = math.cos(a), math.sin(a)
        return [(self.cx + i * c * self.hx - j * s * self.hy,
                 self.cy + i * s * self.hx + j * c * self.hy)
                for (i, j) in ((-1, -1), (1, -1), (1, 1), (-1, 1))]

    def axes2d(self):
        a = math.radians(self.degrees)
        return [(math.cos(a), math.sin(a)), (-math.sin(a), math.cos(a))]

    def aabb2d(self):
        cs = self.corners2d()
        xs, ys = [p[0] for p in cs], [p[1] for p in cs]
        return min(xs), min(ys), max(xs), max(ys)


def separation(a, b):
    """A lower bound on the distance between two solids (negative: overlap).

    The largest gap of their projections on the z axis and on the four
    footprint edge normals (separating-axis theorem for convex prisms).  A
    positive value d proves the solids are at least d apart.
    """
    best = max(a.z0 - b.z1, b.z0 - a.z1)
    ca, cb = a.corners2d(), b.corners2d()
    for ax in a.axes2d() + b.axes2d():
        pa = [p[0] * ax[0] + p[1] * ax[1] for p in ca]
        pb = [p[0] * ax[0] + p[1] * ax[1] for p in cb]
        best = max(best, min(pa) - max(pb), min(pb) - max(pa))
    return best


def xy_contains(outer, inner, margin=0.0):
    """True when inner's footprint lies inside outer's footprint."""
    a = math.radians(outer.degrees)
    c, s = math.cos(a), math.sin(a)
    for (x, y) in inner.corners2d():
        dx, dy = x - outer.cx, y - outer.cy
        u, v = c * dx + s * dy, -s * dx + c * dy
        if abs(u) > outer.hx - margin + 1e-9 or abs(v) > outer.hy - margin + 1e-9:
            return False
    return True


# --------------------------------------------------------------------------
# Furniture (each returns a list of Solids)
# --------------------------------------------------------------------------

def desk(label, x0, y0, x1, y1, top=0.75, slab=0.03, leg=0.05, inset=0.03):
    parts = [Solid.from_box(label + " top", (x0, y0, top - slab), (x1, y1, top))]
    for (lx, ly) in ((x0 + inset, y0 + inset), (x1 - inset - leg, y0 + inset),
                     (x1 - inset - leg, y1 - inset - leg), (x0 + inset, y1 - inset - leg)):
        parts.append(Solid.from_box(label + " leg", (lx, ly, 0.0),
                                    (lx + leg, ly + leg, top - slab)))
    return parts


def chair(label, x0, y0, x1, y1, back, seat=0.43, slab=0.03, leg=0.04,
          back_height=0.45, back_thick=0.03):
    """A chair: 4 legs, a seat slab, a backrest resting on the seat's `back` edge
    ('-x', '+x', '-y' or '+y')."""
    parts = []
    for (lx, ly) in ((x0, y0), (x1 - leg, y0), (x1 - leg, y1 - leg), (x0, y1 - leg)):
        parts.append(Solid.from_box(label + " leg", (lx, ly, 0.0), (lx + leg, ly + leg, seat)))
    top = seat + slab
    parts.append(Solid.from_box(label + " seat", (x0, y0, seat), (x1, y1, top)))
    bx0, by0, bx1, by1 = x0, y0, x1, y1
    if back == "-x":
        bx1 = x0 + back_thick
    elif back == "+x":
        bx0 = x1 - back_thick
    elif back == "-y":
        by1 = y0 + back_thick
    else:
        by0 = y1 - back_thick
    parts.append(Solid.from_box(label + " back", (bx0, by0, top), (bx1, by1, top + back_height)))
    return parts


def bookcase(label, x0, y0, x1, y1, front, boards=(0.30, 0.80, 1.58), height=1.60,
             side=0.02, board=0.02):
    """Two side panels from the floor and boards between them.  `front` is the
    open side, '-x' or '-y'; the panels are at the two ends of the other axis.
    Returns (solids, board_tops) where board_tops are the heights books stand on."""
    parts = []
    if front == "-y":      # panels at the x ends
        parts.append(Solid.from_box(label + " side", (x0, y0, 0.0), (x0 + side, y1, height)))
        parts.append(Solid.from_box(label + " side", (x1 - side, y0, 0.0), (x1, y1, height)))
        for z in boards:
            parts.append(Solid.from_box(label + " board", (x0 + side, y0, z), (x1 - side, y1, z + board)))
    else:                  # front '-x': panels at the y ends
        parts.append(Solid.from_box(label + " side", (x0, y0, 0.0), (x1, y0 + side, height)))
        parts.append(Solid.from_box(label + " side", (x0, y1 - side, 0.0), (x1, y1, height)))
        for z in boards:
            parts.append(Solid.from_box(label + " board", (x0, y0 + side, z), (x1, y1 - side, z + board)))
    return parts, [z + board for z in boards]


def books_row(label, along, start, fixed0, fixed1, z, specs, gap=0.012):
    """Books standing side by side.  along='y': spines run along x in
    [fixed0, fixed1] and the books follow one another in +y from `start`;
    along='x' likewise.  specs: (thickness, height) per book."""
    parts = []
    p = start
    for (t, h) in specs:
        if along == "y":
            parts.append(Solid.from_box(label, (fixed0, p, z), (fixed1, p + t, z + h)))
        else:
            parts.append(Solid.from_box(label, (p, fixed0, z), (p + t, fixed1, z + h)))
        p += t + gap
    return parts


# --------------------------------------------------------------------------
# Scene assembly
# --------------------------------------------------------------------------

class SceneBuilder:
    def __init__(self, name, description, room_size):
        self.name = name
        self.description = description
        self.room_size = room_size
        self.lights = []
        self.objects = []          # dicts written to JSON (polygons kept as tuples)
        self.static_solids = []    # for overlap checks
        self.loose_quads = []      # (label, Solid-like thin slab) single quads
        self.dynamic = None        # (solid, poses)
        self.objects.append({"name": "room",
                             "description": "closed room %g x %g x %g m, inward faces: floor, ceiling, walls x=0, x=%g, y=0, y=%g"
                             % (room_size[0], room_size[1], room_size[2], room_size[0], room_size[1]),
                             "polygons": room_faces(room_size)})

    def add_light(self, name, polygon, description=None):
        light = {"name": name, "polygon": polygon, "radiance": RADIANCE}
        if description:
            light["description"] = description
        self.lights.append(light)

    def add_solids(self, name, solids, description=None):
        polys = []
        for s in solids:
            polys.extend(s.faces())
        obj = {"name": name}
        if description:
            obj["description"] = description
        obj["polygons"] = polys
        self.objects.append(obj)
        self.static_solids.extend(solids)

    def add_quad(self, name, quad, slab, description=None):
        """A single quad; `slab` is a zero-thickness Solid used for overlap checks."""
        obj = {"name": name}
        if description:
            obj["description"] = description
        obj["polygons"] = [quad]
        self.objects.append(obj)
        self.static_solids.append(slab)

    def add_dynamic(self, name, solid, poses, description):
        """poses: list of (dx, dy, dz, degrees about z through the box centre)."""
        json_poses = []
        for (dx, dy, dz, deg) in poses:
            p = {"translate": [dx, dy, dz]}
            if deg:
                p["rotate"] = {"axis": [0, 0, 1], "degrees": deg}
                p["pivot"] = [solid.cx, solid.cy, (solid.z0 + solid.z1) / 2]
            json_poses.append(p)
        self.objects.append({"name": name, "description": description,
                             "polygons": solid.faces(), "dynamic": True,
                             "poses": json_poses})
        self.dynamic = (solid, poses)

    def polygon_count(self):
        return sum(len(o["polygons"]) for o in self.objects)

    def to_json(self):
        return {"format": FORMAT, "name": self.name, "description": self.description,
                "lights": self.lights, "objects": self.objects}


# --------------------------------------------------------------------------
# Checks on the built model (before writing)
# --------------------------------------------------------------------------

class CheckError(Exception):
    pass


def check_layout(sb, clearance=0.02, sweep_clearance=0.005, sweep_steps=24):
    """No interpenetration, everything inside the room, lights untouched,
    dynamic box clear of everything at every pose and along the motion."""
    L = sb.room_size
    solids = sb.static_solids
    # inside the room (touching walls/floor is allowed)
    for s in solids:
        x0, y0, x1, y1 = s.aabb2d()
        if x0 < -1e-9 or y0 < -1e-9 or x1 > L[0] + 1e-9 or y1 > L[1] + 1e-9 \
                or s.z0 < -1e-9 or s.z1 > L[2] + 1e-9:
            raise CheckError("%s: %s leaves the room" % (sb.name, s.label))
    # pairwise: touching allowed, overlap not (spatial hash on the footprint)
    cell = 0.5
    buckets = {}
    for i, s in enumerate(solids):
        x0, y0, x1, y1 = s.aabb2d()
        for gx in range(int(math.floor(x0 / cell)), int(math.floor(x1 / cell)) + 1):
            for gy in range(int(math.floor(y0 / cell)), int(math.floor(y1 / cell)) + 1):
                buckets.setdefault((gx, gy), []).append(i)
    seen = set()
    for idx in buckets.values():
        for a in range(len(idx)):
            for b in range(a + 1, len(idx)):
                i, j = idx[a], idx[b]
                if (i, j) in seen:
                    continue
                seen.add((i, j))
                if separation(solids[i], solids[j]) < -1e-9:
                    raise CheckError("%s: %s overlaps %s" % (sb.name, solids[i].label, solids[j].label))
    # lights: nothing within 5 cm of a light (the room's ceiling is the only
    # polygon allowed closer, and it is not coplanar)
    for light in sb.lights:
        lz = light["polygon"][0][2]
        ls = Solid("light", *light_bounds(light["polygon"]))
        for s in solids:
            if separation(ls, s) < 0.05:
                raise CheckError("%s: %s too close to light %s" % (sb.name, s.label, light["name"]))
    # dynamic object
    if sb.dynamic:
        base, poses = sb.dynamic
        for light in sb.lights:
            ls = Solid("light", *light_bounds(light["polygon"]))
            for p in poses:
                if separation(ls, base.moved(*p)) < 0.05:
                    raise CheckError("%s: dynamic box too close to the light" % sb.name)
        for k, p in enumerate(poses):
            moved = base.moved(*p)
            x0, y0, x1, y1 = moved.aabb2d()
            if min(x0, y0, moved.z0) < clearance or x1 > L[0] - clearance or \
                    y1 > L[1] - clearance or moved.z1 > L[2] - clearance:
                raise CheckError("%s: dynamic box pose %d too close to the room" % (sb.name, k))
            for s in solids:
                d = separation(moved, s)
                if d < clearance:
                    raise CheckError("%s: dynamic box pose %d is %.4f m from %s" % (sb.name, k, d, s.label))
        for k in range(len(poses) - 1):
            p, q = poses[k], poses[k + 1]
            for t in range(1, sweep_steps):
                f = t / float(sweep_steps)
                m = base.moved(*[p[i] + f * (q[i] - p[i]) for i in range(4)])
                for s in solids:
                    if separation(m, s) < sweep_clearance:
                        raise CheckError("%s: dynamic box between poses %d and %d comes near %s"
                                         % (sb.name, k, k + 1, s.label))


def light_bounds(poly):
    xs = [p[0] for p in poly]
    ys = [p[1] for p in poly]
    zs = [p[2] for p in poly]
    return ((min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2,
            (max(xs) - min(xs)) / 2, (max(ys) - min(ys)) / 2, min(zs), max(zs))


def min_clearance(sb, pose_index):
    base, poses = sb.dynamic
    moved = base.moved(*poses[pose_index])
    best = None
    for s in sb.static_solids:
        d = separation(moved, s)
        if best is None or d < best[0]:
            best = (d, s.label)
    return best


# --------------------------------------------------------------------------
# Checks on the written file (after reading it back)
# --------------------------------------------------------------------------

ALLOWED_TOP = {"format", "name", "description", "lights", "objects"}
ALLOWED_LIGHT = {"name", "description", "polygon", "radiance"}
ALLOWED_OBJECT = {"name", "description", "polygons", "mesh", "transform", "dynamic", "poses"}
ALLOWED_POSE = {"scale", "rotate", "translate", "pivot"}
ALLOWED_ROTATE = {"axis", "degrees", "pivot"}


def apply_pose(polys, pose):
    """Rotation about z (the only kind used here) about the pivot, then translation."""
    pts = [p for poly in polys for p in poly]
    if "pivot" in pose:
        pivot = pose["pivot"]
    else:
        lo = [min(p[i] for p in pts) for i in range(3)]
        hi = [max(p[i] for p in pts) for i in range(3)]
        pivot = [(lo[i] + hi[i]) / 2 for i in range(3)]
    deg = 0.0
    if "rotate" in pose:
        r = pose["rotate"]
        if list(r["axis"]) != [0, 0, 1]:
            raise CheckError("only rotations about +z are generated")
        deg = r["degrees"]
        pivot = r.get("pivot", pivot)
    t = pose.get("translate", [0, 0, 0])
    out = []
    for poly in polys:
        q = []
        for p in poly:
            if deg:
                p = rotate_z_about(p, pivot, deg)
            q.append(add(p, t))
        out.append(q)
    return out


def validate_file(path):
    """Reads a written scene back and checks it against the contract.
    Returns a summary dict."""
    with open(path) as f:
        scene = json.load(f)
    where = os.path.relpath(path, REPO)

    def fail(msg):
        raise CheckError("%s: %s" % (where, msg))

    if set(scene) - ALLOWED_TOP:
        fail("unknown members %s" % sorted(set(scene) - ALLOWED_TOP))
    if scene.get("format") != FORMAT:
        fail("bad format tag")
    if not scene.get("lights") or not scene.get("objects"):
        fail("lights and objects must be non-empty")

    def as_pts(poly, what):
        if len(poly) < 3:
            fail("%s has fewer than 3 vertices" % what)
        out = []
        for v in poly:
            if len(v) != 3 or not all(isinstance(c, (int, float)) and math.isfinite(c) for c in v):
                fail("%s has a bad vertex %r" % (what, v))
            out.append(tuple(float(c) for c in v))
        return out

    lights = []
    for li, light in enumerate(scene["lights"]):
        if set(light) - ALLOWED_LIGHT:
            fail("light %d: unknown members" % li)
        r = light["radiance"]
        if not (isinstance(r, (int, float)) and math.isfinite(r) and r > 0):
            fail("light %d: bad radiance" % li)
        lights.append(as_pts(light["polygon"], "light %r" % light["name"]))

    objects = []      # (name, polys at each frame)
    frames = 1
    pid = 0
    dynamic_names = []
    for obj in scene["objects"]:
        if set(obj) - ALLOWED_OBJECT:
            fail("object %r: unknown members %s" % (obj.get("name"), sorted(set(obj) - ALLOWED_OBJECT)))
        if "polygons" not in obj or "mesh" in obj:
            fail("object %r: generated scenes use inline polygons" % obj.get("name"))
        if not obj["polygons"]:
            fail("object %r: no polygons" % obj["name"])
        polys = []
        for k, poly in enumerate(obj["polygons"]):
            polys.append(as_pts(poly, "object %r polygon %d (PolygonId %d)" % (obj["name"], k, pid)))
            pid += 1
        if obj.get("dynamic"):
            poses = obj.get("poses") or []
            if not poses:
                fail("dynamic object %r without poses" % obj["name"])
            for pose in poses:
                if set(pose) - ALLOWED_POSE or set(pose.get("rotate", {})) - ALLOWED_ROTATE:
                    fail("object %r: unknown pose members" % obj["name"])
            frames = max(frames, len(poses))
            objects.append((obj["name"], [apply_pose(polys, p) for p in poses], obj["polygons"]))
            dynamic_names.append(obj["name"])
        else:
            if "poses" in obj:
                fail("static object %r has poses" % obj["name"])
            objects.append((obj["name"], [polys], obj["polygons"]))
    # scene size over all frames
    pts = [p for l in lights for p in l]
    for (_, per_frame, _) in objects:
        for polys in per_frame:
            pts.extend(p for poly in polys for p in poly)
    lo = [min(p[i] for p in pts) for i in range(3)]
    hi = [max(p[i] for p in pts) for i in range(3)]
    size = norm(sub(hi, lo))

    def check_poly(poly, what, planar_tol):
        n = newell(poly)
        area = norm(n) / 2
        if not area > 1e-12 * size * size or area < 1e-6:
            fail("%s is degenerate (area %g)" % (what, area))
        u = mul(n, 1.0 / norm(n))
        c = centroid(poly)
        dev = max(abs(dot(sub(p, c), u)) for p in poly)
        if dev > planar_tol:
            fail("%s is not planar (%g)" % (what, dev))
        return u, c

    for li, l in enumerate(lights):
        u, c = check_poly(l, "light %d" % li, 0.0)
        # convex: all turns the same way about the normal
        for i in range(len(l)):
            t = cross(sub(l[(i + 1) % len(l)], l[i]), sub(l[(i + 2) % len(l)], l[(i + 1) % len(l)]))
            if dot(t, u) <= 0:
                fail("light %d is not strictly convex" % li)
        if u[2] > -0.999999:
            fail("light %d does not face down" % li)

    pid = 0
    for oi, (name, per_frame, raw) in enumerate(objects):
        for fi, polys in enumerate(per_frame):
            for k, poly in enumerate(polys):
                what = "object %r polygon %d (PolygonId %d) frame %d" % (name, k, pid + k, fi)
                # a baked polygon must be planar to rounding; a posed one to 1e-9 m
                u, c = check_poly(poly, what, 1e-9 * size if fi == 0 or len(per_frame) == 1 else 1e-6 * size)
                for li, l in enumerate(lights):
                    lu, lc = newell_unit(l), centroid(l)
                    if all(abs(dot(sub(p, lc), lu)) <= 1e-6 * size for p in poly):
                        fail("%s lies in the plane of light %d" % (what, li))
        pid += len(raw)
    # the room: first object, inward normals
    name, per_frame, _ = objects[0]
    if name != "room":
        fail("first object must be the room")
    room = per_frame[0]
    rc = centroid([p for poly in room for p in poly])
    for k, poly in enumerate(room):
        if dot(newell(poly), sub(rc, centroid(poly))) <= 0:
            fail("room polygon %d faces out of the room" % k)
    return {"polygons": pid, "frames": frames, "lights": len(lights), "size": size,
            "dynamic": dynamic_names, "scene": scene}


def newell_unit(poly):
    n = newell(poly)
    return mul(n, 1.0 / norm(n))


def check_closed_solids(sb):
    """Every face of every solid points away from the solid's centre."""
    for s in sb.static_solids + ([sb.dynamic[0]] if sb.dynamic else []):
        if s.hx == 0 or s.hy == 0 or s.z0 == s.z1:
            continue   # zero-thickness slab standing for a single quad
        c = (s.cx, s.cy, (s.z0 + s.z1) / 2)
        for k, f in enumerate(s.faces()):
            if dot(newell(f), sub(centroid(f), c)) <= 0:
                raise CheckError("%s: %s face %d points inward" % (sb.name, s.label, k))


# --------------------------------------------------------------------------
# JSON output: indent 1, numbers rounded, a vertex or a polygon on one line
# --------------------------------------------------------------------------

def fmt_number(x):
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if not math.isfinite(x):
        raise CheckError("non-finite number")
    r = round(x, DECIMALS)
    if r == 0:
        r = 0.0
    if r == int(r):
        return "%d.0" % int(r)
    return repr(r)


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def is_flat(x):
    """A list of numbers, or a list of lists of numbers (a polygon)."""
    if not isinstance(x, (list, tuple)):
        return False
    if all(is_number(e) for e in x):
        return True
    return all(isinstance(e, (list, tuple)) and all(is_number(c) for c in e) for e in x)


def dumps(x, level=0):
    pad = " " * level
    if is_number(x) or isinstance(x, bool):
        return fmt_number(x)
    if isinstance(x, str):
        return json.dumps(x)
    if isinstance(x, dict):
        if not x:
            return "{}"
        items = ["%s %s: %s" % (pad, json.dumps(k), dumps(v, level + 1)) for k, v in x.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(x, (list, tuple)):
        if is_flat(x):
            return "[" + ", ".join(dumps(e, level + 1) for e in x) + "]"
        items = ["%s %s" % (pad, dumps(e, level + 1)) for e in x]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    raise TypeError(type(x))


def write_scene(sb, relpath):
    check_closed_solids(sb)
    check_layout(sb)
    path = os.path.join(DATA, relpath)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    text = dumps(sb.to_json()) + "\n"
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
    info = validate_file(path)
    if info["polygons"] != sb.polygon_count():
        raise CheckError("%s: polygon count changed on the way out" % relpath)
    info["file"] = relpath
    info["bytes"] = len(text)
    return info


# --------------------------------------------------------------------------
# The office (paper, Section 5: Scenes 1, 2 and 3)
# --------------------------------------------------------------------------

OFFICE_ROOM = (4.0, 3.5, 2.8)
OFFICE_LIGHT = light_square(2.0, 2.2, 2.79, 0.6, 0.6)
# floating box, 0.25 m: x 1.775..2.025, y 2.175..2.425, z 1.25..1.50 (0.5 m above the desk top)
FLOATING_BOX = Solid("floating-box", 1.9, 2.3, 0.125, 0.125, 1.25, 1.50)
TEST1_POSES = [(0.0, 0.0, 0.0, 0.0), (0.05, 0.0, 0.0, 0.0),
               (0.10, 0.0, 0.0, 10.0), (0.15, 0.0, 0.0, 0.0)]
# Test 2: down and to the right, in front of the monitor's screen, then on past
# the end of the desk to stop, turned, in front of the bookcase on the right wall.
TEST2_POSES = [(0.0, 0.0, 0.0, 0.0), (0.25, 0.03, -0.22, 0.0),
               (0.50, 0.07, -0.35, 0.0), (1.46, 0.0, -0.40, 20.0)]

TEST1_TEXT = ("Test 1 (paper Section 5): 4 frames; the box moves +x by 0, 0.05, 0.10 and "
              "0.15 m, turned 10 degrees about z (about its centre) in frame 2.")
TEST2_TEXT = ("Test 2 (paper Section 5): 4 frames; the box drops and moves right, to 2.5 cm "
              "in front of the monitor's screen in frame 2, then past the desk's end to "
              "stop, turned 20 degrees, about 3 cm in front of the bookcase on the right wall "
              "in frame 3.")


def office(level, test):
    """level 1, 2, 3: the paper's Scenes 1, 2, 3 (145, 307, 475 polygons)."""
    counts = {1: 145, 2: 307, 3: 475}
    name = "office-%d" % counts[level] + ("-test2" if test == 2 else "")
    desc = ("Office after Loscos & Drettakis 1997, Section 5, Scene %d: a 4 x 3.5 x 2.8 m "
            "room lit by one 0.6 x 0.6 m ceiling panel (radiance 100, 1 cm below the "
            "ceiling, facing down); a desk with a monitor, a chair, a bookcase with books, "
            "a poster%s; a 0.25 m box floats 0.5 m above the desk. %s"
            % (level,
               {1: "", 2: ", a visitor chair, a second bookcase, more books and storage boxes",
                3: ", a visitor chair, a second bookcase, a second desk and chair, a side "
                   "table, more books and boxes"}[level],
               TEST1_TEXT if test == 1 else TEST2_TEXT))
    sb = SceneBuilder(name, desc, OFFICE_ROOM)
    sb.add_light("ceiling-panel", OFFICE_LIGHT,
                 "0.6 x 0.6 m, centre (2.0, 2.2, 2.79), normal -z")

    # --- Scene 1 -------------------------------------------------------
    sb.add_solids("desk", desk("desk", 1.2, 2.0, 2.8, 2.8),
                  "desk 1.6 x 0.8 m, top at z = 0.75 (slab 0.72..0.75) on 4 legs")
    sb.add_solids("monitor", [
        Solid.from_box("monitor base", (2.25, 2.45, 0.75), (2.55, 2.65, 0.77)),
        Solid.from_box("monitor screen", (2.05, 2.52, 0.77), (2.75, 2.58, 1.17)),
    ], "base on the desk, screen 0.7 x 0.4 m facing -y resting on the base")
    sb.add_solids("chair", chair("chair", 1.75, 1.45, 2.20, 1.90, "-y"),
                  "chair in front of the desk, seat at z = 0.46")
    bc1, bc1_tops = bookcase("bookcase", 3.55, 1.90, 3.85, 2.80, "-x")
    sb.add_solids("bookcase", bc1, "bookcase on the right wall, open towards -x, boards at "
                  "z = 0.32, 0.82, 1.60")
    sb.add_solids("books", books_row("book", "y", 1.97, 3.58, 3.80, bc1_tops[1],
                                     [(0.04, 0.28), (0.035, 0.25), (0.05, 0.30), (0.03, 0.22)]),
                  "4 books standing on the bookcase's middle board")
    sb.add_quad("poster", axis_rect(0, 0.01, 1.1, 2.0, 1.2, 1.9, +1),
                Solid("poster", 0.01, 1.55, 0.0, 0.45, 1.2, 1.9),
                "a single quad 1 cm in front of the x = 0 wall, facing +x")

    # --- Scene 2 additions (162 polygons) ------------------------------
    if level >= 2:
        sb.add_solids("visitor-chair", chair("visitor-chair", 0.55, 2.10, 1.00, 2.55, "-x"),
                      "chair facing the desk's left end")
        bc2, bc2_tops = bookcase("bookcase-2", 0.20, 3.15, 1.10, 3.45, "-y")
        sb.add_solids("bookcase-2", bc2, "bookcase on the back wall, open towards -y")
        sb.add_solids("books-2",
                      books_row("book", "x", 0.25, 3.18, 3.40, bc2_tops[0],
                                [(0.05, 0.26), (0.04, 0.30), (0.03, 0.24), (0.045, 0.28)])
                      + books_row("book", "x", 0.45, 3.18, 3.42, bc2_tops[1],
                                  [(0.035, 0.27), (0.05, 0.31), (0.04, 0.22), (0.03, 0.25)]),
                      "8 books in the second bookcase")
        sb.add_solids("books-3", books_row("book", "y", 2.05, 3.58, 3.82, bc1_tops[0],
                                           [(0.045, 0.27), (0.03, 0.24), (0.05, 0.29), (0.04, 0.23)]),
                      "4 books on the first bookcase's lower board")
        sb.add_solids("storage-boxes", [
            Solid.from_box("storage box", (2.95, 0.25, 0.0), (3.35, 0.65, 0.30)),
            Solid.from_box("storage box", (3.00, 0.30, 0.30), (3.30, 0.60, 0.50)),
            Solid.from_box("storage box", (3.45, 0.25, 0.0), (3.80, 0.60, 0.35)),
            Solid("storage box", 3.30, 0.98, 0.16, 0.12, 0.0, 0.26, 25.0),
        ], "4 boxes on the floor (one on another, one turned 25 degrees)")

    # --- Scene 3 additions (168 polygons) ------------------------------
    if level >= 3:
        sb.add_solids("desk-2", desk("desk-2", 0.20, 0.10, 1.40, 0.70, top=0.72),
                      "second desk on the y = 0 wall, top at z = 0.72")
        sb.add_solids("chair-2", chair("chair-2", 0.55, 0.85, 1.00, 1.30, "+y"),
                      "chair at the second desk")
        sb.add_solids("side-table", desk("side-table", 3.00, 3.00, 3.80, 3.40, top=0.50,
                                         leg=0.04, inset=0.02),
                      "low side table in the back right corner, top at z = 0.50")
        sb.add_solids("table-boxes", [
            Solid.from_box("box", (3.05, 3.05, 0.50), (3.30, 3.30, 0.70)),
            Solid.from_box("box", (3.08, 3.08, 0.70), (3.26, 3.26, 0.82)),
            Solid("box", 3.58, 3.20, 0.11, 0.08, 0.50, 0.66, -30.0),
        ], "3 boxes on the side table (two stacked, one turned)")
        sb.add_solids("floor-stack", [
            Solid.from_box("box", (2.20, 0.20, 0.0), (2.60, 0.60, 0.25)),
            Solid.from_box("box", (2.24, 0.24, 0.25), (2.54, 0.54, 0.45)),
            Solid("box", 2.39, 0.39, 0.10, 0.08, 0.45, 0.57, 15.0),
        ], "a stack of 3 boxes on the floor")
        sb.add_solids("desk-books", [
            Solid.from_box("book", (1.30, 2.10, 0.75), (1.55, 2.28, 0.78)),
            Solid.from_box("book", (1.32, 2.12, 0.78), (1.54, 2.27, 0.81)),
            Solid.from_box("book", (1.31, 2.11, 0.81), (1.52, 2.26, 0.835)),
            Solid.from_box("book", (0.30, 0.20, 0.72), (0.55, 0.38, 0.75)),
            Solid.from_box("book", (0.32, 0.22, 0.75), (0.53, 0.37, 0.78)),
            Solid("book", 1.10, 0.40, 0.12, 0.09, 0.72, 0.745, 20.0),
        ], "books lying flat on the two desks")

    poses = TEST1_POSES if test == 1 else TEST2_POSES
    sb.add_dynamic("floating-box", FLOATING_BOX, poses,
                   "0.25 m box, x 1.775..2.025, y 2.175..2.425, z 1.25..1.50 at pose 0. "
                   + (TEST1_TEXT if test == 1 else TEST2_TEXT))
    if sb.polygon_count() != counts[level]:
        raise CheckError("%s has %d polygons, expected %d" % (name, sb.polygon_count(), counts[level]))
    return sb


# --------------------------------------------------------------------------
# Clutter (larger rooms for timing)
# --------------------------------------------------------------------------

def clutter(target, lights, seed, cell_mm, sub_n, max_stack, table_prob, room_mm=(10000, 8000), name=None):
    """A 10 x 8 x 3 m room: a central table under the floating box, and a grid of
    cells (with jitter) each holding a table with boxes on top or stacks of boxes
    on the floor.  Built with more boxes than needed, then stack tops are taken
    away at random until the count fits, and a few top boxes become hexagonal
    prisms to land on the target exactly.  room_mm: another floor size, the
    central table and the floating box kept at its centre (a smaller room at
    the clutter of a larger one: the same shafts with fewer polygons)."""
    rng = random.Random(seed)
    R = lambda a, b: a + (b - a) * rng.random()        # uniform in [a, b)
    RI = lambda a, b: a + int(rng.random() * (b - a + 1))  # integer in [a, b]
    Lmm = (room_mm[0], room_mm[1], 3000)
    sx, sy = (Lmm[0] - 10000) / 2000.0, (Lmm[1] - 8000) / 2000.0   # m, from the 10 x 8 m layout
    name = name or "clutter-%d" % target
    sb = SceneBuilder(name, "", tuple(v / 1000.0 for v in Lmm))
    for (i, (lx, ly)) in enumerate(lights):
        sb.add_light("ceiling-panel-%d" % (i + 1), light_square(lx, ly, 2.99, 1.0, 1.0),
                     "1 x 1 m, centre (%g, %g, 2.99), normal -z" % (lx, ly))
    # central table and floating box
    sb.add_solids("central-table", desk("central-table", 4.4 + sx, 3.6 + sy, 5.6 + sx, 4.4 + sy),
                  "table 1.2 x 0.8 m under the floating box, top at z = 0.75")
    smx, smy = int(round(1000 * sx)), int(round(1000 * sy))
    reserved = (4100 + smx, 3300 + smy, 5900 + smx, 4700 + smy)   # mm, kept free of other cells

    margin = 200
    nx = (Lmm[0] - 2 * margin) // cell_mm
    ny = (Lmm[1] - 2 * margin) // cell_mm
    ox = (Lmm[0] - nx * cell_mm) // 2
    oy = (Lmm[1] - ny * cell_mm) // 2
    cells = []       # (name, description, table solids, stacks)
    for r in range(ny):
        for c in range(nx):
            x0, y0 = ox + c * cell_mm, oy + r * cell_mm
            x1, y1 = x0 + cell_mm, y0 + cell_mm
            if x0 < reserved[2] and x1 > reserved[0] and y0 < reserved[3] and y1 > reserved[1]:
                continue
            table = []
            if rng.random() < table_prob:
                # a table filling the cell less a jittered margin
                mx0, my0 = RI(40, 90), RI(40, 90)
                mx1, my1 = RI(40, 90), RI(40, 90)
                top = 10 * RI(60, 76)
                tx0, ty0, tx1, ty1 = x0 + mx0, y0 + my0, x1 - mx1, y1 - my1
                table = desk("table", tx0 / 1000.0, ty0 / 1000.0, tx1 / 1000.0, ty1 / 1000.0,
                             top=top / 1000.0, leg=0.04, inset=0.02)
                base_z, ax0, ay0, ax1, ay1 = top, tx0 + 20, ty0 + 20, tx1 - 20, ty1 - 20
                stack_max = max(1, max_stack - 1)
            else:
                base_z, ax0, ay0, ax1, ay1 = 0, x0 + 30, y0 + 30, x1 - 30, y1 - 30
                stack_max = max_stack
            stacks = []
            sw, sh = (ax1 - ax0) / float(sub_n), (ay1 - ay0) / float(sub_n)
            for i in range(sub_n):
                for j in range(sub_n):
                    if rng.random() < 0.1:
                        continue      # an empty spot now and then
                    scx, scy = ax0 + (i + 0.5) * sw, ay0 + (j + 0.5) * sh
                    avail_x, avail_y = sw / 2 - 12, sh / 2 - 12
                    hx, hy = R(0.55, 0.95) * avail_x, R(0.55, 0.95) * avail_y
                    deg = 0.0
                    if rng.random() < 0.3:
                        deg = (1 if rng.random() < 0.5 else -1) * R(10, 40)
                        a = math.radians(deg)
                        ex = hx * abs(math.cos(a)) + hy * abs(math.sin(a))
                        ey = hx * abs(math.sin(a)) + hy * abs(math.cos(a))
                        f = min(1.0, avail_x / ex, avail_y / ey)
                        hx, hy = hx * f, hy * f
                    a = math.radians(deg)
                    ex = hx * abs(math.cos(a)) + hy * abs(math.sin(a))
                    ey = hx * abs(math.sin(a)) + hy * abs(math.cos(a))
                    cx = scx + R(-1, 1) * max(0.0, avail_x - ex)
                    cy = scy + R(-1, 1) * max(0.0, avail_y - ey)
                    z = base_z
                    stack = []
                    for level in range(RI(1, stack_max)):
                        h = 10 * RI(6, 22) if level == 0 else 10 * RI(5, 15)
                        stack.append(Solid("box", cx / 1000.0, cy / 1000.0, hx / 1000.0, hy / 1000.0,
                                           z / 1000.0, (z + h) / 1000.0, deg))
                        z += h
                        # the next box: smaller, same angle, offset inside this one
                        nhx, nhy = hx * R(0.6, 0.9), hy * R(0.6, 0.9)
                        a = math.radians(deg)
                        u, v = R(-1, 1) * (hx - nhx) * 0.8, R(-1, 1) * (hy - nhy) * 0.8
                        cx, cy = cx + math.cos(a) * u - math.sin(a) * v, cy + math.sin(a) * u + math.cos(a) * v
                        hx, hy = nhx, nhy
                    stacks.append(stack)
            cells.append(["cell-r%02d-c%02d" % (r, c), table, stacks])

    def total():
        n = 6 + 30 + 6     # room, central table, floating box
        for (_, table, stacks) in cells:
            n += 6 * len(table)
            n += sum(8 if b.kind == "hex" else 6 for st in stacks for b in st)
        return n

    capacity = total()
    if capacity < target:
        raise CheckError("%s: capacity %d below target %d" % (name, capacity, target))
    # a tenth of the stack tops become hexagonal prisms (8 polygons)
    tops = [st for (_, _, stacks) in cells for st in stacks if st]
    for st in tops:
        if rng.random() < 0.1:
            st[-1].kind = "hex"
    # take stack tops away at random until the count fits
    n = total()
    while n > target:
        live = [st for (_, _, stacks) in cells for st in stacks if st]
        st = live[int(rng.random() * len(live))]
        b = st.pop()
        n -= 8 if b.kind == "hex" else 6
    # land exactly: each box turned into a hex prism adds 2
    live = [st for (_, _, stacks) in cells for st in stacks if st and st[-1].kind == "box"]
    while n < target:
        st = live.pop(int(rng.random() * len(live)))
        st[-1].kind = "hex"
        n += 2
    for (cname, table, stacks) in cells:
        boxes = [b for st in stacks for b in st]
        if not table and not boxes:
            continue
        nb = sum(1 for b in boxes if b.kind == "box")
        nh = len(boxes) - nb
        what = ("table with " if table else "") + "%d boxes" % nb + (" and %d hexagonal prisms" % nh if nh else "")
        sb.add_solids(cname, table + boxes, what + (" on top" if table else " on the floor"))
    box = Solid("floating-box", 4.9 + sx, 4.0 + sy, 0.125, 0.125, 1.25, 1.50)
    poses = [(0.0, 0.0, 0.0, 0.0), (0.05, 0.0, 0.0, 0.0), (0.10, 0.0, 0.0, 15.0), (0.15, 0.0, 0.0, 0.0)]
    sb.add_dynamic("floating-box", box, poses,
                   "0.25 m box, x %g..%g, y %g..%g, z 1.25..1.50 at pose 0, "
                   % (4.775 + sx, 5.025 + sx, 3.875 + sy, 4.125 + sy) +
                   "0.5 m above the central table; Test-1-like: +x 0, 0.05, 0.10 (turned 15 "
                   "degrees about z), 0.15 m")
    n_boxes = sum(1 for (_, _, stacks) in cells for st in stacks for b in st)
    n_tables = sum(1 for (_, t, _) in cells if t)
    sb.description = (
        "Clutter for timing: a closed %g x %g x 3 m room, %d ceiling light%s (1 x 1 m, "
        "radiance 100, 1 cm below the ceiling), a central table with a 0.25 m box floating "
        "0.5 m above it (4 frames, Test-1-like motion), and a jittered grid of %d tables "
        "and %d boxes / hexagonal prisms, axis-aligned or turned about z, standing on the "
        "floor, on tables and on each other (random seed %d)."
        % (Lmm[0] / 1000.0, Lmm[1] / 1000.0, len(lights), "" if len(lights) == 1 else "s", n_tables, n_boxes, seed))
    if sb.polygon_count() != target:
        raise CheckError("%s: %d polygons, expected %d" % (name, sb.polygon_count(), target))
    return sb


# --------------------------------------------------------------------------
# Known-answer scenes
# --------------------------------------------------------------------------

def lambert(p, n, poly, radiance=RADIANCE):
    """Irradiance at p (unit normal n) from a uniform Lambertian polygon that is
    entirely in front of p and unoccluded: E = L/2 * |sum_i angle_i n.g_i|."""
    s = 0.0
    m = len(poly)
    for i in range(m):
        a, b = sub(poly[i], p), sub(poly[(i + 1) % m], p)
        c = cross(a, b)
        lc = norm(c)
        if lc == 0.0:
            continue
        s += math.atan2(lc, dot(a, b)) * dot(n, c) / lc
    return radiance * 0.5 * abs(s)


def rect_xy(x0, x1, y0, y1, z):
    return [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]


def corner_form_factor(a, b, h):
    """Point below a corner of an a x b rectangle parallel at height h."""
    A, B = a / h, b / h
    sa, sb_ = math.sqrt(1 + A * A), math.sqrt(1 + B * B)
    return (A / sa * math.atan(B / sa) + B / sb_ * math.atan(A / sb_)) / (2 * math.pi)


def quadrature(p, n, light, occluders, steps=240, radiance=RADIANCE):
    """Midpoint rule over a rectangular light (axis-aligned, horizontal), with
    visibility against horizontal rectangles (x0, x1, y0, y1, z)."""
    xs = [v[0] for v in light]
    ys = [v[1] for v in light]
    lz = light[0][2]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    dx, dy = (x1 - x0) / steps, (y1 - y0) / steps
    total = 0.0
    for i in range(steps):
        for j in range(steps):
            q = (x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dy, lz)
            d = sub(q, p)
            r2 = dot(d, d)
            cos_r = dot(n, d) / math.sqrt(r2)
            cos_l = d[2] / math.sqrt(r2)     # light normal is -z: cos = -(-z).d/|d|
            if cos_r <= 0 or cos_l <= 0:
                continue
            hidden = False
            for (ox0, ox1, oy0, oy1, oz) in occluders:
                if (oz - p[2]) * (oz - lz) < 0:
                    t = (oz - p[2]) / d[2]
                    hx, hy = p[0] + t * d[0], p[1] + t * d[1]
                    if ox0 <= hx <= ox1 and oy0 <= hy <= oy1:
                        hidden = True
                        break
            if not hidden:
                total += cos_r * cos_l / r2 * dx * dy
    return radiance * total


def agree(a, b, rel, what):
    if abs(a - b) > rel * max(abs(a), abs(b), 1e-12):
        raise CheckError("known answer self-check failed for %s: %.10g vs %.10g" % (what, a, b))


def fmt_e(x):
    return "%.10g" % x


def known_scenes():
    out = []
    up = (0.0, 0.0, 1.0)
    room = (4.0, 4.0, 1.2)
    light = light_square(2.0, 2.0, 1.0, 1.0, 1.0)

    # ---- unoccluded square ----------------------------------------------
    e_c = lambert((2.0, 2.0, 0.0), up, light)
    e_closed = math.pi * RADIANCE * 4 * corner_form_factor(0.5, 0.5, 1.0)
    agree(e_c, e_closed, 1e-12, "unoccluded centre (closed form)")
    e_30 = lambert((3.0, 2.0, 0.0), up, light)
    e_11 = lambert((1.0, 1.0, 0.0), up, light)
    agree(e_30, quadrature((3.0, 2.0, 0.0), up, light, []), 1e-4, "unoccluded (3,2,0)")
    sb = SceneBuilder("unoccluded-square",
                      "Known answer, no occluder. Closed room 4 x 4 x 1.2 m; a 1 x 1 m light "
                      "(radiance 100) at z = 1 facing down, centred over the floor at (2, 2). "
                      "The light sees only the floor (polygon 0) and the wall parts below z = 1 "
                      "(polygons 2-5); the ceiling (polygon 1) is behind it. Nothing occludes "
                      "anything, so the floor's irradiance is Lambert's formula for the whole "
                      "light: E(2,2,0) = 100*pi*4*F(0.5,0.5,1) = %s W/m^2 (F: form factor "
                      "from a point below a corner of a parallel a x b rectangle at height h); "
                      "E(3,2,0) = %s; E(1,1,0) = %s; E(x,y,0) is symmetric under x -> 4-x, "
                      "y -> 4-y and x <-> y."
                      % (fmt_e(e_c), fmt_e(e_30), fmt_e(e_11)), room)
    sb.add_light("square", light, "1 x 1 m, centre (2, 2, 1), normal -z")
    out.append((sb, "known/unoccluded-square.scene.json"))

    # ---- half occluder ----------------------------------------------------
    occ = (2.0, 3.9, 0.1, 3.9, 0.5)
    e_half = lambert((2.0, 2.0, 0.0), up, rect_xy(1.5, 2.0, 1.5, 2.5, 1.0))
    agree(2 * e_half, e_c, 1e-12, "half = unoccluded / 2")
    agree(e_half, quadrature((2.0, 2.0, 0.0), up, light, [occ], steps=400), 2e-3, "half occluder")
    e_h1 = lambert((2.0, 1.0, 0.0), up, rect_xy(1.5, 2.0, 1.5, 2.5, 1.0))
    agree(2 * e_h1, lambert((2.0, 1.0, 0.0), up, light), 1e-12, "half (2,1,0)")
    e_225 = lambert((2.25, 2.0, 0.0), up, rect_xy(1.5, 1.75, 1.5, 2.5, 1.0))
    agree(e_225, quadrature((2.25, 2.0, 0.0), up, light, [occ], steps=400), 3e-3, "penumbra (2.25,2,0)")
    e_top = lambert((3.0, 2.0, 0.5), up, light)
    sb = SceneBuilder("half-occluder",
                      "Known answer, half the light hidden. Closed room 4 x 4 x 1.2 m; a 1 x 1 m "
                      "light (radiance 100) at z = 1 facing down, x 1.5..2.5, y 1.5..2.5. "
                      "Occluder: one quad (polygon 6, facing +z) at z = 0.5, x 2.0..3.9, "
                      "y 0.1..3.9; its edge x = 2 lies in the vertical plane through the light's "
                      "centre line x = 2. From a floor point (x, y, 0) the occluder hides the "
                      "part x' >= 4 - x of the light (for every y in 0..4 it covers the light's "
                      "whole y range), so the visible part is the rectangle x' in [1.5, "
                      "min(2.5, 4 - x)], y' in [1.5, 2.5]: full light for x <= 1.5, none "
                      "(umbra) for x >= 2.5, and on the line x = 2 exactly half of the "
                      "unoccluded value by symmetry: E(2,2,0) = %s (unoccluded %s), "
                      "E(2,1,0) = %s; E(2.25,2,0) = %s (visible x' 1.5..1.75). The "
                      "occluder's top is unoccluded: E(3,2,0.5) = %s."
                      % (fmt_e(e_half), fmt_e(e_c), fmt_e(e_h1), fmt_e(e_225), fmt_e(e_top)), room)
    sb.add_light("square", light, "1 x 1 m, centre (2, 2, 1), normal -z")
    sb.add_quad("half-occluder", rect_xy(occ[0], occ[1], occ[2], occ[3], occ[4]),
                Solid("half-occluder", 2.95, 2.0, 0.95, 1.9, 0.5, 0.5),
                "z = 0.5, x 2.0..3.9, y 0.1..3.9, normal +z")
    out.append((sb, "known/half-occluder.scene.json"))

    # ---- full block -------------------------------------------------------
    blk = (1.2, 2.8, 1.2, 2.8, 0.5)
    e_blk_top = lambert((2.0, 2.0, 0.5), up, light)
    agree(e_blk_top, math.pi * RADIANCE * 4 * corner_form_factor(0.5, 0.5, 0.5), 1e-12, "block top")
    agree(0.0, quadrature((3.1, 3.1, 0.0), up, light, [blk], steps=100), 1e-12, "umbra corner")
    sb = SceneBuilder("full-block",
                      "Known answer, the light fully hidden. Closed room 4 x 4 x 1.2 m; a 1 x 1 m "
                      "light (radiance 100) at z = 1 facing down, x 1.5..2.5, y 1.5..2.5. "
                      "Occluder: one quad (polygon 6, facing +z) at z = 0.5, x 1.2..2.8, "
                      "y 1.2..2.8, larger than the light and right under it. A floor point "
                      "(x, y, 0) sees none of the light when 0.9 <= x <= 3.1 and 0.9 <= y <= 3.1 "
                      "(the light's shadow through the occluder covers it): E = 0 there; the "
                      "umbra's edge is exactly that square. Outside it the floor is in "
                      "penumbra or lit. The occluder's top is unoccluded: E(2,2,0.5) = "
                      "100*pi*4*F(0.5,0.5,0.5) = %s." % fmt_e(e_blk_top), room)
    sb.add_light("square", light, "1 x 1 m, centre (2, 2, 1), normal -z")
    sb.add_quad("blocker", rect_xy(blk[0], blk[1], blk[2], blk[3], blk[4]),
                Solid("blocker", 2.0, 2.0, 0.8, 0.8, 0.5, 0.5),
                "z = 0.5, x 1.2..2.8, y 1.2..2.8, normal +z")
    out.append((sb, "known/full-block.scene.json"))

    # ---- tilted receiver --------------------------------------------------
    tilt = math.radians(30.0)
    cz = (2.0, 2.0, 1.0)
    u = (1.0, 0.0, 0.0)
    v = (0.0, math.cos(tilt), math.sin(tilt))
    n = cross(u, v)                              # (0, -sin30, cos30)
    quad = [add(add(cz, mul(u, su * 0.5)), mul(v, sv * 0.5))
            for (su, sv) in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    tl = light_square(2.0, 2.0, 2.0, 1.0, 0.5)
    pts = [cz, add(cz, mul(v, 0.4)), add(cz, mul(v, -0.4)), add(cz, mul(u, 0.4))]
    vals = [lambert(p, n, tl) for p in pts]
    for p, e in zip(pts, vals):
        agree(e, quadrature(p, n, tl, [], steps=300), 1e-4, "tilted receiver %r" % (p,))
    e_flat = lambert(cz, up, tl)
    sb = SceneBuilder("tilted-receiver",
                      "Known answer, a receiver tilted 30 degrees. Closed room 4 x 4 x 2.2 m; a "
                      "1.0 (x) x 0.5 (y) m light (radiance 100) at z = 2 facing down, centred at "
                      "(2, 2). Receiver: one 1 x 1 m quad (polygon 6) centred at (2, 2, 1), "
                      "turned 30 degrees about the x axis: edges along u = (1, 0, 0) and v = "
                      "(0, cos 30, sin 30), front normal n = (0, -1/2, sqrt(3)/2), i.e. 30 "
                      "degrees from the light's reversed normal. Nothing lies between the "
                      "receiver and the light and the receiver's plane does not cut the light, "
                      "so E is Lambert's formula for the whole light with normal n: at the "
                      "centre E(2,2,1) = %s (a horizontal receiver there would get %s); at "
                      "centre + 0.4 v = (2, %.6f, %.6f): %s; at centre - 0.4 v = (2, %.6f, "
                      "%.6f): %s; at centre + 0.4 u = (2.4, 2, 1): %s."
                      % (fmt_e(vals[0]), fmt_e(e_flat), pts[1][1], pts[1][2], fmt_e(vals[1]),
                         pts[2][1], pts[2][2], fmt_e(vals[2]), fmt_e(vals[3])), (4.0, 4.0, 2.2))
    sb.add_light("rectangle", tl, "1.0 x 0.5 m, centre (2, 2, 2), normal -z")
    sb.add_quad("tilted-receiver", quad, Solid("tilted-receiver", 2.0, 2.0, 0.5, 0.5 * math.cos(tilt),
                                              1.0 - 0.5 * math.sin(tilt), 1.0 + 0.5 * math.sin(tilt)),
                "1 x 1 m, centre (2, 2, 1), normal (0, -0.5, 0.866025)")
    out.append((sb, "known/tilted-receiver.scene.json"))
    return out


# --------------------------------------------------------------------------
# README
# --------------------------------------------------------------------------

PURPOSE = {
    "office-145": "the default scene: the paper's Scene 1 with Test 1",
    "office-145-test2": "the paper's Scene 1 with Test 2 (motion close to other objects)",
    "office-307": "the paper's Scene 2 with Test 1",
    "office-307-test2": "the paper's Scene 2 with Test 2",
    "office-475": "the paper's Scene 3 with Test 1",
    "office-475-test2": "the paper's Scene 3 with Test 2",
    "clutter-1000": "timing at about 1000 polygons, two lights (the 1k end of the 10k growth goal)",
    "clutter-2000": "timing at about 2000 polygons, one light",
    "clutter-10000": "timing at about 10000 polygons, two lights",
    "clutter-10000-one-light": "clutter-10000 with one light over the floating box: update time against scene size for an office-475-like motion",
    "clutter-dense-1500": "clutter-10000's density on a 5 x 4 m floor, one light: backprojection cost at equal crowding, fewer polygons",
    "unoccluded-square": "known answer: Lambert's formula, no occlusion",
    "half-occluder": "known answer: exactly half the light hidden on a line, umbra and penumbra bounds",
    "full-block": "known answer: an umbra square with E = 0",
    "tilted-receiver": "known answer: a receiver tilted 30 degrees",
}


def object_ranges(scene):
    rows, pid = [], 0
    for o in scene["objects"]:
        k = len(o["polygons"])
        rows.append((o["name"], pid, pid + k - 1, o.get("dynamic", False)))
        pid += k
    return rows


def light_text(scene):
    parts = []
    for l in scene["lights"]:
        xs = [p[0] for p in l["polygon"]]
        ys = [p[1] for p in l["polygon"]]
        parts.append("%s: x %g..%g, y %g..%g, z %g, radiance %g"
                     % (l["name"], min(xs), max(xs), min(ys), max(ys), l["polygon"][0][2], l["radiance"]))
    return "; ".join(parts)


def write_readme(infos):
    lines = [
        "# Scenes",
        "",
        "Generated by `python3 tools/make_scenes.py` (run from the repository root; it "
        "rewrites every file listed here and prints the polygon counts). Do not edit the "
        "files by hand; change the generator. Format: `penumbra-scene/1`, see "
        "`/work/shared/scene-format.md`. Lengths in metres, z up, every light faces down "
        "with radiance 100. Every room is 6 inward quads in the order floor, ceiling, "
        "wall x=0, wall x=max, wall y=0, wall y=max, so the floor is PolygonId 0; every axis-aligned "
        "box is 6 outward quads in the order -x, +x, -y, +y, -z (bottom), +z (top); a box "
        "turned about z and a hexagonal prism list their side faces counter-clockwise seen "
        "from above, then the bottom, then the top. Objects touch only where one rests on "
        "another; nothing touches a light or lies in its plane; the floating box keeps at "
        "least 2 cm from everything in every pose (and 5 mm along the straight motion "
        "between poses).",
        "",
        "| file | polygons | lights | frames | for |",
        "|---|---:|---:|---:|---|",
    ]
    for info in infos:
        name = info["scene"]["name"]
        lines.append("| `%s` | %d | %d | %d | %s |" % (info["file"], info["polygons"], info["lights"],
                                                      info["frames"], PURPOSE[name]))
    lines.append("")
    for info in infos:
        sc = info["scene"]
        lines.append("## %s (`%s`)" % (sc["name"], info["file"]))
        lines.append("")
        lines.append(sc["description"])
        lines.append("")
        lines.append("- polygons: %d; frames: %d; scene size (bounding-box diagonal): %.6f m; file: %d bytes"
                     % (info["polygons"], info["frames"], info["size"], info["bytes"]))
        lines.append("- lights: " + light_text(sc))
        if len(sc["objects"]) <= 40:
            lines.append("- objects (PolygonId ranges): " + ", ".join(
                "%s %d-%d%s" % (n, a, b, " (dynamic)" if d else "") for (n, a, b, d) in object_ranges(sc)))
        else:
            rows = object_ranges(sc)
            lines.append("- objects: %d (room 0-5, %s %d-%d, the rest cells of the grid)"
                         % (len(rows), rows[1][0], rows[1][1], rows[1][2]))
            n, a, b, d = rows[-1]
            lines.append("- dynamic: %s, PolygonId %d-%d" % (n, a, b))
        for o in sc["objects"]:
            if o.get("dynamic"):
                lines.append("- %s poses: %s" % (o["name"], json.dumps(o["poses"])))
        lines.append("")
    text = "\n".join(lines)
    with open(os.path.join(DATA, "README.md"), "w") as f:
        f.write(text)


# --------------------------------------------------------------------------

def main():
    jobs = [
        (office(1, 1), "office-145.scene.json"),
        (office(1, 2), "office-145-test2.scene.json"),
        (office(2, 1), "office-307.scene.json"),
        (office(2, 2), "office-307-test2.scene.json"),
        (office(3, 1), "office-475.scene.json"),
        (office(3, 2), "office-475-test2.scene.json"),
        (clutter(1000, [(3.5, 4.0), (6.5, 4.0)], seed=1000, cell_mm=800, sub_n=4, max_stack=4,
                 table_prob=0.3),
         "clutter-1000.scene.json"),
        (clutter(2000, [(5.0, 4.0)], seed=2000, cell_mm=1000, sub_n=3, max_stack=2, table_prob=0.3),
         "clutter-2000.scene.json"),
        (clutter(10000, [(3.5, 4.0), (6.5, 4.0)], seed=10000, cell_mm=800, sub_n=4, max_stack=4,
                 table_prob=0.3),
         "clutter-10000.scene.json"),
        # clutter-10000 lit by one light over the floating box, as office-475 and
        # clutter-dense-1500 are: the same kind of motion, the scene 20 times larger
        (clutter(10000, [(5.0, 4.0)], seed=10000, cell_mm=800, sub_n=4, max_stack=4,
                 table_prob=0.3, name="clutter-10000-one-light"),
         "clutter-10000-one-light.scene.json"),
        # clutter-10000's clutter on a quarter of its floor (the same share of each cell's boxes
        # kept: 49 %), one light over the centre: shafts as crowded as there with 1,500 polygons
        (clutter(1500, [(2.5, 2.0)], seed=10000, cell_mm=800, sub_n=4, max_stack=4, table_prob=0.3,
                 room_mm=(5000, 4000), name="clutter-dense-1500"),
         "clutter-dense-1500.scene.json"),
    ] + [(sb, rel) for (sb, rel) in known_scenes()]
    infos = []
    for sb, rel in jobs:
        info = write_scene(sb, rel)
        infos.append(info)
        extra = ""
        if sb.dynamic and sb.name.startswith("office"):
            extra = "  min clearance of the box per pose: " + ", ".join(
                "%.3f (%s)" % min_clearance(sb, k) for k in range(len(sb.dynamic[1])))
        print("%-40s %6d polygons  %d light(s)  %d frame(s)%s"
              % ("data/" + rel, info["polygons"], info["lights"], info["frames"], extra))
    write_readme(infos)
    print("data/README.md")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except CheckError as e:
        print("error: %s" % e, file=sys.stderr)
        sys.exit(1)
