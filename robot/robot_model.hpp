#pragma once
/// A robot as the planner needs it: links with collision meshes in their own frames, and joints
/// (revolute, continuous, prismatic, fixed; mimic joints follow another joint) forming a tree.
/// Loaded from URDF by urdf_loader.hpp; kinematics.hpp builds chains over it.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace pushgrasp::robot {

using geometry::TriangleMesh;
using geometry::Vec3;

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

/// "revolute", "continuous", "prismatic" or "fixed".
std::string ToString(JointType type);

/// q = multiplier * q_followed + offset.
struct Mimic {
  std::string joint;
  double multiplier = 1;
  double offset = 0;
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent;  ///< parent link
  std::string child;   ///< child link
  /// Child frame = parent frame * origin * motion(axis, q).
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Vec3 axis = Vec3::UnitZ();  ///< unit, in the joint (child) frame
  double lower = 0, upper = 0;  ///< position limits (rad or m); continuous joints: -inf, inf
  double max_velocity = 0;      ///< rad/s or m/s; 0 when the URDF gives none
  std::optional<Mimic> mimic;

  bool IsMoving() const { return type != JointType::kFixed; }
};

struct Link {
  std::string name;
  /// All collision geometry of the link, in the link frame (empty for a link without any).
  TriangleMesh collision;
};

struct RobotModel {
  std::string name;
  std::string root_link;
  std::vector<Link> links;
  std::vector<Joint> joints;

  /// nullptr when absent.
  const Link* FindLink(const std::string& name) const;
  const Joint* FindJoint(const std::string& name) const;
  /// The joint whose child is `link`; nullptr for the root.
  const Joint* ParentJoint(const std::string& link) const;
};

}  // namespace pushgrasp::robot
