#include "planner/object_properties.hpp"

#include <algorithm>

namespace pushgrasp::planner {

namespace {

/// The conditions of BoxCapture's and DiskCapture's constructors, written as they write them.
bool Passes(const mechanics::ObjectShape& shape, const mechanics::HandGeometry& hand, double aperture) {
  if (shape.kind() == mechanics::ObjectShape::Kind::kBox) {
    const double narrow = std::min(shape.size_x(), shape.size_y());
    return narrow < aperture - 2 * hand.finger_radius;
  }
  const double half_aperture = aperture / 2;
  const double rho = shape.radius() + hand.finger_radius;
  return half_aperture - rho > 0;
}

}  // namespace

std::vector<double> FittingApertures(const mechanics::ObjectShape& shape, const mechanics::HandGeometry& hand) {
  std::vector<double> fitting;
  for (const double aperture : hand.apertures) {
    if (Passes(shape, hand, aperture)) fitting.push_back(aperture);
  }
  return fitting;
}

bool Graspable(const mechanics::ObjectShape& shape, const mechanics::HandGeometry& hand) {
  return !hand.apertures.empty() && Passes(shape, hand, hand.apertures.back());
}

bool Liftable(const SceneObject& object, double payload_kg) { return object.movable && object.mass <= payload_kg; }

}  // namespace pushgrasp::planner
