#include "regions/sliced_region.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::regions {

namespace {

/// Endpoints closer than this after a frame change are the same endpoint (rounding, ~1e-15).
constexpr double kEndpointSnap = 1e-13;

std::string Format(const ThetaInterval& t) {
  std::ostringstream out;
  out.precision(17);
  out << '[' << t.lo << ", " << t.hi << ']';
  return out.str();
}

void CheckSorted(const std::vector<Slice>& slices, bool logic_error) {
  auto fail = [&](const std::string& message) {
    if (logic_error) throw std::logic_error("SlicedRegion: " + message);
    throw std::invalid_argument("SlicedRegion: " + message);
  };
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const ThetaInterval& t = slices[i].theta;
    if (!(t.lo >= -M_PI && t.hi <= M_PI && t.lo < t.hi)) {
      fail("slice " + std::to_string(i) + " interval " + Format(t) + " is not a non-empty sub-interval of [-pi, pi]");
    }
    if (i > 0 && slices[i - 1].theta.hi > t.lo) {
      fail("slices " + std::to_string(i - 1) + " and " + std::to_string(i) + " overlap: " +
           Format(slices[i - 1].theta) + " and " + Format(t));
    }
  }
}

/// The slice of `slices` (sorted, disjoint) whose interval covers [lo, hi], if any.
const Slice* Covering(const std::vector<Slice>& slices, double lo, double hi) {
  auto it = std::upper_bound(slices.begin(), slices.end(), lo,
                             [](double v, const Slice& s) { return v < s.theta.hi; });
  if (it != slices.end() && it->theta.lo <= lo && hi <= it->theta.hi) return &*it;
  return nullptr;
}

/// Refines both slicings to their common breakpoints and combines the polygon sets on each
/// elementary interval; `combine` gets null for a region absent there.
template <class Combine>
SlicedRegion Refine(const std::vector<Slice>& a, const std::vector<Slice>& b, Combine combine) {
  std::vector<double> cuts;
  for (const auto* slices : {&a, &b}) {
    for (const Slice& s : *slices) {
      cuts.push_back(s.theta.lo);
      cuts.push_back(s.theta.hi);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Slice> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const Slice* sa = Covering(a, cuts[i], cuts[i + 1]);
    const Slice* sb = Covering(b, cuts[i], cuts[i + 1]);
    if (!sa && !sb) continue;
    std::optional<PolygonSet> xy = combine(sa ? &sa->xy : nullptr, sb ? &sb->xy : nullptr);
    if (xy && !xy->IsEmpty()) out.push_back({{cuts[i], cuts[i + 1]}, std::move(*xy)});
  }
  return SlicedRegion(std::move(out));
}

}  // namespace

SlicedRegion::SlicedRegion(std::vector<Slice> slices) {
  std::erase_if(slices, [](const Slice& s) { return s.xy.IsEmpty(); });
  std::sort(slices.begin(), slices.end(), [](const Slice& x, const Slice& y) { return x.theta.lo < y.theta.lo; });
  CheckSorted(slices, false);
  slices_ = std::move(slices);
#if PUSHGRASP_EXPENSIVE_CHECKS
  CheckInvariants();
#endif
}

SlicedRegion SlicedRegion::FullCircle(PolygonSet xy) { return SlicedRegion({{{-M_PI, M_PI}, std::move(xy)}}); }

SlicedRegion SlicedRegion::Union(const SlicedRegion& other) const {
  return Refine(slices_, other.slices_, [](const PolygonSet* a, const PolygonSet* b) -> std::optional<PolygonSet> {
    if (a && b) return a->Union(*b);
    return a ? *a : *b;
  });
}

SlicedRegion SlicedRegion::Intersection(const SlicedRegion& other) const {
  return Refine(slices_, other.slices_, [](const PolygonSet* a, const PolygonSet* b) -> std::optional<PolygonSet> {
    if (a && b) return a->Intersection(*b);
    return std::nullopt;
  });
}

SlicedRegion SlicedRegion::Difference(const SlicedRegion& other) const {
  return Refine(slices_, other.slices_, [](const PolygonSet* a, const PolygonSet* b) -> std::optional<PolygonSet> {
    if (!a) return std::nullopt;
    return b ? a->Difference(*b) : *a;
  });
}

namespace {

/// Slice ends closer than this (rad) are the same orientation in Contains: a frame change adds
/// its rotation to every slice end, so slicings that share their ends in exact arithmetic can be
/// a few ulps apart after one (a slice then seems to reach 1e-16 rad into its neighbour's). A
/// footprint turned by 1e-12 rad moves by under 1e-12 m, far below every bound's tolerance.
constexpr double kSameOrientation = 1e-12;

}  // namespace

bool SlicedRegion::Contains(const SlicedRegion& other) const {
  for (const Slice& s : other.slices_) {
    double covered_to = s.theta.lo;  // [s.lo, covered_to] is covered so far
    for (const Slice& t : slices_) {
      const double overlap = std::min(t.theta.hi, s.theta.hi) - std::max(t.theta.lo, s.theta.lo);
      if (overlap <= kSameOrientation && s.theta.Width() > kSameOrientation) continue;  // touching ends only
      if (!t.theta.Overlaps(s.theta)) continue;
      if (t.theta.lo > covered_to + kSameOrientation) return false;  // a gap in theta
      if (!t.xy.Contains(s.xy)) return false;
      covered_to = std::max(covered_to, t.theta.hi);
    }
    if (covered_to + kSameOrientation < s.theta.hi) return false;
  }
  return true;
}

bool SlicedRegion::ContainsPose(double x, double y, double theta) const {
  const double t = geometry::WrapAngle(theta);
  for (const Slice& s : slices_) {
    if (s.theta.Contains(t) && s.xy.ContainsPoint({x, y})) return true;
  }
  // -pi and pi are the same orientation.
  if (t == -M_PI || t == M_PI) {
    for (const Slice& s : slices_) {
      if (s.theta.Contains(-t) && s.xy.ContainsPoint({x, y})) return true;
    }
  }
  return false;
}

double SlicedRegion::Measure() const {
  double m = 0;
  for (const Slice& s : slices_) m += s.xy.Area() * s.theta.Width();
  return m;
}

PolygonSet SlicedRegion::Projection() const {
  std::vector<PolygonSet> all;
  for (const Slice& s : slices_) all.push_back(s.xy);
  return PolygonSet::UnionOf(all);
}

SlicedRegion SlicedRegion::Translated(const Vec2& offset) const {
  std::vector<Slice> out;
  for (const Slice& s : slices_) out.push_back({s.theta, s.xy.Translated(offset)});
  return SlicedRegion(std::move(out));
}

std::vector<ThetaInterval> UniformSlicing(int slices, bool rotationally_symmetric) {
  PUSHGRASP_REQUIRE(slices >= 1, "UniformSlicing: slices must be >= 1, got " + std::to_string(slices));
  if (rotationally_symmetric) return {{-M_PI, M_PI}};
  std::vector<ThetaInterval> slicing;
  for (int i = 0; i < slices; ++i) {
    const double lo = -M_PI + 2 * M_PI * i / slices;
    const double hi = i + 1 == slices ? M_PI : -M_PI + 2 * M_PI * (i + 1) / slices;
    slicing.push_back({lo, hi});
  }
  return slicing;
}

std::vector<ThetaInterval> WrapToCircle(double lo, double hi) {
  PUSHGRASP_REQUIRE(lo < hi, "WrapToCircle: need lo < hi, got " + Format({lo, hi}));
  if (hi - lo >= 2 * M_PI) return {{-M_PI, M_PI}};
  const double turns = std::floor((lo + M_PI) / (2 * M_PI));
  lo -= turns * 2 * M_PI;
  hi -= turns * 2 * M_PI;
  lo = std::max(lo, -M_PI);  // rounding can leave lo a hair below -pi
  if (hi <= M_PI) return {{lo, hi}};
  std::vector<ThetaInterval> out;
  if (lo < M_PI) out.push_back({lo, M_PI});
  out.push_back({-M_PI, std::min(hi - 2 * M_PI, M_PI)});
  return out;
}

SlicedRegion SlicedRegion::ChangedFrame(const geometry::RigidTransform2& X_BA) const {
  const double shift = X_BA.Angle();
  std::vector<Slice> out;
  for (const Slice& s : slices_) {
    PolygonSet xy = s.xy.Transformed(X_BA);
    if (s.theta.IsFullCircle()) {
      out.push_back({s.theta, std::move(xy)});
      continue;
    }
    for (const ThetaInterval& t : WrapToCircle(s.theta.lo + shift, s.theta.hi + shift)) out.push_back({t, xy});
  }
  // Endpoints that were shared (including the two sides of the seam at +-pi) can come out a few
  // ulps apart after the shift and the re-wrap.
  return SlicedRegion(WithSharedEndpoints(std::move(out)));
}

std::vector<Slice> WithSharedEndpoints(std::vector<Slice> slices) {
  std::sort(slices.begin(), slices.end(), [](const Slice& x, const Slice& y) { return x.theta.lo < y.theta.lo; });
  for (std::size_t i = 0; i + 1 < slices.size(); ++i) {
    if (std::abs(slices[i].theta.hi - slices[i + 1].theta.lo) <= kEndpointSnap) {
      slices[i].theta.hi = slices[i + 1].theta.lo;
    }
  }
  return slices;
}

std::vector<PolygonSet> SweptFootprintPiecesOuter(const PolygonSet& footprint, const ThetaInterval& interval,
                                                  bool rotationally_symmetric, double tolerance) {
  if (rotationally_symmetric) return {footprint};
  return geometry::RotationSweepPiecesOuter(footprint, interval.lo - kThetaSlack, interval.hi + kThetaSlack,
                                            tolerance);
}

SlicedRegion SlicedRegion::SweptFootprintSumOuter(const PolygonSet& footprint, bool rotationally_symmetric,
                                                  double tolerance) const {
  std::vector<Slice> out;
  for (const Slice& s : slices_) {
    std::vector<PolygonSet> sums;
    for (const PolygonSet& piece : SweptFootprintPiecesOuter(footprint, s.theta, rotationally_symmetric, tolerance)) {
      sums.push_back(s.xy.MinkowskiSum(piece));
    }
    out.push_back({s.theta, PolygonSet::UnionOf(sums)});
  }
  return SlicedRegion(std::move(out));
}

void SlicedRegion::CheckInvariants() const {
  CheckSorted(slices_, true);
  for (std::size_t i = 0; i < slices_.size(); ++i) {
    if (slices_[i].xy.IsEmpty()) throw std::logic_error("SlicedRegion: slice " + std::to_string(i) + " is empty");
    slices_[i].xy.CheckInvariants();
  }
}

}  // namespace pushgrasp::regions
