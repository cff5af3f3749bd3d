#include "apps/pushgrasp/arguments.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "geometry/physical_limits.hpp"

namespace pushgrasp::apps {

namespace {

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// "got '1e308'", or "got an empty argument".
std::string Got(const std::string& text) { return text.empty() ? "got an empty argument" : "got '" + text + "'"; }

/// Whether `text` is entirely one number of type T (a leading '+' allowed), stored in `value`.
template <class T>
bool ParseWhole(const std::string& text, T& value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  const std::from_chars_result parsed = std::from_chars(first, last, value);
  return parsed.ec == std::errc() && parsed.ptr == last;
}

}  // namespace

CLI::Validator RealIn(double lo, double hi, const std::string& unit, const std::string& what) {
  const std::string range = "[" + Number(lo) + ", " + Number(hi) + "]" + (unit.empty() ? "" : " " + unit);
  const std::string subject = what.empty() ? "" : what + " ";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        if (ParseWhole(text, value) && std::isfinite(value) && lo <= value && value <= hi) return "";
        return subject + "must be a number in " + range + ", " + Got(text);
      },
      range);
}

CLI::Validator IntegerIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long value = 0;
        if (ParseWhole(text, value) && lo <= value && value <= hi) return "";
        return "must be an integer in " + range + ", " + Got(text);
      },
      range);
}

CLI::Validator ObjectSize() { return RealIn(limits::kMinObjectSize, limits::kMaxObjectSize, "m"); }
CLI::Validator HandSize() { return RealIn(limits::kMinHandSize, limits::kMaxHandSize, "m"); }
CLI::Validator Coordinate(const std::string& what) {
  return RealIn(-limits::kMaxCoordinate, limits::kMaxCoordinate, "m", what);
}
CLI::Validator Angle(const std::string& what) { return RealIn(-limits::kMaxAngle, limits::kMaxAngle, "rad", what); }
CLI::Validator PushDistance() { return RealIn(limits::kMinPushDistance, limits::kMaxPushDistance, "m"); }
CLI::Validator Friction() { return RealIn(0, limits::kMaxFriction, ""); }
CLI::Validator LimitSurfaceC() { return RealIn(limits::kMinLimitSurfaceC, limits::kMaxObjectSize, "m"); }
CLI::Validator CaptureTolerance() {
  return RealIn(limits::kMinCaptureTolerance, limits::kMaxCaptureTolerance, "m");
}

CLI::Validator FileName() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "needs a file name" : ""; },
                        "");
}

}  // namespace pushgrasp::apps
