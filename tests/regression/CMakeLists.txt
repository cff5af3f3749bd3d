# Scene cases with a known outcome (README.md): one folder per case, listed here by name.
set(PUSHGRASP_REGRESSION_CASES
)

foreach(case IN LISTS PUSHGRASP_REGRESSION_CASES)
  foreach(file scene.yaml expected.yaml)
    if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${case}/${file}")
      message(FATAL_ERROR "tests/regression/${case}: ${file} is missing (see tests/regression/README.md)")
    endif()
  endforeach()
  add_test(NAME regression.${case}
    COMMAND pushgrasp plan "${CMAKE_CURRENT_SOURCE_DIR}/${case}/scene.yaml"
            --expect "${CMAKE_CURRENT_SOURCE_DIR}/${case}/expected.yaml")
  set_tests_properties(regression.${case} PROPERTIES ENVIRONMENT "PUSHGRASP_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endforeach()
