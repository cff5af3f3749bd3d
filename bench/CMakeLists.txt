add_executable(region_bench region_bench.cpp)
target_link_libraries(region_bench PRIVATE pushgrasp::regions nlohmann_json::nlohmann_json pushgrasp_warnings)

# Benchmarks run once in the test suite (quick mode) so they cannot rot; the smoke run also
# fails if the exact test ever accepts a case that crosses the goal region's boundary. Not in the
# sanitizer build: there it takes minutes, and its code paths are the library's, which the other
# tests already cover under the sanitizers.
if(PUSHGRASP_BUILD_TESTS AND NOT PUSHGRASP_SANITIZE)
  add_test(NAME region_bench_smoke COMMAND region_bench --quick)
endif()
