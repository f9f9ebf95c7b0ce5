# The desktop app tested as a person uses it (f3d style): each test runs
# `penumbra --script` under Xvfb at a small fixed window size, steps frames,
# toggles the views, checks the status bar's timing text and the inspector,
# and compares screenshots of the 3D view with tests/gui/baselines/*.png
# (a pixel differs when a channel differs by more than 40 of 255; at most 1 %
# may differ). Outputs (and a difference picture on failure) stay in
# <build>/tests/gui/out/<test>/. To renew the baselines after a deliberate
# change, run the script with --output tests/gui/baselines and look at them.
find_program(XVFB_RUN xvfb-run)

function(penumbra_gui_test name script)
  set(test gui.${name})
  if(NOT XVFB_RUN)
    add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -E echo "skipped: xvfb-run not found")
    set_tests_properties(${test} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
    return()
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  add_test(NAME ${test}
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24"
      $<TARGET_FILE:penumbra> --script ${CMAKE_CURRENT_SOURCE_DIR}/${script}
      --output ${out} --baselines ${CMAKE_CURRENT_SOURCE_DIR}/baselines --size 900x600)
  # Mesa's software rasteriser everywhere (CI has no GPU), the same pictures.
  set_tests_properties(${test} PROPERTIES TIMEOUT 120
    ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/runtime"
    FAIL_REGULAR_EXPRESSION "script:[0-9]+: ")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/runtime)
endfunction()

penumbra_gui_test(views views.script)
penumbra_gui_test(lighting lighting.script)
penumbra_gui_test(errors errors.script)
penumbra_gui_test(move move.script)
# The accuracy panel: the study on the tiny scene in the worker thread.
penumbra_gui_test(accuracy accuracy.script)
# The default scene (data/office-145): its full build takes most of a minute.
penumbra_gui_test(default-scene default-scene.script)
if(XVFB_RUN)
  set_tests_properties(gui.default-scene PROPERTIES TIMEOUT 600)
endif()

add_test(NAME gui.help COMMAND $<TARGET_FILE:penumbra> --help)
set_tests_properties(gui.help PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  PASS_REGULAR_EXPRESSION "--script.*--baselines.*--layers")
