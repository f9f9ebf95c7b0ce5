#pragma once
// Loads and validates a contract scene file. Mesh files are read through a
// MeshFileReader supplied by the caller (filters/ provides one built on VTK's
// readers), so that this layer stays free of VTK.

#include <functional>
#include <string>
#include <vector>

#include "scene/Scene.h"

namespace penumbra {

/// Polygon cells of a mesh file, in the reader's order. Throws SceneError
/// (naming the file) when the file is missing or unreadable. Non-polygon cells
/// are skipped; `warnings` receives one line for each kind skipped.
using MeshFileReader = std::function<std::vector<std::vector<Vec3>>(
    const std::string& path, std::vector<std::string>& warnings)>;

struct SceneLoadResult {
  Scene scene;
  std::vector<std::string> warnings;  ///< without the "warning: " prefix
};

/// Parses, resolves meshes relative to the scene file, numbers polygons,
/// validates everything the contract requires. Throws SceneError.
SceneLoadResult loadScene(const std::string& path, const MeshFileReader& readMesh);

/// Same, from JSON text; `path` is used in messages and to resolve meshes.
SceneLoadResult parseScene(const std::string& jsonText, const std::string& path,
                           const MeshFileReader& readMesh);

}  // namespace penumbra
