// Self-collision: which pairs are checked (adjacent links, through links without geometry, and
// disabled pairs left out), touching counts, containment counts, answers equal the oracle's,
// and the shipped WAM: free at rest and at typical configurations, in collision when the
// forearm is folded into the upper arm.

#include <gtest/gtest.h>

#include <stdexcept>

#include "robot/arm.hpp"
#include "robot/self_collision.hpp"
#include "robot/srdf_loader.hpp"
#include "support/meshes.hpp"
#include "support/wam.hpp"

namespace pushgrasp::robot {
namespace {

using Eigen::Isometry3d;
using LinkPair = SelfCollision::LinkPair;

Joint Fixed(const std::string& parent, const std::string& child) {
  Joint joint;
  joint.name = parent + "_" + child;
  joint.parent = parent;
  joint.child = child;
  return joint;
}

/// a -> b (no geometry) -> {c, d}, c -> e: unit cubes (half extent 0.5) at a, c, d, e.
RobotModel Tree() {
  RobotModel model;
  model.name = "tree";
  model.root_link = "a";
  const TriangleMesh cube = geometry::BoxMesh(Vec3(0.5, 0.5, 0.5));
  model.links = {{"a", cube}, {"b", {}}, {"c", cube}, {"d", cube}, {"e", cube}};
  model.joints = {Fixed("a", "b"), Fixed("b", "c"), Fixed("b", "d"), Fixed("c", "e")};
  return model;
}

std::vector<Isometry3d> At(const std::vector<Vec3>& positions) {
  std::vector<Isometry3d> poses;
  for (const Vec3& p : positions) {
    Isometry3d X = Isometry3d::Identity();
    X.translation() = p;
    poses.push_back(X);
  }
  return poses;
}

TEST(SelfCollisionTest, AdjacentLinksAreLinkedThroughLinksWithoutGeometry) {
  const SelfCollision checker(Tree());
  // a, c, d, e are 0, 2, 3, 4. Through b: a-c, a-d and c-d; c-e is a joint.
  EXPECT_EQ(checker.AdjacentPairs(), (std::vector<LinkPair>{{0, 2}, {0, 3}, {2, 3}, {2, 4}}));
  EXPECT_EQ(checker.CheckedPairs(), (std::vector<LinkPair>{{0, 4}, {3, 4}}));
  EXPECT_EQ(checker.Describe({0, 4}), "'a' and 'e'");
}

TEST(SelfCollisionTest, DisabledPairsAreNotChecked) {
  const std::vector<DisabledCollision> disabled = {{"e", "a", "Never", 3}, {"c", "d", "Adjacent", 4}};
  const SelfCollision checker(Tree(), disabled);
  EXPECT_EQ(checker.CheckedPairs(), (std::vector<LinkPair>{{3, 4}}));
  // All five at one place: every checked pair penetrates, the disabled one is not reported.
  const std::vector<Isometry3d> heap = At({Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  EXPECT_EQ(checker.CollidingPairs(heap), (std::vector<LinkPair>{{3, 4}}));
}

TEST(SelfCollisionTest, TouchingAndContainmentCount) {
  const SelfCollision checker(Tree());
  // a and e: apart, then faces touching exactly, then one ulp apart; d far away.
  const Vec3 far(10, 10, 10);
  EXPECT_TRUE(checker.IsFree(At({Vec3::Zero(), far, far, -far, Vec3(2, 0, 0)})));
  EXPECT_EQ(checker.CollidingPairs(At({Vec3::Zero(), far, far, -far, Vec3(1, 0, 0)})), (std::vector<LinkPair>{{0, 4}}));
  EXPECT_TRUE(checker.IsFree(At({Vec3::Zero(), far, far, -far, Vec3(std::nextafter(1.0, 2.0), 0, 0)})));
  // A corner of e on a's edge, e turned 45 degrees about z.
  std::vector<Isometry3d> poses = At({Vec3::Zero(), far, far, -far, Vec3(0.5 + std::sqrt(0.5), 0, 0)});
  poses[4].linear() = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_EQ(checker.CollidingPairs(poses), checker.CollidingPairsBruteForce(poses));
  // e inside a scaled-up a: no triangles meet, containment decides.
  RobotModel model = Tree();
  model.links[0].collision = geometry::BoxMesh(Vec3(2, 2, 2));
  const SelfCollision inside(model);
  const std::vector<Isometry3d> nested = At({Vec3::Zero(), far, far, -far, Vec3(0.25, 0, 0)});
  EXPECT_EQ(inside.CollidingPairs(nested), (std::vector<LinkPair>{{0, 4}}));
  EXPECT_EQ(inside.CollidingPairsBruteForce(nested), (std::vector<LinkPair>{{0, 4}}));
  EXPECT_EQ(inside.FirstCollidingPair(nested), (LinkPair{0, 4}));
}

TEST(SelfCollisionTest, MisuseThrows) {
  RobotModel open = Tree();
  open.links[2].collision.triangles.pop_back();
  EXPECT_THROW(SelfCollision{open}, std::invalid_argument);
  const std::vector<DisabledCollision> unknown = {{"a", "z", "", 1}};
  EXPECT_THROW(SelfCollision(Tree(), unknown), std::invalid_argument);
  const SelfCollision checker(Tree());
  EXPECT_THROW(checker.IsFree(At({Vec3::Zero()})), std::invalid_argument);
  std::vector<Isometry3d> poses = At({Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  poses[4].linear() *= 2;
  EXPECT_THROW(checker.CollidingPairs(poses), std::invalid_argument);
  poses[4] = Isometry3d::Identity();
  poses[4].translation().x() = std::nan("");
  EXPECT_THROW(checker.FirstCollidingPair(poses), std::invalid_argument);
  // A link without geometry may have any pose.
  poses[4] = Isometry3d::Identity();
  poses[1].translation().x() = std::nan("");
  EXPECT_NO_THROW(checker.IsFree(poses));
}

class WamSelfCollisionTest : public ::testing::Test {
 protected:
  WamSelfCollisionTest()
      : model_(testing::LoadWam()),
        srdf_(LoadSrdf(testing::WamFolder() / "wam7.srdf", model_)),
        arm_(model_, KinematicChain(model_, "wam_base", "bhand_grasp_frame")),
        checker_(model_, srdf_.disabled_collisions) {}

  std::vector<LinkPair> Colliding(const std::vector<double>& q) const {
    const std::vector<Isometry3d> poses = arm_.LinkPoses(Eigen::Map<const Eigen::VectorXd>(q.data(), 7));
    const std::vector<LinkPair> pairs = checker_.CollidingPairs(poses);
    EXPECT_EQ(pairs, checker_.CollidingPairsBruteForce(poses));
    EXPECT_EQ(checker_.IsFree(poses), pairs.empty());
    return pairs;
  }
  std::string Names(const std::vector<LinkPair>& pairs) const {
    std::string names;
    for (const LinkPair& p : pairs) names += (names.empty() ? "" : ", ") + checker_.Describe(p);
    return names;
  }
  int Index(const std::string& link) const {
    for (std::size_t i = 0; i < model_.links.size(); ++i) {
      if (model_.links[i].name == link) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no link " << link;
    return -1;
  }

  RobotModel model_;
  SrdfModel srdf_;
  Arm arm_;
  SelfCollision checker_;
};

TEST_F(WamSelfCollisionTest, TheArmIsFreeAtRestAndAtTypicalConfigurations) {
  EXPECT_EQ(Names(Colliding({0, 0, 0, 0, 0, 0, 0})), "");
  EXPECT_EQ(Names(Colliding({0.3, -0.5, 0.7, 1.2, -0.4, 0.8, 0.2})), "");  // data/robots/README.md
  EXPECT_EQ(Names(Colliding({0, 0.9, 0, 1.6, 0, 0.6, 0})), "");            // `pushgrasp robot`'s example
  EXPECT_EQ(Names(Colliding({0, 1.2, 0, 1.8, 0, -1.2, 0})), "");           // reaching forward, hand down
  EXPECT_EQ(Names(Colliding({-1.0, 0.5, 1.0, 2.0, 1.0, 1.0, 2.0})), "");
}

TEST_F(WamSelfCollisionTest, TheForearmFoldedIntoTheUpperArmCollides) {
  const std::vector<LinkPair> pairs = Colliding({0, 0, 0, 3.1, 0, 0, 0});
  const LinkPair upper_fore{Index("wam_link3"), Index("wam_link5")};
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), upper_fore), pairs.end()) << Names(pairs);
}

TEST_F(WamSelfCollisionTest, ChecksEveryPairButTheAdjacentAndDisabledOnes) {
  // 12 links with geometry: 66 pairs; 11 adjacent along the arm and hand (wam_link7-bhand_palm
  // through wam_tool, the fingers on the palm through their knuckles).
  EXPECT_EQ(checker_.AdjacentPairs().size(), 11u);
  EXPECT_EQ(checker_.CheckedPairs().size() + checker_.AdjacentPairs().size() + srdf_.disabled_collisions.size(), 66u);
  const LinkPair flange_palm{Index("wam_link7"), Index("bhand_palm")};
  const LinkPair palm_finger1{Index("bhand_palm"), Index("bhand_finger1")};
  for (const LinkPair& p : {flange_palm, palm_finger1}) {
    EXPECT_NE(std::find(checker_.AdjacentPairs().begin(), checker_.AdjacentPairs().end(), p),
              checker_.AdjacentPairs().end())
        << checker_.Describe(p);
  }
}

}  // namespace
}  // namespace pushgrasp::robot
