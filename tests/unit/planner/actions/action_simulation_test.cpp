// The actions the library returns against the forward simulator: starts sampled in the true
// uncertainty ellipsoid U, each with parameters drawn from the object's ranges, are simulated
// along the action's push (mechanics::SimulatePush in the pusher frame, which is the action's
// frame: kX_HP_PushGrasp, kX_SP_Sweep), and every one must end as the action promises (a
// push-grasp: captured by the end of the push; a sweep: touched and still pushed at its end)
// with its pose at every sampled travel of nu inside nu's region for that travel (world frame),
// and its end pose inside nu.back(). No part of the action library is used to decide: only the
// action's PushChoice (hand frame at the push's start, aperture, distance) and nu.
//
// PUSHGRASP_ACTION_SIM_SAMPLES overrides the number of starts per action (default 1,000).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/actions/push_grasp.hpp"
#include "planner/actions/scene_environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "regions/capture_library.hpp"
#include "regions/mechanics/push_simulator.hpp"
#include "regions/sweep_capture.hpp"
#include "regions/uncertainty_region.hpp"
#include "support/action_environment.hpp"
#include "support/sampling.hpp"

#include "planner/actions/sweep.hpp"

namespace pushgrasp::planner {
namespace {

using mechanics::PushOutcome;
using mechanics::PushParameters;
using mechanics::PusherProfile;
using mechanics::SimulatedPose;
using mechanics::SimulationOptions;
using mechanics::SimulationResult;

const std::string kData = PUSHGRASP_SOURCE_DATA_DIR;
const std::string kTestData = PUSHGRASP_TEST_DATA_DIR;

/// The simulator's step error at its default 0.1 mm step (its convergence test bounds it by
/// 0.1 mm; capture_soundness_test.cpp allows it for cylinder regions, closed forms that reach
/// the model's exact boundary). Push-grasps are simulated this much past d so that a failure
/// says whether a start was captured just after d, but must be captured by d: no allowance.
constexpr double kSimulatorError = 1e-4;

int Samples() {
  const char* text = std::getenv("PUSHGRASP_ACTION_SIM_SAMPLES");
  return text ? std::max(1, std::atoi(text)) : 1000;
}

/// A scene file loaded with its robot, and the action environment built from them. The scene
/// is kept for what the environment does not hold: the Gaussian estimates and the options that
/// define the true ellipsoid U.
struct SceneCase {
  explicit SceneCase(const std::string& path, std::shared_ptr<regions::CaptureLibrary> captures = nullptr)
      : scene(LoadScene(path)), env(MakeActionEnvironment(scene, LoadRobot(scene.robot->description), {}, captures)) {}

  const SceneObject& Object(const std::string& name) const {
    for (const SceneObject& o : scene.objects) {
      if (o.name == name) return o;
    }
    throw std::invalid_argument("no object '" + name + "' in scene " + scene.name);
  }

  Scene scene;
  ActionEnvironment env;
};

/// What simulating an action's starts found.
struct StartsReport {
  int simulated = 0;
  /// Push-grasps: not captured within d. Sweeps: not touched within d, or lost (escaped,
  /// jammed) before its end.
  int failed_outcome = 0;
  int nu_checks = 0;     ///< poses checked against nu's regions (every start, every sampled travel)
  int outside_nu = 0;    ///< of those, outside nu[k]
  int outside_last = 0;  ///< end poses (at travel d) outside nu.back()
  int captured_after_d = 0;       ///< push-grasps: captured in (d, d + kSimulatorError] (failures)
  double max_capture_travel = 0;  ///< push-grasps: the latest capture, m
  std::string first_failure;      ///< the first failing start, its parameters and the check
};

/// Parameters drawn from the object's ranges: mu and c uniform, a centre of friction of the list.
PushParameters SampleParameters(std::mt19937_64& rng, const mechanics::PushParameterRanges& ranges) {
  PushParameters params;
  params.mu = testing::Uniform(rng, ranges.mu_lo, ranges.mu_hi);
  params.c = testing::Uniform(rng, ranges.c_lo, ranges.c_hi);
  std::uniform_int_distribution<std::size_t> cof(0, ranges.cof_offsets.size() - 1);
  params.cof_offset = ranges.cof_offsets[cof(rng)];
  return params;
}

/// The simulated pose at `travel` (pusher frame): linear between the recorded poses around it
/// (before the first contact the motion is exactly linear, and no step is longer than 0.1 mm);
/// after the last one the last pose, at rest in the world if the object escaped (moving by
/// (0, -1) per travel in the pusher frame), else held by the pusher (captured, or fast-forwarded).
SimulatedPose PoseAt(const SimulationResult& r, double travel) {
  const std::vector<SimulatedPose>& t = r.trajectory;
  if (travel <= t.front().travel) return t.front();
  if (travel >= t.back().travel) {
    SimulatedPose at = t.back();
    if (r.outcome == PushOutcome::kEscaped) at.y -= travel - at.travel;
    at.travel = travel;
    return at;
  }
  std::size_t i = 1;
  while (t[i].travel < travel) ++i;
  const SimulatedPose& a = t[i - 1];
  const SimulatedPose& b = t[i];
  const double f = b.travel > a.travel ? (travel - a.travel) / (b.travel - a.travel) : 1.0;
  return {travel, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * (b.theta - a.theta)};
}

template <class Pose>
std::string Show(const Pose& X) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << X.x << ", " << X.y << ", " << X.theta << ")";
  return out.str();
}

enum class Expect { kCaptured, kSwept };

/// Where starts and parameters come from: uniform in U with parameters uniform in the ranges,
/// or on U's surface (pulled in by testing::kShrink, so true members) at the ranges' extremes in
/// turn (PushParameterRanges::Extremes), where a capture region is hardest to satisfy.
enum class Starts { kInside, kBoundaryAtExtremes };

/// Samples `samples` starts in the true U of the action's object (as `starts` says;
/// InUncertaintyEllipsoid checked), expresses each in the action's frame F at the push's start
/// (X_FO = X_WF^-1 X_WO), simulates the push of distance d with `profile` at parameters of the
/// object's ranges (fixed 0.1 mm steps, the simulator's default), and checks the
/// outcome `expect` asks for, the pose at every travel of nu (in the world: X_WF (0, s, 0)
/// X_FP X_PO(s)) inside nu[k], and the end pose inside nu.back(). Deterministic in `seed`.
template <class Frame>
StartsReport SimulateStarts(const SceneCase& c, const Action& action, const geometry::Pose2<frames::World, Frame>& X_WF,
                            const geometry::Pose2<Frame, frames::Pusher>& X_FP, const PusherProfile& profile,
                            Expect expect, Starts starts, int samples, std::uint64_t seed) {
  StartsReport report;
  const ObjectState& object = c.env.Object(action.object);
  const SceneObject& scene_object = c.Object(action.object);
  const regions::UncertaintyOptions u_options = c.scene.options.Uncertainty();
  const double d = action.push->distance;
  const double max_travel = expect == Expect::kCaptured ? d + kSimulatorError : d;
  const std::vector<PushParameters> extremes = object.ranges.Extremes();
  std::mt19937_64 rng(seed);
  const auto fail = [&](int& counter, const std::string& why) {
    if (counter++ == 0 && report.first_failure.empty()) report.first_failure = why;
  };
  for (int n = 0; n < samples; ++n) {
    const Eigen::Vector3d q =
        starts == Starts::kInside ? testing::PoseInEllipsoid(rng, object.shape, scene_object.estimate, u_options)
                                  : testing::PoseOnEllipsoid(rng, object.shape, scene_object.estimate, u_options);
    if (!regions::InUncertaintyEllipsoid(object.shape, scene_object.estimate, u_options, q.x(), q.y(), q.z())) {
      ADD_FAILURE() << "sampler: " << q.transpose() << " is not in U";
      continue;
    }
    const geometry::Pose2<frames::World, frames::Object> X_WO{q.x(), q.y(), q.z()};
    const geometry::Pose2<frames::Pusher, frames::Object> X_PO = X_FP.Inverse() * (X_WF.Inverse() * X_WO);
    const PushParameters params = starts == Starts::kInside ? SampleParameters(rng, object.ranges)
                                                            : extremes[static_cast<std::size_t>(n) % extremes.size()];
    SimulationOptions options;
    options.max_travel = max_travel;
    const SimulationResult r = mechanics::SimulatePush(object.shape, {0, X_PO.x, X_PO.y, X_PO.theta}, profile, params,
                                                       options);
    ++report.simulated;
    std::ostringstream start;
    start.precision(10);
    start << "start #" << n << " X_WO " << Show(X_WO) << " (pusher frame " << Show(X_PO) << "), mu " << params.mu
          << ", c " << params.c << ", cof (" << params.cof_offset.x() << ", " << params.cof_offset.y() << "); "
          << ToString(r.outcome) << " at travel " << r.final_pose.travel << ", first contact at "
          << r.first_contact_travel << ", push distance d " << d;
    if (expect == Expect::kCaptured) {
      if (r.outcome == PushOutcome::kCaptured) {
        report.max_capture_travel = std::max(report.max_capture_travel, r.capture_travel);
        report.captured_after_d += r.capture_travel > d;
      }
      if (r.outcome != PushOutcome::kCaptured || r.capture_travel > d) {
        fail(report.failed_outcome, start.str() + ": not captured within d");
      }
    } else if (r.outcome != PushOutcome::kMaxTravel || r.first_contact_travel > d) {
      fail(report.failed_outcome, start.str() + ": not both touched within d and still pushed at its end");
    }
    const auto world_at = [&](double s) {
      return X_WF * geometry::Pose2<Frame, Frame>{0, s, 0} * X_FP * PoseAt(r, s).X_PO();
    };
    for (std::size_t k = 0; k < action.nu.size(); ++k) {
      const geometry::Pose2<frames::World, frames::Object> X_WO_s = world_at(action.nu[k].travel);
      ++report.nu_checks;
      if (!action.nu[k].region.ContainsPose(X_WO_s)) {
        fail(report.outside_nu, start.str() + ": the pose " + Show(X_WO_s) + " at travel " +
                                    std::to_string(action.nu[k].travel) + " is outside nu[" + std::to_string(k) + "]");
      }
    }
    const geometry::Pose2<frames::World, frames::Object> X_WO_end = world_at(d);
    if (!action.nu.back().region.ContainsPose(X_WO_end)) {
      fail(report.outside_last, start.str() + ": the end pose " + Show(X_WO_end) + " is outside nu.back()");
    }
  }
  return report;
}

/// A push-grasp's starts (SimulateStarts): the hand frame H at the push's start is
/// PushChoice::hand_start, the profile HandGeometry::PushGraspProfile at the chosen aperture.
StartsReport SimulatePushGraspStarts(const SceneCase& c, const Action& action, int samples,
                                     Starts starts = Starts::kInside, std::uint64_t seed = 1) {
  return SimulateStarts(c, action, action.push->hand_start, regions::kX_HP_PushGrasp,
                        c.env.hand().PushGraspProfile(action.push->aperture), Expect::kCaptured, starts, samples, seed);
}

/// A sweep's starts (SimulateStarts), each touched within d and still pushed at its end. The
/// sweep frame S in the world is PushChoice::sweep_start (regions/sweep_capture.hpp: +y the
/// sweep direction, the sweeping surface's flat front on y = 0); nu[k] is the region at travel s
/// in the world with S moved by s along its +y. The profile is HandGeometry::SweepProfile at the
/// chosen aperture (in S it does not depend on the aperture).
StartsReport SimulateSweepStarts(const SceneCase& c, const Action& action, int samples,
                                 Starts starts = Starts::kInside, std::uint64_t seed = 2) {
  const geometry::Pose2<frames::World, frames::Sweep> X_WS = action.push->sweep_start.value();
  return SimulateStarts(c, action, X_WS, regions::kX_SP_Sweep, c.env.hand().SweepProfile(action.push->aperture),
                        Expect::kSwept, starts, samples, seed);
}

/// nu is usable: samples from travel 0 to d, the last at d.
::testing::AssertionResult NuSpansThePush(const Action& action) {
  if (!action.push) return ::testing::AssertionFailure() << "the action has no push";
  if (action.nu.size() < 2) return ::testing::AssertionFailure() << "nu has " << action.nu.size() << " samples";
  if (action.nu.front().travel != 0 || std::abs(action.nu.back().travel - action.push->distance) > 1e-12) {
    return ::testing::AssertionFailure() << "nu spans [" << action.nu.front().travel << ", "
                                         << action.nu.back().travel << "], the push " << action.push->distance;
  }
  return ::testing::AssertionSuccess();
}

void ExpectEveryStartAsPromised(const StartsReport& r, const Action& action, int samples) {
  EXPECT_EQ(r.simulated, samples);
  EXPECT_EQ(r.nu_checks, samples * static_cast<int>(action.nu.size()));
  EXPECT_EQ(r.failed_outcome, 0) << r.first_failure;
  EXPECT_EQ(r.outside_nu, 0) << r.first_failure;
  EXPECT_EQ(r.outside_last, 0) << r.first_failure;
  std::cout << "[ simulated ] " << r.simulated << " starts, d " << action.push->distance << " m, aperture "
            << action.push->aperture << " m, direction " << action.push->direction << " rad, lateral offset "
            << action.push->lateral_offset << " m, " << action.nu.size()
            << " nu samples";
  if (r.max_capture_travel > 0) {
    std::cout << "; latest capture at " << r.max_capture_travel << " m (" << r.captured_after_d << " after d)";
  }
  std::cout << "\n";
}

/// One fixture per scene: the scene, its environment and the push-grasp of `Scene::kObject` with
/// G = the supports and avoidVol = every other object, found once per suite.
template <class SceneTag>
class SceneSimulationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    case_.reset(new SceneCase(SceneTag::Path()));
    push_grasp_.emplace(PushGrasp(case_->env, SceneTag::kObject, StableGoal(case_->env),
                                  AllOtherObjects(case_->env, SceneTag::kObject)));
  }
  static void TearDownTestSuite() {
    push_grasp_.reset();
    case_.reset();
  }

  const SceneCase& Case() const { return *case_; }
  const ActionResult& PushGraspResult() const { return *push_grasp_; }

  void CheckPushGrasp(Starts starts) const {
    ASSERT_TRUE(PushGraspResult().Succeeded()) << PushGraspResult().reason;
    const Action& action = *PushGraspResult().action;
    ASSERT_TRUE(NuSpansThePush(action));
    ExpectEveryStartAsPromised(SimulatePushGraspStarts(Case(), action, Samples(), starts), action, Samples());
  }

  void CheckSweep() const {
    const ActionResult sweep = Sweep(case_->env, SceneTag::kObject, StableGoal(case_->env),
                                     AllOtherObjects(case_->env, SceneTag::kObject));
    ASSERT_TRUE(sweep.Succeeded()) << sweep.reason;
    const Action& action = *sweep.action;
    ASSERT_EQ(action.kind, ActionKind::kSweep);
    ASSERT_TRUE(NuSpansThePush(action));
    ExpectEveryStartAsPromised(SimulateSweepStarts(Case(), action, Samples()), action, Samples());
  }

 private:
  static inline std::unique_ptr<SceneCase> case_;
  static inline std::optional<ActionResult> push_grasp_;
};

struct LoneCanScene {
  static std::string Path() { return kTestData + "/scenes/actions/lone_can.yaml"; }
  static constexpr const char* kObject = "can";
};
struct CanBoxBehindScene {
  static std::string Path() { return kTestData + "/scenes/actions/can_box_behind.yaml"; }
  static constexpr const char* kObject = "can";
};
struct TabletopScene {
  static std::string Path() { return kData + "/scenes/tabletop.yaml"; }
  static constexpr const char* kObject = "can";
};

using LoneCanSimulationTest = SceneSimulationTest<LoneCanScene>;
using CanBoxBehindSimulationTest = SceneSimulationTest<CanBoxBehindScene>;
using TabletopSimulationTest = SceneSimulationTest<TabletopScene>;

TEST_F(LoneCanSimulationTest, PushGraspCapturesEveryStartInUWithPosesInsideNu) { CheckPushGrasp(Starts::kInside); }
TEST_F(CanBoxBehindSimulationTest, PushGraspCapturesEveryStartInUWithPosesInsideNu) { CheckPushGrasp(Starts::kInside); }
TEST_F(TabletopSimulationTest, PushGraspCapturesEveryStartInUWithPosesInsideNu) { CheckPushGrasp(Starts::kInside); }

// The same on U's surface at the parameter extremes, where the push distance is decided.
TEST_F(LoneCanSimulationTest, PushGraspCapturesEveryStartOnUsBoundaryAtTheExtremes) {
  CheckPushGrasp(Starts::kBoundaryAtExtremes);
}
TEST_F(CanBoxBehindSimulationTest, PushGraspCapturesEveryStartOnUsBoundaryAtTheExtremes) {
  CheckPushGrasp(Starts::kBoundaryAtExtremes);
}
TEST_F(TabletopSimulationTest, PushGraspCapturesEveryStartOnUsBoundaryAtTheExtremes) {
  CheckPushGrasp(Starts::kBoundaryAtExtremes);
}

// The checks can fail: the same push-grasp stopped at half its distance leaves starts
// uncaptured, and its end poses outside the full push's last nu region.
TEST_F(LoneCanSimulationTest, AHalfLengthPushLeavesStartsUncapturedAndOutsideNu) {
  ASSERT_TRUE(PushGraspResult().Succeeded()) << PushGraspResult().reason;
  Action half = *PushGraspResult().action;
  half.push->distance /= 2;
  const StartsReport r = SimulatePushGraspStarts(Case(), half, 200);
  EXPECT_GT(r.failed_outcome, 0);
  EXPECT_GT(r.outside_last, 0);
}

/// A sweep built by hand from the capture library (no sweep action yet): the sweep frame S
/// placed so that U of `object`, centred over the middle of the sweeping surface's flat front,
/// lies in front of it; d long enough for U to lie inside the sweep capture region; nu from
/// SweepCapture::UncertaintyDuring moved to the world, S moved by s along its +y (the
/// assumption SimulateSweepStarts makes of the sweep action).
Action HandBuiltSweep(const SceneCase& c, const std::string& name, double direction) {
  const ObjectState& object = c.env.Object(name);
  const mechanics::HandGeometry& hand = c.env.hand();
  const double aperture = hand.apertures.back();
  const regions::SweepCapture& sweep = c.env.SweepCaptureOf(object);
  const double x_middle = (hand.wrist_length - hand.finger_radius - (hand.finger_length - hand.finger_radius)) / 2;
  // U's centre 1 cm further out than its reach along the direction: in front of the surface.
  const geometry::Box2d u_box = object.uncertainty.Projection().Bounds();
  const double reach = std::max(u_box.max.x() - u_box.min.x(), u_box.max.y() - u_box.min.y()) / 2;
  const double y_centre = object.shape.BoundingRadius() + reach + 0.01;
  const auto X_WS_hand = HandFrame(object.estimate, direction) * geometry::Pose2<frames::Hand, frames::Hand>{
                                                                     -x_middle, -y_centre, 0};
  const geometry::Pose2<frames::World, frames::Sweep> X_WS{X_WS_hand.x, X_WS_hand.y, X_WS_hand.theta};
  const regions::OuterRegion<frames::Sweep> u_in_sweep = object.uncertainty.ChangedFrame(X_WS.Inverse());
  const double d = 2 * reach + 0.02;
  EXPECT_TRUE(regions::CertainlyInside(u_in_sweep, sweep.Region(d).region)) << "U is not inside the sweep region";

  Action action;
  action.kind = ActionKind::kSweep;
  action.object = name;
  action.push = PushChoice{direction, aperture, 0, 0, d, X_WS_hand, X_WS};
  action.nu.push_back({0.0, object.uncertainty});
  const int steps = std::max(1, static_cast<int>(std::ceil(d / c.env.options().nu_step)));
  for (const auto& during : sweep.UncertaintyDuring(u_in_sweep, d, steps)) {
    if (during.travel == 0) continue;
    action.nu.push_back(
        {during.travel, during.region.ChangedFrame(X_WS * geometry::Pose2<frames::Sweep, frames::Sweep>{0, during.travel, 0})});
  }
  return action;
}

// SimulateSweepStarts on the hand-built sweep: every start is touched, still pushed at the
// end, and inside nu along the sweep and at its end (the helper works, and so does the sweep
// capture library in the world frame).
TEST_F(LoneCanSimulationTest, HandBuiltSweepKeepsEveryStartInsideNu) {
  for (double direction : {M_PI / 2, 0.3}) {
    SCOPED_TRACE("direction " + std::to_string(direction));
    const Action sweep = HandBuiltSweep(Case(), "can", direction);
    ASSERT_TRUE(NuSpansThePush(sweep));
    ExpectEveryStartAsPromised(SimulateSweepStarts(Case(), sweep, Samples()), sweep, Samples());
  }
}

// Sweeps of the can (G = the supports, avoidVol = every other object). With the box behind it in
// avoidVol no sweep exists (every direction's hand or nu meets the box), so that scene has none.
TEST_F(LoneCanSimulationTest, SweepKeepsEveryStartInUInsideNu) { CheckSweep(); }
TEST_F(TabletopSimulationTest, SweepKeepsEveryStartInUInsideNu) { CheckSweep(); }

// The box sweep of sweep_test.cpp: the cereal box (too wide to grasp) swept out of a 10 cm strip
// over its spot, with the shipped traces. Every start in U, and every start on U's surface at
// the parameter extremes, is touched within d, still pushed at its end, and inside nu along the
// sweep and at its end: the box's band (poses on the front of the surface) holds them all.
TEST(BoxSweepSimulationTest, SweepKeepsEveryStartInUInsideNu) {
  const SceneCase c(kTestData + "/scenes/actions/sweep_box.yaml", testing::ShippedCaptures(kData));
  GoalSpec goal = StableGoal(c.env);
  goal.ngr = regions::WorkspaceVolume::Prism(geometry::PolygonSet::Rectangle({-0.05, -0.4}, {0.05, 0.4}), 0.75, 1.2);
  const ActionResult sweep = Sweep(c.env, "cereal_box", goal, {});
  ASSERT_TRUE(sweep.Succeeded()) << sweep.reason;
  const Action& action = *sweep.action;
  ASSERT_EQ(action.kind, ActionKind::kSweep);
  ASSERT_TRUE(NuSpansThePush(action));
  ExpectEveryStartAsPromised(SimulateSweepStarts(c, action, Samples()), action, Samples());
  ExpectEveryStartAsPromised(SimulateSweepStarts(c, action, Samples(), Starts::kBoundaryAtExtremes), action, Samples());
}

}  // namespace
}  // namespace pushgrasp::planner
