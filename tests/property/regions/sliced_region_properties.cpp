// Property tests of SlicedRegion: containment agrees with difference, the algebra's laws hold
// slice by slice, and a rigid change of frame round-trips exactly in (x, y).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "regions/sliced_region.hpp"
#include "support/generators.hpp"

namespace pushgrasp::regions {

inline void showValue(const SlicedRegion& r, std::ostream& os) {
  for (const Slice& s : r.slices()) os << "[" << s.theta.lo << ", " << s.theta.hi << "] " << s.xy.Describe() << "\n";
}

namespace {

using testing::GenPolygonSet;

/// Theta cuts on a grid of 2 pi / 16 (exact doubles shared by every generated region), with
/// random polygon sets; some slices are left out.
rc::Gen<SlicedRegion> GenSlicedRegion() {
  return rc::gen::exec([] {
    std::vector<Slice> slices;
    const int n = *rc::gen::inRange(1, 5);
    int at = *rc::gen::inRange(0, 16);
    for (int i = 0; i < n && at < 16; ++i) {
      const int width = *rc::gen::inRange(1, 5);
      const int end = std::min(16, at + width);
      if (*rc::gen::element(true, true, false)) {
        slices.push_back({{-M_PI + 2 * M_PI * at / 16, end == 16 ? M_PI : -M_PI + 2 * M_PI * end / 16}, *GenPolygonSet()});
      }
      at = end;
    }
    return SlicedRegion(std::move(slices));
  });
}

RC_GTEST_PROP(SlicedRegionLaws, ContainmentAgreesWithDifference, ()) {
  const SlicedRegion a = *GenSlicedRegion(), b = *GenSlicedRegion();
  // Half the cases compare against a superset so that "contained" occurs often.
  const SlicedRegion container = *rc::gen::element(true, false) ? a.Union(b) : b;
  const bool contained = container.Contains(a);
  RC_CLASSIFY(contained);
  RC_ASSERT(contained == a.Difference(container).IsEmpty());
}

RC_GTEST_PROP(SlicedRegionLaws, DifferenceAndIntersectionPartition, ()) {
  const SlicedRegion a = *GenSlicedRegion(), b = *GenSlicedRegion();
  const SlicedRegion d = a.Difference(b), i = a.Intersection(b);
  RC_ASSERT(d.Intersection(b).IsEmpty());
  const SlicedRegion back = d.Union(i);
  RC_ASSERT(back.Contains(a));
  RC_ASSERT(a.Contains(back));
  RC_ASSERT(std::abs(back.Measure() - a.Measure()) <= 1e-12);
  back.CheckInvariants();
}

RC_GTEST_PROP(SlicedRegionLaws, UnionContainsOperands, ()) {
  const SlicedRegion a = *GenSlicedRegion(), b = *GenSlicedRegion();
  const SlicedRegion u = a.Union(b);
  RC_ASSERT(u.Contains(a));
  RC_ASSERT(u.Contains(b));
  RC_ASSERT(a.Contains(a.Intersection(b)));
}

RC_GTEST_PROP(SlicedRegionFrames, ChangeOfFrameRoundTripsExactlyInXY, ()) {
  const SlicedRegion r = *GenSlicedRegion();
  const double angle = *rc::gen::inRange(-6283, 6284) / 1000.0;
  const auto X_BA = geometry::RigidTransform2::FromPose(*testing::GenCoordinate(), *testing::GenCoordinate(), angle);
  const SlicedRegion back = r.ChangedFrame(X_BA).ChangedFrame(X_BA.Inverse());
  back.CheckInvariants();
  RC_ASSERT(std::abs(back.Measure() - r.Measure()) <= 1e-9);
  // At thetas away from the slice ends (theta is rounded to ~1e-15), the (x, y) sets are equal.
  for (const Slice& s : r.slices()) {
    for (double f : {0.01, 0.5, 0.99}) {
      const double theta = s.theta.lo + f * s.theta.Width();
      const Slice* match = nullptr;
      for (const Slice& t : back.slices()) {
        if (t.theta.lo < theta && theta < t.theta.hi) match = &t;
      }
      RC_ASSERT(match != nullptr);
      RC_ASSERT(match->xy == s.xy);
    }
  }
}

RC_GTEST_PROP(SlicedRegionFrames, TranslationCommutesWithContainment, ()) {
  const SlicedRegion a = *GenSlicedRegion(), b = *GenSlicedRegion();
  const geometry::Vec2 t = *testing::GenPoint();
  RC_ASSERT(a.Translated(t).Contains(b.Translated(t)) == a.Contains(b));
}

}  // namespace
}  // namespace pushgrasp::regions
