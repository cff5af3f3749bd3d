find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# Fixed rapidcheck seed and case count, so CI runs are reproducible; override RC_PARAMS by hand to
# explore (rapidcheck prints the seed and a reproduction string on failure).
set(PUSHGRASP_RC_PARAMS "seed=20261212 max_success=100" CACHE STRING "rapidcheck parameters for ctest")

# One executable per module and kind keeps link time down on two cores.
function(pushgrasp_test name)
  cmake_parse_arguments(T "" "TEST_FILTER" "SOURCES;LIBS;ENV" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main pushgrasp_warnings)
  if(NOT T_TEST_FILTER)
    set(T_TEST_FILTER "*")
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_FILTER "${T_TEST_FILTER}"
    PROPERTIES ENVIRONMENT "RC_PARAMS=${PUSHGRASP_RC_PARAMS};PUSHGRASP_DATA_DIR=${PROJECT_SOURCE_DIR}/data;${T_ENV}")
endfunction()

pushgrasp_test(geometry_unit_tests
  SOURCES unit/geometry/polygon_set_test.cpp unit/geometry/pose2_test.cpp unit/geometry/svg_test.cpp
          unit/geometry/mesh_test.cpp unit/geometry/exact_predicates_test.cpp
          unit/geometry/triangle_intersection_test.cpp unit/geometry/mesh_queries_test.cpp
  LIBS pushgrasp::geometry)

pushgrasp_test(geometry_property_tests
  SOURCES property/geometry/polygon_set_properties.cpp property/geometry/mesh_queries_properties.cpp
  LIBS pushgrasp::geometry rapidcheck rapidcheck_gtest)

# The pushing mechanics link without the region algebra (plan validation will too).
pushgrasp_test(mechanics_unit_tests
  SOURCES unit/mechanics/pushing_model_test.cpp unit/mechanics/push_simulator_test.cpp
  LIBS pushgrasp::mechanics)

pushgrasp_test(mechanics_property_tests
  SOURCES property/mechanics/pushing_model_properties.cpp
  LIBS pushgrasp::mechanics rapidcheck rapidcheck_gtest)

pushgrasp_test(regions_unit_tests
  SOURCES unit/regions/soundness_test.cpp unit/regions/sliced_region_test.cpp unit/regions/pose_region_test.cpp
          unit/regions/disk_capture_test.cpp unit/regions/capture_region_test.cpp
          unit/regions/capture_library_test.cpp unit/regions/box_capture_test.cpp
  LIBS pushgrasp::regions)
# The shipped capture traces (data/captures) are compared with fresh ones.
target_compile_definitions(regions_unit_tests PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Capture regions against the forward simulator: tens of thousands of simulations, so in an
# executable of their own that ctest runs beside the others. The sanitizer build looks for memory
# errors, not statistics: it simulates fewer poses, traces one box slice instead of four, and
# leaves the area estimates (pure arithmetic over many more simulations) to the Release run.
if(PUSHGRASP_SANITIZE)
  set(PUSHGRASP_SOUNDNESS_ENV "PUSHGRASP_SOUNDNESS_SAMPLES=1000;PUSHGRASP_SOUNDNESS_BOX_CASES=1")
  set(PUSHGRASP_SOUNDNESS_FILTER TEST_FILTER "CaptureSoundnessTest.*")
endif()
pushgrasp_test(capture_soundness_tests
  SOURCES unit/regions/capture_soundness_test.cpp unit/regions/box_counterexample_test.cpp
  LIBS pushgrasp::regions
  ENV ${PUSHGRASP_SOUNDNESS_ENV}
  ${PUSHGRASP_SOUNDNESS_FILTER})

pushgrasp_test(regions_property_tests
  SOURCES property/regions/sliced_region_properties.cpp
  LIBS pushgrasp::regions rapidcheck rapidcheck_gtest)

# The robot: URDF and mesh loading, kinematics, Embree penetration queries against the oracle.
pushgrasp_test(robot_unit_tests
  SOURCES unit/robot/urdf_loader_test.cpp unit/robot/kinematics_test.cpp unit/robot/motion_planner_test.cpp
          unit/robot/wam_test.cpp unit/robot/trajectory_test.cpp unit/robot/collision_world_test.cpp
          unit/robot/urdf_strictness_test.cpp unit/robot/mesh_loader_test.cpp unit/robot/srdf_loader_test.cpp
          unit/robot/self_collision_test.cpp
  LIBS pushgrasp::robot)
target_compile_definitions(robot_unit_tests PRIVATE
  PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PUSHGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

pushgrasp_test(robot_property_tests
  SOURCES property/robot/kinematics_properties.cpp property/robot/collision_properties.cpp
          property/robot/urdf_collision_properties.cpp property/robot/self_collision_properties.cpp
  LIBS pushgrasp::robot rapidcheck rapidcheck_gtest)
target_compile_definitions(robot_property_tests PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Scene and hand file loading, region reports and the pushgrasp command line. Bad-input fixtures
# live in tests/data; the data dir is also compiled in for runs outside ctest.
pushgrasp_test(planner_unit_tests
  SOURCES unit/planner/io/scene_file_test.cpp unit/planner/io/hand_file_test.cpp unit/planner/region_report_test.cpp
          unit/planner/io/expectation_file_test.cpp
          unit/planner/io/simulation_file_test.cpp unit/planner/io/robot_file_test.cpp unit/planner/collision_scene_test.cpp
          unit/planner/object_properties_test.cpp unit/apps/cli_test.cpp unit/apps/simulate_command_test.cpp
          unit/apps/capture_command_test.cpp unit/apps/robot_command_test.cpp unit/apps/output_test.cpp
          unit/apps/precompute_command_test.cpp unit/apps/grasp_command_test.cpp unit/apps/plan_command_test.cpp
  LIBS pushgrasp::planner pushgrasp::planner_io pushgrasp_cli nlohmann_json::nlohmann_json)
target_compile_definitions(planner_unit_tests PRIVATE
  PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PUSHGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PUSHGRASP_VERSION="${PROJECT_VERSION}")

# The action library on small scenes with known answers, each through the re-check function, and
# its actions against the forward simulator (1,000 starts in U per action; the sanitizer build
# simulates fewer).
if(PUSHGRASP_SANITIZE)
  set(PUSHGRASP_ACTION_SIM_ENV "PUSHGRASP_ACTION_SIM_SAMPLES=100")
endif()
pushgrasp_test(action_tests
  SOURCES unit/planner/actions/push_grasp_test.cpp unit/planner/actions/action_simulation_test.cpp
    unit/planner/actions/go_to_test.cpp unit/planner/actions/pick_up_test.cpp unit/planner/actions/sweep_test.cpp
    unit/planner/actions/arm_volume_test.cpp
  LIBS pushgrasp::planner pushgrasp::planner_io
  ENV ${PUSHGRASP_ACTION_SIM_ENV})
target_compile_definitions(action_tests PRIVATE
  PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PUSHGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Reconfigure (Algorithm 1) on hand-made cases with known answers.
pushgrasp_test(reconfigure_tests
  SOURCES unit/planner/reconfigure_test.cpp
  LIBS pushgrasp::planner pushgrasp::planner_io)
target_compile_definitions(reconfigure_tests PRIVATE
  PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PUSHGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Scene cases with a known outcome, one folder each (tests/regression/README.md).
add_subdirectory(regression)

# Fuzz targets for every loader (tests/fuzz/README.md).
add_subdirectory(fuzz)

# The bad-input corpus (tests/data/bad/README.md): every case refused with exactly its message.
pushgrasp_test(corpus_tests
  SOURCES unit/corpus/bad_input_corpus_test.cpp
  LIBS pushgrasp::planner_io pushgrasp::robot pushgrasp_cli)
target_compile_definitions(corpus_tests PRIVATE
  PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PUSHGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
