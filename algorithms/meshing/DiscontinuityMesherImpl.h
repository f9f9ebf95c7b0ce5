#pragma once
// Private to the mesher: its state, shared by the full build
// (DiscontinuityMesher.cpp, every family of surface) and the incremental
// update (IncrementalUpdate.cpp, paper §4). Not an installed header.

#include <array>
#include <chrono>
#include <optional>
#include <set>
#include <vector>

#include "events/DiscontinuitySurface.h"
#include "events/EeeCasting.h"
#include "events/PencilCasting.h"
#include "geometry/PlaneChart.h"
#include "grid/UniformGrid.h"
#include "mesh/ReceiverMesh.h"
#include "meshing/DiscontinuityMesher.h"
#include "meshing/UpdateReport.h"
#include "scene/HidingRule.h"
#include "scene/Scene.h"
#include "topology/SceneTopology.h"

namespace penumbra {

inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The region a fan of rays sweeps (a filter for the grid: it may hold more,
/// never less): from `apex` towards every point x of [a, b] (`away`: from x
/// through the apex and on), each `reach` beyond x (`away`: beyond the apex).
/// Convex pieces of at most 45° each, their far corners pushed out so that
/// each holds its circular sector. The triangle of the apex and the two end
/// rays alone misses the middle of a wide fan: a segment passing close to the
/// apex spans nearly 180° (an occluder vertex just below a light edge). An
/// empty piece stands for everywhere: an apex within rounding of the
/// segment's line.
std::vector<std::vector<Vec3>> fanRegion(const Vec3& apex, const Vec3& a, const Vec3& b, double reach, bool away);
/// Both nappes of the lines through `apex` and [a, b]: towards the segment
/// and away from it, each to the scene's end (`reach` beyond).
std::vector<std::vector<Vec3>> bothNappesRegion(const Vec3& apex, const Vec3& a, const Vec3& b, double reach);

/// Where a pencil's lines run, for the grid: from `apex` through [a, b] and
/// on (Beyond: fanRegion), from [a, b] through the apex and on with the
/// triangle of the three (Behind: a light edge behind an occluder vertex),
/// or both nappes (Both: bothNappesRegion). `region(reach)` holds every
/// point of those lines within `beyond(reach)` of the apex past [a, b] and
/// within `behind(reach)` behind the apex, and the triangle of apex and
/// [a, b] (PencilFrontier's reaches are measured the same way).
struct PencilSpan {
  enum class Kind { Beyond, Behind, Both };
  Kind kind = Kind::Beyond;
  Vec3 apex, a, b;
  std::vector<std::vector<Vec3>> region(double reach) const;
  double beyond(double reach) const;
  double behind(double reach) const;
};

/// The box of the lines from points of the hull of `origins` through points
/// of the hull of `through`, from the latter to `reach` beyond them (a
/// filter for the grid: it may hold more, never less). Such a line's
/// direction is in the cone of the directions u from an origin to a through
/// point, and a unit vector of that cone is at most 1/sqrt(c) times a convex
/// combination of them (c, the least cosine between two): the through
/// points' box plus the box of 0 and reach/sqrt(c)·u holds every far point.
/// Where the directions spread wide (c ≤ 1/4), or `wide` (a through point
/// not in front of the light, whose lines run every way), a cube of the
/// reach. Far points of the extreme directions alone stop short where the
/// cone is wide (an edge near the light's plane).
Box3 linesBeyondBox(const std::vector<Vec3>& origins, const std::vector<Vec3>& through, double reach, bool wide);

/// Where a polygon crosses a light (its plane cuts the light between its
/// vertices and the polygon reaches into it): seen from a point on either
/// side, the polygon hides the lines to the light's part beyond its plane
/// that pass through it, so the cut bounds the visible light as a light edge
/// would, and its ends as light vertices (the contract's horizon rule, for
/// an occluder). A segment on the light (exact), one per straight run. A
/// polygon in front that touches the light's plane along an edge or at a
/// corner inside the light (to within the contract's 1e-9 of the scene's
/// size, taken onto the plane) bounds the visible light the same way from
/// every point in front.
struct LightCut {
  int polygonId = -1;
  int run = 0;  ///< which straight run of that polygon's cut (one for a plane polygon)
  ExactPoint3 a, b;
  /// An end on a light vertex: that vertex's own events already hold its lines.
  bool aIsLightVertex = false, bIsLightVertex = false;
  /// A corner touching the light's plane from in front (a = b): it acts as a
  /// light vertex only.
  bool isPoint() const { return a == b; }
};

/// The light as the casting code sees it: its plane (positive side emits),
/// its vertices, and which polygons lie in its plane (they do not occlude it).
/// See LightFrame::polygonNearLight: relative to the scene size.
constexpr double kNearLight = 1e-6;

struct LightFrame {
  PlaneChart chart;
  std::vector<Vec3> vertices;
  std::vector<ExactPoint3> exactVertices;
  std::vector<bool> polygonInPlane;
  /// Polygons whose plane passes within kNearLight of the light on its
  /// front: a line from the light may reach one far past a polygon exempt
  /// from hiding it (HidingRule), so truncated casts always take them.
  std::vector<bool> polygonNearLight;
  std::vector<int> nearLightPolygons;  ///< ascending; rebuilt when stale
  bool nearLightStale = true;
  /// The cuts of the light by polygons crossing it, at the current frame.
  std::vector<LightCut> cuts;
};

/// EEE families and their surfaces name the segment of the light their lines
/// start from: a light edge k (0 ≤ k < vertex count), or a run of a cut,
/// named by its polygon and run so that the name outlives other cuts' changes.
constexpr int kCutSegmentBase = 1 << 20;
constexpr int kMaxCutRuns = 16;
inline int cutSegment(int polygonId, int run) { return kCutSegmentBase + polygonId * kMaxCutRuns + run; }
inline bool isCutSegment(int segment) { return segment >= kCutSegmentBase; }
inline int cutPolygonOf(int segment) { return (segment - kCutSegmentBase) / kMaxCutRuns; }
inline int cutRunOf(int segment) { return (segment - kCutSegmentBase) % kMaxCutRuns; }

/// Which surfaces an enumeration makes: all of them (the full build), or
/// only those with a generator on a moved object (an update's DS_d anew).
struct CastScope {
  const std::vector<char>* moved = nullptr;  ///< per object; null: everything

  bool everything() const { return moved == nullptr; }
  bool wants(int object) const { return moved == nullptr || (*moved)[object]; }
  bool wantsAny(std::initializer_list<int> objects) const {
    for (int o : objects)
      if (wants(o)) return true;
    return false;
  }
};

/// (light, light segment, E1, E2) with E1 < E2: an EEE family to cast (the
/// segment a light edge or a cut run, see cutSegment).
using EeeKey = std::array<int, 4>;

/// The points whose convex hull holds an EEE family's lines over a short run
/// of its parameter, and their box (a cheap first test).
struct EeeRun {
  /// The crossings of the run's end lines with the light, E1 and E2 (three
  /// at each end) or, where an end's line is undefined, the run of the light
  /// edge and both edges' ends.
  std::vector<Vec3> points;
  Box3 box;
  bool crossingsKnown = false;  ///< points are the six crossings
};

/// (light, E0, E1, E2) with E0 < E1 < E2: an EEE family of three occluder edges.
using EeeTripleKey = std::array<int, 4>;

/// A non-emitter pair (W, E) with lines through the light: where its EEV
/// lines (W, E and a third edge F) can lie, kept so that an update can look
/// for a moved F among static pairs.
struct EevPair {
  int vertex = -1, edge = -1;
  ExactPoint3 a, b;                ///< E's part in front of the light
  std::vector<ExactPoint3> chord;  ///< the light's section by plane(W, E)
  Box3 region;
};

/// Where an occluder edge pierces a receiver's plane (horizon events).
struct HorizonPierce {
  ExactPoint2 q;
  int edge = -1;
};

struct DiscontinuityMesher::Impl {
  const Scene& scene;
  FrameGeometry frame;  // the current frame: update() moves it
  MesherOptions options;
  std::vector<std::vector<ExactTriangle>> triangles;  // per PolygonId
  SceneTopology topology;
  UniformGrid grid;
  std::vector<LightFrame> lights;
  std::vector<DiscontinuitySurface> surfaces;
  /// The pencil of every surface cast as one (what a re-sweep needs), by id.
  std::vector<std::optional<Pencil>> pencils;
  /// Where each pencil's visibility can change (PencilFrontier), by id; for
  /// an EEE surface with a light edge only `everywhere`, set when some of its
  /// lines end on no lit front (their ends are then unknown).
  std::vector<PencilFrontier> frontiers;
  /// For a static EEE family with a light edge: the crossings of its lines
  /// at the ends of short runs of the light edge, whose hull holds the run's
  /// lines (IncrementalUpdate), made when first needed.
  std::vector<std::optional<std::vector<EeeRun>>> eeeRuns;
  std::vector<int> freeSurfaceIds;  // removed slots, reused
  std::vector<ReceiverMesh> meshes;
  std::vector<std::vector<SourcedSegment>> pending;  // per receiver
  MesherStats stats;
  double reach = 0.0;
  std::vector<bool> polygonConvex;  // per PolygonId
  CastScope scope;
  /// Type 5 candidates found while casting one light's non-emitter pairs.
  std::set<EeeTripleKey> eeeTriples;
  /// Per light: every non-emitter pair with lines through the light.
  std::vector<std::vector<EevPair>> eevPairs;
  bool building = false;  // inside build(): progress reports and cancellation apply

  // --- Scene analysis and options asking for less (issue 9) ---------------
  SceneAnalysis analysis;
  /// The analysis of the frame before an update's (set by update()).
  SceneAnalysis previousAnalysis;
  bool incrementalStructures = true;  // see MesherOptions::keepForEditing
  /// The analysis of a frame (the current one, or the next of an update) under the options.
  /// The scene analysis of `of`; `after`: the frame an update moves from
  /// (previousAnalysis is its analysis), whose answers away from the motion stand.
  void analyse(const FrameGeometry& of, const FrameGeometry* after = nullptr);
  /// The light is asked for (MesherOptions::lights).
  bool castsFor(int lightId) const { return analysis.lightAsked(lightId); }
  /// Every point strictly in front of the light's plane (exact).
  bool allInFront(int lightId, const std::vector<Vec3>& points) const {
    for (const Vec3& p : points)
      if (CGAL::sign(lights[lightId].chart.plane()(toExact(p))) != CGAL::POSITIVE) return false;
    return true;
  }
  /// A feature on these polygons lies on each: a line through it that reaches
  /// an asked-for receiver crosses that receiver's shaft in every one of them.
  bool silentFeature(int lightId, const std::vector<int>& polygons) const;
  /// Every polygon of a feature lies in the light's plane (the contract: they
  /// do not occlude it). One face in it and one not (a box's side face under
  /// a top face in the light's plane): the feature still occludes.
  bool inLightPlane(int lightId, const std::vector<int>& polygons) const {
    for (int p : polygons)
      if (!lights[lightId].polygonInPlane[p]) return false;
    return true;
  }
  /// Horizon lines of (light, receiver) are called for (shadowed, asked, not a preview).
  bool wantsHorizon(int lightId, int receiverId) const;
  bool wantsHorizon(int lightId, int receiverId, const SceneAnalysis& under) const;
  /// Boundaries only: the plane through the apex and segment a–b leaves the light on one side.
  bool supportsLight(int lightId, const ExactPoint3& apex, const ExactPoint3& a, const ExactPoint3& b) const;

  Impl(const Scene& s, const FrameGeometry& f, MesherOptions o);

  // --- Scene state ---------------------------------------------------------
  static bool isConvex(const ScenePolygon& polygon);
  /// Triangles, convexity, grid cells and in-light-plane flags of a polygon
  /// at the current frame.
  void placePolygon(const ScenePolygon& polygon);
  bool isDynamic(int object) const { return scene.objects[object].dynamic; }
  int objectOfVertex(int v) const { return topology.vertices()[v].object; }
  int objectOfEdge(int e) const { return topology.edges()[e].object; }
  /// Which polygon hides which at the current frame: the reference's rule,
  /// so casts give pieces to what the reference lets see through.
  HidingExemption hidingExemption() const { return hidingExemptionOf(frame, scene.size); }

  // --- Surfaces ------------------------------------------------------------
  /// Gives the surface an id (a free slot first), its objects, files it in
  /// the grid's voxel lists and queues its pieces for insertion. Surfaces
  /// hidden everywhere are kept (for a later motion) when the options say so.
  int registerSurface(DiscontinuitySurface surface, const std::vector<int>& voxels, std::optional<Pencil> pencil,
                      PencilFrontier frontier = {});
  /// Marks the surfaces removed, drops them from the grid (each voxel list
  /// edited once), frees their slots. Their edges are the caller's to
  /// remove from the meshes.
  void retireSurfaces(const std::vector<int>& ids);
  void queuePieces(const DiscontinuitySurface& surface);

  /// Casts one pencil: blockers from the grid voxels its lines cross, to
  /// the scene's end. Without incremental structures (nothing but the pieces
  /// is kept) the first cast takes the blockers within firstCastReach of the
  /// generators only, and a wider one follows while the frontier (what the
  /// pieces depend on) leaves them: the same pieces, from far fewer cuts in
  /// a cluttered scene.
  /// `ownPolygon`: a face-plane surface's polygon, never a blocker (it is edge-on).
  void cast(DiscontinuitySurface surface, const Pencil& pencil, const PencilSpan& span, int ownPolygon = -1);
  std::vector<int> voxelsOfRegion(const std::vector<std::vector<Vec3>>& region) const;
  /// The triangles of the polygons listed in `voxels` and of `also` (ascending).
  std::vector<const ExactTriangle*> blockersIn(const std::vector<int>& voxels, int lightId,
                                               const std::vector<int>* also = nullptr) const;

  /// Keeps the part of edge (a, b) in front of the light (fa, fb: the light
  /// plane's values at a and b, at least one positive): only that part sees it.
  static void clipToFront(ExactPoint3& a, ExactPoint3& b, const ExactFT& fa, const ExactFT& fb);

  // --- Families (each honours `scope`) -----------------------------------
  /// EV with the vertex on the light: light vertex × silhouette edge.
  void castLightVertexSurfaces(int lightId);

  /// EV through a light point: `apex` × every outline edge seen from it, in
  /// front of the light, within `scope` (or every one when the prototype's
  /// cut polygon moved). The prototype gives type, light and light generator.
  void castApexEvents(const DiscontinuitySurface& prototype, const ExactPoint3& apex);
  /// EV over a segment of the light: e0–e1 × every occluder vertex in front
  /// of the light, over the runs of the segment from which it is an outline
  /// corner; scope as castApexEvents.
  void castSegmentEvents(const DiscontinuitySurface& prototype, const ExactPoint3& e0, const ExactPoint3& e1);

  /// The cuts of the light by the polygons crossing it, at the current frame.
  std::vector<LightCut> lightCuts(int lightId) const;
  /// Recomputes every light's `cuts` (after polygons moved).
  void refreshLightCuts();
  /// EV surfaces of every cut (LightCuts.cpp): its ends × outline edges and
  /// the cut × occluder vertices, within `scope` or for every cut of a moved polygon.
  void castLightCutSurfaces(int lightId);
  /// EEE families with a cut as their light segment: where a non-emitter
  /// pair's EEV lines cross the cut (from `eevPairs`, so after
  /// castNonEmitterSurfaces) and where images of two edges cross seen from a
  /// cut's end (VEE). Call after castNonEmitterSurfaces.
  void collectCutEeeCandidates(int lightId, std::set<EeeKey>& eee);
  /// A segment's ends: the light edge's, or the cut run's at the current frame
  /// (nothing when that polygon no longer cuts the light so).
  std::optional<std::pair<ExactPoint3, ExactPoint3>> lightSegment(int lightId, int segment) const;
  /// The key of an EEE surface with a light segment.
  static EeeKey eeeKeyOf(const DiscontinuitySurface& surface);
  /// The generators a key names (light edge or cut run, two edges).
  static SurfaceGenerators eeeGenerators(const EeeKey& key);

  /// The runs of [0, 1] along a → b from which vertex w is an outline
  /// corner (its status changes only where the point crosses a plane of w's
  /// faces), as parameter intervals.
  std::vector<std::pair<ExactFT, ExactFT>> outlineRuns(int w, const ExactPoint3& a, const ExactPoint3& b) const;

  /// EV with the edge on the light: light edge × occluder vertex, over the
  /// parts of the light edge from which the vertex is an outline corner (the
  /// status changes only where the edge crosses a plane of the vertex's faces).
  void castLightEdgeSurfaces(int lightId);


  /// Topology edges of the polygons listed in the voxels.
  std::vector<int> edgesNear(const std::vector<int>& voxels) const;
  /// Topology vertices of the polygons listed in the voxels.
  std::vector<int> verticesNear(const std::vector<int>& voxels) const;

  /// Non-emitter EV: occluder vertex W × occluder edge E whose plane cuts the
  /// light; the lines through W and E that meet the light, in either order
  /// (light, E, W or light, W, E). Candidates come from the grid. Records
  /// the EEE families its EEV lines bound in `eee`.
  void castNonEmitterSurfaces(int lightId, std::set<EeeKey>& eee);
  void castAllNonEmitterPairs(int lightId, std::set<EeeKey>& eee);
  /// checkpoint() at `step` (0 to 8) of light `lightId`'s casting.
  void castingProgress(int lightId, double step) const;
  void castNonEmitter(int lightId, int w, int e, std::set<EeeKey>& eee);

  /// Where two occluder edges of different objects cross at a point Q (one
  /// resting across the other), the pencils through Q over a third edge whose
  /// lines cross the light: the degenerate EEE family of the three edges.
  void castCrossingPointSurfaces(int lightId);
  /// Two occluder edges of different objects crossing inside both at q.
  struct EdgeCrossing {
    int e0 = -1, e1 = -1;  ///< e0 < e1
    ExactPoint3 q;
  };
  /// Every such crossing, ordered by (e0, e1): those of two static objects
  /// found once and kept (they never move), the others found again.
  std::vector<EdgeCrossing> edgeCrossings();
  std::optional<std::vector<EdgeCrossing>> staticEdgeCrossings;

  static EeeKey eeeKey(int light, int lightEdge, int e1, int e2);


  /// VEE lines: seen from a light vertex, two outline edges whose images
  /// cross (the paper's checkForEEE, Fig. 12: EV surfaces of one light vertex
  /// that cross bound two EEE surfaces). Found by projecting the edges from
  /// the vertex onto a plane in front of the light (doubles with a margin:
  /// candidates only; the EEE cast decides exactly).
  void collectVeeCandidates(int lightId, std::set<EeeKey>& eee);
  /// Per edge: whether it can be an outline edge seen from some point of
  /// the light (from a light vertex, or a plane of its faces cuts the light).
  std::vector<bool> mayBeOutlineEdges(int lightId) const;
  /// VEE candidates seen from one light point: pairs of outline edges whose
  /// images cross, each pair keyed with every segment of `segments`; a pair
  /// is in scope when an edge's object is, or `object` is moved.
  void collectVeeFrom(int lightId, const Vec3& apex, const std::vector<int>& segments, int object,
                      const std::vector<bool>& mayBeOutline, std::set<EeeKey>& eee);

  /// Whether the edges meet at an end of one of them (a shared vertex, or,
  /// for edges of touching objects, a vertex lying exactly on the other).
  bool meetAtAnEnd(int e1, int e2) const;
  bool sharesVertex(int e1, int e2) const;
  /// Two edges on parallel, distinct lines and of no common polygon (whose
  /// plane's events are the face-plane events): every line meeting both lies
  /// in their plane.
  bool parallelPencilEdges(int e1, int e2) const;

  /// Where along the light edge the family can change: the line passes an
  /// end of E1 or E2, or the light point crosses a plane of their faces.
  std::vector<ExactFT> eeeBreaks(const ExactPoint3& l0, const ExactPoint3& l1, int e1, int e2) const;
  /// Where along the light edge the line passes a point at which E1 or E2
  /// pierces another polygon (interpenetrating objects), sorted.
  std::vector<ExactFT> eeePierceBreaks(const ExactPoint3& l0, const ExactPoint3& l1, int e1, int e2) const;

  /// One EEE family with a light edge, cast against the grid's blockers:
  /// its pieces and the voxels of its region; nothing when no part of the
  /// light edge makes both edges outline edges.
  struct EeeCast {
    std::vector<ReceiverPiece> pieces;
    std::vector<int> pieceRuns;  ///< see castEee
    std::vector<int> voxels;
    std::vector<std::pair<ExactFT, ExactFT>> intervals;  ///< the family's t-intervals (eeeIntervals)
    EeeLineEnds lineEnds;  ///< see castEee
    bool planar = false;   ///< eeeFamilyIsPlanar
  };
  /// The runs to cast: all when empty (see castEee).
  std::optional<EeeCast> castEeeFamily(const EeeKey& key, const EeeRunSelection& castRun = {});
  /// The sampling every type 4 family is cast with.
  /// With a light: its near-light polygons (lines may end early, EeeCastOptions::nearLight).
  EeeCastOptions eeeCastOptions(int lightId = -1) const;
  /// The family of a key and the parts of the light edge where both edges
  /// are outline edges seen along its lines (what castEeeFamily casts).
  std::pair<EeeFamily, std::vector<std::pair<ExactFT, ExactFT>>> eeeIntervals(const EeeKey& key) const;
  void castEeeSurfaces(int lightId, const std::set<EeeKey>& eee);
  /// The family of two parallel edges, which degenerates to a pencil in
  /// their plane from where the light segment crosses it (cast here); false
  /// when the edges are not parallel.
  bool castParallelEeeFamily(const EeeKey& key);

  // --- EEE with three occluder edges (type 5, EeeTriples.cpp) --------------
  /// The lines through W, a point of E and a point of a third edge F that
  /// cross the light (EEV lines) bound the type 5 families (an edge at W, E,
  /// F): every family with lines through the light has such a line at an end
  /// of its parameter range, unless a light edge ends it, which is an EEEE
  /// line of a type 4 family (see collectTriplesFromEee). `plane` holds W
  /// and E, `chord` is the light's section by it, (a, b) is E's part in
  /// front of the light; F is looked for among `candidates` (which must hold
  /// every edge meeting the lines through W and E; the tests are exact, so
  /// more candidates find the same triples). Only edges F of `scope` objects
  /// when `movedOnly`.
  void collectEevTriples(int lightId, int w, int e, const ExactPoint3& a, const ExactPoint3& b,
                         const ExactPlane3& plane, const std::vector<ExactPoint3>& chord,
                         const std::vector<int>& candidates, bool movedOnly);
  /// The lines of a type 4 family (light edge, E1, E2) that also meet a
  /// third edge F (EEEE lines) end type 5 families (E1, E2, F) at the light's
  /// boundary. Found by sampling the family densely in doubles and looking
  /// for sign changes of the side of F: candidates only (two crossings
  /// within one step of 1/64 of a run can be missed), the cast decides
  /// exactly. Only edges F of `scope` objects when `movedOnly`. `cast`: the
  /// family's castEeeFamily result (its voxels and t-intervals).
  void collectEeeeTriples(const EeeKey& key, const EeeCast& cast, bool movedOnly);
  /// An update: forgets the pairs of moved features (castNonEmitter finds
  /// them anew) and looks for a moved F among the static pairs whose region
  /// meets a moved box. Call before castNonEmitterSurfaces.
  void collectEevTriplesOfStaticPairs(int lightId, const std::vector<Box3>& movedBoxes);
  static EeeTripleKey eeeTripleKey(int light, int e0, int e1, int e2);
  /// Casts one type 5 family against the grid's blockers.
  std::optional<EeeCast> castEeeTripleFamily(const EeeTripleKey& key);
  /// Casts and registers the families in `eeeTriples` of this light, then clears them.
  void castEeeTripleSurfaces(int lightId);

  /// A convex polygon whose vertices are exactly coplanar: the only faces
  /// that can lie exactly in a pencil's plane.
  static bool exactlyPlanarConvex(const std::vector<ExactPoint3>& q);

  /// Lines in the plane of face F through a light point on that plane: seen
  /// from a receiver point crossing F's plane, F turns from front to back and
  /// the outline swaps F's edges where the light meets them. (EEE with a light
  /// edge and two edges of one face, or EV at a light vertex in F's plane.)
  void castFacePlaneSurfaces(int lightId);
  /// What a face plane's events are generated by: a polygon, or the rim of
  /// an open surface (polygonId -1).
  struct PlaneFace {
    int object = 0;
    int polygonId = -1;
    std::vector<int> edges;  ///< the generators: the polygon's or the rim's edges
  };
  /// A closed loop of boundary edges (each of one polygon) of an object,
  /// convex and planar (to within rounding), not in the plane of a polygon
  /// along it: an open surface's missing face. Seen from a point of its plane the rim's
  /// edges line up as a face's would (session 25: a box with one side face
  /// left out lacked those events). Only rims some polygon of which casts
  /// for the light.
  struct OpenRim {
    PlaneFace owner;
    /// What castFacePlane casts: the rim whole, or each corner's triangle
    /// when the rim is planar only to within rounding (corners, and their
    /// topology vertices).
    std::vector<std::pair<std::vector<ExactPoint3>, std::vector<int>>> faces;
  };
  std::vector<OpenRim> openRims(int lightId) const;
  /// Each corner's triangle (previous, corner, next) of a convex face that is
  /// planar only to within rounding, with the corners' topology vertices;
  /// collinear corners left out.
  static std::vector<std::pair<std::vector<ExactPoint3>, std::vector<int>>> cornerTriangles(
      const std::vector<ExactPoint3>& corners, const std::vector<int>& vertices);
  /// The face-plane events of one face (whole, or a corner's triangle).
  void castFacePlane(int lightId, const PlaneFace& owner, const std::vector<ExactPoint3>& face,
                     const std::vector<int>& faceVertices);
  /// castFacePlaneSurfaces' events of an edge crossing the face's plane: see there.
  void castFacePlaneCrossings(int lightId, const PlaneFace& owner, const std::vector<ExactPoint3>& face,
                              const ExactPoint3& chordFrom, const ExactPoint3& chordTo, const ExactAffine& plane,
                              bool faceMoved);

  /// Horizon events (contract: where a receiver's plane cuts a light, the
  /// cutting line counts as a light edge and its ends as light vertices).
  /// Seen from x on the receiver the horizon line H is fixed; the
  /// backprojection changes where an occluder edge's image passes an end of
  /// H, or two images cross on H. Those critical lines lie in the receiver's
  /// own plane, through the points q where occluder edges pierce it: a 2D
  /// visibility problem in that plane, blockers being the occluders' traces.
  /// Returns the lines (unregistered) and the voxels of the region searched.
  std::vector<DiscontinuitySurface> horizonLines(int lightId, const ScenePolygon& receiver,
                                                 std::vector<int>& voxels) const;
  std::optional<DiscontinuitySurface> horizonLine(int lightId, const ScenePolygon& receiver, const PlaneChart& chart,
                                                  const ExactPoint2& apex, const std::vector<int>& generators,
                                                  EventType type, const std::vector<HorizonPierce>& pierces,
                                                  const std::vector<ExactSegment2>& traces,
                                                  const std::vector<int>& tracePolygons) const;
  /// Where the receiver's plane cuts the light's outline: the ends of H
  /// (nothing unless the plane cuts the light in a segment).
  std::optional<std::array<ExactPoint3, 2>> horizonEnds(int lightId, const ScenePolygon& receiver) const;
  /// The box the horizon lines of a receiver search for occluders; empty
  /// when the receiver's plane does not cut the light.
  std::optional<Box3> horizonRegion(int lightId, const ScenePolygon& receiver) const;
  void addHorizonEvents(int lightId);

  /// Where a light's plane cuts a receiver: beyond that line the receiver is
  /// behind the emitter and gets nothing from it (the whole light edge-on).
  void addLightPlaneTraces(int lightId);

  /// D0: an occluder edge lying on a receiver, with a face rising to its
  /// front; and the crossings of polygons passing through a receiver
  /// (addCrossingEdges).
  void addContactEdges();
  /// D0: where another polygon crosses the receiver (interpenetration), as
  /// one Contact surface per crossing polygon, its edges the generators.
  void addCrossingEdges(int receiverId);
  /// D0 on the receiver's outline: where a polygon in front of the receiver
  /// holds part of its outline (a box overhanging the edge of the box it
  /// rests on) and a light lies beyond that polygon's plane.
  void addOutlineContactEdges(int receiverId);
  /// Registers the pieces on the receiver as one Contact surface made by
  /// polygon `polygonId` (its edges the generators).
  void registerContact(DiscontinuitySurface surface, int receiverId, int polygonId);

  /// Reports progress (options.progress) at `fraction` of a full build;
  /// throws OperationCancelled when asked to stop. No-op in an update.
  void checkpoint(double fraction) const;

  /// Every family of every light (and the contacts), within `scope`.
  void castAllFamilies();
  /// Recounts the stats' surfaces per type (visible ones).
  void countSurfaces();
  void insertPending();
  void build();

  // --- Incremental update (IncrementalUpdate.cpp) --------------------------
  UpdateReport update(const FrameGeometry& next);
};

}  // namespace penumbra
