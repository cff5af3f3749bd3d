# pushgrasp::planner — the planner proper: scenes, scenes in the robot's collision world, region
# reports; later the action library, Reconfigure, validation and plan reports.
add_library(pushgrasp_planner
  scene.cpp
  object_properties.cpp
  collision_scene.cpp
  region_report.cpp
  actions/action.cpp
  actions/environment.cpp
  actions/action_world.cpp
  actions/hand_path.cpp
  actions/push_grasp.cpp
  actions/sweep.cpp
  actions/verify.cpp
  actions/internal/search_support.cpp
  actions/go_to.cpp
  actions/pick_up.cpp
  actions/arm_volume.cpp
  reconfigure.cpp
)
add_library(pushgrasp::planner ALIAS pushgrasp_planner)
target_link_libraries(pushgrasp_planner
  PUBLIC pushgrasp::regions pushgrasp::robot
  PRIVATE pushgrasp_warnings)

# pushgrasp::planner_io — every file format in one place (io/): scene, hand, robot description
# and push simulation files, on an internal YAML reader. yaml-cpp stays PRIVATE: no YAML type
# appears in a public header.
add_library(pushgrasp_planner_io
  io/internal/yaml_reader.cpp
  io/scene_file.cpp
  io/hand_file.cpp
  io/robot_file.cpp
  io/simulation_file.cpp
  io/expectation_file.cpp
  actions/scene_environment.cpp
)
add_library(pushgrasp::planner_io ALIAS pushgrasp_planner_io)
target_link_libraries(pushgrasp_planner_io
  PUBLIC pushgrasp::planner
  PRIVATE yaml-cpp pushgrasp_warnings)
