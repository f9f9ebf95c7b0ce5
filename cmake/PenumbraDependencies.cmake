# Every dependency comes from Debian 12 packages (see README.md).
find_package(CGAL 5.5 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# CONFIG: CGAL ships a FindOpenMesh.cmake that breaks on Debian's layout.
find_package(OpenMesh CONFIG REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
if(PENUMBRA_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(PENUMBRA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
