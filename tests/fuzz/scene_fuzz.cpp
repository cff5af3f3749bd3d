// Scene files (planner/io/scene_file.hpp): refused with located errors, or accepted with every
// number inside the documented physical ranges (geometry/physical_limits.hpp).

#include <cmath>
#include <numbers>

#include "geometry/physical_limits.hpp"
#include "planner/io/scene_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace pushgrasp;
using fuzz::Check;
using fuzz::Within;

void CheckShape(const mechanics::ObjectShape& shape, const std::string& name) {
  const bool cylinder = shape.kind() == mechanics::ObjectShape::Kind::kCylinder;
  const double lo = limits::kMinObjectSize, hi = limits::kMaxObjectSize;
  if (cylinder) {
    Check(Within(shape.radius(), lo, hi), name + ": cylinder radius out of range");
  } else {
    Check(Within(shape.size_x(), lo, hi) && Within(shape.size_y(), lo, hi), name + ": box side out of range");
  }
  Check(Within(shape.height(), lo, hi), name + ": height out of range");
}

void CheckScene(const planner::Scene& scene) {
  const double xy = limits::kMaxCoordinate;
  Check(!scene.supports.empty() && static_cast<int>(scene.supports.size()) <= limits::kMaxSceneSupports,
        "no support, or too many");
  for (const planner::SceneSupport& support : scene.supports) {
    for (const geometry::Vec2& p : support.ring) {
      Check(Within(p.x(), -xy, xy) && Within(p.y(), -xy, xy), "a support vertex out of range");
    }
    Check(static_cast<int>(support.ring.size()) <= limits::kMaxSupportVertices, "too many support vertices");
    Check(Within(support.height, -xy, xy), "the support height out of range");
  }
  Check(static_cast<int>(scene.obstacles.size()) <= limits::kMaxSceneObstacles, "too many obstacles");
  for (const planner::SceneObstacle& obstacle : scene.obstacles) {
    Check(obstacle.mesh.IsClosed() && !obstacle.mesh.triangles.empty(), obstacle.name + ": obstacle mesh not closed");
    const Eigen::AlignedBox3d bounds = obstacle.mesh.Bounds();
    Check(bounds.min().cwiseAbs().maxCoeff() <= xy && bounds.max().cwiseAbs().maxCoeff() <= xy,
          obstacle.name + ": obstacle out of range");
  }
  for (const planner::SceneObject& object : scene.objects) {
    CheckShape(object.shape, object.name);
    const regions::PoseGaussian& e = object.estimate;
    Check(Within(e.x, -xy, xy) && Within(e.y, -xy, xy), object.name + ": position out of range");
    Check(Within(e.theta, -std::numbers::pi, std::numbers::pi), object.name + ": yaw not wrapped");
    Check(Within(e.sigma_x, 0, limits::kMaxSigmaXy) && Within(e.sigma_y, 0, limits::kMaxSigmaXy) &&
              Within(e.sigma_theta, 0, limits::kMaxSigmaTheta),
          object.name + ": sigma out of range");
    Check(object.support < scene.supports.size(), object.name + ": no support");
    Check(Within(object.mass, 0, limits::kMaxObjectMass) && object.mass > 0, object.name + ": mass out of range");
    // The ranges capture regions are built for: PushRanges validates them (throws if not).
    const mechanics::PushParameterRanges ranges = planner::PushRanges(object);
    Check(ranges.mu_hi <= limits::kMaxFriction, object.name + ": mu out of range");
    // The first region operation a plan does with every object.
    Check(!planner::FootprintAtEstimateOuter(object).IsEmpty(), object.name + ": empty footprint");
  }
  Check(Within(scene.options.epsilon, 0, 1) && scene.options.epsilon > 0, "epsilon out of (0, 1)");
  Check(scene.options.uncertainty_slices >= 1 && scene.options.goal_slices >= 1, "no slices");
  Check(scene.GoalObject().name == scene.goal_object, "the goal is not an object");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Relative paths in the file (the robot section) resolve beside the shipped scenes.
  const std::string file = PUSHGRASP_SOURCE_DATA_DIR "/scenes/fuzz.yaml";
  const auto scene = fuzz::Loaded([&] { return planner::ParseScene(fuzz::Text(data, size), file); });
  if (scene) CheckScene(*scene);
  return 0;
}
