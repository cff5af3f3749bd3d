add_executable(region_bench region_bench.cpp)
target_link_libraries(region_bench PRIVATE pushgrasp::regions nlohmann_json::nlohmann_json pushgrasp_warnings)
