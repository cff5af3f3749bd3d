# pushgrasp::regions — SE(2)-sliced regions and the operators built on them, capture regions among
# them (on the pushing mechanics, a library of its own in mechanics/). Goes through
# PolygonSet only: no CGAL includes here, so these files compile fast.
add_subdirectory(mechanics)

add_library(pushgrasp_regions
  sliced_region.cpp
  uncertainty_region.cpp
  workspace_volume.cpp
  volume.cpp
  goal_region.cpp
  disk_capture.cpp
  capture_region.cpp
  box_capture.cpp
  sweep_capture.cpp
  capture_trace_io.cpp
  capture_library.cpp
)
add_library(pushgrasp::regions ALIAS pushgrasp_regions)
# TBB: box capture traces its lateral samples in parallel (box_capture.cpp only; no TBB in headers).
find_package(TBB REQUIRED)
target_link_libraries(pushgrasp_regions PUBLIC pushgrasp::geometry pushgrasp::mechanics PRIVATE TBB::tbb pushgrasp_warnings)
