#pragma once
// The definition of a complete discontinuity mesh as a test: inside each face
// the labelled backprojection (aspect) from the reference path is the same at
// random interior points.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <random>
#include <string>
#include <vector>

#include "irradiance/ReferenceIrradiance.h"
#include "mesh/FaceTriangulation.h"
#include "mesh/ReceiverMesh.h"

namespace penumbra::test {

struct CompletenessReport {
  int faces = 0;
  int inconsistentFaces = 0;
  int narrowFaces = 0;  ///< not probed: no triangle wider than 1e-6 of the mesh's extent
  int bandSamples = 0;  ///< samples left out: within the chord band of an EEE edge
  std::vector<std::string> examples;  ///< a few descriptions of inconsistent faces
};

/// Aspect of all lights at p on receiver r.
inline std::string aspectAt(const ReferenceIrradiance& reference, int lights, const Vec3& p, int receiver) {
  std::string key;
  for (int l = 0; l < lights; ++l) key += reference.visibleRegion(p, receiver, l).aspectKey() + "|";
  return key;
}

/// Samples `samples` points per face (random points of random triangles of
/// the face's triangulation, away from their edges) and compares aspects;
/// with `within`, only in faces with a triangle whose centroid lies in it.
/// A curved EEE trace is a polyline whose chords stray from the curve by up
/// to the chord tolerance: samples closer than `chordBand` to an EEE edge
/// of the face are left out (their aspect may be the neighbour's).
inline CompletenessReport checkCompleteness(const ReceiverMesh& mesh, const ReferenceIrradiance& reference,
                                            int lights, int samples, unsigned seed, const Box3* within = nullptr,
                                            double chordBand = 0.0) {
  CompletenessReport report;
  // A point sampled in a sliver triangle lies on the face's boundary to the
  // precision of the probe, where the neighbour's aspect is as right as the
  // face's: probe only triangles wider than 1e-6 of the mesh's extent.
  const std::vector<MeshTriangle> triangles = triangulate(mesh);
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  for (const MeshTriangle& t : triangles)
    for (const ExactPoint2* q : {&t.a, &t.b, &t.c}) {
      const double c[2] = {CGAL::to_double(q->x()), CGAL::to_double(q->y())};
      for (int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], c[i]), hi[i] = std::max(hi[i], c[i]);
    }
  const double minimumWidth = 1e-6 * std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  auto width = [](const MeshTriangle& t) {
    const double ax = CGAL::to_double(t.a.x()), ay = CGAL::to_double(t.a.y());
    const double bx = CGAL::to_double(t.b.x()), by = CGAL::to_double(t.b.y());
    const double cx = CGAL::to_double(t.c.x()), cy = CGAL::to_double(t.c.y());
    const double area2 = std::fabs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
    const double longest = std::max({std::hypot(bx - ax, by - ay), std::hypot(cx - bx, cy - by), std::hypot(ax - cx, ay - cy)});
    return longest > 0 ? area2 / longest : 0.0;
  };
  std::map<int, std::vector<MeshTriangle>> byFace;
  std::map<int, bool> seen;
  std::map<int, bool> inside;
  for (const MeshTriangle& t : triangles) {
    seen[t.faceId] = true;
    if (width(t) > minimumWidth) byFace[t.faceId].push_back(t);
    if (within) {
      const ExactPoint2 centroid((t.a.x() + t.b.x() + t.c.x()) / 3, (t.a.y() + t.b.y() + t.c.y()) / 3);
      Box3 point;
      point.add(toVec3(mesh.chart().lift(centroid)));
      inside[t.faceId] = inside[t.faceId] || within->overlaps(point);
    }
  }
  if (within)
    for (auto it = byFace.begin(); it != byFace.end();) it = inside[it->first] ? std::next(it) : byFace.erase(it);
  report.narrowFaces = static_cast<int>(seen.size() - byFace.size());
  std::map<int, std::vector<std::array<double, 4>>> eeeEdges;  // face → its EEE edges (chart doubles)
  if (chordBand > 0)
    for (const MeshEdge& edge : mesh.edges()) {
      bool eee = false;
      for (const EdgeSource& source : edge.sources)
        eee = eee || source.type == EventType::EeeLightEdge || source.type == EventType::EeeOccluders;
      if (!eee) continue;
      const std::array<double, 4> chord{CGAL::to_double(edge.a.x()), CGAL::to_double(edge.a.y()),
                                        CGAL::to_double(edge.b.x()), CGAL::to_double(edge.b.y())};
      for (int face : {edge.leftFaceId, edge.rightFaceId}) eeeEdges[face].push_back(chord);
    }
  auto inBand = [&](int faceId, const ExactPoint2& q) {
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y());
    for (const auto& [ax, ay, bx, by] : eeeEdges[faceId]) {
      const double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
      const double t = length2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / length2, 0.0, 1.0) : 0.0;
      if (std::hypot(x - ax - t * dx, y - ay - t * dy) < chordBand) return true;
    }
    return false;
  };
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  for (const auto& [faceId, faceTriangles] : byFace) {
    ++report.faces;
    std::string first;
    bool haveFirst = false, consistent = true;
    for (int s = 0; s < samples && consistent; ++s) {
      const MeshTriangle& t = faceTriangles[random() % faceTriangles.size()];
      double u = unit(random), v = unit(random);
      if (u + v > 0.95) { u = 0.95 - u * 0.5; v = 0.0 + v * 0.02 + 0.02; }
      const double w = 1.0 - u - v;
      const ExactPoint2 q(t.a.x() * w + t.b.x() * u + t.c.x() * v, t.a.y() * w + t.b.y() * u + t.c.y() * v);
      if (chordBand > 0 && inBand(faceId, q)) {
        ++report.bandSamples;
        continue;
      }
      const Vec3 p = toVec3(mesh.chart().lift(q));
      const std::string aspect = aspectAt(reference, lights, p, mesh.polygonId());
      if (!haveFirst) {
        first = aspect;
        haveFirst = true;
      } else if (aspect != first) {
        consistent = false;
        if (report.examples.size() < 5) {
          std::ostringstream out;
          out << "polygon " << mesh.polygonId() << " face " << faceId << " at " << p << "\n  " << first
              << "\n  vs\n  " << aspect;
          report.examples.push_back(out.str());
        }
      }
    }
    if (!consistent) ++report.inconsistentFaces;
  }
  return report;
}

}  // namespace penumbra::test
