#pragma once
/// The expected outcome of a planning problem (tests/regression/<case>/expected.yaml): which
/// planner, the plan's status, and what the plan must and must not move. `pushgrasp plan
/// --expect` checks a plan against it. Format (tests/regression/README.md):
///
///   planner: pushing          # required: pushing | pick-and-place
///   status: found             # required: found | no_plan | time_limit
///   moves: [box, dumbbell]    # optional: exactly these objects are moved before the goal's grasp
///   moved_by: {box: sweep}    # optional: the action kind each named object is moved by
///   max_moves: 2              # optional: at most this many objects moved before the goal
///   failure_contains: "..."   # optional: without a plan, the reason contains this text

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/actions/action.hpp"
#include "planner/reconfigure.hpp"

namespace pushgrasp::planner {

struct PlanExpectation {
  std::string file;  ///< where it was read (for messages)
  PlannerKind planner = PlannerKind::kPushing;
  PlanStatus status = PlanStatus::kFound;
  std::optional<std::vector<std::string>> moves;
  std::map<std::string, ActionKind> moved_by;
  std::optional<int> max_moves;
  std::optional<std::string> failure_contains;
};

/// Parses an expectation from YAML text; `file_name` locates diagnostics. Throws InputError
/// listing every problem (syntax, unknown or duplicate keys, bad values), each at its node.
PlanExpectation ParsePlanExpectation(const std::string& text, const std::string& file_name);

/// Reads and parses the file at `path`; also throws InputError when it cannot be read or
/// exceeds kMaxExpectationFileBytes.
PlanExpectation LoadPlanExpectation(const std::string& path);

inline constexpr std::size_t kMaxExpectationFileBytes = 1u << 16;

/// What `plan` does not meet of `expected` (empty: all of it). The objects "moved" are those of
/// every step but the last (the goal's grasp).
std::vector<std::string> UnmetExpectations(const PlanExpectation& expected, const Plan& plan);

}  // namespace pushgrasp::planner
