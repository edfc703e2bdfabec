#include "sim/scene_builder.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <limits>

namespace locomod::sim {

SceneBodies::SceneBodies(const Scene& scene, btMultiBodyDynamicsWorld& world) : world_(world) {
  // A plain plane through the origin: Bullet collides it exactly and it costs nothing in the
  // broadphase, unlike a huge box.
  if (scene.ground)
    add(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), Vec3{}, Vec3{},
        scene.ground_friction, false);
  for (const SceneBox& box : scene.boxes) {
    const btVector3 half(box.size[0] / 2, box.size[1] / 2, box.size[2] / 2);
    add(std::make_unique<btBoxShape>(half), box.position, box.rpy, box.friction, box.obstacle);
  }
  for (const SceneCylinder& cylinder : scene.cylinders) {
    const btVector3 half(cylinder.length / 2, cylinder.radius, cylinder.radius);
    add(std::make_unique<btCylinderShapeX>(half), cylinder.position, cylinder.rpy,
        cylinder.friction, cylinder.obstacle);
  }
}

SceneBodies::~SceneBodies() {
  for (auto it = pieces_.rbegin(); it != pieces_.rend(); ++it) world_.removeRigidBody(it->body.get());
}

void SceneBodies::add(std::unique_ptr<btCollisionShape> shape, const Vec3& position,
                      const Vec3& rpy, double friction, bool obstacle) {
  btQuaternion rotation;
  rotation.setEulerZYX(rpy[2], rpy[1], rpy[0]);
  const btTransform pose(rotation, btVector3(position[0], position[1], position[2]));
  // Mass 0 makes a static rigid body: the solver treats it as immovable and never integrates it.
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = pose;
  info.m_friction = friction;
  info.m_rollingFriction = 0.0;
  info.m_spinningFriction = 0.0;
  info.m_restitution = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  world_.addRigidBody(body.get());
  pieces_.push_back(Piece{std::move(shape), std::move(body), obstacle});
}

const SceneBodies::Piece* SceneBodies::find(const btCollisionObject* object) const {
  for (const Piece& piece : pieces_)
    if (piece.body.get() == object) return &piece;
  return nullptr;
}

bool SceneBodies::is_obstacle(const btCollisionObject* object) const {
  const Piece* piece = find(object);
  return piece && piece->obstacle;
}

double SceneBodies::lowest_z() const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Piece& piece : pieces_) {
    // Nothing falls past an infinite plane.
    if (piece.shape->getShapeType() == STATIC_PLANE_PROXYTYPE) return -std::numeric_limits<double>::infinity();
    btVector3 min, max;
    piece.body->getAabb(min, max);
    lowest = std::min(lowest, double(min.z()));
  }
  return lowest;
}

bool SceneBodies::is_ground(const btCollisionObject* object) const {
  const Piece* piece = find(object);
  return piece && !piece->obstacle;
}

std::vector<const btCollisionObject*> SceneBodies::objects() const {
  std::vector<const btCollisionObject*> out;
  for (const Piece& piece : pieces_) out.push_back(piece.body.get());
  return out;
}

}  // namespace locomod::sim
