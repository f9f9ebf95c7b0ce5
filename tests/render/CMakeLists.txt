# penumbra-render end to end: a fixture of tiny frame files written by
# make-render-fixture, then one line per test. Tests that draw run under
# xvfb-run (Debian's VTK renders through X only) and are skipped without it;
# the usage and input checks come before any drawing and run everywhere.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage IOXML)

add_executable(make-render-fixture MakeRenderFixture.cpp)
target_link_libraries(make-render-fixture PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_options(make-render-fixture PRIVATE ${PENUMBRA_WARNINGS})
add_executable(check-picture CheckPicture.cpp)
target_link_libraries(check-picture PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
target_compile_options(check-picture PRIVATE ${PENUMBRA_WARNINGS})

set(PENUMBRA_RENDER_FIXTURE ${CMAKE_CURRENT_BINARY_DIR}/fixture)
add_test(NAME penumbra_render.fixture
  COMMAND $<TARGET_FILE:make-render-fixture> ${PENUMBRA_RENDER_FIXTURE})
set_tests_properties(penumbra_render.fixture PROPERTIES FIXTURES_SETUP penumbra_render_fixture)

find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(STATUS "xvfb-run not found: the penumbra-render picture tests will be skipped "
                 "(tools/bootstrap.sh installs xvfb and xauth)")
endif()

# Appends -DKEY=VALUE to `defs` in the caller, VALUE the list ARGN with its
# ;s escaped so that add_test keeps it one argument.
function(penumbra_render_define key)
  string(REPLACE ";" "\\;" value "${ARGN}")
  set(defs "${defs};-D${key}=${value}" PARENT_SCOPE)
endfunction()

# penumbra_render_test(NAME <name> [DRAWS] [EXPECT_EXIT 0|nonzero|N] [ONE_ERROR_LINE]
#   [STDOUT_REGEX r] [STDERR_REGEX r] [PICTURE file SIZE WxH] [MUST_NOT_EXIST p...]
#   ARGS <penumbra-render arguments...>)
# DRAWS: the test renders, so it runs under xvfb-run, or is skipped.
function(penumbra_render_test)
  cmake_parse_arguments(T "DRAWS;ONE_ERROR_LINE" "NAME;EXPECT_EXIT;STDOUT_REGEX;STDERR_REGEX;PICTURE;SIZE"
    "MUST_NOT_EXIST;ARGS" ${ARGN})
  set(name penumbra_render.${T_NAME})
  if(T_DRAWS AND NOT XVFB_RUN)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "skipped: xvfb-run not found")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
    return()
  endif()
  if(NOT DEFINED T_EXPECT_EXIT)
    set(T_EXPECT_EXIT 0)
  endif()
  set(command $<TARGET_FILE:penumbra-render> ${T_ARGS})
  if(T_DRAWS)
    # -a: a free display number; -s: a 24-bit screen for exact colours.
    set(command ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${command})
  endif()
  set(defs "")
  penumbra_render_define(COMMAND ${command})
  penumbra_render_define(WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}/work/${T_NAME}")
  penumbra_render_define(EXPECT_EXIT "${T_EXPECT_EXIT}")
  penumbra_render_define(ONE_ERROR_LINE "${T_ONE_ERROR_LINE}")
  foreach(key STDOUT_REGEX STDERR_REGEX MUST_NOT_EXIST)
    if(DEFINED T_${key})
      penumbra_render_define(${key} ${T_${key}})
    endif()
  endforeach()
  if(DEFINED T_PICTURE)
    penumbra_render_define(PICTURE "${T_PICTURE}")
    penumbra_render_define(SIZE "${T_SIZE}")
    penumbra_render_define(MIN_COLOURS 10)
    penumbra_render_define(CHECKER "$<TARGET_FILE:check-picture>")
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunRender.cmake)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED penumbra_render_fixture TIMEOUT 120)
endfunction()

set(F ${PENUMBRA_RENDER_FIXTURE})

# Usage and input errors: one error line, nothing written.
penumbra_render_test(NAME help STDOUT_REGEX "Usage: penumbra-render.*--edges.*--view.*--show.*--polygons"
  ARGS --help)
penumbra_render_test(NAME missing-mesh EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "mesh file 'no-such.vtp' does not exist" MUST_NOT_EXIST picture.png
  ARGS no-such.vtp --out picture.png)
penumbra_render_test(NAME missing-edges EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "edges file 'no-such_edges.vtp' does not exist" MUST_NOT_EXIST picture.png
  ARGS ${F}/mesh.vtp --edges no-such_edges.vtp --out picture.png)
penumbra_render_test(NAME missing-scene EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "scene file 'no-such.scene.json' does not exist" MUST_NOT_EXIST picture.png
  ARGS ${F}/mesh.vtp --scene no-such.scene.json --out picture.png)
penumbra_render_test(NAME not-a-vtp EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "scene.json' is not a VTK XML PolyData" MUST_NOT_EXIST picture.png
  ARGS ${F}/scene.json --out picture.png)
penumbra_render_test(NAME truncated EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "cannot read mesh file '.*truncated.vtp': " MUST_NOT_EXIST picture.png
  ARGS ${F}/truncated.vtp --out picture.png)
penumbra_render_test(NAME no-irradiance EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "no-irradiance.vtp' has no point data 'Irradiance'" MUST_NOT_EXIST picture.png
  ARGS ${F}/no-irradiance.vtp --out picture.png)
penumbra_render_test(NAME bad-polygon EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "--polygons: 9 is not a PolygonId" MUST_NOT_EXIST picture.png
  ARGS ${F}/mesh.vtp --polygons 0,9 --out picture.png)
penumbra_render_test(NAME out-folder-missing EXPECT_EXIT 1 ONE_ERROR_LINE
  STDERR_REGEX "folder 'nowhere' does not exist"
  ARGS ${F}/mesh.vtp --out nowhere/picture.png)
penumbra_render_test(NAME bad-size EXPECT_EXIT 2 ONE_ERROR_LINE STDERR_REGEX "--size '12x'"
  MUST_NOT_EXIST picture.png ARGS ${F}/mesh.vtp --size 12x --out picture.png)
penumbra_render_test(NAME bad-range EXPECT_EXIT 2 ONE_ERROR_LINE STDERR_REGEX "--range '5:1'"
  MUST_NOT_EXIST picture.png ARGS ${F}/mesh.vtp --range 5:1 --out picture.png)
penumbra_render_test(NAME bad-view EXPECT_EXIT 2 ONE_ERROR_LINE STDERR_REGEX "--view"
  MUST_NOT_EXIST picture.png ARGS ${F}/mesh.vtp --view side --out picture.png)
penumbra_render_test(NAME edges-without-file EXPECT_EXIT 2 ONE_ERROR_LINE
  STDERR_REGEX "--show edges needs --edges" MUST_NOT_EXIST picture.png
  ARGS ${F}/mesh.vtp --show edges --out picture.png)

# Pictures: the size asked for and not blank. The perspective view hides the
# ceiling (its front faces down) and the edges lying on it alone.
penumbra_render_test(NAME perspective DRAWS PICTURE picture.png SIZE 480x360
  STDERR_REGEX "^render: wrote picture.png \\(480x360\\): 2 of 3 polygons, 10 of 12 triangles, 11 of 15 edges"
  ARGS ${F}/mesh.vtp --edges ${F}/edges.vtp --scene ${F}/scene.json --size 480x360
       --out picture.png)
penumbra_render_test(NAME default-size DRAWS PICTURE picture.png SIZE 1200x900
  ARGS ${F}/mesh.vtp --edges ${F}/edges.vtp --out picture.png)
penumbra_render_test(NAME top-floor DRAWS PICTURE floor.png SIZE 400x300
  STDERR_REGEX "1 of 3 polygons, 8 of 12 triangles, 10 of 15 edges, irradiance scale 0:150"
  ARGS ${F}/mesh.vtp --edges ${F}/edges.vtp --view top --polygons 0 --range 0:150
       --size 400x300 --out floor.png)
penumbra_render_test(NAME top-hides-walls DRAWS PICTURE top.png SIZE 400x300
  STDERR_REGEX "1 of 3 polygons, 8 of 12 triangles"
  ARGS ${F}/mesh.vtp --view top --size 400x300 --out top.png)
penumbra_render_test(NAME front-edges DRAWS PICTURE front.png SIZE 400x300
  ARGS ${F}/mesh.vtp --edges ${F}/edges.vtp --view front --show edges --size 400x300
       --out front.png)
penumbra_render_test(NAME irradiance-only DRAWS PICTURE picture.png SIZE 320x240
  STDERR_REGEX "0 of 0 edges"
  ARGS ${F}/mesh.vtp --edges ${F}/edges.vtp --show irradiance --size 320x240 --out picture.png)
