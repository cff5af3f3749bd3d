# pushgrasp::planner — scenes and scene files, hand files, region reports; later the action library
# and Reconfigure. yaml-cpp stays PRIVATE: no YAML type appears in a public header.
add_library(pushgrasp_planner
  yaml_reader.cpp
  scene.cpp
  hand_file.cpp
  robot_file.cpp
  collision_scene.cpp
  simulation_file.cpp
  region_report.cpp
)
add_library(pushgrasp::planner ALIAS pushgrasp_planner)
target_link_libraries(pushgrasp_planner
  PUBLIC pushgrasp::regions pushgrasp::robot
  PRIVATE yaml-cpp pushgrasp_warnings)
