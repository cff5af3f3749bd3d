#pragma once
/// Internal to apps/ (includes CLI11): the checks every number and file name on the command line
/// goes through, as CLI11 validators, so that a bad value is refused while parsing, before any
/// work, with the option and the accepted range in the message:
///   pushgrasp: error: --distance: must be a number in [0.001, 1] m, got '0'
/// A number must be the whole argument (no empty string, no trailing text), in decimal, finite
/// and inside its range; the ranges are those of geometry/physical_limits.hpp, which the file
/// loaders share.

#include <CLI/CLI.hpp>

#include <string>

namespace pushgrasp::apps {

/// A real number in [lo, hi]; `unit` ("m", "rad" or "") follows the range in messages, and
/// `what` (e.g. "YAW"), if given, names the value before "must".
CLI::Validator RealIn(double lo, double hi, const std::string& unit, const std::string& what = "");
/// An integer in [lo, hi].
CLI::Validator IntegerIn(long long lo, long long hi);

/// Object sizes (box sides, cylinder radii, heights): [kMinObjectSize, kMaxObjectSize] m.
CLI::Validator ObjectSize();
/// Hand dimensions and apertures: [kMinHandSize, kMaxHandSize] m.
CLI::Validator HandSize();
/// A coordinate of a position in the world: |x| <= kMaxCoordinate m.
CLI::Validator Coordinate(const std::string& what = "");
/// An angle as typed, before wrapping: |x| <= kMaxAngle rad.
CLI::Validator Angle(const std::string& what = "");
/// A push or sweep distance: [kMinPushDistance, kMaxPushDistance] m.
CLI::Validator PushDistance();
/// A friction coefficient: [0, kMaxFriction].
CLI::Validator Friction();
/// A limit-surface constant c: [kMinLimitSurfaceC, kMaxObjectSize] m.
CLI::Validator LimitSurfaceC();
/// The certified gap of a cylinder's capture region: [kMinCaptureTolerance, kMaxCaptureTolerance] m.
CLI::Validator CaptureTolerance();
/// A file name: not empty.
CLI::Validator FileName();

}  // namespace pushgrasp::apps
