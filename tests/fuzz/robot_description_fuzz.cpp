// Robot description files (planner/io/robot_file.hpp): refused with located errors, or accepted
// with every name non-empty and every path resolved.

#include "planner/io/robot_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pushgrasp;
  const auto loaded = fuzz::Loaded([&] {
    return planner::ParseRobotDescription(fuzz::Text(data, size), "fuzz.yaml", PUSHGRASP_SOURCE_DATA_DIR "/robots");
  });
  if (!loaded) return 0;
  const planner::RobotDescription& d = *loaded;
  fuzz::Check(!d.name.empty() && !d.base_link.empty() && !d.tool_link.empty(), "an empty name");
  fuzz::Check(!d.chain_joints.empty(), "no chain joints");
  for (const std::string& joint : d.chain_joints) fuzz::Check(!joint.empty(), "an empty joint name");
  fuzz::Check(!d.urdf.empty() && !d.hand.empty(), "an empty path");
  return 0;
}
