// penumbra-batch study SCENE --out DIR [--frames A:B] [--points N] ...: what
// accuracy costs in time (issue 7). Runs the accuracy study
// (algorithms/study/AccuracyStudy.h) and writes, staged and moved into
// place only when everything is done:
//   study.csv      one row per frame, method, parameter and point set
//   summary.json   medians over frames, the trade-off answers, the frames
//   accuracy-<set>-<statistic>.png   error vs time, log–log, Pareto front
//   frame_KKKK_methods.png (+ one PNG per panel)   irradiance and error maps
// Progress goes to standard error; the trade-off answers to standard output.

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>
#include <vtkChartXY.h>
#include <vtkNew.h>

#include "AtomicOutput.h"
#include "BatchCommands.h"
#include "BatchCommon.h"
#include "StudyCharts.h"
#include "StudyImages.h"
#include "scene/SceneError.h"
#include "study/AccuracyStudy.h"
#include "study/StudySummary.h"
#include "study/TradeOff.h"

namespace penumbra::batch {

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

void writeCsv(std::ostream& out, const study::AccuracyStudyResult& result) {
  out << "frame,method,parameter_name,parameter,point_set,points,non_finite,max_error,mean_error,p99_error,"
         "seconds,seconds_per_frame,result_bytes,peak_rss_bytes\n";
  for (const study::StudyRow& r : result.rows)
    out << r.frame << ',' << r.method << ',' << r.parameterName << ',' << number(r.parameter) << ','
        << r.pointSet << ',' << r.error.points << ',' << r.error.nonFinite << ',' << number(r.error.max) << ','
        << number(r.error.mean) << ',' << number(r.error.p99) << ',' << number(r.seconds) << ','
        << number(r.secondsPerFrame) << ',' << r.resultBytes << ',' << r.peakRssBytes << '\n';
}

nlohmann::ordered_json tradeOffJson(const study::TradeOff& t) {
  nlohmann::ordered_json j;
  j["point_set"] = t.pointSet;
  j["statistic"] = t.statistic;
  j["exact_seconds_per_frame"] = t.exactSeconds;
  j["exact_is_incremental"] = t.exactIsIncremental;
  j["monte_carlo_error_in_exact_time"] = t.monteCarloErrorInExactTime.available
                                             ? nlohmann::ordered_json(t.monteCarloErrorInExactTime.value)
                                             : nlohmann::ordered_json();
  j["monte_carlo_error_in_exact_time_extrapolated"] = t.monteCarloErrorInExactTime.extrapolated;
  j["target_error"] = t.targetError;
  j["monte_carlo_seconds_to_target"] = t.monteCarloSecondsToTarget.available
                                           ? nlohmann::ordered_json(t.monteCarloSecondsToTarget.value)
                                           : nlohmann::ordered_json();
  j["monte_carlo_seconds_to_target_extrapolated"] = t.monteCarloSecondsToTarget.extrapolated;
  j["times_longer_than_exact"] = t.timesLongerThanExact;
  return j;
}

/// Progress on standard error: a line when the stage changes.
class ProgressLines {
 public:
  bool operator()(const std::string& stage, double fraction) {
    if (stage == last_) return true;
    last_ = stage;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    char line[256];
    std::snprintf(line, sizeof line, "study: %3.0f %% at %.1f s: %s\n", 100.0 * fraction, seconds, stage.c_str());
    std::cerr << line << std::flush;
    return true;
  }

 private:
  std::string last_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

int runStudy(const StudyOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(options.out, ec) && !std::filesystem::is_directory(options.out, ec))
    throw InputError(options.out + ": exists and is not a folder");
  const Scene scene = loadSceneReportingWarnings(options.scene);

  study::AccuracyStudyOptions s;
  if (!options.frames.empty()) std::tie(s.firstFrame, s.lastFrame) = parseFrameRange(scene, options.frames);
  s.probePoints = options.points;
  s.boundaryPoints = options.boundaryPoints >= 0 ? options.boundaryPoints : options.points;
  s.vertexPoints = options.vertexPoints >= 0 ? options.vertexPoints : options.points;
  if (!options.tolerances.empty()) s.tolerances = options.tolerances;
  if (!options.spacings.empty()) s.uniformSpacings = options.spacings;
  if (!options.rays.empty()) s.raysPerPoint = options.rays;
  s.gridResolution = options.grid;
  s.fullEveryFrame = !options.fullFirstFrameOnly;
  s.uniformEveryFrame = options.uniformEveryFrame;
  s.seed = options.seed;
  s.imagePixels = options.imagePixels;
  s.imagePolygon = options.imagePolygon;
  if (s.imagePolygon >= scene.polygonCount())
    throw InputError(options.scene + ": --image-polygon " + std::to_string(s.imagePolygon) +
                     " is not a polygon (the scene has " + std::to_string(scene.polygonCount()) + ")");
  ProgressLines progress;
  s.progress = [&progress](const std::string& stage, double fraction) { return progress(stage, fraction); };

  const bool plots = options.plots && std::getenv("DISPLAY") && *std::getenv("DISPLAY");
  if (options.plots && !plots) warn("no X display (DISPLAY is not set): the error-vs-time plots are not drawn; run under 'xvfb-run -a'");

  AtomicDirectory out(options.out);  // before the long work: a bad --out fails at once
  const study::AccuracyStudyResult result = study::runAccuracyStudy(scene, s);
  const std::vector<study::MethodSummary> summaries = study::summarizeByMethod(result.rows);

  {
    std::ofstream csv(out.file("study.csv"), std::ios::binary);
    writeCsv(csv, result);
    csv.close();
    if (!csv) throw InputError(options.out + ": writing study.csv failed");
  }

  nlohmann::ordered_json summary;
  summary["scene"] = scene.filePath;
  summary["scene_maximum_irradiance"] = result.sceneMaximum;
  summary["errors_relative_to"] = "the largest exact vertex irradiance of the first frame";
  summary["points"] = {{"probe", s.probePoints}, {"boundary", s.boundaryPoints}, {"vertices", s.vertexPoints}};
  summary["seed"] = s.seed;
  summary["frames"] = nlohmann::ordered_json::array();
  for (const study::FrameSummary& f : result.frames)
    summary["frames"].push_back({{"frame", f.frame}, {"mesh_vertices", f.meshVertices},
                                 {"mesh_triangles", f.meshTriangles}, {"incremental", f.incremental}});
  summary["methods"] = nlohmann::ordered_json::array();
  for (const study::MethodSummary& m : summaries)
    summary["methods"].push_back({{"method", m.method}, {"parameter_name", m.parameterName},
                                  {"parameter", m.parameter}, {"point_set", m.pointSet}, {"frames", m.frames},
                                  {"median_seconds_per_frame", m.secondsPerFrame},
                                  {"median_max_error", m.maxError}, {"median_mean_error", m.meanError},
                                  {"median_p99_error", m.p99Error}, {"result_bytes", m.resultBytes}});
  summary["trade_off"] = nlohmann::ordered_json::array();
  for (const char* set : {"vertices", "probe", "boundary"}) {
    for (const char* statistic : {"p99", "mean", "max"}) {
      const study::TradeOff t = study::answerTradeOff(summaries, set, statistic);
      summary["trade_off"].push_back(tradeOffJson(t));
      if (std::string(statistic) == "max") continue;
      char line[400];
      std::snprintf(line, sizeof line,
                    "%-8s %-4s: exact %s %.3g s/frame; Monte Carlo in that time: %s%s; to reach %g %%: %s s%s = %.3gx exact\n",
                    set, statistic, t.exactIsIncremental ? "incremental" : "full", t.exactSeconds,
                    t.monteCarloErrorInExactTime.available ? (number(100.0 * t.monteCarloErrorInExactTime.value) + " %").c_str() : "n/a",
                    t.monteCarloErrorInExactTime.extrapolated ? " (extrapolated)" : "", 100.0 * t.targetError,
                    t.monteCarloSecondsToTarget.available ? number(t.monteCarloSecondsToTarget.value).c_str() : "n/a",
                    t.monteCarloSecondsToTarget.extrapolated ? " (extrapolated)" : "", t.timesLongerThanExact);
      std::cout << line;
    }
  }

  if (plots) {
    for (const char* set : {"vertices", "probe", "boundary"}) {
      for (const char* statistic : {"p99", "max"}) {
        vtkNew<vtkChartXY> chart;
        const std::string title = std::filesystem::path(scene.filePath).filename().string() + ": " + statistic +
                                  " error at " + (std::string(set) == "vertices" ? "mesh vertices"
                                                  : std::string(set) == "probe" ? "random points"
                                                                                : "points near shadow boundaries");
        charts::fillErrorTimeChart(chart, summaries, set, statistic, title);
        charts::writeChartPNG(chart, out.file(std::string("accuracy-") + set + "-" + statistic + ".png").string(), 900, 600);
      }
    }
  }
  const charts::StudyImageFiles images = charts::writeStudyImages(out.file("").string(), result.image, result.sceneMaximum);
  if (!images.combined.empty()) {
    nlohmann::ordered_json j;
    j["frame"] = result.image.frame;
    j["polygon"] = result.image.polygonId;
    j["columns"] = result.image.labels;
    j["picture"] = images.combined;
    j["irradiance_range"] = "0 .. the exact panel's maximum";
    j["error_range_relative"] = images.errorRange;
    summary["images"] = j;
  }
  {
    std::ofstream json(out.file("summary.json"), std::ios::binary);
    json << summary.dump(2) << '\n';
    json.close();
    if (!json) throw InputError(options.out + ": writing summary.json failed");
  }
  out.commit();
  return 0;
}

}  // namespace penumbra::batch
