// The full discontinuity mesh on known scenes: edges where the closed form
// puts them, and the aspect constant inside every face.

#include <cstdio>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "MeshComparison.h"
#include "MeshCompleteness.h"
#include "SceneBuilders.h"
#include "SolutionChecks.h"
#include "irradiance/Lambert.h"
#include "meshing/DiscontinuityMesher.h"
#include "meshing/ShadowSolution.h"

namespace penumbra {
namespace {

using test::SceneBuilder;

using test::squareOverFloor;

/// Frame 0's mesh of `scene` valid and complete on `receiver`
/// (tests/support/MeshCompleteness.h: at `samples` random points of every
/// face the reference's labelled aspects agree), with more than
/// `minimumFaces` faces (those with a triangle centred `within`, if given).
void expectComplete(const Scene& scene, int receiver, int samples, unsigned seed, int minimumFaces,
                    const Box3* within = nullptr) {
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  EXPECT_TRUE(mesher.mesh(receiver).isValid());
  const ReferenceIrradiance reference(scene, frame);
  const auto report = test::checkCompleteness(mesher.mesh(receiver), reference, static_cast<int>(scene.lights.size()),
                                              samples, seed, within);
  EXPECT_GT(report.faces, minimumFaces);
  EXPECT_EQ(report.inconsistentFaces, 0) << (report.examples.empty() ? "" : report.examples.front());
}

bool hasEdgeOnLine(const ReceiverMesh& mesh, int axis, double value, EventType type) {
  for (const MeshEdge& edge : mesh.edges()) {
    const Vec3 a = toVec3(mesh.chart().lift(edge.a)), b = toVec3(mesh.chart().lift(edge.b));
    if (std::fabs(a[axis] - value) > 1e-12 || std::fabs(b[axis] - value) > 1e-12) continue;
    for (const EdgeSource& s : edge.sources)
      if (s.type == type) return true;
  }
  return false;
}

TEST(DiscontinuityMesher, SquareOccluderGivesUmbraAndPenumbraEdgesWhereExpected) {
  const Scene scene = squareOverFloor();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  const ReceiverMesh& floor = mesher.mesh(0);
  EXPECT_TRUE(floor.isValid());
  // A light vertex at x = ∓0.5 through the occluder edge x = 0.4 lands at
  // x = 2·0.4 ± 0.5: the outer penumbra at 1.3 and the umbra at 0.3.
  for (double x : {1.3, 0.3, -1.3, -0.3}) {
    EXPECT_TRUE(hasEdgeOnLine(floor, 0, x, EventType::EvLightVertex)) << x;
    EXPECT_TRUE(hasEdgeOnLine(floor, 1, x, EventType::EvLightVertex)) << x;
  }
  EXPECT_GT(mesher.stats().surfacesByType[static_cast<int>(EventType::EvLightEdge)], 0);
  EXPECT_GT(floor.faceCount(), 9u);
}

TEST(DiscontinuityMesher, SquareOccluderMeshIsComplete) {
  const Scene scene = squareOverFloor();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  const ReferenceIrradiance reference(scene, frame);
  const auto report = test::checkCompleteness(mesher.mesh(0), reference, 1, 4, 1);
  EXPECT_EQ(report.inconsistentFaces, 0) << (report.examples.empty() ? "" : report.examples.front());
  EXPECT_GT(report.faces, 9);
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

// Two boxes at different heights whose shadows overlap: the crossing of
// their images moves across the light's edges (EEE with a light edge).
Scene twoBoxes() {
  test::SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({-0.35, -0.25, 0.55}, {0.05, 0.15, 0.65}));
  b.object(test::boxFaces({-0.1, -0.05, 0.3}, {0.3, 0.35, 0.38}));
  return b.build();
}

TEST(DiscontinuityMesher, OverlappingShadowsProduceEeeEdges) {
  const Scene scene = twoBoxes();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  EXPECT_GT(mesher.stats().surfacesByType[static_cast<int>(EventType::EeeLightEdge)], 0);
  int eeeEdges = 0;
  for (const MeshEdge& edge : mesher.mesh(0).edges())
    for (const EdgeSource& s : edge.sources) eeeEdges += s.type == EventType::EeeLightEdge;
  EXPECT_GT(eeeEdges, 4);
  EXPECT_TRUE(mesher.mesh(0).isValid());
}

// A planar EEE family's trace is straight: its pieces on a receiver are
// collinear (what lets a run's pieces be one segment and consecutive ones be
// inserted as one), and a run leaves no two pieces meeting end to end there.
// A curved family's are not collinear.
TEST(DiscontinuityMesher, PlanarEeeFamiliesHaveStraightTraces) {
  const Scene scene = twoBoxes();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  int straight = 0, curved = 0, bent = 0, chained = 0;
  for (const DiscontinuitySurface& surface : mesher.surfaces()) {
    if (surface.removed || surface.type != EventType::EeeLightEdge || surface.pieces.empty()) continue;
    std::map<int, std::vector<ExactPoint3>> ends;  // per receiver
    for (const ReceiverPiece& piece : surface.pieces) {
      ends[piece.receiverId].push_back(piece.a);
      ends[piece.receiverId].push_back(piece.b);
    }
    bool collinear = true;
    for (const auto& [receiver, points] : ends)
      for (std::size_t i = 2; i < points.size(); ++i)
        collinear = collinear && CGAL::collinear(points[0], points[1], points[i]);
    if (surface.straightTrace) {
      ++straight;
      bent += !collinear;
      for (std::size_t i = 1; i < surface.pieces.size(); ++i)
        chained += surface.pieceRuns[i] == surface.pieceRuns[i - 1] &&
                   surface.pieces[i].receiverId == surface.pieces[i - 1].receiverId &&
                   surface.pieces[i].a.id() == surface.pieces[i - 1].b.id();
    } else {
      curved += !collinear;
    }
  }
  EXPECT_GT(straight, 0);
  EXPECT_GT(curved, 0);
  EXPECT_EQ(bent, 0);
  EXPECT_EQ(chained, 0);
}

TEST(DiscontinuityMesher, OverlappingShadowsMeshIsComplete) {
  const Scene scene = twoBoxes();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  const ReferenceIrradiance reference(scene, frame);
  int faces = 0, inconsistent = 0;
  std::string example;
  for (const ReceiverMesh& mesh : mesher.meshes()) {
    const auto report = test::checkCompleteness(mesh, reference, 1, 3, 7);
    faces += report.faces;
    inconsistent += report.inconsistentFaces;
    if (example.empty() && !report.examples.empty()) example = report.examples.front();
  }
  EXPECT_GT(faces, 100);
  EXPECT_EQ(inconsistent, 0) << example;
}

TEST(DiscontinuityMesher, TranslatingTheSceneKeepsTheCounts) {
  const Scene scene = twoBoxes();
  const Scene moved = test::translated(scene, {1e3, -1e3, 1e3});
  const FrameGeometry frame = scene.frame(0), movedFrame = moved.frame(0);
  DiscontinuityMesher a(scene, frame), b(moved, movedFrame);
  a.build();
  b.build();
  EXPECT_EQ(a.stats().surfacesByType, b.stats().surfacesByType);
  for (std::size_t i = 0; i < a.meshes().size(); ++i) {
    EXPECT_EQ(a.meshes()[i].faceCount(), b.meshes()[i].faceCount()) << "polygon " << i;
    EXPECT_EQ(a.meshes()[i].edgeCount(), b.meshes()[i].edgeCount()) << "polygon " << i;
  }
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

TEST(DiscontinuityMesher, AspectChangesAcrossMostEdges) {
  const Scene scene = twoBoxes();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  const ReferenceIrradiance reference(scene, frame);
  const ReceiverMesh& floor = mesher.mesh(0);
  int interior = 0, changing = 0;
  for (const MeshEdge& edge : floor.edges()) {
    if (edge.leftFaceId < 0 || edge.rightFaceId < 0) continue;
    const Vec3 a = toVec3(floor.chart().lift(edge.a)), b = toVec3(floor.chart().lift(edge.b));
    const Vec3 mid = (a + b) * 0.5, along = b - a;
    if (norm(along) < 1e-4) continue;  // too short to step across reliably
    const Vec3 across = normalized(cross({0, 0, 1}, along)) * std::min(1e-6, 1e-3 * norm(along));
    ++interior;
    changing += aspectsAt(reference, 1, mid + across, 0) != aspectsAt(reference, 1, mid - across, 0);
  }
  EXPECT_GT(interior, 50);
  EXPECT_GE(changing, interior * 9 / 10) << changing << " of " << interior;
}

TEST(DiscontinuityMesher, VertexIrradianceFromBackprojectionsEqualsReference) {
  const Scene scene = twoBoxes();
  const FrameGeometry frame = scene.frame(0);
  const ShadowSolution solution(scene, frame);
  const ReferenceIrradiance reference(scene, frame);
  const double maximum = 100.0 * unoccludedPolygonFactor({0, 0, 0}, {0, 0, 1}, scene.lights[0].polygon);
  int vertices = 0;
  for (const LitTriangle& t : solution.litTriangles()) {
    for (int k = 0; k < 3; ++k) {
      ++vertices;
      EXPECT_NEAR(t.irradiance[k], reference.irradiance(t.corners[k], t.polygonId), 1e-9 * maximum)
          << "polygon " << t.polygonId << " face " << t.frameFaceId << " at " << t.corners[k];
    }
  }
  EXPECT_GT(vertices, 500);
  // A corner's value comes from its face's own backprojection almost
  // everywhere (where the rebuilt loop collapses an edge there too), not from
  // the slow reference path.
  std::printf("corners %d: %d from neighbours, %d nudged, %d by the reference\n", vertices,
              solution.neighbourCorners(), solution.nudgedCorners(), solution.referenceFallbacks());
  EXPECT_LE(solution.referenceFallbacks(), vertices / 200);
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

// A vertical receiver whose plane (x = 0) cuts the light in two, under a box
// that straddles that plane: the horizon line acts as a light edge.
Scene receiverCuttingTheLight() {
  test::SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({{{0, -1, 0}, {0, 1, 0}, {0, 1, 0.9}, {0, -1, 0.9}}});  // facing +x
  // Turned about z so that its edges are parallel to no light edge: the
  // horizon events then coincide with no other event.
  auto faces = test::boxFaces({-0.1, -0.2, 0.92}, {0.2, 0.15, 0.96});
  const double c = std::cos(0.5), s = std::sin(0.5);
  for (auto& face : faces)
    for (Vec3& v : face) v = {0.05 + c * (v.x - 0.05) - s * (v.y + 0.025), -0.025 + s * (v.x - 0.05) + c * (v.y + 0.025), v.z};
  b.object(faces);
  return b.build();
}

TEST(DiscontinuityMesher, HorizonEventsMakeTheMeshComplete) {
  const Scene scene = receiverCuttingTheLight();
  ASSERT_GT(scene.frame(0).polygons[0].normal.x, 0.99);
  expectComplete(scene, 0, 12, 3, 5);
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

// A thin box resting on the floor, beside the light's footprint: near its
// base corners the outline seen from the floor switches between a vertical
// edge and a top edge where a side face is seen edge-on. The face-plane
// pencils must split at the face's vertices, or that edge goes missing.
TEST(DiscontinuityMesher, BoxRestingOnTheFloorMeshIsComplete) {
  test::SceneBuilder b;
  b.light(test::horizontalRect(1.7, 1.9, 2.3, 2.5, 2.79, false), 100.0);
  b.object({test::horizontalRect(1.2, 2.0, 2.8, 2.8, 0.75, true)});
  b.object(test::boxFaces({2.25, 2.45, 0.75}, {2.55, 2.65, 0.77}));
  expectComplete(b.build(), 0, 6, 3, 20);
}

}  // namespace
}  // namespace penumbra

#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra {
namespace {

/// A scene of data/ (inline polygons only).
Scene loadDataScene(const std::string& name) {
  const MeshFileReader noMeshes = [](const std::string& path, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    throw SceneError(path + ": unexpected mesh");
  };
  return loadScene(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/" + name, noMeshes).scene;
}

// A trace running down a box side to where the side stands on the floor
// (hard case clutter-dense-1500-stack, polygon 15): the EEE lines there are
// steep to the side, and the trace must reach the side's bottom edge, or the
// faces on its two sides are one face holding two aspects (session 26: it
// stopped 4.5e-7 m short).
TEST(DiscontinuityMesher, TracesSteepToABoxSideReachWhereItStandsOnTheFloor) {
  expectComplete(loadDataScene("hard/clutter-dense-1500-stack.scene.json"), 15, 24, 5, 10);
}

// Lines meeting two parallel edges lie in their plane: with a third edge
// their family is the pencil in that plane through the point where the third
// edge pierces it (hard case clutter-dense-1500-parallel: a box's vertical
// edge, two top edges along y). Parametrised along the third edge, the
// family has no line at all; on the floor the curve where the far top edge's
// image takes over from the near one's was missing (session 27).
TEST(DiscontinuityMesher, CastsThePencilOfTwoParallelEdgesWithAThird) {
  expectComplete(loadDataScene("hard/clutter-dense-1500-parallel.scene.json"), 0, 8, 3, 100);
}

// An open surface's rim: a box with one side face left out (hard case
// open-box). Seen from the plane of the missing face the rim's edges line
// up as a face's would; without those events two floor faces held two
// aspects (session 25 found it, 27 casts them).
TEST(DiscontinuityMesher, CastsThePlaneOfAnOpenSurfacesRim) {
  expectComplete(loadDataScene("hard/open-box.scene.json"), 0, 16, 3, 30);
  // Turned, the rim's corners are coplanar to within rounding only: each
  // corner's triangle, as for a polygon.
  expectComplete(loadDataScene("hard/open-box-turned.scene.json"), 0, 16, 3, 30);
}

// A horizon line (in a receiver's plane, from where that plane meets the
// light, past an occluder edge piercing it) that ends on no trace runs on
// past the receiver. It ran four receiver diagonals past the edge: a small
// wall 2.8 m below a rod near the light lacked the event (session 28).
TEST(DiscontinuityMesher, CastsHorizonLinesAllTheWayToAFarReceiver) {
  expectComplete(loadDataScene("hard/far-horizon.scene.json"), 0, 32, 3, 2);
}

// An EEE family of three occluder edges visible over a stretch narrower than
// the initial samples' step, between two lines blocked by different boxes
// (hard case clutter-dense-1500-gap: a box stacked on the first edge's box
// blocks one, the second edge's box, seen edge-on where the run ends at the
// plane of one of its faces, the other). A shared reason, blocked, stopped
// the search; the curve on the floor near (3.97, 0.31) was missing
// (session 27). Probed where the curve runs.
TEST(DiscontinuityMesher, LooksBetweenLinesBlockedByDifferentPolygons) {
  Box3 window;
  window.add({3.95, 0.28, -0.01});
  window.add({4.00, 0.33, 0.01});
  expectComplete(loadDataScene("hard/clutter-dense-1500-gap.scene.json"), 0, 8, 3, 10, &window);
}

// The definition of a complete mesh on the default scene: at three random
// points of every face (sliver triangles aside) the labelled aspect of the
// reference path is the same. Needs every family, EEE of three occluder
// edges among them (books against the shelf and the wall).
TEST(DiscontinuityMesher, DefaultSceneMeshIsComplete) {
  const Scene scene = loadDataScene("office-145.scene.json");
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  EXPECT_GT(mesher.stats().surfacesByType[static_cast<int>(EventType::EeeOccluders)], 0);
  const ReferenceIrradiance reference(scene, frame);
  int faces = 0, inconsistent = 0;
  std::string examples;
  for (const ReceiverMesh& mesh : mesher.meshes()) {
    if (mesh.faceCount() <= 1) continue;
    EXPECT_TRUE(mesh.isValid()) << "polygon " << mesh.polygonId();
    const auto report = test::checkCompleteness(mesh, reference, 1, 3, 1);
    faces += report.faces;
    inconsistent += report.inconsistentFaces;
    for (const std::string& e : report.examples) examples += e + "\n";
  }
  EXPECT_GT(faces, 800);
  EXPECT_EQ(inconsistent, 0) << examples;
}

// Issue 3's value check on the default scene: every mesh vertex's exact
// value (from its face's backprojection) equals the reference path to 1e-9
// of the scene's maximum (1e-6 on EEE chords, whose vertices lie on the conic
// up to the chord tolerance; a face's limit on contact edges, where the
// irradiance jumps), and so does every face's backprojection at its point.
TEST(DiscontinuityMesher, DefaultSceneVertexValuesEqualTheReference) {
  const Scene scene = loadDataScene("office-145.scene.json");
  const ShadowSolution solution(scene, scene.frame(0));
  const test::ReferenceComparison c =
      test::expectIrradianceMatchesReference(scene, solution, test::ReferenceTolerances{}, "office-145 frame 0");
  EXPECT_GT(c.corners, 5000);
  EXPECT_EQ(c.failures, 0);
  std::printf("office-145 frame 0: %d corners (%d on EEE chords, %d on contact edges, %d singular not compared), "
              "%d faces, worst |mesh - reference| %.2e of the maximum (%.2e on EEE chords)\n",
              c.corners, c.eeeCorners, c.contactCorners, c.singularCorners, c.faces, c.worstDeviation, c.worstOnEee);
}

// Two occluder edges meeting where one of them ends (adjacent edges, or the
// edges of two boxes sharing an edge or touching at a vertex): every line
// from a light edge meeting both passes through that point, so their EEE
// family is that vertex's EV surface, cast from the vertex itself. Such
// families are not cast (each of their lines would hit the faces around the
// point exactly there: on office-145 they were 587 of 996 families and half
// the build); the mesh stays complete (the hard case's reference checks,
// DefaultSceneMeshIsComplete).
TEST(DiscontinuityMesher, NoEeeFamilyOfEdgesMeetingAtAnEnd) {
  const Scene scene = loadDataScene("hard/shared-edge-and-vertex.scene.json");
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  const SceneTopology& topology = mesher.topology();
  auto meetAtAnEnd = [&](int e1, int e2) {
    const TopologyEdge &a = topology.edges()[e1], &b = topology.edges()[e2];
    auto at = [&](int v) { return toFiltered(topology.vertices()[v].position); };
    const FilteredKernel::Segment_3 sa(at(a.v0), at(a.v1)), sb(at(b.v0), at(b.v1));
    return sb.has_on(at(a.v0)) || sb.has_on(at(a.v1)) || sa.has_on(at(b.v0)) || sa.has_on(at(b.v1));
  };
  // The scene is the case: edges of different objects meet at an end.
  int touching = 0;
  for (int e1 = 0; e1 < topology.edgeCount(); ++e1)
    for (int e2 = e1 + 1; e2 < topology.edgeCount(); ++e2)
      touching += topology.edges()[e1].object != topology.edges()[e2].object && meetAtAnEnd(e1, e2);
  EXPECT_GT(touching, 0);
  int eee = 0;
  for (const DiscontinuitySurface& surface : mesher.surfaces()) {
    const auto& edges = surface.generators.edges;
    // (Face-plane events, also of this type, name their face's edges.)
    if (surface.removed || surface.type != EventType::EeeLightEdge || edges.size() != 2) continue;
    ++eee;
    EXPECT_FALSE(meetAtAnEnd(edges[0], edges[1])) << "EEE surface " << surface.id << " of edges " << edges[0] << " and " << edges[1];
  }
  EXPECT_GT(eee, 0);
}

// Truncated casts (MesherOptions::firstCastReach): a static frame's pencils
// are first cast against the blockers near their generators and again wider
// while what their lines reach leaves those. A first reach of 1/16 and a
// tiny one (most casts widened, some several times) give the same mesh and
// irradiance as every blocker to the scene's end, on a cluttered floor (boxes
// on the floor, stacked, floating; lines that run past the floor's edge) and
// on the hard case whose receiver's plane cuts the light (fans from a light
// vertex over an edge that ends close to it). Accepting a cast whose frontier
// leaves its blockers, or whose lines meet nothing inside them, loses pieces
// there: the edges differ.
void expectTruncationChangesNothing(const Scene& scene, const std::string& name, bool cluttered) {
  const FrameGeometry frame = scene.frame(0);
  auto solve = [&](double firstCastReach) {
    MesherOptions options;
    options.firstCastReach = firstCastReach;
    return std::make_unique<ShadowSolution>(scene, frame, options);
  };
  const auto everything = solve(0.0);
  EXPECT_FALSE(everything->mesher().stats().incrementalStructures) << name;
  EXPECT_EQ(everything->mesher().stats().castsShort, 0) << name;
  EXPECT_EQ(everything->mesher().stats().castsWidened, 0) << name;
  EXPECT_EQ(MesherOptions{}.firstCastReach, 0.0);  // off by default: it did not pay on the clutter scenes
  for (const double first : {1.0 / 16.0, 0.002}) {
    const auto truncated = solve(first);
    const std::string what = name + ", first reach " + std::to_string(first);
    const MesherStats& stats = truncated->mesher().stats();
    EXPECT_GT(stats.castsShort + stats.castsWidened, 0) << what;
    if (cluttered) {
      EXPECT_GT(stats.castsShort, 0) << what;
      if (first < 0.01) {
        EXPECT_GT(stats.castsWidened, stats.castsShort) << what;
      }
    }
    EXPECT_EQ(stats.surfacesCast, everything->mesher().stats().surfacesCast) << what;
    const auto& a = truncated->mesher().meshes();
    const auto& e = everything->mesher().meshes();
    ASSERT_EQ(a.size(), e.size());
    for (std::size_t r = 0; r < a.size(); ++r) {
      EXPECT_TRUE(a[r].isValid()) << what;
      test::expectSameEdges(a[r], e[r], what + ", receiver " + std::to_string(r));
    }
    test::expectSameIrradiance(*truncated, *everything, [](int) { return true; }, what);
  }
}

TEST(DiscontinuityMesher, TruncatedCastsGiveTheSameMesh) {
  std::mt19937 random(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SceneBuilder b;
  b.light(test::horizontalRect(-0.3, -0.25, 0.3, 0.25, 2.0, false), 80.0);
  b.object({test::horizontalRect(-1.5, -1.5, 1.5, 1.5, 0.0, true)});
  for (int i = 0; i < 7; ++i) {
    const Vec3 lo{-1.0 + 2.0 * unit(random), -1.0 + 2.0 * unit(random), i < 4 ? 0.0 : 0.2 + 0.8 * unit(random)};
    const Vec3 size{0.1 + 0.25 * unit(random), 0.1 + 0.25 * unit(random), 0.1 + 0.2 * unit(random)};
    b.object(test::boxFaces(lo, lo + size));
    if (i == 1) b.object(test::boxFaces(lo + Vec3{0.02, 0.02, size.z}, lo + Vec3{0.08, 0.09, size.z + 0.1}));  // stacked
  }
  expectTruncationChangesNothing(b.build(), "clutter", true);
  expectTruncationChangesNothing(loadDataScene("hard/light-below-horizon.scene.json"), "light below horizon", false);
}

}  // namespace
}  // namespace penumbra
