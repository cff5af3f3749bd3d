#pragma once
/// What a hand and an arm can do with an object, derived from the hand's geometry and the arm's
/// payload rather than written in the scene file: which apertures the object passes between the
/// fingers (graspable), and whether the arm may lift it (liftable).

#include <vector>

#include "planner/scene.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/object_shape.hpp"

namespace pushgrasp::planner {

/// The apertures of `hand.apertures` (in their order, increasing) at which `shape` passes
/// between the fingers: a box whose narrower side is below aperture - 2 finger_radius, a cylinder
/// with aperture / 2 - (radius + finger_radius) > 0. The same arithmetic as the checks with which
/// regions::PushGraspCapture's constructor refuses "an aperture the object cannot pass"
/// (BoxCapture, DiskCapture), so a PushGraspCapture built at a returned aperture does not throw
/// for that reason, and one built at any other aperture of the hand does. Exact; O(apertures).
/// Precondition: `hand` passes Validate() (not checked).
std::vector<double> FittingApertures(const mechanics::ObjectShape& shape, const mechanics::HandGeometry& hand);

/// True iff `shape` passes between the fingers at the hand's largest aperture (then
/// FittingApertures is not empty: a wider aperture passes whatever a narrower one does). False
/// for a hand without apertures.
bool Graspable(const mechanics::ObjectShape& shape, const mechanics::HandGeometry& hand);

/// True iff the planner may lift `object` with an arm of payload `payload_kg`: the object is
/// movable and its mass is at most the payload.
bool Liftable(const SceneObject& object, double payload_kg);

}  // namespace pushgrasp::planner
