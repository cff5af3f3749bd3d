#pragma once
/// Exact planar rotations with rational sine and cosine.
///
/// A rotation by an arbitrary angle has irrational sine and cosine, so it cannot be applied
/// exactly. We use *rational rotations* instead: a whole number of quarter turns (exact) composed
/// with the rotation whose half-angle tangent is a dyadic rational t = n / 2^kTangentBits, i.e.
///   cos = (1 - t^2) / (1 + t^2),  sin = 2t / (1 + t^2),
/// which lie exactly on the unit circle. Applying one to exact coordinates is exact (an isometry),
/// and the inverse is exact. The price is that the angle differs from the one asked for by at most
/// kAngleError; callers choose the direction of that error (Nearest, AtMost, AtLeast) so that
/// covering constructions stay conservative.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pushgrasp::geometry {

class Rotation2 {
 public:
  /// Bits of the dyadic half-angle tangent. The angle grid spacing is about 2^-(kTangentBits-1).
  static constexpr int kTangentBits = 32;
  /// Upper bound on |Angle() - requested angle| for Nearest(), and on the one-sided error of
  /// AtMost()/AtLeast() (radians). Two grid steps plus the error of double tan/atan.
  static constexpr double kAngleError = 1e-9;
  /// Largest |angle| accepted (beyond it the reduction to quarter turns loses the error bound).
  static constexpr double kMaxAngle = 1e6;

  /// The identity.
  Rotation2() = default;

  /// The rational rotation nearest to `angle` (error <= kAngleError/2).
  static Rotation2 Nearest(double angle) { return FromAngle(angle, Rounding::kNearest); }
  /// A rational rotation with Angle() in [angle - kAngleError, angle] (never more than asked).
  static Rotation2 AtMost(double angle) { return FromAngle(angle, Rounding::kDown); }
  /// A rational rotation with Angle() in [angle, angle + kAngleError] (never less than asked).
  static Rotation2 AtLeast(double angle) { return FromAngle(angle, Rounding::kUp); }
  /// Exactly `quarter_turns` * pi/2.
  static Rotation2 QuarterTurns(int quarter_turns) { return Rotation2(quarter_turns, 0); }

  /// The exact inverse.
  Rotation2 Inverse() const { return Rotation2(-quarter_turns_, -tangent_numerator_); }

  /// The angle of this exact rotation in radians, in (-pi, pi] up to double rounding (~4e-16).
  double Angle() const {
    double a = quarter_turns_ * (M_PI / 2) + 2.0 * std::atan(Tangent());
    return std::remainder(a, 2 * M_PI);
  }

  /// Whole quarter turns (taken modulo 4).
  int quarter_turns() const { return ((quarter_turns_ % 4) + 4) % 4; }
  /// The numerator n of t = n / 2^kTangentBits, |t| <= tan(pi/8).
  std::int64_t tangent_numerator() const { return tangent_numerator_; }
  /// t as a double (exact: |n| < 2^31 and the denominator is a power of two).
  double Tangent() const { return std::ldexp(static_cast<double>(tangent_numerator_), -kTangentBits); }

  /// Approximate cosine and sine as doubles (for drawing and sampling, not for exact geometry).
  double CosApprox() const { return std::cos(Angle()); }
  double SinApprox() const { return std::sin(Angle()); }

  friend bool operator==(const Rotation2&, const Rotation2&) = default;

 private:
  enum class Rounding { kNearest, kDown, kUp };

  Rotation2(int quarter_turns, std::int64_t tangent_numerator)
      : quarter_turns_(quarter_turns), tangent_numerator_(tangent_numerator) {}

  static Rotation2 FromAngle(double angle, Rounding rounding) {
    if (!(std::abs(angle) <= kMaxAngle)) {
      throw std::invalid_argument("Rotation2: angle must be finite with |angle| <= 1e6 rad, got " +
                                  std::to_string(angle));
    }
    const double quarters = std::round(angle / (M_PI / 2));
    const double rest = angle - quarters * (M_PI / 2);  // in [-pi/4, pi/4] up to rounding
    const double scaled = std::ldexp(std::tan(rest / 2), kTangentBits);
    double n = std::round(scaled);
    // One extra grid step absorbs the rounding of tan(), the reduction and atan() in Angle().
    if (rounding == Rounding::kDown) n = std::floor(scaled) - 1;
    if (rounding == Rounding::kUp) n = std::ceil(scaled) + 1;
    return Rotation2(static_cast<int>(quarters), static_cast<std::int64_t>(n));
  }

  int quarter_turns_ = 0;
  std::int64_t tangent_numerator_ = 0;
};

}  // namespace pushgrasp::geometry
