#include "planner/io/robot_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/errors/contract.hpp"
#include "planner/io/hand_file.hpp"
#include "geometry/errors/input_file.hpp"
#include "planner/io/internal/yaml_reader.hpp"
#include "robot/urdf_loader.hpp"

namespace pushgrasp::planner {


namespace {

using yaml::Describe;
using yaml::Field;
using yaml::MapFields;
using yaml::Reader;

/// The chain's variables as a list for messages: "[a, b, c]".
std::string Listed(const std::vector<std::string>& names) {
  // Appended piece by piece: `"[" + std::string&&` trips GCC 12's bogus -Wrestrict (bug 105329).
  std::string listed = "[";
  listed += yaml::JoinNames(names);
  listed += ']';
  return listed;
}

/// The fields that later checks refer to (null marks when absent).
struct Marks {
  YAML::Mark base_link, tool_link, chain_joints;
  std::optional<Field> urdf, hand, srdf;
};

RobotDescription Parse(const std::string& text, const std::string& file_name, const std::filesystem::path& folder,
                       Marks* marks) {
  const YAML::Node root = yaml::ParseDocument(text, file_name, "robot description file");
  Reader reader(file_name);
  const Field top{"", YAML::Node(), root};
  if (!root.IsMap()) {
    reader.Error(top, "expected a map of robot fields (name, urdf, base_link, tool_link, chain_joints, packages, "
                      "hand, payload, srdf), got " + Describe(root));
    throw InputError(reader.TakeDiagnostics());
  }
  const MapFields fields(reader, top,
                         {"name", "urdf", "base_link", "tool_link", "chain_joints", "packages", "hand", "payload", "srdf"});
  RobotDescription d;
  auto name = [&](const char* key, YAML::Mark* mark) -> std::string {
    const std::optional<Field> f = fields.Required(key);
    if (!f) return "";
    if (mark) *mark = yaml::MarkOf(*f);
    return reader.ReadName(*f).value_or("");
  };
  d.name = name("name", nullptr);
  const std::string urdf = name("urdf", nullptr), hand = name("hand", nullptr);
  marks->urdf = fields.Optional("urdf");
  marks->hand = fields.Optional("hand");
  d.base_link = name("base_link", &marks->base_link);
  d.tool_link = name("tool_link", &marks->tool_link);
  if (!urdf.empty()) d.urdf = folder / urdf;
  if (!hand.empty()) d.hand = folder / hand;
  if (const std::optional<Field> payload = fields.Required("payload")) {
    d.payload = reader.ReadNumberIn(*payload, yaml::Range{0, kMaxPayload, "kg"}).value_or(0);
  }
  if ((marks->srdf = fields.Optional("srdf"))) {
    if (const auto srdf = reader.ReadName(*marks->srdf)) d.srdf = folder / *srdf;
  }
  if (const std::optional<Field> joints = fields.Required("chain_joints")) {
    marks->chain_joints = yaml::MarkOf(*joints);
    if (!joints->value.IsSequence() || joints->value.size() == 0) {
      reader.Error(*joints, "expected a non-empty sequence of joint names, got " + Describe(joints->value));
    } else {
      for (std::size_t i = 0; i < joints->value.size(); ++i) {
        if (const auto joint = reader.ReadName(yaml::Element(*joints, i, joints->value[i]))) d.chain_joints.push_back(*joint);
      }
    }
  }
  if (const std::optional<Field> packages = fields.Optional("packages"); packages && reader.ExpectMap(*packages)) {
    for (const auto& entry : packages->value) {
      const Field value{yaml::ChildPath(packages->path, entry.first.Scalar()), entry.first, entry.second};
      if (const auto package_folder = reader.ReadName(value)) d.packages.folders[entry.first.Scalar()] = folder / *package_folder;
    }
  }
  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  return d;
}

}  // namespace

RobotDescription ParseRobotDescription(const std::string& text, const std::string& file_name,
                                       const std::filesystem::path& folder) {
  Marks marks;
  return Parse(text, file_name, folder, &marks);
}

LoadedRobot LoadRobot(const std::string& path) {
  Marks marks;
  RobotDescription description = Parse(ReadInputFile(path, "robot description file", kMaxRobotFileBytes), path,
                                       std::filesystem::path(path).parent_path(), &marks);
  // The URDF and the hand are loaded even when the other fails, so that every problem is told.
  Reader reader(path);
  std::vector<Diagnostic> follow;  // the URDF's and the hand file's own, after this file's
  std::optional<robot::LoadedRobot> urdf;
  try {
    // LoadUrdf reads through ReadInputFile: a FIFO or a device fails at once, without a line,
    // and ReferencedFileFailed puts that at the `urdf` field.
    urdf.emplace(robot::LoadUrdf(description.urdf, description.packages));
  } catch (const InputError& e) {
    reader.ReferencedFileFailed(*marks.urdf, description.urdf.string(), "URDF file", e, follow);
  }
  std::optional<robot::KinematicChain> chain;
  if (urdf) {
    try {
      chain.emplace(urdf->model, description.base_link, description.tool_link);
    } catch (const ContractViolation& e) {
      // The chain's contract names the missing link; the user needs that, not our source line.
      const std::string what = e.message();
      const bool at_base =
          what.find("base link") != std::string::npos && what.find("does not exist") != std::string::npos;
      reader.Error(at_base ? marks.base_link : marks.tool_link, what + " in " + description.urdf.string());
    }
  }
  if (chain && chain->JointNames() != description.chain_joints) {
    reader.Error(marks.chain_joints, "chain_joints: the URDF's chain from '" + description.base_link + "' to '" +
                                         description.tool_link + "' moves " + Listed(chain->JointNames()) +
                                         ", the file says " + Listed(description.chain_joints));
  }
  std::vector<robot::DisabledCollision> disabled;
  if (urdf && !description.srdf.empty()) {
    try {
      disabled = robot::LoadSrdf(description.srdf, urdf->model).disabled_collisions;
    } catch (const InputError& e) {
      reader.ReferencedFileFailed(*marks.srdf, description.srdf.string(), "SRDF file", e, follow);
    }
  }
  std::optional<mechanics::HandGeometry> hand;
  try {
    hand = LoadHand(description.hand.string());
  } catch (const InputError& e) {
    reader.ReferencedFileFailed(*marks.hand, description.hand.string(), "hand file", e, follow);
  }
  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  diagnostics.insert(diagnostics.end(), follow.begin(), follow.end());
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  if (!urdf || !chain || !hand) throw std::logic_error("LoadRobot: '" + path + "' lost a value without a diagnostic");
  return {std::move(description), std::move(urdf->model), std::move(*chain), std::move(*hand),
          std::move(urdf->warnings), std::move(disabled)};
}

}  // namespace pushgrasp::planner
