// The scene analysis (issue 9): its answers on a scene where each case is
// known, and every skip it allows giving the result of not skipping (the same
// mesh edges on every receiver a light sees, the same irradiance everywhere),
// on small known scenes, random scenes and the default scene; the options that
// ask for less; no incremental structures for a static frame.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "MeshComparison.h"
#include "SceneBuilders.h"
#include "analysis/SceneAnalysis.h"
#include "irradiance/ReferenceIrradiance.h"
#include "meshing/ShadowSolution.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra {
namespace {

using test::SceneBuilder;

Scene loadInline(const std::string& path) {
  return loadScene(path,
                   [](const std::string& file, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
                     throw SceneError(file + ": inline scenes only");
                   })
      .scene;
}

/// Light above a floor with a box on struts (hanging), a quad above the light,
/// a quad off to the side whose shadow falls past the floor, a down-facing quad.
Scene everyCase() {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});                 // 0: floor, shadowed
  b.object(test::boxFaces({-0.3, -0.3, 0.5}, {0.3, 0.3, 0.9}));             // 1..6
  b.object({test::horizontalRect(-0.2, -0.2, 0.2, 0.2, 2.5, true)});        // 7: behind the light
  b.object({test::horizontalRect(3.0, -0.1, 3.2, 0.1, 0.5, true)});         // 8: shadow past the floor
  b.object({test::horizontalRect(1.0, 1.0, 1.4, 1.4, 1.0, false)});         // 9: faces away
  return b.build();
}

TEST(SceneAnalysis, KnowsEachCaseOfTheHandMadeScene) {
  const Scene scene = everyCase();
  const FrameGeometry frame = scene.frame(0);
  const SceneAnalysis analysis(scene, frame, {});
  EXPECT_EQ(analysis.lighting(0, 0), ReceiverLighting::Shadowed);
  for (int id = 1; id <= 6; ++id) {
    const double nz = frame.polygons[id].normal.z;
    // The bottom faces away, the sides at y = ±0.3 see the light edge-on (it
    // spans y ∈ [-0.3, 0.3]); the top and the sides at x = ±0.3 see it over nothing.
    const bool unseen = nz < -0.5 || std::fabs(frame.polygons[id].normal.y) > 0.5;
    EXPECT_EQ(analysis.lighting(0, id), unseen ? ReceiverLighting::Unseen : ReceiverLighting::Unoccluded) << id;
    EXPECT_TRUE(analysis.casts(0, id)) << id;  // the floor is in their shadow
  }
  EXPECT_EQ(analysis.lighting(0, 7), ReceiverLighting::Unseen);
  EXPECT_EQ(analysis.lighting(0, 8), ReceiverLighting::Unoccluded);
  EXPECT_EQ(analysis.lighting(0, 9), ReceiverLighting::Unseen);
  EXPECT_FALSE(analysis.casts(0, 8));  // nothing asked for lies beyond it
  EXPECT_FALSE(analysis.casts(0, 0));  // the floor shadows nothing
  EXPECT_TRUE(analysis.casts(0, 9));   // faces away, but shadows the floor
  const LightAnalysisCounts& c = analysis.counts(0);
  EXPECT_EQ(c.unseenReceivers, 5);
  EXPECT_EQ(c.unoccludedReceivers, 4);
  EXPECT_EQ(c.shadowedReceivers, 1);
  EXPECT_EQ(c.polygonsBehindLight, 1);
  EXPECT_EQ(c.castingPolygons, 7);
  EXPECT_EQ(c.silentPolygons, 2);
  // Asking only for the box's top: the floor's occluders no longer cast.
  int top = -1;
  for (int id = 1; id <= 6; ++id)
    if (frame.polygons[id].normal.z > 0.5) top = id;
  SceneAnalysisRequest onlyTop;
  onlyTop.receivers = {top};
  const SceneAnalysis small(scene, frame, onlyTop);
  EXPECT_EQ(small.lighting(0, 0), ReceiverLighting::NotAsked);
  EXPECT_EQ(small.counts(0).castingPolygons, 0);
  // Moving receivers (incremental structures kept): every polygon casts.
  SceneAnalysisRequest moving;
  moving.silentOccluders = false;
  EXPECT_TRUE(SceneAnalysis(scene, frame, moving).casts(0, 8));
}

MesherOptions withAnalysis(bool on) {
  MesherOptions options;
  options.sceneAnalysis = on;
  return options;
}

/// Skips on against skips off: the same edges on every receiver some light
/// sees (unseen ones: the boundary only when skipping), the same irradiance.
MesherStats expectSkipsChangeNothing(const Scene& scene, const std::string& what) {
  const FrameGeometry frame = scene.frame(0);
  const ShadowSolution skipping(scene, frame, withAnalysis(true));
  const ShadowSolution everything(scene, frame, withAnalysis(false));
  const SceneAnalysis& analysis = skipping.mesher().analysis();
  const auto& a = skipping.mesher().meshes();
  const auto& b = everything.mesher().meshes();
  if (a.size() != b.size()) {
    ADD_FAILURE() << what << ": receiver counts differ";
    return {};
  }
  for (std::size_t r = 0; r < a.size(); ++r) {
    const std::string where = what + ", receiver " + std::to_string(r);
    EXPECT_TRUE(a[r].isValid()) << where;
    if (analysis.seenByAnyLight(static_cast<int>(r))) {
      test::expectSameEdges(a[r], b[r], where);
    } else {
      EXPECT_TRUE(test::boundaryOnly(a[r])) << where;
      for (const MeshEdge& edge : b[r].edges())  // no light made an edge there
        for (const EdgeSource& s : edge.sources)
          EXPECT_TRUE(s.type == EventType::PolygonBoundary || s.type == EventType::Contact ||
                      s.type == EventType::EvLightEdge && s.surfaceId >= 0 &&
                          everything.mesher().surfaces()[s.surfaceId].receiverPlane == static_cast<int>(r))
              << where;
    }
  }
  test::expectSameIrradiance(skipping, everything, [&](int r) { return analysis.seenByAnyLight(r); }, what);
  // Unseen receivers: zero in the skipping solution and in the reference.
  const ReferenceIrradiance reference(scene, frame);
  for (const SolvedFace& face : skipping.faces()) {
    if (analysis.seenByAnyLight(face.polygonId)) continue;
    const ReceiverMesh& mesh = skipping.mesher().mesh(face.polygonId);
    for (const MeshFace& f : mesh.faces())
      if (f.faceId == face.faceId) {
        const Vec3 p = toVec3(mesh.chart().lift(f.interiorPoint));
        EXPECT_EQ(skipping.faceIrradiance(face, p), 0.0) << what;
        EXPECT_EQ(reference.irradiance(p, face.polygonId), 0.0) << what;
      }
  }
  return skipping.mesher().stats();
}

TEST(SceneAnalysis, SkipsChangeNothingOnTheHandMadeScene) { expectSkipsChangeNothing(everyCase(), "every case"); }

TEST(SceneAnalysis, SkipsChangeNothingOnTheKnownScenes) {
  for (const char* name : {"known/full-block.scene.json", "known/half-occluder.scene.json",
                           "known/tilted-receiver.scene.json", "known/unoccluded-square.scene.json"})
    expectSkipsChangeNothing(loadInline(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/" + name), name);
}

/// A floor, one or two lights, a few boxes and loose quads at random, some
/// facing away, some behind a light or beyond the floor.
Scene randomScene(std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.2 + 0.3 * unit(random), 0.3, 2.0, false), 50.0);
  if (unit(random) < 0.5) {  // a tilted second light
    const double z = 1.6 + 0.3 * unit(random);
    b.light({{1.2, 0.8, z}, {1.2, 1.2, z}, {1.5, 1.2, z + 0.2}, {1.5, 0.8, z + 0.2}}, 30.0);
  }
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  const int boxes = 2 + static_cast<int>(3 * unit(random));
  for (int i = 0; i < boxes; ++i) {
    const Vec3 lo{-1.5 + 3 * unit(random), -1.5 + 3 * unit(random), 1.2 * unit(random)};
    const Vec3 size{0.1 + 0.4 * unit(random), 0.1 + 0.4 * unit(random), 0.1 + 0.3 * unit(random)};
    b.object(test::boxFaces(lo, lo + size));
  }
  for (int i = 0; i < 3; ++i) {
    const double x = -2.5 + 5 * unit(random), y = -2.5 + 5 * unit(random), z = 0.3 + 2.4 * unit(random);
    b.object({test::horizontalRect(x, y, x + 0.3, y + 0.2, z, unit(random) < 0.5)});
  }
  return b.build();
}

// EEE with three occluder edges (type 5): three bars whose images cross, the
// lowest turned (a static, shorter copy of IncrementalUpdateTest's scene), plus a bar
// off to the side whose shadow falls past the floor (it casts nothing).
TEST(SceneAnalysis, SkipsChangeNothingWithThreeOccluderEdgeEvents) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 2.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({-0.7, -0.04, 1.2}, {0.7, 0.04, 1.25}));
  b.object(test::boxFaces({-0.04, -0.7, 0.8}, {0.04, 0.7, 0.85}));
  b.object(test::boxFaces({-0.7, -0.04, 0.4}, {0.7, 0.04, 0.45}));
  b.object(test::boxFaces({3.0, -0.04, 1.0}, {3.5, 0.04, 1.05}));
  Scene scene = b.build();
  RigidScaleTransform turned;
  turned.rotationDegrees = 35;
  turned.translate = {0.05, 0.1, 0};
  scene.objects[3].transform = turned;
  scene.size = scene.computeSize();
  const MesherStats stats = expectSkipsChangeNothing(scene, "three bars");
  EXPECT_GT(stats.surfacesByType[static_cast<int>(EventType::EeeOccluders)], 0);
  EXPECT_GT(stats.skips.featuresOfSilentPolygons, 0);
}

TEST(SceneAnalysis, SkipsChangeNothingOnRandomScenes) {
  std::mt19937 random(9);
  for (int k = 0; k < 4; ++k) expectSkipsChangeNothing(randomScene(random), "random scene " + std::to_string(k));
}

// The default scene's frame 0, its box held still (a static frame: every skip
// applies, silent occluders included): the mesh with and without skips on
// every polygon. Meshes alone: two full casts take most of this test's tens
// of seconds; the backprojections then agree by construction (same faces,
// same seed points) except on unseen receivers, whose zero is checked
// against the reference at their corners.
TEST(SceneAnalysis, SkipsChangeNothingOnTheDefaultSceneMesh) {
  const Scene scene = loadInline(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/office-145.scene.json").heldAt(0);
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher skipping(scene, frame, withAnalysis(true));
  skipping.build();
  DiscontinuityMesher everything(scene, frame, withAnalysis(false));
  everything.build();
  const SceneAnalysis& analysis = skipping.analysis();
  const ReferenceIrradiance reference(scene, frame);
  int unseen = 0;
  for (std::size_t r = 0; r < skipping.meshes().size(); ++r) {
    const std::string where = "office-145 receiver " + std::to_string(r);
    if (analysis.seenByAnyLight(static_cast<int>(r))) {
      test::expectSameEdges(skipping.meshes()[r], everything.meshes()[r], where);
      continue;
    }
    ++unseen;
    EXPECT_TRUE(test::boundaryOnly(skipping.meshes()[r])) << where;
    for (const Vec3& v : frame.polygons[r].vertices) EXPECT_EQ(reference.irradiance(v, static_cast<int>(r)), 0.0) << where;
  }
  EXPECT_GT(unseen, 0);  // the ceiling and every down-facing polygon at least
  EXPECT_GT(skipping.stats().skips.featuresOfSilentPolygons, 0);
  EXPECT_LT(skipping.stats().surfacesCast, everything.stats().surfacesCast);
}

TEST(MesherOptions, ReceiverSubsetMeshesThoseReceiversAsTheFullBuildDoes) {
  std::mt19937 random(4);
  const Scene scene = randomScene(random);
  const FrameGeometry frame = scene.frame(0);
  MesherOptions some;
  some.receivers = {0, 3};
  const ShadowSolution part(scene, frame, some);
  const ShadowSolution whole(scene, frame);
  for (std::size_t r = 0; r < frame.polygons.size(); ++r) {
    if (r == 0 || r == 3) test::expectSameEdges(part.mesher().meshes()[r], whole.mesher().meshes()[r], "asked");
    else EXPECT_TRUE(test::boundaryOnly(part.mesher().meshes()[r])) << r;
  }
  test::expectSameIrradiance(part, whole, [](int r) { return r == 0 || r == 3; }, "receiver subset");
  for (const SolvedFace& face : part.faces())
    if (face.polygonId != 0 && face.polygonId != 3)
      for (const VisibleRegion& aspect : face.aspects) EXPECT_EQ(aspect.irradiance, 0.0);
  EXPECT_GT(part.mesher().stats().skips.piecesOnReceiversNotAsked + part.mesher().stats().skips.featuresOfSilentPolygons, 0);
}

// A polygon that shadows no asked-for receiver casts nothing, but the lines
// through a corner of it can bound an EEE family of edges that do: on
// clutter-1000's floor (session 26) a chair leg's top corner, hidden under
// its seat, is where the family of a light edge with the chair leg's and a
// table leg's vertical edges was found, and asked for the floor alone the
// mesh lacked it.
TEST(MesherOptions, FloorAloneHasTheEeeFamiliesFoundAtSilentCorners) {
  const Scene scene = loadInline(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/hard/clutter-1000-legs.scene.json");
  const FrameGeometry frame = scene.frame(0);
  MesherOptions floorOnly;
  floorOnly.receivers = {0};
  DiscontinuityMesher part(scene, frame, floorOnly);
  part.build();
  DiscontinuityMesher whole(scene, frame);
  whole.build();
  test::expectSameEdges(part.meshes()[0], whole.meshes()[0], "clutter-1000-legs floor");
  EXPECT_GT(part.stats().skips.featuresOfSilentPolygons, 0);
}

TEST(MesherOptions, LightSubsetGivesThatLightsShadowsOnly) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0);
  b.light(test::horizontalRect(1.0, 0.8, 1.5, 1.2, 1.8, false), 30.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({0.3, -0.6, 0.0}, {0.9, 0.1, 0.5}));
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  MesherOptions second;
  second.lights = {1};
  const ShadowSolution solution(scene, frame, second);
  for (const ReceiverMesh& mesh : solution.mesher().meshes())
    for (const MeshEdge& edge : mesh.edges())
      for (const EdgeSource& s : edge.sources) EXPECT_TRUE(s.lightId == 1 || s.lightId < 0);
  // Each face's value is light 1's alone, exactly as the reference gives it.
  const ReferenceIrradiance reference(scene, frame);
  for (const SolvedFace& face : solution.faces()) {
    const ReceiverMesh& mesh = solution.mesher().mesh(face.polygonId);
    for (const MeshFace& f : mesh.faces())
      if (f.faceId == face.faceId) {
        const Vec3 p = toVec3(mesh.chart().lift(f.interiorPoint));
        EXPECT_NEAR(solution.faceIrradiance(face, p), reference.visibleRegion(p, face.polygonId, 1).irradiance, 1e-9 * 30);
      }
  }
  EXPECT_EQ(solution.mesher().stats().skips.lightsNotAsked, 1);
}

TEST(MesherOptions, BoundariesOnlyPreviewHasOnlyBoundaryEventsOnTheCompleteMeshsEdges) {
  std::mt19937 random(11);
  const Scene scene = randomScene(random);
  const FrameGeometry frame = scene.frame(0);
  MesherOptions preview;
  preview.boundariesOnly = true;
  DiscontinuityMesher quick(scene, frame, preview);
  quick.build();
  DiscontinuityMesher complete(scene, frame);
  complete.build();
  EXPECT_LT(quick.stats().surfacesCast, complete.stats().surfacesCast);
  EXPECT_GT(quick.stats().skips.evNotExtremal, 0);
  for (std::size_t r = 0; r < frame.polygons.size(); ++r) {
    const ReceiverMesh& mesh = quick.meshes()[r];
    for (const MeshEdge& edge : mesh.edges()) {
      for (const EdgeSource& s : edge.sources)
        EXPECT_TRUE(s.type == EventType::PolygonBoundary || s.type == EventType::EvLightVertex ||
                    s.type == EventType::EvLightEdge || s.type == EventType::Contact);
      // Each preview edge lies on the complete mesh's edges (its midpoint on one, exactly).
      const ExactPoint2 mid = CGAL::midpoint(edge.a, edge.b);
      bool onComplete = false;
      for (const MeshEdge& other : complete.meshes()[r].edges())
        onComplete = onComplete || ExactSegment2(other.a, other.b).has_on(mid);
      EXPECT_TRUE(onComplete) << "receiver " << r;
    }
  }
}

TEST(MesherOptions, StaticFrameBuildsNoIncrementalStructuresUnlessAskedFor) {
  const Scene scene = everyCase();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher plain(scene, frame);
  plain.build();
  EXPECT_FALSE(plain.stats().incrementalStructures);
  EXPECT_EQ(plain.stats().intersectionListBytes, 0u);
  EXPECT_EQ(plain.stats().voxelSurfaceListBytes, 0u);
  for (const DiscontinuitySurface& s : plain.surfaces()) EXPECT_FALSE(s.pieces.empty());  // hidden ones not kept
  MesherOptions editing;
  editing.keepForEditing = true;
  DiscontinuityMesher kept(scene, frame, editing);
  kept.build();
  EXPECT_TRUE(kept.stats().incrementalStructures);
  EXPECT_GT(kept.stats().intersectionListBytes, 0u);
  EXPECT_GT(kept.stats().voxelSurfaceListBytes, 0u);
  for (std::size_t r = 0; r < frame.polygons.size(); ++r)
    test::expectSameEdges(plain.meshes()[r], kept.meshes()[r], "kept or not");
  // The same pose costs nothing; a moved one is rebuilt from scratch, saying why.
  EXPECT_TRUE(plain.update(frame).incremental);
  FrameGeometry moved = frame;
  for (Vec3& v : moved.polygons[8].vertices) v.z += 0.1;
  moved.polygons[8].centroid.z += 0.1;
  moved.polygons[8].bounds.lo.z += 0.1;
  moved.polygons[8].bounds.hi.z += 0.1;
  const UpdateReport report = plain.update(moved);
  EXPECT_FALSE(report.incremental);
  EXPECT_NE(report.reason.find("no incremental structures"), std::string::npos) << report.reason;
}

// Per-frame locality: a box moving behind light 1's plane (light 1 hangs
// below it, facing down) touches light 0 only; the update equals a full build.
// An update analyses again only the receivers a motion can change (moved,
// or whose box with the light a moved polygon's old or new box meets): the
// answers equal a fresh analysis of the frame, and some of them change.
TEST(SceneAnalysis, AnalysisAfterAMotionEqualsAFreshOne) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> step(-0.8, 0.8);
  int changed = 0;
  for (int k = 0; k < 4; ++k) {
    Scene scene = randomScene(random);
    scene.objects[1].dynamic = true;
    std::vector<RigidScaleTransform> poses(6);
    for (std::size_t i = 1; i < poses.size(); ++i)
      poses[i].translate = poses[i - 1].translate + Vec3{step(random), step(random), 0.25 * step(random)};
    scene.objects[1].poses = poses;
    scene.size = scene.computeSize();
    SceneAnalysisRequest request;
    request.silentOccluders = false;  // as with incremental structures
    SceneAnalysis previous(scene, scene.frame(0), request);
    for (int f = 1; f < static_cast<int>(poses.size()); ++f) {
      const SceneAnalysis fresh(scene, scene.frame(f), request);
      const SceneAnalysis after(scene, scene.frame(f), request, previous, scene.frame(f - 1));
      const std::string what = "scene " + std::to_string(k) + " frame " + std::to_string(f);
      for (int l = 0; l < fresh.lightCount(); ++l) {
        for (const ScenePolygon& p : scene.frame(f).polygons) {
          ASSERT_EQ(after.lighting(l, p.id), fresh.lighting(l, p.id)) << what << " light " << l << " polygon " << p.id;
          ASSERT_EQ(after.casts(l, p.id), fresh.casts(l, p.id)) << what;
          changed += fresh.lighting(l, p.id) != previous.lighting(l, p.id);
        }
        EXPECT_EQ(after.counts(l).shadowedReceivers, fresh.counts(l).shadowedReceivers) << what;
        EXPECT_EQ(after.counts(l).unoccludedReceivers, fresh.counts(l).unoccludedReceivers) << what;
        EXPECT_EQ(after.counts(l).unseenReceivers, fresh.counts(l).unseenReceivers) << what;
        EXPECT_EQ(after.counts(l).polygonsBehindLight, fresh.counts(l).polygonsBehindLight) << what;
      }
      previous = after;
    }
  }
  EXPECT_GT(changed, 0);  // the motions change some answers
}

TEST(SceneAnalysis, MotionOutOfALightsViewCostsThatLightNothing) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0);
  b.light(test::horizontalRect(1.0, 0.8, 1.4, 1.2, 0.8, false), 30.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({0.3, -0.6, 0.0}, {0.9, 0.1, 0.5}));
  b.object(test::boxFaces({-0.25, -0.2, 0.9}, {0.15, 0.2, 1.1}));
  Scene scene = b.build();
  scene.objects[2].dynamic = true;
  RigidScaleTransform still, nudged;
  nudged.translate = {0.1, 0.05, 0.02};
  scene.objects[2].poses = {still, nudged, nudged};
  scene.size = scene.computeSize();
  ShadowSolution solution(scene, scene.frame(0));
  EXPECT_TRUE(solution.mesher().stats().incrementalStructures);  // a dynamic object: kept
  const UpdateReport& report = solution.update(scene.frame(1));
  ASSERT_TRUE(report.incremental) << report.reason;
  ASSERT_EQ(report.volumeKind.size(), 2u);
  EXPECT_EQ(report.volumeKind[1], "none");
  for (const MotionVolume& v : report.motionVolumes) EXPECT_EQ(v.lightId, 0);
  const ShadowSolution full(scene, scene.frame(1));
  for (std::size_t r = 0; r < full.mesher().meshes().size(); ++r)
    test::expectSameEdges(solution.mesher().meshes()[r], full.mesher().meshes()[r], "after the move");
  test::expectSameIrradiance(solution, full, [](int) { return true; }, "after the move");
  // Equal poses: nothing at all.
  const UpdateReport& again = solution.update(scene.frame(2));
  EXPECT_TRUE(again.incremental);
  EXPECT_TRUE(again.movedObjects.empty());
  EXPECT_EQ(again.facesReevaluated, 0);
  EXPECT_EQ(again.segmentsInserted, 0);
}

}  // namespace
}  // namespace penumbra
