#pragma once
/// The admissible physical parameters of a push as ranges (MECHANICS.md section 1): capture
/// regions hold for every value inside them.

#include <vector>

#include "regions/mechanics/object_shape.hpp"
#include "regions/mechanics/push_simulator.hpp"

namespace pushgrasp::mechanics {

/// The admissible physical parameters: ranges, not values (MECHANICS.md section 1). A capture
/// region is valid for every combination inside them.
struct PushParameterRanges {
  double mu_lo = 0.0;  ///< pusher-object Coulomb friction, lower end
  double mu_hi = 1.0;  ///< upper end: dry contacts without adhesives stay below 1
  double c_lo = 0;     ///< limit-surface constant m_max / f_max, lower end (m)
  double c_hi = 0;     ///< upper end (m); at most the shape's bounding radius
  /// Centres of friction (object frame) the region must hold for; boxes only (the disk closed
  /// form assumes the COF at the centre).
  std::vector<Vec2> cof_offsets = {Vec2::Zero()};

  /// The documented defaults for a shape: mu in [0, 1]; c from half the uniform-pressure value
  /// (weight concentrated towards the centre) to the bounding radius (all weight on the rim of a
  /// can or at the corners of a box: no distribution has more); the COF at the centre.
  static PushParameterRanges Defaults(const ObjectShape& shape);
  /// Throws std::invalid_argument naming the field unless 0 <= mu_lo <= mu_hi (finite),
  /// 0 < c_lo <= c_hi <= shape.BoundingRadius(), and every COF lies inside the footprint
  /// (cylinders: only the centre).
  void Validate(const ObjectShape& shape) const;
  /// The corners of the ranges, {mu_lo, mu_hi} x {c_lo, c_hi} x cof_offsets: where the soundness
  /// of simulated regions is established.
  std::vector<PushParameters> Extremes() const;
};


}  // namespace pushgrasp::mechanics
