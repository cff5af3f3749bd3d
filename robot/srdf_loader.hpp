#pragma once
/// The semantic robot description (MoveIt's SRDF) as far as pushgrasp reads it: the link pairs
/// whose collisions are not checked (`<disable_collisions>`). Everything else MoveIt writes there
/// (groups, group states, end effectors, virtual and passive joints, sphere approximations) is
/// accepted and ignored; anything else is an error. The format and the checks: robot/README.md
/// ("The SRDF subset").

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/errors/diagnostics.hpp"
#include "robot/robot_model.hpp"

namespace pushgrasp::robot {

/// The largest SRDF file read (16 MiB, as for URDFs).
inline constexpr std::size_t kMaxSrdfFileBytes = std::size_t{16} << 20;

/// One `<disable_collisions link1= link2= reason=/>`: the collisions of the two links are not
/// checked (SelfCollision). link1 and link2 are as written (not sorted); both exist in the model.
struct DisabledCollision {
  std::string link1, link2;
  std::string reason;  ///< as written ("Adjacent", "Never", ...); "" when absent
  int line = 0;        ///< of the element in the SRDF, for messages
};

struct SrdfModel {
  std::string name;  ///< the `<robot name>`, equal to the URDF's
  std::vector<DisabledCollision> disabled_collisions;  ///< in document order
};

/// The SRDF `text` checked against `model` (the robot its URDF describes): the root is
/// `<robot name>` with the URDF's robot name; its children are `<disable_collisions>` (attributes
/// **link1**, **link2**, reason; no children) or one of the MoveIt elements that are ignored
/// (group, group_state, end_effector, virtual_joint, passive_joint, link_sphere_approximation; not
/// looked into). Errors, each at its element's line and naming the element and attribute:
/// malformed XML or a NUL byte, MoveIt's enable_collisions and disable_default_collisions (not
/// read, so refused rather than ignored), unknown elements and attributes (with the nearest allowed name
/// within two edits), missing or empty attributes, a link the model does not have (with the
/// nearest link name), a link paired with itself, and a pair given twice (in either order; the
/// line of the first is named). Throws only InputError with every problem found, in the order of
/// the file (at most the first 100, then a count of the rest); nothing half-loads.
SrdfModel ParseSrdf(const std::string& text, const std::string& file_name, const RobotModel& model);

/// ParseSrdf of the file `srdf` (named by its path), read as a regular file of at most
/// kMaxSrdfFileBytes (pushgrasp::ReadInputFile: a FIFO or device is refused without blocking;
/// those failures are diagnostics without a line).
SrdfModel LoadSrdf(const std::filesystem::path& srdf, const RobotModel& model);

}  // namespace pushgrasp::robot
