#pragma once
/// What every fuzz target shares: the one outcome a loader may have besides success (an
/// InputError, the located refusal users see), and the checks that turn a silent wrong answer
/// into a crash the fuzzer records. Anything else a loader throws is an internal error on an
/// input the user could write: the target aborts, and libFuzzer saves the input.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include "geometry/errors/diagnostics.hpp"

namespace pushgrasp::fuzz {

/// Prints `what` and aborts: the input is a finding.
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// An oracle check on an accepted input.
inline void Check(bool holds, const std::string& what) {
  if (!holds) Finding("accepted, but " + what);
}

inline bool Within(double value, double lo, double hi) { return std::isfinite(value) && lo <= value && value <= hi; }

inline std::string Text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

/// Runs `load` on one input: what it loaded when the input was accepted (the caller then checks
/// it), nullopt when it was refused with an InputError (or with `Refusal`, for loaders whose
/// contract names another exception); any other exception is a finding.
struct NoOtherRefusal {};
template <class Refusal = NoOtherRefusal, class Load>
auto Loaded(Load&& load) -> std::optional<decltype(load())> {
  try {
    return load();
  } catch (const InputError& refused) {
    // A refusal says what is wrong, on one line per problem (quoted text is escaped).
    for (const Diagnostic& d : refused.diagnostics()) {
      if (d.message.empty() || d.message.find('\n') != std::string::npos) {
        Finding("a diagnostic without a one-line message: '" + d.message + "'");
      }
    }
    return std::nullopt;
  } catch (const Refusal&) {
    return std::nullopt;
  } catch (const std::exception& e) {
    Finding(std::string("internal error: ") + e.what());
  } catch (...) {
    Finding("a non-standard exception");
  }
}

}  // namespace pushgrasp::fuzz
