# pushgrasp::robot — arm kinematics, collision queries and motion planning (robot issue).
add_library(pushgrasp_robot INTERFACE)
add_library(pushgrasp::robot ALIAS pushgrasp_robot)
target_link_libraries(pushgrasp_robot INTERFACE pushgrasp::geometry)
