# One gtest binary per layer, tests in a tree mirroring the sources.
set(PENUMBRA_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(PENUMBRA_SOURCE_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(PENUMBRA_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)
include(GoogleTest)

file(GLOB_RECURSE PENUMBRA_ALGORITHM_TESTS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/algorithms/*.cpp)
add_executable(penumbra_algorithms_tests ${PENUMBRA_ALGORITHM_TESTS})
target_link_libraries(penumbra_algorithms_tests PRIVATE penumbra_allocator Penumbra::algorithms GTest::gtest_main)
target_include_directories(penumbra_algorithms_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_options(penumbra_algorithms_tests PRIVATE ${PENUMBRA_WARNINGS})
target_compile_definitions(penumbra_algorithms_tests PRIVATE
  PENUMBRA_TEST_DATA_DIR="${PENUMBRA_TEST_DATA_DIR}"
  PENUMBRA_SOURCE_DATA_DIR="${PENUMBRA_SOURCE_DATA_DIR}"
  PENUMBRA_SHARED_DIR="${PENUMBRA_SHARED_DIR}")
gtest_discover_tests(penumbra_algorithms_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(filters)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(gui)
