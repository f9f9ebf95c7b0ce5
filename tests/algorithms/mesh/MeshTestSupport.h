#pragma once
// Helpers shared by the receiver-mesh tests: receivers built by hand,
// exact rational points, and the mesh's edges in a canonical order so two
// meshes can be compared structurally.

#include <algorithm>
#include <random>
#include <vector>

#include "geometry/Kernel.h"
#include "mesh/ReceiverMesh.h"
#include "scene/PolygonPlane.h"
#include "scene/Scene.h"

namespace penumbra::testing {

/// A scene polygon with the loader's plane (Newell normal, mean vertex).
inline ScenePolygon receiver(std::vector<Vec3> vertices, int id = 0) {
  return makeScenePolygon(id, std::move(vertices));
}

/// The square [x0, x0 + side]² at z = 0, facing up.
inline ScenePolygon squareReceiver(double side = 1.0, double x0 = 0.0) {
  return receiver({{x0, 0, 0}, {x0 + side, 0, 0}, {x0 + side, side, 0}, {x0, side, 0}});
}

/// (nx/d, ny/d), exactly.
inline ExactPoint2 rational(int nx, int ny, int d = 1) {
  return {ExactFT(nx) / d, ExactFT(ny) / d};
}

inline EdgeSource source(int surfaceId, EventType type = EventType::EvLightVertex,
                         int lightId = 0) {
  return {surfaceId, type, lightId};
}

inline bool pointLess(const ExactPoint2& p, const ExactPoint2& q) {
  return CGAL::compare_xy(p, q) == CGAL::SMALLER;
}

/// The edges sorted by endpoints (face ids cleared: they are not structure).
inline std::vector<MeshEdge> canonicalEdges(const ReceiverMesh& mesh) {
  std::vector<MeshEdge> edges = mesh.edges();
  for (MeshEdge& e : edges) e.leftFaceId = e.rightFaceId = 0;
  std::sort(edges.begin(), edges.end(), [](const MeshEdge& x, const MeshEdge& y) {
    if (x.a != y.a) return pointLess(x.a, y.a);
    return pointLess(x.b, y.b);
  });
  return edges;
}

inline bool sameEdges(const std::vector<MeshEdge>& x, const std::vector<MeshEdge>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].a != y[i].a || x[i].b != y[i].b || x[i].sources != y[i].sources) return false;
  return true;
}

/// Twice the signed area of a loop (exact).
inline ExactFT doubledArea(const std::vector<ExactPoint2>& loop) {
  ExactFT sum = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const ExactPoint2& p = loop[i];
    const ExactPoint2& q = loop[(i + 1) % loop.size()];
    sum += p.x() * q.y() - q.x() * p.y();
  }
  return sum;
}

/// The face's area: holes run clockwise and subtract, dangling edges add 0.
inline ExactFT faceArea(const MeshFace& face) {
  ExactFT sum = 0;
  for (const auto& loop : face.boundary) sum += doubledArea(loop);
  return sum / 2;
}

/// How many edges end at p.
inline int degreeOf(const ReceiverMesh& mesh, const ExactPoint2& p) {
  int degree = 0;
  for (const MeshEdge& e : mesh.edges()) degree += (e.a == p) + (e.b == p);
  return degree;
}

/// Random segments with endpoints on the grid (k/2, l/2), reaching outside
/// [0, 4]² at times; some lie on lines of earlier ones (overlaps), some on
/// the outline, so degenerate cases come up often. Surfaces own one to
/// three segments each.
inline std::vector<SourcedSegment> randomSegments(std::mt19937& rng, int surfaces) {
  std::uniform_int_distribution<int> coordinate(-2, 10);  // halves: -1 .. 5
  std::uniform_int_distribution<int> count(1, 3), kind(0, 9);
  std::vector<SourcedSegment> out;
  for (int s = 0; s < surfaces; ++s) {
    const EdgeSource src = source(s, static_cast<EventType>(1 + s % 5), s % 2);
    for (int k = count(rng); k > 0; --k) {
      SourcedSegment seg{rational(coordinate(rng), coordinate(rng), 2),
                         rational(coordinate(rng), coordinate(rng), 2), src};
      const int what = kind(rng);
      if (what == 0 && !out.empty()) {
        // On the line of an earlier segment: overlaps it, or extends it.
        const SourcedSegment& o = out[std::uniform_int_distribution<std::size_t>(
            0, out.size() - 1)(rng)];
        const auto d = o.b - o.a;
        std::uniform_int_distribution<int> t(-2, 6);
        seg.a = o.a + d * (ExactFT(t(rng)) / 4);
        seg.b = o.a + d * (ExactFT(t(rng)) / 4);
      } else if (what == 1) {
        // Along the outline x = 0 or y = 4.
        const int u = coordinate(rng), v = coordinate(rng);
        if (coordinate(rng) % 2) {
          seg.a = rational(0, u, 2);
          seg.b = rational(0, v, 2);
        } else {
          seg.a = rational(u, 8, 2);
          seg.b = rational(v, 8, 2);
        }
      }
      out.push_back(seg);
    }
  }
  return out;
}

}  // namespace penumbra::testing
