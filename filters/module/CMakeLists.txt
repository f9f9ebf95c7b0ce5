# The Penumbra::Filters module: one public VTK class per header (CLASSES), plus
# plain-function headers that bridge the VTK-free algorithms/ layer.
set(classes
  vtkPenumbraBackprojectionIrradiance
  vtkPenumbraMeshFileReader
  vtkPenumbraMeshUpdate
  vtkPenumbraMotionVolume
  vtkPenumbraSceneHandle
  vtkPenumbraSceneSource
  vtkPenumbraShadowState
  vtkPenumbraSurfaceIndex)

set(sources
  PenumbraFalseColour.cxx
  PenumbraMeshIO.cxx
  PenumbraPipelineData.cxx
  PenumbraSceneIO.cxx)

set(headers
  PenumbraFalseColour.h
  PenumbraMeshIO.h
  PenumbraPipelineData.h
  PenumbraSceneIO.h)

vtk_module_add_module(Penumbra::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  HEADERS ${headers})

# PenumbraSceneIO.h and PenumbraMeshIO.h expose algorithms/ types (MeshFileReader,
# SceneLoadResult, LitTriangle, ReceiverMesh).
vtk_module_link(Penumbra::Filters PUBLIC Penumbra::algorithms)
# VTK's macros (vtkTypeMacro(...);) are not -Wpedantic clean.
vtk_module_compile_options(Penumbra::Filters PRIVATE -Wall -Wextra)
