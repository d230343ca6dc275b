// Simulated perception: ray tests from the head camera to a grid of points in each object,
// and the head pointing helper.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/world/world.hpp"
#include "world_impl.hpp"

namespace cutpour {
namespace {

void check(const PerceptionOptions& o) {
  if (!(o.fov_x_deg > 0 && o.fov_x_deg < 180 && o.fov_y_deg > 0 && o.fov_y_deg < 180))
    throw InputError("field of view must be within (0, 180) degrees");
  if (!(o.min_visible >= 0 && o.min_visible <= 1))
    throw InputError(fmt::format("min_visible {} is out of range [0, 1]", o.min_visible));
  if (o.samples_per_axis < 1 || o.samples_per_axis > 20)
    throw InputError(
        fmt::format("samples_per_axis {} is out of range [1, 20]", o.samples_per_axis));
  if (!(o.max_range > 0 && o.max_range <= 100))
    throw InputError(fmt::format("max_range {} m is out of range (0, 100]", o.max_range));
}

}  // namespace

namespace {

/// The closest hit of a ray from the camera, ignoring the bodies the camera sits in (the head's
/// own shapes cannot hide what is in front of the lens; a ray starting inside a box hits it at
/// fraction 0 or not at all, depending on the broadphase's order).
struct LensRay : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (!ClosestRayResultCallback::needsCollision(proxy)) return false;
    const auto* o = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    btVector3 lo, hi;
    o->getCollisionShape()->getAabb(o->getWorldTransform(), lo, hi);
    return !(m_rayFromWorld.x() >= lo.x() && m_rayFromWorld.x() <= hi.x() &&
             m_rayFromWorld.y() >= lo.y() && m_rayFromWorld.y() <= hi.y() &&
             m_rayFromWorld.z() >= lo.z() && m_rayFromWorld.z() <= hi.z());
  }
};

}  // namespace

double World::visible_fraction(const std::string& object, const PerceptionOptions& options) const {
  check(options);
  const Impl& m = *impl_;
  const ObjectEntry& e = m.entry(object);
  const Pose map_T_cam = link_pose(options.camera_frame);
  const Pose cam_T_map = map_T_cam.inverse();
  const Pose map_T_obj = from_bt(e.body->body->getWorldTransform());
  const double tan_x = std::tan(options.fov_x_deg * std::numbers::pi / 360);
  const double tan_y = std::tan(options.fov_y_deg * std::numbers::pi / 360);
  const int n = options.samples_per_axis;
  const btVector3 from = to_bt(Vec3(map_T_cam.translation()));
  m.sync_robot_aabbs();  // the rays find bodies through the broadphase
  const double beyond = e.size.norm();
  int visible = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 local = (Vec3(i, j, k).array() + 0.5) / n - 0.5;
        const Vec3 p =
            map_T_obj * (e.piece ? e.piece->inside(local) : Vec3(local.cwiseProduct(e.size)));
        const Vec3 c = cam_T_map * p;
        if (c.z() <= 0 || c.z() > options.max_range || std::abs(c.x()) > tan_x * c.z() ||
            std::abs(c.y()) > tan_y * c.z())
          continue;
        // Through the point and on, so that a ray into an open container hits its inside.
        const Vec3 dir = (p - map_T_cam.translation()).normalized();
        const btVector3 to = to_bt(Vec3(p + dir * beyond));
        LensRay hit(from, to);
        m.world.rayTest(from, to, hit);
        if (hit.hasHit() && hit.m_collisionObject->getUserPointer() == e.body.get()) ++visible;
      }
  return static_cast<double>(visible) / (n * n * n);
}

std::vector<Detection> World::detect(const PerceptionQuery& query,
                                     const PerceptionOptions& options) const {
  check(options);
  const Impl& m = *impl_;
  if (query.type) m.knowledge.type(*query.type);
  std::vector<Detection> out;
  for (const ObjectEntry& e : m.objects) {
    if (query.name && e.name != *query.name) continue;
    if (query.type && !m.knowledge.is_a(e.type, *query.type)) continue;
    const double f = visible_fraction(e.name, options);
    if (f + 1e-12 >= options.min_visible)
      out.push_back({e.name, e.type, from_bt(e.body->body->getWorldTransform()), e.size, f});
  }
  if (out.empty())
    throw Failure(
        FailureKind::PerceptionObjectNotFound,
        fmt::format("no object of type '{}' named '{}' is visible from {}",
                    query.type.value_or("any"), query.name.value_or("any"), options.camera_frame));
  std::sort(out.begin(), out.end(),
            [](const Detection& x, const Detection& y) { return x.name < y.name; });
  return out;
}

HeadAngles World::look_at(const Vec3& target) const {
  if (!target.allFinite()) throw InputError("look_at target is not finite");
  const Impl& m = *impl_;
  const int pan_i = m.model.position_index(m.wm.config().head_pan_joint);
  const int tilt_i = m.model.position_index(m.wm.config().head_tilt_joint);
  const Joint& pan_j = m.model.actuated_joint(pan_i);
  const Joint& tilt_j = m.model.actuated_joint(tilt_i);
  const Pose base_T_map = planar_pose(m.state.base.x, m.state.base.y, m.state.base.yaw).inverse();
  const Vec3 t_base = base_T_map * target;
  JointPositions q = m.state.joints;
  // Fixed-point iteration: the camera is offset from the pan and tilt axes by a few cm.
  for (int it = 0; it < 30; ++it) {
    const Vec3 c = m.model.link_pose(q, m.wm.config().camera_frame).inverse() * t_base;
    const double d_pan = -std::atan2(c.x(), c.z());
    const double d_tilt = std::atan2(c.y(), std::hypot(c.x(), c.z()));
    q[pan_i] = wrap_angle(q[pan_i] + d_pan);
    q[tilt_i] += d_tilt;
    if (std::abs(d_pan) + std::abs(d_tilt) < 1e-10) break;
  }
  HeadAngles h{q[pan_i], q[tilt_i], true};
  h.within_limits = h.pan >= pan_j.lower && h.pan <= pan_j.upper && h.tilt >= tilt_j.lower &&
                    h.tilt <= tilt_j.upper;
  h.pan = std::clamp(h.pan, pan_j.lower, pan_j.upper);
  h.tilt = std::clamp(h.tilt, tilt_j.lower, tilt_j.upper);
  return h;
}

HeadAngles World::point_head_at(const Vec3& target) {
  const HeadAngles h = look_at(target);
  JointPositions q = impl_->state.joints;
  q[impl_->model.position_index(model().config().head_pan_joint)] = h.pan;
  q[impl_->model.position_index(model().config().head_tilt_joint)] = h.tilt;
  set_joints(q);
  return h;
}

}  // namespace cutpour
