# penumbra-batch end to end: one line per test (name, expectations, command).
set(PENUMBRA_MESH_SCENE ${PENUMBRA_TEST_DATA_DIR}/meshes/mesh-scene.scene.json)
set(PENUMBRA_APP_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Appends -DKEY=VALUE to `defs` in the caller, VALUE the list ARGN with its
# ;s escaped so that add_test keeps it one argument. (A function, not a
# macro: macros re-parse their arguments and eat regex backslashes.)
function(penumbra_define key)
  string(REPLACE ";" "\\;" value "${ARGN}")
  # Quoted: re-expanding the list unquoted would undo the escapes.
  set(defs "${defs};-D${key}=${value}" PARENT_SCOPE)
endfunction()

# penumbra_batch_test(NAME <name> [EXPECT_EXIT 0|nonzero|N] [ONE_ERROR_LINE]
#   [STDOUT_REGEX r] [STDERR_REGEX r] [MUST_EXIST p...] [MUST_NOT_EXIST p...]
#   [ONLY_FILES f...] ARGS <penumbra-batch arguments...>)
function(penumbra_batch_test)
  cmake_parse_arguments(T "ONE_ERROR_LINE" "NAME;EXPECT_EXIT;STDOUT_REGEX;STDERR_REGEX"
    "MUST_EXIST;MUST_NOT_EXIST;ONLY_FILES;ARGS" ${ARGN})
  if(NOT DEFINED T_EXPECT_EXIT)
    set(T_EXPECT_EXIT 0)
  endif()
  set(defs "")
  penumbra_define(COMMAND "$<TARGET_FILE:penumbra-batch>" ${T_ARGS})
  penumbra_define(WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}/work/${T_NAME}")
  penumbra_define(EXPECT_EXIT "${T_EXPECT_EXIT}")
  penumbra_define(ONE_ERROR_LINE "${T_ONE_ERROR_LINE}")
  foreach(key STDOUT_REGEX STDERR_REGEX MUST_EXIST MUST_NOT_EXIST)
    if(DEFINED T_${key})
      penumbra_define(${key} ${T_${key}})
    endif()
  endforeach()
  if("ONLY_FILES" IN_LIST T_KEYWORDS_MISSING_VALUES)
    set(defs "${defs};-DONLY_FILES=")
  elseif(DEFINED T_ONLY_FILES)
    penumbra_define(ONLY_FILES ${T_ONLY_FILES})
  endif()
  add_test(NAME penumbra_batch.${T_NAME}
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunBatch.cmake)
endfunction()

# --help on the program and on every subcommand.
penumbra_batch_test(NAME help STDOUT_REGEX "probe.*run.*sensor-grid" ARGS --help)
foreach(sub probe run sensor-grid check)
  penumbra_batch_test(NAME help.${sub} STDOUT_REGEX "Usage: penumbra-batch ${sub}" ARGS ${sub} --help)
endforeach()

# Bad usage: one error line, exit 2.
penumbra_batch_test(NAME usage.no-subcommand EXPECT_EXIT 2 ONE_ERROR_LINE ARGS)
penumbra_batch_test(NAME usage.probe-without-frame EXPECT_EXIT 2 ONE_ERROR_LINE
  STDERR_REGEX "--frame is required"
  ARGS probe ${PENUMBRA_MESH_SCENE} --points ${PENUMBRA_APP_DATA}/on-floor.points.csv)
penumbra_batch_test(NAME usage.run-bad-mode EXPECT_EXIT 2 ONE_ERROR_LINE ONLY_FILES
  ARGS run ${PENUMBRA_MESH_SCENE} --out out --mode sometimes)

# run: the tiny scene's two frames; the refusals create nothing.
set(PENUMBRA_TINY_SCENE ${PENUMBRA_TEST_DATA_DIR}/scenes/tiny-box.scene.json)

# check: the tiny scene's frame 1 is complete and its backprojections are the clipping.
penumbra_batch_test(NAME check.tiny
  STDOUT_REGEX "check: 0 of [1-9][0-9]* faces hold two aspects; 0 of [1-9][0-9]* backprojections differ from the whole clipping in aspect, 0 in value \\(0 of the differences within the chord band\\)"
  ONLY_FILES out out/faces_with_two_aspects.csv out/backprojection_differences.csv out/summary.json
  ARGS check ${PENUMBRA_TINY_SCENE} --out out --frame 1)
penumbra_batch_test(NAME check.bad-receiver EXPECT_EXIT 1 ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "--receivers: no polygon 99"
  ARGS check ${PENUMBRA_TINY_SCENE} --out out --receivers 99)
penumbra_batch_test(NAME run.full
  STDERR_REGEX "run: frame 0 \\(full\\): .*run: frame 1 \\(full\\): "
  ONLY_FILES out out/frame_0000.vtp out/frame_0000_edges.vtp out/frame_0001.vtp out/frame_0001_edges.vtp
             out/stats.json
  ARGS run ${PENUMBRA_TINY_SCENE} --out out --mode full)
penumbra_batch_test(NAME run.incremental
  STDERR_REGEX "^run: frame 0 \\(full\\): .*run: frame 1 \\(incremental\\): "
  ONLY_FILES out out/frame_0000.vtp out/frame_0000_edges.vtp out/frame_0001.vtp out/frame_0001_edges.vtp
             out/stats.json
  ARGS run ${PENUMBRA_TINY_SCENE} --out out --tolerance 0)
penumbra_batch_test(NAME run.frames-reversed EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "--frames '1:0': expected A:B"
  ARGS run ${PENUMBRA_TINY_SCENE} --out out --frames 1:0)
penumbra_batch_test(NAME run.bad-tolerance EXPECT_EXIT 2 ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "--tolerance"
  ARGS run ${PENUMBRA_TINY_SCENE} --out out --tolerance -0.5)
penumbra_batch_test(NAME run.out-is-a-file EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "exists and is not a folder"
  ARGS run ${PENUMBRA_TINY_SCENE} --out ${PENUMBRA_TINY_SCENE})
penumbra_batch_test(NAME run.frames-out-of-range EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "frame 4 does not exist"
  ARGS run ${PENUMBRA_MESH_SCENE} --out out --frames 0:4)
penumbra_batch_test(NAME run.frames-malformed EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "--frames '2-3'"
  ARGS run ${PENUMBRA_MESH_SCENE} --out out --frames 2-3)

# probe
penumbra_batch_test(NAME probe.stdout
  STDOUT_REGEX "^x,y,z,polygon_id,irradiance\n1,1,0,0,[0-9.e+-]+\n0.25,0.5,0.75,1,[0-9.e+-]+\n3.5,-1.5,0,0,[0-9.e+-]+\n$"
  ONLY_FILES
  ARGS probe ${PENUMBRA_MESH_SCENE} --frame 0 --points ${PENUMBRA_APP_DATA}/on-floor.points.csv)
penumbra_batch_test(NAME probe.out-file ONLY_FILES result.csv
  ARGS probe ${PENUMBRA_MESH_SCENE} --frame 0 --points ${PENUMBRA_APP_DATA}/on-floor.points.csv
       --out result.csv --method reference)
penumbra_batch_test(NAME probe.bad-row EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "bad-row3.points.csv: row 3: "
  ARGS probe ${PENUMBRA_MESH_SCENE} --frame 0 --points ${PENUMBRA_APP_DATA}/bad-row3.points.csv
       --out result.csv)
penumbra_batch_test(NAME probe.frame-out-of-range EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "frame 1 does not exist"
  ARGS probe ${PENUMBRA_MESH_SCENE} --frame 1 --points ${PENUMBRA_APP_DATA}/on-floor.points.csv
       --out result.csv)
penumbra_batch_test(NAME probe.missing-scene EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "no-such.scene.json"
  ARGS probe no-such.scene.json --frame 0 --points ${PENUMBRA_APP_DATA}/on-floor.points.csv
       --out result.csv)

# sensor-grid: the floor by default; an explicit polygon list; bad ids.
penumbra_batch_test(NAME sensor-grid.default
  STDOUT_REGEX "polygon.*E_mean.*\n +0  floor #0 "
  ONLY_FILES grid grid/sensor_grid.csv grid/sensor_grid_0000.png grid/summary.json
  ARGS sensor-grid ${PENUMBRA_MESH_SCENE} --out grid)
penumbra_batch_test(NAME sensor-grid.polygons
  ONLY_FILES grid grid/sensor_grid.csv grid/sensor_grid_0000.png grid/sensor_grid_0001.png
             grid/summary.json
  ARGS sensor-grid ${PENUMBRA_MESH_SCENE} --out grid --polygons 1,0 --spacing 0.25)
penumbra_batch_test(NAME sensor-grid.bad-polygon EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "--polygons: 7 is not a polygon"
  ARGS sensor-grid ${PENUMBRA_MESH_SCENE} --out grid --polygons 0,7)

# Malformed scenes and points files: refused, nothing written.
include(${CMAKE_CURRENT_SOURCE_DIR}/BadInput.cmake)

# penumbra_batch_tests: gtests that run penumbra-batch and read its files back
# (VTK's XML reader, nlohmann) against the reference path.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
file(GLOB PENUMBRA_BATCH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(penumbra_batch_tests ${PENUMBRA_BATCH_TESTS})
add_dependencies(penumbra_batch_tests penumbra-batch)
target_link_libraries(penumbra_batch_tests PRIVATE penumbra_allocator
  Penumbra::Filters
  Penumbra::algorithms
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_options(penumbra_batch_tests PRIVATE -Wall -Wextra)
target_include_directories(penumbra_batch_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(penumbra_batch_tests PRIVATE
  PENUMBRA_BATCH_EXECUTABLE="$<TARGET_FILE:penumbra-batch>"
  PENUMBRA_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/gtest-work"
  PENUMBRA_TEST_DATA_DIR="${PENUMBRA_TEST_DATA_DIR}"
  PENUMBRA_SHARED_DIR="${PENUMBRA_SHARED_DIR}")
vtk_module_autoinit(TARGETS penumbra_batch_tests MODULES Penumbra::Filters)
# The shared examples build a whole discontinuity mesh per frame: minutes.
gtest_discover_tests(penumbra_batch_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800)

# study: the accuracy study on the tiny scene (the gtest StudyCommand reads
# its CSV); bad input gives one line and leaves nothing; the plots under X.
penumbra_batch_test(NAME study.bad-rays EXPECT_EXIT 2 ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "--rays"
  ARGS study ${PENUMBRA_TINY_SCENE} --out out --rays 16,0)
penumbra_batch_test(NAME study.frames-out-of-range EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "tiny-box.scene.json: frame 2 does not exist"
  ARGS study ${PENUMBRA_TINY_SCENE} --out out --frames 0:2)
penumbra_batch_test(NAME study.missing-scene EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "no-such.scene.json"
  ARGS study no-such.scene.json --out out)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  set(defs "")
  penumbra_define(COMMAND ${XVFB_RUN} -a $<TARGET_FILE:penumbra-batch> study ${PENUMBRA_TINY_SCENE} --out out
    --points 100 --tolerances 0.1,0.01 --spacings 0.4 --rays 16,256 --image-pixels 20)
  penumbra_define(WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}/work/study.plots")
  penumbra_define(EXPECT_EXIT 0)
  penumbra_define(STDOUT_REGEX "vertices +p99 +: exact incremental")
  penumbra_define(MUST_EXIST out/study.csv out/summary.json out/accuracy-vertices-p99.png
    out/accuracy-probe-max.png out/accuracy-boundary-p99.png out/frame_0001_methods.png)
  add_test(NAME penumbra_batch.study.plots
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunBatch.cmake)
else()
  add_test(NAME penumbra_batch.study.plots COMMAND ${CMAKE_COMMAND} -E echo "skipped: xvfb-run not found")
endif()
