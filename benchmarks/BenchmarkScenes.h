#pragma once
// The scenes the benchmarks load from data/ (all inline: no mesh files).

#include <string>
#include <vector>

#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra::bench {

inline Scene loadInline(const std::string& name) {
  return loadScene(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/" + name,
                   [](const std::string& path, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
                     throw SceneError(path + ": the benchmark scenes are inline");
                   })
      .scene;
}

}  // namespace penumbra::bench
