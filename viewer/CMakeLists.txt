# The browser viewer that `dsim bridge` serves: index.html, its ES modules and three.js (from
# npm, pinned in package-lock.json, installed with `npm ci` into the build tree; nothing is
# fetched at run time), copied into <build>/share/dsim/viewer (installed to share/dsim/viewer).
# Without npm there is no viewer target.
find_program(DSIM_NPM npm)
find_program(DSIM_NODE node)
if(NOT DSIM_NPM OR NOT DSIM_NODE)
  message(STATUS "npm or node not found: no browser viewer, no viewer tests (install nodejs and npm)")
  return()
endif()

set(page_files index.html style.css main.js cdr.js foxglove_client.js world.js scene_view.js panel.js
  clock.js audio.js drum_pad.js)
# three.module.js imports three.core.js; the addons the page imports (OrbitControls.js).
set(three_files build/three.module.js build/three.core.js)
set(three_addons controls/OrbitControls.js)

set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(three_dir ${npm_dir}/node_modules/three)
set(out_dir ${CMAKE_BINARY_DIR}/share/dsim/viewer)

add_custom_command(
  OUTPUT ${npm_dir}/installed.stamp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${npm_dir}
  COMMAND ${DSIM_NPM} ci --prefix ${npm_dir} --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_dir}/installed.stamp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci (three.js for the viewer)"
  VERBATIM)

set(outputs)
foreach(f ${page_files})
  add_custom_command(OUTPUT ${out_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${out_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f}
    VERBATIM)
  list(APPEND outputs ${out_dir}/${f})
endforeach()
foreach(f ${three_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${out_dir}/three/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${three_dir}/${f} ${out_dir}/three/${name}
    DEPENDS ${npm_dir}/installed.stamp
    VERBATIM)
  list(APPEND outputs ${out_dir}/three/${name})
endforeach()
foreach(f ${three_addons})
  add_custom_command(OUTPUT ${out_dir}/three/addons/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${three_dir}/examples/jsm/${f} ${out_dir}/three/addons/${f}
    DEPENDS ${npm_dir}/installed.stamp
    VERBATIM)
  list(APPEND outputs ${out_dir}/three/addons/${f})
endforeach()
add_custom_command(OUTPUT ${out_dir}/three/LICENSE
  COMMAND ${CMAKE_COMMAND} -E copy ${three_dir}/LICENSE ${out_dir}/three/LICENSE
  DEPENDS ${npm_dir}/installed.stamp
  VERBATIM)
list(APPEND outputs ${out_dir}/three/LICENSE)

add_custom_target(viewer ALL DEPENDS ${outputs})
install(DIRECTORY ${out_dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dsim/viewer)

if(DSIM_BUILD_TESTS)
  # The CDR decoders against the bytes the generated type support writes.
  add_executable(viewer_cdr_samples test/cdr_samples.cc)
  target_compile_options(viewer_cdr_samples PRIVATE ${DSIM_WARNINGS})
  target_link_libraries(viewer_cdr_samples PRIVATE dsim::idl nlohmann_json::nlohmann_json)
  set_target_properties(viewer_cdr_samples PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  dsim_link_sanitizer_options(viewer_cdr_samples)
  add_test(NAME viewer_cdr_decoder
    COMMAND ${DSIM_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/test/cdr_test.mjs)
  set_tests_properties(viewer_cdr_decoder PROPERTIES LABELS unit
    ENVIRONMENT "DSIM_CDR_SAMPLES=$<TARGET_FILE:viewer_cdr_samples>")
  # The world model: state ordering, owner claims, node liveness, mesh deformation.
  add_test(NAME viewer_world COMMAND ${DSIM_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/test/world_test.mjs)
  set_tests_properties(viewer_world PROPERTIES LABELS unit)
  # The page in a headless browser against a live world and bridge.
  add_subdirectory(${PROJECT_SOURCE_DIR}/test/browser ${CMAKE_BINARY_DIR}/test/browser)
endif()
