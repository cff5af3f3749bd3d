add_executable(region_bench region_bench.cpp)
target_link_libraries(region_bench PRIVATE pushgrasp::regions nlohmann_json::nlohmann_json pushgrasp_warnings)

# Capture regions against the paper's grid of simulated start poses. The hand file is read from
# the source tree by default (--hand PATH overrides it).
add_executable(capture_bench capture_bench.cpp)
target_link_libraries(capture_bench PRIVATE pushgrasp::regions pushgrasp::planner_io nlohmann_json::nlohmann_json
  pushgrasp_warnings)
target_compile_definitions(capture_bench PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Benchmarks run once in the test suite (quick mode) so they cannot rot; region_bench's smoke run
# also fails if the exact test ever accepts a case that crosses the goal region's boundary. Not in
# the sanitizer build: there they take minutes, and their code paths are the library's, which the
# other tests already cover under the sanitizers.
if(PUSHGRASP_BUILD_TESTS AND NOT PUSHGRASP_SANITIZE)
  add_test(NAME region_bench_smoke COMMAND region_bench --quick)
  add_test(NAME capture_bench_smoke COMMAND capture_bench --quick)
endif()

# Penetration queries: CollisionWorld against the brute-force oracle on the same configurations
# of the shipped arm; the smoke run also fails if the two ever disagree.
add_executable(collision_bench collision_bench.cpp)
target_link_libraries(collision_bench PRIVATE pushgrasp::robot nlohmann_json::nlohmann_json pushgrasp_warnings)
target_compile_definitions(collision_bench PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(PUSHGRASP_BUILD_TESTS AND NOT PUSHGRASP_SANITIZE)
  add_test(NAME collision_bench_smoke COMMAND collision_bench --quick)
endif()

# The arm: IK on random reachable poses, straight pushes, GoTo into a shelf (Embree world). The
# smoke run fails if IK stops converging or GoTo stops finding collision-free paths.
add_executable(robot_bench robot_bench.cpp)
target_link_libraries(robot_bench PRIVATE pushgrasp::robot nlohmann_json::nlohmann_json pushgrasp_warnings)
target_compile_definitions(robot_bench PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(PUSHGRASP_BUILD_TESTS AND NOT PUSHGRASP_SANITIZE)
  add_test(NAME robot_bench_smoke COMMAND robot_bench --quick)
endif()

# The action library on the default scene: the push-grasp search of the can (warm and cold,
# split into stages), the direct grasp and a PickUp. The smoke run fails if the can is no longer
# push-graspable.
add_executable(action_bench action_bench.cpp)
target_link_libraries(action_bench PRIVATE pushgrasp::planner pushgrasp::planner_io nlohmann_json::nlohmann_json
  pushgrasp_warnings)
target_compile_definitions(action_bench PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PUSHGRASP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
if(PUSHGRASP_BUILD_TESTS AND NOT PUSHGRASP_SANITIZE)
  add_test(NAME action_bench_smoke COMMAND action_bench --quick)
endif()

# The planners on the paper's figure scenes (Reconfigure, both action libraries, warm and cold
# capture caches). The smoke run plans the lone can of tests/data and fails if the pushing planner
# no longer finds its plan.
add_executable(plan_bench plan_bench.cpp)
target_link_libraries(plan_bench PRIVATE pushgrasp::planner pushgrasp::planner_io nlohmann_json::nlohmann_json
  pushgrasp_warnings)
target_compile_definitions(plan_bench PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PUSHGRASP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
if(PUSHGRASP_BUILD_TESTS AND NOT PUSHGRASP_SANITIZE)
  add_test(NAME plan_bench_smoke COMMAND plan_bench --quick)
endif()
