#pragma once
/// The one shape of "this may fail, and here is why" for operations whose failure is an outcome,
/// not an error (STYLE.md, Errors, rule 3; OMPL's PlannerStatus): a status code and a reason.
/// IK, Cartesian paths, GoTo and the minimum push distance return results that derive from
/// Outcome<TheirStatus>, so every caller asks the same questions: Succeeded(), status, reason.

#include <string>

namespace pushgrasp {

/// `Status` is an enum class whose success value is `kSucceeded`; every other value names a way
/// of failing. `reason` is empty on success and says what stopped the operation otherwise
/// ("no IK solution within 1e-4 m after 31 attempts").
template <class Status>
struct Outcome {
  Status status = Status::kSucceeded;
  std::string reason;

  bool Succeeded() const { return status == Status::kSucceeded; }
  /// Marks the outcome failed with `why`.
  void Fail(Status failure, std::string why) {
    status = failure;
    reason = std::move(why);
  }
};

}  // namespace pushgrasp
