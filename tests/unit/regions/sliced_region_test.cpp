// Unit tests of SlicedRegion, uncertainty regions and workspace volumes.

#include "regions/sliced_region.hpp"

#include <gtest/gtest.h>

#include "regions/uncertainty_region.hpp"
#include "regions/volume.hpp"
#include "regions/workspace_volume.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;
namespace {

PolygonSet Square(double x0, double y0, double size) { return PolygonSet::Rectangle({x0, y0}, {x0 + size, y0 + size}); }

TEST(SlicedRegionTest, RejectsOverlappingAndOutOfRangeSlices) {
  EXPECT_THROW(SlicedRegion({{{0.0, 1.0}, Square(0, 0, 1)}, {{0.5, 1.5}, Square(0, 0, 1)}}), std::invalid_argument);
  EXPECT_THROW(SlicedRegion({{{0.0, 4.0}, Square(0, 0, 1)}}), std::invalid_argument);
  EXPECT_THROW(SlicedRegion({{{1.0, 1.0}, Square(0, 0, 1)}}), std::invalid_argument);
  try {
    SlicedRegion({{{0.0, 1.0}, Square(0, 0, 1)}, {{0.5, 1.5}, Square(0, 0, 1)}});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("slices 0 and 1 overlap"), std::string::npos) << e.what();
  }
  // Touching slices and empty polygon sets are fine (the latter are dropped).
  const SlicedRegion r({{{1.0, 2.0}, Square(0, 0, 1)}, {{0.0, 1.0}, Square(0, 0, 1)}, {{2.0, 3.0}, PolygonSet()}});
  EXPECT_EQ(r.slices().size(), 2u);
  EXPECT_EQ(r.slices()[0].theta.lo, 0.0);  // sorted
  r.CheckInvariants();
}

TEST(SlicedRegionTest, ContainmentNeedsThetaCoverageAndEverySlice) {
  const SlicedRegion big({{{0.0, 1.0}, Square(0, 0, 2)}, {{1.0, 2.0}, Square(0, 0, 1)}});
  EXPECT_TRUE(big.Contains(SlicedRegion({{{0.2, 0.8}, Square(0.5, 0.5, 1)}})));
  // Spanning into the second slice, whose polygon is smaller.
  EXPECT_FALSE(big.Contains(SlicedRegion({{{0.5, 1.5}, Square(0.5, 0.5, 1)}})));
  EXPECT_TRUE(big.Contains(SlicedRegion({{{0.5, 1.5}, Square(0, 0, 1)}})));
  // Theta not covered.
  EXPECT_FALSE(big.Contains(SlicedRegion({{{1.5, 2.5}, Square(0, 0, 1)}})));
  const SlicedRegion gap({{{0.0, 1.0}, Square(0, 0, 2)}, {{1.1, 2.0}, Square(0, 0, 2)}});
  EXPECT_FALSE(gap.Contains(SlicedRegion({{{0.5, 1.5}, Square(0, 0, 1)}})));
  EXPECT_TRUE(big.Contains(SlicedRegion()));
}

TEST(SlicedRegionTest, AlgebraRefinesSlicings) {
  const SlicedRegion a({{{0.0, 2.0}, Square(0, 0, 1)}});
  const SlicedRegion b({{{1.0, 3.0}, Square(0.5, 0, 1)}});
  const SlicedRegion u = a.Union(b), i = a.Intersection(b), d = a.Difference(b);
  ASSERT_EQ(u.slices().size(), 3u);
  EXPECT_DOUBLE_EQ(u.slices()[1].xy.Area(), 1.5);
  ASSERT_EQ(i.slices().size(), 1u);
  EXPECT_EQ(i.slices()[0].theta, (ThetaInterval{1.0, 2.0}));
  EXPECT_DOUBLE_EQ(i.slices()[0].xy.Area(), 0.5);
  EXPECT_NEAR(d.Measure(), 1.0 * 1 + 1.0 * 0.5, 1e-15);
  EXPECT_NEAR(u.Measure(), a.Measure() + b.Measure() - i.Measure(), 1e-14);
}

TEST(SlicedRegionTest, ChangeOfFrameSplitsAcrossTheSeam) {
  const SlicedRegion r({{{2.5, 3.0}, Square(0, 0, 1)}});
  const SlicedRegion moved = r.ChangedFrame(geometry::Pose2WH{0.0, 0.0, 0.5}.ToExact());
  moved.CheckInvariants();
  ASSERT_EQ(moved.slices().size(), 2u);  // [3.0, pi] and [-pi, 3.5 - 2 pi]
  EXPECT_EQ(moved.slices()[0].theta.lo, -M_PI);
  EXPECT_NEAR(moved.slices()[0].theta.hi, 3.5 - 2 * M_PI, geometry::Rotation2::kAngleError);  // the rational rotation's angle
  EXPECT_NEAR(moved.slices()[1].theta.lo, 3.0, 1e-9);
  EXPECT_EQ(moved.slices()[1].theta.hi, M_PI);
  EXPECT_NEAR(moved.Measure(), r.Measure(), 1e-9);
  // The positions rotate with the frame: (0.5, 0.5) maps to R(0.5) (0.5, 0.5).
  const Vec2 p = geometry::Pose2WH{0.0, 0.0, 0.5} * Vec2(0.5, 0.5);
  EXPECT_TRUE(moved.ContainsPose(p.x(), p.y(), 3.2));
  EXPECT_TRUE(moved.ContainsPose(p.x(), p.y(), -3.0));
}

TEST(SlicedRegionTest, PoseAtPiAndMinusPiIsTheSameOrientation) {
  const SlicedRegion r({{{-M_PI, -3.0}, Square(0, 0, 1)}});
  EXPECT_TRUE(r.ContainsPose(0.5, 0.5, M_PI));
  EXPECT_TRUE(r.ContainsPose(0.5, 0.5, -M_PI));
  EXPECT_FALSE(r.ContainsPose(0.5, 0.5, 3.0));
}

TEST(SlicedRegionTest, WrapToCircle) {
  EXPECT_EQ(WrapToCircle(0.1, 0.2).size(), 1u);
  EXPECT_EQ(WrapToCircle(-10, 10).size(), 1u);
  EXPECT_TRUE(WrapToCircle(-10, 10)[0].IsFullCircle());
  const auto two = WrapToCircle(3.0, 3.5);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[1].hi, 3.5 - 2 * M_PI, 1e-15);
  EXPECT_NEAR(WrapToCircle(7.0, 7.5)[0].lo, 7.0 - 2 * M_PI, 1e-15);
}

TEST(UncertaintyTest, MahalanobisRadiusMatchesChiSquareTables) {
  EXPECT_NEAR(MahalanobisRadius(0.05, 1), 1.959963984540054, 1e-12);
  EXPECT_NEAR(MahalanobisRadius(0.01, 2) * MahalanobisRadius(0.01, 2), 9.210340371976184, 1e-10);
  EXPECT_NEAR(MahalanobisRadius(0.01, 3) * MahalanobisRadius(0.01, 3), 11.344866730144373, 1e-9);
  EXPECT_NEAR(MahalanobisRadius(0.05, 3) * MahalanobisRadius(0.05, 3), 7.814727903251178, 1e-9);
  EXPECT_THROW(MahalanobisRadius(0.0, 3), std::invalid_argument);
}

TEST(UncertaintyTest, SlicesAndSymmetry) {
  const PoseGaussian e{0.1, 0.2, 0.3, 0.02, 0.01, 0.05};
  const SlicedRegion box_u = UncertaintyRegionOuter(ObjectShape::Box(0.1, 0.06, 0.2), e).Untyped();
  EXPECT_EQ(box_u.slices().size(), 16u);
  const double k3 = MahalanobisRadius(0.01, 3);
  EXPECT_NEAR(box_u.slices().front().theta.lo, 0.3 - k3 * 0.05, 1e-12);
  // The middle slices hold the largest cross-section; the end slices a smaller one.
  EXPECT_GT(box_u.slices()[8].xy.Area(), box_u.slices()[0].xy.Area());
  EXPECT_TRUE(box_u.slices()[8].xy.Contains(box_u.slices()[0].xy));
  const SlicedRegion can_u = UncertaintyRegionOuter(ObjectShape::Cylinder(0.033, 0.12), e).Untyped();
  ASSERT_EQ(can_u.slices().size(), 1u);
  EXPECT_TRUE(can_u.slices()[0].theta.IsFullCircle());
  const double k2 = MahalanobisRadius(0.01, 2);
  EXPECT_GT(can_u.slices()[0].xy.Area(), M_PI * k2 * k2 * 0.02 * 0.01);
  EXPECT_LT(can_u.slices()[0].xy.Area(), M_PI * k2 * k2 * 0.02 * 0.01 * 1.01);
}

// A sigma_theta wide enough that U covers every orientation (k sigma_theta >= pi): the first and
// the last cut are the same orientation, wrapped from opposite sides of the seam, and once came
// out an ulp apart as overlapping slices ("SlicedRegion: slices 2 and 3 overlap" at yaw 0.9).
TEST(UncertaintyTest, EveryOrientationCoveredAtAnyYaw) {
  std::vector<double> yaws = {0.9, 1.413};
  for (double yaw = -3.2; yaw <= 3.2; yaw += 0.0531) yaws.push_back(yaw);
  for (const double yaw : yaws) {
    const PoseGaussian e{0.1, 0.2, yaw, 0.01, 0.01, 1.0};
    const SlicedRegion u = UncertaintyRegionOuter(ObjectShape::Box(0.1, 0.06, 0.2), e).Untyped();
    u.CheckInvariants();
    for (double theta = -M_PI; theta <= M_PI; theta += 0.01) {
      ASSERT_TRUE(u.ContainsPose(0.1, 0.2, theta)) << "yaw " << yaw << ", theta " << theta;
    }
  }
}

TEST(UncertaintyTest, BadInputIsNamed) {
  try {
    UncertaintyRegionOuter(ObjectShape::Box(0.1, 0.1, 0.1), {0, 0, 0, -0.01, 0.01, 0.1});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sigma_x must be finite and > 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ObjectShape::Box(0.1, -1, 0.1), std::invalid_argument);
  EXPECT_THROW(ObjectShape::Cylinder(0.0, 0.1), std::invalid_argument);
}

TEST(WorkspaceVolumeTest, BandsSeparateTallAndLowThings) {
  // An arm link above a low can: same footprint, disjoint heights.
  const WorkspaceVolume link = WorkspaceVolume::Prism(Square(0, 0, 1), 1.0, 1.2);
  const WorkspaceVolume can = WorkspaceVolume::Prism(Square(0.5, 0.5, 0.2), 0.75, 0.87);
  EXPECT_FALSE(link.Penetrates(Square(0.5, 0.5, 0.2), 0.75, 0.87));
  EXPECT_TRUE(link.Penetrates(Square(0.5, 0.5, 0.2), 0.75, 1.05));
  EXPECT_FALSE(link.Penetrates(Square(0.5, 0.5, 0.2), 0.75, 1.0));  // touching at z = 1 only
  const WorkspaceVolume both = link.Union(can);
  EXPECT_EQ(both.bands().size(), 2u);
  EXPECT_DOUBLE_EQ(both.AreaOverlapping(0.8, 0.9).Area(), 0.04);
  EXPECT_DOUBLE_EQ(both.Footprint().Area(), 1.0);
  // Overlapping bands are refined and identical neighbours merged.
  const WorkspaceVolume a = WorkspaceVolume::Prism(Square(0, 0, 1), 0.0, 1.0);
  const WorkspaceVolume b = WorkspaceVolume::Prism(Square(0, 0, 1), 0.5, 2.0);
  ASSERT_EQ(a.Union(b).bands().size(), 1u);
  EXPECT_EQ(a.Union(b).bands()[0].z1, 2.0);
  EXPECT_THROW(WorkspaceVolume::Prism(Square(0, 0, 1), 1.0, 1.0), std::invalid_argument);
}

TEST(VolumeTest, PerSliceSweptSumsProjectToTheFootprintVolume) {
  // Two computations of the same set: per-slice sums then their union, and one union of all
  // (slice ⊕ convex sweep piece) sums.
  const ObjectShape box = ObjectShape::Box(0.1, 0.06, 0.2);
  const SlicedRegion u = UncertaintyRegionOuter(box, {0.1, 0.0, 3.0, 0.01, 0.02, 0.1}).Untyped();
  const SlicedRegion swept = u.SweptFootprintSumOuter(box.FootprintOuter(), false);
  ASSERT_EQ(swept.slices().size(), u.slices().size());
  for (std::size_t i = 0; i < u.slices().size(); ++i) {
    EXPECT_EQ(swept.slices()[i].theta, u.slices()[i].theta);
    EXPECT_TRUE(swept.slices()[i].xy.Contains(u.slices()[i].xy));
  }
  EXPECT_TRUE(swept.Projection() == FootprintVolumeOuter(box, OuterRegion<frames::World>(u)));
}

TEST(VolumeTest, VolumeContainsFootprintAtEveryEstimate) {
  const ObjectShape box = ObjectShape::Box(0.1, 0.06, 0.2);
  const PoseGaussian e{0.0, 0.0, 0.0, 0.01, 0.01, 0.1};
  const SlicedRegion u = UncertaintyRegionOuter(box, e).Untyped();
  const WorkspaceVolume v = VolumeOuter(box, OuterRegion<frames::World>(u), 0.75);
  ASSERT_EQ(v.bands().size(), 1u);
  EXPECT_DOUBLE_EQ(v.bands()[0].z0, 0.75);
  EXPECT_DOUBLE_EQ(v.bands()[0].z1, 0.95);
  EXPECT_TRUE(v.bands()[0].area.Contains(box.FootprintOuter()));
  EXPECT_TRUE(v.bands()[0].area.Contains(u.Projection()));
}

}  // namespace
}  // namespace pushgrasp::regions
