# filters/: Penumbra's VTK layer, built as a VTK module (Penumbra::Filters,
# library penumbraFilters) so that a ParaView plugin can later wrap the same
# classes. The module itself lives in module/ (vtk_module_build adds the
# folder holding vtk.module as a subdirectory, so it cannot be this one).
#
# Rendering is deliberately absent: everything here works headless.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonMisc    # vtkErrorCode
  IOGeometry    # vtkOBJReader, vtkSTLReader
  IOPLY         # vtkPLYReader
  IOXML         # vtkXMLPolyDataReader
  IOImage       # vtkPNGWriter
  ImagingCore)  # vtkImageMapToColors

include(GNUInstallDirs)

vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES   Penumbra::Filters
  PROVIDES_MODULES  penumbra_filter_modules
  HIDE_MODULES_FROM_CACHE ON
  ENABLE_TESTS      OFF)  # tests are gtest, in tests/filters/

# Static, like Penumbra::algorithms (VTK 9.1 reads the variable, not an
# argument; set here it stays in this directory).
set(BUILD_SHARED_LIBS OFF)
vtk_module_build(
  MODULES             ${penumbra_filter_modules}
  PACKAGE             PenumbraFilters
  INSTALL_HEADERS     OFF
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/penumbra"
  ENABLE_WRAPPING     OFF)
