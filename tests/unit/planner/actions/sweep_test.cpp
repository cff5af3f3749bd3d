#include "planner/actions/sweep.hpp"

#include <gtest/gtest.h>

#include "planner/actions/scene_environment.hpp"
#include "support/action_environment.hpp"
#include "planner/actions/verify.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "regions/goal_region.hpp"

namespace pushgrasp::planner {
namespace {

const std::string kData = PUSHGRASP_SOURCE_DATA_DIR;
const std::string kTestData = PUSHGRASP_TEST_DATA_DIR;

/// The environment with the shipped capture traces (the cereal box's sweep is shipped).
ActionEnvironment Environment(const std::string& path) { return testing::EnvironmentWithShippedCaptures(path, kData); }

/// Sweeps `object` of the scene at `path` out of a vertical strip over its spot, and checks the
/// result: nu[last] inside G built whole, VerifyAction, nothing simulated for box traces.
void ExpectSweptOutOfTheStrip(const std::string& path, const std::string& name, double half_strip) {
  const ActionEnvironment env = Environment(path);
  GoalSpec goal = StableGoal(env);
  goal.ngr = regions::WorkspaceVolume::Prism(
      geometry::PolygonSet::Rectangle({-half_strip, -0.4}, {half_strip, 0.4}), 0.75, 1.2);
  const ActionResult result = Sweep(env, name, goal, {});
  ASSERT_TRUE(result.Succeeded()) << ToString(result.status) << ": " << result.reason;
  const Action& action = *result.action;
  EXPECT_EQ(action.kind, ActionKind::kSweep);
  ASSERT_TRUE(action.push && action.push->sweep_start);
  const ObjectState& object = env.Object(name);
  const regions::InnerRegion<frames::World> g = regions::GoalRegionInner(object.shape, env.supports()[0], goal.ngr);
  EXPECT_TRUE(regions::CertainlyInside(action.nu.back().region, g));
  const Verification verification = VerifyAction(env, action, goal, {}, {.brute_force = true});
  for (const std::string& problem : verification.problems) ADD_FAILURE() << problem;
  EXPECT_EQ(env.SweepCaptureOf(object).Simulations(), 0);
}

TEST(SweepTest, AnUngraspableBinIsSweptOutOfTheNegativeGoalRegion) {
  ExpectSweptOutOfTheStrip(kTestData + "/scenes/actions/sweep_bin.yaml", "bin", 0.05);
}

// The box is swept flush or nearly so: its band (driven by the flat front) lies in front of the
// surface, so a sweep of its depth and the strip's clears the strip.
TEST(SweepTest, AnUngraspableBoxIsSweptOutOfTheNegativeGoalRegion) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/actions/sweep_box.yaml");
  GoalSpec goal = StableGoal(env);
  // A strip through the box's spot, over its height: it must leave it.
  goal.ngr = regions::WorkspaceVolume::Prism(geometry::PolygonSet::Rectangle({-0.05, -0.4}, {0.05, 0.4}), 0.75, 1.2);
  const ActionResult result = Sweep(env, "cereal_box", goal, {});
  ASSERT_TRUE(result.Succeeded()) << ToString(result.status) << ": " << result.reason;
  const Action& action = *result.action;
  EXPECT_EQ(action.kind, ActionKind::kSweep);
  ASSERT_TRUE(action.push && action.push->sweep_start);
  EXPECT_GT(action.push->distance, 0.1);  // the box is 0.2 m wide: it must travel
  // nu[last] is inside G, built whole.
  const ObjectState& box = env.Object("cereal_box");
  const regions::InnerRegion<frames::World> g =
      regions::GoalRegionInner(box.shape, env.supports()[0], goal.ngr);
  EXPECT_TRUE(regions::CertainlyInside(action.nu.back().region, g));
  const Verification verification = VerifyAction(env, action, goal, {}, {.brute_force = true});
  for (const std::string& problem : verification.problems) ADD_FAILURE() << problem;
  // The shipped traces served it: nothing was simulated.
  EXPECT_EQ(env.SweepCaptureOf(box).Simulations(), 0);
}

}  // namespace
}  // namespace pushgrasp::planner
