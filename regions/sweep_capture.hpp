#pragma once
/// Sweep capture regions and the evolution of uncertainty during a sweep (paper, Fig. 5c).
///
/// A sweep pushes with the outer side of the hand, closed by a straight line at the end of the
/// wrist link (HandGeometry::SweepProfile): in the sweep frame (+y the sweep direction) a capsule
/// whose flat front lies on y = 0 between x = -(finger_length - finger_radius) and
/// x = wrist_length. A sweep needs no minimum distance; its capture region guarantees that the
/// object is not lost round an end of the sweeping surface while it is pushed.
///
/// Cylinders (disk footprint, COF at the centre): a disk whose centre lies over the flat front
/// meets it head-on, and the contact normal of a flat face is the push direction wherever the
/// disk touches it, so the disk translates with the surface for any friction and pressure and
/// never moves sideways: those poses, from first contact (y = R) up to y = R + d, are captured.
/// Disks reaching the rounded ends slide outwards and are left out (inner bound).

#include <vector>

#include "regions/capture_region.hpp"
#include "regions/hand_profile.hpp"
#include "regions/object_shape.hpp"
#include "regions/sliced_region.hpp"

namespace pushgrasp::regions {

/// Inner bound of the sweep capture region for a sweep of distance d, sweep frame. Throws
/// std::invalid_argument for non-cylinders (boxes need the simulator: not yet), a bad aperture
/// or d < 0.
SlicedRegion SweepCaptureRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                     double distance);

/// Outer bounds of the object's poses during a sweep of distance d for an object whose
/// uncertainty region U (outer bound, sweep frame) lies in the sweep capture region: after travel
/// s, U moved by -s (not yet touched) clipped to the poses in front of the surface, united with
/// the band along the surface where touched objects travel (y in [R, R + tolerance], x over U's
/// extent). steps + 1 samples s = k d / steps; `tolerance` thickens the contact line.
std::vector<UncertaintyAlongPush> UncertaintyDuringSweepOuter(const SlicedRegion& uncertainty_in_sweep,
                                                              const ObjectShape& shape, double distance, int steps,
                                                              double tolerance = 1e-4);

}  // namespace pushgrasp::regions
