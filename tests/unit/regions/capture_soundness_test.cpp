// Capture regions against the forward simulator (DESIGN.md section 7): poses sampled inside
// C(a, d) are each simulated at every parameter extreme and must all be captured within d
// (cylinders: within d plus the simulator's step error, since the closed-form region reaches the
// exact boundary; box regions already keep that margin). Tightness compares the region's area
// with the true capture set, estimated from simulations independently of the code under test:
// cylinders on a dense lateral grid (translation invariance makes one simulation per column
// exact in y: the set is y_contact <= y <= y_contact + d - d*(x)); boxes by brute force, a
// simulation from every cell of a grid over a narrow slice.
//
// PUSHGRASP_SOUNDNESS_SAMPLES overrides the number of poses per shape (default 10,000).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <random>

#include "regions/box_capture.hpp"
#include "regions/capture_region.hpp"
#include "regions/mechanics/push_simulator.hpp"
#include "regions/sweep_capture.hpp"
#include "support/hand.hpp"
#include "support/sampling.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushOutcome;
using mechanics::PushParameterRanges;
using mechanics::PushParameters;
using mechanics::PusherProfile;
using mechanics::RoundedSegment;
using mechanics::SimulatePush;
using mechanics::SimulatedPose;
using mechanics::SimulationOptions;
using mechanics::SimulationResult;
namespace {

using testing::Uniform;

/// The simulator's step error at the default step (its convergence test bounds it by 0.1 mm).
constexpr double kSimulatorError = 1e-4;

HandGeometry Hand() { return testing::BarrettLikeHand(); }

int Samples() {
  const char* text = std::getenv("PUSHGRASP_SOUNDNESS_SAMPLES");
  return text ? std::atoi(text) : 10000;
}

/// How many of the box cases to run (PUSHGRASP_SOUNDNESS_BOX_CASES; default all): each traces a
/// slice with the simulator, which the sanitizer build cannot afford four times.
std::size_t BoxCases(std::size_t all) {
  const char* text = std::getenv("PUSHGRASP_SOUNDNESS_BOX_CASES");
  return text ? std::min(all, static_cast<std::size_t>(std::max(1, std::atoi(text)))) : all;
}

struct Pose {
  double x, y, theta;
};

/// Uniform samples of a sliced region (slices weighted by measure).
std::vector<Pose> SamplePoses(const SlicedRegion& region, int count, std::mt19937_64& rng) {
  std::vector<double> weights;
  for (const Slice& s : region.slices()) weights.push_back(s.xy.Area() * s.theta.Width());
  std::discrete_distribution<std::size_t> pick(weights.begin(), weights.end());
  std::vector<Pose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const Slice& s = region.slices()[pick(rng)];
    const geometry::Box2d box = s.xy.Bounds();
    const Vec2 p(Uniform(rng, box.min.x(), box.max.x()), Uniform(rng, box.min.y(), box.max.y()));
    if (!s.xy.ContainsPoint(p)) continue;
    poses.push_back({p.x(), p.y(), Uniform(rng, s.theta.lo, s.theta.hi)});
  }
  return poses;
}

/// Simulates `pose` at every extreme for `max_travel`; returns a description of the first
/// simulation `succeeded` refuses, or "".
template <class Succeeded>
std::string CheckAtExtremes(const ObjectShape& shape, const PusherProfile& profile, const PushParameterRanges& ranges,
                            const Pose& pose, double max_travel, Succeeded succeeded) {
  SimulationOptions options;
  options.max_travel = max_travel;  // the trajectory is recorded: sweeps check every pose
  for (const PushParameters& params : ranges.Extremes()) {
    const SimulationResult r = SimulatePush(shape, {0, pose.x, pose.y, pose.theta}, profile, params, options);
    if (!succeeded(r)) {
      std::ostringstream why;
      why << "pose (" << pose.x << ", " << pose.y << ", " << pose.theta << ") mu " << params.mu << " c " << params.c
          << ": " << ToString(r.outcome) << " at travel " << r.final_pose.travel << ", first contact at "
          << r.first_contact_travel;
      return why.str();
    }
  }
  return "";
}

/// Captured within distance + slack at every extreme.
std::string CheckCaptured(const ObjectShape& shape, const PusherProfile& profile, const PushParameterRanges& ranges,
                          const Pose& pose, double distance, double slack) {
  return CheckAtExtremes(shape, profile, ranges, pose, distance + slack, [&](const SimulationResult& r) {
    return r.outcome == PushOutcome::kCaptured && r.capture_travel <= distance + slack;
  });
}

struct Case {
  double aperture, distance;
  ThetaInterval theta;  // boxes: the orientations sampled
};

TEST(CaptureSoundnessTest, CylinderPosesInsideAreCapturedAtEveryExtreme) {
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(can);
  const std::vector<Case> cases = {{0.10, 0.06, {}}, {0.10, 0.15, {}}, {0.16, 0.08, {}},
                                   {0.16, 0.20, {}}, {0.24, 0.10, {}}, {0.24, 0.15, {}}};
  std::mt19937_64 rng(11);
  int simulated = 0, failures = 0;
  std::string first_failure;
  for (const Case& c : cases) {
    const CaptureRegion region = PushGraspCaptureRegionInner(can, Hand(), c.aperture, c.distance, ranges);
    const PusherProfile profile = Hand().PushGraspProfile(c.aperture);
    for (const Pose& pose : SamplePoses(region.region.Untyped(), Samples() / static_cast<int>(cases.size()) + 1, rng)) {
      const std::string failure = CheckCaptured(can, profile, ranges, pose, c.distance, kSimulatorError);
      ++simulated;
      if (!failure.empty() && failures++ == 0) first_failure = failure;
    }
  }
  EXPECT_GE(simulated, Samples());
  EXPECT_EQ(failures, 0) << first_failure;
}

TEST(CaptureSoundnessTest, BoxPosesInsideAreCapturedAtEveryExtreme) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  // Slices of the default 36: flush with the long side, at 30-40 degrees, and near the short side.
  std::vector<Case> cases = {{0.16, 0.08, {0.0, 0.1}},
                             {0.16, 0.15, {0.55, 0.65}},
                             {0.24, 0.10, {1.45, 1.55}},
                             {0.24, 0.15, {0.0, 0.1}}};
  cases.resize(BoxCases(cases.size()));
  std::mt19937_64 rng(12);
  int simulated = 0, failures = 0;
  std::string first_failure;
  for (const Case& c : cases) {
    const PushGraspCapture capture(box, Hand(), c.aperture, ranges);
    const CaptureRegion region = capture.RegionOver(c.distance, c.theta);
    ASSERT_FALSE(region.region.IsEmpty()) << "aperture " << c.aperture;
    const PusherProfile profile = Hand().PushGraspProfile(c.aperture);
    for (const Pose& pose : SamplePoses(region.region.Untyped(), Samples() / static_cast<int>(cases.size()) + 1, rng)) {
      const std::string failure = CheckCaptured(box, profile, ranges, pose, c.distance, 0.0);
      ++simulated;
      if (!failure.empty() && failures++ < 20) first_failure += failure + "\n";
    }
  }
  EXPECT_GE(simulated, Samples());
  EXPECT_EQ(failures, 0) << first_failure;
  std::cout << failures << " of " << simulated << " box poses not captured\n";
}

/// The simulated pose at `travel`: before first contact the start moved by -travel; after it
/// the last recorded pose at or before that travel (a fast-forwarded rigid translation keeps it).
SimulatedPose PoseAt(const SimulationResult& r, const Pose& start, double travel) {
  if (travel <= r.first_contact_travel) return {travel, start.x, start.y - travel, start.theta};
  SimulatedPose at = r.trajectory.front();
  for (const SimulatedPose& p : r.trajectory) {
    if (p.travel <= travel + 1e-12) at = p;
  }
  return at;
}

/// nu is what was asked for: steps + 1 non-empty regions at travels k d / steps. (Counting the
/// checks of an empty nu would pass.)
template <class Frame>
::testing::AssertionResult NuSampledAlong(const std::vector<PosesAfterTravel<Frame>>& nu, double distance, int steps) {
  if (nu.size() != static_cast<std::size_t>(steps) + 1) {
    return ::testing::AssertionFailure() << "nu has " << nu.size() << " samples, not " << steps + 1;
  }
  for (int k = 0; k <= steps; ++k) {
    if (std::abs(nu[k].travel - k * distance / steps) > 1e-12 || nu[k].region.IsEmpty()) {
      return ::testing::AssertionFailure() << "nu sample " << k << " at travel " << nu[k].travel
                                           << (nu[k].region.IsEmpty() ? " is empty" : " is misplaced");
    }
  }
  return ::testing::AssertionSuccess();
}

// nu along a push-grasp (shrinking capture regions, grown by their certified gap) holds every
// simulated pose of objects starting in U, at every sampled travel and parameter extreme.
TEST(CaptureSoundnessTest, CylinderNuHoldsSimulatedPosesAlongThePush) {
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(can);
  const HandGeometry hand = Hand();
  const PushGraspCapture capture(can, hand, 0.16, ranges);
  const OuterRegion<frames::Hand> u(SlicedRegion::FullCircle(PolygonSet::Disk({0.035, 0.16}, 0.02, 32, Bound::kOuter)));
  const MinimumPushDistance m = capture.MinimumDistance(u, 0.5);
  ASSERT_TRUE(m.Succeeded()) << m.reason;
  const std::vector<PosesAfterTravel<frames::Hand>> nu = capture.UncertaintyDuringPush(m.distance, 10);
  ASSERT_TRUE(NuSampledAlong(nu, m.distance, 10));
  const PusherProfile profile = hand.PushGraspProfile(0.16);
  std::mt19937_64 rng(14);
  int checked = 0, outside = 0;
  for (const Pose& pose : SamplePoses(u.Untyped(), 250, rng)) {
    for (const PushParameters& params : ranges.Extremes()) {
      SimulationOptions options;
      options.max_travel = m.distance;
      const SimulationResult r = SimulatePush(can, {0, pose.x, pose.y, pose.theta}, profile, params, options);
      for (const auto& step : nu) {
        const SimulatedPose at = PoseAt(r, pose, step.travel);
        ++checked;
        outside += !step.region.ContainsPose(kX_HP_PushGrasp * at.X_PO());
      }
    }
  }
  EXPECT_EQ(checked, 250 * 4 * static_cast<int>(nu.size()));
  EXPECT_EQ(outside, 0);
}

// A sweep touches every pose of its capture region within d and keeps it in front of the
// surface, and nu along the sweep holds the simulated poses at every sampled travel.
TEST(CaptureSoundnessTest, CylinderSweepPosesStayInFrontAndInsideNu) {
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(can);
  const HandGeometry hand = Hand();
  const double d = 0.12;
  const SweepCapture sweep(can, hand, 0.16, ranges);
  const InnerRegion<frames::Sweep> region = sweep.Region(d).region;
  const PusherProfile profile = hand.SweepProfile(0.16);
  // U: a disk of positions inside the region; nu from it.
  const OuterRegion<frames::Sweep> u(SlicedRegion::FullCircle(PolygonSet::Disk({0.02, 0.09}, 0.02, 32, Bound::kOuter)));
  ASSERT_TRUE(CertainlyInside(u, region));
  const std::vector<PosesAfterTravel<frames::Sweep>> nu = sweep.UncertaintyDuring(u, d, 12);
  ASSERT_TRUE(NuSampledAlong(nu, d, 12));
  std::mt19937_64 rng(13);
  int failures = 0;
  std::string first_failure;
  for (const Pose& pose : SamplePoses(region.Untyped(), 1000, rng)) {
    for (const PushParameters& params : ranges.Extremes()) {
      SimulationOptions options;
      options.max_travel = d;
      const SimulationResult r = SimulatePush(can, {0, pose.x, pose.y, pose.theta}, profile, params, options);
      // Touched within d (as the box version requires), still pushed at d, and not moved sideways.
      const bool kept = r.outcome == PushOutcome::kMaxTravel && r.first_contact_travel <= d &&
                        std::abs(r.final_pose.x - pose.x) < 1e-6;
      if (!kept && failures++ == 0) {
        first_failure = ToString(r.outcome) + ", first contact at " + std::to_string(r.first_contact_travel);
      }
    }
  }
  EXPECT_EQ(failures, 0) << first_failure;
  int outside = 0, checked = 0;
  for (const Pose& pose : SamplePoses(u.Untyped(), 300, rng)) {
    SimulationOptions options;
    options.max_travel = d;
    const SimulationResult r = SimulatePush(can, {0, pose.x, pose.y, pose.theta}, profile, ranges.Extremes().back(), options);
    for (const auto& step : nu) {
      const SimulatedPose at = PoseAt(r, pose, step.travel);
      ++checked;
      outside += !step.region.ContainsPose(kX_SP_Sweep * at.X_PO());
    }
  }
  EXPECT_EQ(checked, 300 * static_cast<int>(nu.size()));
  EXPECT_EQ(outside, 0);
}

/// Touched within the sweep distance and kept until it ends, at every extreme: not escaped or
/// jammed, and at every simulated pose from the first contact on, the lowest point at most
/// `drop` below the front line (BoxCapture::SweepDrop).
std::string CheckSwept(const ObjectShape& shape, const PusherProfile& profile, const PushParameterRanges& ranges,
                       const Pose& pose, double distance, double drop) {
  const double lowest_allowed = profile.parts.front().a.y() + profile.parts.front().radius - drop;
  return CheckAtExtremes(shape, profile, ranges, pose, distance, [&](const SimulationResult& r) {
    if (r.outcome != PushOutcome::kMaxTravel || r.first_contact_travel > distance) return false;
    return std::all_of(r.trajectory.begin(), r.trajectory.end(), [&](const SimulatedPose& at) {
      return at.travel < r.first_contact_travel || LowestPointY(shape, at) >= lowest_allowed - 1e-9;
    });
  });
}

TEST(CaptureSoundnessTest, BoxSweepPosesInsideAreTouchedAndKeptAtEveryExtreme) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  // Flush with the long side, near the diagonal, where a corner meets the surface first, and
  // flush with the short side.
  std::vector<Case> cases = {{0.16, 0.12, {0.0, 0.1}},
                             {0.16, 0.25, {0.55, 0.65}},
                             {0.16, 0.20, {1.0, 1.1}},
                             {0.16, 0.08, {1.5, 1.6}}};
  cases.resize(BoxCases(cases.size()));
  const SweepCapture sweep(box, Hand(), 0.16, ranges);
  const PusherProfile profile = Hand().SweepProfile(0.16);
  const double drop = BoxCapture(box, Hand(), 0.16, ranges, {}, PushAction::kSweep).SweepDrop();
  std::mt19937_64 rng(15);
  int simulated = 0, failures = 0;
  std::string first_failure;
  for (const Case& c : cases) {
    const CaptureRegion region = sweep.RegionOver(c.distance, c.theta);
    ASSERT_FALSE(region.region.IsEmpty()) << "theta from " << c.theta.lo;
    for (const Pose& pose : SamplePoses(region.region.Untyped(), Samples() / static_cast<int>(cases.size()) + 1, rng)) {
      const std::string failure = CheckSwept(box, profile, ranges, pose, c.distance, drop);
      ++simulated;
      if (!failure.empty() && failures++ < 20) first_failure += failure + "\n";
    }
  }
  EXPECT_GE(simulated, Samples());
  EXPECT_EQ(failures, 0) << first_failure;
}

// Issue 14, item 2: the sweep profile's round ends at the wrist end, inside the paper's straight
// line there. Poses of the box sweep region are kept by a surface with a square wrist end too
// (the same capsule closed by the end's top and face as straight segments), at every extreme.
TEST(CaptureSoundnessTest, BoxSweepPosesInsideAreKeptByASquareWristEnd) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  const HandGeometry hand = Hand();
  const SweepCapture sweep(box, hand, 0.16, ranges);
  PusherProfile square = hand.SweepProfile(0.16);
  const double r = hand.finger_radius, end = hand.wrist_length;
  square.parts.push_back({Vec2(end - r, 0), Vec2(end, 0), 0.0, RoundedSegment::Part::kWrist});
  square.parts.push_back({Vec2(end, 0), Vec2(end, -2 * r), 0.0, RoundedSegment::Part::kWrist});
  std::mt19937_64 rng(17);
  int simulated = 0, failures = 0;
  std::string first_failure;
  // Near the wrist end, where the two ends differ: flush, tilted and turned.
  for (const ThetaInterval& theta : {ThetaInterval{0.0, 0.1}, ThetaInterval{0.55, 0.65}, ThetaInterval{1.0, 1.1},
                                     ThetaInterval{-0.65, -0.55}}) {
    const PolygonSet region = sweep.RegionOver(0.12, theta).region.Untyped().slices().front().xy;
    const PolygonSet near_end = region.Intersection(PolygonSet::Rectangle({end - 0.08, -1}, {end + 0.2, 1}));
    ASSERT_FALSE(near_end.IsEmpty()) << theta.lo;
    const SlicedRegion sampled({{theta, near_end}});
    for (const Pose& pose : SamplePoses(sampled, 100, rng)) {
      const std::string failure = CheckAtExtremes(box, square, ranges, pose, 0.12, [&](const SimulationResult& result) {
        return result.outcome == PushOutcome::kMaxTravel && result.first_contact_travel <= 0.12;
      });
      ++simulated;
      if (!failure.empty() && failures++ < 10) first_failure += failure + "\n";
    }
  }
  EXPECT_EQ(simulated, 400);
  EXPECT_EQ(failures, 0) << first_failure;
}

// The box sweep region reaches no further than the longest sweep it was traced for.
TEST(CaptureSoundnessTest, BoxSweepRegionRefusesSweepsLongerThanItsTrace) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const SweepCapture sweep(box, Hand(), 0.16, PushParameterRanges::Defaults(box));
  EXPECT_THROW(sweep.RegionOver(0.31, {0.0, 0.1}), std::invalid_argument);
  EXPECT_EQ(sweep.Simulations(), 0);
}

// nu along a box sweep (U moved until touched, then the band of poses on the front of the
// surface at any orientation) holds every simulated pose at every sampled travel and extreme.
TEST(CaptureSoundnessTest, BoxSweepNuHoldsSimulatedPosesAlongTheSweep) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  const HandGeometry hand = Hand();
  const double d = 0.15;
  const SweepCapture sweep(box, hand, 0.16, ranges);
  const ThetaInterval theta{0.55, 0.65};
  const OuterRegion<frames::Sweep> u(SlicedRegion({{theta, PolygonSet::Disk({0.02, 0.12}, 0.015, 32, Bound::kOuter)}}));
  ASSERT_TRUE(CertainlyInside(u, sweep.RegionOver(d, theta).region));
  const std::vector<PosesAfterTravel<frames::Sweep>> nu = sweep.UncertaintyDuring(u, d, 10);
  ASSERT_TRUE(NuSampledAlong(nu, d, 10));
  const PusherProfile profile = hand.SweepProfile(0.16);
  std::mt19937_64 rng(16);
  int checked = 0, outside = 0;
  std::string first;
  for (const Pose& pose : SamplePoses(u.Untyped(), 250, rng)) {
    for (const PushParameters& params : ranges.Extremes()) {
      SimulationOptions options;
      options.max_travel = d;
      const SimulationResult r = SimulatePush(box, {0, pose.x, pose.y, pose.theta}, profile, params, options);
      for (const auto& step : nu) {
        const SimulatedPose at = PoseAt(r, pose, step.travel);
        ++checked;
        if (!step.region.ContainsPose(kX_SP_Sweep * at.X_PO()) && outside++ == 0) {
          first = "travel " + std::to_string(step.travel) + ": (" + std::to_string(at.x) + ", " + std::to_string(at.y) +
                  ", " + std::to_string(at.theta) + ")";
        }
      }
    }
  }
  EXPECT_EQ(checked, 250 * 4 * static_cast<int>(nu.size()));
  EXPECT_EQ(outside, 0) << first;
}

// The touched band of a box sweep is bounded by U through the traced motions (where kept boxes
// drift along the surface and which orientations they turn through: CaptureTrace::MotionOver,
// widened by the drift and turn margins). The traces only simulate the parameter extremes; nu
// must also hold the boxes pushed with friction and limit surfaces between them, started
// anywhere in U: flush, tilted and turned, in the middle of the surface and near both ends.
TEST(CaptureSoundnessTest, BoxSweepNuHoldsPosesAtInteriorParameters) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  const HandGeometry hand = Hand();
  const double d = 0.2;
  const SweepCapture sweep(box, hand, 0.16, ranges);
  const PusherProfile profile = hand.SweepProfile(0.16);
  struct UCase {
    ThetaInterval theta;
    double x;
  };
  std::vector<UCase> cases = {{{0.02, 0.08}, 0.015}, {{0.02, 0.08}, -0.03}, {{0.57, 0.63}, 0.06},
                              {{1.02, 1.08}, 0.0},   {{-0.63, -0.57}, 0.08}};
  cases.resize(BoxCases(cases.size()));
  std::mt19937_64 rng(19);
  int checked = 0, outside = 0, used = 0;
  std::string first;
  for (const UCase& c : cases) {
    // U: a disk 1 cm across, as far out as the region of d holds it.
    const CaptureRegion region = sweep.RegionOver(d, c.theta);
    const PolygonSet at_x = region.region.Untyped().slices().front().xy.Intersection(
        PolygonSet::Rectangle({c.x - 0.006, -1}, {c.x + 0.006, 1}));
    if (at_x.IsEmpty()) continue;
    const double y = (at_x.Bounds().min.y() + at_x.Bounds().max.y()) / 2;
    const OuterRegion<frames::Sweep> u(SlicedRegion({{c.theta, PolygonSet::Disk({c.x, y}, 0.005, 32, Bound::kOuter)}}));
    if (!CertainlyInside(u, sweep.RegionOver(d, c.theta).region)) continue;
    ++used;
    const std::vector<PosesAfterTravel<frames::Sweep>> nu = sweep.UncertaintyDuring(u, d, 10);
    for (const Pose& pose : SamplePoses(u.Untyped(), 60, rng)) {
      const PushParameters params{Uniform(rng, ranges.mu_lo, ranges.mu_hi), Uniform(rng, ranges.c_lo, ranges.c_hi)};
      SimulationOptions options;
      options.max_travel = d;
      options.step = 1e-4;  // fixed steps, unlike the tracer's adaptive ones
      const SimulationResult r = SimulatePush(box, {0, pose.x, pose.y, pose.theta}, profile, params, options);
      for (const auto& step : nu) {
        const SimulatedPose at = PoseAt(r, pose, step.travel);
        ++checked;
        if (!step.region.ContainsPose(kX_SP_Sweep * at.X_PO()) && outside++ < 5) {
          first += "U at x " + std::to_string(c.x) + ", theta " + std::to_string(c.theta.lo) + ", mu " +
                   std::to_string(params.mu) + ", c " + std::to_string(params.c) + ": travel " +
                   std::to_string(step.travel) + ": (" + std::to_string(at.x) + ", " + std::to_string(at.y) + ", " +
                   std::to_string(at.theta) + ")\n";
        }
      }
    }
  }
  EXPECT_GE(used, static_cast<int>(cases.size()) - 1) << "the cases must lie in the regions";
  EXPECT_GT(checked, 0);
  EXPECT_EQ(outside, 0) << first;
}

/// The true capture set of a slice, by brute force on a grid of square cells (side h) over
/// `window`: a cell counts as captured when the start at its centre is, at each of
/// `orientations` angles spanning the slice (ends included), in front of the hand (a frictionless
/// probe from 0.3 m further along +y reaches it untouched) and captured within d at every
/// parameter extreme (SimulatePush, fixed 0.1 mm steps; no tracer, no translation invariance).
struct GridEstimate {
  double captured_area = 0;  ///< cells captured
  double boundary_area = 0;  ///< cells with a 4-neighbour classified differently
  bool window_edge_captured = false;
  int cells = 0;
  int inside_not_captured = 0;  ///< cells whose centre is in `region` but not captured
};

GridEstimate CapturedGridArea(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                              const PushParameterRanges& ranges, const ThetaInterval& theta, double distance,
                              const PolygonSet& region, const geometry::Box2d& window, double h, int orientations) {
  const PusherProfile profile = hand.PushGraspProfile(aperture);
  const double far = 0.3;
  SimulationOptions probe;
  probe.max_travel = far;
  probe.max_travel_after_contact = 0;
  probe.record_trajectory = false;
  const int nx = static_cast<int>(std::ceil(window.Size().x() / h)), ny = static_cast<int>(std::ceil(window.Size().y() / h));
  std::vector<char> captured(static_cast<std::size_t>(nx * ny), 0);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double x = window.min.x() + (i + 0.5) * h, y = window.min.y() + (j + 0.5) * h;
      bool all = true;
      for (int k = 0; k < orientations && all; ++k) {
        const double t = theta.lo + theta.Width() * k / (orientations - 1);
        all = SimulatePush(shape, {0, x, y + far, t}, profile, {0.0, shape.BoundingRadius()}, probe).first_contact_travel >= far &&
              CheckCaptured(shape, profile, ranges, {x, y, t}, distance, 0.0).empty();
      }
      captured[static_cast<std::size_t>(i * ny + j)] = all;
    }
  }
  GridEstimate g;
  g.cells = nx * ny;
  const auto at = [&](int i, int j) { return captured[static_cast<std::size_t>(i * ny + j)] != 0; };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      g.captured_area += at(i, j) * h * h;
      g.inside_not_captured += !at(i, j) && region.ContainsPoint(window.min + Vec2((i + 0.5) * h, (j + 0.5) * h));
      const bool edge = i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
      g.window_edge_captured |= edge && at(i, j);
      const bool differs = (i > 0 && at(i - 1, j) != at(i, j)) || (i + 1 < nx && at(i + 1, j) != at(i, j)) ||
                           (j > 0 && at(i, j - 1) != at(i, j)) || (j + 1 < ny && at(i, j + 1) != at(i, j));
      g.boundary_area += differs * h * h;
    }
  }
  return g;
}

// The traced box region on a narrow slice against the brute-force grid of CapturedGridArea.
// What the estimate bounds: sampling only `orientations` angles can only enlarge the set (fewer
// constraints), and a cell's centre decides it, so the true slab set (captured at every theta of
// the slice) lies inside the captured cells plus the boundary cells, up to features thinner than
// a cell. Hence an inner region has area <= captured + boundary, and the ratio to the captured
// area measures tightness (the tracer keeps 1 mm in y and the simulator's error below its
// samples: about 2 mm of height over a region some 4 cm wide). Cost: about 12 s of CPU time
// (Release; 1.5 mm cells, a 1.1 degree slice, the two traces included).
TEST(CaptureTightnessTest, BoxRegionsCoverAtLeast85PercentOfABruteForceGrid) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  const double h = 1.5e-3, margin = 6e-3;
  for (const Case& c : {Case{0.16, 0.08, {0.02, 0.04}}, Case{0.24, 0.10, {1.30, 1.32}}}) {
    const BoxCapture tracer(box, Hand(), c.aperture, ranges);
    const PolygonSet region = tracer.SliceRegion(tracer.Trace(c.theta), tracer.FrontRegion(c.theta), c.distance);
    ASSERT_FALSE(region.IsEmpty());
    geometry::Box2d window = region.Bounds();
    window.Extend(window.min - Vec2(margin, margin));
    window.Extend(window.max + Vec2(margin, margin));
    const GridEstimate grid = CapturedGridArea(box, Hand(), c.aperture, ranges, c.theta, c.distance, region, window, h, 3);
    const double ratio = region.Area() / grid.captured_area;
    std::cout << "box aperture " << c.aperture << " slice [" << c.theta.lo << ", " << c.theta.hi << "]: area "
              << region.Area() * 1e4 << " cm2, grid " << grid.captured_area * 1e4 << " cm2 (+" << grid.boundary_area * 1e4
              << " cm2 boundary cells, " << grid.cells << " cells), ratio " << ratio << "\n";
    EXPECT_FALSE(grid.window_edge_captured) << "the true set reaches the window's edge: widen it";
    EXPECT_EQ(grid.inside_not_captured, 0) << "grid cells inside the region that are not captured";
    EXPECT_LE(region.Area(), grid.captured_area + grid.boundary_area);
    EXPECT_GE(ratio, 0.85);
  }
}

TEST(CaptureTightnessTest, CylinderRegionsCoverAtLeast98PercentOfTheSimulatedSet) {
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(can);
  const HandGeometry hand = Hand();
  for (const double aperture : {0.10, 0.16, 0.24}) {
    const double d = 0.15;
    const PusherProfile profile = hand.PushGraspProfile(aperture);
    const double reach = aperture / 2, far = hand.finger_length + 0.05, dx = 2.5e-4;
    double truth = 0;
    for (double x = -reach + dx / 2; x < reach; x += dx) {
      double top = INFINITY, bottom = 0;
      for (const PushParameters& params : ranges.Extremes()) {
        SimulationOptions options;
        options.record_trajectory = false;
        options.max_travel = far + d;
        const SimulationResult r = SimulatePush(can, {0, x, far, 0}, profile, params, options);
        bottom = far - r.first_contact_travel;
        top = r.outcome == PushOutcome::kCaptured ? std::min(top, far - r.capture_travel) : -INFINITY;
      }
      if (std::isfinite(top)) truth += std::max(0.0, d + top - bottom) * dx;
    }
    const double ratio = PushGraspCaptureRegionInner(can, hand, aperture, d, ranges).region.slices()[0].xy.Area() / truth;
    std::cout << "cylinder aperture " << aperture << ": area ratio " << ratio << "\n";
    EXPECT_GE(ratio, 0.98);
    EXPECT_LE(ratio, 1.0 + 2e-3);  // the simulated set carries the simulator's step error
  }
}

}  // namespace
}  // namespace pushgrasp::regions
