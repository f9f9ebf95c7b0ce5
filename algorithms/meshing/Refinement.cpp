#include "meshing/Refinement.h"

#include "scene/SceneError.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>

namespace penumbra {

namespace {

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

/// A boundary segment of a face: one mesh edge, and the face across it.
struct BoundarySegment {
  ExactPoint2 p, q;
  double lo[2], hi[2];  ///< bounding box in double, for a quick reject
  int across = -1;      ///< index of the face across (in its polygon), -1 outside the polygon
};

struct FaceState {
  const MeshFace* face = nullptr;
  const SolvedFace* solved = nullptr;
  std::vector<BoundarySegment> boundary;
  PointSet steinerSet;
  std::vector<ExactPoint2> steiner;
  std::vector<MeshTriangle> triangles;
  std::unordered_map<Key2, double, Key2Hash> values;
  std::set<TriangleKey> passed;  ///< triangles whose samples passed (irradiance does not change)
  PointSet requested;            ///< this round's new points
  bool active = true;            ///< triangles changed since the last test
  bool capped = false;
  bool failing = false;
};

struct PolygonState {
  const ReceiverMesh* mesh = nullptr;
  std::vector<MeshFace> faces;
  std::vector<FaceState> states;  ///< parallel to faces
};

class Refiner {
 public:
  /// Works on the polygons listed (PolygonIds), in that order.
  Refiner(const ShadowSolution& solution, const RefinementOptions& options, std::vector<int> polygonIds)
      : solution_(solution), options_(options), ids_(std::move(polygonIds)) {}

  /// Triangulates every face and lights the corners; returns each polygon's
  /// largest corner value.
  std::vector<double> setUpAndLight() {
    setUp();
    std::vector<double> maxima;
    for (PolygonState& polygon : polygons_) {
      report(0.5 * static_cast<double>(&polygon - polygons_.data()) / static_cast<double>(polygons_.size()));
      double maximum = 0.0;
      PolygonCounts counts(*this);
      for (FaceState& state : polygon.states)
        for (const MeshTriangle& t : state.triangles)
          for (const ExactPoint2* c : {&t.a, &t.b, &t.c}) maximum = std::max(maximum, value(polygon, state, *c));
      maxima.push_back(maximum);
      perPolygon_.push_back(counts.taken());
    }
    return maxima;
  }

  /// Refines every polygon to the tolerance relative to `maximum` (the
  /// frame's) and returns each polygon's triangles (face ids from 0 within
  /// the polygon) and counts.
  void refine(double frameMaximum) {
    const double maximum = options_.referenceMaximum > 0.0 ? options_.referenceMaximum : frameMaximum;
    const double absolute = options_.tolerance > 0.0 ? options_.tolerance * maximum : 0.0;
    if (options_.tolerance > 0.0 && maximum > 0.0) {
      threshold_ = options_.sampleMargin * absolute;
      for (std::size_t i = 0; i < polygons_.size(); ++i) {
        report(0.5 + 0.5 * static_cast<double>(i) / static_cast<double>(polygons_.size()));
        PolygonCounts counts(*this);
        refinePolygon(polygons_[i]);
        add(perPolygon_[i], counts.taken());
      }
    }
  }

  std::vector<std::vector<LitTriangle>> output() {
    std::vector<std::vector<LitTriangle>> out;
    for (std::size_t i = 0; i < polygons_.size(); ++i) {
      PolygonCounts counts(*this);
      out.push_back(outputPolygon(polygons_[i]));
      add(perPolygon_[i], counts.taken());
      for (const LitTriangle& t : out.back())
        for (double e : t.irradiance) perPolygon_[i].nonFiniteVertices += std::isfinite(e) ? 0 : 1;
    }
    return out;
  }

  const std::vector<RefinementStats>& perPolygon() const { return perPolygon_; }

 private:
  void report(double done) const {
    if (options_.progress && !options_.progress(done)) throw OperationCancelled("refinement: cancelled");
  }

  /// The additive counts a piece of work adds to stats_.
  class PolygonCounts {
   public:
    explicit PolygonCounts(Refiner& r) : r_(r), before_(r.stats_), nonFiniteBefore_(r.nonFiniteTriangles_) {}
    RefinementStats taken() const {
      RefinementStats d;
      d.rounds = r_.stats_.rounds;
      d.steinerPoints = r_.stats_.steinerPoints - before_.steinerPoints;
      d.boundarySplits = r_.stats_.boundarySplits - before_.boundarySplits;
      d.facesRefined = r_.stats_.facesRefined - before_.facesRefined;
      d.facesAtCap = r_.stats_.facesAtCap - before_.facesAtCap;
      d.facesOverTolerance = r_.stats_.facesOverTolerance - before_.facesOverTolerance;
      d.evaluations = r_.stats_.evaluations - before_.evaluations;
      d.nonFiniteTriangles = r_.nonFiniteTriangles_ - nonFiniteBefore_;
      return d;
    }

   private:
    Refiner& r_;
    RefinementStats before_;
    long long nonFiniteBefore_;
  };

  static void add(RefinementStats& into, const RefinementStats& d) {
    into.rounds = std::max(into.rounds, d.rounds);
    into.steinerPoints += d.steinerPoints;
    into.boundarySplits += d.boundarySplits;
    into.facesRefined += d.facesRefined;
    into.facesAtCap += d.facesAtCap;
    into.facesOverTolerance += d.facesOverTolerance;
    into.evaluations += d.evaluations;
    into.nonFiniteTriangles += d.nonFiniteTriangles;
  }

  void setUp() {
    std::map<std::pair<int, int>, const SolvedFace*> solved;
    for (const SolvedFace& f : solution_.faces()) solved[{f.polygonId, f.faceId}] = &f;
    const auto& meshes = solution_.mesher().meshes();
    polygons_.resize(ids_.size());
    for (std::size_t index = 0; index < ids_.size(); ++index) {
      const std::size_t m = static_cast<std::size_t>(ids_[index]);
      PolygonState& polygon = polygons_[index];
      polygon.mesh = &meshes[m];
      polygon.faces = meshes[m].faces();
      polygon.states.resize(polygon.faces.size());
      std::map<int, int> indexOfFaceId;
      for (std::size_t i = 0; i < polygon.faces.size(); ++i)
        indexOfFaceId[polygon.faces[i].faceId] = static_cast<int>(i);
      // The face across each mesh edge, by its endpoints (exact).
      std::map<std::pair<ExactPoint2, ExactPoint2>, std::pair<int, int>,
               bool (*)(const std::pair<ExactPoint2, ExactPoint2>&, const std::pair<ExactPoint2, ExactPoint2>&)>
          edgeFaces(&lessPair);
      for (const MeshEdge& e : meshes[m].edges()) edgeFaces[ordered(e.a, e.b)] = {e.leftFaceId, e.rightFaceId};
      for (std::size_t i = 0; i < polygon.faces.size(); ++i) {
        FaceState& state = polygon.states[i];
        state.face = &polygon.faces[i];
        const auto it = solved.find({meshes[m].polygonId(), state.face->faceId});
        state.solved = it == solved.end() ? nullptr : it->second;
        for (const auto& loop : state.face->boundary)
          for (std::size_t k = 0; k < loop.size(); ++k) {
            BoundarySegment s;
            s.p = loop[k];
            s.q = loop[(k + 1) % loop.size()];
            if (s.p == s.q) continue;
            const Key2 a = keyOf(s.p), b = keyOf(s.q);
            s.lo[0] = std::min(a.x, b.x);
            s.lo[1] = std::min(a.y, b.y);
            s.hi[0] = std::max(a.x, b.x);
            s.hi[1] = std::max(a.y, b.y);
            const auto found = edgeFaces.find(ordered(s.p, s.q));
            if (found != edgeFaces.end()) {
              const int thisId = state.face->faceId;
              const int otherId = found->second.first == thisId ? found->second.second : found->second.first;
              const auto other = indexOfFaceId.find(otherId);
              s.across = other == indexOfFaceId.end() ? -1 : other->second;
            }
            state.boundary.push_back(std::move(s));
          }
        if (state.solved) state.triangles = triangulateFace(*state.face);
      }
    }
  }

  static std::pair<ExactPoint2, ExactPoint2> ordered(const ExactPoint2& a, const ExactPoint2& b) {
    return LessXY()(b, a) ? std::make_pair(b, a) : std::make_pair(a, b);
  }
  static bool lessPair(const std::pair<ExactPoint2, ExactPoint2>& u, const std::pair<ExactPoint2, ExactPoint2>& v) {
    const auto c = CGAL::compare_xy(u.first, v.first);
    if (c != CGAL::EQUAL) return c == CGAL::SMALLER;
    return CGAL::compare_xy(u.second, v.second) == CGAL::SMALLER;
  }

  double value(const PolygonState& polygon, FaceState& state, const ExactPoint2& p) {
    const Key2 key = keyOf(p);
    const auto it = state.values.find(key);
    if (it != state.values.end()) return it->second;
    ++stats_.evaluations;
    const double v = solution_.faceIrradiance(*state.solved, p,
                                              polygon.mesh->solvePoint(*state.face));
    state.values.emplace(key, v);
    return v;
  }

  /// The boundary segment of the face that edge [u, v] of one of its
  /// triangles lies on, or nullptr for an interior diagonal.
  static const BoundarySegment* boundaryOf(const FaceState& state, const ExactPoint2& u, const ExactPoint2& v) {
    const Key2 a = keyOf(u), b = keyOf(v);
    for (const BoundarySegment& s : state.boundary) {
      // Rounded coordinates are within a few ulps of the exact ones.
      const double slack = 1e-9 * (std::fabs(s.hi[0]) + std::fabs(s.hi[1]) + std::fabs(s.lo[0]) + std::fabs(s.lo[1]) + 1.0);
      if (std::min(a.x, b.x) > s.hi[0] + slack || std::max(a.x, b.x) < s.lo[0] - slack ||
          std::min(a.y, b.y) > s.hi[1] + slack || std::max(a.y, b.y) < s.lo[1] - slack)
        continue;
      if (CGAL::collinear(s.p, s.q, u) && CGAL::collinear(s.p, s.q, v) &&
          CGAL::collinear_are_ordered_along_line(s.p, u, s.q) && CGAL::collinear_are_ordered_along_line(s.p, v, s.q))
        return &s;
    }
    return nullptr;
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

  void request(FaceState& state, const ExactPoint2& p) {
    if (!state.steinerSet.count(p)) state.requested.insert(p);
  }

  /// Tests every active face's triangles; failing ones request points.
  bool testAndRequest(PolygonState& polygon) {
    for (FaceState& state : polygon.states) {
      if (!state.active || !state.solved) continue;
      state.active = false;
      state.failing = false;
      for (const MeshTriangle& t : state.triangles) {
        const TriangleKey key = keyOf(t);
        if (state.passed.count(key)) continue;
        const std::array<const ExactPoint2*, 3> c{&t.a, &t.b, &t.c};
        std::array<double, 3> e;
        for (int k = 0; k < 3; ++k) e[k] = value(polygon, state, *c[k]);
        const CGAL::Orientation o = CGAL::orientation(t.a, t.b, t.c);
        const ExactPoint2 centroid = centroidOf(t, o);
        const double atCentroid = value(polygon, state, centroid);
        std::array<ExactPoint2, 3> midpoints;
        std::array<double, 3> atMidpoint;
        bool finite = std::isfinite(e[0]) && std::isfinite(e[1]) && std::isfinite(e[2]) && std::isfinite(atCentroid);
        for (int k = 0; k < 3; ++k) {
          midpoints[k] = CGAL::midpoint(*c[k], *c[(k + 1) % 3]);
          atMidpoint[k] = value(polygon, state, midpoints[k]);
          finite = finite && std::isfinite(atMidpoint[k]);
        }
        if (!finite) {  // no interpolation can approach a failed evaluation: leave it visible
          ++nonFiniteTriangles_;
          state.passed.insert(key);
          continue;
        }
        const bool centroidFails = std::fabs(atCentroid - (e[0] + e[1] + e[2]) / 3.0) > threshold_;
        bool pass = !centroidFails, requestedOwnPoint = false;
        for (int k = 0; k < 3; ++k) {
          if (std::fabs(atMidpoint[k] - 0.5 * (e[k] + e[(k + 1) % 3])) <= threshold_) continue;
          pass = false;
          const BoundarySegment* s = boundaryOf(state, *c[k], *c[(k + 1) % 3]);
          if (!s) {
            request(state, diagonalPoint(t, o, k, midpoints[k], centroid));
            requestedOwnPoint = true;
          } else if (options_.splitFaceEdges) {
            // Exactly on the edge, in both faces or in neither: a split on
            // one side only would be a T-junction.
            FaceState* across = s->across >= 0 ? &polygon.states[static_cast<std::size_t>(s->across)] : nullptr;
            if (across == &state || (across && !across->solved)) across = nullptr;
            if (state.capped || (across && across->capped)) continue;
            request(state, midpoints[k]);
            if (across) request(*across, midpoints[k]);
            requestedOwnPoint = true;
          }
        }
        if (pass) {
          state.passed.insert(key);
          continue;
        }
        state.failing = true;
        if (centroidFails || !requestedOwnPoint) request(state, centroid);
      }
    }
    // Boundary midpoints go to faces tested earlier too: look at them all.
    for (const FaceState& state : polygon.states)
      if (!state.requested.empty()) return true;
    return false;
  }

  void insertRequested(PolygonState& polygon) {
    // A face over its cap takes nothing more; a boundary point it refuses
    // is withdrawn from the face across, keeping the pair conforming.
    for (FaceState& state : polygon.states) {
      if (state.requested.empty()) continue;
      if (state.capped ||
          state.steiner.size() + state.requested.size() > static_cast<std::size_t>(options_.maxExtraPointsPerFace)) {
        state.capped = true;
        for (const BoundarySegment& s : state.boundary) {
          if (s.across < 0) continue;
          FaceState& across = polygon.states[static_cast<std::size_t>(s.across)];
          for (auto it = across.requested.begin(); it != across.requested.end();) {
            if (CGAL::collinear(s.p, s.q, *it) && CGAL::collinear_are_ordered_along_line(s.p, *it, s.q))
              it = across.requested.erase(it);
            else
              ++it;
          }
        }
        state.requested.clear();
      }
    }
    for (FaceState& state : polygon.states) {
      if (state.requested.empty()) continue;
      for (const ExactPoint2& p : state.requested) {
        state.steinerSet.insert(p);
        state.steiner.push_back(p);
        ++stats_.steinerPoints;
        for (const BoundarySegment& s : state.boundary)
          if (CGAL::collinear(s.p, s.q, p) && CGAL::collinear_are_ordered_along_line(s.p, p, s.q)) {
            ++stats_.boundarySplits;
            break;
          }
      }
      state.requested.clear();
      state.triangles = triangulateFace(*state.face, state.steiner);
      state.active = true;
    }
  }

  void refinePolygon(PolygonState& polygon) {
    for (int round = 0;; ++round) {
      const bool more = testAndRequest(polygon);
      if (!more) break;
      if (round == options_.maxRounds) {
        for (FaceState& state : polygon.states) state.requested.clear();
        break;
      }
      insertRequested(polygon);
      stats_.rounds = std::max(stats_.rounds, round + 1);
    }
    for (const FaceState& state : polygon.states) {
      if (!state.steiner.empty()) ++stats_.facesRefined;
      if (state.capped) ++stats_.facesAtCap;
      if (state.failing) ++stats_.facesOverTolerance;
    }
  }

  std::vector<LitTriangle> outputPolygon(PolygonState& polygon) {
    std::vector<LitTriangle> out;
    int frameFaceId = 0;
    const bool flip = !polygon.mesh->chart().preservesOrientation();
    for (FaceState& state : polygon.states) {
      if (!state.solved || state.triangles.empty()) continue;
      for (const MeshTriangle& t : state.triangles) {
        LitTriangle lit;
        lit.polygonId = polygon.mesh->polygonId();
        lit.frameFaceId = frameFaceId;
        std::array<const ExactPoint2*, 3> c{&t.a, &t.b, &t.c};
        if (flip) std::swap(c[1], c[2]);
        for (int k = 0; k < 3; ++k) {
          lit.corners[k] = toVec3(polygon.mesh->chart().lift(*c[k]));
          lit.irradiance[k] = value(polygon, state, *c[k]);
        }
        out.push_back(lit);
      }
      ++frameFaceId;
    }
    return out;
  }

  const ShadowSolution& solution_;
  RefinementOptions options_;
  std::vector<int> ids_;
  std::vector<PolygonState> polygons_;
  std::vector<RefinementStats> perPolygon_;
  RefinementStats stats_;
  double threshold_ = 0.0;
  long long nonFiniteTriangles_ = 0;
};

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
  std::vector<char> dirty(count, 1);
  const bool incremental = changed && sameOptions && polygons_.size() == count;
  if (incremental) {
    std::fill(dirty.begin(), dirty.end(), 0);
    for (int id : *changed) dirty[static_cast<std::size_t>(id)] = 1;
  }
  polygons_.resize(count);
  options_ = given;
  std::vector<int> ids;
  for (std::size_t p = 0; p < count; ++p)
    if (dirty[p]) ids.push_back(static_cast<int>(p));
  Refiner refiner(solution, given, ids);
  const std::vector<double> maxima = refiner.setUpAndLight();
  double maximum = 0.0;
  for (std::size_t p = 0; p < count; ++p)
    if (!dirty[p]) maximum = std::max(maximum, polygons_[p].maximum);
  for (double m : maxima) maximum = std::max(maximum, m);
  if (!incremental) reference_ = given.referenceMaximum > 0.0 ? given.referenceMaximum : maximum;
  refiner.refine(reference_);
  std::vector<std::vector<LitTriangle>> lit = refiner.output();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    PolygonLighting& polygon = polygons_[static_cast<std::size_t>(ids[i])];
    polygon.triangles = std::move(lit[i]);
    polygon.maximum = maxima[i];
    polygon.stats = refiner.perPolygon()[i];
  }
  lastRelit_ = static_cast<int>(ids.size());

  RefinedLighting out;
  out.stats.maximumIrradiance = maximum;
  out.stats.absoluteTolerance = given.tolerance > 0.0 ? given.tolerance * reference_ : 0.0;
  int faceOffset = 0;
  for (const PolygonLighting& polygon : polygons_) {
    int faces = 0;
    for (LitTriangle t : polygon.triangles) {
      faces = std::max(faces, t.frameFaceId + 1);
      t.frameFaceId += faceOffset;
      out.triangles.push_back(t);
    }
    faceOffset += faces;
    const RefinementStats& s = polygon.stats;
    out.stats.rounds = std::max(out.stats.rounds, s.rounds);
    out.stats.steinerPoints += s.steinerPoints;
    out.stats.boundarySplits += s.boundarySplits;
    out.stats.facesRefined += s.facesRefined;
    out.stats.facesAtCap += s.facesAtCap;
    out.stats.facesOverTolerance += s.facesOverTolerance;
    out.stats.evaluations += s.evaluations;
    out.stats.nonFiniteTriangles += s.nonFiniteTriangles;
    out.stats.nonFiniteVertices += s.nonFiniteVertices;
  }
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace penumbra
