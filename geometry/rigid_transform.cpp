#include "geometry/rigid_transform.hpp"

#include <cmath>

#include "geometry/internal/exact.hpp"

namespace pushgrasp::geometry {

using internal::FT;
using internal::RigidTransformImpl;

RigidTransform2::RigidTransform2() : impl_(std::make_shared<RigidTransformImpl>()) {}

RigidTransform2::RigidTransform2(std::shared_ptr<const RigidTransformImpl> impl) : impl_(std::move(impl)) {}

RigidTransform2::RigidTransform2(const Rotation2& rotation, const Vec2& translation) {
  auto impl = std::make_shared<RigidTransformImpl>();
  internal::ExactCosSin(rotation, &impl->cos, &impl->sin);
  impl->tx = FT(translation.x());
  impl->ty = FT(translation.y());
  impl_ = std::move(impl);
}

RigidTransform2 RigidTransform2::FromPose(double x, double y, double theta) {
  return RigidTransform2(Rotation2::Nearest(theta), Vec2(x, y));
}

RigidTransform2 RigidTransform2::Inverse() const {
  // p = R^T (p' - t)
  const RigidTransformImpl& a = *impl_;
  auto inv = std::make_shared<RigidTransformImpl>();
  inv->cos = a.cos;
  inv->sin = -a.sin;
  inv->tx = -(a.cos * a.tx + a.sin * a.ty);
  inv->ty = a.sin * a.tx - a.cos * a.ty;
  return RigidTransform2(std::move(inv));
}

RigidTransform2 RigidTransform2::operator*(const RigidTransform2& other) const {
  const RigidTransformImpl& a = *impl_;
  const RigidTransformImpl& b = *other.impl_;
  auto c = std::make_shared<RigidTransformImpl>();
  c->cos = a.cos * b.cos - a.sin * b.sin;
  c->sin = a.sin * b.cos + a.cos * b.sin;
  const internal::Point t = a.Apply(internal::Point(b.tx, b.ty));
  c->tx = t.x();
  c->ty = t.y();
  return RigidTransform2(std::move(c));
}

double RigidTransform2::Angle() const { return std::atan2(CGAL::to_double(impl_->sin), CGAL::to_double(impl_->cos)); }

Vec2 RigidTransform2::ApplyApprox(const Vec2& p) const { return internal::ToVec2(impl_->Apply(internal::ToPoint(p))); }

}  // namespace pushgrasp::geometry
