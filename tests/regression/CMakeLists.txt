# Scene cases with a known outcome (README.md): one folder per case holding expected.yaml, and
# the scene either beside it (scene.yaml) or named here (a scene of data/scenes the README uses).
# Each case runs as ctest `regression.<name>`: `pushgrasp plan SCENE --expect expected.yaml`,
# with its files written to the build tree and its own capture cache there (the shipped traces
# are read as well; what they lack is traced once per build tree, never read from the user's cache).
function(pushgrasp_regression_case name)
  cmake_parse_arguments(CASE "" "SCENE" "" ${ARGN})
  set(folder "${CMAKE_CURRENT_SOURCE_DIR}/${name}")
  set(scene "${folder}/scene.yaml")
  if(CASE_SCENE)
    set(scene "${PROJECT_SOURCE_DIR}/${CASE_SCENE}")
  endif()
  foreach(file "${scene}" "${folder}/expected.yaml")
    if(NOT EXISTS "${file}")
      message(FATAL_ERROR "tests/regression/${name}: ${file} is missing (see tests/regression/README.md)")
    endif()
  endforeach()
  add_test(NAME regression.${name}
    COMMAND pushgrasp plan "${scene}" --expect "${folder}/expected.yaml"
            --out "${CMAKE_CURRENT_BINARY_DIR}/${name}" --cache "${CMAKE_CURRENT_BINARY_DIR}/capture_cache")
endfunction()

# The paper's figure scenes (data/scenes/fig*.yaml), each with both planners.
pushgrasp_regression_case(fig1_table_pushing SCENE data/scenes/fig1_table.yaml)
pushgrasp_regression_case(fig1_table_pick_and_place SCENE data/scenes/fig1_table.yaml)
pushgrasp_regression_case(fig6_clutter_pushing SCENE data/scenes/fig6_clutter.yaml)
pushgrasp_regression_case(fig7_shelf_pushing SCENE data/scenes/fig7_shelf.yaml)
pushgrasp_regression_case(fig7_shelf_pick_and_place SCENE data/scenes/fig7_shelf.yaml)
pushgrasp_regression_case(fig8_uncertainty_pushing SCENE data/scenes/fig8_uncertainty.yaml)
pushgrasp_regression_case(fig8_uncertainty_pick_and_place SCENE data/scenes/fig8_uncertainty.yaml)
