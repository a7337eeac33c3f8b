#include "sim_host/world.hpp"

#include <cmath>
#include <mutex>

namespace vertebra::sim {
namespace {

// ODE's generator takes an unsigned long; fold the 64-bit seed so different seeds stay different.
unsigned long fold_seed(std::uint64_t seed) {
  return static_cast<unsigned long>(seed ^ (seed >> 32) ^ 0x9E3779B9u);
}

}  // namespace

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_ready = true;
  }
}

World::World(const WorldConfig& world, const FrictionConfig& friction, std::uint64_t seed)
    : config_(world), friction_(friction), random_state_(fold_seed(seed)) {
  ensure_ode_initialised();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0.0, 0.0, config_.gravity);
  dWorldSetERP(world_, config_.erp);
  dWorldSetCFM(world_, config_.cfm);
  dWorldSetQuickStepNumIterations(world_, config_.solver_iterations);
  dWorldSetAutoDisableFlag(world_, 0);
  ground_ = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
  contacts_ = dJointGroupCreate(0);
  scratch_.resize(static_cast<std::size_t>(config_.contacts_per_geom));
}

World::~World() {
  // Bodies and joints belong to the world; geoms are destroyed by their owner (the robot) or here.
  for (const Collider& collider : colliders_) dGeomDestroy(collider.geom);
  dJointGroupDestroy(contacts_);
  dGeomDestroy(ground_);
  dWorldDestroy(world_);
}

void World::add_collider(dGeomID geom, Vec3 long_axis) {
  const double length = norm(long_axis);
  colliders_.push_back({geom, length > 0.0 ? (1.0 / length) * long_axis : Vec3{1.0, 0.0, 0.0}});
}

void World::collide(const Collider& collider) {
  const int count = dCollide(collider.geom, ground_, config_.contacts_per_geom, scratch_.data(),
                             static_cast<int>(sizeof(dContactGeom)));
  if (count <= 0) return;
  dBodyID body = dGeomGetBody(collider.geom);

  // The low-friction direction: the box's long axis in world coordinates, projected on the contact plane. When
  // the axis stands almost normal to the ground there is no sliding direction, so the contact grips (mu_across).
  dVector3 axis;
  dGeomVectorToWorld(collider.geom, collider.long_axis.x, collider.long_axis.y, collider.long_axis.z, axis);

  for (int k = 0; k < count; ++k) {
    dContact contact{};
    contact.geom = scratch_[static_cast<std::size_t>(k)];
    contact.surface.soft_erp = config_.contact_erp;
    contact.surface.soft_cfm = config_.contact_cfm;
    int mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    if (friction_.model == FrictionModel::kIsotropic) {
      contact.surface.mu = friction_.mu_isotropic;
    } else {
      const dReal* n = contact.geom.normal;
      const double along_normal = axis[0] * n[0] + axis[1] * n[1] + axis[2] * n[2];
      double d[3] = {axis[0] - along_normal * n[0], axis[1] - along_normal * n[1], axis[2] - along_normal * n[2]};
      const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (length > 1e-3) {
        mode |= dContactMu2 | dContactFDir1;
        contact.fdir1[0] = d[0] / length;
        contact.fdir1[1] = d[1] / length;
        contact.fdir1[2] = d[2] / length;
        contact.surface.mu = friction_.mu_along;
        contact.surface.mu2 = friction_.mu_across;
      } else {
        contact.surface.mu = friction_.mu_across;
      }
    }
    contact.surface.mode = mode;
    dJointID joint = dJointCreateContact(world_, contacts_, &contact);
    dJointAttach(joint, body, nullptr);
    ++last_contacts_;
  }
}

void World::step() {
  last_contacts_ = 0;
  for (const Collider& collider : colliders_) collide(collider);
  dRandSetSeed(random_state_);
  dWorldQuickStep(world_, config_.step);
  random_state_ = dRandGetSeed();
  dJointGroupEmpty(contacts_);
}

}  // namespace vertebra::sim
