#include "planner/actions/push_grasp.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "planner/actions/scene_environment.hpp"
#include "planner/actions/verify.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::planner {
namespace {

const std::string kData = PUSHGRASP_SOURCE_DATA_DIR;

TEST(PushGraspTest, FindsAPushGraspOfTheCanOnTheTabletop) {
  const Scene scene = LoadScene(kData + "/scenes/tabletop.yaml");
  const LoadedRobot robot = LoadRobot(scene.robot->description);
  const ActionEnvironment env = MakeActionEnvironment(scene, robot);
  const ActionResult result = PushGrasp(env, "can", StableGoal(env), AllOtherObjects(env, "can"));
  std::cerr << ToString(result.status) << ": " << result.reason << "\n candidates " << result.times.candidates
            << " ordering " << result.times.ordering_ms << " capture " << result.times.capture_ms << " ik "
            << result.times.ik_ms << " collision " << result.times.collision_ms << "\n";
  if (result.best_candidate) {
    for (const auto& name : result.best_candidate->penetrated) std::cerr << " penetrates " << name << "\n";
  }
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  const PushChoice& push = *result.action->push;
  std::cerr << "direction " << push.direction << " aperture " << push.aperture << " offset " << push.lateral_offset
            << " distance " << push.distance << " waypoints " << result.action->trajectory.size() << "\n";
  const Verification verification = VerifyAction(env, *result.action, StableGoal(env), AllOtherObjects(env, "can"));
  for (const auto& p : verification.problems) std::cerr << "problem: " << p << "\n";
  EXPECT_TRUE(verification.Ok());
}

}  // namespace
}  // namespace pushgrasp::planner
