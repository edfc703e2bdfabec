#include "sim/scene_builder.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletDynamicsCommon.h>
#include <catch2/catch.hpp>

#include "sim/scene_loader.h"
#include "sim_test_support.h"

using locomod::sim::load_scene;
using locomod::sim::Scene;
using locomod::sim::SceneBodies;
namespace test = locomod::sim::test;

namespace {

// The smallest world a scene can live in; the robot layer builds the real one.
struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

// z of the first surface a vertical ray meets going from `from_z` to `to_z` at (x, y), or NaN.
double ray_z(btMultiBodyDynamicsWorld& world, double x, double y, double from_z, double to_z) {
  const btVector3 from(x, y, from_z), to(x, y, to_z);
  btCollisionWorld::ClosestRayResultCallback hit(from, to);
  hit.m_flags = btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
  world.rayTest(from, to, hit);
  return hit.hasHit() ? hit.m_hitPointWorld.z() : std::nan("");
}

double down_z(btMultiBodyDynamicsWorld& world, double x, double y) {
  return ray_z(world, x, y, 2.0, -2.0);
}

const btCollisionObject* object_named(const Scene& scene, const SceneBodies& bodies,
                                      const std::string& name) {
  // Ground first, then boxes, then cylinders, in file order (SceneBodies' documented order).
  std::size_t index = scene.ground ? 1 : 0;
  for (const auto& box : scene.boxes) {
    if (box.name == name) return bodies.objects().at(index);
    ++index;
  }
  for (const auto& cylinder : scene.cylinders) {
    if (cylinder.name == name) return bodies.objects().at(index);
    ++index;
  }
  FAIL("no body " << name);
  return nullptr;
}

}  // namespace

TEST_CASE("flat ground is one static plane at z = 0 with the scene's friction") {
  World w;
  const Scene scene = load_scene("base", {{"friction", 0.6}}, test::morf_vars());
  SceneBodies bodies(scene, w.world);
  REQUIRE(bodies.objects().size() == 1);
  const btCollisionObject* ground = bodies.objects()[0];
  CHECK(w.world.getNumCollisionObjects() == 1);
  CHECK(ground->isStaticObject());
  CHECK(ground->getFriction() == Approx(0.6));
  CHECK(ground->getRollingFriction() == 0.0);
  CHECK(bodies.is_ground(ground));
  CHECK_FALSE(bodies.is_obstacle(ground));
  CHECK(down_z(w.world, 3.0, -2.0) == Approx(0.0).margin(1e-6));
}

TEST_CASE("the obstacle plate stands where the scene says, at the overridden height") {
  World w;
  const Scene scene = load_scene("obstacle", {{"plate_height", 0.07}}, test::morf_vars());
  SceneBodies bodies(scene, w.world);
  REQUIRE(bodies.objects().size() == 2);
  const btCollisionObject* plate = object_named(scene, bodies, "plate");
  CHECK(bodies.is_obstacle(plate));
  CHECK_FALSE(bodies.is_ground(plate));
  CHECK(plate->getFriction() == Approx(1.0));
  CHECK(down_z(w.world, 0.45, 0.0) == Approx(0.0).margin(1e-6));  // before the front edge
  CHECK(down_z(w.world, 0.55, 0.0) == Approx(0.07).margin(1e-6));
  CHECK(down_z(w.world, 3.0, 0.9) == Approx(0.07).margin(1e-6));
}

TEST_CASE("objects that are not the scene's are neither ground nor obstacle") {
  World w;
  const Scene scene = load_scene("obstacle", {}, test::morf_vars());
  SceneBodies bodies(scene, w.world);
  btCollisionObject stranger;
  CHECK_FALSE(bodies.is_obstacle(&stranger));
  CHECK_FALSE(bodies.is_ground(&stranger));
  CHECK_FALSE(bodies.is_obstacle(nullptr));
}

TEST_CASE("the pipe lies along x with its top at its diameter") {
  World w;
  const Scene scene = load_scene("pipe", {{"friction", 0.3}}, test::morf_vars());
  SceneBodies bodies(scene, w.world);
  REQUIRE(bodies.objects().size() == 2);
  const btCollisionObject* pipe = object_named(scene, bodies, "pipe");
  CHECK(pipe->getFriction() == Approx(0.3));
  CHECK(bodies.is_obstacle(pipe));
  // Along the axis the top stays at 0.7; across it the surface follows the circle.
  CHECK(down_z(w.world, 0.0, 0.0) == Approx(0.7).margin(1e-4));
  CHECK(down_z(w.world, 3.5, 0.0) == Approx(0.7).margin(1e-4));
  CHECK(down_z(w.world, 1.0, 0.2) == Approx(0.35 + std::sqrt(0.35 * 0.35 - 0.04)).margin(1e-4));
  CHECK(down_z(w.world, 1.0, 0.5) == Approx(0.0).margin(1e-6));  // beside it: the ground
}

TEST_CASE("pipe_crossing: ground flush with the pipe top on both ends, the pit floored at its bottom") {
  World w;
  const Scene scene = load_scene("pipe_crossing", {{"pipe_length", 1.6}}, test::morf_vars());
  SceneBodies bodies(scene, w.world);
  CHECK(bodies.is_ground(object_named(scene, bodies, "ground_before")));
  CHECK(bodies.is_ground(object_named(scene, bodies, "ground_after")));
  CHECK(bodies.is_ground(object_named(scene, bodies, "pit_floor")));
  CHECK(bodies.is_obstacle(object_named(scene, bodies, "pipe")));
  CHECK(down_z(w.world, -0.1, 0.0) == Approx(0.7).margin(1e-6));  // before the pipe
  CHECK(down_z(w.world, 0.8, 0.0) == Approx(0.7).margin(1e-4));   // the pipe top
  CHECK(down_z(w.world, 1.7, 0.0) == Approx(0.7).margin(1e-6));   // after it
  CHECK(down_z(w.world, 0.8, 0.6) == Approx(0.0).margin(1e-6));   // beside it: the pit floor
  CHECK(bodies.lowest_z() == Approx(-0.1).margin(1e-6));  // the pit floor's underside
}

TEST_CASE("the low bar hangs at its clearance") {
  World w;
  const Scene scene = load_scene("low", {{"bar_clearance", 0.15}}, test::morf_vars());
  SceneBodies bodies(scene, w.world);
  CHECK(ray_z(w.world, 0.335, 0.0, 0.01, 1.0) == Approx(0.15).margin(1e-6));
}

TEST_CASE("the wall scene has no plane: ground blocks, a pit and two walls with their friction") {
  World w;
  const Scene scene = load_scene("wall", {{"friction", 0.8}, {"right_friction_scale", 0.5}}, test::morf_vars());
  SceneBodies bodies(scene, w.world);
  REQUIRE(bodies.objects().size() == 5);
  CHECK(w.world.getNumCollisionObjects() == 5);
  const btCollisionObject* left = object_named(scene, bodies, "left_wall");
  const btCollisionObject* right = object_named(scene, bodies, "right_wall");
  CHECK(left->getFriction() == Approx(0.8));
  CHECK(right->getFriction() == Approx(0.4));
  CHECK(bodies.is_obstacle(left));
  CHECK(bodies.is_ground(object_named(scene, bodies, "ground_before")));
  CHECK(bodies.is_ground(object_named(scene, bodies, "pit_floor")));
  CHECK(down_z(w.world, 0.0, 0.0) == Approx(0.0).margin(1e-6));   // on the near block
  CHECK(down_z(w.world, 1.0, 0.0) == Approx(-0.5).margin(1e-6));  // into the pit
  CHECK(down_z(w.world, 1.7, 0.0) == Approx(0.0).margin(1e-6));   // the far block
  CHECK(down_z(w.world, 1.0, 0.25) == Approx(0.4).margin(1e-6));  // the left wall's top
}

TEST_CASE("a rotated box follows its rpy") {
  Scene scene;
  scene.ground = false;
  locomod::sim::SceneBox bar;
  bar.name = "bar";
  bar.size = {1.0, 0.1, 0.1};
  bar.position = {0.0, 0.0, 0.5};
  bar.rpy = {0.0, 0.0, M_PI / 2};  // yaw 90 deg: the long side along y
  scene.boxes.push_back(bar);
  World w;
  SceneBodies bodies(scene, w.world);
  CHECK(down_z(w.world, 0.0, 0.4) == Approx(0.55).margin(1e-6));
  CHECK(std::isnan(down_z(w.world, 0.4, 0.0)));
}

TEST_CASE("every scene builds, and the destructor removes exactly what it added") {
  World w;
  int scenes = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(LOCOMOD_DEFAULT_HOME) + "/environments")) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path());
    const Scene scene = load_scene(entry.path().string(), {}, test::morf_vars());
    ++scenes;
    {
      SceneBodies bodies(scene, w.world);
      const std::size_t expected =
          (scene.ground ? 1 : 0) + scene.boxes.size() + scene.cylinders.size();
      CHECK(bodies.objects().size() == expected);
      CHECK(static_cast<std::size_t>(w.world.getNumCollisionObjects()) == expected);
      std::size_t obstacles = 0;
      for (const auto* object : bodies.objects()) {
        CHECK(bodies.is_obstacle(object) != bodies.is_ground(object));
        obstacles += bodies.is_obstacle(object);
      }
      std::size_t marked = 0;
      for (const auto& box : scene.boxes) marked += box.obstacle;
      for (const auto& cylinder : scene.cylinders) marked += cylinder.obstacle;
      CHECK(obstacles == marked);
    }
    CHECK(w.world.getNumCollisionObjects() == 0);
  }
  CHECK(scenes >= 13);  // the folder was found and read
}

TEST_CASE("a scene's lowest point is its lowest body's, or minus infinity with a ground plane") {
  World w;
  CHECK(SceneBodies(load_scene("base", {}, test::morf_vars()), w.world).lowest_z() == -std::numeric_limits<double>::infinity());
  Scene blocks;
  blocks.ground = false;
  blocks.boxes.push_back({"high", {1, 1, 0.2}, {0, 0, 0.5}, {0, 0, 0}, 1.0, false});
  blocks.boxes.push_back({"low", {1, 1, 0.2}, {3, 0, -0.4}, {0, 0, 0}, 1.0, false});
  CHECK(SceneBodies(blocks, w.world).lowest_z() == Approx(-0.5).margin(1e-3));
}
