#include "events/PencilCasting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>

#include "events/LineReceivers.h"
#include "geometry/PlaneChart.h"

namespace penumbra {

namespace {

using Point2 = ExactPoint2;

/// (a − o) × (b − o): twice the signed area of (o, a, b).
ExactFT cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

Point2 lerp2(const Point2& a, const Point2& b, const ExactFT& t) {
  return {a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())};
}

/// A piece of a blocker (or of the light) inside one nappe of the pencil's
/// double cone, where the pencil parameter t runs monotonically along it.
struct ConePiece {
  int source = -1;  ///< index into the intersection list; -1 for the light
  Point2 p0, p1;
  ExactFT t0, t1;   ///< t0 < t1
};

class PencilPlane {
 public:
  PencilPlane(const Pencil& pencil, const PlaneChart& chart)
      : chart_(chart),
        apex_(chart.toChart(pencil.apex)),
        from_(chart.toChart(pencil.from)),
        to_(chart.toChart(pencil.to)),
        turn_(CGAL::orientation(apex_, from_, to_)),
        apex3_(nearDoubles(pencil.apex)),
        from3_(nearDoubles(pencil.from)),
        to3_(nearDoubles(pencil.to)) {}

  const PlaneChart& chart() const { return chart_; }
  const Point2& apex() const { return apex_; }
  /// The apex and the parameter segment in space, as doubles (distances only).
  const Vec3& apex3() const { return apex3_; }
  const Vec3& from3() const { return from3_; }
  const Vec3& to3() const { return to3_; }
  /// The parameter segment's ends, t = 0 and 1 (one number each: see clipHalfPlane).
  const ExactFT& zero() const { return zero_; }
  const ExactFT& one() const { return one_; }
  Point2 parameterPoint(const ExactFT& t) const { return lerp2(from_, to_, t); }

  /// The pencil parameter of the line through the apex and q.
  ExactFT parameterOf(const Point2& q) const {
    const ExactFT oFrom = cross2(apex_, from_, q), oTo = cross2(apex_, to_, q);
    return oFrom / (oFrom - oTo);
  }

  /// The parameters of points already met, by the point's lazy object: a
  /// point shared by several cuts (SharedCutPoints) gets one number, and
  /// comparing identical numbers needs no exact evaluation.
  using ParameterMemo = std::unordered_map<CGAL::Handle::Id_type, ExactFT>;

  /// Splits the segment into its parts inside the two nappes of the cone of
  /// pencil lines (lines through the apex and a point of the parameter segment).
  void addPieces(int source, const Point2& a, const Point2& b, std::vector<ConePiece>& out,
                 ParameterMemo* memo = nullptr) const {
    auto parameterAt = [&](const Point2& point) {
      if (!memo) return parameterOf(point);
      const auto [it, added] = memo->try_emplace(point.id());
      if (added) it->second = parameterOf(point);
      return it->second;
    };
    // A segment on a line through the apex meets each pencil line at most at
    // the apex or along one line: it bounds no interval of t.
    if (CGAL::orientation(apex_, a, b) == CGAL::COLLINEAR) return;
    for (int nappe : {+1, -1}) {
      Point2 p = a, q = b;
      const ExactFT* tp = nullptr;  // an end cut onto a boundary line has its parameter known
      const ExactFT* tq = nullptr;
      if (!clipHalfPlane(from_, nappe, p, q, zero_, tp, tq) || !clipHalfPlane(to_, -nappe, p, q, one_, tp, tq))
        continue;
      if (samePoint(p, q)) continue;
      ConePiece piece{source, p, q, tp ? *tp : parameterAt(p), tq ? *tq : parameterAt(q)};
      if (piece.t0 == piece.t1) continue;
      if (piece.t1 < piece.t0) {
        std::swap(piece.t0, piece.t1);
        std::swap(piece.p0, piece.p1);
      }
      out.push_back(std::move(piece));
    }
  }

  /// Position s along the pencil line through X(t): apex + s (X(t) − apex).
  ExactFT positionOnLine(const Point2& x, const ConePiece& piece) const {
    const ExactFT dx = x.x() - apex_.x(), dy = x.y() - apex_.y();
    const ExactFT ex = piece.p1.x() - piece.p0.x(), ey = piece.p1.y() - piece.p0.y();
    const ExactFT wx = piece.p0.x() - apex_.x(), wy = piece.p0.y() - apex_.y();
    return (wx * ey - wy * ex) / (dx * ey - dy * ex);
  }

  Point2 pointOnLine(const Point2& x, const ExactFT& s) const { return lerp2(apex_, x, s); }

 private:
  /// Keeps the part of (p, q) where orientation(apex, through, ·) is `side`·turn or zero.
  /// An end moved onto the line through the apex and `through` gets that
  /// line's parameter, `t` (shared, so that sorting the parameters compares
  /// the very same number instead of evaluating two equal ones exactly).
  bool clipHalfPlane(const Point2& through, int side, Point2& p, Point2& q, const ExactFT& t, const ExactFT*& tp,
                     const ExactFT*& tq) const {
    const ExactFT sign = side * (turn_ == CGAL::LEFT_TURN ? 1 : -1);
    const ExactFT fp = sign * cross2(apex_, through, p), fq = sign * cross2(apex_, through, q);
    const CGAL::Sign sp = CGAL::sign(fp), sq = CGAL::sign(fq);
    if (sp == CGAL::NEGATIVE && sq == CGAL::NEGATIVE) return false;
    if (sp == CGAL::NEGATIVE) {
      p = lerp2(p, q, fp / (fp - fq));
      tp = &t;
    } else if (sq == CGAL::NEGATIVE) {
      q = lerp2(p, q, fp / (fp - fq));
      tq = &t;
    }
    return true;
  }

  PlaneChart chart_;
  Point2 apex_, from_, to_;
  CGAL::Orientation turn_;
  ExactFT zero_{0}, one_{1};
  Vec3 apex3_, from3_, to3_;
};

/// The segment in which the plane cuts a triangle (or a convex polygon), if
/// any. With `crossingOnly`, a polygon that only touches the plane (no vertex
/// strictly on one side) gives nothing: a line of the plane meets it only on
/// its boundary, grazing it, and a grazing line is not blocked.
std::optional<std::pair<ExactPoint3, ExactPoint3>> cutConvex(const std::vector<ExactPoint3>& polygon,
                                                             const ExactAffine& plane, bool crossingOnly) {
  std::vector<ExactPoint3> points;
  const std::size_t n = polygon.size();
  std::vector<ExactFT> value(n);
  std::vector<CGAL::Sign> sign(n);
  bool allZero = true;
  for (std::size_t i = 0; i < n; ++i) {
    value[i] = plane(polygon[i]);
    sign[i] = CGAL::sign(value[i]);
    allZero = allZero && sign[i] == CGAL::ZERO;
  }
  if (allZero) return std::nullopt;  // in the plane: the lines only graze it
  if (crossingOnly) {
    const bool above = std::find(sign.begin(), sign.end(), CGAL::POSITIVE) != sign.end();
    const bool below = std::find(sign.begin(), sign.end(), CGAL::NEGATIVE) != sign.end();
    if (!above || !below) return std::nullopt;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (sign[i] == CGAL::ZERO) points.push_back(polygon[i]);
    if (sign[i] * sign[j] == CGAL::NEGATIVE)
      points.push_back(lerp(polygon[i], polygon[j], value[i] / (value[i] - value[j])));
  }
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() > 1 && points.front() == points.back()) points.pop_back();
  if (points.size() != 2) return std::nullopt;  // touches in a point, or misses
  return std::make_pair(points[0], points[1]);
}

/// Where the pencil line through X meets a convex polygon of its plane, as
/// positions s along it (s_in ≤ s_out), or nothing when it misses.
std::optional<std::pair<ExactFT, ExactFT>> chordOf(const PencilPlane& plane, const Point2& x,
                                                   const std::vector<Point2>& face) {
  std::optional<ExactFT> lo, hi;
  const std::size_t n = face.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = face[i];
    const Point2& b = face[(i + 1) % n];
    const CGAL::Orientation oa = CGAL::orientation(plane.apex(), x, a), ob = CGAL::orientation(plane.apex(), x, b);
    if (oa == ob && oa != CGAL::COLLINEAR) continue;  // edge on one side of the line
    std::vector<Point2> onLine;
    if (oa == CGAL::COLLINEAR) onLine.push_back(a);
    if (ob == CGAL::COLLINEAR) onLine.push_back(b);
    if (oa != CGAL::COLLINEAR && ob != CGAL::COLLINEAR) {
      const ExactFT fa = cross2(plane.apex(), x, a), fb = cross2(plane.apex(), x, b);
      onLine.push_back(lerp2(a, b, fa / (fa - fb)));
    }
    for (const Point2& q : onLine) {
      // s with q = apex + s (x − apex), along the larger coordinate of the direction.
      const ExactFT dx = x.x() - plane.apex().x(), dy = x.y() - plane.apex().y();
      const ExactFT s = CGAL::abs(dx) >= CGAL::abs(dy) ? (q.x() - plane.apex().x()) / dx
                                                        : (q.y() - plane.apex().y()) / dy;
      if (!lo || s < *lo) lo = s;
      if (!hi || s > *hi) hi = s;
    }
  }
  if (!lo) return std::nullopt;
  return std::make_pair(*lo, *hi);
}

/// The frontier over one interval of t (see PencilFrontier): from the light
/// piece (or point) to the nearest non-generator hit beyond it, as triangles
/// covering that region of the plane.
template <class Hits, class IsGenerator>
void addFrontierCell(const Pencil& pencil, const PencilPlane& plane, const std::vector<ConePiece>& pieces,
                     const Hits& hits, const ExactFT& light, bool forward, const IsGenerator& isGenerator,
                     const ExactFT& t0, const ExactFT& t1, bool withTriangles, PencilFrontier& frontier) {
  const ConePiece* end = nullptr;
  const ConePiece* lightPiece = nullptr;
  std::optional<ExactFT> endS;
  for (const auto& hit : hits) {
    const ExactFT& s = hit.s;
    if (isGenerator(s)) continue;
    if (forward ? !(s > light) : !(s < light)) continue;
    if (!endS || (forward ? (s < *endS) : (s > *endS))) {
      endS = s;
      end = &pieces[hit.piece];
    }
  }
  for (const ConePiece& piece : pieces)
    if (piece.source < 0 && !(piece.t0 > t0) && !(piece.t1 < t1)) lightPiece = &piece;
  if (!end && pencil.reach <= 0.0) {
    frontier.everywhere = true;
    return;
  }
  // A corner at position s along the line through X(t); its distance from
  // the apex extends the frontier's reach beyond the parameter segment
  // (s > 1) or behind the apex (s < 0).
  auto pointAt = [&](const ExactFT& t, const ConePiece* piece, std::optional<ExactFT> s) {
    const Point2 x = plane.parameterPoint(t);
    const ExactFT position = piece ? plane.positionOnLine(x, *piece) : *s;
    // From the intervals alone (never an exact evaluation), rounded outwards.
    const CGAL::Interval_nt<> si = CGAL::to_interval(position);
    const CGAL::Interval_nt<> ti = CGAL::to_interval(t);
    auto lengthAt = [&](double u) { return norm(plane.from3() + (plane.to3() - plane.from3()) * u - plane.apex3()); };
    const double length = std::max(lengthAt(ti.inf()), lengthAt(ti.sup()));  // convex in t
    const double slack = 1.0 + 1e-9;
    if (si.sup() > 1.0) frontier.beyondReach = std::max(frontier.beyondReach, si.sup() * length * slack);
    if (si.inf() < 0.0) frontier.behindReach = std::max(frontier.behindReach, -si.inf() * length * slack);
    return plane.pointOnLine(x, position);
  };
  // Where a line meets nothing: far along it, in the units of s (|X(t) − apex|).
  std::optional<ExactFT> farS;
  if (!end) {
    frontier.endless = true;
    double shortest = HUGE_VAL;
    for (const ExactFT& t : {t0, t1}) {
      const Point2 x = plane.parameterPoint(t);
      shortest = std::min(shortest, std::sqrt(CGAL::to_double(CGAL::squared_distance(x, plane.apex()))));
    }
    const double span = 2.0 * pencil.reach / std::max(shortest, 1e-300) + 2.0;
    farS = light + ExactFT(forward ? span : -span);
  }
  const std::optional<ExactFT> lightS = lightPiece ? std::nullopt : std::optional<ExactFT>(light);
  const Point2 l0 = pointAt(t0, lightPiece, lightS), l1 = pointAt(t1, lightPiece, lightS);
  const Point2 e0 = pointAt(t0, end, farS), e1 = pointAt(t1, end, farS);
  const ExactFT endPosition = endS ? *endS : *farS;
  const bool throughApex = (light < 0 && endPosition > 0) || (light > 0 && endPosition < 0);
  // From the intervals where they are tight (far below the frontier's
  // margin), else from the exact values (a costly evaluation).
  auto corner = [](const Point2& p) {
    const auto& approx = p.approx();
    const double x = 0.5 * approx.x().inf() + 0.5 * approx.x().sup(), y = 0.5 * approx.y().inf() + 0.5 * approx.y().sup();
    const double width = std::fmax(approx.x().sup() - approx.x().inf(), approx.y().sup() - approx.y().inf());
    if (width <= 1e-12 * std::fmax(std::fabs(x), std::fabs(y)) && std::isfinite(x) && std::isfinite(y))
      return PencilFrontier::Corner{x, y};
    return PencilFrontier::Corner{CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  };
  auto add = [&](const Point2& a, const Point2& b, const Point2& c) {
    // Rounding the corners may evaluate them exactly: only when kept.
    if (withTriangles) frontier.triangles.push_back({corner(a), corner(b), corner(c)});
  };
  if (throughApex) {
    add(l0, l1, plane.apex());
    add(plane.apex(), e0, e1);
  } else {  // the four triangles of four points cover their convex hull
    add(l0, l1, e1);
    add(l0, e1, e0);
    add(l0, l1, e0);
    add(l1, e1, e0);
  }
}

/// The sweep over `intersections` whose pieces in the cone are `pieces`
/// (PencilPlane::addPieces, in the list's order); without frontier
/// triangles, only the frontier's reaches are found.
PencilCastResult sweep(const Pencil& pencil, const PencilPlane& plane,
                       std::vector<SurfaceIntersection> intersections, std::vector<ConePiece> pieces,
                       const std::function<const ExactTriangle&(int, int)>& triangleOf, const HidingExemption& exempt,
                       bool frontierTriangles) {
  PencilCastResult result;
  if (pencil.light == Pencil::Light::Crossing) {
    const auto cut = cutConvex(pencil.lightPolygon, plane.chart().plane(), false);
    if (cut) plane.addPieces(-1, plane.chart().toChart(cut->first), plane.chart().toChart(cut->second), pieces);
  }

  std::vector<Point2> face;
  for (const ExactPoint3& q : pencil.inPlaneFace) face.push_back(plane.chart().toChart(q));

  std::vector<ExactFT> ts{plane.zero(), plane.one()};
  for (const ConePiece& piece : pieces) {
    ts.push_back(piece.t0);
    ts.push_back(piece.t1);
  }
  // Where the cuts of two polygons cross (interpenetrating objects), or a
  // cut crosses the light's or the parameter segment (a polygon through the
  // generator edge or the light), the order of the hits along the lines
  // swaps without any piece ending.
  {
    struct Span {
      double lo[2], hi[2];
    };
    std::vector<Span> spans;
    for (const ConePiece& piece : pieces) {
      Span span;
      for (int axis = 0; axis < 2; ++axis) {
        const CGAL::Interval_nt<> a = CGAL::to_interval(piece.p0[axis]), b = CGAL::to_interval(piece.p1[axis]);
        span.lo[axis] = std::min(a.inf(), b.inf());
        span.hi[axis] = std::max(a.sup(), b.sup());
      }
      spans.push_back(span);
    }
    const ExactSegment2 parameterSegment(plane.parameterPoint(0), plane.parameterPoint(1));
    auto addCrossing = [&](const ExactSegment2& a, const ExactSegment2& b) {
      if (!CGAL::do_intersect(a, b)) return;
      const auto meeting = CGAL::intersection(a, b);
      const Point2* q = meeting ? boost::get<Point2>(&*meeting) : nullptr;
      if (!q) return;  // overlapping collinear cuts: their order does not swap
      const ExactFT t = plane.parameterOf(*q);
      if (CGAL::sign(t) == CGAL::POSITIVE && t < 1) ts.push_back(t);
    };
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i].source >= 0) addCrossing(ExactSegment2(pieces[i].p0, pieces[i].p1), parameterSegment);
      // An in-plane face's outline: a cut crossing it enters or leaves the chord.
      if (pieces[i].source >= 0)
        for (std::size_t k = 0; k < face.size(); ++k)
          addCrossing(ExactSegment2(pieces[i].p0, pieces[i].p1), ExactSegment2(face[k], face[(k + 1) % face.size()]));
      for (std::size_t j = i + 1; j < pieces.size(); ++j) {
        if (pieces[i].source >= 0 && pieces[j].source >= 0 &&
            intersections[pieces[i].source].polygonId == intersections[pieces[j].source].polygonId)
          continue;
        if (spans[i].hi[0] < spans[j].lo[0] || spans[j].hi[0] < spans[i].lo[0] || spans[i].hi[1] < spans[j].lo[1] ||
            spans[j].hi[1] < spans[i].lo[1])
          continue;
        if (pieces[i].t1 < pieces[j].t0 || pieces[j].t1 < pieces[i].t0) continue;
        // Cuts through one shared point (neighbouring faces' cuts at their
        // common edge) meet only there, or overlap on one line: either way
        // their order does not swap inside either (and the point's parameter
        // is in ts already); an exact test would say so at great cost.
        if (pieces[i].p0.identical(pieces[j].p0) || pieces[i].p0.identical(pieces[j].p1) ||
            pieces[i].p1.identical(pieces[j].p0) || pieces[i].p1.identical(pieces[j].p1))
          continue;
        addCrossing(ExactSegment2(pieces[i].p0, pieces[i].p1), ExactSegment2(pieces[j].p0, pieces[j].p1));
      }
    }
  }
  // Where a line through an in-plane face passes one of its vertices, the
  // chord's ends move to other edges of the face: what lies beyond the
  // chord's exit can change there without any piece ending.
  for (const Point2& q : face) {
    const ExactFT oFrom = cross2(plane.apex(), plane.parameterPoint(0), q);
    const ExactFT oTo = cross2(plane.apex(), plane.parameterPoint(1), q);
    if (oFrom == oTo) continue;
    const ExactFT t = oFrom / (oFrom - oTo);
    if (CGAL::sign(t) == CGAL::POSITIVE && t < 1) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());

  // For each open interval of t, which pieces receive the event: those the
  // line reaches beyond the generators (reachedHits: the first hit, others
  // at the very same point, and copies of them a rounding error behind).
  std::vector<std::vector<int>> receiving(ts.empty() ? 0 : ts.size() - 1);
  // The pieces spanning each interval, kept as the sweep goes (a piece
  // joins at its t0 and leaves after its t1) instead of testing every piece
  // on every interval: quadratic in a fan that meets hundreds of polygons.
  std::vector<std::size_t> byStart(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) byStart[i] = i;
  std::sort(byStart.begin(), byStart.end(), [&](std::size_t a, std::size_t b) {
    if (pieces[a].t0 != pieces[b].t0) return pieces[a].t0 < pieces[b].t0;
    return a < b;
  });
  std::size_t nextToStart = 0;
  std::vector<std::size_t> spanning, current;
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    while (nextToStart < byStart.size() && !(pieces[byStart[nextToStart]].t0 > ts[k]))
      spanning.push_back(byStart[nextToStart++]);
    spanning.erase(std::remove_if(spanning.begin(), spanning.end(),
                                  [&](std::size_t i) { return pieces[i].t1 < ts[k + 1]; }),
                   spanning.end());
    current = spanning;
    std::sort(current.begin(), current.end());  // the pieces' own order, as before
    const ExactFT mid = (ts[k] + ts[k + 1]) / 2;
    const Point2 x = plane.parameterPoint(mid);
    struct Hit {
      std::size_t piece;
      ExactFT s;
    };
    std::vector<Hit> hits;
    std::optional<ExactFT> lightPosition;
    for (const std::size_t i : current) {
      const ExactFT s = plane.positionOnLine(x, pieces[i]);
      if (pieces[i].source < 0) lightPosition = s;
      else hits.push_back({i, s});
    }
    ExactFT last;
    std::vector<ExactFT> generators;
    std::optional<std::pair<ExactFT, ExactFT>> chord;  // in-plane face: [s_in, s_out]
    if (!face.empty()) {
      chord = chordOf(plane, x, face);
      if (!chord) continue;  // this line misses the face
    }
    switch (pencil.light) {
      case Pencil::Light::AtApex:
        lightPosition = ExactFT(0);
        last = 1;
        generators = {ExactFT(1)};
        break;
      case Pencil::Light::AtParameter:
        lightPosition = ExactFT(1);
        last = 0;
        generators = {ExactFT(0)};
        break;
      case Pencil::Light::Crossing:
        if (!lightPosition) continue;  // this line misses the light
        if (chord) {
          generators = {ExactFT(0)};
          break;
        }
        if (*lightPosition > 1) last = 0;       // light, edge, vertex, receiver
        else if (*lightPosition < 0) last = 1;  // light, vertex, edge, receiver
        else continue;                          // the light lies between the generators
        generators = {ExactFT(0), ExactFT(1)};
        break;
    }
    if (chord) {
      // The face's chord replaces X(t): with the light at the apex the chord is
      // the last generator; with a crossing light the apex and the chord are
      // both generators, in either order.
      if (pencil.light == Pencil::Light::AtApex) last = chord->second;
      else if (pencil.light == Pencil::Light::Crossing) {
        if (*lightPosition > chord->second && CGAL::sign(chord->first) == CGAL::POSITIVE) last = 0;
        else if (*lightPosition < 0 && CGAL::sign(chord->first) == CGAL::POSITIVE) last = chord->second;
        else continue;
      } else continue;  // a light edge and an in-plane face: not a pencil family
    }
    const ExactFT& light = *lightPosition;
    const bool forward = last > light;  // receivers lie at s beyond `last`, away from the light
    // The in-plane face's neighbours touch the line at the chord's ends; a
    // polygon crossing the line inside the chord passes through the face
    // (interpenetration) and blocks it like any other.
    auto isGenerator = [&](const ExactFT& s) {
      if (chord && (s == chord->first || s == chord->second)) return true;
      return std::find(generators.begin(), generators.end(), s) != generators.end();
    };
    bool blocked = false;
    std::vector<const Hit*> beyond;
    for (const Hit& hit : hits) {
      if (isGenerator(hit.s)) continue;  // the generators' own faces touch the line there
      const bool between = forward ? (hit.s > light && hit.s < last) : (hit.s < light && hit.s > last);
      if (between) {
        blocked = true;
        break;
      }
      if (forward ? hit.s > last : hit.s < last) beyond.push_back(&hit);
    }
    std::vector<LineHit> along;
    std::vector<std::size_t> reached;
    if (!blocked) {
      auto polygonOf = [&](const Hit* hit) { return intersections[pieces[hit->piece].source].polygonId; };
      std::sort(beyond.begin(), beyond.end(), [&](const Hit* a, const Hit* b) {
        if (a->s != b->s) return forward ? a->s < b->s : a->s > b->s;
        return polygonOf(a) < polygonOf(b);
      });
      for (const Hit* hit : beyond) along.push_back({forward ? hit->s : -hit->s, polygonOf(hit)});
      reached = reachedHits(along, exempt);
    }
    // The frontier runs to the farthest receiver: a change in front of it
    // can alter what it receives (with one, the nearest hit: all hits do).
    if (chord) result.frontier.everywhere = true;
    else if (reached.size() <= 1) addFrontierCell(pencil, plane, pieces, hits, light, forward, isGenerator, ts[k], ts[k + 1], frontierTriangles, result.frontier);
    else {
      std::vector<Hit> toFarthest;
      for (const Hit& hit : hits)
        if (isGenerator(hit.s) || !(forward ? hit.s >= beyond[reached.front()]->s : hit.s <= beyond[reached.front()]->s) ||
            &hit == beyond[reached.back()])
          toFarthest.push_back(hit);
      addFrontierCell(pencil, plane, pieces, toFarthest, light, forward, isGenerator, ts[k], ts[k + 1], frontierTriangles, result.frontier);
    }
    if (blocked || reached.empty()) continue;
    const ExactPoint3 lightPoint = plane.chart().lift(plane.pointOnLine(x, light));
    std::vector<int> polygons;
    for (const std::size_t r : reached) {
      const Hit& hit = *beyond[r];
      const SurfaceIntersection& source = intersections[pieces[hit.piece].source];
      if (std::find(polygons.begin(), polygons.end(), source.polygonId) != polygons.end()) continue;
      polygons.push_back(source.polygonId);
      const ExactTriangle& triangle = triangleOf(source.polygonId, source.triangle);
      // Only the receiver's front side gathers light; its back still blocks.
      if (CGAL::orientation(triangle.a, triangle.b, triangle.c, lightPoint) != CGAL::POSITIVE) continue;
      receiving[k].push_back(static_cast<int>(hit.piece));
    }
  }

  auto receives = [&](std::size_t k, int piece) {
    return std::find(receiving[k].begin(), receiving[k].end(), piece) != receiving[k].end();
  };
  for (std::size_t k = 0; k < receiving.size(); ++k)
    for (const int p : receiving[k]) {
      if (k > 0 && receives(k - 1, p)) continue;  // inside a run already made
      std::size_t end = k;
      while (end + 1 < receiving.size() && receives(end + 1, p)) ++end;
      const ConePiece& piece = pieces[static_cast<std::size_t>(p)];
      auto endpoint = [&](const ExactFT& t) {
        const Point2 x = plane.parameterPoint(t);
        return plane.chart().lift(plane.pointOnLine(x, plane.positionOnLine(x, piece)));
      };
      ReceiverPiece out{intersections[piece.source].polygonId, endpoint(ts[k]), endpoint(ts[end + 1])};
      if (out.a != out.b) result.pieces.push_back(std::move(out));
    }
  result.intersections = std::move(intersections);
  return result;
}

std::optional<PlaneChart> pencilChart(const Pencil& pencil) {
  if (CGAL::collinear(pencil.apex, pencil.from, pencil.to)) return std::nullopt;
  return PlaneChart(affineOf(ExactPlane3(pencil.apex, pencil.from, pencil.to)));
}

}  // namespace

std::optional<std::pair<ExactPoint3, ExactPoint3>> cutTriangle(const ExactTriangle& triangle, const ExactAffine& plane) {
  if (auto cut = cutConvex({triangle.a, triangle.b, triangle.c}, plane, true)) return cut;
  const std::array<const ExactPoint3*, 3> corner{&triangle.a, &triangle.b, &triangle.c};
  for (int i = 0; i < 3; ++i) {
    if (!triangle.across[i]) continue;
    const ExactPoint3& p = *corner[i];
    const ExactPoint3& q = *corner[(i + 1) % 3];
    const ExactPoint3& far = *corner[(i + 2) % 3];
    if (CGAL::sign(plane(p)) != CGAL::ZERO || CGAL::sign(plane(q)) != CGAL::ZERO) continue;
    if (CGAL::sign(plane(far)) == CGAL::POSITIVE && CGAL::sign(plane(*triangle.across[i])) == CGAL::NEGATIVE)
      return std::make_pair(p, q);
  }
  return std::nullopt;
}

namespace {

/// The chart points where the plane cuts triangle corners and edges, one
/// object per point for every triangle that meets there (neighbours in one
/// polygon, and polygons welded along an edge: the corners are the input
/// doubles exactly, ExactTriangle), so that equal parameters downstream are
/// one lazy number and compare without an exact evaluation.
class SharedCutPoints {
 public:
  explicit SharedCutPoints(const PlaneChart& chart) : chart_(chart) {}

  const ExactPoint2& corner(const Vec3& at, const ExactPoint3& p) {
    const auto [it, added] = corners_.try_emplace({at.x, at.y, at.z});
    if (added) it->second = chart_.toChart(p);
    return it->second;
  }

  /// Where the plane crosses edge pq (values fp, fq of opposite signs).
  const ExactPoint2& onEdge(const Vec3& atP, const ExactPoint3& p, const ExactFT& fp, const Vec3& atQ,
                            const ExactPoint3& q, const ExactFT& fq) {
    const bool pFirst = std::make_tuple(atP.x, atP.y, atP.z) < std::make_tuple(atQ.x, atQ.y, atQ.z);
    const Vec3& lo = pFirst ? atP : atQ;
    const Vec3& hi = pFirst ? atQ : atP;
    const auto [it, added] = edges_.try_emplace({lo.x, lo.y, lo.z, hi.x, hi.y, hi.z});
    if (added)  // from the lower end, whichever way the triangle runs
      it->second = chart_.toChart(pFirst ? lerp(p, q, fp / (fp - fq)) : lerp(q, p, fq / (fq - fp)));
    return it->second;
  }

 private:
  const PlaneChart& chart_;
  std::map<std::array<double, 3>, ExactPoint2> corners_;
  std::map<std::array<double, 6>, ExactPoint2> edges_;
};

/// cutTriangle, in the chart, from shared points.
std::optional<std::pair<ExactPoint2, ExactPoint2>> cutTriangleShared(const ExactTriangle& triangle,
                                                                     const ExactAffine& plane,
                                                                     SharedCutPoints& shared) {
  const std::array<const ExactPoint3*, 3> corner{&triangle.a, &triangle.b, &triangle.c};
  const std::array<const Vec3*, 3> at{&triangle.da, &triangle.db, &triangle.dc};
  std::array<ExactFT, 3> value;
  std::array<CGAL::Sign, 3> sign;
  for (int i = 0; i < 3; ++i) {
    value[i] = plane(*corner[i]);
    sign[i] = CGAL::sign(value[i]);
  }
  const bool above = std::count(sign.begin(), sign.end(), CGAL::POSITIVE) > 0;
  const bool below = std::count(sign.begin(), sign.end(), CGAL::NEGATIVE) > 0;
  if (above && below) {  // cutConvex's two points: a corner on the plane, or edges crossing it
    std::vector<ExactPoint2> points;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (sign[i] == CGAL::ZERO) points.push_back(shared.corner(*at[i], *corner[i]));
      if (sign[i] * sign[j] == CGAL::NEGATIVE)
        points.push_back(shared.onEdge(*at[i], *corner[i], value[i], *at[j], *corner[j], value[j]));
    }
    if (points.size() != 2) return std::nullopt;
    // A corner on the plane and a crossing: the same point only where the
    // triangle is flat (cutConvex then finds one point).
    if (std::count(sign.begin(), sign.end(), CGAL::ZERO) > 0 && points[0] == points[1]) return std::nullopt;
    return std::make_pair(points[0], points[1]);
  }
  // A diagonal in the plane, the triangles on its two sides on its two sides.
  for (int i = 0; i < 3; ++i) {
    if (!triangle.across[i]) continue;
    const int j = (i + 1) % 3, far = (i + 2) % 3;
    if (sign[i] != CGAL::ZERO || sign[j] != CGAL::ZERO) continue;
    if (sign[far] == CGAL::POSITIVE && CGAL::sign(plane(*triangle.across[i])) == CGAL::NEGATIVE)
      return std::make_pair(shared.corner(*at[i], *corner[i]), shared.corner(*at[j], *corner[j]));
  }
  return std::nullopt;
}

/// The cuts of `triangles` that reach into the cone, and their pieces there
/// (sources: indices into the cuts).
std::vector<SurfaceIntersection> intersectInChart(const PencilPlane& plane,
                                                  const std::vector<const ExactTriangle*>& triangles,
                                                  std::vector<ConePiece>& pieces,
                                                  std::vector<const ExactTriangle*>* cutTriangles = nullptr) {
  std::vector<SurfaceIntersection> intersections;
  const PlaneChart& chart = plane.chart();
  const ExactAffine& affine = chart.plane();
  const PlaneSignFilter side(affine.a, affine.b, affine.c, affine.d);
  SharedCutPoints shared(chart);
  PencilPlane::ParameterMemo parameters;
  for (const ExactTriangle* triangle : triangles) {
    // Most triangles of the fan's voxels lie wholly on one side of its plane:
    // the doubles (the triangle's own corners) tell, with no exact value.
    const auto sa = side.at(triangle->da);
    if (sa && *sa != CGAL::ZERO && side.at(triangle->db) == sa && side.at(triangle->dc) == sa) continue;
    const auto cut = cutTriangleShared(*triangle, chart.plane(), shared);
    if (!cut) continue;
    const ExactPoint2& a = cut->first;
    const ExactPoint2& b = cut->second;
    const std::size_t before = pieces.size();
    plane.addPieces(static_cast<int>(intersections.size()), a, b, pieces, &parameters);
    if (pieces.size() == before) continue;  // off every pencil line: cannot matter
    intersections.push_back({triangle->polygonId, triangle->index, a, b});
    if (cutTriangles) cutTriangles->push_back(triangle);
  }
  return intersections;
}

}  // namespace

namespace {

using Corner = PencilFrontier::Corner;

double cross2(const Corner& o, const Corner& a, const Corner& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double distanceToSegment(const Corner& p, const Corner& a, const Corner& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/// Segments pq and ab closer than `margin` (crossing, or an end near the other).
bool segmentsNear(const Corner& p, const Corner& q, const Corner& a, const Corner& b, double margin) {
  const double d1 = cross2(p, q, a), d2 = cross2(p, q, b), d3 = cross2(a, b, p), d4 = cross2(a, b, q);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return distanceToSegment(p, a, b) <= margin || distanceToSegment(q, a, b) <= margin ||
         distanceToSegment(a, p, q) <= margin || distanceToSegment(b, p, q) <= margin;
}

bool inside(const Corner& p, const std::array<Corner, 3>& t) {
  const double a = cross2(t[0], t[1], p), b = cross2(t[1], t[2], p), c = cross2(t[2], t[0], p);
  return (a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0);
}

}  // namespace

bool cutsMeetFrontier(const PencilFrontier& frontier, const std::vector<SurfaceIntersection>& cuts) {
  if (cuts.empty()) return false;
  if (frontier.everywhere) return true;
  for (const SurfaceIntersection& cut : cuts) {
    const Corner p{CGAL::to_double(cut.a.x()), CGAL::to_double(cut.a.y())};
    const Corner q{CGAL::to_double(cut.b.x()), CGAL::to_double(cut.b.y())};
    for (const auto& t : frontier.triangles) {
      double size = std::max({std::fabs(p[0]), std::fabs(p[1]), std::fabs(q[0]), std::fabs(q[1])});
      for (const Corner& c : t) size = std::max({size, std::fabs(c[0]), std::fabs(c[1])});
      const double margin = 1e-9 * size;
      if (inside(p, t)) return true;
      for (int i = 0; i < 3; ++i)
        if (segmentsNear(p, q, t[i], t[(i + 1) % 3], margin)) return true;
    }
  }
  return false;
}

std::vector<SurfaceIntersection> intersectPencil(const Pencil& pencil,
                                                 const std::vector<const ExactTriangle*>& triangles) {
  const auto chart = pencilChart(pencil);
  if (!chart) return {};
  std::vector<ConePiece> pieces;
  return intersectInChart(PencilPlane(pencil, *chart), triangles, pieces);
}

PencilCastResult castPencil(const Pencil& pencil, const std::vector<const ExactTriangle*>& blockers,
                            const HidingExemption& exempt, bool frontierTriangles) {
  const auto chart = pencilChart(pencil);
  if (!chart) return {};
  const PencilPlane plane(pencil, *chart);
  std::vector<ConePiece> pieces;
  std::vector<const ExactTriangle*> cut;
  std::vector<SurfaceIntersection> intersections = intersectInChart(plane, blockers, pieces, &cut);
  std::map<std::pair<int, int>, const ExactTriangle*> byId;
  for (const ExactTriangle* t : cut) byId[{t->polygonId, t->index}] = t;
  return sweep(
      pencil, plane, std::move(intersections), std::move(pieces),
      [&](int polygonId, int index) -> const ExactTriangle& { return *byId.at({polygonId, index}); }, exempt,
      frontierTriangles);
}

PencilCastResult sweepPencil(const Pencil& pencil, const std::vector<IntersectedTriangle>& intersections,
                             const std::function<const ExactTriangle&(int polygonId, int triangle)>& triangleOf,
                             const HidingExemption& exempt) {
  std::vector<const ExactTriangle*> listed;
  listed.reserve(intersections.size());
  for (const IntersectedTriangle& i : intersections) listed.push_back(&triangleOf(i.polygonId, i.triangle));
  return castPencil(pencil, listed, exempt, true);
}

}  // namespace penumbra
