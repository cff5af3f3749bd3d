// BoxCapture's tracing schedule: simulating each lateral sample's uniform theta grid in parallel
// (parallel_orientations) must not change the trace, on a slice whose lateral samples include
// uncaptured ones (where the parallel grid cancels its remaining lines) and captured ones (where
// the bisection in theta replays the serial order on the grid values).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "regions/box_capture.hpp"
#include "support/hand.hpp"

namespace pushgrasp::regions {
namespace {

using mechanics::ObjectShape;
using mechanics::PushParameterRanges;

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

}  // namespace
}  // namespace pushgrasp::regions
