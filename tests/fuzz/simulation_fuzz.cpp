// Push simulation files (planner/io/simulation_file.hpp): refused with located errors, or
// accepted with every number inside the documented ranges and a start without penetration.

#include <cmath>
#include <numbers>

#include "geometry/physical_limits.hpp"
#include "planner/io/simulation_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pushgrasp;
  using fuzz::Check;
  using fuzz::Within;
  // The hand files simulation files name (../hands/...) resolve beside the shipped simulations.
  const std::string file = PUSHGRASP_SOURCE_DATA_DIR "/simulations/fuzz.yaml";
  const auto loaded = fuzz::Loaded([&] { return planner::ParseSimulation(fuzz::Text(data, size), file); });
  if (!loaded) return 0;
  const planner::Simulation& sim = *loaded;
  const double xy = limits::kMaxCoordinate;
  Check(Within(sim.X_WO.x, -xy, xy) && Within(sim.X_WO.y, -xy, xy), "object position out of range");
  Check(Within(sim.X_WO.theta, -std::numbers::pi, std::numbers::pi), "object yaw not wrapped");
  Check(Within(sim.start.x(), -xy, xy) && Within(sim.start.y(), -xy, xy), "motion start out of range");
  Check(Within(sim.direction.norm(), 1 - 1e-9, 1 + 1e-9), "direction not a unit vector");
  Check(Within(sim.distance, 0, limits::kMaxPushDistance) && sim.distance > 0, "distance out of range");
  Check(Within(sim.mu, 0, 1e3), "mu not finite");
  Check(Within(sim.c, 0, 1e3) && sim.c > 0, "c not finite and positive");
  Check(Within(sim.shape.BoundingRadius(), 0, limits::kMaxObjectSize), "object larger than the limit");
  if (sim.pusher_kind == planner::Simulation::PusherKind::kCircle) {
    Check(Within(sim.pusher_radius, 0, limits::kMaxHandSize) && sim.pusher_radius > 0, "pusher radius out of range");
  }
  Check(sim.options.step > 0 && std::isfinite(sim.options.step), "step not finite and positive");
  Check(sim.distance / sim.options.step <= planner::kMaxSimulationSteps * (1 + 1e-9), "too many steps");
  return 0;
}
