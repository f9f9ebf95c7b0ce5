// penumbra-batch run SCENE --out DIR [--frames A:B] [--mode incremental|full]
// The discontinuity mesh (issue 3) does not exist yet: the arguments and the
// scene are checked in full, then the command refuses without writing.

#include <charconv>

#include "BatchCommands.h"
#include "BatchCommon.h"
#include "scene/SceneError.h"

#include <filesystem>

namespace penumbra::batch {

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

int runRun(const RunOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(options.out, ec) && !std::filesystem::is_directory(options.out, ec))
    throw InputError(options.out + ": exists and is not a folder");

  const Scene scene = loadSceneReportingWarnings(options.scene);
  if (!options.frames.empty()) {
    const auto colon = options.frames.find(':');
    if (colon == std::string::npos)
      throw InputError("--frames '" + options.frames + "': expected A:B with frame numbers A <= B");
    const int a = parseFrameNumber(options.frames.substr(0, colon), options.frames);
    const int b = parseFrameNumber(options.frames.substr(colon + 1), options.frames);
    if (a > b)
      throw InputError("--frames '" + options.frames + "': expected A:B with frame numbers A <= B");
    checkFrame(scene, a);
    checkFrame(scene, b);
  }
  throw UnsupportedError(
      "penumbra-batch run: the discontinuity mesh is not available yet (issue 3); use 'probe'");
}

}  // namespace penumbra::batch
