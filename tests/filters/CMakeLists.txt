# penumbra_filters_tests: the VTK layer (filters/), one gtest binary.
# VTK targets are imported per directory: ask for the ones used here.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage IOXML)

file(GLOB PENUMBRA_FILTER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(penumbra_filters_tests ${PENUMBRA_FILTER_TESTS})
target_link_libraries(penumbra_filters_tests PRIVATE penumbra_allocator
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
  PENUMBRA_SHARED_DIR="${PENUMBRA_SHARED_DIR}"
  PENUMBRA_FILTER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
vtk_module_autoinit(TARGETS penumbra_filters_tests MODULES Penumbra::Filters VTK::IOImage)
# Prefixed so that `ctest -R filters` runs this layer (with the Python tests below).
gtest_discover_tests(penumbra_filters_tests TEST_PREFIX "filters." DISCOVERY_TIMEOUT 60)

# The pipeline from Python (Debian's VTK wrapping, /usr/bin/python3): the
# `penumbra` package of <build>/python, values checked against
# `penumbra-batch probe --method reference`; and the isolux example.
if(PENUMBRA_WRAP_PYTHON)
  set(PENUMBRA_PYTHON_ENV "PYTHONPATH=${PENUMBRA_PYTHON_DIR}" "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME filters_python_pipeline
    COMMAND ${PENUMBRA_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pipeline.py
      --batch $<TARGET_FILE:penumbra-batch>
      --scene ${CMAKE_CURRENT_SOURCE_DIR}/data/slab-steps.scene.json)
  add_test(NAME filters_python_isolux_example
    COMMAND ${PENUMBRA_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_isolux_example.py
      --example ${PROJECT_SOURCE_DIR}/examples/isolux.py
      --scene ${PENUMBRA_TEST_DATA_DIR}/scenes/tiny-box.scene.json
      --out ${CMAKE_CURRENT_BINARY_DIR}/isolux)
  set_tests_properties(filters_python_pipeline filters_python_isolux_example PROPERTIES
    ENVIRONMENT "${PENUMBRA_PYTHON_ENV}" TIMEOUT 120)
endif()
