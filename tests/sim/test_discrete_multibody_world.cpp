#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <catch2/catch.hpp>
#include <memory>
#include <vector>

#include "sim/discrete_multibody_world.h"

using namespace locomod::sim;

namespace {

// A box on a floating base with one swinging arm ending in a sphere, dropped tilted and spinning
// onto a plane: contacts, friction and a driven joint, in a world of either class.
template <class WorldType>
struct Pendulum {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  WorldType world{&dispatcher, &broadphase, &solver, &config};
  btStaticPlaneShape plane_shape{btVector3(0, 0, 1), 0};
  btRigidBody plane{btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &plane_shape)};
  btBoxShape box{btVector3(0.1, 0.05, 0.03)};
  btSphereShape ball{0.02};
  btMultiBody body{1, 1.0, btVector3(0.002, 0.004, 0.004), false, false};
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;

  Pendulum() {
    world.setGravity(btVector3(0, 0, -9.81));
    world.addRigidBody(&plane);
    body.setupRevolute(0, 0.1, btVector3(1e-4, 1e-4, 1e-4), -1, btQuaternion::getIdentity(), btVector3(0, 1, 0),
                       btVector3(0.1, 0, 0), btVector3(0, 0, -0.08), true);
    body.finalizeMultiDof();
    world.addMultiBody(&body);
    for (int link = -1; link < 1; ++link) {
      colliders.push_back(std::make_unique<btMultiBodyLinkCollider>(&body, link));
      colliders.back()->setCollisionShape(link < 0 ? static_cast<btCollisionShape*>(&box) : &ball);
      colliders.back()->setFriction(1.0);
      // A dynamics world's default filter would make them static, never touching the plane.
      world.addCollisionObject(colliders.back().get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
      if (link < 0)
        body.setBaseCollider(colliders.back().get());
      else
        body.getLink(0).m_collider = colliders.back().get();
    }
    body.setBasePos(btVector3(0, 0, 0.2));
    body.setWorldToBaseRot(btQuaternion(btVector3(1, 1, 0).normalized(), 0.3));
    body.setBaseOmega(btVector3(0, 0, 2));
    btAlignedObjectArray<btQuaternion> rot;
    btAlignedObjectArray<btVector3> pos;
    body.forwardKinematics(rot, pos);
    body.updateCollisionObjectWorldTransforms(rot, pos);
  }
  ~Pendulum() {
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    world.removeMultiBody(&body);
    world.removeRigidBody(&plane);
  }
  void step(int i) {
    body.addJointTorque(0, i % 120 < 60 ? 0.05 : -0.05);
    world.stepSimulation(1.0 / 240, 0, 1.0 / 240);
  }
  int contact_points() {
    int n = 0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) n += dispatcher.getManifoldByIndexInternal(m)->getNumContacts();
    return n;
  }
};

}  // namespace

TEST_CASE("DiscreteMultiBodyWorld steps bit for bit as Bullet's multibody world", "[discrete_multibody_world]") {
  Pendulum<btMultiBodyDynamicsWorld> bullet;
  Pendulum<DiscreteMultiBodyWorld> lean;
  int touching_steps = 0;
  for (int i = 0; i < 480; ++i) {
    bullet.step(i);
    lean.step(i);
    touching_steps += bullet.contact_points() > 0;
    REQUIRE(lean.contact_points() == bullet.contact_points());
    // Exact equality, not Approx: the rollouts and every learned weight set depend on it.
    REQUIRE(lean.body.getBasePos() == bullet.body.getBasePos());
    REQUIRE(lean.body.getWorldToBaseRot() == bullet.body.getWorldToBaseRot());
    REQUIRE(lean.body.getBaseVel() == bullet.body.getBaseVel());
    REQUIRE(lean.body.getJointPos(0) == bullet.body.getJointPos(0));
    REQUIRE(lean.body.getJointVel(0) == bullet.body.getJointVel(0));
  }
  CHECK(touching_steps > 300);  // it lay on the plane, so contacts were part of what matched
}
