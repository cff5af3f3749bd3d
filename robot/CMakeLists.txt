# pushgrasp::robot — the arm: URDF and meshes, kinematics, Embree penetration queries, OMPL arm
# motion. Embree, assimp, urdfdom, tinyxml2 and OMPL stay inside this folder's .cpp files: the
# headers expose Eigen and project types only.
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(console_bridge REQUIRED)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(ompl REQUIRED)

# OMPL exports no target: wrap its variables, with SYSTEM includes (its headers warn under
# -Wpedantic). It links libboost_filesystem.so (libboost-filesystem-dev).
add_library(pushgrasp_ompl INTERFACE)
target_include_directories(pushgrasp_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(pushgrasp_ompl INTERFACE ${OMPL_LIBRARIES})

add_library(pushgrasp_robot
  robot_model.cpp        # links, joints, validation
  package_paths.cpp      # package:// URIs and relative mesh paths
  mesh_loader.cpp        # assimp
  primitive_meshes.cpp   # box, cylinder, sphere collision geometry
  internal/urdf_xml_check.cpp  # the strict XML pass: the accepted URDF subset, every number
  urdf_loader.cpp        # tinyxml2 (located errors) + urdfdom (the model)
  srdf_loader.cpp        # tinyxml2: MoveIt SRDF, the disabled collision pairs
  kinematics.cpp         # chains, FK, Jacobians
  inverse_kinematics.cpp # damped least squares, Cartesian paths
  arm.cpp                # the arm in the world: link poses, motion bounds
  trajectory_checks.cpp  # dense penetration checks and swept volumes of trajectories
  internal/embree_scene.cpp  # Embree: device with error callback, BVHs over boxes (RAII)
  collision_world.cpp    # the penetration query pipeline
  self_collision.cpp     # link against link, adjacent and disabled pairs left out
  motion_planner.cpp     # OMPL RRT-Connect (GoTo)
)
add_library(pushgrasp::robot ALIAS pushgrasp_robot)
target_link_libraries(pushgrasp_robot
  PUBLIC pushgrasp::geometry Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge tinyxml2::tinyxml2 assimp::assimp embree TBB::tbb pushgrasp_ompl pushgrasp_warnings)
