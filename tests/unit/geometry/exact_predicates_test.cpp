// The exact orientation predicates against 128-bit integer determinants, on nearly coplanar and
// nearly collinear points where double arithmetic alone gets the sign wrong.

#include "geometry/exact_predicates.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace pushgrasp::geometry {
namespace {

using Eigen::Vector2d;

TEST(Orient3d, SignFollowsTheRightHandRule) {
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  EXPECT_EQ(Orient3d(o, x, y, Vec3(0, 0, 1)), 1);
  EXPECT_EQ(Orient3d(o, x, y, Vec3(0, 0, -1)), -1);
  EXPECT_EQ(Orient3d(o, x, y, Vec3(5, -3, 0)), 0);
  EXPECT_EQ(Orient2d(Vector2d(0, 0), Vector2d(1, 0), Vector2d(0, 1)), 1);
  EXPECT_EQ(Orient2d(Vector2d(0, 0), Vector2d(0, 1), Vector2d(1, 0)), -1);
  EXPECT_EQ(Orient2d(Vector2d(0, 0), Vector2d(1, 1), Vector2d(3, 3)), 0);
}

/// 128-bit integers for exact reference determinants (a GCC/Clang extension).
__extension__ typedef __int128 Int128;

/// Exact determinant of integer points in 128-bit arithmetic.
int ExactSign3(const std::array<std::int64_t, 12>& c) {
  using I = Int128;
  const I bx = c[3] - c[0], by = c[4] - c[1], bz = c[5] - c[2];
  const I cx = c[6] - c[0], cy = c[7] - c[1], cz = c[8] - c[2];
  const I dx = c[9] - c[0], dy = c[10] - c[1], dz = c[11] - c[2];
  const I det = (by * cz - bz * cy) * dx + (bz * cx - bx * cz) * dy + (bx * cy - by * cx) * dz;
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

TEST(Orient3d, ExactOnNearlyCoplanarPointsWhereDoublesFail) {
  // Integer coordinates (exact in doubles) whose products overflow 53 bits, so the floating-point
  // determinant is rounded: points on a common plane, then nudged by one unit.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> big(-(std::int64_t{1} << 36), std::int64_t{1} << 36);
  std::uniform_int_distribution<int> coefficient(-3, 3), nudge(-1, 1);
  int zeros = 0, nonzeros = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::array<std::int64_t, 12> c{};
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      c[k] = big(rng);
      c[3 + k] = c[k] + big(rng);
      c[6 + k] = c[k] + big(rng);
    }
    // d = a + s (b - a) + t (c - a) with small integers s, t: exactly coplanar, then nudged.
    const int s = coefficient(rng), t = coefficient(rng);
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      c[9 + k] = c[k] + s * (c[3 + k] - c[k]) + t * (c[6 + k] - c[k]) + nudge(rng);
    }
    const auto p = [&](int i) {
      const auto k = static_cast<std::size_t>(3 * i);
      // Scaling by 2^-30 is exact and keeps the sign.
      return Vec3(std::ldexp(static_cast<double>(c[k]), -30), std::ldexp(static_cast<double>(c[k + 1]), -30),
                  std::ldexp(static_cast<double>(c[k + 2]), -30));
    };
    const int expected = ExactSign3(c);
    ASSERT_EQ(Orient3d(p(0), p(1), p(2), p(3)), expected) << "trial " << trial;
    ASSERT_EQ(Orient3d(p(1), p(2), p(0), p(3)), expected) << "trial " << trial;
    ASSERT_EQ(Orient3d(p(1), p(0), p(2), p(3)), -expected) << "trial " << trial;
    (expected == 0 ? zeros : nonzeros)++;
  }
  EXPECT_GT(zeros, 500);  // all three nudges zero: 1 in 27
  EXPECT_GT(nonzeros, 10000);
}

TEST(Orient3d, ExactWhenCoordinateDifferencesAreNotRepresentable) {
  // Points on the plane z = x with coordinates of mixed magnitudes (full mantissas), so that even
  // the differences are rounded: the determinant is exactly zero; lifting d by one ulp gives the
  // sign of the triangle's xy orientation.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> exponent(-3, 3), unit(-1, 1);
  const auto coordinate = [&] { return unit(rng) * std::pow(10.0, exponent(rng)); };
  for (int trial = 0; trial < 5000; ++trial) {
    std::array<Vec3, 4> p;
    for (Vec3& v : p) {
      const double x = coordinate();
      v = Vec3(x, coordinate(), x);
    }
    ASSERT_EQ(Orient3d(p[0], p[1], p[2], p[3]), 0) << "trial " << trial;
    const int xy = Orient2d(Vector2d(p[0].x(), p[0].y()), Vector2d(p[1].x(), p[1].y()), Vector2d(p[2].x(), p[2].y()));
    const Vec3 up(p[3].x(), p[3].y(), std::nextafter(p[3].z(), 1e300));
    const Vec3 down(p[3].x(), p[3].y(), std::nextafter(p[3].z(), -1e300));
    ASSERT_EQ(Orient3d(p[0], p[1], p[2], up), xy) << "trial " << trial;
    ASSERT_EQ(Orient3d(p[0], p[1], p[2], down), -xy) << "trial " << trial;
  }
}

TEST(Orient2d, ExactOnNearlyCollinearPoints) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int64_t> big(-(std::int64_t{1} << 50), std::int64_t{1} << 50);
  std::uniform_int_distribution<std::int64_t> difference(-(std::int64_t{1} << 40), std::int64_t{1} << 40);
  std::uniform_int_distribution<int> coefficient(-7, 7), nudge(-1, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::int64_t ax = big(rng), ay = big(rng), ux = difference(rng), uy = difference(rng), s = coefficient(rng);
    const std::int64_t bx = ax + ux, by = ay + uy, cx = ax + s * ux + nudge(rng), cy = ay + s * uy + nudge(rng);
    using I = Int128;
    const I det = I(bx - ax) * I(cy - ay) - I(by - ay) * I(cx - ax);
    const int expected = det > 0 ? 1 : (det < 0 ? -1 : 0);
    const auto d = [](std::int64_t v) { return static_cast<double>(v); };
    ASSERT_EQ(Orient2d(Vector2d(d(ax), d(ay)), Vector2d(d(bx), d(by)), Vector2d(d(cx), d(cy))), expected)
        << "trial " << trial;
  }
}

}  // namespace
}  // namespace pushgrasp::geometry
