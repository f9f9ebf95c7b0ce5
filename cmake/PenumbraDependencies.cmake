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

# The exact geometry allocates and frees a small object for every lazy
# number and construction: tcmalloc's thread caches made office-475 frames
# a quarter (full) to a third (update) faster than glibc's malloc (docs/
# incremental-update.md, session 20). Executables only (penumbra_link_allocator):
# a library that brought its own malloc into a host such as ParaView would
# free memory the host's malloc gave out. Not with the sanitizers, which
# replace malloc themselves.
option(PENUMBRA_USE_TCMALLOC "Link the executables with tcmalloc (Debian: libgoogle-perftools-dev)" ON)
add_library(penumbra_allocator INTERFACE)
if(PENUMBRA_USE_TCMALLOC AND NOT PENUMBRA_SANITIZE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TCMALLOC_MINIMAL libtcmalloc_minimal)
  if(NOT TCMALLOC_MINIMAL_FOUND)
    message(FATAL_ERROR "PENUMBRA_USE_TCMALLOC is ON but libtcmalloc_minimal was not found: install "
                        "libgoogle-perftools-dev (tools/bootstrap.sh does) or configure with -DPENUMBRA_USE_TCMALLOC=OFF")
  endif()
  # --no-as-needed: nothing calls into it by name, it replaces malloc.
  target_link_options(penumbra_allocator INTERFACE "LINKER:--no-as-needed")
  target_link_libraries(penumbra_allocator INTERFACE ${TCMALLOC_MINIMAL_LINK_LIBRARIES})
  target_compile_options(penumbra_allocator INTERFACE -fno-builtin-malloc -fno-builtin-calloc
                                                      -fno-builtin-realloc -fno-builtin-free)
  message(STATUS "Penumbra: executables use tcmalloc (${TCMALLOC_MINIMAL_LINK_LIBRARIES})")
endif()
