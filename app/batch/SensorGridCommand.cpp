// penumbra-batch sensor-grid SCENE --out DIR [--frame K] [--spacing S]
// [--polygons ID,ID,...]: a lighting engineer's calculation grids (EN 12464-1
// spacing) on chosen polygons, exact irradiance at every grid point by the
// reference path, false-colour pictures and a summary.

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "AtomicOutput.h"
#include "BatchCommands.h"
#include "BatchCommon.h"
#include "PenumbraFalseColour.h"
#include "irradiance/ReferenceIrradiance.h"
#include "sampling/SensorGrid.h"
#include "scene/ProbePoints.h"
#include "scene/SceneError.h"

namespace penumbra::batch {

namespace {

constexpr long kMaxCellsPerPolygon = 4'000'000;

struct PolygonSummary {
  int polygonId = 0;
  std::string object;
  int indexInObject = 0;
  SensorGrid grid;
  std::vector<double> irradiance;  // per grid point
  double mean = 0.0, min = 0.0, max = 0.0;
  double seconds = 0.0;
  std::string png;
};

std::string fourDigits(int id) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d", id);
  return name;
}

std::string formatValue(double v, const char* format = "%.4g") {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

int runSensorGrid(const SensorGridOptions& options) {
  if (!(options.spacing >= 0.0) || !std::isfinite(options.spacing))
    throw InputError("--spacing must be a positive number of metres");
  const Scene scene = loadSceneReportingWarnings(options.scene);
  checkFrame(scene, options.frame);
  const FrameGeometry frame = scene.frame(options.frame);

  std::vector<int> ids = options.polygons;
  if (ids.empty()) {
    ids = defaultSensorPolygons(scene, frame);
    if (ids.empty())
      throw InputError(scene.filePath +
                       ": no floor or desk top found for a sensor grid; name polygons with "
                       "--polygons ID,ID,...");
  }
  const int polygonCount = static_cast<int>(frame.polygons.size());
  for (int id : ids)
    if (id < 0 || id >= polygonCount)
      throw InputError("--polygons: " + std::to_string(id) + " is not a polygon of " +
                       scene.filePath + " (ids 0 to " + std::to_string(polygonCount - 1) + ")");

  // Lay out every grid first, so a bad spacing is refused before computing.
  std::vector<PolygonSummary> summaries;
  for (int id : ids) {
    const ScenePolygon& polygon = frame.polygons[static_cast<std::size_t>(id)];
    PolygonSummary s;
    s.polygonId = id;
    s.object = scene.objects[static_cast<std::size_t>(polygon.objectIndex)].name;
    s.indexInObject = polygon.indexInObject;
    s.grid = layoutSensorGrid(polygon, options.spacing, kMaxCellsPerPolygon);
    if (s.grid.points.empty()) {
      warn("polygon " + std::to_string(id) + " (" + s.object + " #" +
           std::to_string(s.indexInObject) + "): no grid cell centre lies inside it; skipped");
      continue;
    }
    summaries.push_back(std::move(s));
  }
  if (summaries.empty()) throw InputError(scene.filePath + ": no sensor point to compute");

  const ReferenceIrradiance reference(scene, frame);
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    PolygonSummary& s = summaries[k];
    const auto start = std::chrono::steady_clock::now();
    s.irradiance.reserve(s.grid.points.size());
    for (const SensorGrid::Point& p : s.grid.points)
      s.irradiance.push_back(reference.irradiance(p.position, s.polygonId));
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.min = HUGE_VAL;
    s.max = -HUGE_VAL;
    double sum = 0.0;
    for (double e : s.irradiance) {
      s.min = std::min(s.min, e);
      s.max = std::max(s.max, e);
      sum += e;
    }
    s.mean = sum / static_cast<double>(s.irradiance.size());
    std::cerr << "sensor-grid: [" << (k + 1) << "/" << summaries.size() << "] polygon "
              << s.polygonId << " (" << s.object << " #" << s.indexInObject << "): "
              << s.grid.points.size() << " points, " << s.grid.columns << " x " << s.grid.rows
              << " cells of " << formatValue(s.grid.cellWidth, "%.3g") << " x "
              << formatValue(s.grid.cellHeight, "%.3g") << " m, "
              << formatValue(s.seconds, "%.2f") << " s\n";
  }

  // Write everything into the staging folder, then move it into place.
  AtomicDirectory out(options.out);
  {
    std::vector<ProbePoint> points;
    std::vector<double> values;
    for (const PolygonSummary& s : summaries)
      for (std::size_t i = 0; i < s.grid.points.size(); ++i) {
        points.push_back({s.grid.points[i].position, s.polygonId, static_cast<int>(points.size()) + 1});
        values.push_back(s.irradiance[i]);
      }
    std::ofstream csv(out.file("sensor_grid.csv"), std::ios::binary);
    writeProbeResults(csv, points, values);
    csv.close();
    if (!csv) throw InputError(options.out + ": writing sensor_grid.csv failed");
  }

  nlohmann::ordered_json json;
  json["format"] = "penumbra-sensor-grid/1";
  json["scene"] = scene.filePath;
  json["frame"] = options.frame;
  json["units"] = "W/m^2 (lux when the scene's radiance is a luminance in cd/m^2)";
  json["method"] = "reference";
  json["spacing_rule"] = options.spacing > 0.0 ? "given" : "EN 12464-1: p = 0.2 * 5^log10(d)";
  json["polygons"] = nlohmann::ordered_json::array();
  for (PolygonSummary& s : summaries) {
    s.png = "sensor_grid_" + fourDigits(s.polygonId) + ".png";
    std::vector<double> raster(static_cast<std::size_t>(s.grid.columns) * s.grid.rows,
                               std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < s.grid.points.size(); ++i)
      raster[static_cast<std::size_t>(s.grid.cellIndex(s.grid.points[i]))] = s.irradiance[i];
    writeFalseColourPNG(out.file(s.png).string(), s.grid.columns, s.grid.rows, raster, s.min, s.max);

    nlohmann::ordered_json p;
    p["polygon_id"] = s.polygonId;
    p["object"] = s.object;
    p["index_in_object"] = s.indexInObject;
    p["point_count"] = s.grid.points.size();
    p["spacing"] = s.grid.spacing;
    p["cell_size"] = {s.grid.cellWidth, s.grid.cellHeight};
    p["grid"] = {s.grid.columns, s.grid.rows};
    p["u_axis"] = {s.grid.u.x, s.grid.u.y, s.grid.u.z};
    p["v_axis"] = {s.grid.v.x, s.grid.v.y, s.grid.v.z};
    p["corner"] = {s.grid.corner.x, s.grid.corner.y, s.grid.corner.z};
    p["E_mean"] = s.mean;
    p["E_min"] = s.min;
    p["E_max"] = s.max;
    if (s.mean > 0.0)
      p["U0"] = s.min / s.mean;
    else
      p["U0"] = nullptr;  // Emin / Ē is undefined in the dark
    p["image"] = s.png;
    p["image_range"] = {s.min, s.max};
    p["seconds"] = s.seconds;
    json["polygons"].push_back(std::move(p));
  }
  {
    std::ofstream summary(out.file("summary.json"), std::ios::binary);
    summary << json.dump(2) << '\n';
    summary.close();
    if (!summary) throw InputError(options.out + ": writing summary.json failed");
  }
  out.commit();

  // The summary table, on standard output.
  std::printf("%8s  %-16s %7s %9s %11s %11s %11s %6s\n", "polygon", "object", "points",
              "spacing", "E_mean", "E_min", "E_max", "U0");
  for (const PolygonSummary& s : summaries) {
    const std::string u0 = s.mean > 0.0 ? formatValue(s.min / s.mean, "%.3f") : "-";
    std::printf("%8d  %-16s %7zu %9.3f %11.5g %11.5g %11.5g %6s\n", s.polygonId,
                (s.object + " #" + std::to_string(s.indexInObject)).c_str(),
                s.grid.points.size(), s.grid.spacing, s.mean, s.min, s.max, u0.c_str());
  }
  std::printf("irradiance in W/m^2 (lux when radiance is a luminance); files in %s\n",
              options.out.c_str());
  return 0;
}

}  // namespace penumbra::batch
