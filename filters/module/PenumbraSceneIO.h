#pragma once
// Scene loading with VTK's mesh readers: the MeshFileReader that
// algorithms/scene/SceneLoader.h asks its caller for, built on
// vtkPenumbraMeshFileReader, and loadScene() bound to it.

#include <string>

#include "penumbraFiltersModule.h"  // For export macro
#include "scene/SceneLoader.h"

namespace penumbra {

/// A MeshFileReader reading `.obj`, `.ply`, `.stl` and `.vtp` files through
/// vtkPenumbraMeshFileReader. It returns the polygon cells (triangles, quads,
/// polygons) in the reader's order, as doubles. Vertex and line cells are
/// skipped with the warning "PATH: N vertex/line cells ignored" (triangle
/// strips likewise, with their own line). A missing, unreadable or empty file
/// (no polygon cell) throws SceneError "PATH: cannot read mesh: REASON". VTK
/// prints nothing: its errors become the REASON.
PENUMBRAFILTERS_EXPORT MeshFileReader vtkMeshFileReader();

/// loadScene(path, vtkMeshFileReader()).
PENUMBRAFILTERS_EXPORT SceneLoadResult loadSceneWithVTKMeshes(const std::string& path);

}  // namespace penumbra
