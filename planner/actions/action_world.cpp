#include "planner/actions/action_world.hpp"

#include <algorithm>
#include <numeric>

#include "robot/trajectory_checks.hpp"

namespace pushgrasp::planner {

void Contacts::Merge(const Contacts& other, const std::vector<ObjectState>& order) {
  static_hit = static_hit || other.static_hit;
  avoid_hit = avoid_hit || other.avoid_hit;
  std::vector<std::string> merged;
  for (const ObjectState& object : order) {
    const auto in = [&](const std::vector<std::string>& names) {
      return std::find(names.begin(), names.end(), object.name) != names.end();
    };
    if (in(penetrated) || in(other.penetrated)) merged.push_back(object.name);
  }
  penetrated = std::move(merged);
}

namespace {

bool VolumesMeet(const regions::WorkspaceVolume& a, const regions::WorkspaceVolume& b) {
  for (const regions::HeightBand& band : a.bands())
    if (b.Penetrates(band.area, band.z0, band.z1)) return true;
  return false;
}

}  // namespace

std::vector<std::string> FindPenetrated(const ActionEnvironment& env, const regions::WorkspaceVolume& volume,
                                        const std::string& acting) {
  std::vector<std::string> names;
  if (volume.IsEmpty()) return names;
  for (const ObjectState& object : env.objects()) {
    if (object.name == acting) continue;
    if (VolumesMeet(volume, env.UncertaintyVolumeOf(object))) names.push_back(object.name);
  }
  return names;
}

ActionWorld::ActionWorld(const ActionEnvironment& env, const std::string& acting, regions::WorkspaceVolume avoid)
    : env_(env), acting_(acting), avoid_(std::move(avoid)) {
  for (const StaticBody& body : env.statics()) world_.AddStatic(body.name, body.mesh);
  for (std::size_t i = 0; i < env.objects().size(); ++i) {
    const ObjectState& object = env.objects()[i];
    if (object.name == acting) continue;
    for (const regions::HeightBand& band : env.UncertaintyVolumeOf(object).bands()) {
      world_.AddObject(object.name, geometry::Prism(band.area.ToDoubles(), band.z0, band.z1));
      object_of_id_.push_back(static_cast<int>(i));
    }
  }
  int band_index = 0;
  for (const regions::HeightBand& band : avoid_.bands()) {
    world_.AddObject("avoid band " + std::to_string(band_index++),
                     geometry::Prism(band.area.ToDoubles(), band.z0, band.z1));
    object_of_id_.push_back(-1);
  }
  world_.SetRobot(env.arm().LinkMeshes());
  world_.Commit();
  const auto add_boxes = [&](const regions::WorkspaceVolume& volume) {
    for (const regions::HeightBand& band : volume.bands())
      for (const geometry::PolygonWithHoles2d& polygon : band.area.ToDoubles()) {
        geometry::Box2d box;
        for (const geometry::Vec2& p : polygon.outer) box.Extend(p);
        // ToDoubles rounds to nearest: widen by far more than that.
        box.min -= geometry::Vec2::Constant(1e-9);
        box.max += geometry::Vec2::Constant(1e-9);
        boxes_.push_back({box, band.z0, band.z1});
      }
  };
  add_boxes(avoid_);
  for (const ObjectState& object : env.objects())
    if (object.name != acting) add_boxes(env.UncertaintyVolumeOf(object));
  all_object_ids_.resize(object_of_id_.size());
  std::iota(all_object_ids_.begin(), all_object_ids_.end(), 0);
  check_motion_ = std::min(env.options().max_check_motion, robot::ThinnestBody(world_));
}

Contacts ActionWorld::ArmAlong(const std::vector<Eigen::VectorXd>& waypoints) const {
  const robot::CollisionWorld::Penetrations hits =
      robot::TrajectoryPenetrations(env_.arm(), world_, waypoints, check_motion_);
  Contacts contacts;
  contacts.static_hit = hits.static_hit;
  std::vector<bool> penetrated(env_.objects().size(), false);
  for (int id : hits.objects) {
    const int object = object_of_id_.at(id);
    if (object < 0) {
      contacts.avoid_hit = true;
    } else {
      penetrated[object] = true;
    }
  }
  for (std::size_t i = 0; i < penetrated.size(); ++i)
    if (penetrated[i]) contacts.penetrated.push_back(env_.objects()[i].name);
  return contacts;
}

namespace {

/// 0, n - 1, then the midpoints of ever finer halvings: every index in [0, n) once.
std::vector<std::size_t> CoarseToFine(std::size_t n) {
  std::vector<std::size_t> order;
  if (n == 0) return order;
  std::vector<bool> seen(n, false);
  const auto visit = [&](std::size_t i) {
    if (!seen[i]) {
      seen[i] = true;
      order.push_back(i);
    }
  };
  visit(0);
  visit(n - 1);
  std::size_t stride = 1;
  while (stride < n) stride *= 2;
  for (; stride >= 1; stride /= 2)
    for (std::size_t i = stride; i < n; i += 2 * stride) visit(i);
  return order;
}

}  // namespace

bool ActionWorld::ArmClearOfStatics(const std::vector<Eigen::VectorXd>& waypoints) const {
  const std::vector<Eigen::VectorXd> dense = robot::DenseConfigurations(env_.arm(), waypoints, check_motion_);
  for (std::size_t k : CoarseToFine(dense.size()))
    if (!world_.RobotIsFree(env_.arm().LinkPoses(dense[k]), all_object_ids_)) return false;
  return true;
}

bool ActionWorld::MayMeet(const geometry::Box2d& box, double z0, double z1) const {
  for (const BoxedBand& band : boxes_) {
    if (band.z1 <= z0 || z1 <= band.z0) continue;
    if (box.min.x() <= band.box.max.x() && band.box.min.x() <= box.max.x() && box.min.y() <= band.box.max.y() &&
        band.box.min.y() <= box.max.y())
      return true;
  }
  return false;
}

Contacts ActionWorld::VolumeMeets(const regions::WorkspaceVolume& volume) const {
  Contacts contacts;
  contacts.avoid_hit = VolumesMeet(volume, avoid_);
  contacts.penetrated = FindPenetrated(env_, volume, acting_);
  return contacts;
}

}  // namespace pushgrasp::planner
