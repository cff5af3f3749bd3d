// A focused search for counterexamples to traced box capture regions (issue 9): where a traced
// region could be wrong is next to its traced boundary (the top: the capture line; the bottom is
// exact geometry) and at orientations the tracer did not simulate. So starts are drawn within
// kBand below the region's top, at orientations halfway between the traced theta samples, and each is simulated at every parameter extreme with fixed 0.1 mm
// steps (the tracer's own simulations take adaptive steps). The region decisions use (shrunk by
// the tracing's theta margin) must have no counterexample; the region as traced (no theta
// margin) is searched the same way and its failure rate reported, which is what the margin is
// for.
//
// PUSHGRASP_COUNTEREXAMPLE_SAMPLES sets the starts per region and case (default 50: a few
// hundred in all, as CI runs it; 2,500 gives the nightly-size 10,000 per kind of region). Each
// start first finds its x's worst traced orientation (41 capture lines at 4 extremes).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "regions/box_capture.hpp"
#include "regions/capture_region.hpp"
#include "regions/mechanics/push_simulator.hpp"
#include "regions/sweep_capture.hpp"
#include "support/hand.hpp"
#include "support/sampling.hpp"

namespace pushgrasp::regions {
namespace {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushOutcome;
using mechanics::PushParameterRanges;
using mechanics::PushParameters;
using mechanics::PusherProfile;
using mechanics::SimulationOptions;
using mechanics::SimulationResult;
using testing::Uniform;

/// Starts lie at most this far inside the region's boundary (m).
constexpr double kBand = 3e-3;

int SamplesPerRegion() {
  const char* text = std::getenv("PUSHGRASP_COUNTEREXAMPLE_SAMPLES");
  return text ? std::max(1, std::atoi(text)) : 50;
}

struct Start {
  double x, y, theta;
};

/// An orientation halfway between the traced orientation of `slice` where T(x) is smallest and a
/// neighbour (BoxCapture traces a grid of theta_step cells and each cell's middle, so samples are
/// theta_step / 2 apart), jittered by a sixteenth of that spacing: where a dip between samples
/// would first show.
double BetweenTracedSamples(const BoxCapture& tracer, const ThetaInterval& slice, double x, std::mt19937_64& rng) {
  const double theta_step = tracer.options().theta_step;
  const int cells = std::max(1, static_cast<int>(std::ceil(slice.Width() / theta_step - 1e-9)));
  const double spacing = slice.Width() / (2 * cells);
  double worst_theta = slice.lo, worst = INFINITY;
  for (int j = 0; j <= 2 * cells; ++j) {
    const double theta = slice.lo + spacing * j;
    const double t = tracer.CaptureLine(x, theta);
    if (t < worst) worst = t, worst_theta = theta;
  }
  const double side = std::uniform_int_distribution<int>(0, 1)(rng) ? 0.5 : -0.5;
  const double theta = worst_theta + side * spacing + Uniform(rng, -spacing / 16, spacing / 16);
  return std::clamp(theta, slice.lo, slice.hi);
}

/// The top of `xy`'s vertical cross-section at x (the traced capture line, lowered by the
/// margins), to 1 µm, or nullopt if the line x misses `xy`. The bottom of a capture region is
/// exact geometry (the front region); the top is where tracing could be wrong.
std::optional<double> TopAt(const geometry::PolygonSet& xy, const geometry::Box2d& box, double x) {
  constexpr double kScan = 5e-4;
  for (double y = box.max.y(); y >= box.min.y(); y -= kScan) {
    if (!xy.ContainsPoint({x, y})) continue;
    double inside = y, outside = y + kScan;
    while (outside - inside > 1e-6) {
      const double mid = (inside + outside) / 2;
      (xy.ContainsPoint({x, mid}) ? inside : outside) = mid;
    }
    return inside;
  }
  return std::nullopt;
}

/// `count` starts in `xy` at most kBand below its top (uniform in x over `xy`'s extent, then in
/// the band), at orientations between traced samples.
std::vector<Start> StartsBelowTheTop(const geometry::PolygonSet& xy, const ThetaInterval& slice, const BoxCapture& tracer,
                                     int count, std::mt19937_64& rng) {
  const geometry::Box2d box = xy.Bounds();
  std::vector<Start> starts;
  while (static_cast<int>(starts.size()) < count) {
    const double x = Uniform(rng, box.min.x(), box.max.x());
    const std::optional<double> top = TopAt(xy, box, x);
    if (!top) continue;
    const double y = *top - Uniform(rng, 0, kBand);
    if (!xy.ContainsPoint({x, y})) continue;  // the region was thinner than the band here
    starts.push_back({x, y, BetweenTracedSamples(tracer, slice, x, rng)});
  }
  return starts;
}

/// What one search found.
struct Search {
  int starts = 0;
  int failures = 0;
  std::string examples;  ///< the first few failures, ready to paste into a regression test
};

/// Simulates every start at every extreme for `travel`; a start fails if `kept` refuses one.
template <class Kept>
Search SimulateStarts(const std::vector<Start>& starts, const ObjectShape& shape, const PusherProfile& profile,
                      const PushParameterRanges& ranges, double travel, Kept kept) {
  SimulationOptions options;  // fixed 0.1 mm steps
  options.record_trajectory = false;
  options.max_travel = travel;
  Search search;
  for (const Start& s : starts) {
    ++search.starts;
    for (const PushParameters& params : ranges.Extremes()) {
      const SimulationResult r = mechanics::SimulatePush(shape, {0, s.x, s.y, s.theta}, profile, params, options);
      if (kept(r)) continue;
      if (search.failures++ < 5) {
        std::ostringstream why;
        why.precision(17);
        why << "start (" << s.x << ", " << s.y << ", " << s.theta << ") mu " << params.mu << " c " << params.c << ": "
            << mechanics::ToString(r.outcome) << ", first contact at " << r.first_contact_travel << "\n";
        search.examples += why.str();
      }
      break;
    }
  }
  return search;
}

struct Case {
  double aperture, distance;
  ThetaInterval theta;  ///< orientations of the slice searched (one slice of the default 36)
};

const ObjectShape kBox = ObjectShape::Box(0.10, 0.06, 0.20);

/// Searches `region_at(d)`'s slice over `c.theta` for decisions, and the traced region (the one
/// for d + theta margin, since the margin lowers T), reporting both.
template <class RegionAt, class Kept>
void SearchCase(const Case& c, PushAction action, RegionAt region_at, const PusherProfile& profile, Kept kept,
                std::mt19937_64& rng) {
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kBox);
  // The tracer the regions were built with (default options), to find each x's worst orientation.
  const BoxCapture tracer(kBox, testing::BarrettLikeHand(), c.aperture, ranges, {},
                          action);
  const auto decided = region_at(c.distance);
  ASSERT_TRUE(decided.Traced());
  const TracingTolerance tracing = *decided.tracing;
  ASSERT_GT(tracing.theta_margin, 0.0);
  const auto traced = region_at(c.distance + tracing.theta_margin);
  ASSERT_EQ(decided.region.slices().size(), 1u);
  ASSERT_EQ(traced.region.slices().size(), 1u);
  const Slice& decided_slice = decided.region.slices()[0];
  const Slice& traced_slice = traced.region.slices()[0];
  ASSERT_FALSE(decided_slice.xy.IsEmpty());
  // The margin shrinks the region: decisions use a subset of what was traced.
  EXPECT_TRUE(traced_slice.xy.Contains(decided_slice.xy));

  const int n = SamplesPerRegion();
  const Search for_decisions = SimulateStarts(
      StartsBelowTheTop(decided_slice.xy, decided_slice.theta, tracer, n, rng), kBox, profile, ranges,
      c.distance, [&](const SimulationResult& r) { return kept(r, c.distance); });
  const Search as_traced = SimulateStarts(
      StartsBelowTheTop(traced_slice.xy, traced_slice.theta, tracer, n, rng), kBox, profile, ranges,
      c.distance, [&](const SimulationResult& r) { return kept(r, c.distance); });
  std::cout << (action == PushAction::kSweep ? "sweep" : "push-grasp") << " a = " << c.aperture << ", d = " << c.distance << ", slice [" << decided_slice.theta.lo
            << ", " << decided_slice.theta.hi << "]: " << for_decisions.failures << " of " << for_decisions.starts
            << " starts within 3 mm of the top fail (shrunk by " << tracing.theta_margin * 1e3 << " mm); as traced "
            << as_traced.failures << " of " << as_traced.starts << "\n";
  EXPECT_EQ(for_decisions.starts, n);
  EXPECT_EQ(for_decisions.failures, 0) << for_decisions.examples;
}

TEST(BoxCounterexampleSearch, PushGraspRegionsHoldNearTheirBoundaryBetweenTracedOrientations) {
  const HandGeometry hand = testing::BarrettLikeHand();
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kBox);
  std::mt19937_64 rng(91);
  // Flush with the long side, near the diagonal, and near the short side at the widest aperture.
  for (const Case& c : {Case{0.16, 0.15, {0.01, 0.16}}, Case{0.16, 0.12, {0.54, 0.68}},
                        Case{0.24, 0.12, {1.23, 1.38}}}) {
    const PushGraspCapture capture(kBox, hand, c.aperture, ranges);
    SearchCase(
        c, PushAction::kPushGrasp, [&](double d) { return capture.RegionOver(d, c.theta); }, hand.PushGraspProfile(c.aperture),
        [](const SimulationResult& r, double d) {
          return r.outcome == PushOutcome::kCaptured && r.capture_travel <= d;
        },
        rng);
  }
}

TEST(BoxCounterexampleSearch, SweepRegionsHoldNearTheirBoundaryBetweenTracedOrientations) {
  const HandGeometry hand = testing::BarrettLikeHand();
  const SweepCapture sweep(kBox, hand, 0.16, PushParameterRanges::Defaults(kBox));
  std::mt19937_64 rng(92);
  const Case c{0.16, 0.12, {0.54, 0.68}};
  SearchCase(
      c, PushAction::kSweep, [&](double d) { return sweep.RegionOver(d, c.theta); }, hand.SweepProfile(0.16),
      [](const SimulationResult& r, double d) {
        return r.outcome == PushOutcome::kMaxTravel && r.first_contact_travel <= d;
      },
      rng);
}

}  // namespace
}  // namespace pushgrasp::regions
