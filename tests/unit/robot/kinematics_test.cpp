// Kinematics over a loaded URDF: forward kinematics against poses composed by hand, Jacobians
// against finite differences, mimic joints, whole-tree link poses agreeing with the chain, and
// chains that do not exist.

#include <gtest/gtest.h>

#include <filesystem>

#include "geometry/errors/contract.hpp"
#include "robot/kinematics.hpp"
#include "robot/urdf_loader.hpp"

namespace pushgrasp::robot {
namespace {

namespace fs = std::filesystem;

const fs::path kFixtures = fs::path(PUSHGRASP_TEST_DATA_DIR) / "robots";

RobotModel SmallArm() { return LoadUrdf(kFixtures / "small_arm.urdf", {{}, {kFixtures / "packages"}}).model; }

Eigen::Isometry3d Translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
Eigen::Isometry3d Rotation(const Vec3& axis, double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis.normalized()));
}

void ExpectPoseNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance) {
  EXPECT_LE((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tolerance) << a.matrix() << "\nvs\n" << b.matrix();
}

TEST(KinematicsTest, ChainForwardKinematicsMatchesPosesComposedByHand) {
  const KinematicChain chain(SmallArm(), "base", "tool");
  ASSERT_EQ(chain.Dof(), 4);
  EXPECT_EQ(chain.JointNames(), (std::vector<std::string>{"j1", "j2", "j3", "j4"}));
  for (const Eigen::Vector4d& q : {Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector4d(0.3, -0.7, 0.12, 2.0),
                                   Eigen::Vector4d(-1.9, 1.4, 0.2, -5.0)}) {
    // The fixture's joints, written out: j1 about z at 5 cm, j2 about z after a roll of 90
    // degrees at 0.5 m, j3 along x at 0.4 m, j4 about z after a pitch of 90 degrees, tool 0.1 m
    // along z.
    const Eigen::Isometry3d expected = Translation(0, 0, 0.05) * Rotation(Vec3::UnitZ(), q[0]) *
                                       Translation(0, 0, 0.5) * Rotation(Vec3::UnitX(), M_PI / 2) *
                                       Rotation(Vec3::UnitZ(), q[1]) * Translation(0.4, 0, 0) *
                                       Translation(q[2], 0, 0) * Rotation(Vec3::UnitY(), M_PI / 2) *
                                       Rotation(Vec3::UnitZ(), q[3]) * Translation(0, 0, 0.1);
    ExpectPoseNear(chain.ToolPose(q), expected, 1e-12);
  }
  EXPECT_THROW(chain.ToolPose(Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(KinematicsTest, JacobianMatchesFiniteDifferences) {
  const KinematicChain chain(SmallArm(), "base", "tool");
  const Eigen::Vector4d q(0.4, -0.3, 0.07, 1.1);
  const Matrix6Xd jacobian = chain.Jacobian(q);
  const double h = 1e-6;
  for (int k = 0; k < chain.Dof(); ++k) {
    Eigen::Vector4d plus = q, minus = q;
    plus[k] += h;
    minus[k] -= h;
    const Eigen::Isometry3d a = chain.ToolPose(plus), b = chain.ToolPose(minus);
    const Vec3 linear = (a.translation() - b.translation()) / (2 * h);
    // The angular velocity from the rotation change: R(q + h) R(q - h)^T ~ I + [w] 2h.
    const Eigen::Matrix3d d = a.linear() * b.linear().transpose();
    const Vec3 angular = Vec3(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1)) / (4 * h);
    EXPECT_LE((jacobian.col(k).head<3>() - linear).norm(), 1e-8) << "joint " << k;
    EXPECT_LE((jacobian.col(k).tail<3>() - angular).norm(), 1e-8) << "joint " << k;
  }
}

TEST(KinematicsTest, MimicJointsFollowTheirJointInTreeAndChain) {
  const RobotModel model = SmallArm();
  const TreeKinematics tree(model);
  // Variables: the moving joints that are not mimic joints.
  EXPECT_EQ(tree.VariableNames(), (std::vector<std::string>{"j1", "j2", "j3", "j4", "finger_a_joint"}));
  EXPECT_EQ(tree.VariableIndex("finger_b_joint"), -1);
  Eigen::VectorXd v(5);
  v << 0.3, -0.2, 0.1, 0.5, 0.04;
  const std::vector<Eigen::Isometry3d> poses = tree.LinkPoses(v);
  auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(model.FindLink(name) - model.links.data());
  };
  const Eigen::Isometry3d& tool = poses[index("tool")];
  // finger_a at +0.04 along the tool's y, finger_b mirrored (multiplier -1).
  ExpectPoseNear(tool.inverse() * poses[index("finger_a")], Translation(0, 0.04, 0), 1e-12);
  ExpectPoseNear(tool.inverse() * poses[index("finger_b")], Translation(0, -0.04, 0), 1e-12);
  // The tree and the chain agree, with the base pose applied to every link.
  const KinematicChain chain(model, "base", "tool");
  ExpectPoseNear(tool, chain.ToolPose(v.head<4>()), 1e-12);
  const Eigen::Isometry3d base = Translation(1, 2, 0.7) * Rotation(Vec3::UnitZ(), 0.8);
  ExpectPoseNear(tree.LinkPoses(v, base)[index("tool")], base * tool, 1e-12);
  // A chain through a mimic joint needs the joint it follows on the chain too.
  try {
    const KinematicChain to_finger(model, "tool", "finger_b");
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mimics 'finger_a_joint', which is not on the chain"), std::string::npos)
        << e.what();
  }
}

TEST(KinematicsTest, LimitsComeFromTheChainsJoints) {
  const KinematicChain chain(SmallArm(), "base", "tool");
  EXPECT_DOUBLE_EQ(chain.Lower()[1], -1);
  EXPECT_DOUBLE_EQ(chain.Upper()[2], 0.2);
  EXPECT_TRUE(std::isinf(chain.Upper()[3]));
  EXPECT_DOUBLE_EQ(chain.MaxVelocity()[2], 0.5);
  EXPECT_TRUE(chain.WithinLimits(Eigen::Vector4d(0, 0, 0.1, 100)));
  EXPECT_FALSE(chain.WithinLimits(Eigen::Vector4d(0, 1.6, 0.1, 0)));
}

TEST(KinematicsTest, ChainsThatDoNotExistAreRefusedWithTheirNames) {
  const RobotModel model = SmallArm();
  auto message = [&](const std::string& base, const std::string& tool) {
    try {
      KinematicChain chain(model, base, tool);
    } catch (const ContractViolation& e) {
      EXPECT_EQ(e.file(), "robot/kinematics.cpp") << "contract violations name their source file";
      EXPECT_GT(e.line(), 0);
      return e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("base", "hand"), "chain: tool link 'hand' does not exist");
  EXPECT_EQ(message("palm", "tool"), "chain: base link 'palm' does not exist");
  EXPECT_EQ(message("finger_a", "finger_b"), "chain: tool link 'finger_b' is not below base link 'finger_a'");
  EXPECT_EQ(message("tool", "base"), "chain: tool link 'base' is not below base link 'tool'");
}

}  // namespace
}  // namespace pushgrasp::robot
