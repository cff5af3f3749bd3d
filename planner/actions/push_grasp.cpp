#include "planner/actions/push_grasp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "planner/actions/action_world.hpp"
#include "planner/actions/hand_path.hpp"
#include "planner/actions/internal/search_support.hpp"
#include "planner/object_properties.hpp"
#include "regions/volume.hpp"

namespace pushgrasp::planner {

using geometry::PolygonSet;
using geometry::Vec2;
using HandPose = geometry::Pose2<frames::World, frames::Hand>;
using internal::Clock;
using internal::Metres;
using internal::MsSince;

std::vector<PolygonSet> PushGraspProfilePiecesOuter(const mechanics::HandGeometry& hand, double aperture) {
  std::vector<PolygonSet> pieces;
  for (const mechanics::RoundedSegment& part : hand.PushGraspProfile(aperture).parts) {
    // A part of radius 0 (the palm line) is bounded by a thin capsule around it.
    const double radius = std::max(part.radius, 1e-4);
    // The capsule's hull: its end disc swept to the other end.
    const PolygonSet a = PolygonSet::Disk(part.a, radius, mechanics::kCircleSides, geometry::Bound::kOuter);
    pieces.push_back(a.SweptHull(Vec2::Zero(), part.b - part.a));
  }
  return pieces;
}

PolygonSet PushGraspProfileOuter(const mechanics::HandGeometry& hand, double aperture) {
  return PolygonSet::UnionOf(PushGraspProfilePiecesOuter(hand, aperture));
}

namespace {
/// One convex piece swept from the frame X_WF along its +y over [from, to]: the hull of its two
/// ends (exact, an outer bound of the swept piece since the piece is convex).
PolygonSet SweptPieceOuter(const PolygonSet& piece, const geometry::RigidTransform2& X_WF, double from, double to) {
  return piece.SweptHull({0, from}, {0, to}).Transformed(X_WF);
}

}  // namespace

regions::WorkspaceVolume SweptAlongYOuter(const std::vector<PolygonSet>& convex_pieces_in_frame,
                                          const geometry::RigidTransform2& X_WF, double from, double to, double z0,
                                          double z1) {
  std::vector<PolygonSet> swept;
  for (const PolygonSet& piece : convex_pieces_in_frame)
    swept.push_back(SweptPieceOuter(piece, X_WF, from, to));
  return regions::WorkspaceVolume::Prism(PolygonSet::UnionOf(swept), z0, z1);
}

namespace {

enum class GraspMode { kPush, kDirect };

/// A box containing every slice's positions (a cheap outer bound of the region's projection).
template <geometry::Bound kBound, class Frame>
geometry::Box2d PositionsBox(const regions::PoseRegion<kBound, Frame>& region) {
  geometry::Box2d box;
  for (const regions::Slice& slice : region.slices()) box.Extend(slice.xy.Bounds());
  return box;
}

/// What the hand's profile pieces (convex, in the hand frame) meet when swept from X_WH along
/// its +y over [from, to]: each piece's swept hull on its own (their union is SweptProfileOuter;
/// testing the pieces spares building it).
Contacts SweptPiecesMeet(const ActionEnvironment& env, const ActionWorld& world,
                         const std::vector<PolygonSet>& pieces_in_hand, const HandPose& X_WH, double from, double to,
                         double z0, double z1) {
  const geometry::RigidTransform2 X = X_WH.ToExact();
  Contacts contacts;
  for (const PolygonSet& piece : pieces_in_hand) {
    const PolygonSet swept = SweptPieceOuter(piece, X, from, to);
    contacts.Merge(world.VolumeMeets(regions::WorkspaceVolume::Prism(swept, z0, z1)), env.objects());
  }
  return contacts;
}

/// One hand placement to try: where the hand starts its final straight motion, how far it moves
/// and what the object does meanwhile.
struct Placement {
  HandPose X_WH;          ///< push-grasps: the hand at the push's start; direct: at the grasp
  double distance = 0;    ///< the push distance d (0 for direct grasps)
  double approach = 0;    ///< the approach before it (along v)
  double back_off = 0;    ///< from the estimate along -v (push-grasps; 0 for direct grasps)
};

/// The push-grasp / direct-grasp search (push_grasp.hpp), in one loop: the two differ in where
/// the hand is placed and in the capture test.
ActionResult SearchGrasp(const ActionEnvironment& env, const std::string& object_name, const GoalSpec& goal,
                         const regions::WorkspaceVolume& avoid, GraspMode mode) {
  const ObjectState& object = env.Object(object_name);
  const mechanics::HandGeometry& hand = env.hand();
  const ActionOptions& options = env.options();
  ActionResult result;
  const Clock::time_point ordering_start = Clock::now();

  // Apertures the object passes, largest first.
  std::vector<double> apertures = FittingApertures(object.shape, hand);
  std::reverse(apertures.begin(), apertures.end());
  if (apertures.empty()) {
    result.Fail(ActionStatus::kNoAperture, object.shape.Describe() + " fits none of the apertures of hand '" +
                                               hand.name + "'");
    return result;
  }

  // Directions ordered by the objects the hand's swept profile meets (fewest first).
  const double support_z = env.supports().at(object.support).z;
  const std::vector<internal::Direction> directions = internal::OrderedDirections(
      env, object, options.directions, hand.palm_width / 2 + hand.finger_radius,
      hand.finger_length + options.back_off_margin + options.approach_distance + hand.wrist_length,
      hand.finger_length + 0.1);
  // Per aperture: the hand's profile pieces; direct grasps: the direct-grasp region and the
  // middle of its depth, where the estimate goes (none when the region is empty).
  std::vector<std::vector<PolygonSet>> profiles;
  for (double aperture : apertures) profiles.push_back(PushGraspProfilePiecesOuter(hand, aperture));
  std::vector<regions::InnerRegion<frames::Hand>> direct_regions;
  std::vector<std::optional<double>> direct_depths;
  if (mode == GraspMode::kDirect) {
    for (double aperture : apertures) {
      direct_regions.push_back(regions::DirectGraspRegionInner(object.shape, hand, aperture));
      const geometry::Box2d box = PositionsBox(direct_regions.back());
      direct_depths.push_back(box.IsEmpty() ? std::nullopt : std::optional<double>((box.min.y() + box.max.y()) / 2));
    }
  }
  result.times.ordering_ms += MsSince(ordering_start);

  const ActionWorld world(env, object.name, avoid);
  const double pushing_z = env.PushingHeight(object.support);
  const double band_z0 = pushing_z - hand.finger_radius;
  const double band_z1 = pushing_z + hand.finger_radius + options.lift_height;

  internal::FailureLog log(
      ActionStatus::kNotCapturable,
      mode == GraspMode::kPush
          ? "U is not inside C(a, d) for any direction, aperture and lateral offset within " +
                Metres(options.max_push_distance)
          : "U is not inside the direct-grasp region for any direction, aperture and lateral offset");
  const auto make_action = [&](const HandPath& path, std::vector<regions::PosesAfterTravel<frames::World>> nu,
                               const internal::Direction& direction, double aperture, double offset, const Placement& placement,
                               const Contacts& contacts) {
    Action action;
    action.kind = ActionKind::kPushGrasp;
    action.object = object.name;
    action.trajectory = Timed(env, path.waypoints);
    action.stages = path.stages;
    action.nu = std::move(nu);
    action.push = PushChoice{direction.angle, aperture, offset, placement.back_off, placement.distance, placement.X_WH, {}};
    action.penetrated = contacts.penetrated;
    return action;
  };
  ArmWarmStarts warm;
  // Per aperture: nu's last region's footprint area in the hand frame (the hand at the origin).
  std::vector<std::optional<PolygonSet>> last_area_in_hand(apertures.size());
  const bool u_in_goal = mode == GraspMode::kDirect && CertainlyInGoal(object, object.uncertainty, support_z, goal);
  for (const internal::Direction& direction : directions) {
    const HandPose X_WH0 = HandFrame(object.estimate, direction.angle);
    // U in the hand frame at the estimate, once per direction (the rotation is the costly part;
    // backing off only translates it).
    const Clock::time_point rotate_start = Clock::now();
    const regions::OuterRegion<frames::Hand> u_at_estimate = object.uncertainty.ChangedFrame(X_WH0.Inverse());
    result.times.capture_ms += MsSince(rotate_start);
    bool direction_unreachable = false;
    for (std::size_t a = 0; a < apertures.size() && !direction_unreachable; ++a) {
      const double aperture = apertures[a];
      const std::vector<PolygonSet>& profile = profiles[a];
      // The hand at offset 0: backed off until it clears Volume(o, U) (push-grasps), or with the
      // estimate at the middle depth of the direct-grasp region (direct grasps).
      double depth = 0;
      if (mode == GraspMode::kDirect) {
        if (!direct_depths[a]) continue;
        depth = *direct_depths[a];
      }
      const double back_off = std::max(0.0, hand.finger_length + options.back_off_margin - direction.lowest - depth);
      const double behind = mode == GraspMode::kPush ? back_off : depth;
      const HandPose X_WH_lateral0 = X_WH0 * geometry::Pose2<frames::Hand, frames::Hand>{0, -behind, 0};
      // U in that frame: positions map exactly; the hand's moves along its axes only translate it.
      const regions::OuterRegion<frames::Hand> u_in_hand0 = u_at_estimate.Translated({0, behind});
      // A capture test's necessary condition, for nothing: a pose whose footprint misses the
      // strip the fingers sweep, |x| < a/2 + finger radius + the object's bounding radius, is
      // never pushed between them (the palm, if wider, pushes it outside a finger), and neither
      // is it inside the direct-grasp region.
      const geometry::Box2d u_box0 = PositionsBox(u_in_hand0);
      const double reach = aperture / 2 + hand.finger_radius + object.shape.BoundingRadius();
      for (double offset : internal::LateralOffsets(0, -aperture, aperture, options.lateral_step)) {
        if (u_box0.min.x() - offset <= -reach || u_box0.max.x() - offset >= reach) continue;
        if (internal::PastDeadline(options)) {
          log.Failed(ActionStatus::kTimeLimit, internal::DeadlineReason(result.times.candidates));
          log.Into(result);
          return result;
        }
        ++result.times.candidates;
        const std::string where =
            internal::DirectionName(direction.angle) + ", aperture " + Metres(aperture) + ", offset " + Metres(offset);
        Clock::time_point start = Clock::now();
        Placement placement;
        placement.X_WH = X_WH_lateral0 * geometry::Pose2<frames::Hand, frames::Hand>{offset, 0, 0};
        const regions::OuterRegion<frames::Hand> u_in_hand = u_in_hand0.Translated({-offset, 0});
        if (mode == GraspMode::kPush) {
          const regions::MinimumPushDistance minimum =
              env.PushGraspCaptureOf(object, aperture).MinimumDistance(u_in_hand, options.max_push_distance);
          result.times.capture_ms += MsSince(start);
          if (!minimum.Succeeded()) continue;
          placement.distance = minimum.distance;
          placement.approach = options.approach_distance;
          placement.back_off = back_off;
        } else {
          const bool inside = regions::CertainlyInside(u_in_hand, direct_regions[a]);
          result.times.capture_ms += MsSince(start);
          if (!inside) continue;
          placement.approach = back_off + options.approach_distance;
        }
        const double d = placement.distance;
        const Eigen::Vector3d v(std::cos(direction.angle), std::sin(direction.angle), 0);
        // Cheapest refusals first: the goal test on nu's last region, the hand's profile against
        // avoidVol (2.5D), and only then the arm (IK, the most common refusal, and the costliest)
        // and Volume(o, nu) at every sampled travel.
        start = Clock::now();
        const auto nu_at = [&](const regions::PosesAfterTravel<frames::Hand>& during) {
          const HandPose X_WHs = placement.X_WH * geometry::Pose2<frames::Hand, frames::Hand>{0, during.travel, 0};
          return regions::PosesAfterTravel<frames::World>{during.travel, during.region.ChangedFrame(X_WHs)};
        };
        // nu's last region is the same in the hand at the end of every push (C(a, 0) and the
        // object in the hand): its footprint area, once per aperture, moves with the hand. Direct
        // grasps leave the object at U.
        bool in_goal = u_in_goal;
        if (mode == GraspMode::kPush) {
          if (!last_area_in_hand[a]) {
            const regions::OuterRegion<frames::Hand> last =
                env.PushGraspCaptureOf(object, aperture).UncertaintyDuringPush(0, 1).back().region;
            last_area_in_hand[a] = FootprintAreaOuter(object, last.ChangedFrame(HandPose{0, 0, 0}));
          }
          const HandPose X_WH_end = placement.X_WH * geometry::Pose2<frames::Hand, frames::Hand>{0, d, 0};
          in_goal = AreaCertainlyInGoal(object, last_area_in_hand[a]->Transformed(X_WH_end.ToExact()), support_z, goal);
        }
        result.times.capture_ms += MsSince(start);
        if (!in_goal) {
          log.Failed(ActionStatus::kNotInGoal, where + ": nu's last region is not certainly inside G");
          continue;
        }
        // The hand's pushing profile over approach and push (2.5D).
        start = Clock::now();
        Contacts contacts = SweptPiecesMeet(env, world, profile, placement.X_WH, -placement.approach, d, band_z0, band_z1);
        result.times.collision_ms += MsSince(start);
        const bool hand_free = contacts.Free();
        // A refused candidate is planned on only when it may be the best one kept (fewest
        // penetrated objects): its arm adds to them.
        if (!hand_free && !log.MayKeep(contacts.penetrated.size())) {
          log.Failed(ActionStatus::kCollidesWithAvoid, where + ": the hand meets avoidVol");
          continue;
        }

        // The arm: approach, push, lift, in either roll, with a path clear of the static scene.
        const HandPose X_WH_approach =
            placement.X_WH * geometry::Pose2<frames::Hand, frames::Hand>{0, -placement.approach, 0};
        ArmPath arm = PlanArmPath(env, world, X_WH_approach, pushing_z,
                                  {{"approach", v, placement.approach},
                                   {"push", v, d},
                                   {"lift", Eigen::Vector3d::UnitZ(), options.lift_height}},
                                  result.times, &warm);
        if (!arm.reached) {
          log.Failed(ActionStatus::kNoIk, where + ": " + arm.path.reason);
          // Nearby offsets and apertures need nearly the same arm poses.
          direction_unreachable = true;
          break;
        }
        if (arm.contacts.static_hit) {
          log.Failed(ActionStatus::kCollidesWithAvoid, where + ": the arm meets the static scene");
          continue;
        }
        contacts.Merge(arm.contacts, env.objects());
        if (!contacts.Free()) {
          log.Failed(ActionStatus::kCollidesWithAvoid,
                     where + (hand_free ? ": the arm meets avoidVol" : ": the hand meets avoidVol"));
          // nu would only add to the penetrated objects.
          log.Candidate(make_action(arm.path, {{0.0, object.uncertainty}}, direction, aperture, offset, placement,
                                    contacts));
          continue;
        }

        // nu along the push (direct grasps: the object does not move).
        start = Clock::now();
        std::vector<regions::PosesAfterTravel<frames::World>> nu{{0.0, object.uncertainty}};
        if (mode == GraspMode::kPush) {
          const int steps = std::max(1, static_cast<int>(std::ceil(d / options.nu_step)));
          for (const auto& during : env.PushGraspCaptureOf(object, aperture).UncertaintyDuringPush(d, steps))
            if (during.travel > 0) nu.push_back(nu_at(during));
        }
        result.times.capture_ms += MsSince(start);
        start = Clock::now();
        for (const auto& sample : nu) {
          // Every footprint lies within the bounding radius of its pose's position; the margin
          // covers the outer polygons' excess over the discs they bound.
          geometry::Box2d box = PositionsBox(sample.region);
          const double margin = 1.1 * object.shape.BoundingRadius() + 1e-3;
          box.min -= geometry::Vec2::Constant(margin);
          box.max += geometry::Vec2::Constant(margin);
          if (!world.MayMeet(box, support_z, support_z + object.shape.height())) continue;
          contacts.Merge(world.VolumeMeets(ObjectVolumeOuter(object, sample.region, support_z)), env.objects());
          if (contacts.avoid_hit) break;
        }
        result.times.collision_ms += MsSince(start);
        Action action = make_action(arm.path, std::move(nu), direction, aperture, offset, placement, contacts);
        if (contacts.Free()) {
          result.action = std::move(action);
          return result;
        }
        log.Failed(ActionStatus::kCollidesWithAvoid, where + ": Volume(o, nu) meets avoidVol");
        log.Candidate(std::move(action));
      }
    }
  }
  log.Into(result);
  return result;
}

}  // namespace

ActionResult PushGrasp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                       const regions::WorkspaceVolume& avoid) {
  return SearchGrasp(env, object, goal, avoid, GraspMode::kPush);
}

ActionResult DirectGrasp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                         const regions::WorkspaceVolume& avoid) {
  return SearchGrasp(env, object, goal, avoid, GraspMode::kDirect);
}

}  // namespace pushgrasp::planner
