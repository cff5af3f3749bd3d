#include "regions/mechanics/parameter_ranges.hpp"

#include <cmath>
#include <string>

#include "geometry/errors/contract.hpp"
#include "regions/mechanics/pushing_model.hpp"

namespace pushgrasp::mechanics {

PushParameterRanges PushParameterRanges::Defaults(const ObjectShape& shape) {
  PushParameterRanges ranges;
  ranges.c_lo = LimitSurfaceC(shape, PressureModel::kUniform) / 2;
  ranges.c_hi = shape.BoundingRadius();
  return ranges;
}

void PushParameterRanges::Validate(const ObjectShape& shape) const {
  PUSHGRASP_REQUIRE(std::isfinite(mu_lo) && std::isfinite(mu_hi) && 0 <= mu_lo && mu_lo <= mu_hi,
          "parameter ranges: need 0 <= mu_lo <= mu_hi (finite), got [" + std::to_string(mu_lo) + ", " +
              std::to_string(mu_hi) + "]");
  PUSHGRASP_REQUIRE(std::isfinite(c_lo) && std::isfinite(c_hi) && 0 < c_lo && c_lo <= c_hi &&
              c_hi <= shape.BoundingRadius() * (1 + 1e-12),
          "parameter ranges: need 0 < c_lo <= c_hi <= the bounding radius " + std::to_string(shape.BoundingRadius()) +
              " m (no pressure distribution has more), got [" + std::to_string(c_lo) + ", " + std::to_string(c_hi) + "]");
  PUSHGRASP_REQUIRE(!cof_offsets.empty(), "parameter ranges: cof_offsets must not be empty");
  for (const Vec2& cof : cof_offsets) {
    PUSHGRASP_REQUIRE(cof.allFinite() && shape.FootprintContains(cof), "parameter ranges: the centre of friction (" +
                                                                 std::to_string(cof.x()) + ", " + std::to_string(cof.y()) +
                                                                 ") is outside the footprint");
    PUSHGRASP_REQUIRE(!shape.IsRotationallySymmetric() || cof.isZero(),
            "parameter ranges: a cylinder's centre of friction must be its centre (the closed form assumes it)");
  }
}

std::vector<PushParameters> PushParameterRanges::Extremes() const {
  std::vector<PushParameters> extremes;
  for (const double mu : {mu_lo, mu_hi}) {
    for (const double c : {c_lo, c_hi}) {
      for (const Vec2& cof : cof_offsets) extremes.push_back({mu, c, cof});
    }
  }
  return extremes;
}

}  // namespace pushgrasp::mechanics
