#pragma once
/// printf-style formatting for failure reasons and contract messages inside robot/ (reasons
/// carry numbers: "waypoint 3 of 20: joint 4 would move 0.35 rad").

#include <cstdarg>
#include <cstdio>
#include <string>

namespace pushgrasp::robot::internal {

/// The text std::printf(format, ...) would print.
[[gnu::format(printf, 1, 2)]] inline std::string Printf(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  const int size = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string text(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  if (size > 0) std::vsnprintf(text.data(), text.size() + 1, format, again);
  va_end(again);
  return text;
}

}  // namespace pushgrasp::robot::internal
