#include "sim/world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

#include "sim/discrete_multibody_world.h"

namespace locomod::sim {
namespace {

// urdfdom's default in pybullet; Bullet's own 0.04 m would round a 1 cm tibia away.
constexpr double kMargin = 0.001;
// Bullet preallocates 4096 contact manifolds and 4096 collision algorithms per world: some MB
// written at every construction, whose page faults and evicted caches cost 5 % of a 6 s
// rollout's CPU time. A robot on a scene needs a few dozen, and beyond the pool Bullet allocates
// from the heap, so only addresses change, never results.
constexpr int kCollisionPool = 256;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
btTransform bt(const Eigen::Isometry3d& t) {
  return btTransform(bt(Eigen::Quaterniond(t.rotation())), bt(Eigen::Vector3d(t.translation())));
}
Eigen::Isometry3d eigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translate(Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z()));
  out.rotate(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()));
  return out;
}

std::unique_ptr<btCollisionShape> primitive(const UrdfShape& s) {
  std::unique_ptr<btCollisionShape> shape;
  switch (s.type) {
    case UrdfShape::Type::Box:
      shape = std::make_unique<btBoxShape>(bt(Eigen::Vector3d(s.size / 2)));
      break;
    case UrdfShape::Type::Cylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(s.size[0], s.size[0], s.size[1] / 2));
      break;
    case UrdfShape::Type::Sphere:
      return std::make_unique<btSphereShape>(s.size[0]);  // a sphere's margin is its radius
    case UrdfShape::Type::Hull: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3d& p : s.points) hull->addPoint(bt(p), false);
      hull->recalcLocalAabb();
      shape = std::move(hull);
      break;
    }
  }
  shape->setMargin(kMargin);
  return shape;
}

// Bullet has no joint-space armature; adding it to the link's moment about the joint axis
// gives the same joint inertia (the rotor's effect on whole-body rotation is neglected). An axis
// off the principal axes (a CAD inertia) shares it among the moments by the axis' components
// squared: the diagonal of armature * axis axis^T, whose off-diagonal part is dropped.
Eigen::Vector3d with_armature(const UrdfLink& l, const Eigen::Vector3d& axis_in_com, double armature) {
  Eigen::Vector3d inertia = l.inertia;
  if (armature == 0) return inertia;
  int k = 0;
  axis_in_com.cwiseAbs().maxCoeff(&k);
  // On a principal axis the whole armature goes to that moment, exactly (the shared form below
  // would move a rounding error into it, and every MORF rollout with it).
  if (std::abs(axis_in_com[k]) >= 1 - 1e-6) {
    inertia[k] += armature;
    return inertia;
  }
  return inertia + armature * axis_in_com.normalized().cwiseAbs2();
}

}  // namespace

World::World(const RobotModel& robot, const Scene& scene, const Eigen::Vector3d& com_offset, double body_mass_scale)
    : robot_(robot),
      dt_(1.0 / robot.config.physics.rate_hz),
      substeps_(static_cast<int>(std::lround(robot.config.physics.rate_hz / robot.config.physics.controller_rate_hz))) {
  const PhysicsConfig& p = robot.config.physics;
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = kCollisionPool;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = kCollisionPool;
  config_ = std::make_unique<btDefaultCollisionConfiguration>(pools);
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btMultiBodyConstraintSolver>();
  world_ = std::make_unique<DiscreteMultiBodyWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(), config_.get());
  world_->setGravity(btVector3(0, 0, -9.81));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = p.solver_iterations;
  info.m_erp2 = p.erp2;
  info.m_linearSlop = p.linear_slop;
  info.m_minimumSolverBatchSize = 0;
  info.m_leastSquaresResidualThreshold = p.least_squares_residual;
  scene_ = std::make_unique<SceneBodies>(scene, *world_);
  build_robot(com_offset, body_mass_scale);
}

World::~World() {
  for (auto it = colliders_.rbegin(); it != colliders_.rend(); ++it) world_->removeCollisionObject(it->get());
  world_->removeMultiBody(body_.get());
  scene_.reset();
}

void World::build_robot(const Eigen::Vector3d& com_offset, double body_mass_scale) {
  const std::vector<UrdfLink>& links = robot_.urdf.links;
  com_.clear();
  for (const UrdfLink& l : links) com_.push_back(l.com);
  com_[0].pretranslate(com_offset);
  com_inverse_.clear();
  for (const Eigen::Isometry3d& c : com_) com_inverse_.push_back(c.inverse());

  const int n = static_cast<int>(links.size()) - 1;
  const double armature = robot_.config.servo.armature;
  const double body_mass = body_mass_scale * links[0].mass;
  body_ = std::make_unique<btMultiBody>(n, body_mass, bt(body_mass_scale * links[0].inertia), false, false);
  for (int i = 1; i <= n; ++i) {
    const UrdfLink& l = links[i];
    // Bullet's multibody links live in centre-of-mass frames.
    const Eigen::Isometry3d in_parent = com_[l.parent].inverse() * l.parent_to_joint;
    const Eigen::Isometry3d in_child = com_[i].inverse();
    const Eigen::Quaterniond rot_parent_to_this(in_child.rotation() * in_parent.rotation().transpose());
    const Eigen::Vector3d pivot_in_parent = in_parent.translation();
    const Eigen::Vector3d pivot_to_com = -in_child.translation();
    const Eigen::Vector3d axis = in_child.rotation() * l.axis;
    if (l.revolute)
      body_->setupRevolute(i - 1, l.mass, bt(with_armature(l, axis, armature)), l.parent - 1, bt(rot_parent_to_this),
                           bt(axis), bt(pivot_in_parent), bt(pivot_to_com), true);
    else
      body_->setupFixed(i - 1, l.mass, bt(l.inertia), l.parent - 1, bt(rot_parent_to_this), bt(pivot_in_parent),
                        bt(pivot_to_com), true);
  }
  body_->finalizeMultiDof();
  body_->setHasSelfCollision(false);
  body_->setLinearDamping(robot_.config.physics.link_damping);
  body_->setAngularDamping(robot_.config.physics.link_damping);
  world_->addMultiBody(body_.get());

  for (int i = 0; i <= n; ++i) {
    auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(links[i].shapes.size()));
    for (const UrdfShape& s : links[i].shapes) {
      shapes_.push_back(primitive(s));
      compound->addChildShape(bt(com_[i].inverse() * s.origin), shapes_.back().get());
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), i - 1);
    collider->setCollisionShape(compound.get());
    collider->setFriction(robot_.config.physics.friction);
    // Without anchors a standing robot creeps.
    collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    shapes_.push_back(std::move(compound));
    world_->addCollisionObject(collider.get(), kRobotGroup, btBroadphaseProxy::AllFilter ^ kRobotGroup);
    if (i == 0)
      body_->setBaseCollider(collider.get());
    else
      body_->getLink(i - 1).m_collider = collider.get();
    colliders_.push_back(std::move(collider));
  }
  reset_pose(Eigen::Isometry3d::Identity(), {});
}

void World::reset_pose(const Eigen::Isometry3d& body, const std::vector<double>& joints) {
  body_->setBaseWorldTransform(bt(body * com_[0]));
  body_->setBaseVel(btVector3(0, 0, 0));
  body_->setBaseOmega(btVector3(0, 0, 0));
  for (int i = 0; i < body_->getNumLinks(); ++i) {
    if (body_->getLink(i).m_dofCount == 0) continue;  // fixed links have no coordinate
    body_->setJointPos(i, 0);
    body_->setJointVel(i, 0);
  }
  for (size_t j = 0; j < joints.size(); ++j) body_->setJointPos(robot_.joint_link[j] - 1, joints[j]);
  // Moving the multibody does not move its colliders.
  btAlignedObjectArray<btQuaternion> rot;
  btAlignedObjectArray<btVector3> pos;
  body_->forwardKinematics(rot, pos);
  body_->updateCollisionObjectWorldTransforms(rot, pos);
}

void World::hold_body(const Eigen::Isometry3d& pose) {
  held_ = true;
  hold_pose_ = pose;
}

void World::release_body() { held_ = false; }

void World::step() {
  if (held_) {
    body_->setBaseWorldTransform(bt(hold_pose_ * com_[0]));
    body_->setBaseVel(btVector3(0, 0, 0));
    body_->setBaseOmega(btVector3(0, 0, 0));
  }
  // With default arguments Bullet steps a fixed 1/60 s.
  world_->stepSimulation(dt_, 0, dt_);
}

Eigen::Isometry3d World::link_pose(int link) const {
  return eigen(colliders_[link]->getWorldTransform()) * com_inverse_[link];
}

Eigen::Vector3d World::body_velocity() const {
  const btVector3 v = body_->getBaseVel();
  const btVector3 w = body_->getBaseOmega();
  const btTransform com = body_->getBaseWorldTransform();
  // The link origin is offset from the centre of mass: v_origin = v_com + w x r.
  const btVector3 r = com.getBasis() * bt(Eigen::Vector3d(com_inverse_[0].translation()));
  const btVector3 out = v + w.cross(r);
  return {out.x(), out.y(), out.z()};
}

double World::joint_position(int joint) const { return body_->getJointPos(robot_.joint_link[joint] - 1); }

double World::joint_velocity(int joint) const { return body_->getJointVel(robot_.joint_link[joint] - 1); }

const btCollisionObject* World::collider(int link) const { return colliders_[link].get(); }

int World::link_of(const btCollisionObject* object) const {
  if (!object) return -1;
  const auto* c = btMultiBodyLinkCollider::upcast(object);
  if (!c || c->m_multiBody != body_.get()) return -1;
  return c->m_link + 1;
}

}  // namespace locomod::sim
