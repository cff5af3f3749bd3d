# The `pushgrasp` command line. The logic is the pushgrasp_cli library, so tests call it
# in-process; the executable only forwards argv.
add_library(pushgrasp_cli
  pushgrasp/cli.cpp
  pushgrasp/arguments.cpp
  pushgrasp/output.cpp
  pushgrasp/regions_command.cpp
  pushgrasp/simulate_command.cpp
  pushgrasp/drawing.cpp
  pushgrasp/capture_command.cpp
  pushgrasp/robot_command.cpp
  pushgrasp/capture_cache.cpp
  pushgrasp/precompute_command.cpp
  pushgrasp/action_output.cpp
  pushgrasp/grasp_command.cpp
  pushgrasp/plan_command.cpp
  pushgrasp/plan_output.cpp
)
target_link_libraries(pushgrasp_cli
  PUBLIC pushgrasp::planner pushgrasp::planner_io
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json pushgrasp_warnings)
# The shipped capture traces are read from the source tree the binary was built from (a fresh
# clone's build and CI both have it; a binary moved elsewhere finds none, which only costs time).
target_compile_definitions(pushgrasp_cli PRIVATE PUSHGRASP_VERSION="${PROJECT_VERSION}"
  PUSHGRASP_SHIPPED_CAPTURES_DIR="${PROJECT_SOURCE_DIR}/data/captures")

add_executable(pushgrasp pushgrasp/main.cpp)
target_link_libraries(pushgrasp PRIVATE pushgrasp_cli pushgrasp_warnings)
