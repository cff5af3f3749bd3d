#pragma once
/// Exact push-grasp capture of a disk (cylinder footprint, COF at its centre) by the hand profile,
/// from the closed form of MECHANICS.md sections 4 and 6.
///
/// Push (hand) frame: palm on y = 0, fingers at x = +-a/2, the hand moving along +y; (x, y) is
/// the disk centre. With rho = R + finger_radius, h = a/2 and L = finger_length - finger_radius
/// (the fingertip circle's centre height), a disk starting in front of the hand at lateral
/// offset x is, by band (and mirrored for x < 0):
///  - |x| <= h - rho: it passes between the fingers and is captured when it touches the palm
///    (first contact at y = R, no further travel: d* = 0);
///  - h - rho < |x| < h: it first touches a fingertip on the inner side at contact angle
///    alpha0 = asin((h - |x|) / rho), slides round the fingertip (DiskPush::TravelToSlideOff,
///    at the slowest admissible sliding: mu_hi and c_hi), then travels L - R to the palm;
///  - otherwise (head-on at |x| = h, outer side, or outside the fingers): never captured.
/// Translation invariance gives the required travel D(x, y) = y - y_contact(x) + d*(x), and
/// C(a, d) = { D <= d, y >= y_contact(x) }.
///
/// In the contact-angle parametrisation the capture region's upper boundary is the fingertip
/// arc raised by H(alpha) = d - d*(alpha); as a function of x it is concave everywhere except on
/// the sticking branch with tan(alpha) > 1/sqrt(k) (only when mu_hi > sqrt(k)), where it is
/// convex. InnerPolygon uses chords on the concave stretches, tangent lines on the convex one
/// and tangent lines below the fingertip arc, so the polygon lies inside the exact region. The
/// fingertip band is cut at the contact angle tolerance / (4 rho): d* diverges as alpha -> 0, so
/// long pushes reach angles where the top is too steep to place vertices on (alpha ~ 1e-8 at
/// d = 1.7 m); the poses beyond the cut lie within a quarter of the tolerance of those kept.

#include <optional>

#include "geometry/polygon_set.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/pushing_model.hpp"

namespace pushgrasp::regions {

using mechanics::DiskPush;
using mechanics::HandGeometry;

class DiskCapture {
 public:
  /// A disk of radius R pushed by `hand` at `aperture`, with the slowest admissible sliding:
  /// pusher friction mu_hi and limit-surface constant c_hi (MECHANICS.md section 4: sliding is
  /// slowest for the largest mu and c, so the region is inside the true one for all smaller
  /// values). Throws std::invalid_argument for a bad radius, mu_hi < 0, c_hi outside (0, R]
  /// (no pressure distribution on the disk has c > R), an aperture the disk cannot pass
  /// (a/2 - finger_radius < R) or fingers too short for it (finger_length - finger_radius < R).
  DiskCapture(double radius, const HandGeometry& hand, double aperture, double mu_hi, double c_hi);

  double radius() const { return radius_; }
  double aperture() const { return 2 * half_aperture_; }
  /// The largest |x| of a centre that slides past the fingertip into the hand: a/2 (exclusive).
  double HalfWidth() const { return half_aperture_; }
  /// Largest |x| of a centre that passes between the fingers: a/2 - finger_radius - R.
  double GapHalfWidth() const { return half_aperture_ - rho_; }

  /// y of the centre when the disk first touches the hand coming from far in front (+infinity
  /// outside the hand's lateral extent: such a disk is never touched by palm or fingers).
  double FirstContactY(double x) const;
  /// d*(x): push travel after first contact until capture; +infinity if never captured.
  double TravelAfterContact(double x) const;
  /// D(x, y): total push travel to capture a disk starting at (x, y); +infinity if never
  /// captured or if the start penetrates the hand (y < FirstContactY(x)).
  double RequiredTravel(double x, double y) const;

  struct InnerPolygonResult {
    geometry::PolygonSet polygon;  ///< inside C(a, d); empty if d <= 2e-9 m
    /// Every point of C(a, d) lies within this of the polygon (+infinity when it is empty).
    double certified_gap = 0;
    int pieces = 0;                ///< vertices of each fingertip band's bottom chain
  };
  /// Inner polygon of C(a, d) (positions of the centre), refined until the certified gap is at
  /// most `tolerance` (> 0; values below max(1e-6, 4e-5 rho) m are raised to it, rho = R +
  /// finger_radius). The cost stops growing with d at the band's cut: at 0.1 mm, about 400
  /// vertices for d = 0.15 m and at most about 2,000 (1 m or more), under 20 ms.
  InnerPolygonResult InnerPolygon(double distance, double tolerance) const;

 private:
  double Alpha(double x) const;           // contact angle on the inner side, |x| in band B
  double TravelAfterContactAt(double alpha) const;  // d*(alpha) in band B
  double SlideRateAt(double alpha) const;  // d alpha / ds at alpha (> 0 on (0, pi/2])

  double radius_, half_aperture_, tip_y_, rho_, palm_half_width_;
  DiskPush push_;
};

}  // namespace pushgrasp::regions
