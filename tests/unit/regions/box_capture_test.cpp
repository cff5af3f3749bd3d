// BoxCapture's tracing schedule: simulating each lateral sample's uniform theta grid in parallel
// (parallel_orientations) must not change the trace, on a slice whose lateral samples include
// uncaptured ones (where the parallel grid cancels its remaining lines) and captured ones (where
// the bisection in theta replays the serial order on the grid values).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <random>

#include "regions/box_capture.hpp"
#include "support/hand.hpp"

namespace pushgrasp::regions {
namespace {

using mechanics::ObjectShape;
using mechanics::PushOutcome;
using mechanics::PushParameterRanges;
using mechanics::SimulatedPose;

TEST(BoxCaptureTest, ParallelOrientationsTraceWhatTheSerialScheduleTraces) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  BoxCaptureOptions serial_options;
  serial_options.parallel_orientations = false;
  const BoxCapture parallel(box, testing::BarrettLikeHand(), 0.16, ranges);
  const BoxCapture serial(box, testing::BarrettLikeHand(), 0.16, ranges, serial_options);
  ASSERT_TRUE(parallel.options().parallel_orientations);
  // Three theta cells: four grid lines and the bisection between them.
  const ThetaInterval theta{0.55, 0.57};
  const CaptureTrace a = parallel.Trace(theta), b = serial.Trace(theta);
  ASSERT_EQ(a.x, b.x);
  EXPECT_EQ(a.top, b.top);
  const auto captured = std::count_if(a.top.begin(), a.top.end(), [](double t) { return std::isfinite(t); });
  EXPECT_GT(captured, 10) << "the slice must have captured lateral samples";
  EXPECT_LT(captured, static_cast<long>(a.top.size()) - 10) << "and uncaptured ones";
  // The count is an upper bound either way; the parallel grid runs every grid line of a sample.
  EXPECT_GE(a.simulations, b.simulations);
}

// What "kept" means for sweeps: driven by the flat front. The sweep surface's flat front is
// y = 0 for x in [-0.078, 0.108] (finger_length - finger_radius, wrist_length - finger_radius),
// its rounded ends reaching x = -0.09 and the wrist end x = 0.12.
TEST(DrivenByFlatFrontTest, TellsTheFlatFaceFromTheRoundedEnds) {
  const mechanics::RoundedSegment surface = testing::BarrettLikeHand().SweepProfile(0.16).parts.front();
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  // Flush on its long side over the middle, and overhanging the wrist end by most of its width.
  EXPECT_TRUE(DrivenByFlatFront(box, {0, 0.0, 0.03, 0.0}, surface, 1e-4));
  EXPECT_TRUE(DrivenByFlatFront(box, {0, 0.15, 0.03, 0.0}, surface, 1e-4));
  // A corner down on the face, tilted.
  const double tilt = 0.4, depth = 0.05 * std::sin(tilt) + 0.03 * std::cos(tilt);
  EXPECT_TRUE(DrivenByFlatFront(box, {0, 0.0, depth, tilt}, surface, 1e-4));
  // The same a millimetre above the face: not touching.
  EXPECT_FALSE(DrivenByFlatFront(box, {0, 0.0, depth + 1e-3, tilt}, surface, 1e-4));
  // Beside the wrist end, upright, its side along the motion grazing the end cap (x = 0.12).
  EXPECT_FALSE(DrivenByFlatFront(box, {0, 0.12 + 0.03, -0.012, M_PI / 2}, surface, 1e-4));
  // Past the fingertip end, low: nothing of it is over the face.
  EXPECT_FALSE(DrivenByFlatFront(box, {0, -0.078 - 0.06, 0.02, 0.0}, surface, 1e-4));
  // A can: its lowest point must be over the face.
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  EXPECT_TRUE(DrivenByFlatFront(can, {0, 0.10, 0.033, 0.0}, surface, 1e-4));
  EXPECT_FALSE(DrivenByFlatFront(can, {0, 0.10 + 0.02, 0.033, 0.0}, surface, 1e-4));
  EXPECT_FALSE(DrivenByFlatFront(can, {0, 0.0, 0.034, 0.0}, surface, 1e-4));
}

// Issue 14, item 1: a box sliding round the wrist end at the end of the traced travel was
// "still being pushed" (max travel at every extreme), so the old rule kept it; it is not driven
// there, and the sweep tracer no longer keeps it.
TEST(BoxCaptureTest, SweepsDoNotKeepABoxSlidingRoundTheWristEnd) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  const mechanics::HandGeometry hand = testing::BarrettLikeHand();
  const BoxCapture sweep(box, hand, 0.16, ranges, {}, PushAction::kSweep);
  const mechanics::PusherProfile profile = hand.SweepProfile(0.16);
  const double x = 0.095, theta = 1.0, far = 0.2;
  mechanics::SimulationOptions options = sweep.options().simulation;
  options.max_travel = 0.6;
  options.max_travel_after_contact = sweep.options().max_travel_after_contact;
  int off_the_end = 0;
  for (const mechanics::PushParameters& params : ranges.Extremes()) {
    const mechanics::SimulationResult r = mechanics::SimulatePush(box, {0, x, far, theta}, profile, params, options);
    // What the old rule called kept: touched and still being pushed at the end.
    ASSERT_EQ(r.outcome, PushOutcome::kMaxTravel) << "mu " << params.mu << " c " << params.c;
    ASSERT_LT(r.first_contact_travel, INFINITY);
    if (!DrivenByFlatFront(box, r.final_pose, profile.parts.front(), 1e-4) && r.final_pose.x > hand.wrist_length)
      ++off_the_end;
  }
  EXPECT_GE(off_the_end, 1) << "some extreme must end sliding round the wrist end";
  EXPECT_EQ(sweep.CaptureLine(x, theta), -INFINITY);
}

// The sweep band holds every pose a kept box can be in: its lowest point on the top of the
// surface, over the flat front or on a rounded end down to SweepDrop() below the front line
// (or a quarter round it).
TEST(BoxCaptureTest, TheSweepBandHoldsEveryPoseOnTheFrontOfTheSurface) {
  const ObjectShape box = ObjectShape::Box(0.20, 0.15, 0.25);
  const mechanics::HandGeometry hand = testing::BarrettLikeHand();
  const BoxCapture sweep(box, hand, 0.16, PushParameterRanges::Defaults(box), {}, PushAction::kSweep);
  const mechanics::RoundedSegment surface = hand.SweepProfile(0.16).parts.front();
  const double front = surface.a.y() + surface.radius, r = surface.radius;
  ASSERT_GT(sweep.SweepDrop(), 0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  const std::array<Vec2, 4> corners = {Vec2(0.1, 0.075), Vec2(-0.1, 0.075), Vec2(-0.1, -0.075), Vec2(0.1, -0.075)};
  int checked = 0;
  for (const ThetaInterval& slice : UniformSlicing(36, false)) {
    const PolygonSet band = sweep.SweepBandOuter(slice, 1e-4);
    for (int n = 0; n < 300; ++n) {
      const double theta = slice.lo + unit(rng) * slice.Width();
      // A point on the top of the surface: the flat front, or a rounded end no lower than the drop.
      Vec2 p;
      const double where = unit(rng);
      if (where < 0.6) {
        p = Vec2(surface.a.x() + unit(rng) * (surface.b.x() - surface.a.x()), front);
      } else {
        const double turn = std::acos(std::max(0.0, 1 - sweep.SweepDrop() / r)) * unit(rng);
        const Vec2& end = where < 0.8 ? surface.a : surface.b;
        p = end + r * Vec2(where < 0.8 ? -std::sin(turn) : std::sin(turn), std::cos(turn));
      }
      // The box's lowest corner there.
      Vec2 lowest = Vec2::Zero();
      for (const Vec2& c : corners) {
        const Vec2 placed(std::cos(theta) * c.x() - std::sin(theta) * c.y(), std::sin(theta) * c.x() + std::cos(theta) * c.y());
        if (placed.y() < lowest.y()) lowest = placed;
      }
      const Vec2 centre = p - lowest;
      ++checked;
      EXPECT_TRUE(band.ContainsPoint(centre)) << centre.transpose() << " theta " << theta;
    }
  }
  EXPECT_EQ(checked, 36 * 300);
}

}  // namespace
}  // namespace pushgrasp::regions
