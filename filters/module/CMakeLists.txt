# The Penumbra::Filters module: one public VTK class per header (CLASSES), plus
# plain-function headers that bridge the VTK-free algorithms/ layer.
set(classes
  vtkPenumbraMeshFileReader)

set(sources
  PenumbraFalseColour.cxx
  PenumbraSceneIO.cxx)

set(headers
  PenumbraFalseColour.h
  PenumbraSceneIO.h)

vtk_module_add_module(Penumbra::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  HEADERS ${headers})

# PenumbraSceneIO.h exposes penumbra::MeshFileReader and SceneLoadResult.
vtk_module_link(Penumbra::Filters PUBLIC Penumbra::algorithms)
# VTK's macros (vtkTypeMacro(...);) are not -Wpedantic clean.
vtk_module_compile_options(Penumbra::Filters PRIVATE -Wall -Wextra)
