// The robot as a plant for a controller: it owns the ODE world and the robot, takes joint targets, steps the
// physics for a control period and returns the reward. Controllers (scripted gaits, the learning runner) never
// touch ODE.
//
// Joints are numbered from 0 here (log.csv and CAN node ids count from 1), one per neuron (body_plan.hpp): a
// snake has N-1 joints (joint i between segments i and i+1, from the head); a multiped has N, joint i being
// module i's left leg; the right leg follows in counterphase (body_builder.hpp). Angle signs: robot_model.hpp.
//
// A Plant must not be moved while a step hook (a RunRecorder) is attached to it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim_host/goal.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"
#include "sim_host/robot_model.hpp"
#include "sim_host/step_result.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim {

struct JointAngles {
  double h = 0.0;  // horizontal-plane angle, rad
  double v = 0.0;  // vertical-plane angle, rad
};

struct BodyInfo {
  std::string name;
  double mass = 0.0;  // kg
};

class Plant {
 public:
  // Builds the world and the robot and lets it settle for world.settle_time with every target at 0; time then
  // starts at 0, with the default goal (straight ahead, RewardKind::kGoal). The seed fixes ODE's solver
  // ordering; nothing else in the plant is random.
  static Result<Plant> create(const RobotConfig& config, std::uint64_t seed);

  Plant(Plant&&) noexcept;
  Plant& operator=(Plant&&) noexcept;
  ~Plant();

  const RobotConfig& config() const;
  std::uint64_t seed() const;
  RobotKind kind() const;

  int joint_count() const;
  // Measured angles of joint `joint` (the multiped: module `joint`'s left leg).
  JointAngles angles(int joint) const;
  JointAngles targets(int joint) const;
  // Servo position targets, clamped to the joint limits. Out-of-range joint indices are ignored.
  void set_targets(int joint, double h, double v);
  // A limp joint's motors are off (zero torque); for a multiped both legs of the module.
  void set_limp(int joint, bool limp);
  bool limp(int joint) const;

  // Sends the robot towards the mission's goal (in the frame of the pose it has now: call it at the start) and
  // pays the mission's reward.
  void set_mission(const Mission& mission);
  const WorldGoal& goal() const;
  RewardKind reward_kind() const;
  // Whether the mission has a custom reward (Mission::custom_reward), and the name it gave it.
  bool has_custom_reward() const;
  const std::string& custom_reward_name() const;
  // "custom" with a custom reward, otherwise to_string(reward_kind()): summary.json's "reward".
  std::string_view reward_name() const;
  // The goal's direction seen from the body's heading now, counterclockwise, in (-pi, pi].
  double goal_bearing() const;
  // The turn credit's L in m that advance() pays (turn_credit.hpp): 0 without one, and under kHeading.
  double turn_credit_m() const;
  double turn_credit_heading() const;  // the heading's weight in the turn credit's potential (turn_credit.hpp)

  // Steps the physics for `control_period` (rounded to whole steps, at least one) and returns the reward.
  StepResult advance(double control_period);
  // One config().control.period.
  StepResult advance();
  // The result of a period of `seconds` that began with the centre of mass at `start` and the body heading
  // `start_heading` and ends now: what advance() returns, for callers that step the physics themselves.
  // A mission's custom reward is called here: once per call, so once per period.
  StepResult period_result(const Vec3& start, const Vec3& start_heading, double seconds) const;

  double time() const;
  double step_size() const;
  Vec3 com() const;
  // Unit horizontal tail-to-head direction (a multiped's trunk axis).
  Vec3 heading() const;
  double body_length() const;
  double total_mass() const;

  int body_count() const;
  BodyInfo body(int index) const;
  Pose body_pose(int index) const;
  // Every collision/render box, in its body's frame.
  const std::vector<BoxShape>& shapes() const;

  // Every motorised universal joint (a multiped has two per module): its measured angles in its own convention
  // and the command it follows.
  int actuator_count() const;
  const Actuator& actuator(int index) const;
  JointAngles actuator_angles(int index) const;

  // Ground contacts in the last physics step.
  int contact_count() const;

  // Called after every physics step (the recorder's trajectory frames). One hook; an empty function removes it.
  using StepHook = std::function<void(const Plant&)>;
  void set_step_hook(StepHook hook);

 private:
  struct Impl;
  explicit Plant(std::unique_ptr<Impl> impl);
  void physics_step();

  std::unique_ptr<Impl> impl_;
  StepHook hook_;
};

}  // namespace vertebra::sim
