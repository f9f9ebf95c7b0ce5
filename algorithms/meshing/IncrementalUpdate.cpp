// The incremental update of paper §4: when objects move, only the
// discontinuity surfaces they generate (DS_d) are replaced, only the static
// surfaces whose lines they cross (DS_s) are re-swept from their stored
// intersection lists, and only the edges of those surfaces are removed and
// re-inserted, all inside the motion volume (R2d on each receiver). Each
// step is one function of IncrementalUpdate, named as in the paper where it
// names one.
//
// How this departs from the paper, on purpose:
// - DS_s is read from the grid's voxel lists of the moved object's own
//   polygons (old and new pose) rather than of the whole motion volume: a
//   static surface can change only where its lines cross the object, and the
//   object's voxels are a subset of the volume's. The volume still bounds
//   every changed edge; the report counts pieces found outside it (zero when
//   the volume is right; the tests check it).
// - The edges to delete are found from the surfaces' pieces (each knows its
//   receiver) rather than by walking the mesh from a corner of R2d; the same
//   edges, without a walk over faces that did not change.
// - Static EEE surfaces with a light edge keep no intersection list (their
//   lines do not lie in one plane): when a moved polygon is in their region
//   they are re-cast against the grid's blockers.
// - Horizon lines (in a receiver's own plane) of receivers whose plane the
//   object reaches across, or whose lines the new analysis asks for or no
//   longer, are recomputed and compared with the stored ones; only the ones
//   that differ are replaced.
// Every other surface family of the moved objects is enumerated by the same
// code as the full build, restricted to candidates with a generator on a
// moved object (CastScope), so the result equals a full recompute.

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>

#include "meshing/DiscontinuityMesherImpl.h"
#include "meshing/MotionVolumeBuilder.h"

namespace penumbra {

namespace {

/// Whether a box may hold points strictly on both sides of a plane: false
/// only where the doubles prove each corner on one side (the plane's sign
/// is affine, so the corners bound it over the box).
bool boxMayStraddlePlane(const ExactAffine& plane, const Box3& box) {
  if (box.empty()) return false;
  const PlaneSignFilter side(plane.a, plane.b, plane.c, plane.d);
  bool positive = false, negative = false;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y, corner & 4 ? box.hi.z : box.lo.z};
    const std::optional<CGAL::Sign> sign = side.at(p);
    if (!sign) return true;
    positive = positive || *sign == CGAL::POSITIVE;
    negative = negative || *sign == CGAL::NEGATIVE;
  }
  return positive && negative;
}

/// Pieces as a set of segments: each oriented from its lexicographically
/// smaller end, sorted, so that two casts of one surface compare equal.
std::vector<std::tuple<int, ExactPoint3, ExactPoint3>> canonicalPieces(const std::vector<ReceiverPiece>& pieces) {
  std::vector<std::tuple<int, ExactPoint3, ExactPoint3>> out;
  for (const ReceiverPiece& p : pieces) {
    if (CGAL::compare_xyz(p.a, p.b) == CGAL::LARGER) out.emplace_back(p.receiverId, p.b, p.a);
    else out.emplace_back(p.receiverId, p.a, p.b);
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    if (std::get<0>(x) != std::get<0>(y)) return std::get<0>(x) < std::get<0>(y);
    const CGAL::Comparison_result a = CGAL::compare_xyz(std::get<1>(x), std::get<1>(y));
    if (a != CGAL::EQUAL) return a == CGAL::SMALLER;
    return CGAL::compare_xyz(std::get<2>(x), std::get<2>(y)) == CGAL::SMALLER;
  });
  return out;
}

bool samePieces(const std::vector<ReceiverPiece>& a, const std::vector<ReceiverPiece>& b) {
  return a.size() == b.size() && canonicalPieces(a) == canonicalPieces(b);
}

bool sameHorizonLine(const DiscontinuitySurface& a, const DiscontinuitySurface& b) {
  return a.type == b.type && a.lightId == b.lightId && a.receiverPlane == b.receiverPlane &&
         a.generators.edges == b.generators.edges && samePieces(a.pieces, b.pieces);
}

bool samePolygon(const ScenePolygon& a, const ScenePolygon& b) {
  if (a.objectIndex != b.objectIndex || a.vertices.size() != b.vertices.size()) return false;
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    if (!(a.vertices[i] == b.vertices[i])) return false;
  return true;
}

std::vector<int> sortedUnion(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  return a;
}

/// Sutherland–Hodgman: the part of a convex polygon inside the volume.
std::vector<Vec3> clipToVolume(std::vector<Vec3> polygon, const MotionVolume& volume) {
  for (std::size_t i = 0; i < volume.planeNormals.size() && !polygon.empty(); ++i) {
    const Vec3& n = volume.planeNormals[i];
    const double d = volume.planeOffsets[i];
    std::vector<Vec3> out;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Vec3& p = polygon[k];
      const Vec3& q = polygon[(k + 1) % polygon.size()];
      const double fp = dot(n, p) - d, fq = dot(n, q) - d;
      if (fp <= 0) out.push_back(p);
      if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) out.push_back(p + (q - p) * (fp / (fp - fq)));
    }
    polygon = std::move(out);
  }
  return polygon.size() >= 3 ? polygon : std::vector<Vec3>{};
}

double secondsBetween(std::chrono::steady_clock::time_point& mark) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - mark).count();
  mark = now;
  return s;
}

}  // namespace

/// One update, step by step (paper §4.1–4.4). Works on the mesher's state.
class IncrementalUpdate {
 public:
  using Impl = DiscontinuityMesher::Impl;

  IncrementalUpdate(Impl& mesher, const FrameGeometry& next, UpdateReport& report)
      : m_(mesher), next_(next), report_(report) {}

  /// False (with report.reason) when the update cannot go incrementally;
  /// the caller then rebuilds from scratch.
  bool run() {
    auto mark = std::chrono::steady_clock::now();
    const auto start = mark;
    if (!moveObjects()) return false;
    if (movedObjects_.empty()) {
      report_.incremental = true;
      report_.reason = "no object moved";
      report_.volumeKind.assign(m_.lights.size(), "none");
      return true;
    }
    buildMotionVolumes();
    report_.secondsMotionVolume = secondsBetween(mark);
    findChangedSpaceAndDS();
    report_.secondsFindChanged = secondsBetween(mark);
    updateStaticVisibility();
    auto horizonStart = std::chrono::steady_clock::now();
    updateHorizonEvents();
    report_.secondsHorizonEvents = secondsSince(horizonStart);
    report_.secondsStaticVisibility = secondsBetween(mark);
    processModifiedEdges();
    report_.secondsProcessEdges = secondsBetween(mark);
    cleanupEdges();
    double cleanup = secondsBetween(mark);
    castDynamicSurfaces();
    report_.secondsDynamicSurfaces = secondsBetween(mark);
    reinsertEdges();
    report_.secondsCleanupAndInsert = cleanup + secondsBetween(mark);
    finishReport();
    report_.incremental = true;
    report_.secondsTotal = secondsSince(start);
    return true;
  }

 private:
  bool involvesMoved(const DiscontinuitySurface& surface) const {
    for (int o : surface.objects)
      if (moved_[o]) return true;
    return false;
  }

  /// Poses: which objects moved; the frame, topology, triangles and grid
  /// cells of their polygons brought to the new pose.
  bool moveObjects() {
    if (next_.polygons.size() != m_.frame.polygons.size()) {
      report_.reason = "the new frame has another number of polygons: recomputed from scratch";
      return false;
    }
    moved_.assign(m_.scene.objects.size(), 0);
    for (std::size_t p = 0; p < next_.polygons.size(); ++p)
      if (!samePolygon(next_.polygons[p], m_.frame.polygons[p])) moved_[m_.frame.polygons[p].objectIndex] = 1;
    for (std::size_t o = 0; o < moved_.size(); ++o)
      if (moved_[o]) movedObjects_.push_back(static_cast<int>(o));
    report_.movedObjects = movedObjects_;
    m_.frame.frame = next_.frame;
    if (movedObjects_.empty()) return true;
    const Box3& gridBox = m_.grid.bounds();
    const double slack = 1e-9 * m_.scene.size;
    movedPolygon_.assign(m_.frame.polygons.size(), 0);
    oldBoxes_.assign(m_.scene.objects.size(), Box3{});
    newBoxes_.assign(m_.scene.objects.size(), Box3{});
    for (const ScenePolygon& polygon : next_.polygons) {
      if (!moved_[polygon.objectIndex]) continue;
      for (const Vec3& v : polygon.vertices)
        for (int axis = 0; axis < 3; ++axis)
          if (v[axis] < gridBox.lo[axis] - slack || v[axis] > gridBox.hi[axis] + slack) {
            report_.reason = "a moved object left the grid's bounds: recomputed from scratch";
            return false;
          }
      movedPolygon_[polygon.id] = 1;
      movedPolygons_.push_back(polygon.id);
      oldBoxes_[polygon.objectIndex].add(m_.frame.polygons[polygon.id].bounds);
      newBoxes_[polygon.objectIndex].add(polygon.bounds);

      oldVoxels_ = sortedUnion(oldVoxels_, m_.grid.voxelsOfPolygon(polygon.id));
    }
    for (int id : movedPolygons_) m_.frame.polygons[id] = next_.polygons[id];
    for (int o : movedObjects_)
      if (m_.topology.updatePositions(o, m_.frame) != 0) {
        report_.reason = "a moved object's welding changed: recomputed from scratch";
        return false;
      }
    for (int id : movedPolygons_) {
      oldTriangles_[id] = m_.triangles[id];  // the old pose's cuts are made again from these
      m_.placePolygon(m_.frame.polygons[id]);
      // A moved polygon's mesh lives in its own plane: it starts afresh there.
      m_.meshes[id] = ReceiverMesh(m_.frame.polygons[id]);
      edited_.insert(id);
    }
    m_.refreshLightCuts();
    for (int id : movedPolygons_) newVoxels_ = sortedUnion(newVoxels_, m_.grid.voxelsOfPolygon(id));
    movedVoxels_ = sortedUnion(oldVoxels_, newVoxels_);
    for (int o : movedObjects_) {
      report_.movedBoxes.push_back(oldBoxes_[o]);
      report_.movedBoxes.push_back(newBoxes_[o]);
    }
    return true;
  }

  /// Paper §3.2 and §6: per light and moved object, one hull of the old and
  /// new pose when they overlap enough, else one per pose; none when the
  /// object is behind the light at both poses.
  void buildMotionVolumes() {
    margin_ = 1e-9 * m_.scene.size;
    report_.volumeKind.assign(m_.lights.size(), "none");
    lightTouched_.assign(m_.lights.size(), 0);
    for (std::size_t l = 0; l < m_.lights.size(); ++l) {
      const LightFrame& light = m_.lights[l];
      std::set<std::string> kinds;
      for (int o : movedObjects_) {
        bool inFront = false;
        for (const Box3* box : {&oldBoxes_[o], &newBoxes_[o]})
          for (int corner = 0; corner < 8; ++corner) {
            const Vec3 c{(corner & 1) ? box->hi.x : box->lo.x, (corner & 2) ? box->hi.y : box->lo.y,
                         (corner & 4) ? box->hi.z : box->lo.z};
            inFront = inFront || CGAL::sign(light.chart.plane()(toExact(c))) == CGAL::POSITIVE;
          }
        if (!inFront) continue;
        lightTouched_[l] = 1;
        MotionVolume both = buildMotionVolume(static_cast<int>(l), light.vertices, {oldBoxes_[o], newBoxes_[o]},
                                              m_.reach, margin_);
        MotionVolume before = buildMotionVolume(static_cast<int>(l), light.vertices, {oldBoxes_[o]}, m_.reach, margin_);
        MotionVolume after = buildMotionVolume(static_cast<int>(l), light.vertices, {newBoxes_[o]}, m_.reach, margin_);
        if (both.volume > before.volume + after.volume) {
          before.part = 1;
          after.part = 2;
          report_.motionVolumes.push_back(std::move(before));
          report_.motionVolumes.push_back(std::move(after));
          kinds.insert("separate");
        } else {
          report_.motionVolumes.push_back(std::move(both));
          kinds.insert("union");
        }
      }
      if (kinds.size() == 1) report_.volumeKind[l] = *kinds.begin();
      else if (kinds.size() > 1) report_.volumeKind[l] = "mixed";
    }
  }

  bool insideVolumeOfLight(int lightId, const Vec3& p) const {
    for (const MotionVolume& v : report_.motionVolumes)
      if ((lightId < 0 || v.lightId == lightId) && v.contains(p, 1e-7 * m_.scene.size)) return true;
    return false;
  }

  /// Paper §4.1: DS_d (surfaces generated by a moved object) and DS_s
  /// (static surfaces that may cross it) from the grid, and R2d, the part of
  /// each receiver inside a motion volume.
  void findChangedSpaceAndDS() {
    for (int id : m_.grid.surfacesNear(movedVoxels_)) {
      const DiscontinuitySurface& surface = m_.surfaces[id];
      if (surface.removed) continue;
      (involvesMoved(surface) ? dsDynamic_ : dsStatic_).push_back(id);
    }
    report_.dynamicSurfacesRemoved = static_cast<int>(dsDynamic_.size());
    report_.staticSurfacesConsidered = static_cast<int>(dsStatic_.size());
    for (const MotionVolume& volume : report_.motionVolumes) {
      std::vector<int> voxels;
      for (int v = 0; v < m_.grid.voxelCount(); ++v)
        if (mayIntersect(volume, m_.grid.voxelBounds(v), margin_)) voxels.push_back(v);
      for (int polygonId : m_.grid.polygonsNear(voxels)) {
        ModifiedRegion region;
        region.polygonId = polygonId;
        region.lightId = volume.lightId;
        for (const ExactTriangle& t : m_.triangles[polygonId]) {
          std::vector<Vec3> piece = clipToVolume({t.da, t.db, t.dc}, volume);
          if (!piece.empty()) region.pieces.push_back(std::move(piece));
        }
        if (!region.pieces.empty()) report_.modifiedRegions.push_back(std::move(region));
      }
    }
  }

  /// Paper §4.2, static surfaces: re-intersect each with the moved object
  /// only, update its stored intersection list, re-sweep its visibility.
  void updateStaticVisibility() {
    std::vector<std::vector<const ExactTriangle*>> movedTriangles(m_.lights.size());
    for (std::size_t l = 0; l < m_.lights.size(); ++l)
      for (int id : movedPolygons_)
        if (!m_.lights[l].polygonInPlane[id])
          for (const ExactTriangle& t : m_.triangles[id]) movedTriangles[l].push_back(&t);
    auto triangleOf = [&](int polygonId, int index) -> const ExactTriangle& { return m_.triangles[polygonId][index]; };
    for (int id : dsStatic_) {
      DiscontinuitySurface& surface = m_.surfaces[id];
      if (surface.lightId < 0 || !lightTouched_[surface.lightId]) continue;
      if (const std::optional<Pencil>& pencil = m_.pencils[id]) {
        std::vector<IntersectedTriangle>& list = surface.intersections;
        // The moved object's cuts at its old pose: its listed triangles, cut again.
        std::vector<const ExactTriangle*> oldListed;
        for (const IntersectedTriangle& i : list)
          if (movedPolygon_[i.polygonId]) oldListed.push_back(&oldTriangles_.at(i.polygonId)[i.triangle]);
        std::vector<SurfaceIntersection> fresh = intersectPencil(*pencil, movedTriangles[surface.lightId]);
        if (oldListed.empty() && fresh.empty()) continue;
        const std::vector<SurfaceIntersection> old = intersectPencil(*pencil, oldListed);
        list.erase(std::remove_if(list.begin(), list.end(),
                                  [&](const IntersectedTriangle& i) { return movedPolygon_[i.polygonId]; }),
                   list.end());
        for (const SurfaceIntersection& i : fresh) list.push_back({i.polygonId, i.triangle});
        // The stored list is up to date; the visibility can change only if
        // the object's cut, old or new, enters the lines' frontier.
        const PencilFrontier& frontier = m_.frontiers[id];
        if (!cutsMeetFrontier(frontier, old) && !cutsMeetFrontier(frontier, fresh)) continue;
        ++report_.staticSurfacesResswept;
        PencilCastResult result = sweepPencil(*pencil, list, triangleOf, m_.hidingExemption());
        m_.frontiers[id] = std::move(result.frontier);
        if (!samePieces(surface.pieces, result.pieces)) changedStatic_.emplace_back(id, std::move(result.pieces));
      } else if (surface.type == EventType::EeeLightEdge && surface.receiverPlane < 0 &&
                 surface.generators.lightEdge >= 0 && surface.generators.edges.size() == 2) {
        // Its lines run from the light edge past both edges (blockers lie
        // between) to their receivers (the pieces): unless some line ends on
        // no lit front, hulls of those lines over short runs bound where a
        // moved object matters, and only the runs it meets are cast again.
        std::optional<std::vector<bool>> runs;  // nothing: every run
        if (!m_.frontiers[id].everywhere) {
          runs = runsMeetingMovedObject(surface);
          if (runs && std::find(runs->begin(), runs->end(), true) == runs->end()) continue;
        }
        ++report_.staticSurfacesResswept;
        ++report_.staticEeeRecast;
        if (!runs) ++report_.staticEeeRecastWhole;
        const auto eeeStart = std::chrono::steady_clock::now();
        const EeeKey key = Impl::eeeKeyOf(surface);
        EeeRunSelection castRun;
        if (runs) castRun = [&](int run) { return run < static_cast<int>(runs->size()) && (*runs)[run]; };
        auto cast = m_.castEeeFamily(key, castRun);
        if (cast) {  // a moved third edge on its lines (the scope names the moved objects)
          m_.scope.moved = &moved_;
          m_.collectEeeeTriples(key, *cast, true);
          m_.scope = CastScope{};
        }
        report_.secondsStaticEee += secondsSince(eeeStart);
        // Runs not cast again had no unbounded lines (or all were cast); their
        // lines' dark ends stay.
        PencilFrontier& frontier = m_.frontiers[id];
        frontier.everywhere = cast && cast->lineEnds.unbounded;
        std::vector<std::pair<int, Vec3>> darkEnds = cast ? cast->lineEnds.darkEnds : std::vector<std::pair<int, Vec3>>{};
        if (runs)
          for (const auto& end : frontier.darkEnds)
            if (end.first < 0 || end.first >= static_cast<int>(runs->size()) || !(*runs)[end.first])
              darkEnds.push_back(end);
        frontier.darkEnds = std::move(darkEnds);
        std::vector<ReceiverPiece> pieces;
        std::vector<int> pieceRuns;
        if (cast && !runs) {
          pieces = std::move(cast->pieces);
          pieceRuns = std::move(cast->pieceRuns);
        } else if (cast) {
          // Both lists are in run order: merge, the old pieces of runs kept.
          std::size_t fresh = 0;
          for (std::size_t old = 0; old <= surface.pieces.size(); ++old) {
            const int oldRun = old < surface.pieces.size() ? surface.pieceRuns[old] : INT_MAX;
            while (fresh < cast->pieces.size() && cast->pieceRuns[fresh] <= oldRun) {
              pieces.push_back(cast->pieces[fresh]);
              pieceRuns.push_back(cast->pieceRuns[fresh++]);
            }
            if (old < surface.pieces.size() && !(*runs)[oldRun]) {
              pieces.push_back(surface.pieces[old]);
              pieceRuns.push_back(oldRun);
            }
          }
        }
        if (!samePieces(surface.pieces, pieces)) {
          surface.pieceRuns = std::move(pieceRuns);
          changedStatic_.emplace_back(id, std::move(pieces));
        }
      } else if (surface.type == EventType::EeeOccluders && surface.generators.edges.size() == 3) {
        // Its lines run from the light past the three edges to their pieces.
        const bool unbounded = m_.frontiers[id].everywhere;
        if (!unbounded && !tripleRegionMeetsMovedObject(surface)) continue;
        ++report_.staticSurfacesResswept;
        ++report_.staticEeeRecast;
        if (unbounded) ++report_.staticEeeRecastWhole;
        const auto eeeStart = std::chrono::steady_clock::now();
        const auto& edges = surface.generators.edges;
        auto cast = m_.castEeeTripleFamily(Impl::eeeTripleKey(surface.lightId, edges[0], edges[1], edges[2]));
        report_.secondsStaticEee += secondsSince(eeeStart);
        m_.frontiers[id].everywhere = cast && cast->lineEnds.unbounded;
        m_.frontiers[id].darkEnds = cast ? cast->lineEnds.darkEnds : std::vector<std::pair<int, Vec3>>{};
        std::vector<ReceiverPiece> pieces = cast ? std::move(cast->pieces) : std::vector<ReceiverPiece>{};
        if (!samePieces(surface.pieces, pieces)) changedStatic_.emplace_back(id, std::move(pieces));
      }
    }
  }

  std::vector<EeeRun> eeeRuns(const DiscontinuitySurface& surface) const {
    const EeeKey key = Impl::eeeKeyOf(surface);
    // Not a structured binding: lambdas may not capture one before C++20 (clang).
    const auto familyAndIntervals = m_.eeeIntervals(key);
    const EeeFamily& family = familyAndIntervals.first;
    const auto& intervals = familyAndIntervals.second;
    const ExactAffine& lightPlane = m_.lights[surface.lightId].chart.plane();
    auto crossings = [&](const ExactFT& t, std::vector<Vec3>& out) {
      const auto line = eeeLineAt(family, lightPlane, t);
      if (!line) return false;
      out.push_back(nearDoubles(line->origin));
      out.push_back(nearDoubles(lerp(family.a1, family.b1, line->u1)));
      out.push_back(nearDoubles(lerp(family.a2, family.b2, line->u2)));
      return true;
    };
    std::vector<EeeRun> runs;
    for (const auto& interval : intervals) {
      const std::vector<ExactFT> ts = eeeSampleParameters(interval, m_.eeeCastOptions());
      for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
        const ExactFT &ta = ts[i], &tb = ts[i + 1];
        EeeRun run;
        run.crossingsKnown = crossings(ta, run.points) && crossings(tb, run.points);
        if (!run.crossingsKnown) {
          // A degenerate end (the line is undefined there): the run's lines
          // lie in the hull of the run of the light edge and both edges.
          run.points = {nearDoubles(lerp(family.lightFrom, family.lightTo, ta)),
                        nearDoubles(lerp(family.lightFrom, family.lightTo, tb)),
                        nearDoubles(family.a1), nearDoubles(family.b1), nearDoubles(family.a2), nearDoubles(family.b2)};
        }
        for (const Vec3& p : run.points) run.box.add(p);
        runs.push_back(std::move(run));
      }
    }
    return runs;
  }

  /// Whether a moved box may meet the hull of `points` (whose box is
  /// `bounds`): the boxes first, the hull only where they overlap.
  bool hullMeetsMovedBox(const std::vector<Vec3>& points, const Box3& bounds, double margin) const {
    Box3 widened = bounds;
    widened.lo = widened.lo - Vec3{margin, margin, margin};
    widened.hi = widened.hi + Vec3{margin, margin, margin};
    bool near = false;
    for (const Box3& box : report_.movedBoxes) near = near || widened.overlaps(box);
    if (!near) return false;
    for (const Box3& box : report_.movedBoxes)
      if (hullMayMeetBox(points, box, margin)) return true;
    return false;
  }

  /// Which runs of an EEE family (castEee's, see eeeSampleParameters) the
  /// moved object can change: from the light edge to the generators, inside
  /// the hull of the lines' crossings at the run's ends (on a run the
  /// crossings with the light edge and both edges move monotonically, so
  /// each line's segment lies in that hull); beyond the generators, inside
  /// the hull of the run's crossings with the edges, its pieces and its dark
  /// ends (each sampled line ends on its piece, within the chord tolerance,
  /// where it first meets a polygon from behind, or where it leaves the
  /// grid, which every pose an update takes stays inside). A sampled line
  /// with none of these is blocked before the generators, or its end is not
  /// known (then this is not asked). If the motion meets no sampled line, every sample and so
  /// every bisection and piece comes out the same. Nothing when the pieces
  /// do not know their runs.
  std::optional<std::vector<bool>> runsMeetingMovedObject(const DiscontinuitySurface& surface) {
    const double margin = 4e-6 * m_.scene.size;  // beyond the EEE chord tolerance (1e-6 of the size)
    if (surface.pieceRuns.size() != surface.pieces.size()) return std::nullopt;
    // Every run's lines lie in the hull of the light edge and both edges,
    // and beyond them in the hull of the edges and all pieces: far from
    // every moved box, no run needs to be made at all.
    const auto segment = m_.lightSegment(surface.lightId, Impl::eeeKeyOf(surface)[1]);
    if (!segment) return std::nullopt;
    std::vector<Vec3> generators{nearDoubles(segment->first), nearDoubles(segment->second)};
    std::vector<Vec3> edgeEnds;
    for (int e : surface.generators.edges)
      for (int v : {m_.topology.edges()[e].v0, m_.topology.edges()[e].v1})
        edgeEnds.push_back(m_.topology.vertices()[v].position);
    generators.insert(generators.end(), edgeEnds.begin(), edgeEnds.end());
    auto boxOf = [](const std::vector<Vec3>& points) {
      Box3 box;
      for (const Vec3& p : points) box.add(p);
      return box;
    };
    std::vector<Vec3> beyond = edgeEnds;
    for (const ReceiverPiece& piece : surface.pieces) {
      beyond.push_back(nearDoubles(piece.a));
      beyond.push_back(nearDoubles(piece.b));
    }
    // Sampled lines that land on no lit front end at their dark ends.
    const std::vector<std::pair<int, Vec3>>& darkEnds = m_.frontiers[surface.id].darkEnds;
    for (const auto& end : darkEnds) beyond.push_back(end.second);
    const bool before = hullMeetsMovedBox(generators, boxOf(generators), margin);
    const bool after =
        (!surface.pieces.empty() || !darkEnds.empty()) && hullMeetsMovedBox(beyond, boxOf(beyond), margin);
    // The runs depend on the generators alone (static here): made once per
    // surface, on the first update that needs them.
    std::optional<std::vector<EeeRun>>& runs = m_.eeeRuns[surface.id];
    if (!runs && (before || after)) runs = eeeRuns(surface);
    std::vector<bool> meets(runs ? runs->size() : 0, false);
    if (!runs) return meets;  // nothing near: no run
    for (int r : surface.pieceRuns)
      if (r < 0 || r >= static_cast<int>(meets.size())) return std::nullopt;
    for (const auto& end : darkEnds)
      if (end.first < 0 || end.first >= static_cast<int>(meets.size())) return std::nullopt;
    if (before)
      for (std::size_t r = 0; r < meets.size(); ++r) meets[r] = hullMeetsMovedBox((*runs)[r].points, (*runs)[r].box, margin);
    if (after) {
      std::vector<std::vector<Vec3>> piecesOfRun(meets.size());
      for (std::size_t i = 0; i < surface.pieces.size(); ++i) {
        const std::size_t r = static_cast<std::size_t>(surface.pieceRuns[i]);
        piecesOfRun[r].push_back(nearDoubles(surface.pieces[i].a));
        piecesOfRun[r].push_back(nearDoubles(surface.pieces[i].b));
      }
      for (const auto& end : darkEnds) piecesOfRun[static_cast<std::size_t>(end.first)].push_back(end.second);
      for (std::size_t r = 0; r < meets.size(); ++r) {
        if (meets[r] || piecesOfRun[r].empty()) continue;
        // The run's lines leave the edges between their crossings at the
        // run's ends (eeeRuns: origin, E1, E2 at each end; the crossings move
        // monotonically along a run), else anywhere on the edges.
        const EeeRun& run = (*runs)[r];
        std::vector<Vec3> points = run.crossingsKnown ? std::vector<Vec3>{run.points[1], run.points[2], run.points[4], run.points[5]}
                                                      : edgeEnds;
        points.insert(points.end(), piecesOfRun[r].begin(), piecesOfRun[r].end());
        meets[r] = hullMeetsMovedBox(points, boxOf(points), margin);
      }
    }
    return meets;
  }

  /// Where a type 5 family's lines can be changed by the moved object: in
  /// the hull of the light, its three edges and its pieces (each line runs
  /// from the light past the edges to its piece, within the chord tolerance).
  bool tripleRegionMeetsMovedObject(const DiscontinuitySurface& surface) const {
    const double margin = 4e-6 * m_.scene.size;  // beyond the EEE chord tolerance (1e-6 of the size)
    std::vector<Vec3> points = m_.lights[surface.lightId].vertices;
    for (int e : surface.generators.edges) {
      points.push_back(m_.topology.vertices()[m_.topology.edges()[e].v0].position);
      points.push_back(m_.topology.vertices()[m_.topology.edges()[e].v1].position);
    }
    for (const ReceiverPiece& piece : surface.pieces) {
      points.push_back(nearDoubles(piece.a));
      points.push_back(nearDoubles(piece.b));
    }
    for (const auto& end : m_.frontiers[surface.id].darkEnds) points.push_back(end.second);
    Box3 bounds;
    for (const Vec3& p : points) bounds.add(p);
    return hullMeetsMovedBox(points, bounds, margin);
  }

  /// Horizon lines lie in a receiver's own plane; for the receivers whose
  /// horizon region holds the moved object, recompute them and keep the
  /// stored ones that did not change.
  void updateHorizonEvents() {
    std::vector<int> voxels;
    for (std::size_t l = 0; l < m_.lights.size(); ++l) {
      // The stored horizon lines of static receivers, per receiver, in id
      // order: each is filed in the voxels of its receiver's horizon region
      // (fixed while the receiver and the light stay), so one pass finds what
      // the union of those voxels' long lists would.
      std::map<int, std::vector<int>> storedLines;
      for (const DiscontinuitySurface& s : m_.surfaces)
        if (!s.removed && s.receiverPlane >= 0 && !movedPolygon_[s.receiverPlane] && s.lightId == static_cast<int>(l) &&
            s.type != EventType::Contact && !s.generators.edges.empty() && !involvesMoved(s))
          storedLines[s.receiverPlane].push_back(s.id);
      for (const ScenePolygon& receiver : m_.frame.polygons) {
        const std::optional<Box3> region = m_.horizonRegion(static_cast<int>(l), receiver);
        if (!region) continue;
        const bool receiverMoved = movedPolygon_[receiver.id];
        const auto linesOfReceiver = storedLines.find(receiver.id);
        const std::vector<int> stored =
            linesOfReceiver == storedLines.end() ? std::vector<int>{} : linesOfReceiver->second;
        // A line in the receiver's plane changes only through edges piercing
        // that plane or triangles cut by it: an object wholly on one side of
        // it (at both poses) changes none. Nor does one that misses both the
        // hull of H and the receiver (where every line reaching the receiver
        // runs, blockers and generators too: horizonLines keeps no pierce
        // outside it) and the stored lines' pieces (whose far ends its traces
        // could move).
        const ExactAffine& plane = m_.meshes[receiver.id].chart().plane();
        bool near = receiverMoved && lightTouched_[l];
        if (lightTouched_[l] && !near) {
          std::vector<Vec3> hull(receiver.vertices.begin(), receiver.vertices.end());
          if (const auto ends = m_.horizonEnds(static_cast<int>(l), receiver))
            for (const ExactPoint3& end : *ends) hull.push_back(nearDoubles(end));
          const double margin = 1e-7 * m_.scene.size;
          auto meets = [&](const Box3& box) {
            if (!region->overlaps(box) || !boxMayStraddlePlane(plane, box)) return false;
            if (hullMayMeetBox(hull, box, margin)) return true;
            for (int id : stored)
              for (const ReceiverPiece& piece : m_.surfaces[id].pieces)
                if (hullMayMeetBox({nearDoubles(piece.a), nearDoubles(piece.b)}, box, margin)) return true;
            return false;
          };
          for (int o : movedObjects_)
            for (const Box3* box : {&oldBoxes_[o], &newBoxes_[o]}) near = near || meets(*box);
        }
        // Receivers whose lines the analysis now asks for, or no longer.
        near = near || m_.wantsHorizon(static_cast<int>(l), receiver.id) !=
                           m_.wantsHorizon(static_cast<int>(l), receiver.id, m_.previousAnalysis);
        if (!near) continue;
        ++report_.horizonReceiversRecomputed;
        std::vector<DiscontinuitySurface> fresh = m_.horizonLines(static_cast<int>(l), receiver, voxels);
        std::vector<char> kept(stored.size(), 0);
        for (DiscontinuitySurface& line : fresh) {
          bool found = false;
          for (std::size_t i = 0; i < stored.size() && !found; ++i)
            if (!kept[i] && sameHorizonLine(m_.surfaces[stored[i]], line)) found = kept[i] = 1;
          if (!found) horizonAdded_.emplace_back(std::move(line), voxels);
        }
        for (std::size_t i = 0; i < stored.size(); ++i)
          if (!kept[i]) horizonRemoved_.push_back(stored[i]);
      }
    }
  }

  /// Paper §4.2: the edges to delete, dynamic (dynEdgeDelList: edges of
  /// DS_d) and static (statEdgeDelList: edges of static surfaces whose
  /// visibility changed), per receiver.
  void processModifiedEdges() {
    auto collect = [&](int id, std::vector<std::pair<int, int>>& list, bool dynamic) {
      const DiscontinuitySurface& surface = m_.surfaces[id];
      for (const ReceiverPiece& piece : surface.pieces) {
        list.emplace_back(piece.receiverId, id);
        if (dynamic) checkInsideVolume(surface.type, surface.lightId, piece.receiverId, nearDoubles(piece.a), nearDoubles(piece.b));
      }
    };
    for (int id : dsDynamic_) collect(id, dynEdgeDelList_, true);
    for (const auto& [id, pieces] : changedStatic_) collect(id, statEdgeDelList_, false);
    for (int id : horizonRemoved_) collect(id, statEdgeDelList_, false);
    report_.dynamicEdgesDeleted = static_cast<int>(dynEdgeDelList_.size());
    report_.staticEdgesDeleted = static_cast<int>(statEdgeDelList_.size());
  }

  void checkInsideVolume(EventType type, int lightId, int receiverId, const Vec3& a, const Vec3& b) {
    if (movedPolygon_[receiverId]) return;  // the moved object lies inside its volume
    const int light = type == EventType::Contact ? -1 : lightId;
    if (!insideVolumeOfLight(light, a) || !insideVolumeOfLight(light, b)) ++report_.piecesOutsideVolume;
  }

  /// Removes the deleted edges from their receivers, gives the moved
  /// polygons fresh meshes in their new pose, retires the replaced surfaces.
  void cleanupEdges() {
    std::map<int, std::vector<int>> removals;
    for (const auto& [receiver, id] : dynEdgeDelList_) removals[receiver].push_back(id);
    for (const auto& [receiver, id] : statEdgeDelList_) removals[receiver].push_back(id);
    for (auto& [receiver, ids] : removals) {
      if (movedPolygon_[receiver]) continue;
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      m_.meshes[receiver].removeSources(ids);
      edited_.insert(receiver);
    }
    std::vector<int> retired = dsDynamic_;
    retired.insert(retired.end(), horizonRemoved_.begin(), horizonRemoved_.end());
    m_.retireSurfaces(retired);
    std::set<int> changed;
    for (auto& [id, pieces] : changedStatic_) {
      m_.surfaces[id].pieces = std::move(pieces);
      m_.queuePieces(m_.surfaces[id]);
      changed.insert(id);
    }
    report_.staticSurfacesChanged = static_cast<int>(changedStatic_.size()) + static_cast<int>(horizonRemoved_.size());
    // Unchanged static surfaces that draw on a moved polygon (its mesh was
    // rebuilt) draw there again.
    for (int id : dsStatic_) {
      if (changed.count(id)) continue;
      const DiscontinuitySurface& surface = m_.surfaces[id];
      for (const ReceiverPiece& piece : surface.pieces)
        if (movedPolygon_[piece.receiverId]) {
          const PlaneChart& chart = m_.meshes[piece.receiverId].chart();
          m_.pending[piece.receiverId].push_back(
              {chart.toChart(piece.a), chart.toChart(piece.b), {surface.id, surface.type, surface.lightId}});
        }
    }
  }

  /// Paper §4.3–4.4, dynamic surfaces: every family cast anew for the moved
  /// objects' features at their new pose (checkForEEE among them: EV
  /// surfaces of one light vertex whose images cross bound EEE surfaces).
  void castDynamicSurfaces() {
    const std::size_t before = m_.surfaces.size() - m_.freeSurfaceIds.size();
    m_.scope.moved = &moved_;
    for (int l = 0; l < static_cast<int>(m_.lights.size()); ++l) {
      if (!lightTouched_[l]) continue;
      std::set<EeeKey> eee;
      m_.castLightVertexSurfaces(l);
      m_.castLightEdgeSurfaces(l);
      m_.castLightCutSurfaces(l);
      m_.castFacePlaneSurfaces(l);
      m_.collectEevTriplesOfStaticPairs(l, report_.movedBoxes);
      m_.castNonEmitterSurfaces(l, eee);
      m_.castCrossingPointSurfaces(l);
      checkForEEE(l, eee);
      m_.collectCutEeeCandidates(l, eee);
      m_.castEeeSurfaces(l, eee);
      m_.castEeeTripleSurfaces(l);
      m_.addLightPlaneTraces(l);
    }
    m_.addContactEdges();
    m_.scope = CastScope{};
    for (auto& [line, voxels] : horizonAdded_) m_.registerSurface(std::move(line), voxels, std::nullopt);
    report_.dynamicSurfacesAdded =
        static_cast<int>(m_.surfaces.size() - m_.freeSurfaceIds.size()) - static_cast<int>(before);
  }

  /// Paper §4.4, Fig. 12: EEE surfaces with a light edge appear or vanish
  /// where EV surfaces of one light vertex start or stop crossing; with a
  /// moved edge among the two, the pair is a candidate.
  void checkForEEE(int lightId, std::set<EeeKey>& eee) { m_.collectVeeCandidates(lightId, eee); }

  /// Re-insertion of the new and re-swept pieces into the receivers' meshes.
  void reinsertEdges() {
    for (std::size_t r = 0; r < m_.pending.size(); ++r) {
      if (m_.pending[r].empty()) continue;
      edited_.insert(static_cast<int>(r));
      report_.segmentsInserted += static_cast<int>(m_.pending[r].size());
    }
    checkQueuedInsideVolume();
    m_.insertPending();
  }

  /// New pieces of the moved objects' surfaces must lie in a motion volume too.
  void checkQueuedInsideVolume() {
    for (std::size_t r = 0; r < m_.pending.size(); ++r)
      for (const SourcedSegment& segment : m_.pending[r]) {
        const DiscontinuitySurface& surface = m_.surfaces[segment.source.surfaceId];
        if (!involvesMoved(surface)) continue;
        const PlaneChart& chart = m_.meshes[r].chart();
        checkInsideVolume(surface.type, surface.lightId, static_cast<int>(r), nearDoubles(chart.lift(segment.a)),
                          nearDoubles(chart.lift(segment.b)));
      }
  }

  void finishReport() {
    m_.countSurfaces();
    report_.editedReceivers.assign(edited_.begin(), edited_.end());
    report_.rebuiltReceivers = movedPolygons_;
    report_.receiversTouched = static_cast<int>(edited_.size());
    for (const int r : edited_) report_.facesModified += static_cast<int>(m_.meshes[r].modifiedFaces().size());
    std::size_t listBytes = 0;
    for (const DiscontinuitySurface& s : m_.surfaces) listBytes += s.intersections.capacity() * sizeof(IntersectedTriangle);
    report_.intersectionListBytes = listBytes;
    report_.voxelSurfaceListBytes = m_.grid.surfaceListBytes();
  }

  Impl& m_;
  const FrameGeometry& next_;
  UpdateReport& report_;
  double margin_ = 0.0;
  std::vector<char> moved_;          // per object
  std::vector<int> movedObjects_;
  std::vector<char> movedPolygon_;   // per polygon
  std::vector<int> movedPolygons_;
  std::vector<Box3> oldBoxes_, newBoxes_;  // per object
  std::vector<int> oldVoxels_, newVoxels_, movedVoxels_;
  std::vector<char> lightTouched_;
  std::vector<int> dsDynamic_, dsStatic_;
  std::vector<std::pair<int, std::vector<ReceiverPiece>>> changedStatic_;
  std::vector<int> horizonRemoved_;
  /// The moved polygons' triangles at the old pose.
  std::map<int, std::vector<ExactTriangle>> oldTriangles_;
  std::vector<std::pair<DiscontinuitySurface, std::vector<int>>> horizonAdded_;
  std::vector<std::pair<int, int>> dynEdgeDelList_, statEdgeDelList_;  // (receiver, surface)
  std::set<int> edited_;
};

UpdateReport DiscontinuityMesher::Impl::update(const FrameGeometry& next) {
  UpdateReport report;
  IncrementalUpdate step(*this, next, report);
  if (!step.run()) report.incremental = false;
  return report;
}

}  // namespace penumbra
