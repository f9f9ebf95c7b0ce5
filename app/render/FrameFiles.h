#pragma once
// Reading what penumbra-batch wrote (shared/scene-format.md §2) and the
// lights of a scene file (§1), checked enough that a wrong file gives one
// clear error instead of an empty picture.

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace penumbra::render {

/// A VTK XML PolyData file (.vtp). `role` names it in messages ("mesh",
/// "edges"). Throws InputError when it is missing, not a .vtp, or unreadable.
vtkSmartPointer<vtkPolyData> readPolyDataFile(const std::string& path, const std::string& role);

/// The mesh file: triangles (polygon cells), point data `Irradiance` when
/// `needIrradiance`; cell data `PolygonId` is used when present.
vtkSmartPointer<vtkPolyData> readMeshFile(const std::string& path, bool needIrradiance);

/// The edges file: line cells with cell data `EventType`.
vtkSmartPointer<vtkPolyData> readEdgesFile(const std::string& path);

using LightOutline = std::vector<std::array<double, 3>>;

/// The `polygon` of every entry of the scene's `lights` (nothing else of
/// the scene is read). Throws InputError naming the file and the light.
std::vector<LightOutline> readSceneLights(const std::string& path);

}  // namespace penumbra::render
