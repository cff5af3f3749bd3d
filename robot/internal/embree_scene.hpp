#pragma once
/// The Embree glue of CollisionWorld: a device that reports errors through a callback (Embree's
/// minimal.cpp) and BVHs over axis-aligned boxes answering sphere queries. RAII throughout;
/// Embree's headers stay in embree_scene.cpp (only its opaque handle types are named here).

#include <memory>
#include <span>
#include <string>

#include "robot/internal/aabb.hpp"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace pushgrasp::robot::internal {

/// An Embree device whose error callback keeps the first error since the last ClearError().
/// Neither copyable nor movable (the callback holds its address).
class EmbreeDevice {
 public:
  /// Throws std::runtime_error with Embree's error code if Embree cannot create a device.
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDeviceTy* get() const { return device_; }
  /// "Embree error <code>: <message>" of the first error since ClearError(), or "".
  const std::string& Error() const { return error_; }
  void ClearError() { error_.clear(); }

 private:
  RTCDeviceTy* device_ = nullptr;
  std::string error_;
};

/// An Embree BVH over boxes (user geometry whose primitive bounds are the boxes rounded outward to
/// floats, so a float box contains its double box).
class BoxTree {
 public:
  /// Builds the BVH; `boxes` is read only while building. Throws std::runtime_error with the
  /// device's error if Embree reports one.
  BoxTree(EmbreeDevice& device, std::span<const Box> boxes);
  ~BoxTree();
  BoxTree(BoxTree&& other) noexcept;
  BoxTree& operator=(BoxTree&& other) noexcept;
  BoxTree(const BoxTree&) = delete;
  BoxTree& operator=(const BoxTree&) = delete;

  /// visit(user, k) for box k.
  using Visitor = void (*)(void* user, int box);

  /// Calls visit for every box whose float bounds meet the sphere (centre, radius) widened for the
  /// float rounding of the centre and of Embree's distance computations (rtcPointQuery), so every
  /// box that meets the exact sphere is visited; others may be too. Thread-safe (const).
  void VisitSphere(const Vec3& centre, double radius, Visitor visit, void* user) const;

 private:
  RTCSceneTy* scene_ = nullptr;
};

}  // namespace pushgrasp::robot::internal
