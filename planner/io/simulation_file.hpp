#pragma once
/// The push simulation file loader: a small YAML file (data/simulations/*.yaml) describing one
/// straight push of one object by one pusher, for `pushgrasp simulate`. The format is documented
/// in planner/README.md ("Push simulation files").

#include <cstddef>
#include <optional>
#include <string>

#include "geometry/errors/diagnostics.hpp"
#include "geometry/planar.hpp"
#include "geometry/pose2.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/mechanics/push_simulator.hpp"
#include "regions/mechanics/pushing_model.hpp"

namespace pushgrasp::planner {

/// X_WP is the pose of the pusher frame (geometry::frames::Pusher, which moves with the pusher) at
/// push travel 0, origin at the motion's start; at travel s the pusher frame is X_WP * (0, s, 0).
using Pose2WP = geometry::Pose2<geometry::frames::World, geometry::frames::Pusher>;
using Pose2PO = geometry::Pose2<geometry::frames::Pusher, geometry::frames::Object>;

/// The fraction of the shape's bounding radius used as c for `pressure: point` (a point pressure
/// means c -> 0, which the limit surface cannot take).
inline constexpr double kPointPressureCFraction = 0.01;

/// A loaded push simulation. Lengths in metres, angles in radians, world frame unless named.
/// A Simulation returned by ParseSimulation/LoadSimulation satisfies every check listed there.
struct Simulation {
  enum class PusherKind { kCircle, kHand };

  std::string file{};  ///< the file name used in diagnostics
  mechanics::ObjectShape shape;
  geometry::Pose2WO X_WO;  ///< the object's start pose; theta wrapped to [-pi, pi]

  PusherKind pusher_kind = PusherKind::kCircle;
  double pusher_radius = 0;                     ///< kCircle: the disk's radius (> 0)
  std::string hand_file{};                      ///< kHand: the path, resolved against `file`'s directory
  std::optional<mechanics::HandGeometry> hand{};  ///< kHand: the loaded hand
  double aperture = 0;                          ///< kHand: the distance between the finger axes
  mechanics::PusherProfile pusher{};              ///< the pusher in P (the disk, or PushGraspProfile)

  geometry::Vec2 start = geometry::Vec2::Zero();  ///< where P's origin starts (world)
  geometry::Vec2 direction{0, 1};                  ///< unit push direction (world)
  double distance = 0;                             ///< push travel (> 0)

  double mu = 0;                                       ///< pusher-object friction (>= 0)
  std::optional<mechanics::PressureModel> pressure{};    ///< where c came from; nullopt when c was given
  double c = 0;                                        ///< the limit-surface constant used (> 0)
  geometry::Vec2 cof_offset = geometry::Vec2::Zero();  ///< centre of friction, object frame

  /// step and contact_tolerance from the file (or the defaults); max_travel = distance.
  mechanics::SimulationOptions options{};

  /// The pusher frame at travel 0 in the world: origin `start`, rotated so +y is `direction`.
  Pose2WP X_WP() const;
  /// The object's start pose in P.
  Pose2PO X_PO() const { return X_WP().Inverse() * X_WO; }
  /// The parameters SimulatePush takes.
  mechanics::PushParameters Parameters() const { return {mu, c, cof_offset}; }
};

/// "uniform", "rim" or "point".
std::string ToString(mechanics::PressureModel model);

/// Parses a simulation from YAML text. `file_name` locates diagnostics, and a relative hand
/// path is resolved against its directory. Throws InputError listing every problem
/// found, each at file:line:column of the offending node: YAML syntax errors; missing, unknown
/// (with a suggestion) or duplicate fields, and fields that do not belong to the pusher type;
/// values of the wrong type; values outside their ranges, with the range in the message (sizes,
/// positions, angles, radius and aperture, distance, mu and c against geometry/physical_limits.hpp;
/// c also at most the object's bounding radius; step and contact_tolerance against the constants
/// below); unknown object types, pusher types or pressure models; both or neither of pressure and
/// c; a zero direction vector; a cof_offset outside the footprint; a hand file that cannot be
/// loaded (a diagnostic at `pusher.hand`, followed by the hand file's own diagnostics); an
/// aperture outside the hand's limits (2 finger_radius, palm_width - 2 finger_radius] or one the
/// object does not fit through (cylinder: radius >= aperture/2 - finger_radius; box: its smaller
/// side >= aperture - 2 finger_radius); more than kMaxSimulationSteps steps; and a start pose
/// where the object penetrates the pusher by more than contact_tolerance (less kStartCheckMargin).
/// A hand file that cannot be read at all is reported at `pusher.hand` alone.
Simulation ParseSimulation(const std::string& text, const std::string& file_name);

/// Reads and parses the simulation file at `path` (diagnostics name `path`). Throws
/// InputError as ParseSimulation does, and also when the file cannot be read or
/// exceeds kMaxSimulationFileBytes.
Simulation LoadSimulation(const std::string& path);

/// Simulation files larger than this are rejected unread (one is a few hundred bytes).
inline constexpr std::size_t kMaxSimulationFileBytes = 1u << 20;
/// distance / step may not exceed this (a few microseconds per step: about 10 s at most).
inline constexpr double kMaxSimulationSteps = 1e6;

/// The range of options.step (m). The simulator shortens steps where contacts change or the object
/// turns fast, so that from about a centimetre on its own limits set every step (the shipped pushes
/// end the same at 1 cm, 1 m and 1e300 m): longer steps mean nothing.
inline constexpr double kMinSimulationStep = 1e-9;
inline constexpr double kMaxSimulationStep = 1e-2;
/// The range of options.contact_tolerance (m): above a nanometre, where rounding at the largest
/// accepted coordinates (ulp(200 m) = 2.8e-14 m) is negligible, and below the smallest object.
inline constexpr double kMinContactTolerance = 1e-9;
inline constexpr double kMaxContactTolerance = 1e-3;
/// The start-pose check refuses penetrations deeper than contact_tolerance less this (m): a bound
/// on the rounding of the check for every accepted input (object and pusher pose in the pusher
/// frame from world coordinates within limits::kMaxCoordinate, sizes within the physical limits),
/// so that the check is conservative: no start it passes penetrates by more than the tolerance.
inline constexpr double kStartCheckMargin = 1e-12;

}  // namespace pushgrasp::planner
