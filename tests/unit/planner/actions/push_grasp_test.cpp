#include "planner/actions/push_grasp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/actions/scene_environment.hpp"
#include "planner/actions/verify.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::planner {
namespace {

const std::string kData = PUSHGRASP_SOURCE_DATA_DIR;
const std::string kTestData = PUSHGRASP_TEST_DATA_DIR;

/// The environment of a scene file, with its robot.
ActionEnvironment Environment(const std::string& path) {
  const Scene scene = LoadScene(path);
  return MakeActionEnvironment(scene, LoadRobot(scene.robot->description));
}

/// Runs the re-check on an action found with avoidVol = every other object and G = the supports;
/// on small scenes every arm configuration goes to the brute-force oracle.
void ExpectVerified(const ActionEnvironment& env, const Action& action, bool brute_force = true) {
  const Verification verification =
      VerifyAction(env, action, StableGoal(env), AllOtherObjects(env, action.object), {.brute_force = brute_force});
  for (const std::string& problem : verification.problems) ADD_FAILURE() << problem;
}

double DegreesFrom(double angle, double reference) {
  return std::abs(geometry::WrapAngle(angle - reference)) * 180 / M_PI;
}

TEST(PushGraspTest, FindsAPushGraspOfTheCanOnTheDefaultTabletop) {
  const ActionEnvironment env = Environment(kData + "/scenes/tabletop.yaml");
  const ActionResult result = PushGrasp(env, "can", StableGoal(env), AllOtherObjects(env, "can"));
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  const Action& action = *result.action;
  EXPECT_EQ(action.kind, ActionKind::kPushGrasp);
  EXPECT_TRUE(action.penetrated.empty());
  ASSERT_TRUE(action.push);
  EXPECT_GT(action.push->distance, 0);
  EXPECT_LE(action.push->distance, env.options().max_push_distance);
  ASSERT_EQ(action.stages.size(), 3u);
  EXPECT_EQ(action.stages[1].name, "push");
  ExpectVerified(env, action, /*brute_force=*/false);
}

TEST(PushGraspTest, LoneCanWithHighUncertaintyIsPushGraspedButNotGraspedDirectly) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/actions/lone_can.yaml");
  const ActionResult push = PushGrasp(env, "can", StableGoal(env), {});
  ASSERT_TRUE(push.Succeeded()) << push.reason;
  ExpectVerified(env, *push.action);

  const ActionResult direct = DirectGrasp(env, "can", StableGoal(env), {});
  EXPECT_FALSE(direct.Succeeded());
  EXPECT_EQ(direct.status, ActionStatus::kNotCapturable) << direct.reason;
  EXPECT_NE(direct.reason.find("direct-grasp region"), std::string::npos) << direct.reason;
}

TEST(PushGraspTest, DirectGraspSucceedsWhenTheUncertaintyIsSmall) {
  Scene scene = LoadScene(kTestData + "/scenes/actions/lone_can.yaml");
  scene.objects[0].estimate.sigma_x = scene.objects[0].estimate.sigma_y = 0.002;
  const ActionEnvironment env = MakeActionEnvironment(scene, LoadRobot(scene.robot->description));
  const ActionResult direct = DirectGrasp(env, "can", StableGoal(env), {});
  ASSERT_TRUE(direct.Succeeded()) << direct.reason;
  EXPECT_EQ(direct.action->push->distance, 0);
  ExpectVerified(env, *direct.action);
}

TEST(PushGraspTest, DirectionsThroughTheBoxBehindTheCanAreRefused) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/actions/can_box_behind.yaml");
  const regions::WorkspaceVolume avoid = AllOtherObjects(env, "can");
  const ActionResult result = PushGrasp(env, "can", StableGoal(env), avoid);
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  // Pushing away from the robot (+y) drives the hand into the box.
  EXPECT_GT(DegreesFrom(result.action->push->direction, M_PI / 2), 30) << result.action->push->direction;
  ExpectVerified(env, *result.action);
}

TEST(PushGraspTest, AnObjectTooWideForEveryApertureHasNoAperture) {
  Scene scene = LoadScene(kTestData + "/scenes/actions/lone_can.yaml");
  scene.objects[0].shape = mechanics::ObjectShape::Cylinder(0.15, 0.12);
  const ActionEnvironment env = MakeActionEnvironment(scene, LoadRobot(scene.robot->description));
  const ActionResult result = PushGrasp(env, "can", StableGoal(env), {});
  EXPECT_EQ(result.status, ActionStatus::kNoAperture) << result.reason;
}

TEST(PushGraspTest, VerifyActionRejectsAnActionWhoseFinalPoseLeavesG) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/actions/lone_can.yaml");
  const ActionResult result = PushGrasp(env, "can", StableGoal(env), {});
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  // G shrunk to a strip far from the push: the same action no longer ends inside it.
  GoalSpec far = StableGoal(env);
  far.supports[0].area = geometry::PolygonSet::Rectangle({0.4, 0.2}, {0.6, 0.4});
  EXPECT_FALSE(VerifyAction(env, *result.action, far, {}).Ok());
  // And a trajectory moved away from the push.
  Action shifted = *result.action;
  for (TimedConfiguration& c : shifted.trajectory) c.q[0] += 0.2;
  EXPECT_FALSE(VerifyAction(env, shifted, StableGoal(env), {}).Ok());
}

}  // namespace
}  // namespace pushgrasp::planner
