// Puts a Scene's static geometry (ground plane, boxes, cylinders) into a Bullet world.
#pragma once

#include <memory>
#include <vector>

#include "sim/scene.h"

class btCollisionObject;
class btCollisionShape;
class btMultiBodyDynamicsWorld;
class btRigidBody;

namespace locomod::sim {

/// Owns the static bodies of one scene inside one world: adds them on construction (ground
/// first, then boxes, then cylinders, in file order) and removes them on destruction, so a
/// world can outlive its scene. Knows nothing about the robot.
class SceneBodies {
 public:
  SceneBodies(const Scene& scene, btMultiBodyDynamicsWorld& world);
  ~SceneBodies();
  SceneBodies(const SceneBodies&) = delete;
  SceneBodies& operator=(const SceneBodies&) = delete;

  /// True for a box or cylinder the scene marks "obstacle" (legs touching it count).
  bool is_obstacle(const btCollisionObject* object) const;
  /// True for the ground plane and for pieces marked "obstacle": false (ground blocks, plates
  /// meant to stand on): surfaces a foot is expected to stand on.
  bool is_ground(const btCollisionObject* object) const;
  /// Every object this scene added, in the order above.
  std::vector<const btCollisionObject*> objects() const;
  /// Lowest point of any piece (-infinity with a ground plane): nothing can stand below it, so
  /// a robot well below it has fallen off the scene.
  double lowest_z() const;

 private:
  struct Piece {
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btRigidBody> body;
    bool obstacle = false;
  };
  void add(std::unique_ptr<btCollisionShape> shape, const Vec3& position, const Vec3& rpy,
           double friction, bool obstacle);
  const Piece* find(const btCollisionObject* object) const;

  btMultiBodyDynamicsWorld& world_;
  std::vector<Piece> pieces_;
};

}  // namespace locomod::sim
