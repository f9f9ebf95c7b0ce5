#include "FrameFiles.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataReader.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "RenderOptions.h"

namespace penumbra::render {
namespace {

namespace fs = std::filesystem;

/// Keeps the first error a VTK object reports (instead of VTK printing it).
struct ErrorCatcher {
  std::string message;
  static void onError(vtkObject*, unsigned long, void* self, void* callData) {
    auto* catcher = static_cast<ErrorCatcher*>(self);
    if (catcher->message.empty() && callData != nullptr)
      catcher->message = static_cast<const char*>(callData);
  }
};

std::string firstLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    text.pop_back();
  const auto end = text.find('\n');
  if (end != std::string::npos) text.erase(end);
  return text;
}

/// The message of a VTK error event without its "ERROR: In FILE, line N"
/// header and its "vtkClass (0x...): " prefix.
std::string vtkMessage(const std::string& text) {
  std::string message = text;
  if (message.rfind("ERROR: In ", 0) == 0) {
    const auto end = message.find('\n');
    message = end == std::string::npos ? std::string() : message.substr(end + 1);
  }
  const auto prefix = message.find("): ");
  if (message.rfind("vtk", 0) == 0 && prefix != std::string::npos && prefix < message.find('\n'))
    message.erase(0, prefix + 3);
  message = firstLine(message);
  return message.empty() ? firstLine(text) : message;
}

void requireRegularFile(const std::string& path, const std::string& role) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(role + " file '" + path + "' does not exist");
  if (!fs::is_regular_file(status)) throw InputError(role + " file '" + path + "' is not a file");
}

double finiteNumber(const nlohmann::json& value, const std::string& where) {
  if (!value.is_number()) throw InputError(where + ": expected a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(where + ": not a finite number");
  return x;
}

}  // namespace

vtkSmartPointer<vtkPolyData> readPolyDataFile(const std::string& path, const std::string& role) {
  requireRegularFile(path, role);
  vtkNew<vtkXMLPolyDataReader> reader;
  if (reader->CanReadFile(path.c_str()) == 0)
    throw InputError(role + " file '" + path + "' is not a VTK XML PolyData (.vtp) file");
  ErrorCatcher catcher;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&catcher);
  callback->SetCallback(&ErrorCatcher::onError);
  reader->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (!catcher.message.empty())
    throw InputError("cannot read " + role + " file '" + path + "': " + vtkMessage(catcher.message));
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  if (data == nullptr) throw InputError("cannot read " + role + " file '" + path + "'");
  return data;
}

vtkSmartPointer<vtkPolyData> readMeshFile(const std::string& path, bool needIrradiance) {
  vtkSmartPointer<vtkPolyData> mesh = readPolyDataFile(path, "mesh");
  if (mesh->GetNumberOfPolys() == 0)
    throw InputError("mesh file '" + path + "' has no triangles");
  if (needIrradiance) {
    vtkDataArray* irradiance = mesh->GetPointData()->GetArray("Irradiance");
    if (irradiance == nullptr || irradiance->GetNumberOfComponents() != 1)
      throw InputError("mesh file '" + path + "' has no point data 'Irradiance'");
  }
  vtkDataArray* polygonId = mesh->GetCellData()->GetArray("PolygonId");
  if (polygonId != nullptr && polygonId->GetNumberOfComponents() != 1)
    throw InputError("mesh file '" + path + "': cell data 'PolygonId' has several components");
  return mesh;
}

vtkSmartPointer<vtkPolyData> readEdgesFile(const std::string& path) {
  vtkSmartPointer<vtkPolyData> edges = readPolyDataFile(path, "edges");
  vtkDataArray* eventType = edges->GetCellData()->GetArray("EventType");
  if (edges->GetNumberOfCells() > 0 &&
      (eventType == nullptr || eventType->GetNumberOfComponents() != 1))
    throw InputError("edges file '" + path + "' has no cell data 'EventType'");
  return edges;
}

std::vector<LightOutline> readSceneLights(const std::string& path) {
  requireRegularFile(path, "scene");
  std::ifstream in(path);
  if (!in) throw InputError("cannot open scene file '" + path + "'");
  nlohmann::json scene;
  try {
    scene = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("scene file '" + path + "' is not JSON: " + firstLine(e.what()));
  }
  if (!scene.is_object() || !scene.contains("lights") || !scene["lights"].is_array())
    throw InputError("scene file '" + path + "' has no 'lights' list");
  std::vector<LightOutline> lights;
  for (std::size_t i = 0; i < scene["lights"].size(); ++i) {
    const nlohmann::json& light = scene["lights"][i];
    std::string where = path + ": light " + std::to_string(i);
    if (light.is_object() && light.contains("name") && light["name"].is_string())
      where += " '" + light["name"].get<std::string>() + "'";
    if (!light.is_object() || !light.contains("polygon") || !light["polygon"].is_array() ||
        light["polygon"].size() < 3)
      throw InputError(where + ": 'polygon' must be a list of at least 3 points");
    LightOutline outline;
    for (std::size_t v = 0; v < light["polygon"].size(); ++v) {
      const nlohmann::json& point = light["polygon"][v];
      const std::string pointWhere = where + ": vertex " + std::to_string(v);
      if (!point.is_array() || point.size() != 3)
        throw InputError(pointWhere + ": expected [x, y, z]");
      outline.push_back({finiteNumber(point[0], pointWhere), finiteNumber(point[1], pointWhere),
                         finiteNumber(point[2], pointWhere)});
    }
    lights.push_back(std::move(outline));
  }
  return lights;
}

}  // namespace penumbra::render
