// Bullet's multibody world without the predicted link transforms: only continuous collision
// detection (off here: multibody links never get it) and renderers read them.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

namespace locomod::sim {

/// A btMultiBodyDynamicsWorld that steps exactly as Bullet's (bit for bit, docs/simulation.md,
/// "Speed") but skips each step's predicted ("interpolation") transforms of the multibodies'
/// colliders, 3 % of a physics step that nothing in a discrete simulation reads.
class DiscreteMultiBodyWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

 protected:
  void predictUnconstraintMotion(btScalar time_step) override;
};

}  // namespace locomod::sim
