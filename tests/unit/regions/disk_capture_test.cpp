// The exact disk capture region against its closed form: the polygon lies inside the set
// { D(x, y) <= d } (soundness, 10,000+ samples), every point of that set is within the certified
// gap of the polygon, the area ratio is >= 0.98, and it grows with d and shrinks with mu_hi.
// Soundness against the forward simulator is in capture_soundness_test.cpp.

#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "geometry/physical_limits.hpp"
#include "regions/disk_capture.hpp"
#include "support/hand.hpp"
#include "support/sampling.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
namespace {

using testing::Uniform;

HandGeometry Hand() { return testing::BarrettLikeHand(); }

constexpr double kCanRadius = 0.033;

struct Case {
  double aperture, distance, mu_hi, c_hi;
};

/// Apertures across the hand's range, short and long pushes, mu on both sides of sqrt(k)
/// (the top has a convex stretch only for mu_hi > sqrt(k)) and both ends of c.
std::vector<Case> Cases() {
  return {{0.10, 0.15, 1.0, kCanRadius},       {0.16, 0.08, 1.0, kCanRadius}, {0.24, 0.20, 1.0, kCanRadius},
          {0.16, 0.12, 0.3, kCanRadius},       {0.20, 0.05, 0.5, kCanRadius * 2 / 3},
          {0.12, 0.06, 1.0, kCanRadius},  // barely past the finger length: a thin fingertip band
          {0.16, 0.03, 1.0, kCanRadius}};  // shorter than the fingers: no fingertip band
}

/// Samples uniformly from the bounding box of `region` and calls f(x, y) for those inside it.
template <class F>
int ForSamplesIn(const PolygonSet& region, int count, std::mt19937_64& rng, F f) {
  const geometry::Box2d box = region.Bounds();
  int inside = 0;
  while (inside < count) {
    const Vec2 p(Uniform(rng, box.min.x(), box.max.x()), Uniform(rng, box.min.y(), box.max.y()));
    if (!region.ContainsPoint(p)) continue;
    ++inside;
    f(p);
  }
  return inside;
}

/// Area of { D <= d } by the midpoint rule over x: the height at x is the range of y with
/// FirstContactY <= y <= FirstContactY + d - d*(x).
double ExactArea(const DiskCapture& capture, double d) {
  const int n = 200000;
  const double w = capture.HalfWidth();
  double area = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -w + (i + 0.5) * 2 * w / n;
    area += std::max(0.0, d - capture.TravelAfterContact(x)) * 2 * w / n;
  }
  return area;
}

TEST(DiskCaptureTest, PolygonSamplesAreCapturedByTheClosedForm) {
  std::mt19937_64 rng(7);
  int samples = 0, violations = 0;
  for (const Case& c : Cases()) {
    const DiskCapture capture(kCanRadius, Hand(), c.aperture, c.mu_hi, c.c_hi);
    const auto inner = capture.InnerPolygon(c.distance, 1e-4);
    samples += ForSamplesIn(inner.polygon, 2000, rng, [&](const Vec2& p) {
      if (!(capture.RequiredTravel(p.x(), p.y()) <= c.distance)) ++violations;
    });
  }
  EXPECT_GE(samples, 10000);
  EXPECT_EQ(violations, 0);
}

TEST(DiskCaptureTest, PolygonVerticesAreCapturedByTheClosedForm) {
  for (const Case& c : Cases()) {
    const DiskCapture capture(kCanRadius, Hand(), c.aperture, c.mu_hi, c.c_hi);
    for (const auto& polygon : capture.InnerPolygon(c.distance, 1e-4).polygon.ToDoubles()) {
      for (const Vec2& v : polygon.outer) {
        EXPECT_LE(capture.RequiredTravel(v.x(), v.y()), c.distance) << v.transpose();
      }
    }
  }
}

TEST(DiskCaptureTest, EveryCapturedPoseIsWithinTheCertifiedGap) {
  std::mt19937_64 rng(8);
  for (const Case& c : Cases()) {
    const DiskCapture capture(kCanRadius, Hand(), c.aperture, c.mu_hi, c.c_hi);
    const auto inner = capture.InnerPolygon(c.distance, 1e-4);
    EXPECT_LE(inner.certified_gap, 1e-4);
    const PolygonSet grown = inner.polygon.DilatedByDisk(inner.certified_gap * 1.001, Bound::kOuter);
    const double w = capture.HalfWidth();
    int checked = 0;
    while (checked < 2000) {
      const double x = Uniform(rng, -w, w), y = Uniform(rng, 0, capture.radius() + 0.1 + c.distance);
      if (!(capture.RequiredTravel(x, y) <= c.distance)) continue;
      ++checked;
      ASSERT_TRUE(grown.ContainsPoint({x, y})) << "aperture " << c.aperture << " d " << c.distance << " at " << x
                                               << ", " << y;
    }
  }
}

TEST(DiskCaptureTest, AreaIsAtLeast98PercentOfTheExactRegion) {
  for (const Case& c : Cases()) {
    const DiskCapture capture(kCanRadius, Hand(), c.aperture, c.mu_hi, c.c_hi);
    const double ratio = capture.InnerPolygon(c.distance, 1e-4).polygon.Area() / ExactArea(capture, c.distance);
    std::cout << "aperture " << c.aperture << " d " << c.distance << " mu " << c.mu_hi << ": area ratio " << ratio
              << "\n";
    EXPECT_GE(ratio, 0.98);
    EXPECT_LE(ratio, 1 + 1e-6);
  }
}

TEST(DiskCaptureTest, LongerPushesCaptureMore) {
  const DiskCapture capture(kCanRadius, Hand(), 0.16, 1.0, kCanRadius);
  PolygonSet previous;
  for (const double d : {0.01, 0.03, 0.06, 0.078, 0.1, 0.15, 0.25}) {
    const PolygonSet region = capture.InnerPolygon(d, 1e-4).polygon;
    EXPECT_TRUE(region.Contains(previous)) << "d = " << d;
    previous = region;
  }
}

// Every radius the hand takes, at every aperture and every push distance the command line
// accepts (up to limits::kMaxPushDistance), gives a valid polygon within its certified gap, in
// milliseconds. Long pushes used to reach contact angles ~1e-8 rad next to the fingertip's top,
// where the band's end was placed by rounding: self-intersecting rings from d = 1 m (r = 1 cm).
TEST(DiskCaptureTest, EveryRadiusApertureAndDistanceUpToTheLimitGivesAValidPolygon) {
  const HandGeometry hand = Hand();
  const double largest = hand.finger_length - hand.finger_radius;  // the fingers' limit
  double slowest_ms = 0;
  for (const double radius : {limits::kMinObjectSize, 0.005, 0.01, 0.02, kCanRadius, 0.05, 0.07, largest}) {
    for (const double aperture : hand.apertures) {
      if (aperture / 2 - hand.finger_radius <= radius) continue;  // the disk cannot pass
      const DiskCapture capture(radius, hand, aperture, 1.0, radius);
      PolygonSet previous;
      for (int k = 1; k <= 10; ++k) {
        const double d = limits::kMaxPushDistance * k / 10;
        const auto t0 = std::chrono::steady_clock::now();
        DiskCapture::InnerPolygonResult inner;
        ASSERT_NO_THROW(inner = capture.InnerPolygon(d, 1e-4)) << "r " << radius << " a " << aperture << " d " << d;
        slowest_ms = std::max(slowest_ms,
                              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        EXPECT_LE(inner.certified_gap, 1e-4) << "r " << radius << " a " << aperture << " d " << d;
        if (k % 5 == 0) {
          EXPECT_TRUE(inner.polygon.Contains(previous)) << "r " << radius << " a " << aperture << " d " << d;
          previous = inner.polygon;
        }
        for (const auto& polygon : inner.polygon.ToDoubles()) {
          for (const Vec2& v : polygon.outer) {
            ASSERT_LE(capture.RequiredTravel(v.x(), v.y()), d) << "r " << radius << " a " << aperture << " d " << d;
          }
        }
      }
    }
  }
  std::cout << "slowest polygon: " << slowest_ms << " ms\n";
  EXPECT_LT(slowest_ms, 2000.0);
}

// Every captured pose of a push beyond the band's cut (d = 1 m reaches it) is within the
// certified gap: the poses lost next to the fingertip's top are paid for.
TEST(DiskCaptureTest, PosesBeyondTheCutAreWithinTheCertifiedGap) {
  std::mt19937_64 rng(10);
  for (const double tolerance : {1e-4, 1e-3}) {
    const DiskCapture capture(0.01, Hand(), 0.16, 1.0, 0.01);
    const double d = limits::kMaxPushDistance;
    const auto inner = capture.InnerPolygon(d, tolerance);
    EXPECT_LE(inner.certified_gap, tolerance);
    const PolygonSet grown = inner.polygon.DilatedByDisk(inner.certified_gap * 1.001, Bound::kOuter);
    // Poses next to the fingertip's top, where the band is cut: x within 1 mm of a/2.
    int checked = 0;
    while (checked < 2000) {
      const double x = Uniform(rng, capture.HalfWidth() - 1e-3, capture.HalfWidth());
      const double y = Uniform(rng, 0, capture.radius() + 0.1 + d);
      if (!(capture.RequiredTravel(x, y) <= d)) continue;
      ++checked;
      ASSERT_TRUE(grown.ContainsPoint({x, y})) << "tolerance " << tolerance << " at " << x << ", " << y;
    }
  }
}

// The polygons for different mu_hi use different piece grids, so they nest only up to the
// certified gap; the exact regions nest exactly (sliding is slower for larger mu): every pose of
// the region for a larger mu_hi is captured at every smaller one.
TEST(DiskCaptureTest, LargerMuHiNeverEnlargesTheRegion) {
  std::mt19937_64 rng(9);
  const std::vector<double> mus = {1.5, 1.0, 0.6, 0.3, 0.1, 0.0};
  for (const double aperture : {0.10, 0.16, 0.24}) {
    for (std::size_t i = 0; i + 1 < mus.size(); ++i) {
      const DiskCapture larger(kCanRadius, Hand(), aperture, mus[i], kCanRadius);
      const DiskCapture smaller(kCanRadius, Hand(), aperture, mus[i + 1], kCanRadius);
      const auto inner_larger = larger.InnerPolygon(0.12, 1e-4), inner_smaller = smaller.InnerPolygon(0.12, 1e-4);
      EXPECT_TRUE(inner_smaller.polygon.DilatedByDisk(inner_smaller.certified_gap, Bound::kOuter)
                      .Contains(inner_larger.polygon))
          << "aperture " << aperture << " mu " << mus[i];
      int violations = 0;
      ForSamplesIn(inner_larger.polygon, 500, rng, [&](const Vec2& p) {
        if (!(smaller.RequiredTravel(p.x(), p.y()) <= 0.12)) ++violations;
      });
      EXPECT_EQ(violations, 0) << "aperture " << aperture << " mu " << mus[i];
    }
  }
}

TEST(DiskCaptureTest, ClosedFormBands) {
  const DiskCapture capture(kCanRadius, Hand(), 0.16, 1.0, kCanRadius);
  const double gap = 0.08 - 0.012 - kCanRadius;
  EXPECT_NEAR(capture.GapHalfWidth(), gap, 1e-15);
  EXPECT_EQ(capture.TravelAfterContact(0.0), 0.0);
  EXPECT_EQ(capture.FirstContactY(gap * 0.99), kCanRadius);
  EXPECT_EQ(capture.TravelAfterContact(0.08), INFINITY);  // head-on at the fingertip
  EXPECT_EQ(capture.TravelAfterContact(0.085), INFINITY);  // outer side: slides out
  // Just inside the gap edge the disk touches the fingertip's side: slide-off is immediate.
  EXPECT_NEAR(capture.TravelAfterContact(gap + 1e-9), 0.09 - 0.012 - kCanRadius, 2e-5);
  EXPECT_EQ(capture.RequiredTravel(0.0, kCanRadius - 1e-6), INFINITY);  // penetrates the palm
  EXPECT_NEAR(capture.RequiredTravel(0.0, 0.2), 0.2 - kCanRadius, 1e-15);
}

TEST(DiskCaptureTest, RejectsBadInput) {
  EXPECT_THROW(DiskCapture(-0.01, Hand(), 0.16, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(DiskCapture(kCanRadius, Hand(), 0.08, 1.0, kCanRadius), std::invalid_argument);  // too narrow
  EXPECT_THROW(DiskCapture(kCanRadius, Hand(), 0.16, -1.0, kCanRadius), std::invalid_argument);
  EXPECT_THROW(DiskCapture(kCanRadius, Hand(), 0.16, 1.0, 2 * kCanRadius), std::invalid_argument);  // c > R
  EXPECT_THROW(DiskCapture(0.1, Hand(), 0.24, 1.0, 0.1), std::invalid_argument);  // fingers too short
  EXPECT_THROW(DiskCapture(kCanRadius, Hand(), 0.30, 1.0, kCanRadius), std::invalid_argument);  // beyond the palm
  EXPECT_TRUE(DiskCapture(kCanRadius, Hand(), 0.16, 1.0, kCanRadius).InnerPolygon(0.0, 1e-4).polygon.IsEmpty());
}

}  // namespace
}  // namespace pushgrasp::regions
