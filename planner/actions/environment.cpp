#include "planner/actions/environment.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "regions/volume.hpp"

namespace pushgrasp::planner {

namespace {

regions::CaptureLibrary::Options MemoryOnly() {
  regions::CaptureLibrary::Options options;
  options.disk = false;
  return options;
}

}  // namespace

ActionEnvironment::ActionEnvironment(robot::Arm arm, mechanics::HandGeometry hand, double payload,
                                     std::vector<robot::DisabledCollision> disabled_collisions,
                                     std::vector<regions::SupportSurface> supports, std::vector<StaticBody> statics,
                                     std::vector<ObjectState> objects, ActionOptions options,
                                     std::shared_ptr<regions::CaptureLibrary> captures)
    : arm_(std::move(arm)),
      hand_(std::move(hand)),
      payload_(payload),
      disabled_collisions_(std::move(disabled_collisions)),
      supports_(std::move(supports)),
      statics_(std::move(statics)),
      objects_(std::move(objects)),
      options_(std::move(options)),
      captures_(captures ? std::move(captures) : std::make_shared<regions::CaptureLibrary>(MemoryOnly())) {
  if (supports_.empty()) throw std::invalid_argument("ActionEnvironment: no support surface");
  std::set<std::string> names;
  for (const ObjectState& object : objects_) {
    if (object.support < 0 || object.support >= static_cast<int>(supports_.size()))
      throw std::invalid_argument("ActionEnvironment: object '" + object.name + "' rests on support " +
                                  std::to_string(object.support) + ", but there are " +
                                  std::to_string(supports_.size()));
    if (!names.insert(object.name).second)
      throw std::invalid_argument("ActionEnvironment: two objects are named '" + object.name + "'");
  }
  const robot::KinematicChain& chain = arm_.chain();
  home_ = Eigen::VectorXd(chain.Dof());
  for (int i = 0; i < chain.Dof(); ++i) {
    const double lo = chain.Lower()[i], hi = chain.Upper()[i];
    home_[i] = std::isfinite(lo) && std::isfinite(hi) ? (lo + hi) / 2 : 0.0;
  }
}

const ObjectState& ActionEnvironment::Object(const std::string& name) const {
  for (const ObjectState& object : objects_)
    if (object.name == name) return object;
  throw std::invalid_argument("ActionEnvironment: no object named '" + name + "'");
}

const regions::PushGraspCapture& ActionEnvironment::PushGraspCaptureOf(const ObjectState& object,
                                                                       double aperture) const {
  return captures_->PushGrasp(object.shape, hand_, aperture, object.ranges);
}

const regions::SweepCapture& ActionEnvironment::SweepCaptureOf(const ObjectState& object) const {
  return captures_->Sweep(object.shape, hand_, hand_.apertures.back(), object.ranges);
}

const regions::WorkspaceVolume& ActionEnvironment::UncertaintyVolumeOf(const ObjectState& object) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto found = volumes_.find(object.name);
    if (found != volumes_.end()) return *found->second;
  }
  auto volume = std::make_unique<regions::WorkspaceVolume>(
      ObjectVolumeOuter(object, object.uncertainty, supports_.at(object.support).z));
  const std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = volumes_[object.name];
  if (!slot) slot = std::move(volume);
  return *slot;
}

Eigen::Isometry3d ToolPoseOfHand(const geometry::Pose2<frames::World, frames::Hand>& X_WH, double z, HandRoll roll) {
  const double c = std::cos(X_WH.theta), s = std::sin(X_WH.theta);
  const double sign = roll == HandRoll::kToolXUp ? 1.0 : -1.0;
  Eigen::Matrix3d rotation;
  rotation.col(0) = sign * Eigen::Vector3d::UnitZ();      // tool x: up (or down)
  rotation.col(1) = sign * Eigen::Vector3d(c, s, 0);      // tool y: the hand's lateral x (or -x)
  rotation.col(2) = Eigen::Vector3d(-s, c, 0);     // tool z: the push direction, the hand's +y
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = rotation;
  X_WT.translation() = Eigen::Vector3d(X_WH.x, X_WH.y, z);
  return X_WT;
}

geometry::Pose2<frames::World, frames::Hand> HandFrame(const geometry::Vec2& origin, double direction) {
  // The hand's +y is R(theta) (0, 1) = (-sin theta, cos theta); pointing it at `direction` means
  // theta = direction - pi/2.
  return {origin.x(), origin.y(), geometry::WrapAngle(direction - M_PI / 2)};
}

namespace {

/// Regions of more slices than any uncertainty region has (a box's sweep band holds a slice per
/// capture slice, every orientation) are bounded by their projection dilated by the footprint's
/// bounding disk: one Minkowski sum instead of one per slice, and a superset of the footprint
/// volume (every footprint lies within the bounding radius of its pose's position).
constexpr std::size_t kManySlices = 32;

}  // namespace

geometry::PolygonSet FootprintAreaOuter(const ObjectState& object, const regions::OuterRegion<frames::World>& poses) {
  if (poses.slices().size() > kManySlices)
    return poses.Projection().DilatedByDisk(object.shape.BoundingRadius(), geometry::Bound::kOuter);
  return regions::FootprintVolumeOuter(object.shape, poses);
}

regions::WorkspaceVolume ObjectVolumeOuter(const ObjectState& object, const regions::OuterRegion<frames::World>& poses,
                                           double support_z) {
  if (poses.IsEmpty()) return {};
  return regions::WorkspaceVolume::Prism(FootprintAreaOuter(object, poses), support_z,
                                         support_z + object.shape.height());
}

bool CertainlyInGoal(const ObjectState& object, const regions::OuterRegion<frames::World>& nu_last, double support_z,
                     const GoalSpec& goal) {
  if (nu_last.IsEmpty()) return true;
  return AreaCertainlyInGoal(object, FootprintAreaOuter(object, nu_last), support_z, goal);
}

bool AreaCertainlyInGoal(const ObjectState& object, const geometry::PolygonSet& volume, double support_z,
                         const GoalSpec& goal) {
  if (volume.IsEmpty()) return true;
  const geometry::PolygonSet ngr = goal.ngr.AreaOverlapping(support_z, support_z + object.shape.height());
  if (!ngr.IsEmpty() && ngr.Intersects(volume)) return false;
  for (const regions::SupportSurface& support : goal.supports)
    if (support.z == support_z && support.area.Contains(volume)) return true;
  return false;
}

}  // namespace pushgrasp::planner
