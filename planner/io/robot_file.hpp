#pragma once
/// The robot description file (data/robots/*.yaml): which URDF, which chain of it is the arm
/// (base link to tool link), where its package:// URIs point, which hand description gives the
/// pushing profile, the payload, and optionally an SRDF whose disabled collision pairs the
/// self-collision check skips. Format: planner/README.md ("Robot description files").

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/errors/diagnostics.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "robot/kinematics.hpp"
#include "robot/package_paths.hpp"
#include "robot/robot_model.hpp"
#include "robot/srdf_loader.hpp"

namespace pushgrasp::planner {

struct RobotDescription {
  std::string name;
  std::filesystem::path urdf;  ///< resolved against the description file's folder
  std::string base_link, tool_link;
  std::vector<std::string> chain_joints;
  robot::PackagePaths packages;  ///< folders resolved against the description file's folder
  std::filesystem::path hand;    ///< resolved against the description file's folder
  double payload = 0;            ///< kg: the mass the arm may lift, in [0, kMaxPayload]
  std::filesystem::path srdf;    ///< resolved against the description file's folder; empty: none
};

/// The largest payload a description may give (kg): far above any arm that pushes and grasps
/// on a table (the WAM lifts 4 kg); a larger value is a typo or a unit mistake.
inline constexpr double kMaxPayload = 100.0;

/// Parses a robot description from YAML text; relative paths resolve against `folder`.
/// Throws InputError listing every problem, located at file:line:column: YAML syntax,
/// missing, unknown or duplicate fields, wrong types, empty names, a payload outside
/// [0, kMaxPayload] kg.
RobotDescription ParseRobotDescription(const std::string& text, const std::string& file_name,
                                       const std::filesystem::path& folder);

/// A robot ready to plan with: its model, the arm chain, the hand, and the link pairs the
/// self-collision check skips (robot::SelfCollision(model, disabled_collisions)).
struct LoadedRobot {
  RobotDescription description;
  robot::RobotModel model;
  robot::KinematicChain chain;
  mechanics::HandGeometry hand;
  std::vector<std::string> warnings;  ///< from the URDF (missing visual meshes)
  /// The SRDF's <disable_collisions> pairs, in its order; empty without an SRDF.
  std::vector<robot::DisabledCollision> disabled_collisions;

  /// The mass the arm may lift (kg): description.payload.
  double payload() const { return description.payload; }
};

/// Reads the description at `path`, then its URDF (robot::LoadUrdf), chain and hand. Throws
/// InputError for every problem, each where it is: in the description file (also a
/// chain that does not exist, at base_link / tool_link, and chain joints that differ from the
/// URDF's chain, at chain_joints), in the URDF (file:line) or in the hand file. A URDF or hand
/// file that cannot be read at all (missing, a FIFO, a device, a directory, too large, empty) is
/// reported at the `urdf` or `hand` field that names it; one with problems inside gets a line
/// there too, and its own diagnostics follow the description's. The SRDF (robot::LoadSrdf,
/// checked against the URDF's links) is read only once the URDF has loaded, and reported at the
/// `srdf` field in the same way.
LoadedRobot LoadRobot(const std::string& path);

/// Robot description files larger than this are rejected unread.
inline constexpr std::size_t kMaxRobotFileBytes = 1u << 20;

}  // namespace pushgrasp::planner
