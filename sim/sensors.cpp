#include "sim/sensors.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "core/attitude.h"
#include "sim/world.h"

namespace locomod::sim {
namespace {

// Contacts deeper than this (signed distance) count as touching; Bullet keeps points up to
// its breaking threshold, slightly apart.
constexpr double kTouchDistance = 0.002;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

}  // namespace

double heading_to(const SceneWaypoint& target, double x, double y) {
  const Eigen::Vector2d to(target.position[0], target.position[1]);
  const Eigen::Vector2d from(target.from[0], target.from[1]), at(x, y);
  const Eigen::Vector2d way = to - from;
  Eigen::Vector2d aim = to;
  if (target.lookahead_m > 0 && way.norm() > 0) {
    const Eigen::Vector2d along = way.normalized();
    const double s = std::clamp((at - from).dot(along) + target.lookahead_m, 0.0, way.norm());
    aim = from + s * along;
  }
  return std::atan2(aim.y() - y, aim.x() - x);
}

Sensors::Sensors(World& world) : world_(world) {}

Eigen::Vector3d Sensors::foot_position(int leg) const {
  const RobotModel& r = world_.robot();
  const int link = r.foot_link[leg];
  return world_.link_pose(link) * r.urdf.links[link].shapes[r.foot_shape[leg]].origin.translation();
}

Observation Sensors::read(double time_s, const SceneWaypoint* target) {
  Observation o;
  SensorFrame& f = o.frame;
  const Eigen::Isometry3d body = world_.link_pose(world_.robot().imu_link);
  const Eigen::Matrix3d R = body.rotation();
  f.time_s = time_s;
  const Attitude a = attitude_of(R);
  f.roll = a.roll;
  f.pitch = a.pitch;
  f.yaw = unwrap_(a.yaw);
  o.tilt = tilt_of(R);
  const Eigen::Vector3d p = body * Eigen::Vector3d(world_.robot().config.imu.xyz.data());
  const Eigen::Vector3d v = world_.body_velocity();
  for (int i = 0; i < 3; ++i) {
    f.position[i] = p[i];
    f.velocity[i] = v[i];
  }
  if (target) {
    f.has_target = 1;
    f.heading_error = heading_error(a.yaw, heading_to(*target, p.x(), p.y()));
  }
  read_optic(o);
  read_contacts(o);
  read_box(body, o);

  const double dt = time_s - last_time_;
  const int legs = world_.robot().leg_count();
  f.leg_count = static_cast<uint32_t>(legs);
  last_foot_.resize(legs);
  for (int leg = 0; leg < legs; ++leg) {
    const Eigen::Vector3d foot = foot_position(leg);
    if (!first_ && dt > 0 && f.foot_contact[leg]) {
      f.foot_slip_speed[leg] = (foot - last_foot_[leg]).head<2>().norm() / dt;
      o.slipping = o.slipping || f.foot_slip_speed[leg] > kSlipSpeed;
    }
    last_foot_[leg] = foot;
  }
  last_time_ = time_s;
  first_ = false;
  return o;
}

void Sensors::read_optic(Observation& o) const {
  const OpticConfig& c = world_.robot().config.optic;
  const double cutoff = world_.robot().optic_cutoff;
  const Eigen::Isometry3d mount = world_.link_pose(world_.robot().optic_link);
  const Eigen::Vector3d from = mount * Eigen::Vector3d(c.mount.xyz.data());
  const Eigen::Vector3d dir =
      mount.rotation() * Eigen::Vector3d(std::sin(c.forward_of_down), 0, -std::cos(c.forward_of_down));
  const Eigen::Vector3d to = from + cutoff * dir;
  btCollisionWorld::ClosestRayResultCallback ray(bt(from), bt(to));
  ray.m_collisionFilterMask = btBroadphaseProxy::AllFilter ^ World::kRobotGroup;  // never see itself
  world_.bullet().rayTest(bt(from), bt(to), ray);
  o.frame.optic_hit = ray.hasHit() ? 1 : 0;
  o.frame.optic_distance = ray.hasHit() ? ray.m_closestHitFraction * cutoff : cutoff;
}

void Sensors::read_contacts(Observation& o) const {
  const RobotModel& r = world_.robot();
  btDispatcher* d = world_.bullet().getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* mf = d->getManifoldByIndexInternal(m);
    for (int side = 0; side < 2; ++side) {
      const btCollisionObject* self = side == 0 ? mf->getBody0() : mf->getBody1();
      const btCollisionObject* other = side == 0 ? mf->getBody1() : mf->getBody0();
      const int link = world_.link_of(self);
      if (link < 0) continue;
      for (int c = 0; c < mf->getNumContacts(); ++c) {
        const btManifoldPoint& pt = mf->getContactPoint(c);
        if (pt.getDistance() > kTouchDistance) continue;
        const int child = side == 0 ? pt.m_index0 : pt.m_index1;
        for (int leg = 0; leg < r.leg_count(); ++leg)
          if (r.foot_link[leg] == link && r.foot_shape[leg] == child) o.frame.foot_contact[leg] = 1;
        if (link != 0 && world_.scene().is_obstacle(other)) o.leg_obstacle_touch = true;
      }
    }
  }
}

void Sensors::read_box(const Eigen::Isometry3d& body, Observation& o) const {
  const int n = static_cast<int>(world_.robot().urdf.links.size());
  const Eigen::Quaterniond q(body.rotation());
  const btTransform to_body = btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(body.translation())).inverse();
  btVector3 lo(1e9, 1e9, 1e9), hi(-1e9, -1e9, -1e9);
  for (int link = 0; link < n; ++link) {
    const btCollisionObject* c = world_.collider(link);
    btVector3 a, b;
    c->getCollisionShape()->getAabb(to_body * c->getWorldTransform(), a, b);
    lo.setMin(a);
    hi.setMax(b);
  }
  o.box_width = hi.y() - lo.y();
  o.box_height = hi.z() - lo.z();
}

}  // namespace locomod::sim
