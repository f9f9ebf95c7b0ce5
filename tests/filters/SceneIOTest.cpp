// penumbra::vtkMeshFileReader and loadSceneWithVTKMeshes: polygon cells in
// reader order, skipped cells as warnings, SceneError naming the file.

#include "PenumbraSceneIO.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/SceneError.h"

namespace penumbra {
namespace {

const std::string kMeshes = std::string(PENUMBRA_TEST_DATA_DIR) + "/meshes/";

std::vector<std::vector<Vec3>> readMesh(const std::string& name, std::vector<std::string>& warnings) {
  return vtkMeshFileReader()(kMeshes + name, warnings);
}

TEST(SceneIO, ObjPolygonsInFileOrderLinesAndPointsWarned) {
  std::vector<std::string> warnings;
  const auto polygons = readMesh("faces-lines-points.obj", warnings);
  ASSERT_EQ(polygons.size(), 3u);
  EXPECT_EQ(polygons[0].size(), 3u);
  EXPECT_EQ(polygons[1].size(), 4u);
  EXPECT_EQ(polygons[2].size(), 5u);
  EXPECT_EQ(polygons[0][1], Vec3(1, 0, 0));
  EXPECT_EQ(polygons[2][3], Vec3(2.5, 1.5, 0));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], kMeshes + "faces-lines-points.obj: 2 vertex/line cells ignored");
}

TEST(SceneIO, PlyStlVtpPolygons) {
  std::vector<std::string> warnings;
  const auto ply = readMesh("quad-triangle.ply", warnings);
  ASSERT_EQ(ply.size(), 2u);
  EXPECT_EQ(ply[0].size(), 4u);
  EXPECT_EQ(ply[1].size(), 3u);
  EXPECT_EQ(ply[1][2], Vec3(1, 2, 0.5));
  EXPECT_TRUE(warnings.empty());

  const auto stl = readMesh("two-facets.stl", warnings);
  ASSERT_EQ(stl.size(), 2u);
  EXPECT_EQ(stl[1][1], Vec3(1, 1, 0));
  EXPECT_TRUE(warnings.empty());

  // VTP: exact doubles kept; its vertex and line cells come first in the
  // file but are not polygons.
  const auto vtp = readMesh("polys-verts-lines.vtp", warnings);
  ASSERT_EQ(vtp.size(), 2u);
  EXPECT_EQ(vtp[0].size(), 4u);
  EXPECT_EQ(vtp[1][2], Vec3(0.0625, 0.375, 1));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("2 vertex/line cells ignored"), std::string::npos);
}

void expectSceneError(const std::string& path, const std::string& reasonPart) {
  std::vector<std::string> warnings;
  ::testing::internal::CaptureStderr();
  try {
    vtkMeshFileReader()(path, warnings);
    ::testing::internal::GetCapturedStderr();
    FAIL() << "expected SceneError for " << path;
  } catch (const SceneError& e) {
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "VTK printed for " << path;
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": cannot read mesh: ", 0), 0u) << message;
    EXPECT_NE(message.find(reasonPart), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneIO, MissingGarbageAndEmptyFilesAreSceneErrors) {
  expectSceneError(kMeshes + "no-such-mesh.obj", "no such file");
  expectSceneError(kMeshes + "garbage.ply", "");
  expectSceneError(kMeshes + "garbage.vtp", "");
  expectSceneError(kMeshes + "empty.obj", "no cells");
  expectSceneError(kMeshes + "lines-only.obj", "no polygon cells");
  expectSceneError(kMeshes + "README.md", "unsupported mesh file extension");
  expectSceneError(kMeshes + "truncated-binary.stl", "not an STL file");
  expectSceneError(kMeshes + "garbage.ply", "Could not open PLY file");
  expectSceneError(kMeshes + "garbage.vtp", "Error parsing XML");
}

TEST(SceneIO, LoadsASceneWithAMeshObject) {
  const SceneLoadResult loaded = loadSceneWithVTKMeshes(kMeshes + "mesh-scene.scene.json");
  EXPECT_EQ(loaded.scene.polygonCount(), 3);
  const FrameGeometry frame = loaded.scene.frame(0);
  ASSERT_EQ(frame.polygons.size(), 3u);
  EXPECT_EQ(frame.polygons[1].vertices.size(), 4u);  // the PLY quad, PolygonId 1
  EXPECT_EQ(frame.polygons[2].vertices.size(), 3u);
  EXPECT_DOUBLE_EQ(frame.polygons[2].centroid.z, 0.75);
}

TEST(SceneIO, LoadsTheSharedOfficeExample) {
  const std::string path = std::string(PENUMBRA_SHARED_DIR) + "/examples/example-office.scene.json";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not there";
  const SceneLoadResult loaded = loadSceneWithVTKMeshes(path);
  EXPECT_EQ(loaded.scene.polygonCount(), 220);
  EXPECT_EQ(loaded.scene.frameCount(), 4);
  // The desk comes from meshes/desk.obj: 30 quads, after the room's 6.
  ASSERT_GE(loaded.scene.objects.size(), 2u);
  EXPECT_EQ(loaded.scene.objects[1].name, "desk");
  EXPECT_EQ(loaded.scene.objects[1].polygons.size(), 30u);
  EXPECT_EQ(loaded.scene.objects[1].firstPolygonId, 6);
}

}  // namespace
}  // namespace penumbra
