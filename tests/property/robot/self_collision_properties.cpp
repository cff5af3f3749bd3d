// SelfCollision against its brute-force oracle (SolidsPenetrate on every checked pair of posed
// meshes): zero disagreements on random configurations of the shipped WAM (arm and fingers
// anywhere within their limits), and on random chains of boxes and cylinder meshes posed on
// dyadic grids, so that faces rest on faces, corners on faces, one ulp apart, and links lie
// inside others. FirstCollidingPair and IsFree agree with the full answer.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "robot/arm.hpp"
#include "robot/self_collision.hpp"
#include "robot/srdf_loader.hpp"
#include "support/mesh_generators.hpp"
#include "support/wam.hpp"

namespace pushgrasp::robot {
namespace {

using Eigen::Isometry3d;
using LinkPair = SelfCollision::LinkPair;
using testing::Dyadic;
using testing::GenAxisRotation;
using testing::GenLinkShape;
using testing::GenRotation;
using testing::LinkShape;
using testing::Uniform;

/// The three answers of `checker` agree with the oracle's.
void CheckAnswers(const SelfCollision& checker, const std::vector<Isometry3d>& poses, const std::string& what) {
  const std::vector<LinkPair> oracle = checker.CollidingPairsBruteForce(poses);
  const std::vector<LinkPair> fast = checker.CollidingPairs(poses);
  if (fast != oracle) {
    std::ostringstream log;
    log << what << "\noracle:";
    for (const LinkPair& p : oracle) log << " " << checker.Describe(p);
    log << "\nfast:";
    for (const LinkPair& p : fast) log << " " << checker.Describe(p);
    RC_LOG() << log.str() << "\n";
  }
  RC_ASSERT(fast == oracle);
  const std::optional<LinkPair> first = checker.FirstCollidingPair(poses);
  RC_ASSERT(first.has_value() == !oracle.empty());
  if (first) RC_ASSERT(*first == oracle.front());
  RC_ASSERT(checker.IsFree(poses) == oracle.empty());
}

struct Wam {
  RobotModel model = testing::LoadWam();
  SrdfModel srdf = LoadSrdf(testing::WamFolder() / "wam7.srdf", model);
  SelfCollision checker{model, srdf.disabled_collisions};
};

const Wam& SharedWam() {
  static const Wam wam;
  return wam;
}

RC_GTEST_PROP(SelfCollisionVsOracle, WamConfigurationsAgree, ()) {
  const Wam& wam = SharedWam();
  Arm arm(wam.model, KinematicChain(wam.model, "wam_base", "bhand_grasp_frame"));
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  const auto within = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (const char* finger : {"bhand_spread", "bhand_finger1_proximal", "bhand_finger2_proximal", "bhand_finger3_proximal"}) {
    const Joint* joint = wam.model.FindJoint(finger);
    arm.SetOtherJoint(finger, within(joint->lower, joint->upper));
  }
  int colliding = 0;
  for (int round = 0; round < 3; ++round) {  // the oracle takes ~30 ms per configuration
    Eigen::VectorXd q(arm.Dof());
    for (int k = 0; k < arm.Dof(); ++k) q[k] = within(arm.chain().Lower()[k], arm.chain().Upper()[k]);
    std::ostringstream what;
    what << "q = " << q.transpose();
    const std::vector<Isometry3d> poses = arm.LinkPoses(q);
    CheckAnswers(wam.checker, poses, what.str());
    colliding += wam.checker.IsFree(poses) ? 0 : 1;
  }
  RC_CLASSIFY(colliding > 0, "some configuration collides");
}

/// A pose on a coarse dyadic grid (faces and corners coincide often), axis-aligned or turned by
/// quarter turns, sometimes generic, sometimes one ulp off the grid.
Isometry3d GenGridPose(std::string& how) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = Vec3(Dyadic(-0.25, 0.25, 4), Dyadic(-0.25, 0.25, 4), Dyadic(-0.25, 0.25, 4));
  switch (Uniform(0, 4)) {
    case 0:
      how = "grid";
      break;
    case 1:
      X.linear() = GenAxisRotation();
      how = "grid, quarter turns";
      break;
    case 2:
      X.linear() = GenRotation();
      how = "generic rotation";
      break;
    default:
      X.translation().x() = std::nextafter(X.translation().x(), 1.0);
      how = "one ulp off the grid";
      break;
  }
  return X;
}

RC_GTEST_PROP(SelfCollisionVsOracle, DegenerateChainsAgree, ()) {
  // A chain l0 - l1 - ... (fixed joints; only adjacency matters), every other link sometimes
  // without geometry, so that pairs are skipped through it.
  RobotModel model;
  model.name = "chain";
  const int n = Uniform(3, 7);
  std::vector<std::string> shapes;
  for (int i = 0; i < n; ++i) {
    Link link{"l" + std::to_string(i), {}};
    if (i % 2 == 0 || Uniform(0, 3) != 0) {
      const LinkShape shape = GenLinkShape(12);
      link.collision = shape.mesh;
      shapes.push_back(shape.description);
    } else {
      shapes.push_back("no geometry");
    }
    model.links.push_back(std::move(link));
    if (i > 0) {
      Joint joint;
      joint.name = "j" + std::to_string(i);
      joint.parent = "l" + std::to_string(i - 1);
      joint.child = "l" + std::to_string(i);
      model.joints.push_back(joint);
    }
  }
  model.root_link = "l0";
  const SelfCollision checker(model);
  int colliding = 0;
  for (int round = 0; round < 10; ++round) {
    std::vector<Isometry3d> poses;
    std::ostringstream what;
    for (int i = 0; i < n; ++i) {
      std::string how;
      poses.push_back(GenGridPose(how));
      what << "l" << i << ": " << shapes[static_cast<std::size_t>(i)] << ", " << how << ", at "
           << poses.back().translation().transpose() << "\n";
    }
    CheckAnswers(checker, poses, what.str());
    colliding += checker.IsFree(poses) ? 0 : 1;
  }
  RC_CLASSIFY(colliding > 0, "some pose set collides");
}

}  // namespace
}  // namespace pushgrasp::robot
