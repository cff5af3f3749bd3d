#pragma once
/// PoseRegion<B, F>: a set of object poses expressed in frame F, known as a bound B (inner or
/// outer, DESIGN.md section 3) of the true set it stands for. Bound and frame are part of the
/// type, so the compiler checks what the soundness invariant asks:
///  - the one yes/no decision between regions is CertainlyInside(outer, inner): "X ⊆ Y" is
///    true when an outer bound of X lies inside an inner bound of Y. "inner inside outer", or a
///    hand-frame U tested against a world-frame goal region, does not compile;
///  - set operations return the bound they guarantee: a union or intersection of two bounds of
///    one kind is a bound of that kind; inner − outer is inner, outer − inner is outer; the
///    difference of two bounds of one kind bounds nothing, and does not compile;
///  - a frame change takes the pose X_TF of the region's frame F in the new frame T
///    (geometry::Pose2<T, F>) and returns a region in T.
///
/// Constructing a PoseRegion from a SlicedRegion is a claim: the function that does it
/// documents why its set is the bound it says (the constructors of bounds in regions/). The
/// untyped set is reachable through Untyped() for drawing, reports and those constructors.

#include <utility>
#include <vector>

#include "geometry/pose2.hpp"
#include "regions/sliced_region.hpp"

namespace pushgrasp::regions {

namespace frames = geometry::frames;

/// The other bound.
constexpr Bound Opposite(Bound b) { return b == Bound::kInner ? Bound::kOuter : Bound::kInner; }

template <Bound B, class Frame>
class PoseRegion {
 public:
  static constexpr Bound kBound = B;

  /// The empty set (an inner bound of anything; an outer bound of the empty set only).
  PoseRegion() = default;
  /// Claims that `poses` is a B bound, in Frame, of the set the caller builds (see the file
  /// comment).
  explicit PoseRegion(SlicedRegion poses) : poses_(std::move(poses)) {}

  /// The set without its bound and frame: for drawing, reports and constructors of bounds.
  const SlicedRegion& Untyped() const { return poses_; }
  const std::vector<Slice>& slices() const { return poses_.slices(); }
  bool IsEmpty() const { return poses_.IsEmpty(); }
  /// Volume in (x, y, theta), m^2 rad.
  double Measure() const { return poses_.Measure(); }
  /// Where the object's frame may be (outer) or certainly may be (inner) at some theta.
  PolygonSet Projection() const { return poses_.Projection(); }
  /// The pose (frame F) is in this set: for an inner bound, certainly in the true set; for an
  /// outer bound, possibly.
  bool ContainsPose(double x, double y, double theta) const { return poses_.ContainsPose(x, y, theta); }
  /// The same for X_FO, the object's pose in this region's frame: a pose in another frame does
  /// not compile (compose it with the pose of that frame first).
  bool ContainsPose(const geometry::Pose2<Frame, frames::Object>& X_FO) const {
    return poses_.ContainsPose(X_FO.x, X_FO.y, X_FO.theta);
  }

  PoseRegion Union(const PoseRegion& other) const { return PoseRegion(poses_.Union(other.poses_)); }
  PoseRegion Intersection(const PoseRegion& other) const { return PoseRegion(poses_.Intersection(other.poses_)); }
  /// This bound less a bound of the opposite kind: inner − outer ⊆ X − Y ⊆ outer − inner.
  PoseRegion Difference(const PoseRegion<Opposite(B), Frame>& other) const {
    return PoseRegion(poses_.Difference(other.Untyped()));
  }

  /// The same bound of the set moved by `offset` (exact; theta unchanged).
  PoseRegion Translated(const Vec2& offset) const { return PoseRegion(poses_.Translated(offset)); }
  /// The same poses expressed in frame To, given X_TF, the pose of this region's frame in To.
  /// Positions map exactly; theta shifts are rounded, covered by kThetaSlack (sliced_region.hpp).
  template <class To>
  PoseRegion<B, To> ChangedFrame(const geometry::Pose2<To, Frame>& X_TF) const {
    return PoseRegion<B, To>(poses_.ChangedFrame(X_TF.ToExact()));
  }

  /// Outer bound on the area the footprint covers at the poses of this outer bound (frame F):
  /// SlicedRegion::SweptFootprintSumOuter.
  PoseRegion SweptFootprintSumOuter(const PolygonSet& footprint, bool rotationally_symmetric,
                                    double tolerance = 2e-4) const
    requires(B == Bound::kOuter)
  {
    return PoseRegion(poses_.SweptFootprintSumOuter(footprint, rotationally_symmetric, tolerance));
  }

 private:
  SlicedRegion poses_;
};

template <class Frame>
using InnerRegion = PoseRegion<Bound::kInner, Frame>;
template <class Frame>
using OuterRegion = PoseRegion<Bound::kOuter, Frame>;

/// The decision of the soundness invariant: X ⊆ Y certainly holds if an outer bound of X lies in
/// an inner bound of Y (exact containment). A no means "not certain", never "X leaves Y".
template <class Frame>
bool CertainlyInside(const OuterRegion<Frame>& x, const InnerRegion<Frame>& y) {
  return y.Untyped().Contains(x.Untyped());
}

}  // namespace pushgrasp::regions
