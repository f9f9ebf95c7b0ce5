#include "scene/SceneLoader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/PolygonPlane.h"
#include "scene/SceneError.h"
#include "scene/SceneValidation.h"

namespace penumbra {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "penumbra-scene/1";

std::string inQuotes(const std::string& text) { return "'" + text + "'"; }

std::string describe(const Json& value) {
  if (value.is_array())
    return "an array of " + std::to_string(value.size()) + (value.size() == 1 ? " element" : " elements");
  if (value.is_number()) {
    std::ostringstream out;
    out << value.get<double>();
    return out.str();
  }
  const std::string type = value.type_name();
  return (type == "object" || type == "array") ? "an " + type : "a " + type;
}

// Diagnostics are one line each (contract): names are free text and may hold
// control characters.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  return text;
}

std::string stripNlohmannPrefix(const std::string& what) {
  const std::size_t end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                             : what;
}

// Finds where the parser stopped. nlohmann reports a number overflow
// (1e999) without a position; its SAX interface has the byte offset.
class ErrorLocator : public nlohmann::json_sax<Json> {
 public:
  std::size_t position = 0;
  std::string token;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t pos, const std::string& tok,
                   const nlohmann::detail::exception&) override {
    position = pos;
    token = tok;
    return false;
  }
};

std::string lineColumn(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(offset);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), end, '\n'));
  const std::size_t lineStart = offset == 0 ? 0 : text.rfind('\n', offset - 1);
  const std::size_t column = lineStart == std::string::npos ? offset + 1 : offset - lineStart;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

class Loader {
 public:
  Loader(const std::string& path, const MeshFileReader& readMesh) : path_(path), readMesh_(readMesh) {}

  SceneLoadResult load(const std::string& text) {
    const Json root = parseJson(text);
    if (!root.is_object()) fail("", "the scene must be a JSON object, not " + describe(root));
    checkFormat(root);
    warnUnknown(root, {"format", "name", "description", "lights", "objects"}, "", "the scene");
    Scene& scene = result_.scene;
    scene.filePath = path_;
    scene.name = optionalString(root, "name", "");
    scene.description = optionalString(root, "description", "");

    const Json& lights = requiredNonEmptyArray(root, "lights", "light");
    for (std::size_t k = 0; k < lights.size(); ++k) scene.lights.push_back(parseLight(lights[k], k));
    const Json& objects = requiredNonEmptyArray(root, "objects", "object");
    int nextId = 0;
    for (std::size_t k = 0; k < objects.size(); ++k) {
      scene.objects.push_back(parseObject(objects[k], k, nextId));
      nextId += static_cast<int>(scene.objects.back().polygons.size());
    }

    for (std::size_t k = 0; k < scene.objects.size(); ++k) checkFiniteInput(scene.objects[k], k);
    scene.size = scene.computeSize();
    if (!std::isfinite(scene.size))
      fail("", "the scene size is not finite (a transform or pose sends geometry to infinity)");
    if (!(scene.size > 0)) fail("", "the scene has zero size (all its points coincide)");
    validateGeometry();
    return std::move(result_);
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw SceneError(oneLine(path_ + ": " + (where.empty() ? "" : where + ": ") + reason));
  }
  void warn(const std::string& where, const std::string& text) {
    result_.warnings.push_back(oneLine(path_ + ": " + (where.empty() ? "" : where + ": ") + text));
  }

  Json parseJson(const std::string& text) {
    // Duplicate members are legal JSON but hide typos: the last one wins.
    std::vector<std::set<std::string>> keys;
    auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
      if (event == Json::parse_event_t::object_start) keys.emplace_back();
      else if (event == Json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
      else if (event == Json::parse_event_t::key && !keys.empty() &&
               !keys.back().insert(parsed.get<std::string>()).second)
        warn("", "duplicate member " + inQuotes(parsed.get<std::string>()) + " (the last one is used)");
      return true;
    };
    try {
      return Json::parse(text, callback);
    } catch (const Json::out_of_range&) {
      ErrorLocator locator;
      Json::sax_parse(text, &locator);
      const std::size_t start = locator.position - std::min(locator.position, locator.token.size());
      fail("", "malformed JSON: number " + inQuotes(locator.token) + " at " + lineColumn(text, start) +
                   " is not finite (out of the range of a double)");
    } catch (const Json::exception& e) {
      fail("", "malformed JSON: " + stripNlohmannPrefix(e.what()));
    }
  }

  void checkFormat(const Json& root) {
    const auto it = root.find("format");
    if (it == root.end()) fail("", std::string("missing 'format' (expected \"") + kFormat + "\")");
    if (!it->is_string() || it->get<std::string>() != kFormat)
      fail("", "unsupported format " + (it->is_string() ? inQuotes(it->get<std::string>()) : describe(*it)) +
                   " (expected \"" + kFormat + "\")");
  }

  void warnUnknown(const Json& object, std::initializer_list<const char*> known,
                   const std::string& where, const std::string& owner) {
    for (auto it = object.begin(); it != object.end(); ++it)
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return it.key() == k; }))
        warn(where, "unknown member " + inQuotes(it.key()) + " of " + owner + " ignored");
  }

  std::string optionalString(const Json& object, const char* member, const std::string& where) {
    const auto it = object.find(member);
    if (it == object.end()) return {};
    if (!it->is_string()) fail(where, inQuotes(member) + " must be a string, not " + describe(*it));
    return it->get<std::string>();
  }

  const Json& requiredNonEmptyArray(const Json& root, const char* member, const char* element) {
    const auto it = root.find(member);
    if (it == root.end())
      fail("", std::string("the scene has no '") + member + "' (at least one " + element + " is needed)");
    if (!it->is_array()) fail("", inQuotes(member) + " must be an array, not " + describe(*it));
    if (it->empty())
      fail("", inQuotes(member) + " is empty (at least one " + element + " is needed)");
    return *it;
  }

  static std::string lightWhere(std::size_t k, const std::string& name) {
    return (name.empty() ? std::string("unnamed light") : "light " + inQuotes(name)) + " (light " +
           std::to_string(k) + ")";
  }
  static std::string objectWhere(std::size_t k, const std::string& name) {
    return name.empty() ? "unnamed object (object " + std::to_string(k) + ")" : "object " + inQuotes(name);
  }
  static std::string polygonWhere(const std::string& object, std::size_t i, int id) {
    return object + " polygon " + std::to_string(i) + " (PolygonId " + std::to_string(id) + ")";
  }

  double number(const Json& value, const std::string& what, const std::string& where) {
    if (!value.is_number()) fail(where, what + " must be a number, not " + describe(value));
    return value.get<double>();
  }

  Vec3 vec3(const Json& value, const std::string& what, const std::string& where) {
    if (!value.is_array() || value.size() != 3)
      fail(where, what + " must be an array of 3 numbers, not " + describe(value));
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      if (!value[i].is_number())
        fail(where, what + " must be an array of 3 numbers, but element " + std::to_string(i) +
                        " is " + describe(value[i]));
      v[i] = value[i].get<double>();
    }
    return v;
  }

  std::vector<Vec3> polygon(const Json& value, const std::string& what, const std::string& where) {
    if (!value.is_array())
      fail(where, what + " must be an array of vertices (arrays of 3 numbers), not " + describe(value));
    std::vector<Vec3> vertices;
    vertices.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i)
      vertices.push_back(vec3(value[i], "vertex " + std::to_string(i), where));
    return vertices;
  }

  Light parseLight(const Json& value, std::size_t k) {
    if (!value.is_object()) fail(lightWhere(k, ""), "a light must be a JSON object, not " + describe(value));
    Light light;
    light.name = optionalString(value, "name", lightWhere(k, ""));
    const std::string where = lightWhere(k, light.name);
    optionalString(value, "description", where);
    warnUnknown(value, {"name", "description", "polygon", "radiance"}, where, "a light");
    const auto polygonIt = value.find("polygon");
    if (polygonIt == value.end()) fail(where, "missing 'polygon'");
    light.polygon = polygon(*polygonIt, "'polygon'", where);
    const auto radianceIt = value.find("radiance");
    if (radianceIt == value.end()) fail(where, "missing 'radiance'");
    light.radiance = number(*radianceIt, "'radiance'", where);
    if (!std::isfinite(light.radiance) || !(light.radiance > 0))
      fail(where, "'radiance' must be finite and positive, not " + describe(*radianceIt));
    return light;
  }

  RigidScaleTransform parseTransform(const Json& value, const std::string& where) {
    if (!value.is_object()) fail(where, "must be a JSON object, not " + describe(value));
    warnUnknown(value, {"scale", "rotate", "translate", "pivot"}, where, "a transform");
    RigidScaleTransform transform;
    if (const auto it = value.find("scale"); it != value.end()) {
      if (it->is_number()) {
        const double s = it->get<double>();
        transform.scale = {s, s, s};
      } else if (it->is_array() && it->size() == 3) {
        transform.scale = vec3(*it, "'scale'", where);
      } else {
        fail(where, "'scale' must be one number or an array of 3 numbers, not " + describe(*it));
      }
      if (it->is_number() && !(transform.scale.x > 0))
        fail(where, "'scale' must be positive, not " + describe(*it));
      for (int i = 0; i < 3; ++i)
        if (!(transform.scale[i] > 0))
          fail(where, "'scale' must be positive, but element " + std::to_string(i) + " is " +
                          describe((*it)[i]));
    }
    if (const auto it = value.find("rotate"); it != value.end()) {
      if (!it->is_object())
        fail(where, "'rotate' must be a JSON object with 'axis' and 'degrees', not " + describe(*it));
      warnUnknown(*it, {"axis", "degrees", "pivot"}, where, "'rotate'");
      const auto axis = it->find("axis");
      const auto degrees = it->find("degrees");
      if (axis == it->end()) fail(where, "'rotate' has no 'axis'");
      if (degrees == it->end()) fail(where, "'rotate' has no 'degrees'");
      transform.rotationAxis = vec3(*axis, "'rotate' 'axis'", where);
      if (transform.rotationAxis == Vec3(0, 0, 0)) fail(where, "'rotate' 'axis' is the zero vector");
      transform.rotationDegrees = number(*degrees, "'rotate' 'degrees'", where);
      if (const auto pivot = it->find("pivot"); pivot != it->end())
        transform.rotationPivot = vec3(*pivot, "'rotate' 'pivot'", where);
    }
    if (const auto it = value.find("translate"); it != value.end())
      transform.translate = vec3(*it, "'translate'", where);
    if (const auto it = value.find("pivot"); it != value.end())
      transform.pivot = vec3(*it, "'pivot'", where);
    return transform;
  }

  SceneObject parseObject(const Json& value, std::size_t k, int firstId) {
    if (!value.is_object())
      fail(objectWhere(k, ""), "an object must be a JSON object, not " + describe(value));
    SceneObject object;
    object.firstPolygonId = firstId;
    object.name = optionalString(value, "name", objectWhere(k, ""));
    const std::string where = objectWhere(k, object.name);
    optionalString(value, "description", where);
    warnUnknown(value, {"name", "description", "polygons", "mesh", "transform", "dynamic", "poses"},
                where, "an object");

    const auto polygons = value.find("polygons");
    const auto mesh = value.find("mesh");
    if (polygons != value.end() && mesh != value.end())
      fail(where, "has both 'polygons' and 'mesh' (exactly one is allowed)");
    if (polygons == value.end() && mesh == value.end())
      fail(where, "has neither 'polygons' nor 'mesh' (exactly one is needed)");
    if (polygons != value.end()) {
      if (!polygons->is_array()) fail(where, "'polygons' must be an array of polygons, not " + describe(*polygons));
      for (std::size_t i = 0; i < polygons->size(); ++i)
        object.polygons.push_back(
            polygon((*polygons)[i], "the polygon", polygonWhere(where, i, firstId + static_cast<int>(i))));
    } else {
      object.polygons = readMesh(*mesh, where, object);
    }
    if (object.polygons.empty()) warn(where, "has no polygons");

    if (const auto it = value.find("transform"); it != value.end())
      object.transform = parseTransform(*it, where + " transform");
    if (const auto it = value.find("dynamic"); it != value.end()) {
      if (!it->is_boolean()) fail(where, "'dynamic' must be true or false, not " + describe(*it));
      object.dynamic = it->get<bool>();
    }
    const auto poses = value.find("poses");
    if (poses != value.end() && !object.dynamic)
      fail(where, "has 'poses' but is static (set \"dynamic\": true to animate it)");
    if (object.dynamic) {
      if (poses == value.end()) fail(where, "is dynamic but has no 'poses'");
      if (!poses->is_array()) fail(where, "'poses' must be an array, not " + describe(*poses));
      if (poses->empty()) fail(where, "is dynamic but 'poses' is empty");
      for (std::size_t p = 0; p < poses->size(); ++p)
        object.poses.push_back(parseTransform((*poses)[p], where + " pose " + std::to_string(p)));
    }
    return object;
  }

  std::vector<std::vector<Vec3>> readMesh(const Json& mesh, const std::string& where, SceneObject& object) {
    if (!mesh.is_string() || mesh.get<std::string>().empty())
      fail(where, "'mesh' must be a non-empty path string, not " + describe(mesh));
    object.meshPath = mesh.get<std::string>();
    const std::filesystem::path resolved =
        (std::filesystem::path(path_).parent_path() / object.meshPath).lexically_normal();
    std::error_code error;
    if (!std::filesystem::exists(resolved, error))
      fail(where, "mesh file " + inQuotes(resolved.string()) + " not found");
    if (!std::filesystem::is_regular_file(resolved, error))
      fail(where, "mesh file " + inQuotes(resolved.string()) + " is not a regular file");
    if (!readMesh_) fail(where, "no mesh reader is available to read " + inQuotes(resolved.string()));
    // The reader names the mesh file; the contract also wants the scene
    // file and the object.
    try {
      return readMesh_(resolved.string(), result_.warnings);
    } catch (const SceneError& e) {
      fail(where, e.what());
    }
  }

  // Mesh readers may hand back NaN or infinity; JSON cannot hold them.
  void checkFiniteInput(const SceneObject& object, std::size_t k) {
    for (std::size_t i = 0; i < object.polygons.size(); ++i)
      for (std::size_t v = 0; v < object.polygons[i].size(); ++v)
        if (!isFinite(object.polygons[i][v]))
          fail(polygonWhere(objectWhere(k, object.name), i, object.firstPolygonId + static_cast<int>(i)),
               "non-finite vertex: vertex " + std::to_string(v) + " is NaN or infinite");
  }

  void validateObjectAt(const SceneObject& object, std::size_t k, int frame, const std::string& when) {
    const std::vector<std::vector<Vec3>> placed = object.placedPolygons(frame);
    for (std::size_t i = 0; i < placed.size(); ++i)
      if (auto fault = scenePolygonFault(placed[i], result_.scene.size))
        fail(polygonWhere(objectWhere(k, object.name), i, object.firstPolygonId + static_cast<int>(i)),
             when + *fault);
  }

  void validateGeometry() {
    Scene& scene = result_.scene;
    for (std::size_t k = 0; k < scene.lights.size(); ++k) {
      Light& light = scene.lights[k];
      if (auto fault = lightPolygonFault(light.polygon, scene.size)) fail(lightWhere(k, light.name), *fault);
      // Lights are static and have no per-frame path: flatten them here, by
      // the same rule Scene::frame applies to polygons.
      light.polygon = projectOntoPlane(light.polygon, polygonPlane(light.polygon));
    }
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const SceneObject& object = scene.objects[k];
      validateObjectAt(object, k, 0, "");
      // Rotation and translation keep lengths; only a pose with another scale
      // can break the size-relative checks that held at pose 0.
      for (std::size_t p = 1; p < object.poses.size(); ++p)
        if (object.poses[p].scale != object.poses[0].scale)
          validateObjectAt(object, k, static_cast<int>(p), "at pose " + std::to_string(p) + ": ");
    }
  }

  const std::string& path_;
  const MeshFileReader& readMesh_;
  SceneLoadResult result_;
};

}  // namespace

SceneLoadResult parseScene(const std::string& jsonText, const std::string& path,
                           const MeshFileReader& readMesh) {
  return Loader(path, readMesh).load(jsonText);
}

SceneLoadResult loadScene(const std::string& path, const MeshFileReader& readMesh) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw SceneError(oneLine(path + ": scene file not found"));
  if (!std::filesystem::is_regular_file(path, error))
    throw SceneError(oneLine(path + ": not a regular file"));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw SceneError(oneLine(path + ": cannot read the scene file"));
  return parseScene(text.str(), path, readMesh);
}

}  // namespace penumbra
