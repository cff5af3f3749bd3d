// The planner-facing capture API for cylinders: parameter ranges, the minimum push distance
// (certified by exact containment, within a few tolerances of its lower bound), the outer
// bounds on nu along the push, and the direct-grasp region.

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "regions/box_capture.hpp"
#include "regions/capture_region.hpp"
#include "regions/disk_capture.hpp"
#include "support/hand.hpp"
#include "support/sampling.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushParameterRanges;
namespace {

using testing::Uniform;

HandGeometry Hand() { return testing::BarrettLikeHand(); }

const ObjectShape kCan = ObjectShape::Cylinder(0.033, 0.12);

OuterRegion<frames::Hand> DiskRegion(const Vec2& centre, double radius) {
  return OuterRegion<frames::Hand>(SlicedRegion::FullCircle(PolygonSet::Disk(centre, radius, 32, Bound::kOuter)));
}

TEST(CaptureRegionTest, DefaultRangesAreValidAndConservative) {
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kCan);
  EXPECT_NO_THROW(ranges.Validate(kCan));
  EXPECT_DOUBLE_EQ(ranges.c_hi, kCan.radius());
  EXPECT_DOUBLE_EQ(ranges.mu_hi, 1.0);
  PushParameterRanges bad = ranges;
  bad.mu_lo = 2;
  EXPECT_THROW(bad.Validate(kCan), std::invalid_argument);
  bad = ranges;
  bad.c_hi = 2 * kCan.radius();
  EXPECT_THROW(bad.Validate(kCan), std::invalid_argument);
  bad = ranges;
  bad.cof_offsets = {Vec2(0.01, 0)};
  EXPECT_THROW(bad.Validate(kCan), std::invalid_argument);
}

TEST(CaptureRegionTest, MinimumPushDistanceIsCertifiedAndNearItsLowerBound) {
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kCan);
  const CaptureOptions options;
  for (const double aperture : {0.10, 0.16, 0.24}) {
    for (const Vec2& centre : {Vec2(0, 0.20), Vec2(0.02, 0.15), Vec2(-0.03, 0.3)}) {
      const OuterRegion<frames::Hand> u = DiskRegion(centre, 0.015);
      const PushGraspCapture capture(kCan, Hand(), aperture, ranges, options);
      const MinimumPushDistance m = capture.MinimumDistance(u, 1.0);
      ASSERT_TRUE(m.Succeeded()) << m.reason;
      EXPECT_TRUE(CertainlyInside(u, capture.Region(m.distance).region));
      EXPECT_GE(m.distance, m.lower_bound);
      EXPECT_LE(m.distance, m.lower_bound + 4 * options.tolerance) << "aperture " << aperture;
      // Nothing shorter than the lower bound captures U's farthest vertex.
      EXPECT_FALSE(CertainlyInside(u, capture.Region(m.lower_bound - 1e-6).region));
    }
  }
}

TEST(CaptureRegionTest, MinimumPushDistanceReportsImpossiblePushes) {
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kCan);
  // Straddling a fingertip head-on, penetrating the palm, beyond the maximum distance.
  for (const auto& [u, why] : {std::pair{DiskRegion({0.08, 0.3}, 0.01), "head-on"},
                               std::pair{DiskRegion({0.0, 0.03}, 0.01), "penetrating"},
                               std::pair{DiskRegion({0.0, 2.0}, 0.01), "too far"}}) {
    const MinimumPushDistance m = PushGraspCapture(kCan, Hand(), 0.16, ranges).MinimumDistance(u, 1.0);
    EXPECT_FALSE(m.Succeeded()) << why;
    EXPECT_FALSE(m.reason.empty()) << why;
    EXPECT_EQ(m.status, std::string(why) == "too far" ? PushDistanceStatus::kBeyondMaximum
                                                      : PushDistanceStatus::kNotCapturable)
        << why << ": " << m.reason;
  }
}

TEST(CaptureRegionTest, NuStartsAroundTheCaptureRegionAndEndsInTheHand) {
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kCan);
  const double d = 0.15;
  const PushGraspCapture capture(kCan, Hand(), 0.16, ranges);
  const auto nu = capture.UncertaintyDuringPush(d, 10);
  ASSERT_EQ(nu.size(), 11u);
  EXPECT_EQ(nu.front().travel, 0.0);
  EXPECT_EQ(nu.back().travel, d);
  EXPECT_TRUE(nu.front().region.Untyped().Contains(capture.Region(d).region.Untyped()));
  EXPECT_TRUE(capture.InHandOuter().Untyped().Contains(nu.back().region.Untyped()));
  for (std::size_t k = 1; k < nu.size(); ++k) {
    EXPECT_TRUE(nu[k - 1].region.Untyped().Contains(nu[k].region.Untyped())) << "nu shrinks, step " << k;
  }
}

TEST(CaptureRegionTest, DirectGraspSamplesFitBetweenTheFingers) {
  std::mt19937_64 rng(3);
  const HandGeometry hand = Hand();
  for (const ObjectShape& shape : {kCan, ObjectShape::Box(0.10, 0.06, 0.2)}) {
    const SlicedRegion region = DirectGraspRegionInner(shape, hand, 0.24).Untyped();
    ASSERT_FALSE(region.IsEmpty()) << shape.Describe();
    int checked = 0;
    for (const Slice& slice : region.slices()) {
      const geometry::Box2d box = slice.xy.Bounds();
      for (int i = 0; i < 400; ++i) {
        const Vec2 p(Uniform(rng, box.min.x(), box.max.x()), Uniform(rng, box.min.y(), box.max.y()));
        if (!slice.xy.ContainsPoint(p)) continue;
        const double theta = Uniform(rng, slice.theta.lo, slice.theta.hi);
        ++checked;
        EXPECT_LE(p.y(), hand.finger_length - hand.finger_radius);
        for (int k = 0; k < 16; ++k) {  // boundary points of the footprint stay in the zone
          const Vec2 f = p + testing::Rotate(theta, shape.IsRotationallySymmetric()
                                                        ? Vec2(shape.radius() * std::cos(k * M_PI / 8),
                                                               shape.radius() * std::sin(k * M_PI / 8))
                                                        : Vec2((k % 2 ? 0.5 : -0.5) * shape.size_x(),
                                                               (k / 2 % 2 ? 0.5 : -0.5) * shape.size_y()));
          EXPECT_LE(std::abs(f.x()), 0.12 - hand.finger_radius + 1e-12);
          EXPECT_GE(f.y(), -1e-12);
          EXPECT_LE(f.y(), hand.finger_length + 1e-12);
        }
      }
    }
    EXPECT_GT(checked, 100) << shape.Describe();
  }
}

// The planner evaluates directions in parallel: queries from several threads on one capture
// object trace each slice once and agree with a serial evaluation.
TEST(CaptureRegionTest, ConcurrentBoxQueriesAgreeWithSerialAndKeepOneTracePerSlice) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  // Coarse tracing: this tests sharing, not accuracy.
  auto coarse = std::make_shared<BoxCaptureOptions>();
  coarse->theta_step = M_PI / 36;
  coarse->theta_resolution = M_PI / 72;
  coarse->x_grid = 0.02;
  coarse->x_resolution = 2e-3;
  coarse->y_tolerance = 5e-3;
  CaptureOptions options;
  options.box = coarse;
  const std::vector<ThetaInterval> asked = {{0.01, 0.16}, {0.54, 0.68}};
  const PushGraspCapture serial(box, Hand(), 0.16, ranges, options);
  std::vector<double> expected;
  for (const ThetaInterval& t : asked) expected.push_back(serial.RegionOver(0.12, t).region.Measure());

  const PushGraspCapture shared(box, Hand(), 0.16, ranges, options);
  std::vector<std::vector<double>> measured(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    threads.emplace_back([&, i] {
      // Half the threads ask in the other order, so that both slices are contended.
      for (std::size_t k = 0; k < asked.size(); ++k) {
        const ThetaInterval& t = asked[i % 2 ? asked.size() - 1 - k : k];
        measured[i].push_back(shared.RegionOver(0.12, t).region.Measure());
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < measured.size(); ++i) {
    for (std::size_t k = 0; k < asked.size(); ++k) {
      const std::size_t which = i % 2 ? asked.size() - 1 - k : k;
      EXPECT_EQ(measured[i][k], expected[which]) << "thread " << i << ", slice " << which;
    }
  }
  EXPECT_EQ(shared.Simulations(), serial.Simulations()) << "one cached trace per slice";
}

}  // namespace
}  // namespace pushgrasp::regions
