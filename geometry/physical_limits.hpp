#pragma once
/// The physical ranges pushgrasp accepts from its users (files and command lines). Values outside
/// them are refused where they enter, with the range in the message, so that nothing huge, tiny
/// or non-finite reaches the geometry: every computation below is meant for tabletop
/// manipulation, and each range is one the program meets in seconds (README, "Limits").
///
/// One place for all of them, so that the loaders and the CLI agree and the README can list them.

namespace pushgrasp::limits {

/// Sizes of objects: box sides, cylinder radii and heights (m). Below a millimetre the
/// simulator's 0.1 mm steps are no longer small; above a metre a box's traced capture region
/// costs minutes.
inline constexpr double kMinObjectSize = 1e-3;
inline constexpr double kMaxObjectSize = 1.0;

/// Dimensions of a hand: palm width, finger radius and length, wrist length, apertures (m).
inline constexpr double kMinHandSize = 1e-3;
inline constexpr double kMaxHandSize = 1.0;

/// Every coordinate of a position in the world: objects, support polygons, robot bases,
/// pusher starts (m). The workspace of one robot, with room to spare.
inline constexpr double kMaxCoordinate = 100.0;

/// Standard deviations of pose uncertainty: in x and y (m) and in the orientation (rad).
inline constexpr double kMaxSigmaXy = 1.0;
inline constexpr double kMaxSigmaTheta = 3.14159265358979323846;

/// Angles given by users (yaw, theta), before they are wrapped to [-pi, pi) (rad): large enough
/// for any angle written by hand, small enough that wrapping keeps its precision.
inline constexpr double kMaxAngle = 1e3;

/// Push and sweep distances (m).
inline constexpr double kMaxPushDistance = 1.0;

/// Vertices of a support polygon: the exact region operations are polynomial in this (the region
/// report of data/scenes/box_goal.yaml takes 3.7 s on a 64-vertex table, 6.4 s on 100, 40 s on
/// 1,000; planner/README.md, "Limits").
inline constexpr int kMaxSupportVertices = 64;

/// Objects in a scene: the region report unites every other object's volume, and its cost grows
/// with their number (box_goal's 7 objects repeated to 16: 5.6 s).
inline constexpr int kMaxSceneObjects = 16;

/// The shortest push or sweep distance (m): below a millimetre a capture region is a sliver on
/// the palm line, and at 2 nm its certified gap is infinite.
inline constexpr double kMinPushDistance = 1e-3;

/// Pusher-object friction coefficients: [0, this]. Real ones are below 2; the mechanics are
/// exact for any finite value, but sqrt(1 + mu^2) overflows near 1e154.
inline constexpr double kMaxFriction = 10.0;

/// Limit-surface constants c (m): [this, kMaxObjectSize] before the check against the object's
/// bounding radius; a tenth of the smallest object, below every default (a 1 mm cylinder: 0.33 mm).
inline constexpr double kMinLimitSurfaceC = 1e-4;

// ---- Robots: URDFs and collision meshes (robot/urdf_loader.hpp) ----

/// Lengths in a robot description (m): box sides, cylinder and sphere sizes, and the thickness of
/// a collision mesh are at least kMinRobotSize (a tenth of a millimetre: thinner is a modelling
/// error, and flat geometry has no inside to collide with); origins, prismatic joint limits and
/// how far a collision mesh reaches from its frame are at most kMaxRobotLength in magnitude.
inline constexpr double kMinRobotSize = 1e-4;
inline constexpr double kMaxRobotLength = 10.0;

/// Magnitude of a <mesh scale> factor (a negative factor mirrors the mesh): from micrometre-scaled
/// files to a million-fold enlargement, beyond which the scale is a typo.
inline constexpr double kMinMeshScale = 1e-6;
inline constexpr double kMaxMeshScale = 1e6;

/// Joint velocity limits (rad/s or m/s): the check resolution of trajectories divides by them.
inline constexpr double kMaxJointVelocity = 1e3;

/// Magnitude of a mimic joint's multiplier.
inline constexpr double kMaxMimicMultiplier = 1e3;

/// Norm of a joint axis before it is normalised.
inline constexpr double kMinAxisNorm = 1e-9;
inline constexpr double kMaxAxisNorm = 1e9;

// The command line (apps/pushgrasp, `pushgrasp capture` and `robot`). ------------------------

/// The certified gap asked of a cylinder's capture region (m): at most about 2,000 polygon
/// vertices at 0.1 mm, 20,000 at the finest (0.3 s).
inline constexpr double kMinCaptureTolerance = 1e-5;
inline constexpr double kMaxCaptureTolerance = 1e-2;

/// The longest side of a box whose sweep capture region is traced (m): the tracer's cost grows
/// with the box (README, "Limits"), and boxes too large to grasp (over 0.216 m for the shipped
/// hand) are the ones swept.
inline constexpr double kMaxSweptBoxSize = 0.3;

// Scenes: masses, support surfaces and static obstacles (planner/io/scene_file.hpp). ---------

/// Masses of objects (kg): (0, this]. Far above what any arm lifts; a typo beyond it.
inline constexpr double kMaxObjectMass = 100.0;

/// Sizes of static obstacles (m): box sides in [kMinObstacleSize, kMaxObstacleSize] (a shelf's
/// walls and boards, a cabinet).
inline constexpr double kMinObstacleSize = 1e-3;
inline constexpr double kMaxObstacleSize = 10.0;

/// Support surfaces and static obstacles in one scene: each support is a region operation per
/// object placed on it, each obstacle one collision check against every object.
inline constexpr int kMaxSceneSupports = 8;
inline constexpr int kMaxSceneObstacles = 32;

}  // namespace pushgrasp::limits
