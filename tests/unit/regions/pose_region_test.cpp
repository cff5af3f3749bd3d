// Bounds and frames in the types (pose_region.hpp): what must not compile does not, and frame
// changes move the poses they claim to move.

#include "regions/pose_region.hpp"

#include <gtest/gtest.h>

#include <random>
#include <type_traits>
#include <utility>

#include "regions/capture_region.hpp"
#include "support/sampling.hpp"

namespace pushgrasp::regions {
namespace {

using geometry::Pose2;
using testing::Uniform;

template <class X, class Y>
concept DecidesInside = requires(const X& x, const Y& y) { CertainlyInside(x, y); };
template <class X, class Y>
concept Subtracts = requires(const X& x, const Y& y) { x.Difference(y); };
template <class X, class Y>
concept Unites = requires(const X& x, const Y& y) { x.Union(y); };
template <class R, class Pose>
concept ChangesFrameBy = requires(const R& r, const Pose& X) { r.ChangedFrame(X); };

using OuterW = OuterRegion<frames::World>;
using InnerW = InnerRegion<frames::World>;
using OuterH = OuterRegion<frames::Hand>;
using InnerH = InnerRegion<frames::Hand>;

// The one decision compares an outer bound against an inner bound, in one frame.
static_assert(DecidesInside<OuterW, InnerW>);
static_assert(!DecidesInside<InnerW, OuterW>, "inner inside outer must not compile");
static_assert(!DecidesInside<InnerW, InnerW>);
static_assert(!DecidesInside<OuterW, OuterW>);
static_assert(!DecidesInside<OuterH, InnerW>, "regions in different frames must not be compared");
// Differences of opposite bounds bound something; of equal bounds, nothing.
static_assert(Subtracts<InnerW, OuterW> && Subtracts<OuterW, InnerW>);
static_assert(!Subtracts<InnerW, InnerW> && !Subtracts<OuterW, OuterW>);
static_assert(!Subtracts<InnerW, OuterH>);
// Unions keep the bound and the frame.
static_assert(Unites<OuterW, OuterW> && !Unites<OuterW, InnerW> && !Unites<OuterW, OuterH>);
static_assert(std::is_same_v<decltype(std::declval<InnerW>().Difference(std::declval<OuterW>())), InnerW>);
// A frame change takes the pose of the region's own frame.
static_assert(ChangesFrameBy<OuterH, Pose2<frames::World, frames::Hand>>);
static_assert(!ChangesFrameBy<OuterH, Pose2<frames::Hand, frames::World>>, "X_WH, not X_HW");
static_assert(!ChangesFrameBy<OuterH, Pose2<frames::World, frames::Sweep>>);
static_assert(std::is_same_v<decltype(std::declval<OuterH>().ChangedFrame(Pose2<frames::World, frames::Hand>{})),
                             OuterW>);
// Membership of a typed pose needs the pose of the object in the region's own frame.
template <class R, class Pose>
concept HoldsPose = requires(const R& r, const Pose& X) { r.ContainsPose(X); };
static_assert(HoldsPose<OuterH, Pose2<frames::Hand, frames::Object>>);
static_assert(!HoldsPose<OuterH, Pose2<frames::Pusher, frames::Object>>, "a simulated pose needs X_HP first");
static_assert(HoldsPose<OuterH, decltype(kX_HP_PushGrasp * Pose2<frames::Pusher, frames::Object>{})>);
// Only outer bounds grow by a swept footprint (an outer bound of the covered area).
template <class R>
concept SweepsFootprint = requires(const R& r) { r.SweptFootprintSumOuter(PolygonSet(), false); };
static_assert(SweepsFootprint<OuterW> && !SweepsFootprint<InnerW>);

TEST(PoseRegionTest, ChangedFrameMovesEveryPoseByThePoseOfItsFrame) {
  const PolygonSet square = PolygonSet::Rectangle({-0.05, 0.1}, {0.05, 0.2});
  const OuterH region(SlicedRegion({{{0.2, 0.6}, square}}));
  const Pose2<frames::World, frames::Hand> X_WH{0.4, -0.3, 2.5};
  const OuterW in_world = region.ChangedFrame(X_WH);
  std::mt19937_64 rng(5);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    // Poses X_HO of the object in the hand frame, pulled inside so rounding cannot matter.
    const Pose2<frames::Hand, frames::Object> X_HO{Uniform(rng, -0.0499, 0.0499), Uniform(rng, 0.1001, 0.1999),
                                                    Uniform(rng, 0.2001, 0.5999)};
    ASSERT_TRUE(region.ContainsPose(X_HO.x, X_HO.y, X_HO.theta));
    const Pose2<frames::World, frames::Object> X_WO = X_WH * X_HO;
    inside += in_world.ContainsPose(X_WO.x, X_WO.y, X_WO.theta);
    // A pose outside the square (in the hand frame) stays outside in the world frame.
    const Pose2<frames::Hand, frames::Object> away{X_HO.x + 0.1001, X_HO.y, X_HO.theta};
    const Pose2<frames::World, frames::Object> away_W = X_WH * away;
    EXPECT_FALSE(in_world.ContainsPose(away_W.x, away_W.y, away_W.theta));
  }
  EXPECT_EQ(inside, 2000);
  // And back: the round trip is the same set up to the theta slack.
  const OuterH back = in_world.ChangedFrame(X_WH.Inverse());
  EXPECT_NEAR(back.Measure(), region.Measure(), 1e-9);
}

TEST(PoseRegionTest, CertainlyInsideIsContainmentOfOuterInInner) {
  const InnerW goal(SlicedRegion::FullCircle(PolygonSet::Rectangle({0, 0}, {1, 1})));
  const OuterW small(SlicedRegion({{{-0.5, 0.5}, PolygonSet::Rectangle({0.2, 0.2}, {0.4, 0.4})}}));
  const OuterW crossing(SlicedRegion({{{-0.5, 0.5}, PolygonSet::Rectangle({0.8, 0.2}, {1.2, 0.4})}}));
  EXPECT_TRUE(CertainlyInside(small, goal));
  EXPECT_FALSE(CertainlyInside(crossing, goal));
  EXPECT_TRUE(CertainlyInside(OuterW(), goal)) << "the empty set is inside anything";
  EXPECT_FALSE(CertainlyInside(small, InnerW())) << "nothing non-empty is inside the empty set";
}

}  // namespace
}  // namespace pushgrasp::regions
