// Conservativeness by sampling, both directions (DESIGN.md section 3):
//  - samples drawn from a true set must lie in its outer bound;
//  - samples drawn from an inner bound must satisfy the true membership test.
// Zero violations in at least 10,000 samples per set type, plus samples of the boundary shell
// (points within a millimetre inside and outside a bound's boundary, or true members on the true
// set's boundary), where a slightly wrong bound fails and uniform samples rarely land. Each shell
// test also asserts that enough of its samples are the interesting case (true members near the
// boundary), so that it cannot pass vacuously. The truths are computed here in plain doubles on
// the raw inputs (Mahalanobis distance, point-in-polygon, segment crossings, point-segment
// distances), never with the exact polygon operations under test.

#include <gtest/gtest.h>

#include <random>

#include "regions/goal_region.hpp"
#include "regions/uncertainty_region.hpp"
#include "regions/volume.hpp"
#include "support/planar_oracle.hpp"
#include "support/sampling.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;
namespace {

using geometry::PolygonWithHoles2d;
using geometry::Ring2d;
using testing::BoundaryDistance;
using testing::kShrink;
using testing::PointInFootprint;
using testing::PointNearBoundary;
using testing::PoseInEllipsoid;
using testing::PoseOnEllipsoid;
using testing::Rings;
using testing::Rotate;
using testing::Uniform;

constexpr int kSamples = 10000;
/// Half-width of the boundary shells sampled (m): wider than the bounds' polygonisation gaps
/// (circumscribed 32-gons: under 0.3 mm here), so the shell reaches both sides of the truth.
constexpr double kShell = 1e-3;

const ObjectShape kBox = ObjectShape::Box(0.10, 0.06, 0.20);
const ObjectShape kCan = ObjectShape::Cylinder(0.033, 0.12);

/// Estimates spread over the workspace, including orientations across the +-pi seam.
std::vector<PoseGaussian> Estimates() {
  return {{0.1, -0.05, 0.3, 0.02, 0.02, 0.05},  {-0.2, 0.1, 3.1, 0.01, 0.03, 0.1},
          {0.0, 0.0, -3.0, 0.005, 0.005, 0.3}, {0.3, 0.2, 1.57, 0.03, 0.01, 0.02},
          {-0.1, -0.2, -1.2, 0.01, 0.01, 0.0}};
}

/// The box's true footprint rectangle at pose (x, y, theta), in double precision.
Ring2d BoxCorners(const ObjectShape& shape, double x, double y, double theta) {
  Ring2d ring;
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    ring.push_back(Vec2(x, y) + Rotate(theta, Vec2(sx * shape.size_x() / 2, sy * shape.size_y() / 2)));
  }
  return ring;
}

/// (x, y, theta) in the Mahalanobis ellipsoid of `e` holding mass 1 - epsilon, written out here
/// (theta wrapped; ignored for rotationally symmetric shapes).
bool TrulyInEllipsoid(const ObjectShape& shape, const PoseGaussian& e, const UncertaintyOptions& o, double x, double y,
                      double theta) {
  const bool symmetric = shape.IsRotationallySymmetric();
  const double k = MahalanobisRadius(o.epsilon, symmetric ? 2 : 3);
  const double dx = (x - e.x) / e.sigma_x, dy = (y - e.y) / e.sigma_y;
  double q = dx * dx + dy * dy;
  if (!symmetric) {
    const double dtheta = std::remainder(theta - e.theta, 2 * M_PI);
    if (e.sigma_theta == 0 && dtheta != 0) return false;
    if (e.sigma_theta > 0) q += (dtheta / e.sigma_theta) * (dtheta / e.sigma_theta);
  }
  return q <= k * k;
}

/// The orientation of `slice` nearest (on the circle) to `theta`.
double NearestIn(const ThetaInterval& slice, double theta) {
  theta = std::remainder(theta, 2 * M_PI);
  if (slice.Contains(theta)) return theta;
  return std::abs(std::remainder(slice.lo - theta, 2 * M_PI)) < std::abs(std::remainder(slice.hi - theta, 2 * M_PI))
             ? slice.lo
             : slice.hi;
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

// The shell: true members on the ellipsoid's surface, and points within kShell of each slice's
// polygon boundary at the slice's orientation nearest the estimate (where the slice is tightest)
// or anywhere in the slice; every one that is truly in the ellipsoid must be in U.
TEST_P(SoundnessTest, UncertaintyOuterHoldsTheEllipsoidNearItsBoundary) {
  const ObjectShape& shape = GetParam();
  std::mt19937_64 rng(7);
  const UncertaintyOptions options;
  int samples = 0, members = 0, violations = 0;
  for (const PoseGaussian& e : Estimates()) {
    const SlicedRegion u = UncertaintyRegionOuter(shape, e, options).Untyped();
    for (int i = 0; i < kSamples / 5; ++i, ++samples) {
      const Eigen::Vector3d q = PoseOnEllipsoid(rng, shape, e, options);
      if (!u.ContainsPose(q.x(), q.y(), q.z())) ++violations;
      const Slice& s = u.slices()[std::uniform_int_distribution<std::size_t>(0, u.slices().size() - 1)(rng)];
      const double theta = i % 2 ? NearestIn(s.theta, e.theta) : Uniform(rng, s.theta.lo, s.theta.hi);
      const std::vector<Ring2d> rings = Rings(s.xy.ToDoubles());
      const Vec2 p = PointNearBoundary(rings, kShell, rng);
      if (!TrulyInEllipsoid(shape, e, options, p.x(), p.y(), theta)) continue;
      members += BoundaryDistance(rings, p) <= kShell;
      if (!u.ContainsPose(p.x(), p.y(), theta)) ++violations;
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_GE(members, samples / 5) << "too few true members within kShell of U's boundary";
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

/// The point of the true footprint at orientation theta (world directions, relative to its
/// centre) furthest along n, pulled in by kShrink: a box corner, or the disk's rim.
Vec2 FurthestFootprintPoint(const ObjectShape& shape, double theta, const Vec2& n) {
  if (shape.IsRotationallySymmetric()) return n.normalized() * shape.radius() * kShrink;
  const Ring2d corners = BoxCorners(shape, 0, 0, theta);
  return *std::max_element(corners.begin(), corners.end(), [&](const Vec2& a, const Vec2& b) { return a.dot(n) < b.dot(n); }) *
         kShrink;
}

// The shell of the true volume: at poses on the ellipsoid's surface, the footprint point
// furthest along the cross-section's outward normal (true members, on or near the true set's
// boundary). Enough of them must come within kShell of the bound's boundary for this to test it
// there.
TEST_P(SoundnessTest, FootprintBoundarySamplesLieInVolumeOuter) {
  const ObjectShape& shape = GetParam();
  std::mt19937_64 rng(8);
  int samples = 0, near_boundary = 0, violations = 0;
  for (const PoseGaussian& e : Estimates()) {
    const PolygonSet volume = FootprintVolumeOuter(shape, UncertaintyRegionOuter(shape, e));
    const std::vector<Ring2d> rings = Rings(volume.ToDoubles());
    for (int i = 0; i < kSamples / 5; ++i, ++samples) {
      const Eigen::Vector3d q = PoseOnEllipsoid(rng, shape, e, {});
      const Vec2 normal((q.x() - e.x) / (e.sigma_x * e.sigma_x), (q.y() - e.y) / (e.sigma_y * e.sigma_y));
      const Vec2 p = q.head<2>() + FurthestFootprintPoint(shape, q.z(), normal);
      if (!volume.ContainsPoint(p)) ++violations;
      if (BoundaryDistance(rings, p) < kShell) ++near_boundary;
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_GE(near_boundary, samples / 10) << "too few samples near the bound's boundary";
}

/// An L-shaped support with a hole (erosion must respect concave corners and holes), as raw rings.
PolygonWithHoles2d SupportRings() {
  return {{{-0.6, -0.4}, {0.6, -0.4}, {0.6, 0.0}, {0.0, 0.0}, {0.0, 0.4}, {-0.6, 0.4}},
          {{{-0.35, -0.2}, {-0.35, -0.1}, {-0.25, -0.1}, {-0.25, -0.2}}}};
}

PolygonSet Support() {
  const PolygonWithHoles2d rings = SupportRings();
  return PolygonSet::FromRing(rings.outer).Difference(PolygonSet::FromRing(rings.holes[0]));
}

/// A prism of the negative goal region, as a raw ring and height range.
struct NgrPrism {
  Ring2d ring;
  double z_lo, z_hi;
};

/// A negative goal region: two prisms standing on the support (a 16-gon and a rectangle), and
/// one too high up to matter.
std::vector<NgrPrism> NgrPrisms() {
  Ring2d sixteen_gon;
  for (int i = 0; i < 16; ++i) sixteen_gon.push_back(Vec2(0.3, -0.2) + 0.08 * Vec2(std::cos(i * M_PI / 8), std::sin(i * M_PI / 8)));
  return {{sixteen_gon, 0.75, 1.0},
          {{{-0.5, 0.1}, {-0.3, 0.1}, {-0.3, 0.3}, {-0.5, 0.3}}, 0.75, 0.9},
          {{{-0.2, -0.35}, {0.2, -0.35}, {0.2, -0.05}, {-0.2, -0.05}}, 1.2, 1.4}};
}

WorkspaceVolume Ngr(const std::vector<NgrPrism>& prisms) {
  WorkspaceVolume ngr;
  for (const NgrPrism& p : prisms) ngr = ngr.Union(WorkspaceVolume::Prism(PolygonSet::FromRing(p.ring), p.z_lo, p.z_hi));
  return ngr;
}

/// The truth for goal regions, from the raw inputs: the true footprint at (x, y, theta) (the
/// rectangle, or the circle) lies on the support and its interior misses every prism whose
/// height range overlaps the object's [z, z + height] with positive length.
bool FootprintFitsAndAvoids(const ObjectShape& shape, const PolygonWithHoles2d& support,
                            const std::vector<NgrPrism>& ngr, double z, double x, double y, double theta) {
  const Vec2 c(x, y);
  const bool disk = shape.IsRotationallySymmetric();
  const Ring2d corners = disk ? Ring2d{} : BoxCorners(shape, x, y, theta);
  const bool on_support = disk ? testing::PointInPolygon(support, c) && BoundaryDistance(Rings({support}), c) >= shape.radius()
                               : testing::ConvexInside(corners, {support});
  if (!on_support) return false;
  for (const NgrPrism& p : ngr) {
    if (p.z_hi <= z || p.z_lo >= z + shape.height()) continue;
    const bool clear = disk ? !testing::PointInRing(p.ring, c) && BoundaryDistance({p.ring}, c) >= shape.radius()
                            : testing::InteriorsDisjoint(corners, p.ring);
    if (!clear) return false;
  }
  return true;
}

/// Draws kSamples poses uniformly from the region (rejection from its bounding box), and kSamples
/// from its boundary shell (within kShell of a slice's polygon boundary, theta in the slice), and
/// counts those in the region for which `truly_inside` fails. Enough shell samples must land in
/// the region within kShell of its boundary for the shell to be tested.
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
  int shell_inside = 0, shell_violations = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Slice& s = region.slices()[std::uniform_int_distribution<std::size_t>(0, region.slices().size() - 1)(rng)];
    const double theta = Uniform(rng, s.theta.lo, s.theta.hi);
    const std::vector<Ring2d> rings = Rings(s.xy.ToDoubles());
    const Vec2 p = PointNearBoundary(rings, kShell, rng);
    if (!region.ContainsPose(p.x(), p.y(), theta)) continue;
    shell_inside += BoundaryDistance(rings, p) <= kShell;
    if (!truly_inside(p.x(), p.y(), theta)) ++shell_violations;
  }
  EXPECT_EQ(shell_violations, 0) << "out of " << shell_inside << " shell samples";
  EXPECT_GE(shell_inside, kSamples / 4);
}

TEST_P(SoundnessTest, StablePosesInnerSamplesFitOnTheSupport) {
  const ObjectShape& shape = GetParam();
  const SlicedRegion stable = StablePosesInner(shape, Support()).Untyped();
  stable.CheckInvariants();
  std::mt19937_64 rng(3);
  ExpectInnerSamplesTrue(stable, rng, [&](double x, double y, double theta) {
    return FootprintFitsAndAvoids(shape, SupportRings(), {}, 0.0, x, y, theta);
  });
}

TEST_P(SoundnessTest, GoalRegionInnerSamplesFitAndAvoidTheNgr) {
  const ObjectShape& shape = GetParam();
  const std::vector<NgrPrism> prisms = NgrPrisms();
  const SlicedRegion goal = GoalRegionInner(shape, {Support(), 0.75}, Ngr(prisms)).Untyped();
  std::mt19937_64 rng(4);
  ExpectInnerSamplesTrue(goal, rng, [&](double x, double y, double theta) {
    return FootprintFitsAndAvoids(shape, SupportRings(), prisms, 0.75, x, y, theta);
  });
  // The high prism is ignored: poses under it are in G.
  EXPECT_TRUE(goal.ContainsPose(0.0, -0.3, M_PI / 2));
}

// The oracle itself can say no: on the 16-gon, across the support's hole and edge, under the
// rectangle prism; and yes in the open.
TEST_P(SoundnessTest, GoalOracleRejectsBlockedPoses) {
  const ObjectShape& shape = GetParam();
  const auto fits = [&](double x, double y) { return FootprintFitsAndAvoids(shape, SupportRings(), NgrPrisms(), 0.75, x, y, 0.2); };
  EXPECT_FALSE(fits(0.3, -0.2));
  EXPECT_FALSE(fits(0.3, -0.2 + 0.08 + 0.02));  // overlapping the 16-gon's top edge
  EXPECT_FALSE(fits(-0.3, -0.15));
  EXPECT_FALSE(fits(0.59, -0.2));
  EXPECT_FALSE(fits(-0.4, 0.2));
  EXPECT_TRUE(fits(-0.45, -0.15));
  EXPECT_TRUE(fits(0.0, -0.2));  // under the high prism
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

// Uniform samples of the plane around the support, then samples of the shell around the four
// bounds' boundaries (within kShell of them, which is where the true offsets' boundaries are);
// enough shell samples must be within kShell of the true offset boundary (distance r).
TEST(DiskOffsetSoundness, BothDirectionsForDilationAndErosion) {
  std::mt19937_64 rng(6);
  const PolygonSet p = Support();
  const double r = 0.05;
  const PolygonSet dilated_outer = p.DilatedByDisk(r, Bound::kOuter), dilated_inner = p.DilatedByDisk(r, Bound::kInner);
  const PolygonSet eroded_outer = p.ErodedByDisk(r, Bound::kOuter), eroded_inner = p.ErodedByDisk(r, Bound::kInner);
  const std::vector<PolygonWithHoles2d> polygons = p.ToDoubles();
  const std::vector<Ring2d> rings = Rings(polygons);
  std::vector<Ring2d> bound_rings;
  for (const PolygonSet* b : {&dilated_outer, &dilated_inner, &eroded_outer, &eroded_inner}) {
    for (const Ring2d& ring : Rings(b->ToDoubles())) bound_rings.push_back(ring);
  }
  int violations = 0, near_offset = 0;
  auto check = [&](const Vec2& x) {
    const bool in_p = testing::PointInPolygons(polygons, x);
    const double d = BoundaryDistance(rings, x);
    const bool truly_in_dilation = in_p || d <= r;
    const bool truly_in_erosion = in_p && d >= r;
    const double margin = 1e-9;  // keep rounding of d out of the verdict
    if (dilated_outer.ContainsPoint(x) == false && (in_p || d < r - margin)) ++violations;
    if (dilated_inner.ContainsPoint(x) && !truly_in_dilation) ++violations;
    if (eroded_outer.ContainsPoint(x) == false && in_p && d > r + margin) ++violations;
    if (eroded_inner.ContainsPoint(x) && !truly_in_erosion) ++violations;
    return std::abs(d - r) < kShell;
  };
  for (int i = 0; i < kSamples; ++i) check(Vec2(Uniform(rng, -0.7, 0.7), Uniform(rng, -0.5, 0.5)));
  EXPECT_EQ(violations, 0);
  for (int i = 0; i < kSamples; ++i) near_offset += check(PointNearBoundary(bound_rings, kShell, rng));
  EXPECT_EQ(violations, 0) << "in the boundary shell";
  EXPECT_GE(near_offset, kSamples / 2);
  EXPECT_TRUE(dilated_outer.Contains(dilated_inner));
  EXPECT_TRUE(eroded_outer.Contains(eroded_inner));
}

}  // namespace
}  // namespace pushgrasp::regions
