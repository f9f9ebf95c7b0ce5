#include "meshing/Refinement.h"

#include "scene/SceneError.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

namespace penumbra {

namespace {

using FaceLighting = LightingCache::FaceLighting;
using FaceCounts = LightingCache::FaceCounts;
using EdgePoints = LightingCache::EdgePoints;

struct LessXY {
  bool operator()(const ExactPoint2& p, const ExactPoint2& q) const {
    return CGAL::compare_xy(p, q) == CGAL::SMALLER;
  }
};

using PointSet = std::set<ExactPoint2, LessXY>;

/// Cache key of a chart point: its double coordinates. Two keys of one
/// exact point may differ by rounding (a cache miss, nothing worse).
struct Key2 {
  double x, y;
  bool operator==(const Key2& o) const { return x == o.x && y == o.y; }
};
struct Key2Hash {
  std::size_t operator()(const Key2& k) const {
    std::uint64_t a, b;
    std::memcpy(&a, &k.x, sizeof a);
    std::memcpy(&b, &k.y, sizeof b);
    return std::hash<std::uint64_t>()(a * 0x9E3779B97F4A7C15ull ^ b);
  }
};
Key2 keyOf(const ExactPoint2& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

using TriangleKey = std::array<double, 6>;
TriangleKey keyOf(const MeshTriangle& t) {
  std::array<Key2, 3> k{keyOf(t.a), keyOf(t.b), keyOf(t.c)};
  std::sort(k.begin(), k.end(), [](const Key2& p, const Key2& q) { return p.x != q.x ? p.x < q.x : p.y < q.y; });
  return {k[0].x, k[0].y, k[1].x, k[1].y, k[2].x, k[2].y};
}

/// One boundary segment of a face (a mesh edge), its ends in canonical
/// order so that both faces beside it name its points alike.
struct Segment {
  ExactPoint2 lo, hi;      ///< lo before hi in x, then y
  double box[4];           ///< x, y minimum and maximum in double, for a quick reject
  int across = -1;         ///< the work of the face on the other side, -1 none
  int acrossSegment = -1;  ///< the segment's index there
};

/// A face's boundary segments in loop order, zero-length ones skipped (the
/// indices EdgePoints name).
std::vector<Segment> segmentsOf(const MeshFace& face) {
  std::vector<Segment> out;
  for (const auto& loop : face.boundary)
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const ExactPoint2& p = loop[k];
      const ExactPoint2& q = loop[(k + 1) % loop.size()];
      if (CGAL::identical(p, q) || p == q) continue;
      Segment s;
      const bool ordered = LessXY()(p, q);
      s.lo = ordered ? p : q;
      s.hi = ordered ? q : p;
      const Key2 a = keyOf(p), b = keyOf(q);
      s.box[0] = std::min(a.x, b.x);
      s.box[1] = std::min(a.y, b.y);
      s.box[2] = std::max(a.x, b.x);
      s.box[3] = std::max(a.y, b.y);
      out.push_back(std::move(s));
    }
  return out;
}

/// The same loops, point for point (exact; most are the same objects).
bool sameLoops(const std::vector<std::vector<ExactPoint2>>& a, const std::vector<std::vector<ExactPoint2>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].size() != b[i].size()) return false;
    for (std::size_t k = 0; k < a[i].size(); ++k)
      if (!CGAL::identical(a[i][k], b[i][k]) && a[i][k] != b[i][k]) return false;
  }
  return true;
}

using PerSegment = std::vector<std::vector<int>>;

PerSegment bySegment(const EdgePoints& flat, std::size_t segments) {
  PerSegment out(segments);
  for (const auto& [s, t] : flat)
    if (static_cast<std::size_t>(s) < segments) out[static_cast<std::size_t>(s)].push_back(t);
  return out;
}

EdgePoints flatten(const PerSegment& points) {
  EdgePoints out;
  for (std::size_t s = 0; s < points.size(); ++s)
    for (int t : points[s]) out.emplace_back(static_cast<int>(s), t);
  return out;
}

std::vector<int> unionOf(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

/// A face being lit this frame, or a neighbour of one whose edge points
/// may change with it.
struct FaceWork {
  enum class Role { Neighbour, Dirty, Redone };
  Role role = Role::Neighbour;
  int index = -1;                  ///< in the polygon's faces
  const MeshFace* face = nullptr;
  const SolvedFace* solved = nullptr;
  int cached = -1;                 ///< its previous lighting (index in the polygon's cache), -1 none
  Vec3 inside{};
  std::vector<Segment> segments;
  PerSegment own, used;
  std::unordered_map<Key2, double, Key2Hash> values;
  std::vector<ExactPoint2> steiner;  ///< boundary points first, then interior ones
  std::size_t boundaryPoints = 0;
  PointSet steinerSet, requested;
  std::vector<MeshTriangle> triangles;
  std::set<TriangleKey> passed;    ///< triangles whose samples passed (irradiance does not change)
  bool active = true;              ///< triangles changed since the last test
  bool interiorFailing = false;
  double maximum = 0.0;
  FaceCounts counts;
  std::vector<LitTriangle> lit;
};

struct PolygonWork {
  int polygonId = -1;
  const ReceiverMesh* mesh = nullptr;
  std::vector<MeshFace> faces;
  std::vector<int> cleanIndex;  ///< parallel to faces: its cache entry when kept as it is, else -1
  std::vector<FaceWork> works;
  int relit = 0;
};

class Relighter {
 public:
  Relighter(const ShadowSolution& solution, const RefinementOptions& options)
      : solution_(solution), options_(options), depth_(std::clamp(options.maxRounds, 0, 20)),
        resolution_(2 << std::clamp(options.maxRounds, 0, 20)) {}

  /// Which faces of the polygon keep their lighting, which are lit again
  /// and which neighbours may follow; the corner values of the faces lit.
  void prepare(PolygonWork& w, int polygonId, const std::vector<FaceLighting>& cache) const {
    const ReceiverMesh& mesh = solution_.mesher().meshes()[static_cast<std::size_t>(polygonId)];
    w.polygonId = polygonId;
    w.mesh = &mesh;
    w.faces = mesh.faces(FaceDetail::BoundaryOnly);
    std::unordered_map<int, int> cachedById;
    for (std::size_t i = 0; i < cache.size(); ++i) cachedById[cache[i].faceId] = static_cast<int>(i);
    w.cleanIndex.assign(w.faces.size(), -1);
    std::vector<int> cachedOf(w.faces.size(), -1);
    std::set<int> dirty;
    for (std::size_t i = 0; i < w.faces.size(); ++i) {
      const MeshFace& face = w.faces[i];
      const SolvedFace* solved = solution_.solvedFace(polygonId, face.faceId);
      const auto it = cachedById.find(face.faceId);
      if (it != cachedById.end()) {
        cachedOf[i] = it->second;
        const FaceLighting& c = cache[static_cast<std::size_t>(it->second)];
        const bool sameLight = solved ? c.lit && c.serial == solved->serial : !c.lit;
        if (sameLight && sameLoops(c.boundary, face.boundary)) {
          w.cleanIndex[i] = it->second;
          continue;
        }
      }
      dirty.insert(face.faceId);
    }
    if (dirty.empty()) return;
    std::set<int> involved = mesh.adjacentFaces(dirty);
    involved.insert(dirty.begin(), dirty.end());
    mesh.addInteriorPoints(w.faces, involved);
    for (std::size_t i = 0; i < w.faces.size(); ++i) {
      if (!involved.count(w.faces[i].faceId)) continue;
      FaceWork work;
      work.role = dirty.count(w.faces[i].faceId) ? FaceWork::Role::Dirty : FaceWork::Role::Neighbour;
      work.index = static_cast<int>(i);
      work.face = &w.faces[i];
      work.solved = solution_.solvedFace(polygonId, w.faces[i].faceId);
      work.cached = cachedOf[i];
      if (work.solved) work.inside = mesh.solvePoint(w.faces[i]);
      work.segments = segmentsOf(w.faces[i]);
      w.works.push_back(std::move(work));
    }
    linkSegments(w);
    for (FaceWork& work : w.works) {
      if (work.role != FaceWork::Role::Dirty || !work.solved) continue;
      for (const auto& loop : work.face->boundary)
        for (const ExactPoint2& p : loop) work.maximum = std::max(work.maximum, value(work, p));
    }
  }

  /// The largest boundary value of the polygon's lit faces (kept and new).
  static double maximumOf(const PolygonWork& w, const std::vector<FaceLighting>& cache) {
    double maximum = 0.0;
    for (int c : w.cleanIndex)
      if (c >= 0 && cache[static_cast<std::size_t>(c)].lit)
        maximum = std::max(maximum, cache[static_cast<std::size_t>(c)].maximum);
    for (const FaceWork& work : w.works)
      if (work.role == FaceWork::Role::Dirty) maximum = std::max(maximum, work.maximum);
    return maximum;
  }

  /// Samples must pass within this (W·m⁻²); at most 0: no refinement.
  void setThreshold(double threshold) { threshold_ = threshold; }

  /// Edge points, refinement and triangles of the faces lit; returns the
  /// polygon's faces in mesh order (kept ones moved out of `cache`).
  std::vector<FaceLighting> finish(PolygonWork& w, std::vector<FaceLighting>& cache) {
    const bool refining = threshold_ > 0.0;
    const bool splitting = refining && options_.splitFaceEdges && depth_ > 0;
    for (FaceWork& work : w.works) {
      const std::size_t n = work.segments.size();
      if (work.role == FaceWork::Role::Dirty) {
        work.own.assign(n, {});
        if (splitting && work.solved)
          for (std::size_t s = 0; s < n; ++s) bisect(work, work.segments[s], work.own[s]);
      } else {
        const FaceLighting& c = cache[static_cast<std::size_t>(work.cached)];
        work.own = bySegment(c.own, n);
        work.used = bySegment(c.used, n);
      }
    }
    // Each side takes the union of both sides' points; a kept neighbour
    // whose points change is triangulated again.
    for (FaceWork& work : w.works) {
      if (work.role != FaceWork::Role::Dirty) continue;
      work.used.assign(work.segments.size(), {});
      for (std::size_t s = 0; s < work.segments.size(); ++s) {
        const Segment& segment = work.segments[s];
        work.used[s] = work.own[s];
        if (segment.across < 0) continue;
        FaceWork& other = w.works[static_cast<std::size_t>(segment.across)];
        const std::size_t t = static_cast<std::size_t>(segment.acrossSegment);
        // Only a lit face beside it adds its points.
        const bool bothLit = work.solved && other.solved;
        if (bothLit) work.used[s] = unionOf(work.own[s], other.own[t]);
        if (other.role == FaceWork::Role::Dirty) continue;
        const std::vector<int>& theirs = bothLit ? work.used[s] : other.own[t];
        if (other.used[t] != theirs) {
          other.used[t] = theirs;
          other.role = FaceWork::Role::Redone;
        }
      }
    }
    for (FaceWork& work : w.works) {
      if (work.role == FaceWork::Role::Neighbour || !work.solved) continue;
      if (work.role == FaceWork::Role::Redone) work.maximum = cache[static_cast<std::size_t>(work.cached)].maximum;
      light(w, work, refining);
    }
    // The polygon's faces in mesh order.
    std::vector<int> workOf(w.faces.size(), -1);
    for (std::size_t k = 0; k < w.works.size(); ++k) workOf[static_cast<std::size_t>(w.works[k].index)] = static_cast<int>(k);
    std::vector<FaceLighting> out(w.faces.size());
    for (std::size_t i = 0; i < w.faces.size(); ++i) {
      const int k = workOf[i];
      const bool kept = k < 0 || w.works[static_cast<std::size_t>(k)].role == FaceWork::Role::Neighbour;
      if (kept) {
        const int c = k < 0 ? w.cleanIndex[i] : w.works[static_cast<std::size_t>(k)].cached;
        out[i] = std::move(cache[static_cast<std::size_t>(c)]);
        continue;
      }
      FaceWork& work = w.works[static_cast<std::size_t>(k)];
      FaceLighting& f = out[i];
      f.faceId = work.face->faceId;
      f.boundary = work.face->boundary;
      f.lit = work.solved != nullptr;
      f.serial = work.solved ? work.solved->serial : 0;
      f.own = flatten(work.own);
      f.used = flatten(work.used);
      f.triangles = std::move(work.lit);
      f.maximum = work.maximum;
      f.counts = work.counts;
      ++w.relit;
    }
    w.works.clear();
    return out;
  }

 private:
  double value(FaceWork& f, const ExactPoint2& p) const {
    const Key2 key = keyOf(p);
    const auto it = f.values.find(key);
    if (it != f.values.end()) return it->second;
    ++f.counts.evaluations;
    const double v = solution_.faceIrradiance(*f.solved, p, f.inside);
    f.values.emplace(key, v);
    return v;
  }

  /// The point at dyadic parameter t / resolution_ along the segment from
  /// its lower end (always built the same way: the same point, the same
  /// rounding, in every frame).
  ExactPoint2 pointAt(const Segment& s, int t) const {
    if (t == 0) return s.lo;
    if (t == resolution_) return s.hi;
    const ExactFT f = ExactFT(t) / ExactFT(resolution_);
    return {s.lo.x() + (s.hi.x() - s.lo.x()) * f, s.lo.y() + (s.hi.y() - s.lo.y()) * f};
  }

  /// Faces across each segment, among the works (an edge's two sides; a
  /// dangling edge's two are the same face's).
  static void linkSegments(PolygonWork& w) {
    const auto less = [](const std::pair<ExactPoint2, ExactPoint2>& u, const std::pair<ExactPoint2, ExactPoint2>& v) {
      const auto c = CGAL::compare_xy(u.first, v.first);
      if (c != CGAL::EQUAL) return c == CGAL::SMALLER;
      return CGAL::compare_xy(u.second, v.second) == CGAL::SMALLER;
    };
    std::map<std::pair<ExactPoint2, ExactPoint2>, std::vector<std::pair<int, int>>, decltype(less)> sides(less);
    for (std::size_t k = 0; k < w.works.size(); ++k)
      for (std::size_t s = 0; s < w.works[k].segments.size(); ++s)
        sides[{w.works[k].segments[s].lo, w.works[k].segments[s].hi}].emplace_back(static_cast<int>(k), static_cast<int>(s));
    for (const auto& [ends, list] : sides)
      for (const auto& [k, s] : list)
        for (const auto& [k2, s2] : list) {
          if (k2 == k && s2 == s) continue;
          Segment& segment = w.works[static_cast<std::size_t>(k)].segments[static_cast<std::size_t>(s)];
          segment.across = k2;
          segment.acrossSegment = s2;
          break;
        }
  }

  /// This face's points on one of its segments: pieces halved while the
  /// value at a piece's midpoint fails the interpolation of its ends.
  void bisect(FaceWork& f, const Segment& s, std::vector<int>& out) {
    bisectPiece(f, s, 0, resolution_, value(f, s.lo), value(f, s.hi), 0, out);
  }
  void bisectPiece(FaceWork& f, const Segment& s, int a, int b, double va, double vb, int depth, std::vector<int>& out) {
    const int m = (a + b) / 2;
    const double vm = value(f, pointAt(s, m));
    if (!std::isfinite(va) || !std::isfinite(vb) || !std::isfinite(vm)) return;  // the triangles show it
    if (std::fabs(vm - 0.5 * (va + vb)) <= threshold_) return;
    if (depth == depth_) {
      f.counts.failing = true;
      return;
    }
    bisectPiece(f, s, a, m, va, vm, depth + 1, out);
    out.push_back(m);
    bisectPiece(f, s, m, b, vm, vb, depth + 1, out);
  }

  /// The triangle's edge on the face's boundary, or false for an interior diagonal.
  static bool onBoundary(const FaceWork& f, const ExactPoint2& u, const ExactPoint2& v) {
    const Key2 a = keyOf(u), b = keyOf(v);
    for (const Segment& s : f.segments) {
      // Rounded coordinates are within a few ulps of the exact ones.
      const double slack = 1e-9 * (std::fabs(s.box[0]) + std::fabs(s.box[1]) + std::fabs(s.box[2]) + std::fabs(s.box[3]) + 1.0);
      if (std::min(a.x, b.x) > s.box[2] + slack || std::max(a.x, b.x) < s.box[0] - slack ||
          std::min(a.y, b.y) > s.box[3] + slack || std::max(a.y, b.y) < s.box[1] - slack)
        continue;
      if (CGAL::collinear(s.lo, s.hi, u) && CGAL::collinear(s.lo, s.hi, v) &&
          CGAL::collinear_are_ordered_along_line(s.lo, u, s.hi) && CGAL::collinear_are_ordered_along_line(s.lo, v, s.hi))
        return true;
    }
    return false;
  }

  static bool strictlyInside(const MeshTriangle& t, CGAL::Orientation o, const ExactPoint2& p) {
    return CGAL::orientation(t.a, t.b, p) == o && CGAL::orientation(t.b, t.c, p) == o &&
           CGAL::orientation(t.c, t.a, p) == o;
  }

  static ExactPoint2 rounded(const ExactPoint2& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

  /// The centroid, rounded to doubles when that stays strictly inside the
  /// triangle (double input keeps the exact arithmetic of later
  /// triangulations cheap), else exact.
  static ExactPoint2 centroidOf(const MeshTriangle& t, CGAL::Orientation o) {
    const ExactPoint2 c = CGAL::centroid(t.a, t.b, t.c);
    const ExactPoint2 r = rounded(c);
    return strictlyInside(t, o, r) ? r : c;
  }

  /// A Steiner point for the interior diagonal [u, v] (edge k of t): its
  /// midpoint rounded to doubles when that lies on the open edge or
  /// strictly inside t, else t's centroid. Never the exact midpoint: its
  /// rational would grow with every round.
  static ExactPoint2 diagonalPoint(const MeshTriangle& t, CGAL::Orientation o, int k, const ExactPoint2& midpoint,
                                   const ExactPoint2& centroid) {
    const ExactPoint2 r = rounded(midpoint);
    const std::array<const ExactPoint2*, 3> c{&t.a, &t.b, &t.c};
    const ExactPoint2& u = *c[k];
    const ExactPoint2& v = *c[(k + 1) % 3];
    const ExactPoint2& w = *c[(k + 2) % 3];
    const bool besideOthers = CGAL::orientation(v, w, r) == o && CGAL::orientation(w, u, r) == o;
    const CGAL::Orientation side = CGAL::orientation(u, v, r);
    if (besideOthers && (side == o || side == CGAL::COLLINEAR)) return r;
    return centroid;
  }

  void request(FaceWork& f, const ExactPoint2& p) {
    if (!f.steinerSet.count(p)) f.requested.insert(p);
  }

  /// Tests the face's new triangles; failing ones request interior points.
  bool testAndRequest(FaceWork& f) {
    if (!f.active) return false;
    f.active = false;
    f.interiorFailing = false;
    for (const MeshTriangle& t : f.triangles) {
      const TriangleKey key = keyOf(t);
      if (f.passed.count(key)) continue;
      const std::array<const ExactPoint2*, 3> c{&t.a, &t.b, &t.c};
      std::array<double, 3> e;
      for (int k = 0; k < 3; ++k) e[k] = value(f, *c[k]);
      const CGAL::Orientation o = CGAL::orientation(t.a, t.b, t.c);
      const ExactPoint2 centroid = centroidOf(t, o);
      const double atCentroid = value(f, centroid);
      std::array<std::optional<ExactPoint2>, 3> midpoints;  // interior edges only: the edges' own points decide the boundary
      std::array<double, 3> atMidpoint{};
      bool finite = std::isfinite(e[0]) && std::isfinite(e[1]) && std::isfinite(e[2]) && std::isfinite(atCentroid);
      for (int k = 0; k < 3; ++k) {
        if (onBoundary(f, *c[k], *c[(k + 1) % 3])) continue;
        midpoints[k] = CGAL::midpoint(*c[k], *c[(k + 1) % 3]);
        atMidpoint[k] = value(f, *midpoints[k]);
        finite = finite && std::isfinite(atMidpoint[k]);
      }
      if (!finite) {  // no interpolation can approach a failed evaluation: leave it visible
        ++f.counts.nonFiniteTriangles;
        f.passed.insert(key);
        continue;
      }
      const bool centroidFails = std::fabs(atCentroid - (e[0] + e[1] + e[2]) / 3.0) > threshold_;
      bool pass = !centroidFails, requestedOwnPoint = false;
      for (int k = 0; k < 3; ++k) {
        if (!midpoints[k] || std::fabs(atMidpoint[k] - 0.5 * (e[k] + e[(k + 1) % 3])) <= threshold_) continue;
        pass = false;
        request(f, diagonalPoint(t, o, k, *midpoints[k], centroid));
        requestedOwnPoint = true;
      }
      if (pass) {
        f.passed.insert(key);
        continue;
      }
      f.interiorFailing = true;
      if (centroidFails || !requestedOwnPoint) request(f, centroid);
    }
    return !f.requested.empty();
  }

  void insertRequested(FaceWork& f) {
    if (f.counts.capped || (f.steiner.size() - f.boundaryPoints) + f.requested.size() >
                               static_cast<std::size_t>(options_.maxExtraPointsPerFace)) {
      f.counts.capped = true;
      f.requested.clear();
      return;
    }
    for (const ExactPoint2& p : f.requested) {
      f.steinerSet.insert(p);
      f.steiner.push_back(p);
    }
    f.requested.clear();
    f.triangles = triangulateFace(*f.face, f.steiner);
    f.active = true;
  }

  /// Triangulates the face with its edge points, refines its interior and
  /// lights the corners.
  void light(const PolygonWork& w, FaceWork& f, bool refining) {
    for (std::size_t s = 0; s < f.segments.size(); ++s)
      for (int t : f.used[s]) {
        const ExactPoint2 p = pointAt(f.segments[s], t);
        if (f.steinerSet.insert(p).second) f.steiner.push_back(p);  // a dangling edge is two segments
      }
    f.boundaryPoints = f.steiner.size();
    f.triangles = triangulateFace(*f.face, f.steiner);
    if (refining) {
      for (int round = 0;; ++round) {
        if (!testAndRequest(f)) break;
        if (round == options_.maxRounds) {
          f.requested.clear();
          break;
        }
        insertRequested(f);
        f.counts.rounds = std::max(f.counts.rounds, round + 1);
      }
    }
    f.counts.steinerPoints = static_cast<long long>(f.steiner.size());
    f.counts.boundarySplits = static_cast<long long>(f.boundaryPoints);
    f.counts.refined = !f.steiner.empty();
    f.counts.failing = f.counts.failing || f.interiorFailing;
    const bool flip = !w.mesh->chart().preservesOrientation();
    for (const MeshTriangle& t : f.triangles) {
      LitTriangle lit;
      lit.polygonId = w.polygonId;
      std::array<const ExactPoint2*, 3> c{&t.a, &t.b, &t.c};
      if (flip) std::swap(c[1], c[2]);
      for (int k = 0; k < 3; ++k) {
        lit.corners[k] = toVec3(w.mesh->chart().lift(*c[k]));
        lit.irradiance[k] = value(f, *c[k]);
        f.counts.nonFiniteVertices += std::isfinite(lit.irradiance[k]) ? 0 : 1;
      }
      f.lit.push_back(lit);
    }
  }

  const ShadowSolution& solution_;
  RefinementOptions options_;
  int depth_;       ///< deepest bisection of an edge
  int resolution_;  ///< edge parameters are multiples of 1 / resolution_
  double threshold_ = 0.0;
};

void report(const RefinementOptions& options, double done) {
  if (options.progress && !options.progress(done)) throw OperationCancelled("refinement: cancelled");
}

}  // namespace

RefinedLighting refineLighting(const ShadowSolution& solution, const RefinementOptions& options) {
  LightingCache cache;
  return cache.update(solution, options, nullptr);
}

RefinedLighting LightingCache::update(const ShadowSolution& solution, const RefinementOptions& given,
                                      const std::vector<int>* changed) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t count = solution.mesher().meshes().size();
  const bool sameOptions = given.tolerance == options_.tolerance && given.sampleMargin == options_.sampleMargin &&
                           given.maxRounds == options_.maxRounds &&
                           given.maxExtraPointsPerFace == options_.maxExtraPointsPerFace &&
                           given.splitFaceEdges == options_.splitFaceEdges &&
                           given.referenceMaximum == options_.referenceMaximum;
  const bool incremental = changed && sameOptions && polygons_.size() == count;
  if (!incremental) polygons_.assign(count, {});
  options_ = given;
  std::vector<int> ids;
  if (incremental) {
    for (int id : *changed)
      if (id >= 0 && static_cast<std::size_t>(id) < count) ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  } else {
    for (std::size_t p = 0; p < count; ++p) ids.push_back(static_cast<int>(p));
  }

  Relighter relighter(solution, given);
  std::vector<PolygonWork> works(ids.size());
  std::vector<char> inWork(count, 0);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    report(given, 0.5 * static_cast<double>(i) / static_cast<double>(ids.size()));
    relighter.prepare(works[i], ids[i], polygons_[static_cast<std::size_t>(ids[i])]);
    inWork[static_cast<std::size_t>(ids[i])] = 1;
  }
  double maximum = 0.0;
  for (std::size_t p = 0; p < count; ++p)
    if (!inWork[p])
      for (const FaceLighting& f : polygons_[p])
        if (f.lit) maximum = std::max(maximum, f.maximum);
  for (std::size_t i = 0; i < ids.size(); ++i)
    maximum = std::max(maximum, Relighter::maximumOf(works[i], polygons_[static_cast<std::size_t>(ids[i])]));
  if (!incremental) reference_ = given.referenceMaximum > 0.0 ? given.referenceMaximum : maximum;
  const double absolute = given.tolerance > 0.0 ? given.tolerance * reference_ : 0.0;
  relighter.setThreshold(absolute > 0.0 ? given.sampleMargin * absolute : 0.0);
  int relitFaces = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    report(given, 0.5 + 0.5 * static_cast<double>(i) / static_cast<double>(ids.size()));
    std::vector<FaceLighting>& cache = polygons_[static_cast<std::size_t>(ids[i])];
    cache = relighter.finish(works[i], cache);
    relitFaces += works[i].relit;
  }
  lastRelit_ = static_cast<int>(ids.size());
  lastRelitFaces_ = relitFaces;

  RefinedLighting out;
  out.stats.maximumIrradiance = maximum;
  out.stats.absoluteTolerance = absolute;
  int faceOffset = 0;
  for (const std::vector<FaceLighting>& polygon : polygons_) {
    for (const FaceLighting& face : polygon) {
      const FaceCounts& s = face.counts;
      out.stats.rounds = std::max(out.stats.rounds, s.rounds);
      out.stats.steinerPoints += s.steinerPoints;
      out.stats.boundarySplits += s.boundarySplits;
      out.stats.facesRefined += s.refined ? 1 : 0;
      out.stats.facesAtCap += s.capped ? 1 : 0;
      out.stats.facesOverTolerance += s.failing ? 1 : 0;
      out.stats.evaluations += s.evaluations;
      out.stats.nonFiniteTriangles += s.nonFiniteTriangles;
      out.stats.nonFiniteVertices += s.nonFiniteVertices;
      if (!face.lit || face.triangles.empty()) continue;
      for (LitTriangle t : face.triangles) {
        t.frameFaceId = faceOffset;
        out.triangles.push_back(t);
      }
      ++faceOffset;
    }
  }
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace penumbra
