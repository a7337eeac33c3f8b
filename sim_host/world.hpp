// The ODE world: gravity, a ground plane at z = 0, ground contacts with anisotropic or isotropic Coulomb friction,
// and a fixed-step QuickStep. Robots touch only the ground (no self-collision): every collision box registered
// with add_collider() is tested against the plane each step, which is cheaper than a broad-phase space for a few
// dozen boxes.
//
// Determinism: QuickStep reorders constraints with ODE's global random generator. Each World keeps its own
// generator state and installs it around every step, so a run is a function of its seed alone, even when several
// worlds are stepped in turn in one thread. ODE is not used from more than one thread at a time.
#pragma once

#include <cstdint>
#include <vector>

#include <ode/ode.h>

#include "sim_host/robot_config.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim {

class World {
 public:
  World(const WorldConfig& world, const FrictionConfig& friction, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  dWorldID id() const { return world_; }

  // A box geom (not in any space) that collides with the ground. `long_axis` is the body-frame direction along
  // which anisotropic friction is low (mu_along); across it friction is mu_across.
  void add_collider(dGeomID geom, Vec3 long_axis);

  // One physics step of world.step seconds.
  void step();

  double step_size() const { return config_.step; }
  // Ground contacts created by the last step.
  int contact_count() const { return last_contacts_; }

 private:
  struct Collider {
    dGeomID geom;
    Vec3 long_axis;
  };

  void collide(const Collider& collider);

  WorldConfig config_;
  FrictionConfig friction_;
  dWorldID world_ = nullptr;
  dGeomID ground_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::vector<Collider> colliders_;
  std::vector<dContactGeom> scratch_;
  unsigned long random_state_;
  int last_contacts_ = 0;
};

// Makes sure ODE is initialised in this thread (idempotent).
void ensure_ode_initialised();

}  // namespace vertebra::sim
