#pragma once
// What every penumbra-batch subcommand shares: scene loading with warnings
// on standard error, frame checks, diagnostics formatting.

#include <string>
#include <utility>

#include "scene/SceneLoader.h"

namespace penumbra::batch {

/// Loads the scene with VTK's mesh readers and prints each loader warning as
/// a `warning: ` line on standard error. Throws SceneError.
Scene loadSceneReportingWarnings(const std::string& path);

/// Throws InputError naming the scene unless 0 <= k < scene.frameCount().
void checkFrame(const Scene& scene, int k);

/// The frames of `--frames A:B` (inclusive, both of the scene), or all of
/// them when `text` is empty. Throws InputError on anything else.
std::pair<int, int> parseFrameRange(const Scene& scene, const std::string& text);

/// Prints `warning: MESSAGE` (on one line) to standard error.
void warn(const std::string& message);

/// `text` with line breaks replaced by spaces (contract: one-line messages).
std::string oneLine(const std::string& text);

}  // namespace penumbra::batch
