cmake_minimum_required(VERSION 3.20)
# C is needed: Debian's VTK config looks for MPI's C component.
project(Penumbra VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(PENUMBRA_CCACHE ccache)
if(PENUMBRA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PENUMBRA_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${PENUMBRA_CCACHE})
endif()

option(PENUMBRA_BUILD_TESTS "Build the test suite" ON)
option(PENUMBRA_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(PENUMBRA_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PENUMBRA_BUILD_FUZZ "Build fuzz/: the soak runner, and the libFuzzer targets with clang" OFF)

if(PENUMBRA_SANITIZE)
  # Without the vptr check: CGAL's DCEL iterators downcast base records to
  # their derived type (reported, and suppressed in tools/ubsan.supp), and
  # each check costs the runtime a pipe and a write to probe memory, which
  # made the sanitized suite spend two thirds of its time in the kernel.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(PENUMBRA_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Coverage feedback for libFuzzer in every library the fuzz targets link.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(PENUMBRA_WARNINGS -Wall -Wextra -Wpedantic)

# CGAL without its thread support, in every target alike (the lazy kernel's
# layout depends on it). Thread-safe lazy numbers guard each first exact
# evaluation with std::call_once, and glibc's pthread_once then makes a
# futex syscall every time: 27 % of office-475's CPU time (frames 0-3, 34.0 s
# against 24.9 s). Nothing here runs geometry on two threads at once: the
# batch and the filters are single-threaded, and the app runs one
# computation at a time (app/gui/MainWindow.cpp says how).
add_compile_definitions(CGAL_HAS_NO_THREADS)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PenumbraDependencies)

add_subdirectory(algorithms)
add_subdirectory(filters)
add_subdirectory(app)
if(PENUMBRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PENUMBRA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(PENUMBRA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
