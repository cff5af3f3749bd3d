#include "regions/uncertainty_region.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;

namespace {

double ChiSquareCdf(double x, int dof) {
  switch (dof) {
    case 1: return std::erf(std::sqrt(x / 2));
    case 2: return 1 - std::exp(-x / 2);
    default: return std::erf(std::sqrt(x / 2)) - std::sqrt(2 * x / M_PI) * std::exp(-x / 2);
  }
}

int Dof(const ObjectShape& shape) { return shape.IsRotationallySymmetric() ? 2 : 3; }

void Validate(const PoseGaussian& e, const UncertaintyOptions& o) {
  std::ostringstream problem;
  for (double v : {e.x, e.y, e.theta}) {
    if (!std::isfinite(v)) problem << "pose estimate has a non-finite value; ";
  }
  if (!(e.sigma_x > 0 && std::isfinite(e.sigma_x))) problem << "sigma_x must be finite and > 0, got " << e.sigma_x << "; ";
  if (!(e.sigma_y > 0 && std::isfinite(e.sigma_y))) problem << "sigma_y must be finite and > 0, got " << e.sigma_y << "; ";
  if (!(e.sigma_theta >= 0 && std::isfinite(e.sigma_theta))) problem << "sigma_theta must be finite and >= 0, got " << e.sigma_theta << "; ";
  if (!(o.epsilon > 0 && o.epsilon < 1)) problem << "epsilon must be in (0, 1), got " << o.epsilon << "; ";
  if (o.slices < 1) problem << "slices must be >= 1, got " << o.slices << "; ";
  if (o.polygon_sides < 3) problem << "polygon_sides must be >= 3, got " << o.polygon_sides << "; ";
  PUSHGRASP_REQUIRE(problem.str().empty(), "UncertaintyRegionOuter: " + problem.str());
}

/// Rounds a length up by a relative 1e-12: covers the rounding in k * sigma * scale.
double RoundUp(double v) { return v * (1 + 1e-12); }

}  // namespace

double MahalanobisRadius(double epsilon, int dof) {
  PUSHGRASP_REQUIRE(epsilon > 0 && epsilon < 1 && dof >= 1 && dof <= 3,
                    "MahalanobisRadius: need 0 < epsilon < 1 and dof in {1,2,3}, got epsilon=" +
                        std::to_string(epsilon) + " dof=" + std::to_string(dof));
  if (dof == 2) return std::sqrt(-2 * std::log(epsilon));
  double lo = 0, hi = 400;  // chi2 quantiles for epsilon >= 1e-80 lie below 400
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = (lo + hi) / 2;
    (ChiSquareCdf(mid, dof) < 1 - epsilon ? lo : hi) = mid;
  }
  return std::sqrt(hi);
}

OuterRegion<frames::World> UncertaintyRegionOuter(const ObjectShape& shape, const PoseGaussian& e,
                                                  const UncertaintyOptions& o) {
  Validate(e, o);
  const double k = MahalanobisRadius(o.epsilon, Dof(shape));
  const geometry::Vec2 centre(e.x, e.y);
  auto cross_section = [&](double scale) {
    return PolygonSet::Ellipse(centre, RoundUp(k * e.sigma_x * scale), RoundUp(k * e.sigma_y * scale),
                               o.polygon_sides, Bound::kOuter);
  };
  if (shape.IsRotationallySymmetric()) return OuterRegion<frames::World>(SlicedRegion::FullCircle(cross_section(1.0)));

  const double half_width = e.sigma_theta > 0 ? std::min(k * e.sigma_theta, M_PI) : 1e-9;
  const int count = e.sigma_theta > 0 ? o.slices : 1;  // a known orientation needs one slice
  // Cuts are computed once each, so neighbouring slices share bit-identical endpoints.
  std::vector<double> cuts;
  for (int i = 0; i <= count; ++i) cuts.push_back(i == count ? half_width : -half_width + 2 * half_width * i / count);
  std::vector<Slice> slices;
  for (int i = 0; i < count; ++i) {
    // Slice i covers dtheta in [a, b]; its largest cross-section is at the dtheta nearest 0.
    const double a = cuts[i], b = cuts[i + 1];
    const double nearest = (a - kThetaSlack <= 0 && 0 <= b + kThetaSlack)
                               ? 0.0
                               : std::min(std::abs(a), std::abs(b)) - kThetaSlack;
    const double ratio = e.sigma_theta > 0 ? nearest / (k * e.sigma_theta) : 0.0;
    const double scale = std::sqrt(std::max(0.0, 1 - ratio * ratio));
    const PolygonSet xy = cross_section(scale);
    for (const ThetaInterval& t : WrapToCircle(e.theta + a, e.theta + b)) slices.push_back({t, xy});
  }
  // When U spans every orientation, the first and the last cut are the same one, wrapped from
  // opposite sides of the seam.
  return OuterRegion<frames::World>(SlicedRegion(WithSharedEndpoints(std::move(slices))));
}

bool InUncertaintyEllipsoid(const ObjectShape& shape, const PoseGaussian& e, const UncertaintyOptions& o, double x,
                            double y, double theta) {
  const double k = MahalanobisRadius(o.epsilon, Dof(shape));
  const double dx = (x - e.x) / e.sigma_x, dy = (y - e.y) / e.sigma_y;
  double d2 = dx * dx + dy * dy;
  if (!shape.IsRotationallySymmetric()) {
    const double dt = geometry::WrapAngle(theta - e.theta);
    if (e.sigma_theta == 0) {
      if (std::abs(dt) > 1e-9) return false;
    } else {
      d2 += (dt / e.sigma_theta) * (dt / e.sigma_theta);
    }
  }
  return d2 <= k * k;
}

}  // namespace pushgrasp::regions
