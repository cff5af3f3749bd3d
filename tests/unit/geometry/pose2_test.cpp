// Frame-tagged poses: composition, inversion and their exact counterparts agree.

#include "geometry/pose2.hpp"

#include <gtest/gtest.h>

#include "geometry/polygon_set.hpp"

namespace pushgrasp::geometry {
namespace {

TEST(Pose2Test, CompositionFollowsTheMonogramRule) {
  const Pose2WH X_WH{0.5, -0.2, 0.3};
  const Pose2HO X_HO{0.1, 0.25, -1.0};
  const Pose2WO X_WO = X_WH * X_HO;  // Pose2WO = Pose2<World, Hand> * Pose2<Hand, Object>
  const Vec2 p_O(0.03, -0.02);
  const Vec2 via_hand = X_WH * (X_HO * p_O);
  EXPECT_NEAR((X_WO * p_O - via_hand).norm(), 0.0, 1e-15);
  EXPECT_NEAR(X_WO.theta, -0.7, 1e-15);
}

TEST(Pose2Test, InverseUndoesThePose) {
  const Pose2WH X_WH{0.5, -0.2, 2.9};
  const Pose2<frames::Hand, frames::World> X_HW = X_WH.Inverse();
  const Vec2 p_W(1.0, 2.0);
  EXPECT_NEAR((X_HW * (X_WH * p_W) - p_W).norm(), 0.0, 1e-15);
  const auto identity = X_WH * X_HW;
  EXPECT_NEAR(identity.x, 0.0, 1e-15);
  EXPECT_NEAR(identity.y, 0.0, 1e-15);
  EXPECT_NEAR(identity.theta, 0.0, 1e-15);
}

TEST(Pose2Test, ExactTransformMatchesTheDoublePose) {
  const Pose2WH X_WH{0.5, -0.2, 0.3};
  const RigidTransform2 exact = X_WH.ToExact();
  const Vec2 p(0.07, 0.11);
  // The exact rotation is the rational one nearest theta: within kAngleError * |p|.
  EXPECT_NEAR((exact.ApplyApprox(p) - X_WH * p).norm(), 0.0, Rotation2::kAngleError * p.norm() + 1e-16);
  EXPECT_NEAR(exact.Angle(), 0.3, Rotation2::kAngleError);
  // Exact composition and inversion: a set moved and moved back is the same set.
  const PolygonSet square = PolygonSet::Rectangle({0, 0}, {0.1, 0.1});
  EXPECT_TRUE(square.Transformed(exact * exact.Inverse()) == square);
  EXPECT_TRUE(square.Transformed(exact).Transformed(exact.Inverse()) == square);
}

TEST(Pose2Test, HugeOrNonFiniteAnglesAreRejected) {
  EXPECT_THROW(Rotation2::Nearest(NAN), std::invalid_argument);
  EXPECT_THROW(Rotation2::AtMost(1e300), std::invalid_argument);
  EXPECT_NO_THROW(Rotation2::AtLeast(-1e5));
}

}  // namespace
}  // namespace pushgrasp::geometry
