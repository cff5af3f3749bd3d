# pushgrasp::mechanics — the quasi-static pushing model, the push simulator, the hand's pushing
# profiles, parameter ranges and object shapes. Depends on geometry only: plan validation runs
# the simulator without the region algebra.
add_library(pushgrasp_mechanics
  object_shape.cpp
  pushing_model.cpp
  hand_profile.cpp
  contact_geometry.cpp
  quasi_static_solver.cpp
  push_simulator.cpp
  parameter_ranges.cpp
)
add_library(pushgrasp::mechanics ALIAS pushgrasp_mechanics)
target_link_libraries(pushgrasp_mechanics PUBLIC pushgrasp::geometry PRIVATE pushgrasp_warnings)
