#pragma once
/// SlicedRegion: a set of planar poses (x, y, theta) represented as closed slabs: disjoint theta
/// intervals, each with a PolygonSet of positions valid for every theta in that interval.
///
/// Theta lives in [-pi, pi]; slices touch at shared endpoints but their interiors are disjoint.
/// A rotationally symmetric object uses one full-circle slice [-pi, pi].
///
/// Theta endpoints are doubles. Every constructor of a bound in this module computes each slice's
/// polygon over its interval widened by kThetaSlack on both sides, so a region stays a valid bound
/// (inner or outer) after frame changes, each of which rounds endpoints to the nearest double
/// (error <= 1e-15 rad): this is how theta rounding is covered. The (x, y) part is exact.

#include <vector>

#include "geometry/pose2.hpp"
#include "geometry/polygon_set.hpp"
#include "geometry/rigid_transform.hpp"

namespace pushgrasp::regions {

using geometry::Bound;
using geometry::PolygonSet;
using geometry::Vec2;

/// Theta slack covered by every bound constructed in regions/ (see the file comment).
inline constexpr double kThetaSlack = 1e-12;

/// A closed interval of orientations [lo, hi] with -pi <= lo < hi <= pi.
struct ThetaInterval {
  double lo = -M_PI;
  double hi = M_PI;

  double Width() const { return hi - lo; }
  bool Contains(double theta) const { return lo <= theta && theta <= hi; }
  bool IsFullCircle() const { return lo <= -M_PI && hi >= M_PI; }
  /// The interiors intersect.
  bool Overlaps(const ThetaInterval& o) const { return lo < o.hi && o.lo < hi; }
  friend bool operator==(const ThetaInterval&, const ThetaInterval&) = default;
};

struct Slice {
  ThetaInterval theta;
  PolygonSet xy;
};

class SlicedRegion {
 public:
  /// The empty region.
  SlicedRegion() = default;
  /// From slices in any order. Slices with empty polygon sets are dropped. Throws
  /// std::invalid_argument if an interval is outside [-pi, pi], has lo >= hi, or two interiors
  /// overlap.
  explicit SlicedRegion(std::vector<Slice> slices);
  /// The positions `xy` at every orientation (rotationally symmetric objects).
  static SlicedRegion FullCircle(PolygonSet xy);

  const std::vector<Slice>& slices() const { return slices_; }
  bool IsEmpty() const { return slices_.empty(); }

  // Set algebra (exact on the slabs; slicings are refined to common breakpoints).
  SlicedRegion Union(const SlicedRegion& other) const;
  SlicedRegion Intersection(const SlicedRegion& other) const;
  SlicedRegion Difference(const SlicedRegion& other) const;

  /// other ⊆ this: every theta of each slice of `other` is covered by slices of this, and each
  /// slice of this whose interval overlaps it contains its polygon set. Exact.
  bool Contains(const SlicedRegion& other) const;
  /// The pose lies in the region (theta wrapped to [-pi, pi]; slab boundaries included).
  bool ContainsPose(double x, double y, double theta) const;

  /// Volume in (x, y, theta): sum of slice area times width (m^2 rad).
  double Measure() const;
  /// Union over slices of the positions: where the object's frame may be at some theta.
  PolygonSet Projection() const;

  /// Moves every position by `offset` (exact; theta unchanged).
  SlicedRegion Translated(const Vec2& offset) const;
  /// The same poses expressed in frame B, given this region in frame A and X_BA: positions mapped
  /// exactly by the rational rigid transform, theta shifted by its angle (rounded to nearest,
  /// covered by kThetaSlack) and re-wrapped to [-pi, pi] (splitting slices across the seam).
  SlicedRegion ChangedFrame(const geometry::RigidTransform2& X_BA) const;
  /// Typed convenience: region in A -> region in B.
  template <class B, class A>
  SlicedRegion ChangedFrame(const geometry::Pose2<B, A>& X_BA) const {
    return ChangedFrame(X_BA.ToExact());
  }

  /// Outer bound on { p + R(theta) f : (p, theta) in the region, f in footprint }, per slice:
  /// slice polygon ⊕ (footprint swept over the slice interval widened by kThetaSlack). For a
  /// rotationally symmetric footprint no sweep is needed. Returns the same slicing. Precondition:
  /// footprint convex (one polygon). `tolerance`: radial overshoot of the sweep, metres.
  SlicedRegion SweptFootprintSumOuter(const PolygonSet& footprint, bool rotationally_symmetric,
                                      double tolerance = 2e-4) const;

  /// Throws std::logic_error if slices are unsorted, overlap, leave [-pi, pi] or are empty.
  void CheckInvariants() const;

 private:
  std::vector<Slice> slices_;  // sorted by theta.lo
};

/// [-pi, pi] in `slices` equal intervals (the last ends exactly at pi); the full circle alone for
/// a rotationally symmetric shape. Throws std::invalid_argument unless slices >= 1.
std::vector<ThetaInterval> UniformSlicing(int slices, bool rotationally_symmetric);

/// Splits [lo, hi] (any real numbers, lo < hi) into intervals of [-pi, pi] covering the same
/// orientations modulo 2 pi; a width >= 2 pi gives the full circle.
std::vector<ThetaInterval> WrapToCircle(double lo, double hi);

/// `slices` sorted by theta, with endpoints that wrapping left a few ulps apart made shared again:
/// slices cut from one interval and wrapped piece by piece (WrapToCircle) share their cuts before
/// the wrap, but two cuts 2 pi apart (an interval covering every orientation) or a shift can come
/// out an ulp apart after it, overlapping or leaving a hair-thin gap. Each end moves by at most
/// 1e-13 rad, far below kThetaSlack, which every bound covers.
std::vector<Slice> WithSharedEndpoints(std::vector<Slice> slices);

/// The convex pieces whose union is the outer bound of the footprint swept over
/// [lo - kThetaSlack, hi + kThetaSlack] (geometry::RotationSweepOuter, unmerged).
std::vector<PolygonSet> SweptFootprintPiecesOuter(const PolygonSet& footprint, const ThetaInterval& interval,
                                                  bool rotationally_symmetric, double tolerance);

}  // namespace pushgrasp::regions
