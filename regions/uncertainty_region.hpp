#pragma once
/// Uncertainty regions U(o): where an object may be, given a Gaussian pose estimate.
///
/// Definition (our reading of the paper's "poses with probability larger than epsilon"): U is
/// the Mahalanobis ellipsoid of the estimate that holds probability mass 1 - epsilon,
///   U = { q : (dx/sx)^2 + (dy/sy)^2 + (dtheta/st)^2 <= k^2 },  P(chi2_dof <= k^2) = 1 - epsilon,
/// with dof = 3 for objects whose orientation matters and dof = 2 for rotationally symmetric
/// ones (their orientation is irrelevant, so U is the ellipse in (x, y) at every theta). The
/// sigmas are along the world axes; dtheta is the wrapped angle difference.

#include "regions/mechanics/object_shape.hpp"
#include "regions/pose_region.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;

/// A Gaussian pose estimate in the world frame (metres, radians).
struct PoseGaussian {
  double x = 0, y = 0, theta = 0;
  double sigma_x = 0, sigma_y = 0, sigma_theta = 0;
};

struct UncertaintyOptions {
  double epsilon = 0.01;  ///< probability mass left outside U
  int slices = 16;        ///< theta slices for objects whose orientation matters
  int polygon_sides = 32; ///< sides of the circumscribed polygon of each ellipse cross-section
};

/// k such that P(chi-square with `dof` degrees of freedom <= k^2) = 1 - epsilon. dof in {1, 2, 3},
/// 0 < epsilon < 1. Accurate to ~1e-14 relative.
double MahalanobisRadius(double epsilon, int dof);

/// Outer bound on U: for rotationally symmetric shapes one full-circle slice holding the
/// circumscribed polygon of the (x, y) ellipse; otherwise `slices` equal slices over
/// theta +- k sigma_theta, each holding the circumscribed polygon of the largest cross-section
/// over the slice (widened by kThetaSlack), semi-axes rounded up. sigma_theta = 0 gives one
/// slice of width 2e-9 around theta. Throws std::invalid_argument for negative or non-finite
/// sigmas, sigma_x or sigma_y of 0, or bad options.
OuterRegion<frames::World> UncertaintyRegionOuter(const ObjectShape& shape, const PoseGaussian& estimate,
                                                  const UncertaintyOptions& options = {});

/// The true membership test of U (the ellipsoid itself), for tests and sampling.
bool InUncertaintyEllipsoid(const ObjectShape& shape, const PoseGaussian& estimate, const UncertaintyOptions& options,
                            double x, double y, double theta);

}  // namespace pushgrasp::regions
