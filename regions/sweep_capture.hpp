#pragma once
/// Sweep capture regions and the evolution of uncertainty during a sweep (paper, Fig. 5c).
///
/// A sweep pushes with the outer side of the hand, closed by a straight line at the end of the
/// wrist link (HandGeometry::SweepProfile): in the sweep frame (+y the sweep direction) a capsule
/// whose flat front lies on y = 0 between x = -(finger_length - finger_radius) and
/// x = wrist_length - finger_radius, its rounded ends reaching the fingertip and the wrist end. A sweep needs no minimum distance; its capture region guarantees that the
/// object is touched within the sweep distance and not lost round an end of the sweeping surface.
///
/// Cylinders (disk footprint, COF at the centre): a disk whose centre lies over the flat front
/// meets it head-on, and the contact normal of a flat face is the push direction wherever the
/// disk touches it, so the disk translates with the surface for any friction and pressure and
/// never moves sideways: those poses, from first contact (y = R) up to y = R + d, are captured.
/// Disks reaching the rounded ends slide outwards and are left out (inner bound).
///
/// Boxes: traced with the simulator (BoxCapture with PushAction::kSweep): the poses in front of
/// the surface that it touches within d and that are kept, at every parameter extreme, until
/// max_travel_after_contact (0.3 m by default) after first contact; so sweeps up to that long.
/// Kept means: from the first contact on, the box's lowest point never more than
/// BoxCapture::SweepDrop() (2 cm) below the front line (a box tilted onto a rounded end hangs
/// over it while it turns flush), and driven by the flat front at the end (DrivenByFlatFront): a
/// box that slides round an end is pushed sideways off it or grazes it beside the surface with
/// no forward progress, and is lost. A box pushed at a corner turns towards a face flush
/// with the surface and may drift sideways meanwhile (slowly, at high friction and a large c),
/// so poses near the ends are left out.

#include <memory>
#include <vector>

#include "regions/capture_region.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "regions/sliced_region.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushParameterRanges;

/// nu at one travel of a sweep in its two parts (SweepCapture::UncertaintyPartsAfter): the
/// region is `untouched`, united with SweepCapture::TouchedBandOuter when `touched`.
struct SweepPosesAfterTravel {
  double travel = 0;
  OuterRegion<frames::Sweep> untouched;
  bool touched = false;
};

/// Sweep capture regions of one object by the hand, in the sweep frame, for any sweep distance.
/// The sweep profile does not depend on the aperture; it only has to be one the hand can take.
/// Box traces are cached as in PushGraspCapture (safe to share between threads).
class SweepCapture {
 public:
  /// Throws std::invalid_argument for bad sizes, an aperture the hand cannot take, bad ranges
  /// or options.
  SweepCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture, const PushParameterRanges& ranges,
               const CaptureOptions& options = {});
  /// The same, with box traces looked up in `store` first and kept there (as PushGraspCapture's
  /// overload; the store must hold sweep traces of exactly these inputs). Null: no store.
  SweepCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture, const PushParameterRanges& ranges,
               const CaptureOptions& options, std::shared_ptr<const CaptureTraceStore> store);
  ~SweepCapture();
  SweepCapture(SweepCapture&&) noexcept;
  SweepCapture& operator=(SweepCapture&&) noexcept;

  /// Inner bound of the sweep capture region for sweep distance d >= 0 (boxes: d <= the tracing
  /// options' max_travel_after_contact, else std::invalid_argument), every slice.
  CaptureRegion<frames::Sweep> Region(double distance) const;
  /// The same on the slices overlapping `theta` only.
  CaptureRegion<frames::Sweep> RegionOver(double distance, const ThetaInterval& theta) const;

  /// Outer bounds of the object's poses during a sweep of distance d, for an object whose
  /// uncertainty region U (outer bound, sweep frame) lies in the sweep capture region: after
  /// travel s, the untouched part of UncertaintyPartsAfter united with TouchedBandOuter where
  /// touched objects may be by then. steps + 1 samples s = k d / steps. If U lies in Region(d)
  /// (checked), every pose is touched by d, so the last region is the band alone.
  std::vector<PosesAfterTravel<frames::Sweep>> UncertaintyDuring(const OuterRegion<frames::Sweep>& uncertainty_in_sweep,
                                                                 double distance, int steps,
                                                                 double tolerance = 1e-4) const;
  /// The two parts UncertaintyDuring unites at travel s >= 0 (outer bounds, same U): U moved by
  /// -s (not yet touched) less the poses that certainly penetrate the surface now or did at an
  /// earlier travel (the surface passed over them), and whether touched poses can be there yet
  /// (U's near edge within reach of the surface). `touched_by`: a travel by which every pose of
  /// U is touched, as U inside Region(touched_by) says (the caller's claim; +infinity if none is
  /// known); from there on the untouched part is empty. Lets callers bound the touched part's
  /// volume once (TouchedFootprintOuter) instead of once per travel.
  SweepPosesAfterTravel UncertaintyPartsAfter(const OuterRegion<frames::Sweep>& uncertainty_in_sweep, double travel,
                                              double touched_by, double tolerance = 1e-4) const;
  /// The band where touched objects travel, in the moving sweep frame, `tolerance` thick (outer;
  /// the same at every travel). Cylinders ride at y = R with their x unchanged (a band over U's x
  /// extent, full circle); boxes may turn and drift while they settle but stay on the front of
  /// the surface (what the traced region guarantees), so their band is every pose touching it
  /// with its lowest point at most BoxCapture::SweepDrop() below the front line, at every
  /// orientation, with its centre within the traced drift of U along the surface: U's x extent
  /// widened by the largest CaptureTrace::DriftOver U's x extent, on the slices U overlaps, plus
  /// BoxCapture::DriftMargin() (BoxCapture::SweepBandOuter).
  OuterRegion<frames::Sweep> TouchedBandOuter(const OuterRegion<frames::Sweep>& uncertainty_in_sweep,
                                              double tolerance = 1e-4) const;
  /// Outer bound on the area the footprint covers at every pose of TouchedBandOuter (sweep
  /// frame; an outer bound, so it may be moved with the sweep frame). Cylinders: the band's
  /// projection dilated by the radius. Boxes: FootprintVolumeOuter of the band with its centres
  /// at x = 0, computed once per tolerance and kept (thread-safe; a box's band has a slice per
  /// orientation, and uniting them is the costly part of Volume(o, nu) during a sweep), swept
  /// along the band's x range (a Minkowski sum with a segment).
  PolygonSet TouchedFootprintOuter(const OuterRegion<frames::Sweep>& uncertainty_in_sweep,
                                   double tolerance = 1e-4) const;

  /// Simulations run so far for box traces (0 for cylinders).
  long long Simulations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pushgrasp::regions
