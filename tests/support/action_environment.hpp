#pragma once
// The action environment of a scene file, with its robot and a capture library that reads the
// shipped traces (data/captures) and writes nothing: what the action and planner tests build on.

#include <filesystem>
#include <memory>
#include <string>

#include "planner/actions/scene_environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "regions/capture_library.hpp"

namespace pushgrasp::testing {

/// A capture library over the shipped traces in `data_dir`/captures, writing nothing.
inline std::shared_ptr<regions::CaptureLibrary> ShippedCaptures(const std::string& data_dir) {
  regions::CaptureLibrary::Options library;
  library.cache_dir = std::filesystem::path();  // write nothing
  library.read_only_dirs = {data_dir + "/captures"};
  return std::make_shared<regions::CaptureLibrary>(library);
}

/// The environment of the scene at `path`, with the shipped traces of `data_dir`.
inline planner::ActionEnvironment EnvironmentWithShippedCaptures(const std::string& path, const std::string& data_dir) {
  const planner::Scene scene = planner::LoadScene(path);
  return planner::MakeActionEnvironment(scene, planner::LoadRobot(scene.robot->description), {},
                                        ShippedCaptures(data_dir));
}

}  // namespace pushgrasp::testing
