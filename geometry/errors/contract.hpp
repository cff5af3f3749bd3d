#pragma once
/// The one contract check of the project (STYLE.md, Errors, rule 1): a violated precondition is
/// a programmer's error and throws ContractViolation, which says what was required, why, and
/// where in the source the requirement stands.
///
///   PUSHGRASP_REQUIRE(aperture > 0, "aperture must be > 0, got " + std::to_string(aperture));
///
/// The message is evaluated only when the condition fails, so it may format freely. Untrusted
/// input (files, command lines) is not checked with this: it gets located diagnostics
/// (diagnostics.hpp) that name the file and line of the input, not of the source.

#include <stdexcept>
#include <string>
#include <utility>

namespace pushgrasp {

/// A violated precondition. An std::invalid_argument, so callers that catch bad arguments keep
/// working; what() is "message (requires `condition`, file:line)".
class ContractViolation : public std::invalid_argument {
 public:
  ContractViolation(std::string message, std::string condition, std::string file, int line)
      : std::invalid_argument(message + " (requires `" + condition + "`, " + file + ":" + std::to_string(line) + ")"),
        message_(std::move(message)),
        condition_(std::move(condition)),
        file_(std::move(file)),
        line_(line) {}

  /// What is wrong, as the caller would say it (names the argument and its value).
  const std::string& message() const { return message_; }
  /// The condition that failed, as written in the source.
  const std::string& condition() const { return condition_; }
  /// Source file (relative to the repository root) and line of the check.
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string message_, condition_, file_;
  int line_ = 0;
};

namespace internal {
[[noreturn]] inline void FailContract(std::string message, const char* condition, const char* file, int line) {
  throw ContractViolation(std::move(message), condition, file, line);
}
}  // namespace internal

}  // namespace pushgrasp

/// Throws pushgrasp::ContractViolation with `message` (a string expression, evaluated only on
/// failure) unless `condition` holds.
#define PUSHGRASP_REQUIRE(condition, message)                                                   \
  do {                                                                                          \
    if (!(condition)) ::pushgrasp::internal::FailContract((message), #condition, __FILE__, __LINE__); \
  } while (false)
