#pragma once
// Shared pieces of the scene tests: a small valid scene to vary, fake mesh
// readers, and the check that a refusal is a one-line SceneError.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra::testing {

inline const std::string kScenesDir = std::string(PENUMBRA_TEST_DATA_DIR) + "/scenes";
inline const std::string kBadPath = "bad/test.scene.json";

/// A ceiling light over a 4 m floor (scene size sqrt(41) with nothing else).
inline const std::string kPanel =
    R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3],[0,1,3]], "radiance": 10})";
inline const std::string kFloor = R"({"name": "floor", "polygons": [[[0,0,0],[4,0,0],[4,4,0],[0,4,0]]]})";
/// A unit square at z = 1 (PolygonId 1 after the floor).
inline const std::string kSquare = "[[0,0,1],[1,0,1],[1,1,1],[0,1,1]]";

inline std::string sceneJson(const std::string& lights, const std::string& objects) {
  return R"({"format": "penumbra-scene/1", "lights": [)" + lights + R"(], "objects": [)" + objects + "]}";
}
/// The floor, then object 'box' whose polygon 1 (PolygonId 2) is `polygon`.
inline std::string boxWithPolygon(const std::string& polygon) {
  return sceneJson(kPanel, kFloor + R"(, {"name": "box", "polygons": [)" + kSquare + "," + polygon + "]}");
}
/// The floor, then object 'box' (the unit square) with extra members.
inline std::string boxWith(const std::string& members) {
  return sceneJson(kPanel, kFloor + R"(, {"name": "box", "polygons": [)" + kSquare + "], " + members + "}");
}

/// A reader for scenes that must not read meshes.
inline MeshFileReader noMeshReader() {
  return [](const std::string& path, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    ADD_FAILURE() << "unexpected mesh read: " << path;
    return {};
  };
}
/// A reader that returns `polygons` whatever the path.
inline MeshFileReader fixedMeshReader(std::vector<std::vector<Vec3>> polygons) {
  return [polygons](const std::string&, std::vector<std::string>&) { return polygons; };
}

/// Parses `json` expecting a SceneError; checks it is one line that starts
/// with the file name and contains every fragment.
inline void expectSceneError(const std::string& json, const std::vector<std::string>& fragments,
                             const MeshFileReader& reader = noMeshReader(),
                             const std::string& path = kBadPath) {
  try {
    parseScene(json, path, reader);
    ADD_FAILURE() << "no SceneError for: " << json;
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const std::string& fragment : fragments)
      EXPECT_NE(message.find(fragment), std::string::npos) << "missing '" << fragment << "' in: " << message;
  }
}

}  // namespace penumbra::testing
