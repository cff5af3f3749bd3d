#pragma once
// Helpers for the loader tests: edit a base document in one place, collect a loader's
// diagnostics, show them.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "geometry/errors/diagnostics.hpp"

namespace pushgrasp::testing {

/// `base` with the single occurrence of `from` replaced by `to`; a test failure naming `what`
/// (e.g. "scene") if `from` does not occur exactly once.
inline std::string EditedOnce(const std::string& base, const std::string& from, const std::string& to,
                              const std::string& what) {
  std::string text = base;
  const std::size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' does not occur exactly once in the base " << what;
    return text;
  }
  return text.replace(at, from.size(), to);
}

/// The diagnostics `parse()` throws as pushgrasp::InputError (empty if it loads).
template <class Parse>
std::vector<pushgrasp::Diagnostic> DiagnosticsOf(Parse parse) {
  try {
    parse();
  } catch (const pushgrasp::InputError& e) {
    return e.diagnostics();
  }
  return {};
}

/// One diagnostic per line.
inline std::string Joined(const std::vector<pushgrasp::Diagnostic>& diagnostics) {
  std::string joined;
  for (const pushgrasp::Diagnostic& d : diagnostics) joined += d.ToString() + "\n";
  return joined;
}

}  // namespace pushgrasp::testing
