#include "geometry/exact_predicates.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace pushgrasp::geometry {
namespace {

// ---------------------------------------------------------------------------------------------
// Exact arithmetic (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", 1997): error-free transformations and nonoverlapping expansions.

constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1: the unit roundoff
constexpr double kOrient3dErrorBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
constexpr double kOrient2dErrorBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;

/// x + y == a + b exactly, x = fl(a + b).
inline void TwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  y = (a - a_virtual) + (b - b_virtual);
}

/// x + y == a - b exactly, x = fl(a - b).
inline void TwoDiff(double a, double b, double& x, double& y) {
  x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  y = (a - a_virtual) + (b_virtual - b);
}

/// x + y == a * b exactly (barring underflow), x = fl(a * b). std::fma is exact by definition,
/// whatever the compiler's contraction settings.
inline void TwoProduct(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

/// A nonoverlapping expansion: components in increasing magnitude, zeros eliminated, whose exact
/// sum is the represented value; its sign is the sign of the largest component.
template <int kCapacity>
class Expansion {
 public:
  /// Adds b exactly (Shewchuk's GROW-EXPANSION with zero elimination, in place).
  void Add(double b) {
    if (b == 0.0) return;
    double q = b;
    int h = 0;
    for (int i = 0; i < size_; ++i) {
      double sum, error;
      TwoSum(q, e_[static_cast<std::size_t>(i)], sum, error);
      q = sum;
      if (error != 0.0) e_[static_cast<std::size_t>(h++)] = error;
    }
    if (q != 0.0 || h == 0) e_[static_cast<std::size_t>(h++)] = q;
    size_ = h;
  }

  /// Adds sign * x * y * z exactly: four doubles.
  void AddProduct(int sign, double x, double y, double z) {
    if (x == 0.0 || y == 0.0 || z == 0.0) return;
    double p1, p0, a1, a0, b1, b0;
    TwoProduct(x, y, p1, p0);
    TwoProduct(p1, z, a1, a0);
    TwoProduct(p0, z, b1, b0);
    const double s = sign;
    Add(s * b0);
    Add(s * b1);
    Add(s * a0);
    Add(s * a1);
  }

  /// Adds sign * x * y exactly: two doubles.
  void AddProduct(int sign, double x, double y) {
    if (x == 0.0 || y == 0.0) return;
    double p1, p0;
    TwoProduct(x, y, p1, p0);
    const double s = sign;
    Add(s * p0);
    Add(s * p1);
  }

  int Sign() const {
    if (size_ == 0) return 0;
    const double top = e_[static_cast<std::size_t>(size_ - 1)];
    return top > 0.0 ? 1 : (top < 0.0 ? -1 : 0);
  }

 private:
  std::array<double, kCapacity> e_{};
  int size_ = 0;
};

/// An exact difference a - b as two doubles (hi + lo).
struct Diff {
  double part[2];
  Diff(double a, double b) { TwoDiff(a, b, part[1], part[0]); }
};

/// Adds sign * x * y * z for two-component x, y, z (8 triple products).
template <class E>
void AddProduct3(E& e, int sign, const Diff& x, const Diff& y, const Diff& z) {
  for (const double xi : x.part) {
    for (const double yj : y.part) {
      for (const double zk : z.part) e.AddProduct(sign, xi, yj, zk);
    }
  }
}

/// Shewchuk's orient3d determinant det[a - d; b - d; c - d], exactly; positive when d lies on the
/// negative side of the counter-clockwise triangle (a, b, c).
int ShewchukOrient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Diff adx(a.x(), d.x()), ady(a.y(), d.y()), adz(a.z(), d.z());
  const Diff bdx(b.x(), d.x()), bdy(b.y(), d.y()), bdz(b.z(), d.z());
  const Diff cdx(c.x(), d.x()), cdy(c.y(), d.y()), cdz(c.z(), d.z());
  Expansion<6 * 8 * 4 + 4> e;
  AddProduct3(e, +1, adz, bdx, cdy);
  AddProduct3(e, -1, adz, cdx, bdy);
  AddProduct3(e, +1, bdz, cdx, ady);
  AddProduct3(e, -1, bdz, adx, cdy);
  AddProduct3(e, +1, cdz, adx, bdy);
  AddProduct3(e, -1, cdz, bdx, ady);
  return e.Sign();
}

int Orient2dExact(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Diff acx(a.x(), c.x()), acy(a.y(), c.y()), bcx(b.x(), c.x()), bcy(b.y(), c.y());
  Expansion<2 * 4 * 2 + 4> e;
  for (const double x : acx.part) {
    for (const double y : bcy.part) e.AddProduct(+1, x, y);
  }
  for (const double x : acy.part) {
    for (const double y : bcx.part) e.AddProduct(-1, x, y);
  }
  return e.Sign();
}

}  // namespace

int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();
  const double adz = a.z() - d.z(), bdz = b.z() - d.z(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  const double bound = kOrient3dErrorBound * permanent;
  // Shewchuk's determinant has the opposite sign of ours.
  if (det > bound) return -1;
  if (-det > bound) return 1;
  // Every product is zero, and a rounded difference is zero only if it is exactly zero.
  if (permanent == 0.0) return 0;
  return -ShewchukOrient3dExact(a, b, c, d);
}

int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  // Opposite signs (or a zero) cannot cancel: the rounded sign is right.
  if ((left > 0.0 && right <= 0.0) || (left < 0.0 && right >= 0.0) || (left == 0.0 && right == 0.0)) {
    return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
  }
  const double bound = kOrient2dErrorBound * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return Orient2dExact(a, b, c);
}

}  // namespace pushgrasp::geometry
