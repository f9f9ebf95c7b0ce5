#include "meshing/MeshChecks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "mesh/FaceTriangulation.h"

namespace penumbra {

std::string aspectsAt(const ReferenceIrradiance& reference, int lights, const Vec3& p, int receiver) {
  std::string key;
  for (int l = 0; l < lights; ++l) key += reference.visibleRegion(p, receiver, l).aspectKey() + "|";
  return key;
}

namespace {

/// The EEE edges of each face of a mesh, to tell points within `band` of
/// one (in the mesh's chart) from the rest.
class ChordBand {
 public:
  ChordBand(const ReceiverMesh& mesh, double band) : band_(band) {
    if (!(band > 0)) return;
    for (const MeshEdge& edge : mesh.edges()) {
      bool eee = false;
      for (const EdgeSource& source : edge.sources)
        eee = eee || source.type == EventType::EeeLightEdge || source.type == EventType::EeeOccluders;
      if (!eee) continue;
      const std::array<double, 4> chord{CGAL::to_double(edge.a.x()), CGAL::to_double(edge.a.y()),
                                        CGAL::to_double(edge.b.x()), CGAL::to_double(edge.b.y())};
      for (int face : {edge.leftFaceId, edge.rightFaceId}) chords_[face].push_back(chord);
    }
  }
  bool holds(int faceId, const ExactPoint2& q) const {
    const auto it = chords_.find(faceId);
    if (it == chords_.end()) return false;
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y());
    for (const auto& [ax, ay, bx, by] : it->second) {
      const double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
      const double t = length2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / length2, 0.0, 1.0) : 0.0;
      if (std::hypot(x - ax - t * dx, y - ay - t * dy) < band_) return true;
    }
    return false;
  }

 private:
  double band_;
  std::map<int, std::vector<std::array<double, 4>>> chords_;  // face → its EEE edges (chart doubles)
};

double triangleWidth(const MeshTriangle& t) {
  const double ax = CGAL::to_double(t.a.x()), ay = CGAL::to_double(t.a.y());
  const double bx = CGAL::to_double(t.b.x()), by = CGAL::to_double(t.b.y());
  const double cx = CGAL::to_double(t.c.x()), cy = CGAL::to_double(t.c.y());
  const double area2 = std::fabs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
  const double longest = std::max({std::hypot(bx - ax, by - ay), std::hypot(cx - bx, cy - by), std::hypot(ax - cx, ay - cy)});
  return longest > 0 ? area2 / longest : 0.0;
}

}  // namespace

CompletenessCheck checkMeshCompleteness(const ReceiverMesh& mesh, const ReferenceIrradiance& reference, int lights,
                                        int samples, unsigned seed, const Box3* within, double chordBand) {
  CompletenessCheck check;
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
  std::map<int, std::vector<MeshTriangle>> byFace;
  std::set<int> seen, inside;
  for (const MeshTriangle& t : triangles) {
    seen.insert(t.faceId);
    if (triangleWidth(t) > minimumWidth) byFace[t.faceId].push_back(t);
    if (within) {
      const ExactPoint2 centroid((t.a.x() + t.b.x() + t.c.x()) / 3, (t.a.y() + t.b.y() + t.c.y()) / 3);
      Box3 point;
      point.add(toVec3(mesh.chart().lift(centroid)));
      if (within->overlaps(point)) inside.insert(t.faceId);
    }
  }
  if (within)
    for (auto it = byFace.begin(); it != byFace.end();) it = inside.count(it->first) ? std::next(it) : byFace.erase(it);
  check.narrowFaces = static_cast<int>(seen.size() - byFace.size());

  const ChordBand band(mesh, chordBand);

  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  for (const auto& [faceId, faceTriangles] : byFace) {
    ++check.faces;
    std::string first;
    Vec3 firstPoint;
    bool haveFirst = false;
    for (int s = 0; s < samples; ++s) {
      const MeshTriangle& t = faceTriangles[random() % faceTriangles.size()];
      double u = unit(random), v = unit(random);
      if (u + v > 0.95) {
        u = 0.95 - u * 0.5;
        v = 0.0 + v * 0.02 + 0.02;
      }
      const double w = 1.0 - u - v;
      const ExactPoint2 q(t.a.x() * w + t.b.x() * u + t.c.x() * v, t.a.y() * w + t.b.y() * u + t.c.y() * v);
      if (band.holds(faceId, q)) {
        ++check.bandSamples;
        continue;
      }
      const Vec3 p = toVec3(mesh.chart().lift(q));
      const std::string aspect = aspectsAt(reference, lights, p, mesh.polygonId());
      if (!haveFirst) {
        first = aspect;
        firstPoint = p;
        haveFirst = true;
      } else if (aspect != first) {
        check.inconsistent.push_back({mesh.polygonId(), faceId, firstPoint, p, first, aspect});
        break;
      }
    }
  }
  return check;
}

PropagationCheck checkAgainstWholeClipping(const Scene& scene, const ShadowSolution& solution,
                                           const std::vector<int>* receivers, double chordBand) {
  const ReferenceIrradiance reference(scene, solution.frame());
  const std::set<int> wanted = receivers ? std::set<int>(receivers->begin(), receivers->end()) : std::set<int>{};
  std::map<std::pair<int, int>, std::pair<Vec3, bool>> points;  // where the solution solved it, near a chord
  for (const ReceiverMesh& mesh : solution.mesher().meshes()) {
    if (receivers && !wanted.count(mesh.polygonId())) continue;
    const ChordBand band(mesh, chordBand);
    for (const MeshFace& face : mesh.faces()) {
      const Vec3 p = mesh.solvePoint(face);
      points[{mesh.polygonId(), face.faceId}] = {p, band.holds(face.faceId, mesh.chart().toChart(toExact(p)))};
    }
  }
  double maximum = 0.0;
  for (const SolvedFace& face : solution.faces())
    for (const VisibleRegion& aspect : face.aspects) maximum = std::max(maximum, aspect.irradiance);
  PropagationCheck check;
  for (const SolvedFace& face : solution.faces()) {
    const auto at = points.find({face.polygonId, face.faceId});
    if (at == points.end()) continue;
    for (const VisibleRegion& aspect : face.aspects) {
      const auto& [point, nearChord] = at->second;
      const VisibleRegion whole = reference.visibleRegion(point, face.polygonId, aspect.lightIndex);
      ++check.aspects;
      const bool sameKey = whole.aspectKey() == aspect.aspectKey();
      const bool sameValue = std::fabs(whole.irradiance - aspect.irradiance) <= 1e-9 * maximum;
      check.keyDifferences += !sameKey;
      check.valueDifferences += !sameValue;
      if (sameKey && sameValue) continue;
      check.nearChord += nearChord;
      check.differences.push_back({face.polygonId, face.faceId, aspect.lightIndex, point, aspect.irradiance,
                                   whole.irradiance, !sameKey, nearChord, aspect.aspectKey(), whole.aspectKey()});
    }
  }
  return check;
}

}  // namespace penumbra
