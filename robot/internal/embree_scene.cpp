#include "robot/internal/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace pushgrasp::robot::internal {
namespace {

inline float RoundDown(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

inline float RoundUp(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

/// Embree user-geometry bounds: the box, rounded outward to floats.
void BoxBounds(const RTCBoundsFunctionArguments* args) {
  const Box& b = static_cast<const Box*>(args->geometryUserPtr)[args->primID];
  args->bounds_o->lower_x = RoundDown(b.lo[0]);
  args->bounds_o->lower_y = RoundDown(b.lo[1]);
  args->bounds_o->lower_z = RoundDown(b.lo[2]);
  args->bounds_o->upper_x = RoundUp(b.hi[0]);
  args->bounds_o->upper_y = RoundUp(b.hi[1]);
  args->bounds_o->upper_z = RoundUp(b.hi[2]);
}

/// What VisitSphere's point-query callback forwards to.
struct Visit {
  BoxTree::Visitor visit;
  void* user;
};

bool PointQueryCallback(RTCPointQueryFunctionArguments* args) {
  const Visit& v = *static_cast<const Visit*>(args->userPtr);
  v.visit(v.user, static_cast<int>(args->primID));
  return false;  // the query sphere is never shrunk
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) {
    throw std::runtime_error("CollisionWorld: Embree could not create a device (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  }
  rtcSetDeviceErrorFunction(
      device_,
      [](void* user, RTCError code, const char* message) {
        auto& error = *static_cast<std::string*>(user);
        if (error.empty()) error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
      },
      &error_);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

BoxTree::BoxTree(EmbreeDevice& device, std::span<const Box> boxes) {
  device.ClearError();
  RTCScene scene = rtcNewScene(device.get());
  RTCGeometry geometry = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_USER);
  void* data = const_cast<Box*>(boxes.data());
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned int>(boxes.size()));
  rtcSetGeometryUserData(geometry, data);
  rtcSetGeometryBoundsFunction(geometry, &BoxBounds, data);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  if (!device.Error().empty()) {
    rtcReleaseScene(scene);
    throw std::runtime_error(device.Error());
  }
  scene_ = scene;
}

BoxTree::~BoxTree() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

BoxTree::BoxTree(BoxTree&& other) noexcept : scene_(std::exchange(other.scene_, nullptr)) {}

BoxTree& BoxTree::operator=(BoxTree&& other) noexcept {
  if (this != &other) {
    if (scene_ != nullptr) rtcReleaseScene(scene_);
    scene_ = std::exchange(other.scene_, nullptr);
  }
  return *this;
}

void BoxTree::VisitSphere(const Vec3& centre, double radius, Visitor visit, void* user) const {
  RTCPointQuery query;
  query.x = static_cast<float>(centre.x());
  query.y = static_cast<float>(centre.y());
  query.z = static_cast<float>(centre.z());
  query.time = 0.0f;
  query.radius = RoundUp(radius * (1.0 + 1e-5) + 1e-5 * centre.cwiseAbs().maxCoeff() + 1e-30);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  Visit forward{visit, user};
  rtcPointQuery(scene_, &query, &context, &PointQueryCallback, &forward);
}

}  // namespace pushgrasp::robot::internal
