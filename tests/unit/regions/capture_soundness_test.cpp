// Capture regions against the forward simulator (DESIGN.md section 7): poses sampled inside
// C(a, d) are each simulated at every parameter extreme and must all be captured within d
// (cylinders: within d plus the simulator's step error, since the closed-form region reaches the
// exact boundary; box regions already keep that margin). Tightness compares the region's area
// with the true capture set, estimated from simulations on a dense lateral grid (translation
// invariance makes one simulation per column exact in y: the set is y_contact <= y <=
// y_contact + d - d*(x)).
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
  options.record_trajectory = false;
  options.max_travel = max_travel;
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
        outside += !step.region.ContainsPose(at.x, at.y, at.theta);
      }
    }
  }
  EXPECT_EQ(checked, 250 * 4 * static_cast<int>(nu.size()));
  EXPECT_EQ(outside, 0);
}

// A sweep keeps every pose of its capture region in front of the surface, and nu along the
// sweep holds the simulated poses at every sampled travel.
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
  std::mt19937_64 rng(13);
  int failures = 0;
  std::string first_failure;
  for (const Pose& pose : SamplePoses(region.Untyped(), 1000, rng)) {
    for (const PushParameters& params : ranges.Extremes()) {
      SimulationOptions options;
      options.max_travel = d;
      const SimulationResult r = SimulatePush(can, {0, pose.x, pose.y, pose.theta}, profile, params, options);
      const bool in_front = r.outcome == PushOutcome::kMaxTravel && std::abs(r.final_pose.x - pose.x) < 1e-6;
      if (!in_front && failures++ == 0) first_failure = ToString(r.outcome);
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
      outside += !step.region.ContainsPose(at.x, at.y, at.theta);
    }
  }
  EXPECT_EQ(checked, 300 * static_cast<int>(nu.size()));
  EXPECT_EQ(outside, 0);
}

/// Touched within the sweep distance and not lost (escaped or jammed) before it ends, at every
/// extreme.
std::string CheckSwept(const ObjectShape& shape, const PusherProfile& profile, const PushParameterRanges& ranges,
                       const Pose& pose, double distance) {
  return CheckAtExtremes(shape, profile, ranges, pose, distance, [&](const SimulationResult& r) {
    return r.outcome == PushOutcome::kMaxTravel && r.first_contact_travel <= distance;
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
  std::mt19937_64 rng(15);
  int simulated = 0, failures = 0;
  std::string first_failure;
  for (const Case& c : cases) {
    const CaptureRegion region = sweep.RegionOver(c.distance, c.theta);
    ASSERT_FALSE(region.region.IsEmpty()) << "theta from " << c.theta.lo;
    for (const Pose& pose : SamplePoses(region.region.Untyped(), Samples() / static_cast<int>(cases.size()) + 1, rng)) {
      const std::string failure = CheckSwept(box, profile, ranges, pose, c.distance);
      ++simulated;
      if (!failure.empty() && failures++ < 20) first_failure += failure + "\n";
    }
  }
  EXPECT_GE(simulated, Samples());
  EXPECT_EQ(failures, 0) << first_failure;
}

// The box sweep region reaches no further than the longest sweep it was traced for.
TEST(CaptureSoundnessTest, BoxSweepRegionRefusesSweepsLongerThanItsTrace) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const SweepCapture sweep(box, Hand(), 0.16, PushParameterRanges::Defaults(box));
  EXPECT_THROW(sweep.RegionOver(0.31, {0.0, 0.1}), std::invalid_argument);
  EXPECT_EQ(sweep.Simulations(), 0);
}

// nu along a box sweep (U moved until touched, then the band of poses touching the surface at
// any orientation) holds every simulated pose at every sampled travel and extreme.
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
        if (!step.region.ContainsPose(at.x, at.y, at.theta) && outside++ == 0) {
          first = "travel " + std::to_string(step.travel) + ": (" + std::to_string(at.x) + ", " + std::to_string(at.y) +
                  ", " + std::to_string(at.theta) + ")";
        }
      }
    }
  }
  EXPECT_EQ(checked, 250 * 4 * static_cast<int>(nu.size()));
  EXPECT_EQ(outside, 0) << first;
}

/// Area of the true capture set on one slice, estimated on a dense lateral grid: a column at x is
/// captured for y from the highest first contact over the slice (41 orientations; free travel
/// only, so cheap) up to d + T(x), T the worst capture line over orientations every half
/// degree (twice as dense as the region's uniform samples) and every extreme.
double TrueSliceArea(const BoxCapture& tracer, const ObjectShape& shape, const HandGeometry& hand, double aperture,
                     const ThetaInterval& theta, double distance, double dx) {
  const PusherProfile profile = hand.PushGraspProfile(aperture);
  const double reach = aperture / 2 + hand.finger_radius + shape.BoundingRadius();
  const double far = hand.finger_length + shape.BoundingRadius() + 0.01;
  SimulationOptions probe;
  probe.max_travel = far;
  probe.record_trajectory = false;
  double area = 0;
  for (double x = -reach + dx / 2; x < reach; x += dx) {
    double top = INFINITY;
    const int orientations = static_cast<int>(std::ceil(theta.Width() / (M_PI / 360))) + 1;
    for (int k = 0; k < orientations && top > -INFINITY; ++k) {
      top = std::min(top, tracer.CaptureLine(x, theta.lo + theta.Width() * k / (orientations - 1)));
    }
    if (top == -INFINITY) continue;
    double bottom = -INFINITY;
    for (int k = 0; k < 41; ++k) {
      // A frictionless probe stops at first contact: only first_contact_travel is used.
      const SimulationResult contact =
          SimulatePush(shape, {0, x, far, theta.lo + theta.Width() * k / 40}, profile, {0.0, shape.BoundingRadius()}, probe);
      bottom = std::max(bottom, far - contact.first_contact_travel);
    }
    area += std::max(0.0, distance + top - bottom) * dx;
  }
  return area;
}

TEST(CaptureTightnessTest, BoxRegionsCoverAtLeast84PercentOfTheTrueSet) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  for (const Case& c : {Case{0.16, 0.12, {0.01, M_PI / 18 - 0.01}}, Case{0.24, 0.12, {7 * M_PI / 18 + 0.01, 8 * M_PI / 18 - 0.01}}}) {
    const PushGraspCapture capture(box, Hand(), c.aperture, ranges);
    const CaptureRegion region = capture.RegionOver(c.distance, c.theta);
    ASSERT_EQ(region.region.slices().size(), 1u);
    const BoxCapture tracer(box, Hand(), c.aperture, ranges);
    const ThetaInterval slice = region.region.slices()[0].theta;
    const double truth = TrueSliceArea(tracer, box, Hand(), c.aperture, slice, c.distance, 5e-4);
    const double ratio = region.region.slices()[0].xy.Area() / truth;
    std::cout << "box aperture " << c.aperture << " slice [" << slice.lo << ", " << slice.hi
              << "]: area ratio " << ratio << "\n";
    // The theta margin decisions shrink traced regions by (TracingTolerance) costs ~2 % of area.
    EXPECT_GE(ratio, 0.84);
    EXPECT_LE(ratio, 1.0 + 1e-9);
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
