#include "BatchCommon.h"

#include <charconv>
#include <iostream>

#include "PenumbraSceneIO.h"
#include "scene/SceneError.h"

namespace penumbra::batch {

std::string oneLine(const std::string& text) {
  std::string line;
  line.reserve(text.size());
  for (char c : text) line += (c == '\n' || c == '\r') ? ' ' : c;
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

void warn(const std::string& message) { std::cerr << "warning: " << oneLine(message) << '\n'; }

Scene loadSceneReportingWarnings(const std::string& path) {
  SceneLoadResult loaded = loadSceneWithVTKMeshes(path);
  for (const std::string& w : loaded.warnings) warn(w);
  return std::move(loaded.scene);
}

void checkFrame(const Scene& scene, int k) {
  const int frames = scene.frameCount();
  if (k < 0 || k >= frames)
    throw InputError(scene.filePath + ": frame " + std::to_string(k) +
                     " does not exist (the scene has " + std::to_string(frames) +
                     (frames == 1 ? " frame: 0)" : " frames: 0 to " + std::to_string(frames - 1) + ")"));
}

namespace {

int parseFrameNumber(const std::string& text, const std::string& whole) {
  int value = -1;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (text.empty() || error != std::errc() || end != last || value < 0)
    throw InputError("--frames '" + whole + "': expected A:B with frame numbers A <= B");
  return value;
}

}  // namespace

std::pair<int, int> parseFrameRange(const Scene& scene, const std::string& text) {
  if (text.empty()) return {0, scene.frameCount() - 1};
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InputError("--frames '" + text + "': expected A:B with frame numbers A <= B");
  const int first = parseFrameNumber(text.substr(0, colon), text);
  const int last = parseFrameNumber(text.substr(colon + 1), text);
  if (first > last) throw InputError("--frames '" + text + "': expected A:B with frame numbers A <= B");
  checkFrame(scene, first);
  checkFrame(scene, last);
  return {first, last};
}

}  // namespace penumbra::batch
