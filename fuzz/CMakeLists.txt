# Robustness tools (issue 8), outside the default build and CI:
#   penumbra-soak            long random-motion run, any compiler (tools/soak.sh)
#   penumbra_fuzz_scene_loader, penumbra_fuzz_geometry
#                            libFuzzer targets, clang only (Debian 12: clang 14; tools/fuzz.sh)
#   penumbra_fuzz_geometry_random
#                            the geometry target on random inputs, other compilers
add_executable(penumbra-soak SoakRunner.cpp)
target_link_libraries(penumbra-soak PRIVATE penumbra_allocator Penumbra::algorithms)
target_compile_options(penumbra-soak PRIVATE ${PENUMBRA_WARNINGS})

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Without libFuzzer: the geometry target driven by random inputs (no
  # coverage guidance), so that the geometry core can be fuzzed with any compiler.
  add_executable(penumbra_fuzz_geometry_random Fuzz_geometry.cpp RandomDriver.cpp)
  target_link_libraries(penumbra_fuzz_geometry_random PRIVATE Penumbra::algorithms)
  target_compile_options(penumbra_fuzz_geometry_random PRIVATE ${PENUMBRA_WARNINGS})
  target_compile_definitions(penumbra_fuzz_geometry_random PRIVATE
    PENUMBRA_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  message(STATUS "fuzz/: the libFuzzer targets need clang; soak runner and random geometry driver only")
  return()
endif()

# The loader target needs only the scene model and validation: its own small
# library of those sources, so that it builds in a fraction of the time.
file(GLOB PENUMBRA_SCENE_SOURCES ${PROJECT_SOURCE_DIR}/algorithms/scene/*.cpp
  ${PROJECT_SOURCE_DIR}/algorithms/geometry/*.cpp)
add_library(penumbra_fuzz_scene_core STATIC ${PENUMBRA_SCENE_SOURCES})
target_include_directories(penumbra_fuzz_scene_core PUBLIC ${PROJECT_SOURCE_DIR}/algorithms)
target_link_libraries(penumbra_fuzz_scene_core PUBLIC CGAL::CGAL nlohmann_json::nlohmann_json)

foreach(target scene_loader geometry)
  add_executable(penumbra_fuzz_${target} Fuzz_${target}.cpp)
  if(target STREQUAL "scene_loader")
    target_link_libraries(penumbra_fuzz_${target} PRIVATE penumbra_fuzz_scene_core)
  else()
    target_link_libraries(penumbra_fuzz_${target} PRIVATE Penumbra::algorithms)
  endif()
  target_compile_options(penumbra_fuzz_${target} PRIVATE ${PENUMBRA_WARNINGS})
  target_link_options(penumbra_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(penumbra_fuzz_${target} PRIVATE
    PENUMBRA_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()

# Under PENUMBRA_SANITIZE, the scene layer's tests (loader, validation, probe
# points, transforms: the bad-input tests among them) against the small scene
# library: a sanitized run that builds in minutes, where the whole
# penumbra_algorithms_tests takes the whole library.
if(PENUMBRA_SANITIZE AND PENUMBRA_BUILD_TESTS)
  file(GLOB PENUMBRA_SCENE_TESTS ${PROJECT_SOURCE_DIR}/tests/algorithms/scene/*.cpp)
  add_executable(penumbra_sanitized_scene_tests ${PENUMBRA_SCENE_TESTS})
  target_link_libraries(penumbra_sanitized_scene_tests PRIVATE penumbra_fuzz_scene_core GTest::gtest_main)
  target_include_directories(penumbra_sanitized_scene_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(penumbra_sanitized_scene_tests PRIVATE
    PENUMBRA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    PENUMBRA_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    PENUMBRA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
