#pragma once
// rapidcheck generators of planar sets for property tests. Coordinates are multiples of 2^-10
// (exact in binary) so that exact equalities are meaningful and cases replay bit for bit.

#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "geometry/polygon_set.hpp"

namespace pushgrasp::geometry {
/// Lets rapidcheck print failing cases ready to paste into a regression test.
inline void showValue(const PolygonSet& s, std::ostream& os) { os << s.Describe(); }
}  // namespace pushgrasp::geometry

namespace pushgrasp::testing {

using geometry::PolygonSet;
using geometry::Ring2d;
using geometry::Vec2;

/// A dyadic coordinate in [-range, range].
inline rc::Gen<double> GenCoordinate(double range = 1.0) {
  const int steps = static_cast<int>(range * 1024);
  return rc::gen::map(rc::gen::inRange(-steps, steps + 1), [](int v) { return std::ldexp(v, -10); });
}

inline rc::Gen<Vec2> GenPoint(double range = 1.0) {
  return rc::gen::apply([](double x, double y) { return Vec2(x, y); }, GenCoordinate(range), GenCoordinate(range));
}

/// A convex polygon: the hull of a random triangle (side >= range/64, so the area is never zero,
/// even when rapidcheck's size is 0) and 0..9 further random points.
inline rc::Gen<PolygonSet> GenConvexPolygon(double range = 1.0) {
  return rc::gen::exec([range] {
    const Vec2 corner = *GenPoint(range);
    // Side in [range/64, range/8], snapped to the 2^-10 grid so every vertex stays dyadic.
    const double size = std::max(0x1p-10, std::ldexp(std::round(range * *rc::gen::inRange(32, 257) / 2048 * 1024), -10));
    std::vector<Vec2> points{corner, corner + Vec2(size, 0), corner + Vec2(0, size)};
    const int extra = *rc::gen::inRange(0, 10);
    for (int i = 0; i < extra; ++i) points.push_back(*GenPoint(range));
    return PolygonSet::ConvexHullOf(points);
  });
}

/// Star-shaped (hence simple) polygon about `centre` with 3..10 vertices at strictly increasing
/// angles; also returns the triangles of its fan from the centre (a convex decomposition).
struct StarPolygon {
  Ring2d ring;
  Vec2 centre;
  PolygonSet set;
  std::vector<PolygonSet> fan;  ///< triangles (centre, p_i, p_{i+1}), union = set
};

/// Splits 64 angle steps into n gaps, each in [1, 31] (so every fan triangle spans < pi).
inline std::vector<int> AngleGaps(const std::vector<int>& weights) {
  const int n = static_cast<int>(weights.size());
  int total_weight = 0;
  for (int w : weights) total_weight += w;
  std::vector<int> gaps;
  int used = 0;
  for (int w : weights) {
    gaps.push_back(std::min(31, 1 + (64 - n) * w / total_weight));
    used += gaps.back();
  }
  for (int i = 0; used < 64; i = (i + 1) % n) {  // hand out the remainder, keeping gaps <= 31
    if (gaps[i] < 31) {
      ++gaps[i];
      ++used;
    }
  }
  return gaps;
}

inline rc::Gen<StarPolygon> GenStarPolygon(double range = 1.0) {
  return rc::gen::exec([range] {
    StarPolygon star;
    star.centre = *GenPoint(range / 2);
    const int n = *rc::gen::inRange(3, 11);
    std::vector<int> weights;
    for (int i = 0; i < n; ++i) weights.push_back(*rc::gen::inRange(1, 100));
    int step = *rc::gen::inRange(0, 64);
    auto snap = [](double v) { return std::ldexp(std::round(std::ldexp(v, 12)), -12); };
    for (int gap : AngleGaps(weights)) {
      // Radii >= range/16 with angles >= 2 pi/64 apart keep the snapped fan triangles positive.
      const double radius = std::ldexp(*rc::gen::inRange(128, 1025), -10) * range / 2;
      const double angle = 2 * M_PI * step / 64;
      star.ring.push_back(star.centre + Vec2(snap(radius * std::cos(angle)), snap(radius * std::sin(angle))));
      step += gap;
    }
    for (std::size_t i = 0; i < star.ring.size(); ++i) {
      star.fan.push_back(PolygonSet::FromRing({star.centre, star.ring[i], star.ring[(i + 1) % star.ring.size()]}));
    }
    star.set = PolygonSet::FromRing(star.ring);
    return star;
  });
}

/// A general polygon set: the union of 1..3 star polygons (may have holes, several components).
inline rc::Gen<PolygonSet> GenPolygonSet(double range = 1.0) {
  return rc::gen::exec([range] {
    const int k = *rc::gen::inRange(1, 4);
    std::vector<PolygonSet> sets;
    for (int i = 0; i < k; ++i) sets.push_back((*GenStarPolygon(range)).set);
    return PolygonSet::UnionOf(sets);
  });
}

}  // namespace pushgrasp::testing
