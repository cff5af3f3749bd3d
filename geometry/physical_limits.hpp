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

/// Vertices of a support polygon: the exact region operations are polynomial in this.
inline constexpr int kMaxSupportVertices = 1000;

// The command line (apps/pushgrasp, `pushgrasp capture` and `robot`). ------------------------

/// The shortest push or sweep distance (m): below a millimetre a capture region is a sliver on
/// the palm line, and at 2 nm its certified gap is infinite.
inline constexpr double kMinPushDistance = 1e-3;

/// Pusher-object friction coefficients: [0, this]. Real ones are below 2; the mechanics are
/// exact for any finite value, but sqrt(1 + mu^2) overflows near 1e154.
inline constexpr double kMaxFriction = 10.0;

/// Limit-surface constants c (m): [this, kMaxObjectSize] before the check against the object's
/// bounding radius; a tenth of the smallest object, below every default (a 1 mm cylinder: 0.33 mm).
inline constexpr double kMinLimitSurfaceC = 1e-4;

/// The certified gap asked of a cylinder's capture region (m): at most about 2,000 polygon
/// vertices at 0.1 mm, 20,000 at the finest (0.3 s).
inline constexpr double kMinCaptureTolerance = 1e-5;
inline constexpr double kMaxCaptureTolerance = 1e-2;

/// The longest side of a box whose sweep capture region is traced (m): the tracer's cost grows
/// with the box (README, "Limits": 37 s of CPU time at 0.2 m, over 7 minutes at 1 m).
inline constexpr double kMaxSweptBoxSize = 0.2;

}  // namespace pushgrasp::limits
