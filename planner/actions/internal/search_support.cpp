#include "planner/actions/internal/search_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "regions/volume.hpp"

namespace pushgrasp::planner::internal {

using geometry::Vec2;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string Metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", value);
  return text;
}

std::string DirectionName(double angle) {
  return "direction " + std::to_string(static_cast<int>(std::lround(angle * 180 / M_PI))) + " deg";
}

namespace {

int Progress(ActionStatus status) {
  switch (status) {
    case ActionStatus::kNoAperture: return 0;
    case ActionStatus::kNotCapturable: return 1;
    case ActionStatus::kNotInGoal: return 2;
    case ActionStatus::kNoIk: return 3;
    case ActionStatus::kCollidesWithAvoid: return 4;
    case ActionStatus::kTimeLimit: return 6;  // says why the search ended, whatever came before
    default: return 5;
  }
}

}  // namespace

bool PastDeadline(const ActionOptions& options) {
  return options.deadline && std::chrono::steady_clock::now() >= *options.deadline;
}

std::string DeadlineReason(int candidates) {
  return "the time limit was reached after " + std::to_string(candidates) + " candidates";
}

void FailureLog::Failed(ActionStatus status, std::string reason) {
  // For people debugging a scene: every refused candidate, when PUSHGRASP_TRACE_CANDIDATES is set.
  static const bool trace = std::getenv("PUSHGRASP_TRACE_CANDIDATES") != nullptr;
  if (trace) std::fprintf(stderr, "refused: %s: %s\n", ToString(status).c_str(), reason.c_str());
  if (Progress(status) > Progress(status_)) {
    status_ = status;
    reason_ = std::move(reason);
  }
}

void FailureLog::Candidate(Action candidate) {
  if (!best_ || candidate.penetrated.size() < best_->penetrated.size()) best_ = std::move(candidate);
}

void FailureLog::Into(ActionResult& result) {
  result.Fail(status_, reason_);
  result.best_candidate = std::move(best_);
}

std::vector<Direction> OrderedDirections(const ActionEnvironment& env, const ObjectState& object, int count,
                                         double half_width, double behind, double ahead) {
  struct Disc {
    Vec2 centre;
    double radius;
  };
  std::vector<Disc> discs;
  for (const ObjectState& other : env.objects()) {
    if (other.name == object.name) continue;
    const geometry::Box2d box = env.UncertaintyVolumeOf(other).Footprint().Bounds();
    discs.push_back({(box.min + box.max) / 2, (box.max - box.min).norm() / 2});
  }
  std::vector<Vec2> points;
  for (const geometry::PolygonWithHoles2d& polygon :
       regions::FootprintVolumeOuter(object.shape, object.uncertainty).ToDoubles())
    points.insert(points.end(), polygon.outer.begin(), polygon.outer.end());

  std::vector<Direction> directions;
  for (int k = 0; k < count; ++k) {
    Direction direction;
    direction.angle = geometry::WrapAngle(2 * M_PI * k / count);
    const Vec2 v(std::cos(direction.angle), std::sin(direction.angle));
    const Vec2 x(v.y(), -v.x());
    direction.lowest = std::numeric_limits<double>::infinity();
    for (const Vec2& p : points) direction.lowest = std::min(direction.lowest, (p - object.estimate).dot(v));
    for (const Disc& disc : discs) {
      const Vec2 p = disc.centre - object.estimate;
      const double dx = std::max(0.0, std::abs(p.dot(x)) - half_width);
      const double dy = std::max({0.0, direction.lowest - behind - p.dot(v), p.dot(v) - ahead});
      if (dx * dx + dy * dy < disc.radius * disc.radius) ++direction.met;
    }
    directions.push_back(direction);
  }
  std::stable_sort(directions.begin(), directions.end(),
                   [](const Direction& a, const Direction& b) { return a.met < b.met; });
  return directions;
}

std::vector<double> LateralOffsets(double centre, double lo, double hi, double step) {
  std::vector<double> offsets;
  if (centre >= lo && centre <= hi) offsets.push_back(centre);
  for (int k = 1;; ++k) {
    const double up = centre + k * step, down = centre - k * step;
    if (up > hi + 1e-12 && down < lo - 1e-12) break;
    if (up <= hi + 1e-12) offsets.push_back(up);
    if (down >= lo - 1e-12) offsets.push_back(down);
  }
  return offsets;
}

}  // namespace pushgrasp::planner::internal
