// The limit-surface constant c against direct integration of |r| over the support.

#include "regions/mechanics/pushing_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushgrasp::mechanics {
namespace {

/// Mean of |r| under uniform pressure over the rectangle [-a, a] x [-b, b] (midpoint rule).
double UniformRectangleMeanRadius(double a, double b) {
  const int n = 800;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) sum += std::hypot(-a + (i + 0.5) * 2 * a / n, -b + (j + 0.5) * 2 * b / n);
  }
  return sum / (n * n);
}

/// Mean of |r| over the rectangle's perimeter (midpoint rule on each side).
double RimRectangleMeanRadius(double a, double b) {
  const int n = 100000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    sum += 2 * std::hypot(a, -b + (i + 0.5) * 2 * b / n) * (2 * b / n);
    sum += 2 * std::hypot(-a + (i + 0.5) * 2 * a / n, b) * (2 * a / n);
  }
  return sum / (4 * (a + b));
}

TEST(LimitSurfaceCTest, DiskClosedForms) {
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  EXPECT_DOUBLE_EQ(LimitSurfaceC(can, PressureModel::kUniform), 2 * 0.033 / 3);
  EXPECT_DOUBLE_EQ(LimitSurfaceC(can, PressureModel::kRim), 0.033);
  EXPECT_EQ(LimitSurfaceC(can, PressureModel::kPoint), 0.0);
}

TEST(LimitSurfaceCTest, RectangleAgreesWithIntegration) {
  for (const auto& [sx, sy] : {std::pair{0.10, 0.06}, {0.08, 0.08}, {0.25, 0.08}}) {
    const ObjectShape box = ObjectShape::Box(sx, sy, 0.1);
    EXPECT_NEAR(LimitSurfaceC(box, PressureModel::kUniform), UniformRectangleMeanRadius(sx / 2, sy / 2), 1e-6) << sx;
    EXPECT_NEAR(LimitSurfaceC(box, PressureModel::kRim), RimRectangleMeanRadius(sx / 2, sy / 2), 1e-9) << sx;
  }
  // MECHANICS.md: a square of side s has c = 0.3826 s.
  EXPECT_NEAR(LimitSurfaceC(ObjectShape::Box(1, 1, 1), PressureModel::kUniform), 0.3826, 1e-4);
}

TEST(LimitSurfaceCTest, PressureModelsOrderC) {
  // Weight moved outwards raises c: point < uniform < rim.
  for (const ObjectShape& shape : {ObjectShape::Box(0.1, 0.06, 0.2), ObjectShape::Cylinder(0.04, 0.1)}) {
    EXPECT_LT(LimitSurfaceC(shape, PressureModel::kPoint), LimitSurfaceC(shape, PressureModel::kUniform));
    EXPECT_LT(LimitSurfaceC(shape, PressureModel::kUniform), LimitSurfaceC(shape, PressureModel::kRim));
  }
  EXPECT_THROW(LimitSurface(0.0), std::invalid_argument);
}

TEST(PushResponseTest, HeadOnPushThroughTheCofTranslates) {
  const LimitSurface ls(0.02);
  const PushResponse r = PointPushResponse({{-0.05, 0.0}, {1.0, 0.0}}, {1.0, 0.0}, 0.3, ls);
  EXPECT_EQ(r.mode, ContactMode::kSticking);
  EXPECT_NEAR((r.twist - Twist(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(PointPushResponse({{-0.05, 0.0}, {1.0, 0.0}}, {-1.0, 0.0}, 0.3, ls).mode, ContactMode::kSeparating);
}

}  // namespace
}  // namespace pushgrasp::mechanics

namespace pushgrasp::mechanics {
namespace {

TEST(DiskPushTest, HeadOnContactIsPushedForeverAndTravelShrinksOffCentre) {
  const DiskPush disk{0.033, 0.0, 0.5, 0.033};
  EXPECT_EQ(disk.TravelToSlideOff(0.0), INFINITY);
  EXPECT_GT(disk.TravelToSlideOff(1e-6), disk.TravelToSlideOff(1e-3));
  EXPECT_GT(disk.TravelToSlideOff(0.2), disk.TravelToSlideOff(0.8));
  EXPECT_NEAR(disk.TravelToSlideOff(M_PI / 2), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(disk.TravelToSlideOff(-0.3), disk.TravelToSlideOff(0.3));  // mirror symmetry
  EXPECT_DOUBLE_EQ(disk.K(), 0.5);  // c = R
  // One ulp past pi/2 (where rounding can put alpha) the tilt is the sliding limit, not negative.
  EXPECT_DOUBLE_EQ(disk.Tilt(std::nextafter(M_PI / 2, 4.0)), std::atan(0.5));
  EXPECT_NEAR(disk.SlideRate(std::nextafter(M_PI / 2, 4.0)), disk.SlideRate(M_PI / 2 - 1e-12), 1e-6);
}

}  // namespace
}  // namespace pushgrasp::mechanics

namespace pushgrasp::mechanics {
namespace {

// With a small c, a long lever and a large mu the cone edge nearer the push can turn past the
// face tangent; sliding along it would need a pulling force. The consistent answer slides along
// the other edge (found by the forward simulator's independent solver).
TEST(PushingModelTest, SlidingNeverNeedsAPullingForce) {
  const PointContact contact{{0.0661, 0.0168}, Eigen::Vector2d(-0.9716, 0.2365).normalized()};
  const LimitSurface ls(0.0088);
  const Eigen::Vector2d t(-contact.n.y(), contact.n.x());
  const Eigen::Vector2d v_p = std::cos(-1.3) * contact.n + std::sin(-1.3) * t;  // steep, along -t
  const PushResponse response = PointPushResponse(contact, v_p, 1.084, ls);
  EXPECT_EQ(response.mode, ContactMode::kSlidingMinus);
  EXPECT_GT(ls.WrenchFor(response.twist).head<2>().dot(contact.n), 0);
}

}  // namespace
}  // namespace pushgrasp::mechanics
