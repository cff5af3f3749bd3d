# pushgrasp::geometry — exact planar kernel, poses, SVG, meshes and exact queries on them.
add_library(pushgrasp_geometry
  polygon_set.cpp
  polygon_set_booleans.cpp   # heavy: CGAL Polygon_set_2 on EPECK
  minkowski.cpp              # heavy: CGAL reduced convolution on EPECK
  rigid_transform.cpp
  svg.cpp
  mesh.cpp                   # CGAL constrained Delaunay (inexact kernel) for prism caps
  exact_predicates.cpp       # orientation signs on doubles, exactly (Shewchuk's expansions)
  triangle_intersection.cpp  # closed triangle-triangle and point-on-triangle tests
  mesh_queries.cpp           # point in solid, containment representatives, the penetration oracle
  errors/input_file.cpp      # reading untrusted files: regular files only, size limits
)
add_library(pushgrasp::geometry ALIAS pushgrasp_geometry)
target_include_directories(pushgrasp_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pushgrasp_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL pushgrasp_warnings)

