// One test per kind of bad scene input (contract §1, "Bad input"): each
// checks the exception type, that the message is one line naming the file,
// the element (object and polygon with its PolygonId, or light) and the reason.

#include <cmath>
#include <limits>

#include "SceneTestSupport.h"

namespace penumbra::testing {
namespace {

const std::string kBoxPolygon1 = "object 'box' polygon 1 (PolygonId 2): ";
const std::string kPanelLight = "light 'panel' (light 0): ";

std::string lightScene(const std::string& light) { return sceneJson(light, kFloor); }

// --- The file and its JSON -------------------------------------------------

TEST(SceneErrors, MalformedJsonGivesLineAndColumn) {
  expectSceneError("{\"format\": \"penumbra-scene/1\",\n  \"lights\": [ }",
                   {"malformed JSON", "line 2, column 15"});
}

TEST(SceneErrors, NumberOverflowIsRefusedWithItsPosition) {
  // JSON has no NaN or infinity; 1e999 is the way a file reaches them.
  const std::string json = "{\"format\": \"penumbra-scene/1\",\n\"lights\": [{\"polygon\": "
                           "[[0,0,3],[1e999,0,3],[1,1,3]], \"radiance\": 1}], \"objects\": []}";
  expectSceneError(json, {"malformed JSON", "'1e999'", "line 2, column 34", "not finite"});
}

TEST(SceneErrors, TopLevelNotAnObject) {
  expectSceneError("[1, 2]", {"the scene must be a JSON object, not an array of 2 elements"});
}

TEST(SceneErrors, MissingFormat) {
  expectSceneError(R"({"lights": [], "objects": []})", {"missing 'format'", "penumbra-scene/1"});
}

TEST(SceneErrors, WrongFormat) {
  expectSceneError(R"({"format": "penumbra-scene/2", "lights": [], "objects": []})",
                   {"unsupported format 'penumbra-scene/2'", "expected \"penumbra-scene/1\""});
}

TEST(SceneErrors, FormatNotAString) {
  expectSceneError(R"({"format": 1, "lights": [], "objects": []})", {"unsupported format 1"});
}

TEST(SceneErrors, MissingSceneFile) {
  const std::string path = kScenesDir + "/no-such.scene.json";
  try {
    loadScene(path, noMeshReader());
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": scene file not found");
  }
}

// --- Lights and objects lists -----------------------------------------------

TEST(SceneErrors, NoLights) {
  expectSceneError(R"({"format": "penumbra-scene/1", "objects": [)" + kFloor + "]}",
                   {"no 'lights'", "at least one light"});
}

TEST(SceneErrors, EmptyLights) {
  expectSceneError(sceneJson("", kFloor), {"'lights' is empty"});
}

TEST(SceneErrors, LightsNotAnArray) {
  expectSceneError(R"({"format": "penumbra-scene/1", "lights": {}, "objects": [)" + kFloor + "]}",
                   {"'lights' must be an array, not an object"});
}

TEST(SceneErrors, NoObjects) {
  expectSceneError(R"({"format": "penumbra-scene/1", "lights": [)" + kPanel + "]}",
                   {"no 'objects'", "at least one object"});
}

TEST(SceneErrors, EmptyObjects) {
  expectSceneError(sceneJson(kPanel, ""), {"'objects' is empty"});
}

// --- Lights ----------------------------------------------------------------

TEST(SceneErrors, RadianceIsAString) {
  expectSceneError(lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3]], "radiance": "100"})"),
                   {kPanelLight, "'radiance' must be a number, not a string"});
}

TEST(SceneErrors, RadianceMissing) {
  expectSceneError(lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3]]})"),
                   {kPanelLight, "missing 'radiance'"});
}

TEST(SceneErrors, RadianceZero) {
  expectSceneError(lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3]], "radiance": 0})"),
                   {kPanelLight, "'radiance' must be finite and positive, not 0"});
}

TEST(SceneErrors, RadianceNegative) {
  expectSceneError(lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3]], "radiance": -2.5})"),
                   {kPanelLight, "'radiance' must be finite and positive, not -2.5"});
}

TEST(SceneErrors, SecondLightIsNamedByIndex) {
  const std::string second = R"({"polygon": [[0,0,3],[1,0,3],[1,1,3]], "radiance": -1})";
  expectSceneError(sceneJson(kPanel + "," + second, kFloor), {"unnamed light (light 1): ", "'radiance'"});
}

TEST(SceneErrors, LightPolygonNotVertices) {
  expectSceneError(lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0],[1,1,3]], "radiance": 1})"),
                   {kPanelLight, "vertex 1 must be an array of 3 numbers, not an array of 2 elements"});
}

TEST(SceneErrors, LightNonConvex) {
  // An L shape: vertex 4 is a reflex corner.
  expectSceneError(
      lightScene(R"({"name": "panel", "polygon": [[0,0,3],[2,0,3],[2,1,3],[1,1,3],[1,2,3],[0,2,3]], "radiance": 1})"),
      {kPanelLight, "not convex: vertex"});
}

TEST(SceneErrors, LightPentagramIsNotConvex) {
  // Every turn is a left turn, yet the loop winds twice.
  std::string star = R"({"name": "panel", "radiance": 1, "polygon": [)";
  for (int i = 0; i < 5; ++i) {
    const double a = 2.0 * 3.14159265358979 * (2 * i) / 5.0;
    star += (i ? "," : "") + std::string("[") + std::to_string(std::cos(a)) + "," + std::to_string(std::sin(a)) + ",3]";
  }
  expectSceneError(lightScene(star + "]}"), {kPanelLight, "not convex"});
}

TEST(SceneErrors, LightCollinearVertices) {
  expectSceneError(
      lightScene(R"({"name": "panel", "polygon": [[0,0,3],[0.5,0,3],[1,0,3],[1,1,3],[0,1,3]], "radiance": 1})"),
      {kPanelLight, "not strictly convex: vertices 0, 1 and 2 are collinear"});
}

TEST(SceneErrors, LightNonPlanar) {
  expectSceneError(
      lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[1,1,3.1],[0,1,3]], "radiance": 1})"),
      {kPanelLight, "not planar", "tolerance"});
}

TEST(SceneErrors, LightZeroArea) {
  expectSceneError(lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0,3],[2,0,3]], "radiance": 1})"),
                   {kPanelLight, "degenerate: area 0"});
}

TEST(SceneErrors, LightTooFewVertices) {
  expectSceneError(lightScene(R"({"name": "panel", "polygon": [[0,0,3],[1,0,3]], "radiance": 1})"),
                   {kPanelLight, "too few vertices: 2"});
}

// --- Object members ----------------------------------------------------------

TEST(SceneErrors, ObjectNameNotAString) {
  expectSceneError(sceneJson(kPanel, kFloor + R"(, {"name": 7, "polygons": [)" + kSquare + "]}"),
                   {"unnamed object (object 1): 'name' must be a string, not 7"});
}

TEST(SceneErrors, BothPolygonsAndMesh) {
  expectSceneError(boxWith(R"("mesh": "meshes/triangle.obj")"),
                   {"object 'box': ", "both 'polygons' and 'mesh'"});
}

TEST(SceneErrors, NeitherPolygonsNorMesh) {
  expectSceneError(sceneJson(kPanel, R"({"name": "box"})"),
                   {"object 'box': ", "neither 'polygons' nor 'mesh'"});
}

TEST(SceneErrors, MissingMeshFile) {
  const std::string path = kScenesDir + "/inline.scene.json";
  expectSceneError(sceneJson(kPanel, R"({"name": "desk", "mesh": "meshes/absent.obj"})"),
                   {"object 'desk': mesh file '" + kScenesDir + "/meshes/absent.obj' not found"},
                   noMeshReader(), path);
}

TEST(SceneErrors, MeshNotAString) {
  expectSceneError(sceneJson(kPanel, R"({"name": "desk", "mesh": ["a.obj"]})"),
                   {"object 'desk': 'mesh' must be a non-empty path string, not an array of 1 element"});
}

TEST(SceneErrors, MeshReaderRefusalPropagates) {
  const MeshFileReader broken = [](const std::string& path, std::vector<std::string>&)
      -> std::vector<std::vector<Vec3>> { throw SceneError(path + ": unreadable mesh"); };
  const std::string path = kScenesDir + "/inline.scene.json";
  expectSceneError(sceneJson(kPanel, R"({"name": "desk", "mesh": "meshes/triangle.obj"})"),
                   {"object 'desk': " + kScenesDir + "/meshes/triangle.obj: unreadable mesh"}, broken, path);
}

TEST(SceneErrors, DynamicNotABoolean) {
  expectSceneError(boxWith(R"("dynamic": "yes", "poses": [{}])"),
                   {"object 'box': ", "'dynamic' must be true or false, not a string"});
}

TEST(SceneErrors, PosesOnStaticObject) {
  expectSceneError(boxWith(R"("poses": [{"translate": [1,0,0]}])"),
                   {"object 'box': ", "has 'poses' but is static"});
}

TEST(SceneErrors, DynamicWithoutPoses) {
  expectSceneError(boxWith(R"("dynamic": true)"), {"object 'box': ", "is dynamic but has no 'poses'"});
}

TEST(SceneErrors, DynamicWithEmptyPoses) {
  expectSceneError(boxWith(R"("dynamic": true, "poses": [])"),
                   {"object 'box': ", "is dynamic but 'poses' is empty"});
}

// --- Transforms and poses ------------------------------------------------------

TEST(SceneErrors, ScaleNotPositive) {
  expectSceneError(boxWith(R"("transform": {"scale": -1})"),
                   {"object 'box' transform: ", "'scale' must be positive, not -1"});
}

TEST(SceneErrors, ScaleComponentZero) {
  expectSceneError(boxWith(R"("dynamic": true, "poses": [{}, {"scale": [1, 0, 1]}])"),
                   {"object 'box' pose 1: ", "'scale' must be positive, but element 1 is 0"});
}

TEST(SceneErrors, ScaleWrongCount) {
  expectSceneError(boxWith(R"("transform": {"scale": [1, 2]})"),
                   {"object 'box' transform: ",
                    "'scale' must be one number or an array of 3 numbers, not an array of 2 elements"});
}

TEST(SceneErrors, RotateWithoutAxis) {
  expectSceneError(boxWith(R"("transform": {"rotate": {"degrees": 30}})"),
                   {"object 'box' transform: ", "'rotate' has no 'axis'"});
}

TEST(SceneErrors, RotateWithoutDegrees) {
  expectSceneError(boxWith(R"("dynamic": true, "poses": [{"rotate": {"axis": [0,0,1]}}])"),
                   {"object 'box' pose 0: ", "'rotate' has no 'degrees'"});
}

TEST(SceneErrors, RotateZeroAxis) {
  expectSceneError(boxWith(R"("transform": {"rotate": {"axis": [0,0,0], "degrees": 30}})"),
                   {"object 'box' transform: ", "'rotate' 'axis' is the zero vector"});
}

TEST(SceneErrors, RotateNotAnObject) {
  expectSceneError(boxWith(R"("transform": {"rotate": 30})"),
                   {"object 'box' transform: ", "'rotate' must be a JSON object"});
}

TEST(SceneErrors, TranslateNotThreeNumbers) {
  expectSceneError(boxWith(R"("dynamic": true, "poses": [{}, {"translate": [1, 2]}])"),
                   {"object 'box' pose 1: ", "'translate' must be an array of 3 numbers, not an array of 2 elements"});
}

TEST(SceneErrors, PivotNotNumbers) {
  expectSceneError(boxWith(R"("transform": {"pivot": [0, "1", 0]})"),
                   {"object 'box' transform: ", "'pivot' must be an array of 3 numbers, but element 1 is a string"});
}

TEST(SceneErrors, PoseNotAnObject) {
  expectSceneError(boxWith(R"("dynamic": true, "poses": [[1, 0, 0]])"),
                   {"object 'box' pose 0: ", "must be a JSON object, not an array of 3 elements"});
}

// --- Polygons ---------------------------------------------------------------------

TEST(SceneErrors, PolygonNotAnArray) {
  expectSceneError(boxWithPolygon(R"("square")"), {kBoxPolygon1, "must be an array of vertices"});
}

TEST(SceneErrors, VertexNotThreeNumbers) {
  expectSceneError(boxWithPolygon("[[0,0,1],[1,0],[1,1,1]]"),
                   {kBoxPolygon1, "vertex 1 must be an array of 3 numbers, not an array of 2 elements"});
}

TEST(SceneErrors, NullCoordinate) {
  expectSceneError(boxWithPolygon("[[0,0,1],[1,0,null],[1,1,1]]"),
                   {kBoxPolygon1, "vertex 1 must be an array of 3 numbers, but element 2 is a null"});
}

TEST(SceneErrors, TooFewVertices) {
  expectSceneError(boxWithPolygon("[[0,0,1],[1,0,1]]"), {kBoxPolygon1, "too few vertices: 2"});
}

TEST(SceneErrors, RepeatedConsecutiveVertex) {
  expectSceneError(boxWithPolygon("[[0,0,1],[1,0,1],[1,0,1],[0,1,1]]"),
                   {kBoxPolygon1, "repeated vertex: vertices 1 and 2 are the same point"});
}

TEST(SceneErrors, RepeatedNonConsecutiveVertex) {
  expectSceneError(boxWithPolygon("[[0,0,1],[1,0,1],[0.5,0.5,1],[1,1,1],[0.5,0.5,1],[0,1,1]]"),
                   {kBoxPolygon1, "repeated vertex: vertices 2 and 4 are the same point"});
}

TEST(SceneErrors, DegenerateArea) {
  // Area 5e-14 against 1e-12 · 41 (the squared scene size).
  expectSceneError(boxWithPolygon("[[0,0,1],[1,0,1],[0.5,1e-13,1]]"),
                   {kBoxPolygon1, "degenerate: area 5e-14 is at most 4.1e-11"});
}

TEST(SceneErrors, NonPlanar) {
  // One corner of a unit square raised by 0.01: every vertex is
  // 0.005/sqrt(4.0002) from the Newell plane; tolerance 1e-6·sqrt(41).
  expectSceneError(boxWithPolygon("[[0,0,1],[1,0,1],[1,1,1.01],[0,1,1]]"),
                   {kBoxPolygon1, "not planar: vertex", "is 0.00249994 from the polygon's plane",
                    "tolerance 6.40312e-06"});
}

TEST(SceneErrors, NonPlanarOnlyAtAScaledPose) {
  // 5e-6 off plane at pose 0 (within 1e-6 of the size), three times that
  // once pose 1 scales the object by 3.
  expectSceneError(
      sceneJson(kPanel, kFloor + R"(, {"name": "box", "dynamic": true,
        "polygons": [)" + kSquare + R"(, [[0,0,1],[1,0,1],[1,1,1.00002],[0,1,1]]],
        "poses": [{}, {"scale": 3}]})"),
      {kBoxPolygon1, "at pose 1: not planar"});
}

TEST(SceneErrors, SelfIntersectingCrossingEdges) {
  // A bow tie with unequal lobes (area 1, so not degenerate).
  expectSceneError(boxWithPolygon("[[0,0,1],[2,2,1],[2,0,1],[0,1,1]]"),
                   {kBoxPolygon1, "self-intersecting: edges 0 and 2 cross or touch"});
}

TEST(SceneErrors, SelfIntersectingTouchingEdges) {
  // Vertex 3 lies on edge 0.
  expectSceneError(boxWithPolygon("[[0,0,1],[4,0,1],[4,3,1],[2,0,1],[0,3,1]]"),
                   {kBoxPolygon1, "self-intersecting: edges 0 and 2 cross or touch"});
}

TEST(SceneErrors, SelfIntersectingAdjacentEdgesOverlap) {
  // Edge 1 runs back along edge 0.
  expectSceneError(boxWithPolygon("[[0,0,1],[2,0,1],[1,0,1],[1,1,1]]"),
                   {kBoxPolygon1, "self-intersecting: edges 0 and 1 overlap"});
}

TEST(SceneErrors, SelfIntersectionFoundInATiltedPlane) {
  // The crossing bow tie on the plane x + y + z = 3, seen through the
  // dominant-axis projection.
  expectSceneError(boxWithPolygon("[[0,0,3],[2,2,-1],[2,0,1],[0,1,2]]"),
                   {kBoxPolygon1, "self-intersecting: edges 0 and 2"});
}

TEST(SceneErrors, NaNFromMesh) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectSceneError(sceneJson(kPanel, kFloor + R"(, {"name": "box", "polygons": [)" + kSquare +
                                         R"(]}, {"name": "desk", "mesh": "meshes/triangle.obj"})"),
                   {"object 'desk' polygon 1 (PolygonId 3): non-finite vertex: vertex 2 is NaN or infinite"},
                   fixedMeshReader({{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, {{0, 0, 1}, {1, 0, 1}, {0, nan, 1}}}),
                   kScenesDir + "/inline.scene.json");
}

TEST(SceneErrors, InfinityFromMesh) {
  const double inf = std::numeric_limits<double>::infinity();
  expectSceneError(sceneJson(kPanel, R"({"name": "desk", "mesh": "meshes/triangle.obj"})"),
                   {"object 'desk' polygon 0 (PolygonId 0): non-finite vertex: vertex 0"},
                   fixedMeshReader({{{-inf, 0, 1}, {1, 0, 1}, {0, 1, 1}}}), kScenesDir + "/inline.scene.json");
}

TEST(SceneErrors, MeshPolygonFaultNamesItsPolygonId) {
  expectSceneError(sceneJson(kPanel, kFloor + R"(, {"name": "desk", "mesh": "meshes/triangle.obj"})"),
                   {"object 'desk' polygon 1 (PolygonId 2): degenerate"},
                   fixedMeshReader({{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}}}),
                   kScenesDir + "/inline.scene.json");
}

TEST(SceneErrors, NamesInMessagesStayOnOneLine) {
  expectSceneError(sceneJson(kPanel, R"({"name": "two\nlines"})"), {"object 'two lines': has neither"});
}

}  // namespace
}  // namespace penumbra::testing
