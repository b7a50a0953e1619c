# The viewer page in headless Chromium (Debian's chromium, chromium-driver, python3-selenium)
# against 3 live sim_nodes and `dsim bridge`. Skipped (exit 77) where the browser, its driver or
# Selenium is missing. Debian's Selenium is a package of the system interpreter, so the test
# runs under /usr/bin/python3 when there is one. Its screenshots go to the work folder; the
# viewer's pictures (README, docs/bridge.md) are made by hand with --screenshots docs/images.
find_program(DSIM_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DSIM_SYSTEM_PYTHON3)
  find_program(DSIM_SYSTEM_PYTHON3 python3)
endif()
if(NOT DSIM_SYSTEM_PYTHON3)
  message(STATUS "python3 not found: no browser test of the viewer")
  return()
endif()
add_test(NAME viewer_browser
  COMMAND ${DSIM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.py
    --bin ${CMAKE_BINARY_DIR}/bin --scene ${PROJECT_SOURCE_DIR}/scenes/bench_25.yaml
    --work ${CMAKE_BINARY_DIR}/test_tmp/viewer_browser)
set_tests_properties(viewer_browser PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 240
  RESOURCE_LOCK sim_nodes)
# MusicWorld live in the page (drum_test.py: scripted pointer strokes over the pad at 120 Hz,
# their sounds against the head crossings, the synthetic drummers against sound_node's log) is a
# benchmark of timing, not a test of correctness: on a loaded machine the page's timers slip by
# tens of milliseconds. It prints its figures; run it by hand (docs/bridge.md).
