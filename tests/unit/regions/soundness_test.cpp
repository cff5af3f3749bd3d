// Conservativeness by sampling, both directions (DESIGN.md section 3):
//  - samples drawn from a true set must lie in its outer bound;
//  - samples drawn from an inner bound must satisfy the true membership test.
// Zero violations in at least 10,000 samples per set type.

#include <gtest/gtest.h>

#include <random>

#include "regions/goal_region.hpp"
#include "regions/uncertainty_region.hpp"
#include "regions/volume.hpp"
#include "support/sampling.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;
namespace {

using geometry::Ring2d;
using testing::kShrink;
using testing::PointInFootprint;
using testing::PoseInEllipsoid;
using testing::Rotate;
using testing::Uniform;

constexpr int kSamples = 10000;

const ObjectShape kBox = ObjectShape::Box(0.10, 0.06, 0.20);
const ObjectShape kCan = ObjectShape::Cylinder(0.033, 0.12);

/// Estimates spread over the workspace, including orientations across the +-pi seam.
std::vector<PoseGaussian> Estimates() {
  return {{0.1, -0.05, 0.3, 0.02, 0.02, 0.05},  {-0.2, 0.1, 3.1, 0.01, 0.03, 0.1},
          {0.0, 0.0, -3.0, 0.005, 0.005, 0.3}, {0.3, 0.2, 1.57, 0.03, 0.01, 0.02},
          {-0.1, -0.2, -1.2, 0.01, 0.01, 0.0}};
}

/// The footprint at pose (x, y, theta) in double precision, as a polygon (box corners, or the
/// circumscribed 64-gon of a cylinder, which is inside the 32-gon the bounds use).
PolygonSet FootprintAt(const ObjectShape& shape, double x, double y, double theta) {
  if (shape.IsRotationallySymmetric()) return PolygonSet::Disk({x, y}, shape.radius(), 64, Bound::kOuter);
  Ring2d ring;
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    ring.push_back(Vec2(x, y) + Rotate(theta, Vec2(sx * shape.size_x() / 2, sy * shape.size_y() / 2)));
  }
  return PolygonSet::FromRing(ring);
}

class SoundnessTest : public ::testing::TestWithParam<ObjectShape> {};

TEST_P(SoundnessTest, EllipsoidSamplesLieInUncertaintyOuter) {
  const ObjectShape& shape = GetParam();
  std::mt19937_64 rng(1);
  const UncertaintyOptions options;
  int samples = 0, violations = 0;
  for (const PoseGaussian& e : Estimates()) {
    const SlicedRegion u = UncertaintyRegionOuter(shape, e, options).Untyped();
    u.CheckInvariants();
    for (int i = 0; i < kSamples / 5; ++i, ++samples) {
      const Eigen::Vector3d q = PoseInEllipsoid(rng, shape, e, options);
      ASSERT_TRUE(InUncertaintyEllipsoid(shape, e, options, q.x(), q.y(), q.z()));
      if (!u.ContainsPose(q.x(), q.y(), q.z())) ++violations;
    }
  }
  EXPECT_GE(samples, kSamples);
  EXPECT_EQ(violations, 0);
}

TEST_P(SoundnessTest, FootprintSamplesLieInVolumeOuter) {
  const ObjectShape& shape = GetParam();
  std::mt19937_64 rng(2);
  int samples = 0, violations = 0;
  for (const PoseGaussian& e : Estimates()) {
    const PolygonSet volume = FootprintVolumeOuter(shape, UncertaintyRegionOuter(shape, e));
    for (int i = 0; i < kSamples / 5; ++i, ++samples) {
      const Eigen::Vector3d q = PoseInEllipsoid(rng, shape, e, {});
      const Vec2 p = q.head<2>() + Rotate(q.z(), PointInFootprint(rng, shape));
      if (!volume.ContainsPoint(p)) ++violations;
    }
  }
  EXPECT_GE(samples, kSamples);
  EXPECT_EQ(violations, 0);
}

/// An L-shaped support with a hole: erosion must respect concave corners and holes.
PolygonSet Support() {
  const PolygonSet l_shape =
      PolygonSet::FromRing({{-0.6, -0.4}, {0.6, -0.4}, {0.6, 0.0}, {0.0, 0.0}, {0.0, 0.4}, {-0.6, 0.4}});
  return l_shape.Difference(PolygonSet::Rectangle({-0.35, -0.2}, {-0.25, -0.1}));
}

/// A negative goal region: two prisms standing on the support, one too high up to matter.
WorkspaceVolume Ngr() {
  return WorkspaceVolume::Prism(PolygonSet::Disk({0.3, -0.2}, 0.08, 16, Bound::kOuter), 0.75, 1.0)
      .Union(WorkspaceVolume::Prism(PolygonSet::Rectangle({-0.5, 0.1}, {-0.3, 0.3}), 0.75, 0.9))
      .Union(WorkspaceVolume::Prism(PolygonSet::Rectangle({-0.2, -0.35}, {0.2, -0.05}), 1.2, 1.4));
}

/// Draws kSamples poses uniformly from the region (rejection from its bounding box) and counts
/// those for which `truly_inside` fails.
template <class Truth>
void ExpectInnerSamplesTrue(const SlicedRegion& region, std::mt19937_64& rng, Truth truly_inside) {
  const geometry::Box2d box = region.Projection().Bounds();
  int samples = 0, violations = 0, attempts = 0;
  while (samples < kSamples) {
    ASSERT_LT(++attempts, 100 * kSamples) << "region too thin to sample";
    const double x = Uniform(rng, box.min.x(), box.max.x()), y = Uniform(rng, box.min.y(), box.max.y());
    const double theta = Uniform(rng, -M_PI, M_PI);
    if (!region.ContainsPose(x, y, theta)) continue;
    ++samples;
    if (!truly_inside(x, y, theta)) ++violations;
  }
  EXPECT_EQ(violations, 0) << "out of " << samples;
}

TEST_P(SoundnessTest, StablePosesInnerSamplesFitOnTheSupport) {
  const ObjectShape& shape = GetParam();
  const PolygonSet support = Support();
  const SlicedRegion stable = StablePosesInner(shape, support).Untyped();
  stable.CheckInvariants();
  std::mt19937_64 rng(3);
  ExpectInnerSamplesTrue(stable, rng, [&](double x, double y, double theta) {
    return support.Contains(FootprintAt(shape, x, y, theta));
  });
}

TEST_P(SoundnessTest, GoalRegionInnerSamplesFitAndAvoidTheNgr) {
  const ObjectShape& shape = GetParam();
  const PolygonSet support = Support();
  const WorkspaceVolume ngr = Ngr();
  const SlicedRegion goal = GoalRegionInner(shape, {support, 0.75}, ngr).Untyped();
  // The footprint's interior misses the NGR iff it lies in the closed complement of the NGR's
  // area in the object's height band (the high prism does not count).
  const PolygonSet free = PolygonSet::Rectangle({-1, -1}, {1, 1}).Difference(ngr.AreaOverlapping(0.75, 0.75 + shape.height()));
  std::mt19937_64 rng(4);
  ExpectInnerSamplesTrue(goal, rng, [&](double x, double y, double theta) {
    const PolygonSet footprint = FootprintAt(shape, x, y, theta);
    return support.Contains(footprint) && free.Contains(footprint);
  });
  // The high prism is ignored: poses under it are in G.
  EXPECT_TRUE(goal.ContainsPose(0.0, -0.3, M_PI / 2));
}

INSTANTIATE_TEST_SUITE_P(Shapes, SoundnessTest, ::testing::Values(kBox, kCan),
                         [](const auto& test_info) { return test_info.param.IsRotationallySymmetric() ? "Cylinder" : "Box"; });

TEST(RotationSweepSoundness, RotatedFootprintSamplesLieInSweepOuter) {
  std::mt19937_64 rng(5);
  // An off-centre convex footprint: its far corners sweep long arcs.
  const PolygonSet footprint = PolygonSet::FromRing({{0.02, -0.03}, {0.12, -0.01}, {0.10, 0.05}, {0.03, 0.04}});
  const auto fan = footprint.ToDoubles()[0].outer;
  int samples = 0, violations = 0;
  for (const auto& [lo, hi] : {std::pair{0.0, 0.2}, {-3.0, -2.0}, {1.0, 1.0 + 1e-7}, {-M_PI, M_PI}, {2.5, 3.6}}) {
    const PolygonSet sweep = geometry::RotationSweepOuter(footprint, lo, hi);
    for (int i = 0; i < kSamples / 5; ++i, ++samples) {
      // Uniform in a random fan triangle of the footprint (not area-weighted: fine for coverage).
      const std::size_t t = std::uniform_int_distribution<std::size_t>(1, fan.size() - 2)(rng);
      double a = Uniform(rng, 0, 1), b = Uniform(rng, 0, 1);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const Vec2 centroid = (fan[0] + fan[t] + fan[t + 1]) / 3;
      const Vec2 f = centroid + kShrink * (fan[0] + a * (fan[t] - fan[0]) + b * (fan[t + 1] - fan[0]) - centroid);
      if (!sweep.ContainsPoint(Rotate(Uniform(rng, lo, hi), f))) ++violations;
    }
  }
  EXPECT_GE(samples, kSamples);
  EXPECT_EQ(violations, 0);
}

TEST(DiskOffsetSoundness, BothDirectionsForDilationAndErosion) {
  std::mt19937_64 rng(6);
  const PolygonSet p = Support();
  const double r = 0.05;
  const PolygonSet dilated_outer = p.DilatedByDisk(r, Bound::kOuter), dilated_inner = p.DilatedByDisk(r, Bound::kInner);
  const PolygonSet eroded_outer = p.ErodedByDisk(r, Bound::kOuter), eroded_inner = p.ErodedByDisk(r, Bound::kInner);
  const auto rings = p.ToDoubles();
  // Distance from x to the boundary of p (double precision).
  auto boundary_distance = [&](const Vec2& x) {
    double best = INFINITY;
    auto ring_distance = [&](const Ring2d& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
        const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + t * (b - a) - x).norm());
      }
    };
    for (const auto& poly : rings) {
      ring_distance(poly.outer);
      for (const Ring2d& h : poly.holes) ring_distance(h);
    }
    return best;
  };
  int violations = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Vec2 x(Uniform(rng, -0.7, 0.7), Uniform(rng, -0.5, 0.5));
    const bool in_p = p.ContainsPoint(x);
    const double d = boundary_distance(x);
    const bool truly_in_dilation = in_p || d <= r;
    const bool truly_in_erosion = in_p && d >= r;
    const double margin = 1e-9;  // keep rounding of d out of the verdict
    if (dilated_outer.ContainsPoint(x) == false && (in_p || d < r - margin)) ++violations;
    if (dilated_inner.ContainsPoint(x) && !truly_in_dilation) ++violations;
    if (eroded_outer.ContainsPoint(x) == false && in_p && d > r + margin) ++violations;
    if (eroded_inner.ContainsPoint(x) && !truly_in_erosion) ++violations;
  }
  EXPECT_EQ(violations, 0);
  EXPECT_TRUE(dilated_outer.Contains(dilated_inner));
  EXPECT_TRUE(eroded_outer.Contains(eroded_inner));
}

}  // namespace
}  // namespace pushgrasp::regions
