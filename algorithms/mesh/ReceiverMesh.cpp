#include "mesh/ReceiverMesh.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <CGAL/Arr_accessor.h>
#include <CGAL/Arr_observer.h>
#include <CGAL/Arr_walk_along_line_point_location.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>

#include "mesh/ArrangementTypes.h"
#include "mesh/SegmentClipping.h"

namespace penumbra {

using namespace mesh_detail;

namespace {

using Vertex_handle = Arrangement::Vertex_handle;
using Halfedge_handle = Arrangement::Halfedge_handle;
using Face_handle = Arrangement::Face_handle;
using Face_const_handle = Arrangement::Face_const_handle;
using Halfedge_const_handle = Arrangement::Halfedge_const_handle;

XCurve makeCurve(const ExactPoint2& a, const ExactPoint2& b, SourceList sources) {
  return XCurve(SegmentTraits::X_monotone_curve_2(a, b), std::move(sources));
}

void requireSurface(int surfaceId) {
  if (surfaceId < 0)
    throw std::invalid_argument("ReceiverMesh: surface ids are >= 0 (-1 is the polygon outline)");
}

std::vector<ExactPoint2> loop(Arrangement::Ccb_halfedge_const_circulator first) {
  std::vector<ExactPoint2> points;
  auto c = first;
  do points.push_back(c->source()->point());
  while (++c != first);
  return points;
}

template <typename F>
void forEachCcbHalfedge(Face_const_handle f, F&& visit) {
  const auto walk = [&](Arrangement::Ccb_halfedge_const_circulator first) {
    auto c = first;
    do visit(Halfedge_const_handle(c));
    while (++c != first);
  };
  if (f->has_outer_ccb()) walk(f->outer_ccb());
  for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) walk(*h);
}

/// A point strictly inside bounded face f: shoot a ray into f from the
/// middle of boundary edge h (f on its left), stop halfway to the first
/// boundary it meets (the open stretch before that lies in f).
ExactPoint2 interiorPointFrom(Face_const_handle f, Halfedge_const_handle h) {
  const ExactPoint2& p = h->source()->point();
  const ExactPoint2& q = h->target()->point();
  const ExactPoint2 m = CGAL::midpoint(p, q);
  const ExactKernel::Vector_2 n(p.y() - q.y(), q.x() - p.x());  // left of p→q: into f
  const ExactKernel::Ray_2 ray(m, n);

  std::optional<ExactFT> nearest;  // (x − m)·n of the nearest hit
  const auto consider = [&](const ExactPoint2& x) {
    const ExactFT t = (x - m) * n;
    if (t > 0 && (!nearest || t < *nearest)) nearest = t;
  };
  forEachCcbHalfedge(f, [&](Halfedge_const_handle g) {
    if (g == h || g == h->twin()) return;
    const ExactSegment2 s(g->source()->point(), g->target()->point());
    const auto hit = CGAL::intersection(ray, s);
    if (!hit) return;
    if (const ExactPoint2* x = boost::get<ExactPoint2>(&*hit)) {
      consider(*x);
    } else if (const ExactSegment2* x = boost::get<ExactSegment2>(&*hit)) {
      consider(x->source());
      consider(x->target());
    }
  });
  if (!nearest) throw std::logic_error("ReceiverMesh: a bounded face with an open boundary");
  return m + n * (*nearest / (2 * n.squared_length()));
}

/// Squared distance from x to f's boundary.
ExactFT clearanceOf(Face_const_handle f, const ExactPoint2& x) {
  std::optional<ExactFT> nearest;
  forEachCcbHalfedge(f, [&](Halfedge_const_handle g) {
    const ExactFT d = CGAL::squared_distance(x, ExactSegment2(g->source()->point(), g->target()->point()));
    if (!nearest || d < *nearest) nearest = d;
  });
  return *nearest;
}

/// Whether x lies strictly inside bounded face f: on none of its boundary
/// edges, and an odd number of them crossing the ray from x towards +x
/// (a dangling edge, seen twice, cancels).
bool strictlyInside(Face_const_handle f, const ExactPoint2& x) {
  bool onBoundary = false, inside = false;
  forEachCcbHalfedge(f, [&](Halfedge_const_handle g) {
    const ExactPoint2& a = g->source()->point();
    const ExactPoint2& b = g->target()->point();
    if (ExactSegment2(a, b).has_on(x)) onBoundary = true;
    const bool upward = a.y() <= x.y() && x.y() < b.y(), downward = b.y() <= x.y() && x.y() < a.y();
    if ((upward && CGAL::orientation(a, b, x) == CGAL::LEFT_TURN) ||
        (downward && CGAL::orientation(a, b, x) == CGAL::RIGHT_TURN))
      inside = !inside;
  });
  return inside && !onBoundary;
}

/// `x`, or where x rounded to doubles leaves f (a face thinner than rounding
/// there: a sliver between events a few ulps apart), the nearest point of the
/// double grid around it that stays strictly inside, if any. The face's
/// aspect is solved at its interior point rounded to doubles; the chart's
/// coordinates are two of the world's, so grid points round to themselves.
ExactPoint2 keptInsideWhenRounded(Face_const_handle f, const ExactPoint2& x, const ExactFT& clearance,
                                  const PlaneChart& chart) {
  const Vec3 q = roundedExactly(chart.lift(x));
  const double magnitude = std::max({std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)});
  const double safe = 1e-12 * (1.0 + magnitude);  // far above the rounding of q
  if (clearance > ExactFT(safe) * ExactFT(safe)) return x;
  const auto rounded = [&](const ExactPoint2& p) { return chart.toChart(roundedExactly(chart.lift(p))); };
  if (strictlyInside(f, rounded(x))) return x;
  const auto step = [](double t, int ulps) {
    for (; ulps > 0; --ulps) t = std::nextafter(t, HUGE_VAL);
    for (; ulps < 0; ++ulps) t = std::nextafter(t, -HUGE_VAL);
    return t;
  };
  // Around x, then around points a ray from the middle of each side reaches
  // halfway across (a long sliver is wide enough somewhere along it).
  std::vector<ExactPoint2> seeds{x};
  forEachCcbHalfedge(f, [&](Halfedge_const_handle g) {
    if (g->twin()->face() != f) seeds.push_back(interiorPointFrom(f, g));
  });
  for (const ExactPoint2& seed : seeds) {
    const ExactPoint2 grid = rounded(seed);
    if (strictlyInside(f, grid)) return grid;
    const double u = CGAL::to_double(grid.x()), v = CGAL::to_double(grid.y());
    for (int ring = 1; ring <= 4; ++ring)
      for (int i = -ring; i <= ring; ++i)
        for (int j = -ring; j <= ring; ++j) {
          if (std::max(std::abs(i), std::abs(j)) != ring) continue;
          const ExactPoint2 candidate(step(u, i), step(v, j));
          if (strictlyInside(f, rounded(candidate))) return candidate;
        }
  }
  return x;  // no double point inside nearby: the face is solved where x rounds to
}

/// A point strictly inside bounded face f, a function of the face's geometry
/// alone, whatever the arrangement's history (an updated mesh and a rebuilt
/// one give the same point), and not within rounding of the boundary: the
/// face's aspect is solved at the point rounded to doubles, which must stay
/// in the face (keptInsideWhenRounded).
ExactPoint2 interiorPointOf(Face_const_handle f, const PlaneChart& chart) {
  // Boundary edges with f on one side only (not dangling), canonical order.
  std::vector<Halfedge_const_handle> sides;
  const auto first = f->outer_ccb();
  auto c = first;
  do
    if (c->twin()->face() != f) sides.push_back(c);
  while (++c != first);
  const auto smallerXy = [](Halfedge_const_handle a, Halfedge_const_handle b) {
    const CGAL::Comparison_result s = CGAL::compare_xy(a->source()->point(), b->source()->point());
    return s == CGAL::SMALLER ||
           (s == CGAL::EQUAL && CGAL::compare_xy(a->target()->point(), b->target()->point()) == CGAL::SMALLER);
  };
  // First from the edge with the smallest (source, target).
  const Halfedge_const_handle smallest = *std::min_element(sides.begin(), sides.end(), smallerXy);
  ExactPoint2 best = interiorPointFrom(f, smallest);
  ExactFT bestClearance = clearanceOf(f, best);
  // Kept unless it lies within a millionth of the longest edge from the
  // boundary (the tip of a sliver, a corner between nearly coincident
  // vertices): then from the middle of each of the three longest edges,
  // the one farthest from the boundary.
  const auto longer = [&](Halfedge_const_handle a, Halfedge_const_handle b) {
    const CGAL::Comparison_result r = CGAL::compare(CGAL::squared_distance(a->source()->point(), a->target()->point()),
                                                    CGAL::squared_distance(b->source()->point(), b->target()->point()));
    return r == CGAL::LARGER || (r == CGAL::EQUAL && smallerXy(a, b));
  };
  const std::size_t candidates = std::min<std::size_t>(3, sides.size());
  std::partial_sort(sides.begin(), sides.begin() + candidates, sides.end(), longer);
  const ExactFT longest = CGAL::squared_distance(sides.front()->source()->point(), sides.front()->target()->point());
  if (bestClearance * ExactFT(1e12) >= longest) return keptInsideWhenRounded(f, best, bestClearance, chart);
  for (std::size_t i = 0; i < candidates; ++i) {
    if (sides[i] == smallest) continue;
    ExactPoint2 x = interiorPointFrom(f, sides[i]);
    ExactFT clearance = clearanceOf(f, x);
    if (clearance > bestClearance) {
      best = std::move(x);
      bestClearance = std::move(clearance);
    }
  }
  return keptInsideWhenRounded(f, best, bestClearance, chart);
}

/// interiorPointOf, kept in the face's data until an edge of the face
/// changes: an update asks again for the faces around the ones it changed.
const ExactPoint2& cachedInteriorPoint(Face_const_handle f, const PlaneChart& chart) {
  std::optional<ExactPoint2>& cached = f->data().interiorPoint;
  if (!cached) cached = interiorPointOf(f, chart);
  return *cached;
}

}  // namespace

struct ReceiverMesh::Impl {
  class Observer;

  int polygonId = 0;
  PlaneChart chart;
  std::vector<ExactPoint2> outline;
  Arrangement arr;
  int nextFaceId = 0;
  std::unordered_map<int, Face_handle> faceById;
  /// Vertices whose neighbourhood changed during this edit: candidates for
  /// merging back. Every DCEL change, zone and sweep alike, reaches the
  /// observer, so the set is complete. The set holds the live ones (by DCEL
  /// record), the list their order of arrival, so merges run in the same
  /// order on every run and the DCEL (hence edges()) comes out the same.
  std::unordered_set<const void*> pending;
  std::vector<std::pair<const void*, Vertex_handle>> pendingOrder;
  std::unique_ptr<Observer> observer;  // declared after arr: detaches first
  std::size_t recordSweeps = 0;        // finishEdit's walks for leftover CCB records

  explicit Impl(const ScenePolygon& polygon);

  void renewFace(Face_handle f) {
    FaceData& data = f->data();
    if (data.faceId >= 0) faceById.erase(data.faceId);
    if (f->is_unbounded()) {
      data.faceId = -1;
      return;
    }
    data.faceId = nextFaceId++;
    data.modified = true;
    data.forgetGeometry();
    faceById[data.faceId] = f;
  }
  void forgetFace(Face_handle f) {
    if (f->data().faceId >= 0) faceById.erase(f->data().faceId);
    f->data().faceId = -1;
    f->data().forgetGeometry();
  }
  void touchEdge(Halfedge_handle e) {
    for (Face_handle f : {e->face(), e->twin()->face()}) {
      f->data().modified = true;
      f->data().forgetGeometry();
    }
    for (Vertex_handle v : {e->source(), e->target()})
      if (pending.insert(&*v).second) pendingOrder.emplace_back(&*v, v);
  }

  Dcel& dcel();
  void insertCurves(const std::vector<XCurve>& curves);
  /// Brings the arrangement back to canonical form and the face ids up to
  /// date; ends every public edit.
  void finishEdit();
  bool mergeableAt(Vertex_handle v, Halfedge_handle& e1, Halfedge_handle& e2, XCurve& merged) const;
};

// Observes the arrangement's on-surface base: CGAL 5.5 stores observers of
// Arrangement_2 by casting them to that type, which is undefined behaviour.
class ReceiverMesh::Impl::Observer : public CGAL::Arr_observer<Arrangement::Base> {
 public:
  Observer(Arrangement& arr, Impl& impl) : CGAL::Arr_observer<Arrangement::Base>(arr), impl_(impl) {}

  void after_create_edge(Halfedge_handle e) override { impl_.touchEdge(e); }
  void after_modify_edge(Halfedge_handle e) override { impl_.touchEdge(e); }
  void after_split_edge(Halfedge_handle e1, Halfedge_handle e2) override {
    impl_.touchEdge(e1);
    impl_.touchEdge(e2);
  }
  void before_remove_edge(Halfedge_handle e) override { impl_.touchEdge(e); }
  void before_remove_vertex(Vertex_handle v) override { impl_.pending.erase(&*v); }
  // Merging two edges at a vertex leaves the faces as they were (not
  // modified) but changes their edges, which interiorPointOf reads.
  void after_merge_edge(Halfedge_handle e) override {
    e->face()->data().forgetGeometry();
    e->twin()->face()->data().forgetGeometry();
  }
  void after_split_face(Face_handle f, Face_handle created, bool) override {
    // Both halves are new regions; each starts from the parent's aspect.
    created->data().aspectId = f->data().aspectId;
    impl_.renewFace(f);
    impl_.renewFace(created);
  }
  void before_merge_face(Face_handle f1, Face_handle f2, Halfedge_handle) override {
    impl_.forgetFace(f1);
    impl_.forgetFace(f2);
    merging_ = {outerCcbOf(f1), outerCcbOf(f2)};
    outerCcbsBefore_ = impl_.dcel().size_of_outer_ccbs();
  }
  void after_merge_face(Face_handle f) override {
    impl_.renewFace(f);
    // Where CGAL left the merged-away face's outer-CCB record (Dcel), it
    // goes now: no halfedge names it any more (they moved to the survivor's
    // CCBs). Where CGAL deleted it, the count tells, and nothing is touched.
    if (impl_.dcel().size_of_outer_ccbs() != outerCcbsBefore_) return;
    const Dcel::Outer_ccb* live = outerCcbOf(f);
    if (!live) return;  // merged into the unbounded face: left to finishEdit's walk
    for (Dcel::Outer_ccb* record : merging_)
      if (record && record != live) {
        impl_.dcel().delete_outer_ccb(record);
        return;
      }
  }

 private:
  static Dcel::Outer_ccb* outerCcbOf(Face_handle f) {
    if (f->number_of_outer_ccbs() == 0) return nullptr;
    Dcel::Halfedge& h = *(*f->outer_ccbs_begin());
    return h.is_on_inner_ccb() ? nullptr : h.outer_ccb();
  }

  Impl& impl_;
  std::array<Dcel::Outer_ccb*, 2> merging_{};
  std::size_t outerCcbsBefore_ = 0;
};

namespace {

PlaneChart chartOf(const ScenePolygon& polygon) {
  // A polygon without area has a NaN or zero normal: no plane, no chart.
  if (!isFinite(polygon.normal) || !isFinite(polygon.centroid) || norm(polygon.normal) == 0)
    throw std::invalid_argument("ReceiverMesh: polygon " + std::to_string(polygon.id) +
                                " has no plane (zero or non-finite normal)");
  return PlaneChart(polygon.normal, polygon.centroid);
}

}  // namespace

ReceiverMesh::Impl::Impl(const ScenePolygon& polygon)
    : polygonId(polygon.id), chart(chartOf(polygon)) {
  for (const Vec3& v : polygon.vertices) {
    ExactPoint2 p = chart.toChart(v);
    if (outline.empty() || outline.back() != p) outline.push_back(std::move(p));
  }
  while (outline.size() > 1 && outline.front() == outline.back()) outline.pop_back();
  if (outline.size() < 3 ||
      !CGAL::is_simple_2(outline.begin(), outline.end(), ExactKernel()) ||
      CGAL::polygon_area_2(outline.begin(), outline.end(), ExactKernel()) == 0)
    throw std::invalid_argument("ReceiverMesh: polygon " + std::to_string(polygon.id) +
                                " is not simple with positive area in its chart");

  observer = std::make_unique<Observer>(arr, *this);
  std::vector<XCurve> sides;
  for (std::size_t i = 0; i < outline.size(); ++i)
    sides.push_back(makeCurve(outline[i], outline[(i + 1) % outline.size()], {boundarySource()}));
  insertCurves(sides);
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) v->data().polygonVertex = true;
  finishEdit();
}

void ReceiverMesh::Impl::insertCurves(const std::vector<XCurve>& curves) {
  // A sweep visits the whole arrangement, a zone insertion only what the
  // curve crosses: sweep when the new curves are many next to the edges
  // already there. On office-475 (frames 0-3, session 28) insertion took
  // 0.72-0.81 s in frame 0 and 0.09-0.11 s per update with a sweep from 1/4,
  // 1/8 or 1/16 of the edges on, 1.10-1.22 s and 0.14-0.16 s from 1/32;
  // from 1/2, 0.76-1.11 s (the same meshes every time).
  if (curves.size() >= 2 && curves.size() * 8 >= arr.number_of_edges())
    CGAL::insert(arr, curves.begin(), curves.end());
  else
    for (const XCurve& c : curves) CGAL::insert(arr, c);
}

bool ReceiverMesh::Impl::mergeableAt(Vertex_handle v, Halfedge_handle& e1, Halfedge_handle& e2,
                                     XCurve& merged) const {
  if (v->data().polygonVertex || v->degree() != 2) return false;
  auto around = v->incident_halfedges();
  e1 = around;
  e2 = ++around;
  const Traits& traits = *arr.geometry_traits();
  if (!traits.are_mergeable_2_object()(e1->curve(), e2->curve())) return false;
  traits.merge_2_object()(e1->curve(), e2->curve(), merged);
  return true;
}

void ReceiverMesh::Impl::finishEdit() {
  // Every face CGAL creates passes through after_split_face; this only
  // guards against a future CGAL that builds faces some other way.
  if (faceById.size() + 1 != arr.number_of_faces()) {
    std::unordered_set<int> seen;
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
      FaceData& data = f->data();
      if (f->is_unbounded()) {
        data.faceId = -1;
      } else if (data.faceId < 0 || !seen.insert(data.faceId).second) {
        data.faceId = nextFaceId++;
        data.modified = true;
      }
    }
    faceById.clear();
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
      if (f->data().faceId >= 0) faceById[f->data().faceId] = f;
  }
  // Merging at one vertex leaves the others' mergeability as it was, so one
  // pass suffices. A handle whose vertex was removed is no longer in the
  // set (a record reused by a new vertex is back in it, legitimately).
  for (const auto& [record, v] : pendingOrder) {
    if (pending.erase(record) == 0) continue;  // removed: do not touch v
    Halfedge_handle e1, e2;
    XCurve merged;
    if (mergeableAt(v, e1, e2, merged)) arr.merge_edge(e1, e2, merged);
  }
  pending.clear();
  pendingOrder.clear();
  // Bounded planar topology: one outer CCB per bounded face, none for the
  // unbounded one. The observer deletes CGAL's leftovers (Dcel) as faces
  // merge; should one escape it, every halfedge is walked.
  if (dcel().size_of_outer_ccbs() + 1 > arr.number_of_faces()) {
    dcel().deleteUnusedOuterCcbs();
    ++recordSweeps;
  }
}

Dcel& ReceiverMesh::Impl::dcel() {
  // Arr_accessor hands out the DCEL const only; the arrangement is ours and
  // not const, so the cast is well defined.
  return const_cast<Dcel&>(CGAL::Arr_accessor<Arrangement::Base>(arr).dcel());
}

ReceiverMesh::ReceiverMesh(const ScenePolygon& polygon) : impl_(std::make_unique<Impl>(polygon)) {}
ReceiverMesh::~ReceiverMesh() = default;
ReceiverMesh::ReceiverMesh(ReceiverMesh&&) noexcept = default;
ReceiverMesh& ReceiverMesh::operator=(ReceiverMesh&&) noexcept = default;

int ReceiverMesh::polygonId() const { return impl_->polygonId; }
const PlaneChart& ReceiverMesh::chart() const { return impl_->chart; }
const std::vector<ExactPoint2>& ReceiverMesh::outline() const { return impl_->outline; }

void ReceiverMesh::insertSegment(const ExactPoint2& a, const ExactPoint2& b,
                                 const EdgeSource& source) {
  requireSurface(source.surfaceId);
  for (const ExactSegment2& piece : clipSegmentToPolygon(a, b, impl_->outline))
    CGAL::insert(impl_->arr, makeCurve(piece.source(), piece.target(), {source}));
  impl_->finishEdit();
}

void ReceiverMesh::insertSegments(const std::vector<SourcedSegment>& segments) {
  std::vector<XCurve> curves;
  for (const SourcedSegment& s : segments) {
    requireSurface(s.source.surfaceId);
    for (const ExactSegment2& piece : clipSegmentToPolygon(s.a, s.b, impl_->outline))
      curves.push_back(makeCurve(piece.source(), piece.target(), {s.source}));
  }
  impl_->insertCurves(curves);
  impl_->finishEdit();
}

void ReceiverMesh::removeSource(int surfaceId) { removeSources({surfaceId}); }

void ReceiverMesh::removeSources(const std::vector<int>& surfaceIds) {
  for (int id : surfaceIds) requireSurface(id);
  std::vector<int> ids = surfaceIds;
  std::sort(ids.begin(), ids.end());
  const auto removed = [&](const EdgeSource& s) {
    return std::binary_search(ids.begin(), ids.end(), s.surfaceId);
  };

  Arrangement& arr = impl_->arr;
  std::vector<Halfedge_handle> emptied;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const SourceList& sources = e->curve().data();
    if (std::none_of(sources.begin(), sources.end(), removed)) continue;
    SourceList kept;
    std::copy_if(sources.begin(), sources.end(), std::back_inserter(kept),
                 [&](const EdgeSource& s) { return !removed(s); });
    if (kept.empty()) {
      emptied.push_back(e);
    } else {
      XCurve curve = e->curve();
      curve.set_data(std::move(kept));
      arr.modify_edge(e, curve);
    }
  }
  // Removing an edge deletes only its own records (and endpoints left
  // isolated), so the other collected handles stay valid.
  for (Halfedge_handle e : emptied) arr.remove_edge(e);
  impl_->finishEdit();
}

std::size_t ReceiverMesh::recordSweeps() const { return impl_->recordSweeps; }

bool ReceiverMesh::isValid() const {
  const Arrangement& arr = impl_->arr;
  if (!arr.is_valid()) return false;
  // No DCEL records left behind (CGAL 5.5 leaves outer CCBs: Dcel).
  if (impl_->dcel().size_of_outer_ccbs() + 1 != arr.number_of_faces()) return false;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const SourceList& s = e->curve().data();
    if (s.empty() || !std::is_sorted(s.begin(), s.end()) ||
        std::adjacent_find(s.begin(), s.end()) != s.end())
      return false;
  }
  std::unordered_set<int> ids;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    const int id = f->data().faceId;
    if (f->is_unbounded() != (id == -1)) return false;
    if (id == -1) continue;
    if (!ids.insert(id).second) return false;
    const auto known = impl_->faceById.find(id);
    if (known == impl_->faceById.end() || Face_const_handle(known->second) != Face_const_handle(f))
      return false;
  }
  if (ids.size() != impl_->faceById.size()) return false;
  for (auto v = impl_->arr.vertices_begin(); v != impl_->arr.vertices_end(); ++v) {
    if (v->is_isolated()) return false;
    Halfedge_handle e1, e2;
    XCurve merged;
    if (impl_->mergeableAt(v, e1, e2, merged)) return false;  // not canonical
  }
  return true;
}

std::size_t ReceiverMesh::vertexCount() const { return impl_->arr.number_of_vertices(); }
std::size_t ReceiverMesh::edgeCount() const { return impl_->arr.number_of_edges(); }
// Segments are clipped to the polygon, so only the unbounded face is outside.
std::size_t ReceiverMesh::faceCount() const { return impl_->arr.number_of_faces() - 1; }

namespace {

MeshFace meshFaceOf(Face_const_handle f, FaceDetail detail, const PlaneChart& chart) {
  MeshFace face;
  face.faceId = f->data().faceId;
  face.aspectId = f->data().aspectId;
  face.modified = f->data().modified;
  face.boundary.push_back(loop(f->outer_ccb()));
  for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) face.boundary.push_back(loop(*h));
  if (detail == FaceDetail::WithInteriorPoint) face.interiorPoint = cachedInteriorPoint(f, chart);
  return face;
}

/// An edge as edges() reports it: left to right, the faces on either side.
MeshEdge meshEdgeOf(Halfedge_const_handle h) {
  if (h->direction() != CGAL::ARR_LEFT_TO_RIGHT) h = h->twin();
  return {h->source()->point(), h->target()->point(), h->curve().data(), h->face()->data().faceId,
          h->twin()->face()->data().faceId};
}

}  // namespace

std::vector<MeshFace> ReceiverMesh::faces(FaceDetail detail) const {
  std::vector<MeshFace> out;
  const Arrangement& arr = impl_->arr;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
    if (!f->is_unbounded()) out.push_back(meshFaceOf(f, detail, impl_->chart));
  std::sort(out.begin(), out.end(),
            [](const MeshFace& x, const MeshFace& y) { return x.faceId < y.faceId; });
  return out;
}

std::vector<MeshFace> ReceiverMesh::faces(const std::set<int>& faceIds, FaceDetail detail) const {
  std::vector<MeshFace> out;
  for (int id : faceIds) {  // ascending
    const auto it = impl_->faceById.find(id);
    if (it != impl_->faceById.end()) out.push_back(meshFaceOf(it->second, detail, impl_->chart));
  }
  return out;
}

void ReceiverMesh::forEachFaceBounds(const std::function<void(const FaceBounds&)>& visit) const {
  for (auto f = impl_->arr.faces_begin(); f != impl_->arr.faces_end(); ++f) {
    if (f->is_unbounded()) continue;
    std::optional<Box3>& bounds = f->data().liftedBounds;
    if (!bounds) {
      bounds.emplace();
      forEachCcbHalfedge(f, [&](Halfedge_const_handle h) { bounds->add(impl_->chart.liftApprox(h->target()->point())); });
    }
    visit({f->data().faceId, *bounds});
  }
}

void ReceiverMesh::addInteriorPoints(std::vector<MeshFace>& faces, const std::set<int>& faceIds) const {
  for (MeshFace& face : faces)
    if (faceIds.count(face.faceId))
      face.interiorPoint = cachedInteriorPoint(impl_->faceById.at(face.faceId), impl_->chart);
}

std::set<int> ReceiverMesh::adjacentFaces(const std::set<int>& faceIds) const {
  std::set<int> out;
  for (int id : faceIds) {
    const auto it = impl_->faceById.find(id);
    if (it == impl_->faceById.end()) continue;
    forEachCcbHalfedge(it->second, [&](Halfedge_const_handle h) {
      const int other = h->twin()->face()->data().faceId;
      if (other >= 0 && !faceIds.count(other)) out.insert(other);
    });
  }
  return out;
}

std::vector<MeshEdge> ReceiverMesh::edges() const {
  std::vector<MeshEdge> out;
  const Arrangement& arr = impl_->arr;
  out.reserve(arr.number_of_edges());
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) out.push_back(meshEdgeOf(e));
  return out;
}

std::vector<MeshEdge> ReceiverMesh::edgesOfFaces(const std::set<int>& faceIds) const {
  std::vector<MeshEdge> out;
  const Arrangement& arr = impl_->arr;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e)
    if (faceIds.count(e->face()->data().faceId) || faceIds.count(e->twin()->face()->data().faceId))
      out.push_back(meshEdgeOf(e));
  return out;
}

std::vector<ExactPoint2> ReceiverMesh::vertices() const {
  std::vector<ExactPoint2> out;
  out.reserve(impl_->arr.number_of_vertices());
  for (auto v = impl_->arr.vertices_begin(); v != impl_->arr.vertices_end(); ++v)
    out.push_back(v->point());
  return out;
}

int ReceiverMesh::locateFace(const ExactPoint2& q) const {
  // Walking needs no auxiliary structure to keep up to date across edits.
  const CGAL::Arr_walk_along_line_point_location<Arrangement> locator(impl_->arr);
  const auto where = locator.locate(q);
  if (const Face_const_handle* f = boost::get<Face_const_handle>(&where))
    return (*f)->is_unbounded() ? kOutside : (*f)->data().faceId;
  return kOnEdgeOrVertex;
}

PointNeighbourhood ReceiverMesh::neighbourhood(const ExactPoint2& q) const {
  const CGAL::Arr_walk_along_line_point_location<Arrangement> locator(impl_->arr);
  const auto where = locator.locate(q);
  PointNeighbourhood around;
  const auto addFace = [&](Face_const_handle f) {
    if (!f->is_unbounded()) around.faceIds.push_back(f->data().faceId);
  };
  const auto addEdge = [&](Halfedge_const_handle h) {
    addFace(h->face());
    addFace(h->twin()->face());
    for (const EdgeSource& source : h->curve().data()) around.edgeTypes.push_back(source.type);
  };
  if (const Face_const_handle* f = boost::get<Face_const_handle>(&where)) {
    addFace(*f);
  } else if (const Halfedge_const_handle* h = boost::get<Halfedge_const_handle>(&where)) {
    addEdge(*h);
  } else if (const Arrangement::Vertex_const_handle* v = boost::get<Arrangement::Vertex_const_handle>(&where)) {
    if ((*v)->is_isolated()) {
      addFace((*v)->face());
    } else {
      auto h = (*v)->incident_halfedges();
      const auto first = h;
      do addEdge(h);
      while (++h != first);
    }
  }
  std::sort(around.faceIds.begin(), around.faceIds.end());
  around.faceIds.erase(std::unique(around.faceIds.begin(), around.faceIds.end()), around.faceIds.end());
  std::sort(around.edgeTypes.begin(), around.edgeTypes.end());
  around.edgeTypes.erase(std::unique(around.edgeTypes.begin(), around.edgeTypes.end()), around.edgeTypes.end());
  return around;
}

bool ReceiverMesh::hasFace(int faceId) const { return impl_->faceById.count(faceId) != 0; }

int ReceiverMesh::aspectId(int faceId) const {
  return impl_->faceById.at(faceId)->data().aspectId;
}

void ReceiverMesh::setAspectId(int faceId, int aspectId) {
  impl_->faceById.at(faceId)->data().aspectId = aspectId;
}

std::vector<int> ReceiverMesh::modifiedFaces() const {
  std::vector<int> out;
  for (auto f = impl_->arr.faces_begin(); f != impl_->arr.faces_end(); ++f)
    if (!f->is_unbounded() && f->data().modified) out.push_back(f->data().faceId);
  std::sort(out.begin(), out.end());
  return out;
}

void ReceiverMesh::clearModified() {
  for (auto f = impl_->arr.faces_begin(); f != impl_->arr.faces_end(); ++f)
    f->data().modified = false;
}

}  // namespace penumbra
