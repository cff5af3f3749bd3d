#include "planner/actions/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "planner/actions/action_world.hpp"
#include "planner/actions/hand_path.hpp"
#include "planner/actions/internal/search_support.hpp"
#include "planner/actions/push_grasp.hpp"
#include "regions/box_capture.hpp"

namespace pushgrasp::planner {

using geometry::PolygonSet;
using SweepPose = geometry::Pose2<frames::World, frames::Sweep>;
using HandPose = geometry::Pose2<frames::World, frames::Hand>;
using internal::Clock;
using internal::Metres;
using internal::MsSince;

geometry::Pose2<frames::Hand, frames::Sweep> SweepFrameInHand(const mechanics::HandGeometry& hand, double aperture) {
  const double outer = std::max(aperture / 2 + hand.finger_radius, hand.palm_width / 2);
  // The sweep frame's +y is the hand's +x: a turn by -pi/2.
  return {outer, 0, -M_PI / 2};
}

std::vector<regions::PosesAfterTravel<frames::World>> SweepUncertainty(
    const regions::SweepCapture& capture, const regions::OuterRegion<frames::World>& uncertainty,
    const SweepPose& X_WS, double distance, int steps) {
  std::vector<regions::PosesAfterTravel<frames::World>> nu;
  const regions::OuterRegion<frames::Sweep> u_in_sweep = uncertainty.ChangedFrame(X_WS.Inverse());
  for (const auto& during : capture.UncertaintyDuring(u_in_sweep, distance, steps)) {
    const SweepPose X_WSs = X_WS * geometry::Pose2<frames::Sweep, frames::Sweep>{0, during.travel, 0};
    nu.push_back({during.travel, during.region.ChangedFrame(X_WSs)});
  }
  return nu;
}

namespace {

/// The smallest k in [1, n] with captured(k), or 0 if there is none, by bisection: sweep capture
/// regions nest in d (a longer sweep captures a superset), so captured(k) is monotone in k.
int SmallestCapturing(int n, const std::function<bool(int)>& captured) {
  if (n < 1 || !captured(n)) return 0;
  int missed = 0, hit = n;  // captured(missed) is false (k = 0: no sweep), captured(hit) true
  while (hit - missed > 1) {
    const int mid = missed + (hit - missed) / 2;
    (captured(mid) ? hit : missed) = mid;
  }
  return hit;
}

/// What G's test needs, for an object on the support at `support_z`: the NGR over the object's
/// height and G's supports at that height.
struct GoalAreas {
  PolygonSet ngr;
  std::vector<PolygonSet> supports;
};

GoalAreas GoalAreasOf(const ObjectState& object, double support_z, const GoalSpec& goal) {
  GoalAreas areas{goal.ngr.AreaOverlapping(support_z, support_z + object.shape.height()), {}};
  for (const regions::SupportSurface& support : goal.supports)
    if (support.z == support_z) areas.supports.push_back(support.area);
  return areas;
}

/// CertainlyInGoal's test (environment.hpp) of footprints given in frame F (X_WF): on a support of
/// G and clear of the NGR. Whichever side has fewer vertices is moved (a rigid map is an exact
/// bijection, so the decision is the same): a box's touched footprints or G's areas, whose NGR
/// grows to thousands of vertices as the plan's volumes add up.
bool FootprintsInGoalIn(const PolygonSet& footprints_in_f, const geometry::RigidTransform2& X_WF,
                        const GoalAreas& goal) {
  if (footprints_in_f.IsEmpty()) return true;
  std::size_t goal_vertices = goal.ngr.NumVertices();
  for (const PolygonSet& support : goal.supports) goal_vertices += support.NumVertices();
  if (footprints_in_f.NumVertices() < goal_vertices) {
    const PolygonSet footprints = footprints_in_f.Transformed(X_WF);
    if (!goal.ngr.IsEmpty() && goal.ngr.Intersects(footprints)) return false;
    for (const PolygonSet& support : goal.supports)
      if (support.Contains(footprints)) return true;
    return false;
  }
  const geometry::RigidTransform2 X_FW = X_WF.Inverse();
  if (!goal.ngr.IsEmpty() && goal.ngr.Transformed(X_FW).Intersects(footprints_in_f)) return false;
  for (const PolygonSet& support : goal.supports)
    if (support.Transformed(X_FW).Contains(footprints_in_f)) return true;
  return false;
}

/// nu[last] of a sweep of distance d from X_WS inside G, for a U inside its capture region (so
/// every pose is touched by d):
/// each of its parts (SweepCapture::UncertaintyPartsAfter) is. The touched band's footprints
/// (`touched`, sweep frame, computed once) bound the touched part in the moving sweep frame.
bool EndsInGoal(const regions::SweepCapture& capture, const ObjectState& object,
                const regions::OuterRegion<frames::Sweep>& u_in_sweep, const PolygonSet& touched, const SweepPose& X_WS,
                double distance, double support_z, const GoalSpec& goal, const GoalAreas& areas) {
  const SweepPose X_WSd = X_WS * geometry::Pose2<frames::Sweep, frames::Sweep>{0, distance, 0};
  const regions::SweepPosesAfterTravel parts = capture.UncertaintyPartsAfter(u_in_sweep, distance, distance);
  if (parts.touched && !FootprintsInGoalIn(touched, X_WSd.ToExact(), areas)) return false;
  return CertainlyInGoal(object, parts.untouched.ChangedFrame(X_WSd), support_z, goal);
}

}  // namespace

ActionResult Sweep(const ActionEnvironment& env, const std::string& object_name, const GoalSpec& goal,
                   const regions::WorkspaceVolume& avoid) {
  const ObjectState& object = env.Object(object_name);
  const mechanics::HandGeometry& hand = env.hand();
  const ActionOptions& options = env.options();
  ActionResult result;
  const Clock::time_point ordering_start = Clock::now();

  const double aperture = hand.apertures.back();
  const regions::SweepCapture& capture = env.SweepCaptureOf(object);
  const geometry::Pose2<frames::Hand, frames::Sweep> X_HS = SweepFrameInHand(hand, aperture);
  const geometry::Pose2<frames::Sweep, frames::Hand> X_SH = X_HS.Inverse();
  // The hand's profile in the sweep frame, where it moves along +y.
  std::vector<PolygonSet> profile;
  for (const PolygonSet& piece : PushGraspProfilePiecesOuter(hand, aperture))
    profile.push_back(piece.Transformed(X_SH.ToExact()));
  // The flat front of the sweeping surface (SweepProfile): x in [-(finger_length - r), wrist_length - r].
  const double front_lo = -(hand.finger_length - hand.finger_radius), front_hi = hand.wrist_length - hand.finger_radius;
  double longest = options.max_push_distance;
  if (object.shape.kind() == mechanics::ObjectShape::Kind::kBox)
    longest = std::min(longest, regions::BoxCaptureOptions{}.max_travel_after_contact);
  const double support_z = env.supports().at(object.support).z;
  const GoalAreas goal_areas = GoalAreasOf(object, support_z, goal);
  const std::vector<internal::Direction> directions = internal::OrderedDirections(
      env, object, options.directions, (hand.palm_width + hand.finger_length + hand.wrist_length) / 2,
      options.back_off_margin + options.approach_distance + hand.palm_width, 0.1);
  result.times.ordering_ms += MsSince(ordering_start);

  const ActionWorld world(env, object.name, avoid);
  const double pushing_z = env.PushingHeight(object.support);
  const double band_z0 = pushing_z - hand.finger_radius;
  const double band_z1 = pushing_z + hand.finger_radius + options.lift_height;
  internal::FailureLog log(ActionStatus::kNotCapturable,
                           "no sweep of up to " + Metres(longest) +
                               " captures U and ends with nu's last region inside G, in any direction and offset");

  // A capture region's slice holds a position only if it is in front of the surface at every
  // orientation of the slice, and a footprint's depth below its centre varies across a slice by up
  // to the bounding radius times the slice's width: the surface starts that much further back
  // than Volume(o, U) needs (a sweep has no minimum distance, so this only costs travel).
  const double slice_width = 2 * M_PI / env.captures().options().capture.slices;  // the regions' own slicing
  const double slice_slack = object.shape.IsRotationallySymmetric() ? 0 : object.shape.BoundingRadius() * slice_width;
  for (const internal::Direction& direction : directions) {
    const double back_off = std::max(0.0, options.back_off_margin - direction.lowest) + slice_slack;
    // U in the sweep frame at the estimate, once per direction (the rotation is the costly
    // part); the offsets only translate it.
    const SweepPose X_WS0{object.estimate.x(), object.estimate.y(), geometry::WrapAngle(direction.angle - M_PI / 2)};
    const regions::OuterRegion<frames::Sweep> u_at_estimate = object.uncertainty.ChangedFrame(X_WS0.Inverse());
    bool direction_unreachable = false;
    for (double offset : internal::LateralOffsets((front_lo + front_hi) / 2, front_lo, front_hi, options.lateral_step)) {
      if (direction_unreachable) break;
      if (internal::PastDeadline(options)) {
        log.Failed(ActionStatus::kTimeLimit, internal::DeadlineReason(result.times.candidates));
        log.Into(result);
        return result;
      }
      ++result.times.candidates;
      const std::string where = internal::DirectionName(direction.angle) + ", offset " + Metres(offset);
      // The estimate at (offset, back_off) in the sweep frame.
      const SweepPose X_WS = X_WS0 * geometry::Pose2<frames::Sweep, frames::Sweep>{-offset, -back_off, 0};
      Clock::time_point start = Clock::now();
      const regions::OuterRegion<frames::Sweep> u_in_sweep = u_at_estimate.Translated({offset, back_off});
      // Only the slices U overlaps are needed (boxes trace slices when first asked for).
      regions::ThetaInterval thetas{M_PI, -M_PI};
      for (const regions::Slice& slice : u_in_sweep.slices()) {
        thetas.lo = std::min(thetas.lo, slice.theta.lo);
        thetas.hi = std::max(thetas.hi, slice.theta.hi);
      }
      // The shortest d that captures U and ends inside G: the shortest capturing d by bisection
      // (the regions nest in d), then longer ones until nu[last] is inside G.
      const int distances = static_cast<int>(std::floor(longest / options.sweep_step + 1e-9));
      const auto distance_at = [&](int k) { return std::min(longest, k * options.sweep_step); };
      const int first = SmallestCapturing(distances, [&](int k) {
        return regions::CertainlyInside(u_in_sweep, capture.RegionOver(distance_at(k), thetas).region);
      });
      const bool captured = first > 0;
      const geometry::PolygonSet touched = captured ? capture.TouchedFootprintOuter(u_in_sweep) : geometry::PolygonSet();
      double distance = 0;
      for (int k = first; captured && k <= distances; ++k) {
        if (EndsInGoal(capture, object, u_in_sweep, touched, X_WS, distance_at(k), support_z, goal, goal_areas)) {
          distance = distance_at(k);
          break;
        }
      }
      result.times.capture_ms += MsSince(start);
      if (distance == 0) {
        if (captured) log.Failed(ActionStatus::kNotInGoal, where + ": no sweep distance ends inside G");
        continue;
      }

      // The arm: approach, sweep, lift, in either roll, clear of the static scene.
      const HandPose X_WH = X_WS * X_SH;
      const HandPose X_WH_approach =
          (X_WS * geometry::Pose2<frames::Sweep, frames::Sweep>{0, -options.approach_distance, 0}) * X_SH;
      const Eigen::Vector3d v(std::cos(direction.angle), std::sin(direction.angle), 0);
      ArmPath arm = PlanArmPath(env, world, X_WH_approach, pushing_z,
                                {{"approach", v, options.approach_distance},
                                 {"sweep", v, distance},
                                 {"retreat", -v, options.retreat_distance},
                                 {"lift", Eigen::Vector3d::UnitZ(), options.lift_height}},
                                result.times);
      const HandPath& path = arm.path;
      Contacts& contacts = arm.contacts;
      const bool reached = arm.reached;
      if (!reached) {
        log.Failed(ActionStatus::kNoIk, where + ": " + path.reason);
        direction_unreachable = true;
        continue;
      }
      if (contacts.static_hit) {
        log.Failed(ActionStatus::kCollidesWithAvoid, where + ": the arm meets the static scene");
        continue;
      }
      start = Clock::now();
      contacts.Merge(world.VolumeMeets(SweptAlongYOuter(profile, X_WS.ToExact(), -options.approach_distance, distance,
                                                        band_z0, band_z1)),
                     env.objects());
      std::vector<regions::PosesAfterTravel<frames::World>> nu;
      if (contacts.Free()) {
        const int steps = std::max(1, static_cast<int>(std::ceil(distance / options.nu_step)));
        const regions::OuterRegion<frames::Sweep> band = capture.TouchedBandOuter(u_in_sweep);
        // Volume(o, nu[k]) in its two parts: the untouched poses' and the touched band's footprints
        // moved with the sweep frame (nu[k] is the union of the parts moved so).
        for (int k = 0; k <= steps; ++k) {
          const double travel = k == steps ? distance : distance * k / steps;
          const SweepPose X_WSs = X_WS * geometry::Pose2<frames::Sweep, frames::Sweep>{0, travel, 0};
          const regions::SweepPosesAfterTravel parts = capture.UncertaintyPartsAfter(u_in_sweep, travel, distance);
          const regions::OuterRegion<frames::World> untouched = parts.untouched.ChangedFrame(X_WSs);
          if (!contacts.avoid_hit)
            contacts.Merge(world.VolumeMeets(ObjectVolumeOuter(object, untouched, support_z)), env.objects());
          if (parts.touched && !contacts.avoid_hit) {
            contacts.Merge(world.VolumeMeets(regions::WorkspaceVolume::Prism(touched.Transformed(X_WSs.ToExact()),
                                                                             support_z,
                                                                             support_z + object.shape.height())),
                           env.objects());
          }
          nu.push_back({travel, parts.touched ? parts.untouched.Union(band).ChangedFrame(X_WSs) : untouched});
        }
      }
      result.times.collision_ms += MsSince(start);

      Action action;
      action.kind = ActionKind::kSweep;
      action.object = object.name;
      action.trajectory = Timed(env, path.waypoints);
      action.stages = path.stages;
      action.nu = nu.empty() ? std::vector<regions::PosesAfterTravel<frames::World>>{{0.0, object.uncertainty}}
                             : std::move(nu);
      action.push = PushChoice{direction.angle, aperture, offset, back_off, distance, X_WH, X_WS};
      action.penetrated = contacts.penetrated;
      if (contacts.Free()) {
        result.action = std::move(action);
        return result;
      }
      log.Failed(ActionStatus::kCollidesWithAvoid, where + ": the arm, the hand or Volume(o, nu) meets avoidVol");
      log.Candidate(std::move(action));
    }
  }
  log.Into(result);
  return result;
}

}  // namespace pushgrasp::planner
