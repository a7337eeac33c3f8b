#include "sim_host/plant.hpp"

#include <algorithm>
#include <cmath>

#include "sim_host/body_builder.hpp"
#include "sim_host/servo.hpp"
#include "sim_host/turn_credit.hpp"
#include "sim_host/world.hpp"

namespace vertebra::sim {

struct Plant::Impl {
  RobotConfig config;
  std::uint64_t seed = 0;
  std::unique_ptr<World> world;
  RobotModel model;
  std::vector<JointAngles> targets;
  std::vector<char> limp;
  // Time is counted in whole steps so it stays exact over long runs (t = steps x step).
  long long steps = 0;
  Vec3 last_heading{1.0, 0.0, 0.0};
  WorldGoal goal;
  RewardKind reward = RewardKind::kGoal;
  TurnCredit turn_credit{0.0, 1};
  // The mission's custom reward, and the start pose it is handed (RewardInput).
  CustomReward custom_reward;
  std::string custom_reward_name;
  Vec3 start_com;
  Vec3 start_heading{1.0, 0.0, 0.0};

  JointAngles actuator_angles(const Actuator& a) const {
    // Both angles from one relative rotation: cheaper than two dJointGetUniversalAngle1/2 calls.
    JointAngles angles;
    dJointGetUniversalAngles(a.joint, &angles.h, &angles.v);
    return angles;
  }

  void apply_servos() {
    for (const Actuator& a : model.actuators) {
      const auto command = static_cast<std::size_t>(a.command);
      const JointAngles target = targets[command];
      const JointAngles angle = actuator_angles(a);
      const bool off = limp[command] != 0;
      const MotorCommand h = servo_command(a.servo, a.phase * target.h, angle.h, off);
      const MotorCommand v = servo_command(a.servo, a.phase * target.v, angle.v, off);
      dJointSetUniversalParam(a.joint, dParamVel, h.velocity);
      dJointSetUniversalParam(a.joint, dParamFMax, h.max_torque);
      dJointSetUniversalParam(a.joint, dParamVel2, v.velocity);
      dJointSetUniversalParam(a.joint, dParamFMax2, v.max_torque);
    }
  }

  Vec3 com() const {
    Vec3 sum;
    for (const BodyPart& b : model.bodies) {
      const dReal* p = dBodyGetPosition(b.id);
      sum = sum + b.mass * Vec3{p[0], p[1], p[2]};
    }
    return (1.0 / model.total_mass) * sum;
  }

  Vec3 heading() {
    Vec3 d;
    if (model.heading_body >= 0) {
      dVector3 axis;
      dBodyVectorToWorld(model.bodies[static_cast<std::size_t>(model.heading_body)].id, 1.0, 0.0, 0.0, axis);
      d = {axis[0], axis[1], 0.0};
    } else {
      const dReal* head = dBodyGetPosition(model.bodies[static_cast<std::size_t>(model.head_body)].id);
      const dReal* tail = dBodyGetPosition(model.bodies[static_cast<std::size_t>(model.tail_body)].id);
      d = {head[0] - tail[0], head[1] - tail[1], 0.0};
    }
    const double length = norm(d);
    // A body standing on end has no horizontal heading: keep the last one.
    if (length > 1e-9) last_heading = (1.0 / length) * d;
    return last_heading;
  }
};

Result<Plant> Plant::create(const RobotConfig& config, std::uint64_t seed) {
  if (auto valid = validate(config); !valid) return valid.error();
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->seed = seed;
  impl->world = std::make_unique<World>(config.world, config.friction, seed);
  impl->model = build_body(*impl->world, config);
  impl->targets.assign(static_cast<std::size_t>(impl->model.command_count), JointAngles{});
  impl->limp.assign(static_cast<std::size_t>(impl->model.command_count), 0);
  impl->heading();

  Plant plant(std::move(impl));
  const int settle_steps = static_cast<int>(std::lround(config.world.settle_time / config.world.step));
  for (int k = 0; k < settle_steps; ++k) plant.physics_step();
  plant.impl_->steps = 0;
  plant.set_mission(Mission{});
  return plant;
}

Plant::Plant(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Plant::Plant(Plant&&) noexcept = default;
Plant& Plant::operator=(Plant&&) noexcept = default;
Plant::~Plant() {
  // The model's ODE objects belong to the world; destroying it releases them.
  if (impl_) impl_->world.reset();
}

const RobotConfig& Plant::config() const { return impl_->config; }
std::uint64_t Plant::seed() const { return impl_->seed; }
RobotKind Plant::kind() const { return impl_->model.kind; }
int Plant::joint_count() const { return impl_->model.command_count; }

JointAngles Plant::angles(int joint) const {
  for (const Actuator& a : impl_->model.actuators) {
    if (a.command == joint && a.phase > 0.0) return impl_->actuator_angles(a);
  }
  return {};
}

JointAngles Plant::targets(int joint) const {
  if (joint < 0 || joint >= joint_count()) return {};
  return impl_->targets[static_cast<std::size_t>(joint)];
}

void Plant::set_targets(int joint, double h, double v) {
  if (joint < 0 || joint >= joint_count()) return;
  const JointLimitsConfig& limits = impl_->model.command_limits[static_cast<std::size_t>(joint)];
  impl_->targets[static_cast<std::size_t>(joint)] = {clamp_target(h, limits.horizontal),
                                                     clamp_target(v, limits.vertical)};
}

void Plant::set_limp(int joint, bool limp) {
  if (joint < 0 || joint >= joint_count()) return;
  impl_->limp[static_cast<std::size_t>(joint)] = limp ? 1 : 0;
}

bool Plant::limp(int joint) const {
  if (joint < 0 || joint >= joint_count()) return false;
  return impl_->limp[static_cast<std::size_t>(joint)] != 0;
}

void Plant::set_mission(const Mission& mission) {
  impl_->start_com = impl_->com();
  impl_->start_heading = impl_->heading();
  impl_->goal = resolve_goal(mission.goal, impl_->start_com, impl_->start_heading);
  impl_->reward = mission.reward;
  impl_->turn_credit = TurnCredit(mission.reward == RewardKind::kGoal ? mission.turn_credit_m : 0.0,
                                  mission.turn_window_periods, mission.turn_credit_heading);
  impl_->turn_credit.reset(impl_->com());
  impl_->custom_reward = mission.custom_reward;
  impl_->custom_reward_name = mission.custom_reward_name;
}

const WorldGoal& Plant::goal() const { return impl_->goal; }
RewardKind Plant::reward_kind() const { return impl_->reward; }
bool Plant::has_custom_reward() const { return static_cast<bool>(impl_->custom_reward); }
const std::string& Plant::custom_reward_name() const { return impl_->custom_reward_name; }
std::string_view Plant::reward_name() const {
  return impl_->custom_reward ? std::string_view("custom") : to_string(impl_->reward);
}
double Plant::turn_credit_m() const { return impl_->turn_credit.length_m(); }
double Plant::turn_credit_heading() const { return impl_->turn_credit.heading_weight(); }
double Plant::goal_bearing() const { return sim::goal_bearing(impl_->goal, impl_->com(), impl_->heading()); }

void Plant::physics_step() {
  impl_->apply_servos();
  impl_->world->step();
  ++impl_->steps;
}

StepResult Plant::advance(double control_period) {
  const double step = impl_->config.world.step;
  const int steps = std::max(1, static_cast<int>(std::lround(control_period / step)));
  const Vec3 start_heading = impl_->heading();
  const Vec3 start = impl_->com();
  for (int k = 0; k < steps; ++k) {
    physics_step();
    if (hook_) hook_(*this);
  }
  StepResult result = period_result(start, start_heading, steps * step);
  if (impl_->turn_credit.length_m() > 0.0) {
    const Vec3 towards = goal_direction(impl_->goal, result.com, result.heading);
    result.paid_mps += impl_->turn_credit.period(result.com, towards, impl_->heading(), result.period);
  }
  return result;
}

StepResult Plant::period_result(const Vec3& start, const Vec3& start_heading, double seconds) const {
  StepResult result;
  result.heading = start_heading;
  result.period = seconds;
  result.time = time();
  result.com = impl_->com();
  result.heading_speed_mps = dot(result.com - start, result.heading) / result.period;
  result.goal_speed_mps = goal_progress(impl_->goal, start, result.com) / result.period;
  result.reward_mps = impl_->reward == RewardKind::kGoal ? result.goal_speed_mps : result.heading_speed_mps;
  result.bearing_rad = sim::goal_bearing(impl_->goal, result.com, impl_->heading());
  result.goal_distance_m = goal_distance(impl_->goal, result.com);
  if (impl_->custom_reward) {
    // Handed the whole period, the built-in reward included, so that a custom reward can build on it.
    const double custom =
        impl_->custom_reward(RewardInput{result, start, impl_->goal, impl_->start_com, impl_->start_heading});
    result.reward_mps = std::isfinite(custom) ? custom : 0.0;
  }
  result.paid_mps = result.reward_mps;
  return result;
}

StepResult Plant::advance() { return advance(impl_->config.control.period); }

double Plant::time() const { return static_cast<double>(impl_->steps) * impl_->config.world.step; }
double Plant::step_size() const { return impl_->config.world.step; }
Vec3 Plant::com() const { return impl_->com(); }
Vec3 Plant::heading() const { return impl_->heading(); }
double Plant::body_length() const { return impl_->model.body_length; }
double Plant::total_mass() const { return impl_->model.total_mass; }
int Plant::body_count() const { return static_cast<int>(impl_->model.bodies.size()); }

BodyInfo Plant::body(int index) const {
  const BodyPart& b = impl_->model.bodies.at(static_cast<std::size_t>(index));
  return {b.name, b.mass};
}

Pose Plant::body_pose(int index) const {
  dBodyID id = impl_->model.bodies.at(static_cast<std::size_t>(index)).id;
  const dReal* p = dBodyGetPosition(id);
  const dReal* q = dBodyGetQuaternion(id);
  return {{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
}

const std::vector<BoxShape>& Plant::shapes() const { return impl_->model.shapes; }
int Plant::actuator_count() const { return static_cast<int>(impl_->model.actuators.size()); }
const Actuator& Plant::actuator(int index) const { return impl_->model.actuators.at(static_cast<std::size_t>(index)); }
JointAngles Plant::actuator_angles(int index) const { return impl_->actuator_angles(actuator(index)); }
int Plant::contact_count() const { return impl_->world->contact_count(); }
void Plant::set_step_hook(StepHook hook) { hook_ = std::move(hook); }

}  // namespace vertebra::sim
