#include "BatchCommon.h"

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

}  // namespace penumbra::batch
