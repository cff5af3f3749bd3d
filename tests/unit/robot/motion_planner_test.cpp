// GoTo (OMPL RRT-Connect in joint space) on joint-space obstacles with known answers: a path
// around a wall, failure (not an approximate path) for an enclosed goal, a time-out told from it,
// determinism for a fixed seed, a start in contact, and the motion-check resolution derived from
// link geometry.

#include <gtest/gtest.h>

#include <filesystem>

#include "robot/motion_planner.hpp"
#include "robot/urdf_loader.hpp"

namespace pushgrasp::robot {
namespace {

/// A wall across q0 = 0 with a gap only for q1 > 1.
bool OutsideWall(const Eigen::VectorXd& q) { return !(std::abs(q[0]) < 0.1 && q[1] < 1.0); }

GoToRequest AroundTheWall() {
  GoToRequest r;
  r.start = Eigen::Vector3d(-1, 0, 0);
  r.goal = Eigen::Vector3d(1, 0, 0.5);
  r.lower = Eigen::Vector3d::Constant(-2);
  r.upper = Eigen::Vector3d::Constant(2);
  r.valid = OutsideWall;
  return r;
}

void ExpectValidPath(const GoToResult& result, const GoToRequest& request, double resolution) {
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front(), request.start);
  EXPECT_EQ(result.path.back(), request.goal);
  for (std::size_t k = 0; k + 1 < result.path.size(); ++k) {
    EXPECT_TRUE(MotionIsValid(result.path[k], result.path[k + 1], request.valid, resolution / 4)) << "segment " << k;
  }
}

TEST(GoToTest, FindsAPathAroundAWall) {
  const GoToRequest request = AroundTheWall();
  const GoToResult result = PlanGoTo(request);
  ExpectValidPath(result, request, 0.01);
  // It had to go over the wall's top.
  double highest = -INFINITY;
  for (const Eigen::VectorXd& q : result.path) highest = std::max(highest, q[1]);
  EXPECT_GE(highest, 1.0);
}

TEST(GoToTest, StraightMotionNeedsNoPlanner) {
  GoToRequest request = AroundTheWall();
  request.goal = Eigen::Vector3d(-1, 1.5, 0);
  const GoToResult result = PlanGoTo(request);
  ASSERT_TRUE(result.Succeeded());
  EXPECT_FALSE(result.planned);
  EXPECT_EQ(result.path.size(), 2u);
}

TEST(GoToTest, AnEnclosedGoalIsAFailureNotAnApproximatePath) {
  GoToRequest request = AroundTheWall();
  // The goal sits in a free pocket inside a closed shell of invalid states.
  request.valid = [](const Eigen::VectorXd& q) {
    const double r = (q - Eigen::Vector3d(1, 0, 0.5)).cwiseAbs().maxCoeff();
    return !(r > 0.2 && r < 0.4);
  };
  GoToOptions options;
  options.time_limit = 0.3;
  const GoToResult result = PlanGoTo(request, options);
  EXPECT_EQ(result.status, GoToStatus::kNoPath) << result.reason;
  EXPECT_EQ(ToString(result.status), "no path");
  EXPECT_NE(result.reason.find("no exact path within 0.3 s"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("came within"), std::string::npos) << result.reason;
  EXPECT_TRUE(result.path.empty());
}

TEST(GoToTest, ATimeLimitTooShortToSearchIsATimeOutNotNoPath) {
  // Around the wall needs RRT-Connect (the straight motion crosses it); a microsecond is not
  // enough for its start tree to grow at all.
  const GoToRequest request = AroundTheWall();
  GoToOptions options;
  options.time_limit = 1e-6;
  const GoToResult result = PlanGoTo(request, options);
  EXPECT_EQ(result.status, GoToStatus::kTimedOut) << result.reason;
  EXPECT_EQ(ToString(result.status), "timed out");
  EXPECT_NE(result.reason.find("time limit of 1e-06 s"), std::string::npos) << result.reason;
  EXPECT_TRUE(result.path.empty());
  // The same problem with time enough is solved, by the planner.
  const GoToResult solved = PlanGoTo(request);
  ASSERT_TRUE(solved.Succeeded()) << solved.reason;
  EXPECT_TRUE(solved.planned);
  EXPECT_TRUE(solved.reason.empty());
}

TEST(GoToTest, InvalidGoalOrStartIsReported) {
  GoToRequest request = AroundTheWall();
  request.goal = Eigen::Vector3d(0, 0, 0);
  const GoToResult goal = PlanGoTo(request);
  EXPECT_EQ(goal.status, GoToStatus::kInvalidGoal);
  EXPECT_EQ(goal.reason, "the goal configuration (0, 0, 0) is in collision");
  request = AroundTheWall();
  request.start = Eigen::Vector3d(0.05, 0, 0);
  const GoToResult start = PlanGoTo(request);
  EXPECT_EQ(start.status, GoToStatus::kInvalidStart);
  EXPECT_EQ(start.reason, "the start configuration (0.05, 0, 0) is in collision");
  request.start = Eigen::Vector3d(3, 0, 0);
  EXPECT_THROW(PlanGoTo(request), std::invalid_argument);
}

TEST(GoToTest, FixedSeedGivesTheSamePath) {
  const GoToRequest request = AroundTheWall();
  GoToOptions options;
  options.simplify = false;
  options.seed = 7;
  const GoToResult a = PlanGoTo(request, options), b = PlanGoTo(request, options);
  ASSERT_TRUE(a.Succeeded() && b.Succeeded());
  EXPECT_EQ(a.path, b.path);
  options.seed = 8;
  const GoToResult c = PlanGoTo(request, options);
  ASSERT_TRUE(c.Succeeded());
  EXPECT_NE(a.path, c.path);
}

TEST(GoToTest, AStartInContactMayLeaveTheContactOnly) {
  GoToRequest request = AroundTheWall();
  // The start touches the wall (say, the end of a push); near it the contact is ignored.
  request.start = Eigen::Vector3d(-0.05, 0, 0);
  EXPECT_EQ(PlanGoTo(request).status, GoToStatus::kInvalidStart);
  request.valid_near_start = [](const Eigen::VectorXd&) { return true; };
  const GoToResult result = PlanGoTo(request);
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  // Away from the start every state obeys the full check.
  for (std::size_t k = 0; k + 1 < result.path.size(); ++k) {
    const Eigen::VectorXd &a = result.path[k], &b = result.path[k + 1];
    for (int s = 0; s <= 100; ++s) {
      const Eigen::VectorXd q = a + (b - a) * (s / 100.0);
      if ((q - request.start).norm() > GoToOptions{}.start_escape_radius) {
        EXPECT_TRUE(OutsideWall(q));
      }
    }
  }
}

TEST(GoToTest, CheckResolutionBoundsHowFarAnyPointMoves) {
  const std::filesystem::path fixtures = std::filesystem::path(PUSHGRASP_TEST_DATA_DIR) / "robots";
  const RobotModel model = LoadUrdf(fixtures / "small_arm.urdf", {{}, {fixtures / "packages"}}).model;
  const KinematicChain chain(model, "base", "tool");
  const Eigen::VectorXd levers = LeverArms(model, chain);
  ASSERT_EQ(levers.size(), 4);
  EXPECT_DOUBLE_EQ(levers[2], 1.0);  // prismatic
  // j4 (continuous) turns the wrist cylinder (radius ~0.03, length 0.1), the tool 0.1 m out, and
  // the fingers (prismatic, up to 5 cm) with their spheres.
  EXPECT_GE(levers[3], 0.1 + 0.05);
  const double resolution = CheckResolution(levers, 0.01);
  EXPECT_NEAR(resolution, 0.01 / levers.norm(), 1e-15);
  EXPECT_THROW(CheckResolution(levers, 0), std::invalid_argument);
}

}  // namespace
}  // namespace pushgrasp::robot
