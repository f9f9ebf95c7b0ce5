// The hard cases of data/hard/ (issue 8, item 1): degenerate and extreme
// configurations on which every receiver arrangement must stay valid
// (CGAL is_valid()), every value finite and equal to the exact reference
// path, and every incremental frame equal to a full recompute. Every case
// listed here passes (docs/robustness.md); a finding not yet fixed stays out
// of the list, as a scene named *-open in data/hard/ with its diagnosis in
// data/hard/README.md and docs/robustness.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <string>

#include "SolutionChecks.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra {
namespace {

// Mesh-vertex irradiance against the reference, relative to the frame's
// maximum (SolutionChecks.h explains the looser one on EEE chords).
const test::ReferenceTolerances kTolerances{};

Scene loadHardScene(const std::string& name) {
  const std::string path = std::string(PENUMBRA_SOURCE_DATA_DIR) + "/hard/" + name + ".scene.json";
  const MeshFileReader noMeshes = [](const std::string& mesh, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    throw SceneError(mesh + ": the hard cases have inline polygons only");
  };
  return loadScene(path, noMeshes).scene;
}

int surfacesOfType(const ShadowSolution& solution, EventType type) {
  return solution.mesher().stats().surfacesByType[static_cast<std::size_t>(type)];
}

/// What makes a scene the case it claims to be, checked on its
/// `featureFrame`.
using FeatureCheck = void (*)(const Scene&, const ShadowSolution&);

void hasContactEdges(const Scene&, const ShadowSolution& solution) {
  EXPECT_GT(solution.mesher().stats().contactEdges, 0);
}

void hasEeeSurfaces(const Scene&, const ShadowSolution& solution) {
  EXPECT_GT(surfacesOfType(solution, EventType::EeeLightEdge), 0);
}

void hasContactEdgesAndEee(const Scene& scene, const ShadowSolution& solution) {
  hasContactEdges(scene, solution);
  hasEeeSurfaces(scene, solution);
}

void hasVisibleEeeOfThreeOccluderEdges(const Scene&, const ShadowSolution& solution) {
  int visible = 0;
  for (const DiscontinuitySurface& surface : solution.mesher().surfaces())
    visible += !surface.removed && !surface.pieces.empty() && surface.type == EventType::EeeOccluders;
  EXPECT_GT(visible, 0);
}

void hasLightCutSurfaces(const Scene&, const ShadowSolution& solution) {
  int cut = 0;
  for (const DiscontinuitySurface& surface : solution.mesher().surfaces())
    cut += !surface.removed && !surface.pieces.empty() && surface.generators.cutPolygon >= 0;
  EXPECT_GT(cut, 0);
}

void fourOrMoreEdgesMeetAtOneFloorPoint(const Scene&, const ShadowSolution& solution) {
  const ReceiverMesh& floor = solution.mesher().mesh(0);
  const std::vector<MeshEdge> edges = floor.edges();
  int highest = 0;
  for (const MeshEdge& edge : edges)
    for (const ExactPoint2& end : {edge.a, edge.b}) {
      int degree = 0;
      for (const MeshEdge& other : edges)
        degree += (other.a == end || other.b == end) && other.sources.front().type != EventType::PolygonBoundary;
      highest = std::max(highest, degree);
    }
  EXPECT_GE(highest, 4);
}

void polygonsInTheLightPlaneDoNotOcclude(const Scene& scene, const ShadowSolution& with) {
  // Removing the square that lies in the light's plane (overlapping the
  // light) changes no floor value.
  Scene without = scene;
  ASSERT_EQ(without.objects.back().name, "square-in-light-plane");
  without.objects.pop_back();
  without.size = without.computeSize();
  const FrameGeometry frame = without.frame(0);  // the reference keeps a reference to it
  const ReferenceIrradiance reference(without, frame);
  const double maximum = test::maximumIrradiance(with);
  for (double x : {-1.5, -0.9, -0.6, -0.3, 0.0, 0.4, 1.0})
    for (double y : {-0.7, 0.0, 0.35}) {
      const Vec3 p{x, y, 0.0};
      EXPECT_NEAR(with.irradiance(p, 0), reference.irradiance(p, 0), kTolerances.general * maximum) << p;
    }
}

struct HardCaseSpec {
  const char* scene;
  FeatureCheck feature = nullptr;
  /// Objects touch to within rounding but not exactly: corner values where
  /// the reference jumps within rounding of the point are left out.
  bool touchesWithinRounding = false;
  /// The frame where the case is the case (`feature` is checked there).
  int featureFrame = 0;
};

std::ostream& operator<<(std::ostream& os, const HardCaseSpec& c) { return os << c.scene; }

/// Full solution of frame 0, then every later frame by the incremental
/// update; each frame valid, finite and, when incremental, equal to a full
/// recompute, and every value equal to the reference.
void expectStableThroughEveryFrame(const HardCaseSpec& spec) {
  const Scene scene = loadHardScene(spec.scene);
  ASSERT_LT(spec.featureFrame, scene.frameCount());
  ShadowSolution solution(scene, scene.frame(0));
  for (int k = 0; k < scene.frameCount(); ++k) {
    const std::string what = std::string(spec.scene) + " frame " + std::to_string(k);
    if (k > 0) {
      const UpdateReport& report = solution.update(scene.frame(k));
      EXPECT_TRUE(report.incremental) << what << ": " << report.reason;
      EXPECT_EQ(report.piecesOutsideVolume, 0) << what;
      test::expectSameAsFullRecompute(scene, solution, what);
    }
    if (spec.feature && k == spec.featureFrame) spec.feature(scene, solution);
    test::expectValidMeshes(solution, what);
    for (const LitTriangle& t : solution.litTriangles())
      for (double e : t.irradiance) EXPECT_TRUE(std::isfinite(e)) << what << ": polygon " << t.polygonId;
    test::ReferenceTolerances tolerances = kTolerances;
    tolerances.skipUnresolved = spec.touchesWithinRounding;
    const test::ReferenceComparison c = test::expectIrradianceMatchesReference(scene, solution, tolerances, what);
    EXPECT_GT(c.corners, 0) << what;
    EXPECT_GT(c.maximum, 0.0) << what;
    // For docs/robustness.md: how close to the reference the hard cases are.
    std::printf("%s: %d corners (%d on EEE chords, %d on contact edges, %d values matching the limit from inside, %d singular not compared), %d faces near contact ends not compared, %d faces rounding out of themselves across a jump, %d corner values unresolved by doubles, "
                "%d faces, worst |mesh - reference| %.2e of the maximum (%.2e on EEE chords), %d corners off; "
                "%d values by the exact clipping so far (ill-conditioned or invalid rebuilds), %d nudged\n",
                what.c_str(), c.corners, c.eeeCorners, c.contactCorners, c.limitCorners, c.singularCorners, c.singularFaces, c.subRoundingFaces, c.unresolvedCorners, c.faces, c.worstDeviation,
                c.worstOnEee, c.failures, solution.referenceFallbacks(), solution.nudgedCorners());
  }
}

std::string caseName(const ::testing::TestParamInfo<HardCaseSpec>& info) {
  std::string name = info.param.scene;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

// Valid, finite, exact against the reference, incremental == full.
class HardCase : public ::testing::TestWithParam<HardCaseSpec> {};
TEST_P(HardCase, ValidFiniteExactAndIncrementalEqualsFull) { expectStableThroughEveryFrame(GetParam()); }

// Every edge carries all its events (provenance): across an event, the
// neighbour's backprojection clipped again among the objects of its labels
// and of the edge's surfaces gives the whole clipping's value on every face,
// in every frame (BackprojectionMethod::Reclip; a missing source on an edge
// whose curve another surface also made shows as a wrong value there).
TEST_P(HardCase, EveryEdgeCarriesItsEvents) {
  const Scene scene = loadHardScene(GetParam().scene);
  MesherOptions options;
  options.backprojection = BackprojectionMethod::Reclip;
  ShadowSolution solution(scene, scene.frame(0), options);
  for (int k = 0; k < scene.frameCount(); ++k) {
    if (k > 0) solution.update(scene.frame(k));
    const test::Comparison c = test::compareWithWholeClipping(scene, solution);
    EXPECT_EQ(c.valueDifferences, 0) << GetParam().scene << " frame " << k << "\n" << c.examples;
    std::printf("%s frame %d: %d of %d backprojections with other values, %d with another labelled aspect\n",
                GetParam().scene, k, c.valueDifferences, c.aspects, c.keyDifferences);
  }
}



const HardCaseSpec kPassing[] = {
    {"occluder-in-light-edge-plane"},
    {"face-coplanar-with-light", polygonsInTheLightPlaneDoNotOcclude},
    {"sliver-polygons"},
    {"four-events-one-point", fourOrMoreEdgesMeetAtOneFloorPoint},
    {"two-boxes", hasContactEdgesAndEee},
    {"room-1mm"},
    {"room-1km"},
    {"translated-1e6"},
    {"contact-on-receiver", hasContactEdges},
    {"receiver-perpendicular-to-light"},
    // Faces touching the light's plane (an edge on a light edge's line, a
    // vertex on the plane) get their face-plane events (castFacePlaneSurfaces).
    {"collinear-light-edge"},
    {"vertex-in-light-plane"},
    // Side faces whose top edges cross the light: face-plane pencils from a
    // light point inside a face's edge; pencil planes through a diagonal of
    // the floor's triangulation meet the floor along it.
    {"box-up-to-light-plane"},
    // A wall crossing the light's plane, holding a light edge: its front part
    // gets the face-plane events.
    {"wall-in-light-edge-plane"},
    // Interpenetrating boxes: the lines where their faces cross each other and
    // the floor are inserted as contact (D0) edges.
    {"interpenetrating", hasContactEdges},
    // A receiver whose plane cuts the light (horizon), turned about z so its
    // corners are coplanar only to within rounding: face-plane events per
    // corner triangle; a face's own other triangle blocks no EV pencil.
    {"light-below-horizon"},
    // Three stacked boxes turned against each other: where the top box's
    // overhanging bottom face covers a top edge of the middle box's sides,
    // that stretch of their outline is a contact edge (addOutlineContactEdges),
    // and where it ends irradiance has no limit.
    {"box-stack", hasContactEdgesAndEee},
    // Four stacked boxes of clutter-dense-1500, each smaller than the one
    // below: EEE curves of a light edge and of three occluder edges end at
    // one EEEE line, their polylines a hair apart, and the sliver faces there
    // border faces their edges' events do not separate them from. Edits from
    // such a sliver gave 1,573 floor vertices values off by up to 17 % of the
    // maximum (session 25); borders shorter than the chord tolerance are not
    // crossed now.
    {"stepped-tower", hasContactEdgesAndEee},
    // Frame 1: the dynamic box's face x = -0.45 + 0.3 lies 2.8e-17 from the
    // static box's face x = -0.15: no contact in exact terms, so no contact
    // edge, but irradiance jumps within rounding of the touching rectangle's
    // corners, where the exact mesh vertices round to double points whose
    // reference value is not theirs (5 corner values left out; every other
    // scene has none). Frame 2 is half inside (crossing edges).
    {"dynamic-through-static", nullptr, true},
    // Two boxes sharing an edge, a third touching one at a vertex: a face
    // whose first interior point lay within rounding of a corner between
    // nearly coincident vertices, so its aspect was solved on the wrong side
    // of an EV event; interior points now keep clear of the boundary.
    {"shared-edge-and-vertex"},
    // Bars parallel to 1e-7 rad: near-degenerate EEE; where a backprojection
    // vertex hinges on nearly parallel planes the checked evaluation refuses
    // it (doubles would put it 3.5e-3 off) and the exact clipping gives the
    // value.
    {"nearly-parallel-edges", hasEeeSurfaces},
    // Edges parallel in decimals, not in doubles: EEE families from a
    // stretch of the light edge narrower than a double, sampled and bisected
    // as fractions of it (eeeNarrowInterval); at doubles they had no line.
    {"parallel-in-decimals", hasEeeSurfaces},
    // Found by the geometry fuzzer: box-up-to-light-plane with the box's top
    // 3.8e-8 m below the light. The face-plane pencils through its side
    // faces' top corners span nearly 180° (the chord passes just above the
    // corner): the grid region of a fan is now cut into pieces of at most 45°
    // (fanRegion), where the triangle of its two end rays missed the floor.
    {"box-up-to-light-plane-nudged"},
    // Found by the geometry fuzzer: wall-in-light-edge-plane with the wall
    // 1.24e-8 m into the light, cutting a sliver off it. Seen from either
    // side the wall hides the lines to the light's part beyond its plane, so
    // its cut of the light bounds what a point sees as a light edge would,
    // the cut's ends as light vertices (LightCut). Without their events the
    // penumbra band under the far wall (2.7e-12 m above the floor) lacked its
    // EV surfaces (cut ends × the far wall's bottom edge): 88 corners off,
    // worst 3.9e-3 of the maximum.
    {"wall-in-light-edge-plane-nudged", hasLightCutSurfaces},
    // A dynamic wall whose side edge pierces the light: its cut ends inside
    // the light there; the cut moves, shrinks and goes (incremental == full).
    {"wall-cutting-light-moves", hasLightCutSurfaces},
    // Found by the geometry fuzzer: a dynamic box rising through the light's
    // plane. An update finds the non-emitter pairs of moved edges in the box
    // of the lines from the light through them; the far points of the light
    // vertices' lines alone stop short near the light's plane (the cone of
    // directions spreads to half the sphere): 6 EV and 4 EEE surfaces were
    // missing, incremental != full. The box is now pushed out by the cone's
    // spread, a cube of the reach where it is wide or the point is behind.
    {"box-rising-through-light-plane"},
    // Found by the geometry fuzzer: a dynamic box turned 60° under the light
    // edge x = 0.5 rises until its top face lies in the light's plane,
    // covering a corner of the light. Seen from the floor the box hides that
    // part behind its sides' top edges: they bound the visible light as
    // light edges do, the top face's corner inside the light as a light
    // vertex (touching cuts, LightCut). Without them: 124 corners off, worst
    // 4.3e-3 of the maximum.
    {"box-top-up-to-light-plane", hasLightCutSurfaces, false, 1},
    // The same for a corner: a pyramid's apex touching the light inside it
    // is a light vertex of what the floor sees (point cuts), moved along the
    // light, away from it and back. Without them 138, 171 and 155 corners
    // off in frames 0, 1 and 3 (worst 1.1e-2).
    {"apex-touching-light-moves", hasLightCutSurfaces},
    // Found by the geometry fuzzer: box-up-to-light-plane with the box's top
    // 1.4e-14 m under the light. The face-plane pencil through a side face's
    // top corner over the light's chord spans a half plane reaching the
    // floor straight down, but its apex lies within rounding of the chord's
    // line, where fanRegion gave only the line (9 floor corners off, worst
    // 9.5e-4): now everywhere. At those corners (on the side faces) the
    // light's edge passes 1.4e-14 m from the point, and Lambert's term of it
    // took its plane from rounded vertices (2.4e-6 off): refused by the
    // checked evaluation, the exact clipping gives them.
    {"box-top-just-under-light-plane"},
    // Found by the geometry fuzzer: three boxes with edges parallel across
    // boxes. Where the images of two parallel edges meet on the light the
    // event is their common plane, whose lines from a light edge all come
    // from where it crosses that plane; the ruled EEE family has no lines
    // there, so nothing was cast (values up to 6.1 W/m² off): now a pencil
    // from that point (castParallelEeeFamily).
    {"parallel-edges-of-three-boxes"},
    // Found by the geometry fuzzer: the update re-casts a static EEE family
    // near the moved box and looks on its lines for moved third edges, but
    // the scope naming the moved objects was unset there, so every third edge
    // qualified and a static type 5 family already in the mesh was cast
    // again (incremental != full: an edge with its type 5 source twice).
    {"static-eee-triple-kept-once"},
    // Found by the geometry fuzzer: two boxes of exactly the same geometry.
    // An event's lines hit both top faces at the same point, and the pencil
    // sweep gave the piece to the lower polygon id only: the other top face
    // had no event edges (corners 1.1e-3 off). Every tied receiver facing
    // the light now gets it.
    {"coincident-boxes"},
    // Found by the geometry fuzzer: a wall hovering 4e-7 m over the floor
    // (receiver-perpendicular-to-light nudged) and a box hovering 5.1e-6 m
    // (box-top-up-to-light-plane nudged). Under such a gap the light sees a
    // floor corner's rounding magnified a million times, so a face's
    // backprojection can cross itself by 1e-10 there and be refused; the
    // value a hair (1e-9 of the way) inside the face was then up to 5.4e-6
    // of the maximum off. Such a corner now takes the agreeing value of the
    // other faces around it, else the exact clipping at the point; the hair
    // inside is for corners on contact edges only, where irradiance jumps.
    {"receiver-perpendicular-to-light-nudged"},
    {"box-top-up-to-light-plane-nudged"},
    // Found by the geometry fuzzer: coincident-boxes with one box moved by
    // 1e-13 m. The other box's side face, 9e-14 m in front of this one's, hides
    // nothing of it in the reference (wholly within 1e-12 of the scene size
    // of its plane), but the event casts stopped there: an EV edge of the
    // moving box was missing (3.5e-7 off). Casts now pass such polygons on
    // to the receiver behind (scene/HidingRule, reachedHits). (The fuzzer's
    // check of triangle centroids still finds 21 off in frame 1, under the
    // second box's corner: open, docs/robustness.md.)
    {"coincident-boxes-nudged"},
    // Found by the geometry fuzzer: coincident-boxes-nudged with the second
    // box moved 1e-4 m, hovering 5.3e-5 m over the floor, where the third box
    // rests 8.5e-13 m over it. An EEE family of a light edge and an edge
    // parallel to it is planar: a run's lines span a flat set, whose hull
    // (thickened by a hair) had a sliver facet whose double normal pointed
    // anywhere and cut off the box that had blocked the run (the run was not
    // re-cast: incremental != full). Facet normals of slivers are now exact
    // (MotionVolumeBuilder). Under the third box's edge the reference jumps
    // by 1e-4 of the value within 1e-15 m of three corners: not compared.
    {"coincident-boxes-apart", nullptr, true},
    // Found by the geometry fuzzer: a random scene. Frame 0 lacked the events
    // of the slab's edge crossing the plane of the leaning quad, which cuts
    // the light (castFacePlaneCrossings, session 10). In frame 1 the quad,
    // planar only to within rounding once turned, sinks into the floor: its
    // face-plane events and its two triangles' crossings of the floor are
    // lines a hair apart: faces between them whose interior point rounds
    // across the jump and corners within rounding of it are not compared.
    {"turned-slab-over-leaning-quad", nullptr, true},
    // Cut out of crowded scenes (session 26): the floor asked for alone
    // lacked EEE families found at silent corners (MesherOptions tests);
    // here every receiver, two lights. A trace steep to a box side stopped
    // short of its bottom edge.
    {"clutter-1000-legs"},
    {"clutter-dense-1500-stack"},
    // Session 27: a type 5 family of two parallel top edges and a box's
    // vertical edge (the pencil in the parallel edges' plane) was not cast.
    {"clutter-dense-1500-parallel"},
    {"clutter-dense-1500-parallel-moving"},
    // Two stacks of boxes (HardEeeIsland below): every receiver passes, its
    // low box's side (polygon 13) too, since session 25 or 26 (found in 27).
    {"eee-island"},
    // Session 27: the rim of an open surface (a box without one side face)
    // has the events of the missing face's plane.
    {"open-box"},
    {"open-box-moving"},
    {"open-box-turned"},
    // Session 28: a small wall far below a rod crossing its plane near the
    // light; the horizon line past the rod was cast four wall diagonals
    // long, short of the wall.
    {"far-horizon"},
    {"far-horizon-moving"},
    // (clutter-dense-1500-gap, session 27, passes these too, in 27 s: its
    // fault is tested in DiscontinuityMesherTest instead.)
    // (clutter-1000-corner passes these too, in 95 s: its edits near the
    // two faults are tested in AspectEditTest instead.)
};

INSTANTIATE_TEST_SUITE_P(HardScenes, HardCase, ::testing::ValuesIn(kPassing), caseName);

TEST(HardEeeIsland, FloorIsExactWhereAnEeeStretchIsNarrowerThanTheSamples) {
  // Two stacks of boxes of clutter-dense-1500: an EEE surface of three
  // occluder edges reaches the floor unblocked only between an EEEE line at
  // the light's edge and a blocker's edge, 5e-4 of its parameter apart, less
  // than the initial samples' step. With both samples around it invisible
  // (one off the light, one blocked) the stretch was not looked for: 13
  // floor corners up to 6.7e-5 of the maximum off (session 25). Samples
  // invisible for different reasons are bisected now. (Every receiver is
  // checked in HardCase as well.)
  const Scene scene = loadHardScene("eee-island");
  ShadowSolution solution(scene, scene.frame(0));
  hasVisibleEeeOfThreeOccluderEdges(scene, solution);
  test::expectValidMeshes(solution, "eee-island");
  test::ReferenceTolerances tolerances = kTolerances;
  tolerances.onlyPolygons = {0};
  const test::ReferenceComparison c = test::expectIrradianceMatchesReference(scene, solution, tolerances, "eee-island");
  EXPECT_GT(c.corners, 1000);
  std::printf("eee-island floor: %d corners, worst |mesh - reference| %.2e of the maximum (%.2e on EEE chords)\n",
              c.corners, c.worstDeviation, c.worstOnEee);
}

// --- Interior points --------------------------------------------------------

/// Whether no point of the double grid lies inside the face (searched over
/// the grid points of its bounding box, when there are at most 4096): a face
/// thinner than rounding, with no double point to solve its aspect at (nor
/// any double probe to land in it).
bool thinnerThanRounding(const ReceiverMesh& mesh, const MeshFace& face) {
  double loX = HUGE_VAL, hiX = -HUGE_VAL, loY = HUGE_VAL, hiY = -HUGE_VAL;
  for (const auto& loop : face.boundary)
    for (const ExactPoint2& v : loop) {
      const double x = CGAL::to_double(v.x()), y = CGAL::to_double(v.y());
      loX = std::min(loX, x), hiX = std::max(hiX, x), loY = std::min(loY, y), hiY = std::max(hiY, y);
    }
  std::vector<double> xs, ys;
  for (double x = std::nextafter(loX, -HUGE_VAL); x <= std::nextafter(hiX, HUGE_VAL) && xs.size() <= 64; x = std::nextafter(x, HUGE_VAL)) xs.push_back(x);
  for (double y = std::nextafter(loY, -HUGE_VAL); y <= std::nextafter(hiY, HUGE_VAL) && ys.size() <= 64; y = std::nextafter(y, HUGE_VAL)) ys.push_back(y);
  if (xs.size() > 64 || ys.size() > 64) return false;
  for (const double x : xs)
    for (const double y : ys)
      if (mesh.locateFace(ExactPoint2(x, y)) == face.faceId) return false;
  return true;
}

TEST(HardInteriorPoints, EveryFaceWiderThanRoundingIsSolvedAtAPointInsideIt) {
  // Each face's aspect is solved at its interior point rounded to doubles.
  // Under the second box of coincident-boxes-nudged, 1.1e-14 m over the
  // floor, events 1e-16 m apart bound slivers whose exact interior point
  // rounded into a neighbour (a face of frame 0 two ulps wide took its
  // neighbour's umbra: triangle centroids up to 3e-2 W/m² off the
  // reference); they now keep to a double point inside. Faces thinner than
  // the double grid have none (open: they would need the reference at an
  // exact point); they are counted. (Floor chart coordinates are world x, y.)
  const Scene scene = loadHardScene("coincident-boxes-nudged");
  for (int k = 0; k < scene.frameCount(); ++k) {
    const FrameGeometry frame = scene.frame(k);
    DiscontinuityMesher mesher(scene, frame);
    mesher.build();
    int faces = 0, thin = 0;
    for (const ReceiverMesh& mesh : mesher.meshes())
      for (const MeshFace& f : mesh.faces()) {
        ++faces;
        const ExactPoint2 rounded = mesh.chart().toChart(mesh.solvePoint(f));
        if (mesh.locateFace(rounded) == f.faceId) continue;
        EXPECT_TRUE(thinnerThanRounding(mesh, f)) << "frame " << k << ", polygon " << mesh.polygonId() << ", face " << f.faceId;
        ++thin;
      }
    std::printf("frame %d: %d faces, %d thinner than rounding solved outside\n", k, faces, thin);
    EXPECT_GT(faces, 100) << "frame " << k;
  }
}

// --- Scale and translation -------------------------------------------------

TEST(HardScaleAndTranslation, RoomsOf1mm1kmAndMoved1e6HaveTheSameMesh) {
  // Irradiance is invariant under scaling and translation (it depends on
  // angles only), and so is the mesh's combinatorics.
  const Scene base = loadHardScene("two-boxes");
  const FrameGeometry baseFrame = base.frame(0);
  DiscontinuityMesher reference(base, baseFrame);
  reference.build();
  for (const char* name : {"room-1mm", "room-1km", "translated-1e6"}) {
    const Scene scene = loadHardScene(name);
    const FrameGeometry frame = scene.frame(0);
    DiscontinuityMesher mesher(scene, frame);
    mesher.build();
    EXPECT_EQ(mesher.stats().surfacesByType, reference.stats().surfacesByType) << name;
    ASSERT_EQ(mesher.meshes().size(), reference.meshes().size()) << name;
    for (std::size_t r = 0; r < reference.meshes().size(); ++r) {
      EXPECT_EQ(mesher.meshes()[r].faceCount(), reference.meshes()[r].faceCount()) << name << " receiver " << r;
      EXPECT_EQ(mesher.meshes()[r].edgeCount(), reference.meshes()[r].edgeCount()) << name << " receiver " << r;
    }
  }
}

}  // namespace
}  // namespace penumbra
