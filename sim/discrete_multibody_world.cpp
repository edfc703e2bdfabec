#include "sim/discrete_multibody_world.h"

namespace locomod::sim {

// btMultiBodyDynamicsWorld's version adds predictMultiBodyTransforms(), which writes only the
// multibodies' *_interpolate state and their colliders' interpolation transforms; the rigid
// bodies' prediction (none move here, but keep Bullet's behaviour for any) stays.
void DiscreteMultiBodyWorld::predictUnconstraintMotion(btScalar time_step) {
  btDiscreteDynamicsWorld::predictUnconstraintMotion(time_step);
}

}  // namespace locomod::sim
