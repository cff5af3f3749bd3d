#pragma once
/// Internal to planner/actions: what the pushing actions' searches share (timing, failure
/// bookkeeping, the direction-ordering heuristic, lateral offsets).

#include <chrono>
#include <limits>
#include <string>
#include <vector>

#include "geometry/planar.hpp"
#include "geometry/polygon_set.hpp"
#include "planner/actions/action.hpp"
#include "planner/actions/environment.hpp"

namespace pushgrasp::planner::internal {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start);

/// "0.123 m".
std::string Metres(double value);

/// The directions k 2 pi / n, k = 0..n-1, as degrees for messages: "direction 40 deg".
std::string DirectionName(double angle);

/// Keeps the most informative failure of a search (a later test failing says more: the
/// ActionStatus order) and the candidate with the fewest penetrated objects.
/// Whether the options' deadline (ActionOptions::deadline) has passed.
bool PastDeadline(const ActionOptions& options);

/// The reason of a search stopped at the deadline after `candidates` candidates.
std::string DeadlineReason(int candidates);

class FailureLog {
 public:
  FailureLog(ActionStatus first, std::string reason) : status_(first), reason_(std::move(reason)) {}
  void Failed(ActionStatus status, std::string reason);
  /// Keeps `candidate` as the best if it penetrates fewer objects than the best so far.
  void Candidate(Action candidate);
  /// Whether a candidate penetrating at least `penetrated` objects could still be kept.
  bool MayKeep(std::size_t penetrated) const { return !best_ || penetrated < best_->penetrated.size(); }
  /// Writes the failure and the best candidate into `result`.
  void Into(ActionResult& result);

 private:
  ActionStatus status_;
  std::string reason_;
  std::optional<Action> best_;
};

/// A push direction and the numbers the search needs of it.
struct Direction {
  double angle = 0;   ///< rad, world
  int met = 0;        ///< other objects whose bounding disc the hand's swept band meets
  double lowest = 0;  ///< Volume(o, U)'s lowest extent along the direction, from the estimate
};

/// `count` directions over the circle, ordered by the number of other objects' bounding discs
/// (of their Volume(i, U(i))) that a band of half-width `half_width` along the direction meets,
/// from `behind` before the object's estimate to `ahead` beyond it (fewest first, then angle).
/// Only an order: every decision of the search is exact.
std::vector<Direction> OrderedDirections(const ActionEnvironment& env, const ObjectState& object, int count,
                                         double half_width, double behind, double ahead);

/// Offsets centre, centre + s, centre - s, centre + 2 s, ... within [lo, hi].
std::vector<double> LateralOffsets(double centre, double lo, double hi, double step);

}  // namespace pushgrasp::planner::internal
