// Scene::frame and the scene-wide numbers: polygon numbering, frame count,
// the last pose kept, pose pivots after the transform, the scene size, and
// the projection of each polygon onto its plane.

#include <cmath>

#include "SceneTestSupport.h"
#include "scene/PolygonPlane.h"

namespace penumbra::testing {
namespace {

Scene parse(const std::string& json, const MeshFileReader& reader = noMeshReader(),
            const std::string& path = kBadPath) {
  return parseScene(json, path, reader).scene;
}

TEST(SceneFrame, PolygonsAreNumberedInFileOrderAcrossObjectsAndMeshes) {
  const std::string json = sceneJson(
      kPanel, R"({"name": "a", "polygons": [[[0,0,0],[4,0,0],[4,4,0]], [[0,0,0],[4,4,0],[0,4,0]]]},
                 {"name": "desk", "mesh": "meshes/triangle.obj"},
                 {"name": "c", "polygons": [[[0,0,2],[1,0,2],[0,1,2]]]})");
  const Scene scene = parse(json,
                            fixedMeshReader({{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}},
                                             {{1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                                             {{2, 0, 1}, {3, 0, 1}, {2, 1, 1}}}),
                            kScenesDir + "/inline.scene.json");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].firstPolygonId, 0);
  EXPECT_EQ(scene.objects[1].firstPolygonId, 2);
  EXPECT_EQ(scene.objects[2].firstPolygonId, 5);
  EXPECT_EQ(scene.polygonCount(), 6);

  const FrameGeometry frame = scene.frame(0);
  ASSERT_EQ(frame.polygons.size(), 6u);
  const int objectOf[] = {0, 0, 1, 1, 1, 2};
  const int indexOf[] = {0, 1, 0, 1, 2, 0};
  for (int id = 0; id < 6; ++id) {
    EXPECT_EQ(frame.polygons[id].id, id);
    EXPECT_EQ(frame.polygons[id].objectIndex, objectOf[id]);
    EXPECT_EQ(frame.polygons[id].indexInObject, indexOf[id]);
  }
  EXPECT_EQ(frame.polygons[4].vertices, (std::vector<Vec3>{{2, 0, 1}, {3, 0, 1}, {2, 1, 1}}));
}

TEST(SceneFrame, StaticSceneHasOneFrame) {
  EXPECT_EQ(parse(sceneJson(kPanel, kFloor)).frameCount(), 1);
}

TEST(SceneFrame, FrameCountIsTheLongestPoseListAndShorterOnesKeepTheirLastPose) {
  const std::string json = sceneJson(kPanel, kFloor + R"(,
      {"name": "three", "dynamic": true, "polygons": [[[0,0,1],[1,0,1],[0,1,1]]],
       "poses": [{}, {"translate": [1,0,0]}, {"translate": [2,0,0]}]},
      {"name": "five", "dynamic": true, "polygons": [[[0,0,2],[1,0,2],[0,1,2]]],
       "poses": [{}, {}, {}, {}, {"translate": [0,3,0]}]})");
  const Scene scene = parse(json);
  EXPECT_EQ(scene.frameCount(), 5);
  EXPECT_EQ(scene.frame(1).polygons[1].vertices[0], Vec3(1, 0, 1));
  for (int k : {2, 3, 4, 9}) {
    const FrameGeometry frame = scene.frame(k);
    EXPECT_EQ(frame.frame, k);
    EXPECT_EQ(frame.polygons[1].vertices[0], Vec3(2, 0, 1)) << "frame " << k;
    EXPECT_EQ(frame.polygons[2].vertices[0], Vec3(0, k >= 4 ? 3 : 0, 2)) << "frame " << k;
  }
}

TEST(SceneFrame, PosePivotIsTheObjectAfterItsTransform) {
  // After the transform the square spans [10,12]x[0,2] at z = 1, centre
  // (11,1,1): a quarter turn takes (10,0,1) to (12,0,1). A pivot taken
  // before the transform, (1,1,1), would give (2,10,1).
  const std::string json = sceneJson(kPanel, kFloor + R"(,
      {"name": "box", "dynamic": true, "polygons": [[[0,0,1],[2,0,1],[2,2,1],[0,2,1]]],
       "transform": {"translate": [10,0,0]},
       "poses": [{}, {"rotate": {"axis": [0,0,1], "degrees": 90}}]})");
  const Scene scene = parse(json);
  EXPECT_EQ(scene.frame(0).polygons[1].vertices[0], Vec3(10, 0, 1));
  EXPECT_EQ(scene.frame(1).polygons[1].vertices,
            (std::vector<Vec3>{{12, 0, 1}, {12, 2, 1}, {10, 2, 1}, {10, 0, 1}}));
}

TEST(SceneFrame, TransformPivotIsTheWholeObject) {
  // Two unit squares, [0,1] and [3,4] in x: the object's centre is
  // (2, 0.5, 1); doubling about it sends (0,0,1) to (-2,-0.5,1), where a
  // per-polygon pivot would give (-0.5,-0.5,1).
  const std::string json = sceneJson(kPanel, kFloor + R"(,
      {"name": "pair", "transform": {"scale": [2, 2, 1]},
       "polygons": [[[0,0,1],[1,0,1],[1,1,1],[0,1,1]], [[3,0,1],[4,0,1],[4,1,1],[3,1,1]]]})");
  const FrameGeometry frame = parse(json).frame(0);
  EXPECT_EQ(frame.polygons[1].vertices[0], Vec3(-2, -0.5, 1));
  EXPECT_EQ(frame.polygons[2].vertices[2], Vec3(6, 1.5, 1));
}

TEST(SceneFrame, SizeCoversLightsAndEveryPose) {
  // Floor [0,4]², light at z = 3, a triangle posed out to x = 11 at frame 1:
  // the box is [0,11]x[0,4]x[0,3].
  const std::string json = sceneJson(kPanel, kFloor + R"(,
      {"name": "mover", "dynamic": true, "polygons": [[[0,0,1],[1,0,1],[0,1,1]]],
       "poses": [{}, {"translate": [10,0,0]}]})");
  EXPECT_DOUBLE_EQ(parse(json).size, std::sqrt(121.0 + 16.0 + 9.0));
  EXPECT_DOUBLE_EQ(parse(sceneJson(kPanel, kFloor)).size, std::sqrt(41.0));
}

TEST(SceneFrame, ComputeSizeAgreesWithTheLoader) {
  const Scene scene = parse(sceneJson(kPanel, kFloor + R"(, {"name": "up", "polygons": [[[0,0,1],[1,0,1],[0,1,1]]],
                                                           "transform": {"translate": [0,0,9]}})"));
  EXPECT_DOUBLE_EQ(scene.size, std::sqrt(16.0 + 16.0 + 100.0));
  EXPECT_EQ(scene.computeSize(), scene.size);
}

TEST(SceneFrame, NearlyPlanarPolygonIsProjectedOntoItsPlane) {
  // 1e-9 off plane: well inside the tolerance (6.4e-6), so accepted and
  // flattened.
  const std::string json = boxWithPolygon("[[0,0,1],[1,0,1],[1,1,1.000000004],[0,1,1]]");
  const ScenePolygon polygon = parse(json).frame(0).polygons[2];
  const std::vector<Vec3> raw = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1.000000004}, {0, 1, 1}};
  EXPECT_NEAR(norm(polygon.normal), 1.0, 1e-15);
  EXPECT_GT(polygon.normal.z, 0.999);
  const Vec3 mean = (raw[0] + raw[1] + raw[2] + raw[3]) / 4.0;
  EXPECT_NEAR(norm(polygon.centroid - mean), 0.0, 1e-15);
  ASSERT_EQ(polygon.vertices.size(), 4u);
  bool moved = false;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(dot(polygon.vertices[i] - polygon.centroid, polygon.normal), 0.0, 1e-15);
    EXPECT_NEAR(norm(polygon.vertices[i] - raw[i]), 1e-9, 1e-12);  // each moves by h/4
    moved = moved || polygon.vertices[i] != raw[i];
    EXPECT_TRUE(polygon.bounds.lo.x <= polygon.vertices[i].x && polygon.vertices[i].x <= polygon.bounds.hi.x);
    EXPECT_TRUE(polygon.bounds.lo.z <= polygon.vertices[i].z && polygon.vertices[i].z <= polygon.bounds.hi.z);
  }
  EXPECT_TRUE(moved);
}

TEST(SceneFrame, PlanarPolygonsKeepTheirSharedVerticesExactly) {
  // Two quads of a tilted strip share an edge; rounding must not part it.
  const std::string json = sceneJson(kPanel, kFloor + R"(,
      {"name": "strip", "transform": {"rotate": {"axis": [1, 2, 3], "degrees": 17}},
       "polygons": [[[0,0,1],[1,0,1],[1,1,1],[0,1,1]], [[1,0,1],[2,0,1],[2,1,1],[1,1,1]]]})");
  const FrameGeometry frame = parse(json).frame(0);
  EXPECT_EQ(frame.polygons[1].vertices[1], frame.polygons[2].vertices[0]);
  EXPECT_EQ(frame.polygons[1].vertices[2], frame.polygons[2].vertices[3]);
}

TEST(SceneFrame, NormalFollowsTheRightHandRule) {
  const FrameGeometry frame =
      parse(sceneJson(kPanel, R"({"name": "down", "polygons": [[[0,0,1],[0,1,1],[1,1,1],[1,0,1]]]})")).frame(0);
  EXPECT_EQ(frame.polygons[0].normal, Vec3(0, 0, -1));
  EXPECT_EQ(frame.polygons[0].centroid, Vec3(0.5, 0.5, 1));
}

TEST(SceneFrame, NegativeFrameIsRefused) {
  EXPECT_THROW(parse(sceneJson(kPanel, kFloor)).frame(-1), std::out_of_range);
}

TEST(SceneFrame, PolygonPlaneOfASquare) {
  const PolygonPlane plane = polygonPlane({{0, 0, 2}, {2, 0, 2}, {2, 2, 2}, {0, 2, 2}});
  EXPECT_EQ(plane.normal, Vec3(0, 0, 1));
  EXPECT_EQ(plane.centroid, Vec3(1, 1, 2));
  EXPECT_DOUBLE_EQ(plane.area, 4.0);
}

}  // namespace
}  // namespace penumbra::testing
