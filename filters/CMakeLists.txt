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

# Python wrapping (vtk_module_wrap_python below) with Debian's python3-vtk9.
option(PENUMBRA_WRAP_PYTHON "Wrap Penumbra::Filters for Python (needs python3-vtk9, python3-dev)" ON)
if(PENUMBRA_WRAP_PYTHON)
  # Debian's VTK is built against /usr/bin/python3; a python3 found first on
  # PATH (pyenv, a virtual environment) would not match its wrapping.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(VTK 9.1 REQUIRED COMPONENTS Python WrappingPythonCore)
  if(NOT VTK_WRAP_PYTHON)
    message(FATAL_ERROR "PENUMBRA_WRAP_PYTHON: this VTK has no Python wrapping (install python3-vtk9)")
  endif()
endif()

# Static, like Penumbra::algorithms (VTK 9.1 reads the variable, not an
# argument; set here it stays in this directory), and position independent
# so that the Python module (a shared object) can link it.
set(BUILD_SHARED_LIBS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
vtk_module_build(
  MODULES             ${penumbra_filter_modules}
  PACKAGE             PenumbraFilters
  INSTALL_HEADERS     OFF
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/penumbra"
  ENABLE_WRAPPING     ${PENUMBRA_WRAP_PYTHON})

# The Python package `penumbra` in <build>/python: put that folder on
# PYTHONPATH, then `from penumbra import vtkPenumbraSceneSource` (VTK's own
# modules come from python3-vtk9). The extension module links the static
# Penumbra::Filters and Penumbra::algorithms, so it needs nothing else of
# this build at run time.
if(PENUMBRA_WRAP_PYTHON)
  set(PENUMBRA_PYTHON_DIR "${CMAKE_BINARY_DIR}/python" CACHE INTERNAL "")
  set(PENUMBRA_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE INTERNAL "")
  # The wrapping warns about shared Python modules over static VTK modules
  # (no C++ SDK for them); here only Python uses the module, so say shared.
  set(BUILD_SHARED_LIBS ON)
  vtk_module_wrap_python(
    MODULES             ${penumbra_filter_modules}
    TARGET              Penumbra::FiltersPython
    PYTHON_PACKAGE      penumbra
    MODULE_DESTINATION  python
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF)
  set(BUILD_SHARED_LIBS OFF)
  file(WRITE "${PENUMBRA_PYTHON_DIR}/penumbra/__init__.py"
    "\"\"\"Penumbra's VTK filters: exact soft shadows as a demand-driven VTK pipeline.\"\"\"\n"
    "from .penumbraFilters import *  # noqa: F401,F403\n")
endif()
