// The servo law of every motor: a position servo as a hobby servo behaves. Each physics step the motor is asked
// for velocity = gain * (target - angle), capped at +/- max_speed, and ODE's motor applies at most max_torque to
// reach it (dParamVel / dParamFMax). A limp joint (a failed module) gets max torque 0: the motor is off and the
// joint swings freely between its stops.
#pragma once

#include <algorithm>

#include "sim_host/robot_config.hpp"

namespace vertebra::sim {

struct MotorCommand {
  double velocity = 0.0;   // rad/s
  double max_torque = 0.0; // N m
};

inline double clamp_target(double target, double limit) { return std::clamp(target, -limit, limit); }

inline MotorCommand servo_command(const ServoConfig& servo, double target, double angle, bool limp) {
  if (limp) return {0.0, 0.0};
  const double velocity = std::clamp(servo.gain * (target - angle), -servo.max_speed, servo.max_speed);
  return {velocity, servo.max_torque};
}

}  // namespace vertebra::sim
