# penumbra_filters_tests: the VTK layer (filters/), one gtest binary.
# VTK targets are imported per directory: ask for the ones used here.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage IOXML)

file(GLOB PENUMBRA_FILTER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(penumbra_filters_tests ${PENUMBRA_FILTER_TESTS})
target_link_libraries(penumbra_filters_tests PRIVATE
  Penumbra::Filters
  Penumbra::algorithms
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOImage   # vtkPNGReader, to read the false-colour pictures back
  VTK::IOXML     # vtkXMLPolyDataReader, to read the mesh files back
  GTest::gtest_main)
target_compile_options(penumbra_filters_tests PRIVATE -Wall -Wextra)
target_include_directories(penumbra_filters_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(penumbra_filters_tests PRIVATE
  PENUMBRA_TEST_DATA_DIR="${PENUMBRA_TEST_DATA_DIR}"
  PENUMBRA_SHARED_DIR="${PENUMBRA_SHARED_DIR}")
vtk_module_autoinit(TARGETS penumbra_filters_tests MODULES Penumbra::Filters VTK::IOImage)
gtest_discover_tests(penumbra_filters_tests DISCOVERY_TIMEOUT 60)
