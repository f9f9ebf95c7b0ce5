#include "events/EeeCasting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include "events/LineBlockerIndex.h"
#include "events/LineReceivers.h"

namespace penumbra {

namespace {

using Vector3 = ExactKernel::Vector_3;
using Ray3 = ExactKernel::Ray_3;
using Triangle3 = ExactKernel::Triangle_3;

/// Where origin + s·d meets the line a + u (b − a), both in one plane;
/// nothing when they are parallel.
std::optional<std::pair<ExactFT, ExactFT>> meetInPlane(const ExactPoint3& origin, const Vector3& d,
                                                       const ExactPoint3& a, const ExactPoint3& b) {
  const Vector3 e = b - a;
  const Vector3 de = CGAL::cross_product(d, e);
  if (de == CGAL::NULL_VECTOR) return std::nullopt;
  const ExactFT denominator = de * de;
  const ExactFT s = CGAL::cross_product(a - origin, e) * de / denominator;
  const ExactFT u = CGAL::cross_product(a - origin, d) * de / denominator;
  return std::make_pair(s, u);
}

/// Two points of the line through a and b that depend on the line (and
/// `origin`) alone, relative to `origin`: the line's point nearest it, and
/// that plus the direction scaled to a largest component of 1 (its sign that
/// of the first nonzero one), each exact and then rounded.
std::pair<Vec3, Vec3> canonicalLinePoints(const ExactPoint3& a, const ExactPoint3& b, const ExactPoint3& origin) {
  Vector3 d = b - a;
  const ExactPoint3 nearest = CGAL::ORIGIN + ((a - origin) - d * (((a - origin) * d) / (d * d)));
  ExactFT largest = CGAL::abs(d.x());
  for (const ExactFT& c : {d.y(), d.z()}) largest = CGAL::max(largest, CGAL::abs(c));
  const CGAL::Sign sign = CGAL::sign(d.x()) != CGAL::ZERO ? CGAL::sign(d.x())
                          : CGAL::sign(d.y()) != CGAL::ZERO ? CGAL::sign(d.y()) : CGAL::sign(d.z());
  if (sign == CGAL::NEGATIVE) d = -d;
  return {roundedExactly(nearest), roundedExactly(nearest + d / largest)};
}

/// Möller–Trumbore in doubles with a generous margin: false only when the
/// ray clearly misses the triangle; the exact test decides everything else.
/// Whether the ray o + s·d may meet the triangle (doubles with margins), and
/// where (`s`, a guess for ordering; -inf when the ray runs nearly in its plane).
bool mayHit(const Vec3& o, const Vec3& d, const ExactTriangle& t, double& s) {
  s = -HUGE_VAL;
  const Vec3 e1 = t.db - t.da, e2 = t.dc - t.da;
  const Vec3 p = cross(d, e2);
  const double det = dot(e1, p);
  const double scale = norm(d) * norm(e1) * norm(e2);
  if (std::fabs(det) <= 1e-9 * scale) return true;
  const double inverse = 1.0 / det;
  const Vec3 tv = o - t.da;
  const double u = dot(tv, p) * inverse;
  constexpr double margin = 1e-7;
  if (u < -margin || u > 1 + margin) return false;
  const Vec3 q = cross(tv, e1);
  const double v = dot(d, q) * inverse;
  if (v < -margin || u + v > 1 + margin) return false;
  s = dot(e2, q) * inverse;
  return s >= -margin * (1 + norm(tv) / std::fmax(norm(d), 1e-300));
}

struct Sample {
  ExactFT t;
  /// The parameter bisection halves: t as a double (interior samples are
  /// doubles, so their numbers stay shallow), or on an interval too narrow
  /// for doubles the fraction of the way along it (eeeNarrowInterval).
  double td = 0.0;
  bool visible = false;  // the line exists, meets both edges, is unblocked and lands on a lit front
  int polygonId = -1;
  int triangle = -1;
  ExactPoint3 hit;
  Vec3 hitApprox;
  bool inside = false;   ///< t is a double inside a family interval (EeeSampler::at)
  bool rounded = false;  ///< hit is roundedHit's (EeeSampler::roundedOn)
  const ExactTriangle* receiver = nullptr;
  /// Past the generators the line lands on no lit front: where it ends
  /// (EeeLineEnds::darkEnds).
  std::optional<Vec3> darkEnd;
  /// Why an invisible line is not an event (the kFails bits), every reason
  /// once EeeSampler::failures has tested them all (at() stops at the first).
  mutable unsigned char fails = 0;
  mutable bool allFailsKnown = false;
  /// Blocked (once failures has tested it): the polygons between the light
  /// and the generators, ascending.
  mutable std::vector<int> blockers;
};

/// Reasons a sampled line is no visible event.
constexpr unsigned char kFailsInvalid = 1;      ///< misses a segment or the light, or points back
constexpr unsigned char kFailsNotEvent = 2;     ///< the filter (type 5: an edge not an outline edge)
constexpr unsigned char kFailsBlocked = 4;      ///< a polygon between the light and the generators
constexpr unsigned char kFailsNoReceiver = 8;   ///< past them, no lit front (at this layer)
constexpr unsigned char kFailsUndefined = 0xff; ///< no line at all: shares every reason

class EeeSampler {
 public:
  EeeSampler(const EeeFamily& family, const ExactAffine& lightPlane, const std::vector<const ExactTriangle*>& blockers,
             const EeeLineFilter& isEvent, const HidingExemption& exempt, const Box3& bounds,
             const std::vector<bool>* nearLight, bool roundCurved)
      : round_(roundCurved), family_(family), lightPlane_(lightPlane), blockers_(blockers), index_(blockers), isEvent_(isEvent),
        exempt_(exempt), bounds_(bounds) {
    // Ending lines early (see EeeCastOptions::nearLight): the farthest a
    // receiver can lie past a line's first hit is 1e-6 of the longest line
    // (from the light, inside the bounds, to their far side).
    stopEarly_ = nearLight && !bounds.empty();
    for (const ExactTriangle* t : blockers)
      stopEarly_ = stopEarly_ && !(*nearLight)[static_cast<std::size_t>(t->polygonId)];
    if (stopEarly_) longestLine_ = bounds.diagonal();
    // A line through a generator edge meets a plane holding that edge only on
    // the edge (or runs in it): such a triangle's hit is always the
    // generator's own touch, known once here instead of by comparing each
    // sample's hit with the generator exactly (equal values the intervals
    // cannot separate: an exact evaluation per hit).
    auto holds = [](const ExactTriangle& t, const ExactPoint3& a, const ExactPoint3& b) {
      return CGAL::coplanar(t.a, t.b, t.c, a) && CGAL::coplanar(t.a, t.b, t.c, b);
    };
    if (round_) {
      planar_ = eeeFamilyIsPlanar(family);
      // In coordinates about the parameter edge's first point (rounding
      // then keeps to the scene's scale wherever the scene lies), E1 and E2
      // by their lines' canonical points (canonicalLinePoints): families on
      // the same lines (collinear occluder edges) round their common curve
      // alike, and it stays one edge of the mesh.
      const std::array<const ExactPoint3*, 6> points{&family.lightFrom, &family.lightTo, &family.a1,
                                                      &family.b1,        &family.a2,      &family.b2};
      bool exact = true;
      for (const ExactPoint3* point : points) exact = exact && isPlainDouble(*point);
      if (exact) {
        const auto [a1, b1] = canonicalLinePoints(family.a1, family.b1, family.lightFrom);
        const auto [a2, b2] = canonicalLinePoints(family.a2, family.b2, family.lightFrom);
        origin_ = nearDoubles(family.lightFrom);
        plain_ = std::array<Vec3, 5>{nearDoubles(family.lightTo) - origin_, a1, b1, a2, b2};
      }
    }
    const bool typeFive = !family.lightPolygon.empty();
    generatorPlanes_.reserve(blockers.size());
    for (const ExactTriangle* t : blockers) {
      unsigned char flags = 0;
      if (holds(*t, family.a1, family.b1) || holds(*t, family.a2, family.b2)) flags |= kHoldsE12;
      if (typeFive && holds(*t, family.lightFrom, family.lightTo)) flags |= kHoldsE0;
      generatorPlanes_.push_back(flags);
    }
  }

  /// Where sampled lines past the generators that landed on no lit front end.
  const EeeLineEnds& lineEnds() const { return lineEnds_; }
  /// The most receivers one sampled line reached (reachedHits: coincident
  /// receivers, or copies a rounding error behind the first).
  std::size_t mostReceivers() const { return mostReceivers_; }
  /// Which of a line's receivers, nearest first, samples report.
  void setLayer(std::size_t layer) { layer_ = layer; }
  /// The interval the next samples lie in (what a fraction is of, when it is
  /// too narrow for doubles).
  void setInterval(const std::pair<ExactFT, ExactFT>& interval) {
    narrow_ = eeeNarrowInterval(interval);
    interval_ = interval;
  }

  /// The sample at a bisection's parameter (inside a run: see at below).
  Sample at(double t) const {
    Sample sample = at(narrow_ ? eeeFractionOf(interval_, t) : ExactFT(t), !narrow_);
    sample.td = t;
    return sample;
  }

  /// `inside`: t is a double strictly inside a family interval, so the
  /// sample becomes an interior vertex of a curved trace; its hit is then
  /// rounded (roundedHit). The intervals' ends stay exact constructions:
  /// they are where the trace meets other events.
  Sample at(const ExactFT& t, bool inside) const {
    Sample sample;
    sample.t = t;
    sample.td = CGAL::to_double(t);
    sample.inside = inside;
    const auto line = eeeLineAt(family_, lightPlane_, t);
    if (!line) {
      sample.fails = kFailsUndefined;
      sample.allFailsKnown = true;
      return sample;
    }
    if (!eeeLineValid(*line)) {
      sample.fails = kFailsInvalid;
      return sample;
    }
    if (isEvent_ && !isEvent_(*line)) {
      sample.fails = kFailsNotEvent;
      return sample;
    }
    std::vector<Hit> hits;
    if (!trace(*line, hits, true)) {
      sample.fails = kFailsBlocked;
      return sample;
    }
    sample.allFailsKnown = true;
    std::vector<const Hit*> receivers = frontReceivers(hits, line->origin);
    mostReceivers_ = std::max(mostReceivers_, receivers.size());
    if (receivers.empty()) {
      noteLineEnd(reachedHits(alongOf(hits), exempt_), hits, *line, sample);
      sample.fails = kFailsNoReceiver;
      return sample;
    }
    if (layer_ >= receivers.size()) {
      sample.fails = kFailsNoReceiver;
      return sample;
    }
    const Hit& hit = *receivers[layer_];
    sample.visible = true;
    sample.polygonId = hit.triangle->polygonId;
    sample.triangle = hit.triangle->index;
    sample.hit = hit.point;
    sample.hitApprox = nearDoubles(sample.hit);
    sample.receiver = hit.triangle;
    if (inside && round_)
      if (std::optional<ExactPoint3> rounded = roundedOn(sample.td, *hit.triangle, sample.hitApprox)) {
        sample.hit = std::move(*rounded);
        sample.hitApprox = nearDoubles(sample.hit);
        sample.rounded = true;
      }
    return sample;
  }

  /// Every reason an invisible sample's line is no visible event (the first
  /// one found is all at() tests).
  unsigned char failures(const Sample& sample) const {
    if (sample.visible || sample.allFailsKnown) return sample.fails;
    const auto line = eeeLineAt(family_, lightPlane_, sample.t);
    unsigned char fails = 0;
    if (!eeeLineValid(*line)) fails |= kFailsInvalid;
    if (isEvent_ && !isEvent_(*line)) fails |= kFailsNotEvent;
    std::vector<Hit> hits;
    if (!trace(*line, hits, false, &sample.blockers)) fails |= kFailsBlocked;
    if (layer_ >= frontReceivers(hits, line->origin).size()) fails |= kFailsNoReceiver;
    sample.fails = fails;
    sample.allFailsKnown = true;
    return fails;
  }

 private:
  struct Hit {
    ExactFT s;
    const ExactTriangle* triangle;
    ExactPoint3 point;
  };

  /// The line's hits past its generators, nearest first (ties by polygon and
  /// triangle), in `hits`; false when a polygon lies between the light and
  /// the generators (then, with `stopWhenBlocked`, `hits` is incomplete;
  /// without, those polygons are in `blockers`, ascending).
  bool trace(const EeeLine& line, std::vector<Hit>& hits, bool stopWhenBlocked,
             std::vector<int>* blockers = nullptr) const {
    bool unblocked = true;
    ExactFT last = line.s1 > line.s2 ? line.s1 : line.s2;
    if (line.throughE0 && line.s0 > last) last = line.s0;
    const Ray3 ray(line.origin, line.direction);
    const ExactFT dd = line.direction * line.direction;
    // Doubles for the index and the Möller–Trumbore filter: from the
    // intervals, without the exact evaluation to_double would ask for.
    const Vec3 origin = nearDoubles(line.origin);
    const Vec3 direction = nearDoubles(line.direction);
    index_.candidates(origin, direction, candidates_);
    // Nearest first (by the doubles' guess), so that the first receiver is
    // known early and triangles wholly beyond it (with a margin of 1e-5 of
    // the longest line, ten times the farthest an exempt receiver lies
    // past it) need no exact test.
    ordered_.clear();
    for (const int b : candidates_) {
      const ExactTriangle* triangle = blockers_[static_cast<std::size_t>(b)];
      if ((generatorPlanes_[b] & kHoldsE12) || ((generatorPlanes_[b] & kHoldsE0) && line.throughE0)) continue;
      double guess;
      if (mayHit(origin, direction, *triangle, guess)) ordered_.emplace_back(guess, b);
    }
    if (stopEarly_) std::sort(ordered_.begin(), ordered_.end());
    const double directionLength = norm(direction);
    const double dd2 = dot(direction, direction);
    std::optional<double> stopAt;  // s beyond which a triangle wholly lies: skipped
    for (const auto& [guess, b] : ordered_) {
      const ExactTriangle* triangle = blockers_[static_cast<std::size_t>(b)];
      if (stopAt) {
        auto along = [&](const Vec3& v) { return dot(v - origin, direction) / dd2; };
        if (std::min({along(triangle->da), along(triangle->db), along(triangle->dc)}) > *stopAt) continue;
      }
      const Triangle3 tri(triangle->a, triangle->b, triangle->c);
      if (tri.is_degenerate() || !CGAL::do_intersect(ray, tri)) continue;
      const auto meeting = CGAL::intersection(ray, tri);
      const ExactPoint3* point = meeting ? boost::get<ExactPoint3>(&*meeting) : nullptr;
      if (!point) continue;  // the ray runs inside the triangle's plane: it only grazes it
      const ExactFT s = (*point - line.origin) * line.direction / dd;
      if (s == line.s1 || s == line.s2 || (line.throughE0 && s == line.s0))
        continue;  // the generators' faces touch the line there
      if (CGAL::sign(s) != CGAL::POSITIVE) continue;
      if (s < last) {  // blocked between the light and the generators
        unblocked = false;
        if (stopWhenBlocked) return false;
        if (blockers) blockers->push_back(triangle->polygonId);
        continue;
      }
      hits.push_back({s, triangle, *point});
      if (stopEarly_) {
        const double bound = CGAL::to_interval(s).second + 1e-5 * longestLine_ / std::fmax(directionLength, 1e-300);
        if (!stopAt || bound < *stopAt) stopAt = bound;
      }
    }
    if (blockers) {
      std::sort(blockers->begin(), blockers->end());
      blockers->erase(std::unique(blockers->begin(), blockers->end()), blockers->end());
    }
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
      if (a.s != b.s) return a.s < b.s;
      if (a.triangle->polygonId != b.triangle->polygonId) return a.triangle->polygonId < b.triangle->polygonId;
      return a.triangle->index < b.triangle->index;
    });
    return unblocked;
  }

  static std::vector<LineHit> alongOf(const std::vector<Hit>& hits) {
    std::vector<LineHit> along;
    for (const Hit& hit : hits) along.push_back({hit.s, hit.triangle->polygonId});
    return along;
  }

  /// The receivers among a line's hits: reached, one triangle per polygon,
  /// front facing the line from `origin` (only a receiver's front side
  /// gathers light).
  std::vector<const Hit*> frontReceivers(const std::vector<Hit>& hits, const ExactPoint3& origin) const {
    std::vector<const Hit*> receivers;
    std::vector<int> polygons;
    for (const std::size_t r : reachedHits(alongOf(hits), exempt_)) {
      const Hit& hit = hits[r];
      if (std::find(polygons.begin(), polygons.end(), hit.triangle->polygonId) != polygons.end()) continue;
      polygons.push_back(hit.triangle->polygonId);
      const ExactTriangle& tri = *hit.triangle;
      if (CGAL::orientation(tri.a, tri.b, tri.c, origin) == CGAL::POSITIVE) receivers.push_back(&hit);
    }
    return receivers;
  }

 public:

  /// The parameter edge's first point plus roundedHit, where the trace is
  /// curved (curvedOn) and that lies within 1e-9 (relative) of `exact`, the
  /// exact point's approximation; nothing otherwise (the point then stays
  /// exact). One shallow node over two points of doubles.
  std::optional<ExactPoint3> roundedOn(double t, const ExactTriangle& triangle, const Vec3& exact) const {
    if (planar_ || !curvedOn(triangle)) return std::nullopt;
    const std::optional<Vec3> local = roundedHit(t, triangle);
    if (!local || !(norm(origin_ + *local - exact) <= 1e-9 * (1 + norm(exact)))) return std::nullopt;
    return family_.lightFrom + Vector3(local->x, local->y, local->z);
  }

  /// Whether the family's trace on `triangle`'s plane is curved. A
  /// non-planar family can still leave a straight trace on some plane (its
  /// conic there degenerates into a line meeting all its lines), which
  /// other events may share exactly; such traces keep exact vertices, so
  /// that they merge as they would unrounded. Decided once per triangle,
  /// exactly, from three of the family's lines at fixed parameters (a
  /// proper conic holds no three collinear points), so every cast, whatever
  /// runs it covers, decides alike; where a line is undefined, straight.
  bool curvedOn(const ExactTriangle& triangle) const {
    const auto key = std::make_pair(triangle.polygonId, triangle.index);
    if (const auto known = curvedOn_.find(key); known != curvedOn_.end()) return known->second;
    std::array<ExactPoint3, 3> points;
    bool curved = true;
    for (std::size_t i = 0; i < 3 && curved; ++i) {
      const std::optional<ExactPoint3> p = planeHit(ExactFT(0.25 * static_cast<double>(i + 1)), triangle);
      if (p) points[i] = *p;
      curved = p.has_value();
    }
    curved = curved && !CGAL::collinear(points[0], points[1], points[2]);
    curvedOn_.emplace(key, curved);
    return curved;
  }

  /// Where the line at t meets `triangle`'s plane, in doubles from the
  /// generators' own doubles, relative to the parameter edge's first point
  /// (origin_). An interior vertex of a curved trace is one of
  /// the chord ends approximating it, so rounding it costs nothing the chord
  /// tolerance has not already allowed, and it spares keeping the exact
  /// construction's whole DAG with every mesh vertex (most of the heap of
  /// EEE-rich scenes). These doubles do not depend on what was evaluated
  /// before (the exact hit's intervals do), so every cast of the family,
  /// full or incremental, places its vertices alike. Nothing where the
  /// generators are not plain doubles or the line is nearly in the plane.
  std::optional<Vec3> roundedHit(double t, const ExactTriangle& triangle) const {
    if (!plain_) return std::nullopt;
    const auto& [to, a1, b1, a2, b2] = *plain_;
    const Vec3 at = to * t;
    const Vec3 d = cross(cross(a1 - at, b1 - at), cross(a2 - at, b2 - at));
    const Vec3& normal = triangle.planeNormal;
    const double rise = dot(normal, d);
    if (!(std::fabs(rise) > 1e-6 * norm(normal) * norm(d))) return std::nullopt;
    return at + d * (dot(normal, (triangle.planePoint - origin_) - at) / rise);
  }

  /// Where the line at t meets the plane of `triangle` (on the conic, even
  /// where the line is blocked or misses the triangle itself).
  std::optional<ExactPoint3> planeHit(const ExactFT& t, const ExactTriangle& triangle) const {
    const auto line = eeeLineAt(family_, lightPlane_, t);
    if (!line) return std::nullopt;
    const ExactPlane3 plane(triangle.a, triangle.b, triangle.c);
    const ExactFT f0 = plane.a() * line->origin.x() + plane.b() * line->origin.y() + plane.c() * line->origin.z() + plane.d();
    const ExactFT slope = plane.a() * line->direction.x() + plane.b() * line->direction.y() + plane.c() * line->direction.z();
    if (CGAL::sign(slope) == CGAL::ZERO) return std::nullopt;
    return line->origin + line->direction * (-f0 / slope);
  }

 private:
  bool round_ = false;  ///< EeeCastOptions::roundCurvedVertices
  bool narrow_ = false;
  std::pair<ExactFT, ExactFT> interval_;
  const EeeFamily& family_;
  const ExactAffine& lightPlane_;
  const std::vector<const ExactTriangle*>& blockers_;
  LineBlockerIndex index_;
  mutable std::vector<int> candidates_;  ///< scratch: the blockers near the line being sampled
  mutable std::vector<std::pair<double, int>> ordered_;  ///< scratch: (guessed s, blocker) of those it may hit
  bool stopEarly_ = false;
  double longestLine_ = 0.0;
  mutable std::map<std::pair<int, int>, bool> curvedOn_;  ///< (polygon, triangle) → curvedOn
  bool planar_ = false;  ///< eeeFamilyIsPlanar: straight traces, whose every vertex stays exact
  Vec3 origin_;  ///< the parameter edge's first point, where the generators are doubles
  std::optional<std::array<Vec3, 5>> plain_;  ///< then the others about it: to, a1, b1, a2, b2
  static constexpr unsigned char kHoldsE12 = 1, kHoldsE0 = 2;
  std::vector<unsigned char> generatorPlanes_;  ///< per blocker: its plane holds E1 or E2, E0
  const EeeLineFilter& isEvent_;
  const HidingExemption& exempt_;
  std::size_t layer_ = 0;
  const Box3 bounds_;
  mutable EeeLineEnds lineEnds_;  ///< darkEnds: runs not known here (-1)

  /// A line past the generators with no lit front among the polygons it
  /// reaches (each then seen from the back): it ends at the first; reaching
  /// none, where it leaves the bounds, or never.
  template <typename Hits>
  void noteLineEnd(const std::vector<std::size_t>& reached, const Hits& hits, const EeeLine& line,
                   Sample& sample) const {
    if (!reached.empty()) {
      sample.darkEnd = nearDoubles(hits[reached.front()].point);
    } else if (const std::optional<Vec3> exit = leavesBounds(nearDoubles(line.origin), nearDoubles(line.direction))) {
      sample.darkEnd = *exit;
    } else {
      lineEnds_.unbounded = true;
      return;
    }
    lineEnds_.darkEnds.emplace_back(-1, *sample.darkEnd);
  }

  /// Where the ray from o along d leaves the bounds; nothing when o is not
  /// inside them (or there are none).
  std::optional<Vec3> leavesBounds(const Vec3& o, const Vec3& d) const {
    if (bounds_.empty()) return std::nullopt;
    double leave = HUGE_VAL;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(o[axis] > bounds_.lo[axis] && o[axis] < bounds_.hi[axis])) return std::nullopt;
      if (d[axis] > 0) leave = std::fmin(leave, (bounds_.hi[axis] - o[axis]) / d[axis]);
      if (d[axis] < 0) leave = std::fmin(leave, (bounds_.lo[axis] - o[axis]) / d[axis]);
    }
    if (!std::isfinite(leave)) return std::nullopt;
    return o + d * leave;
  }
  mutable std::size_t mostReceivers_ = 0;
};

bool sameReceiver(const Sample& a, const Sample& b) {
  return a.visible && b.visible && a.polygonId == b.polygonId && a.triangle == b.triangle;
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = dot(ab, ab);
  const double t = length2 > 0 ? std::fmax(0.0, std::fmin(1.0, dot(p - a, ab) / length2)) : 0.0;
  return norm(p - (a + ab * t));
}

class EeeRefiner {
 public:
  /// `straight`: the family's lines lie in one plane (eeeFamilyIsPlanar), so the
  /// pieces one run leaves on one receiver are collinear and are given as
  /// one segment (the arrangement would merge them back anyway; inserting
  /// each, with vertices whose every comparison is an exact evaluation, was
  /// most of the insertion of axis-aligned scenes).
  EeeRefiner(const EeeSampler& sampler, const EeeCastOptions& options, bool straight, std::vector<ReceiverPiece>& out)
      : sampler_(sampler), options_(options), straight_(straight), out_(out) {}

  /// Pieces of different runs stay apart: a run is what an update re-casts.
  void beginRun() { runStart_ = out_.size(); }

  void refine(const Sample& a, const Sample& b, int depth) {
    if (sameReceiver(a, b)) {
      const double mid = 0.5 * (a.td + b.td);
      if (!(mid > a.td && mid < b.td)) {  // no double left between them
        emit(a, b);
        return;
      }
      const Sample m = sampler_.at(mid);
      if (sameReceiver(a, m) &&
          (depth >= options_.maxDepth ||
           distanceToSegment(m.hitApprox, a.hitApprox, b.hitApprox) <= options_.chordTolerance)) {
        emit(a, m);
        emit(m, b);
        return;
      }
      if (depth >= options_.maxDepth) return;
      refine(a, m, depth + 1);
      refine(m, b, depth + 1);
      return;
    }
    if (!a.visible && !b.visible) {
      // Visible lines between two invisible ones: where each fails for a
      // reason that holds at the other (a line leaving the light on one
      // side, blocked on the other), they may hold in between (a stretch
      // narrower than the initial samples' step, between an EEEE line and a
      // blocker's edge: stepped-tower). Where a reason is shared, an island
      // needs it to change twice, which the initial samples' density finds;
      // but two lines blocked by different polygons may pass a gap between
      // them (session 27, clutter-dense-1500: a stretch of 0.04 of a run
      // between a box stacked on the first edge's box and the face plane
      // that ends the run).
      const double mid = 0.5 * (a.td + b.td);
      if (depth >= options_.maxDepth || !(mid > a.td && mid < b.td)) return;
      const unsigned char shared = sampler_.failures(a) & sampler_.failures(b);
      if (shared && !(shared == kFailsBlocked && disjoint(a.blockers, b.blockers))) return;
      const Sample m = sampler_.at(mid);
      refine(a, m, depth + 1);
      refine(m, b, depth + 1);
      return;
    }
    // A change of receiver or of visibility: bisect until the two samples are
    // within the tolerance on the receiver, then run each visible side on to
    // the other sample's line (a hair past the true end, so the curve meets
    // the edge that ends it instead of leaving a gap between two faces).
    // Two receivers: each within the tolerance on the other's plane too, or
    // the overshoot can fall short (lines steep to a box side standing on
    // the floor reach its plane four times as far below the floor as they
    // land in front: session 26, a trace on clutter-dense-1500 ended 4.5e-7 m
    // above a box side's bottom edge, and the faces on its two sides merged).
    const double mid = 0.5 * (a.td + b.td);
    const bool close = depth >= options_.maxDepth || !(mid > a.td && mid < b.td) ||
                       (a.visible && b.visible && norm(a.hitApprox - b.hitApprox) <= options_.chordTolerance &&
                        closeOnPlane(a, b) && closeOnPlane(b, a)) ||
                       (a.visible != b.visible && closeOnPlane(a.visible ? a : b, a.visible ? b : a));
    if (close) {
      overshoot(a, b);
      overshoot(b, a);
      return;
    }
    const Sample m = sampler_.at(mid);
    refine(a, m, depth + 1);
    refine(m, b, depth + 1);
  }

 private:
  static bool disjoint(const std::vector<int>& a, const std::vector<int>& b) {
    for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
      if (a[i] == b[j]) return false;
      (a[i] < b[j] ? i : j)++;
    }
    return true;
  }

  bool closeOnPlane(const Sample& visible, const Sample& other) const {
    const auto p = sampler_.planeHit(other.t, *visible.receiver);
    return p && norm(nearDoubles(*p) - visible.hitApprox) <= options_.chordTolerance;
  }

  void overshoot(const Sample& visible, const Sample& other) {
    if (!visible.visible || sameReceiver(visible, other)) return;
    const auto p = sampler_.planeHit(other.t, *visible.receiver);
    if (!p || !(norm(nearDoubles(*p) - visible.hitApprox) <= 2 * options_.chordTolerance)) return;
    // Rounded like a sample where the other line's is: across a diagonal
    // of one polygon the two runs' overshoots are then the same chord.
    if (visible.rounded && other.inside)
      if (const std::optional<ExactPoint3> rounded = sampler_.roundedOn(other.td, *visible.receiver, nearDoubles(*p))) {
        push(visible.polygonId, visible.hit, *rounded);
        return;
      }
    push(visible.polygonId, visible.hit, *p);
  }

  void emit(const Sample& a, const Sample& b) { push(a.polygonId, a.hit, b.hit); }

  void push(int receiver, const ExactPoint3& from, const ExactPoint3& to) {
    // On from the run's last piece where that ends at this one's very point
    // (the same lazy object: the sample both came from).
    if (straight_ && out_.size() > runStart_ && out_.back().receiverId == receiver &&
        out_.back().b.id() == from.id()) {
      if (out_.back().a != to) out_.back().b = to;
      return;
    }
    if (from != to) out_.push_back({receiver, from, to});
  }

  const EeeSampler& sampler_;
  const EeeCastOptions& options_;
  bool straight_;
  std::vector<ReceiverPiece>& out_;
  std::size_t runStart_ = 0;
};

}  // namespace

bool eeeFamilyIsPlanar(const EeeFamily& f) {
  auto coplanar = [](const ExactPoint3& p, const ExactPoint3& q, const ExactPoint3& r, const ExactPoint3& s) {
    return CGAL::orientation(p, q, r, s) == CGAL::COPLANAR;
  };
  return coplanar(f.lightFrom, f.lightTo, f.a1, f.b1) || coplanar(f.lightFrom, f.lightTo, f.a2, f.b2) ||
         coplanar(f.a1, f.b1, f.a2, f.b2);
}

std::optional<EeeLine> eeeLineAt(const EeeFamily& family, const ExactAffine& lightPlane, const ExactFT& t) {
  EeeLine line;
  const ExactPoint3 at = lerp(family.lightFrom, family.lightTo, t);
  const Vector3 n1 = CGAL::cross_product(family.a1 - at, family.b1 - at);
  const Vector3 n2 = CGAL::cross_product(family.a2 - at, family.b2 - at);
  Vector3 d = CGAL::cross_product(n1, n2);
  if (d == CGAL::NULL_VECTOR) return std::nullopt;
  const ExactFT rise = lightPlane.a * d.x() + lightPlane.b * d.y() + lightPlane.c * d.z();
  if (CGAL::sign(rise) == CGAL::ZERO) return std::nullopt;
  if (CGAL::sign(rise) == CGAL::NEGATIVE) d = -d;
  line.direction = d;
  line.origin = at;
  if (!family.lightPolygon.empty()) {
    // Back along the line to the light's plane; E0 lies s0 beyond.
    line.throughE0 = true;
    line.s0 = lightPlane(at) / CGAL::abs(rise);
    line.origin = at - d * line.s0;
    const Vector3 normal(lightPlane.a, lightPlane.b, lightPlane.c);
    const std::size_t n = family.lightPolygon.size();
    bool left = false, right = false;
    for (std::size_t k = 0; k < n; ++k) {
      const ExactPoint3& p = family.lightPolygon[k];
      const ExactPoint3& q = family.lightPolygon[(k + 1) % n];
      const CGAL::Sign side = CGAL::sign(CGAL::cross_product(q - p, line.origin - p) * normal);
      left = left || side == CGAL::POSITIVE;
      right = right || side == CGAL::NEGATIVE;
    }
    line.onLight = !(left && right);
  }
  const auto m1 = meetInPlane(line.origin, d, family.a1, family.b1);
  const auto m2 = meetInPlane(line.origin, d, family.a2, family.b2);
  if (!m1 || !m2) return std::nullopt;
  std::tie(line.s1, line.u1) = *m1;
  std::tie(line.s2, line.u2) = *m2;
  return line;
}

bool eeeLineValid(const EeeLine& line) {
  auto inUnit = [](const ExactFT& u) { return CGAL::sign(u) != CGAL::NEGATIVE && u <= 1; };
  return inUnit(line.u1) && inUnit(line.u2) && CGAL::sign(line.s1) == CGAL::POSITIVE &&
         CGAL::sign(line.s2) == CGAL::POSITIVE && line.onLight &&
         (!line.throughE0 || CGAL::sign(line.s0) == CGAL::POSITIVE);
}

bool eeeNarrowInterval(const std::pair<ExactFT, ExactFT>& interval) {
  const double d0 = CGAL::to_double(interval.first), d1 = CGAL::to_double(interval.second);
  return !(d1 - d0 > 1e-7 * std::fmax(1.0, std::fabs(d0)));
}

ExactFT eeeFractionOf(const std::pair<ExactFT, ExactFT>& interval, double fraction) {
  if (fraction == 0) return interval.first;
  if (fraction == 1) return interval.second;
  return interval.first + (interval.second - interval.first) * ExactFT(fraction);
}

std::vector<ExactFT> eeeSampleParameters(const std::pair<ExactFT, ExactFT>& interval, const EeeCastOptions& options) {
  const auto& [t0, t1] = interval;
  const int n = std::max(1, options.initialSamples);
  if (eeeNarrowInterval(interval)) {
    // Nearly parallel edges: the whole family comes from a sliver of the
    // light edge no double resolves; its samples are fractions of the way.
    std::vector<ExactFT> ts;
    if (t0 == t1) return {t0, t1};
    for (int i = 0; i <= n; ++i) ts.push_back(eeeFractionOf(interval, static_cast<double>(i) / n));
    return ts;
  }
  std::vector<ExactFT> ts{t0};
  const double d0 = CGAL::to_double(t0), d1 = CGAL::to_double(t1);
  double last = d0;
  for (int i = 1; i < n; ++i) {
    // Interior parameters are doubles, so their numbers stay shallow.
    const double t = d0 + (d1 - d0) * i / n;
    if (t > last && ExactFT(t) > t0 && ExactFT(t) < t1) {
      ts.emplace_back(t);
      last = t;
    }
  }
  ts.push_back(t1);
  return ts;
}

std::vector<ReceiverPiece> castEee(const EeeFamily& family, const ExactAffine& lightPlane,
                                   const std::vector<std::pair<ExactFT, ExactFT>>& intervals,
                                   const std::vector<const ExactTriangle*>& blockers, const EeeCastOptions& options,
                                   EeeLineEnds* lineEnds, const EeeLineFilter& isEvent, const EeeRunSelection& castRun,
                                   std::vector<int>* pieceRuns, const HidingExemption& exempt) {
  std::vector<ReceiverPiece> pieces;
  std::vector<std::pair<int, Vec3>> darkEnds;  // (run, point), see EeeLineEnds
  EeeSampler sampler(family, lightPlane, blockers, isEvent, exempt, options.bounds, options.nearLight,
                       options.roundCurvedVertices);
  EeeRefiner refiner(sampler, options, eeeFamilyIsPlanar(family), pieces);
  // Layer 0: each line's nearest receiver. Deeper layers (the lines'
  // second, third… receivers: coincident copies) only on runs where one of
  // the two initial samples sees that layer.
  for (std::size_t layer = 0; layer == 0 || layer < sampler.mostReceivers(); ++layer) {
    sampler.setLayer(layer);
    int run = 0;
    for (const auto& interval : intervals) {
      const std::vector<ExactFT> ts = eeeSampleParameters(interval, options);
      sampler.setInterval(interval);
      const bool narrow = eeeNarrowInterval(interval);
      std::vector<std::optional<Sample>> samples(ts.size());
      auto sampleAt = [&](std::size_t i) -> const Sample& {
        if (!samples[i]) {
          samples[i] = sampler.at(ts[i], !narrow && i > 0 && i + 1 < ts.size());
          if (narrow) samples[i]->td = static_cast<double>(i) / static_cast<double>(ts.size() - 1);
        }
        return *samples[i];
      };
      for (std::size_t i = 0; i + 1 < ts.size(); ++i, ++run) {
        if (castRun && !castRun(run)) continue;
        const std::size_t logged = sampler.lineEnds().darkEnds.size();
        // The run's own two lines, whichever run sampled them first.
        for (std::size_t k : {i, i + 1})
          if (sampleAt(k).darkEnd) darkEnds.emplace_back(run, *sampleAt(k).darkEnd);
        if (layer > 0 && !sampleAt(i).visible && !sampleAt(i + 1).visible) continue;
        const std::size_t before = pieces.size();
        refiner.beginRun();
        refiner.refine(sampleAt(i), sampleAt(i + 1), 0);
        if (pieceRuns) pieceRuns->insert(pieceRuns->end(), pieces.size() - before, run);
        const auto& log = sampler.lineEnds().darkEnds;  // the lines the bisections sampled
        for (std::size_t k = logged; k < log.size(); ++k) darkEnds.emplace_back(run, log[k].second);
      }
    }
  }
  if (lineEnds) {
    lineEnds->unbounded = sampler.lineEnds().unbounded;
    lineEnds->darkEnds = std::move(darkEnds);
  }
  return pieces;
}

}  // namespace penumbra
