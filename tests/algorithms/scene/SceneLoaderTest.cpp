// Loading good scenes: files, mesh paths resolved against the scene file,
// the members read, and warnings for members the contract does not name.

#include "SceneTestSupport.h"

namespace penumbra::testing {
namespace {

bool hasWarningWith(const std::vector<std::string>& warnings, const std::string& fragment) {
  for (const std::string& w : warnings)
    if (w.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(SceneLoader, LoadsAFileAndResolvesItsMeshBesideIt) {
  const std::string path = kScenesDir + "/mesh-object.scene.json";
  std::string meshAsked;
  const MeshFileReader reader = [&](const std::string& meshPath, std::vector<std::string>& warnings) {
    meshAsked = meshPath;
    warnings.push_back(meshPath + ": 2 vertex cells ignored");
    return std::vector<std::vector<Vec3>>{{{0, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}}};
  };
  const SceneLoadResult result = loadScene(path, reader);
  EXPECT_EQ(meshAsked, kScenesDir + "/meshes/triangle.obj");
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0], meshAsked + ": 2 vertex cells ignored");

  const Scene& scene = result.scene;
  EXPECT_EQ(scene.filePath, path);
  EXPECT_EQ(scene.name, "mesh-object");
  EXPECT_NE(scene.description.find("loader tests"), std::string::npos);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].name, "panel");
  EXPECT_EQ(scene.lights[0].radiance, 10.0);
  EXPECT_EQ(scene.lights[0].polygon[2], Vec3(1, 1, 3));
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[1].name, "desk");
  EXPECT_EQ(scene.objects[1].meshPath, "meshes/triangle.obj");
  EXPECT_EQ(scene.objects[1].transform.translate, Vec3(1, 1, 0));
  EXPECT_FALSE(scene.objects[1].dynamic);
  EXPECT_EQ(scene.frame(0).polygons[1].vertices[0], Vec3(1, 1, 0.5));
}

TEST(SceneLoader, CleanSceneHasNoWarnings) {
  EXPECT_TRUE(parseScene(sceneJson(kPanel, kFloor), kBadPath, noMeshReader()).warnings.empty());
}

TEST(SceneLoader, ReadsTransformAndPoseMembers) {
  const std::string json = boxWith(R"("transform": {"scale": [1, 2, 3], "pivot": [0, 0, 0],
        "rotate": {"axis": [0, 1, 0], "degrees": 45, "pivot": [1, 1, 1]}, "translate": [4, 5, 6]},
      "dynamic": true, "poses": [{"scale": 2}, {}])");
  const SceneObject box = parseScene(json, kBadPath, noMeshReader()).scene.objects[1];
  EXPECT_EQ(box.transform.scale, Vec3(1, 2, 3));
  EXPECT_EQ(box.transform.pivot, Vec3(0, 0, 0));
  EXPECT_EQ(box.transform.rotationAxis, Vec3(0, 1, 0));
  EXPECT_EQ(box.transform.rotationDegrees, 45.0);
  EXPECT_EQ(box.transform.rotationPivot, Vec3(1, 1, 1));
  EXPECT_EQ(box.transform.translate, Vec3(4, 5, 6));
  EXPECT_TRUE(box.dynamic);
  ASSERT_EQ(box.poses.size(), 2u);
  EXPECT_EQ(box.poses[0].scale, Vec3(2, 2, 2));
  EXPECT_FALSE(box.poses[0].pivot.has_value());
  EXPECT_TRUE(box.poses[1].isIdentity());
}

TEST(SceneLoader, WarnsAboutEveryUnknownMember) {
  const std::string json = R"({"format": "penumbra-scene/1", "author": "x",
    "lights": [{"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3]], "radiance": 1, "colour": "red"}],
    "objects": [{"name": "box", "polygons": [[[0,0,0],[1,0,0],[0,1,0]]], "material": "oak",
                 "transform": {"sclae": 2},
                 "dynamic": true, "poses": [{"rotate": {"axis": [0,0,1], "degrees": 5, "angle": 5}, "shear": 1}]}]})";
  const SceneLoadResult result = parseScene(json, kBadPath, noMeshReader());
  EXPECT_EQ(result.warnings.size(), 6u);
  EXPECT_TRUE(hasWarningWith(result.warnings, "unknown member 'author' of the scene"));
  EXPECT_TRUE(hasWarningWith(result.warnings, "light 'panel' (light 0): unknown member 'colour'"));
  EXPECT_TRUE(hasWarningWith(result.warnings, "object 'box': unknown member 'material'"));
  EXPECT_TRUE(hasWarningWith(result.warnings, "object 'box' transform: unknown member 'sclae'"));
  EXPECT_TRUE(hasWarningWith(result.warnings, "object 'box' pose 0: unknown member 'shear'"));
  EXPECT_TRUE(hasWarningWith(result.warnings, "object 'box' pose 0: unknown member 'angle' of 'rotate'"));
  for (const std::string& w : result.warnings) {
    EXPECT_EQ(w.rfind(kBadPath + ": ", 0), 0u) << w;
    EXPECT_EQ(w.find("warning:"), std::string::npos) << w;
  }
}

TEST(SceneLoader, WarnsAboutDuplicateMembers) {
  const std::string json = R"({"format": "penumbra-scene/1", "lights": [)" + kPanel +
                           R"(], "objects": [{"name": "a", "name": "b", "polygons": [[[0,0,0],[1,0,0],[0,1,0]]]}]})";
  const SceneLoadResult result = parseScene(json, kBadPath, noMeshReader());
  EXPECT_TRUE(hasWarningWith(result.warnings, "duplicate member 'name'"));
  EXPECT_EQ(result.scene.objects[0].name, "b");
}

TEST(SceneLoader, WarnsAboutAnObjectWithoutPolygons) {
  const SceneLoadResult result =
      parseScene(sceneJson(kPanel, kFloor + R"(, {"name": "empty", "polygons": []})"), kBadPath, noMeshReader());
  EXPECT_TRUE(hasWarningWith(result.warnings, "object 'empty': has no polygons"));
  EXPECT_EQ(result.scene.polygonCount(), 1);
}

TEST(SceneLoader, NearlyPlanarLightIsProjectedOntoItsPlane) {
  // Vertex 2 is h = 4e-9 high: within the tolerance, so flattened. The
  // Newell normal is (-h, -h, 2) up to length, so vertices 0 and 2 lie h/4
  // above the plane and vertices 1 and 3 h/4 below it.
  const std::string json = sceneJson(
      R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3.000000004],[0,1,3]], "radiance": 1})", kFloor);
  const Light light = parseScene(json, kBadPath, noMeshReader()).scene.lights[0];
  ASSERT_EQ(light.polygon.size(), 4u);
  EXPECT_NEAR(light.polygon[0].z, 3 - 1e-9, 1e-15);
  EXPECT_NEAR(light.polygon[1].z, 3 + 1e-9, 1e-15);
  EXPECT_NEAR(light.polygon[2].z, 3 + 3e-9, 1e-15);
  EXPECT_NEAR(light.polygon[3].z, 3 + 1e-9, 1e-15);
}

TEST(SceneLoader, AcceptsStraightCollinearVerticesInAnOccluder) {
  // Simple though not strictly convex: only lights must be strictly convex.
  EXPECT_NO_THROW(parseScene(boxWithPolygon("[[0,0,1],[0.5,0,1],[1,0,1],[1,1,1],[0,1,1]]"), kBadPath,
                             noMeshReader()));
}

TEST(SceneLoader, AcceptsANonConvexOccluderAndAConvexLightSeenFromBelow) {
  // An L-shaped occluder; a light wound clockwise seen from above (it shines down).
  const std::string json = sceneJson(
      R"({"name": "down", "polygon": [[0,0,3],[0,1,3],[1,1,3],[1,0,3]], "radiance": 5})",
      kFloor + R"(, {"name": "ell", "polygons": [[[0,0,1],[2,0,1],[2,1,1],[1,1,1],[1,2,1],[0,2,1]]]})");
  EXPECT_NO_THROW(parseScene(json, kBadPath, noMeshReader()));
}

}  // namespace
}  // namespace penumbra::testing
