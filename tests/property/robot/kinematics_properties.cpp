// Inverse kinematics of the shipped arm: for random reachable tool poses (FK of random
// configurations within the limits), IK converges within its tolerances and FK(IK(p)) = p.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "robot/inverse_kinematics.hpp"
#include "support/wam.hpp"

namespace pushgrasp::robot {
namespace {

const KinematicChain& Wam() {
  static const KinematicChain chain(testing::LoadWam(), "wam_base", "bhand_grasp_frame");
  return chain;
}

rc::Gen<Eigen::VectorXd> GenConfiguration() {
  return rc::gen::exec([] {
    Eigen::VectorXd q(7);
    for (int k = 0; k < 7; ++k) {
      const double t = *rc::gen::inRange(0, 1000001) / 1e6;
      q[k] = Wam().Lower()[k] + t * (Wam().Upper()[k] - Wam().Lower()[k]);
    }
    return q;
  });
}

RC_GTEST_PROP(Kinematics, IkOfAReachablePoseReachesIt, ()) {
  const Eigen::VectorXd truth = *GenConfiguration();
  const Eigen::Isometry3d target = Wam().ToolPose(truth);
  IkOptions options;
  options.seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const IkResult ik = SolveIk(Wam(), target, Eigen::VectorXd::Zero(7), options);
  RC_ASSERT(ik.Succeeded());
  RC_ASSERT(Wam().WithinLimits(ik.q));
  const Eigen::Isometry3d reached = Wam().ToolPose(ik.q);
  RC_ASSERT((reached.translation() - target.translation()).norm() <= options.position_tolerance);
  RC_ASSERT(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle() <= options.orientation_tolerance);
}

RC_GTEST_PROP(Kinematics, IkIsDeterministicForASeed, ()) {
  const Eigen::Isometry3d target = Wam().ToolPose(*GenConfiguration());
  IkOptions options;
  options.seed = 5;
  const IkResult a = SolveIk(Wam(), target, Eigen::VectorXd::Zero(7), options);
  const IkResult b = SolveIk(Wam(), target, Eigen::VectorXd::Zero(7), options);
  RC_ASSERT(a.q == b.q);
  RC_ASSERT(a.attempts == b.attempts);
}

}  // namespace
}  // namespace pushgrasp::robot
