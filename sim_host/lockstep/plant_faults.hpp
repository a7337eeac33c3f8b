// Faults of the robot's body that the plant node injects (docs/robustness.md): a motor that sticks at one angle,
// and noise on the joint angles the SENSOR frames carry. PlantNode consults a PlantFaults when one is set; without
// one (the default) nothing here runs. Seeded: the same seed gives the same noise.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/plant.hpp"

namespace vertebra::sim::lockstep {

// Module `module`'s motor sticks from `time_s` on: its joint holds `angle` (rad, horizontal; the vertical holds
// where it was), or, without one, both angles the joint had when it stuck, whatever MOTOR says. The node keeps
// running and deciding; only its motor no longer follows.
struct MotorStick {
  int module = 0;
  double time_s = 0.0;
  std::optional<double> angle;
};

class PlantFaults {
 public:
  PlantFaults(std::vector<MotorStick> sticks, double sensor_noise_sd, std::uint64_t seed)
      : sticks_(std::move(sticks)), noise_sd_(sensor_noise_sd), rng_(seed ^ 0x5E4502A1C0FFEEull) {
    held_.resize(sticks_.size());
  }

  bool any() const { return !sticks_.empty() || noise_sd_ > 0.0; }

  // The angles SENSOR reports for joint `joint` (0-based): the measured ones plus N(0, sd) each.
  JointAngles sensed(int joint, JointAngles a) {
    static_cast<void>(joint);
    if (noise_sd_ <= 0.0) return a;
    std::normal_distribution<double> n(0.0, noise_sd_);
    const double dh = n(rng_);
    const double dv = n(rng_);
    a.h += dh;
    a.v += dv;
    ++noisy_readings_;
    noise_sum_sq_ += dh * dh + dv * dv;
    return a;
  }

  // Whether joint `joint`'s motor is stuck at `time` (simulated s); if so, the targets it holds in `held`. The
  // angle is taken the first time it is asked after the stick's time.
  bool stuck(const Plant& plant, int joint, double time, JointAngles& held) {
    for (std::size_t i = 0; i < sticks_.size(); ++i) {
      const MotorStick& s = sticks_[i];
      if (s.module != joint + 1 || time < s.time_s) continue;
      if (!held_[i]) {
        JointAngles a = plant.angles(joint);
        if (s.angle) a.h = *s.angle;
        held_[i] = a;
      }
      held = *held_[i];
      ++stuck_cycles_;
      return true;
    }
    return false;
  }

  // summary.json's account of what was injected.
  nlohmann::json summary() const {
    nlohmann::json j = nlohmann::json::object();
    if (noise_sd_ > 0.0) {
      const double readings = 2.0 * static_cast<double>(noisy_readings_);
      j["sensor_noise"] = {{"sd_rad", noise_sd_},
                           {"readings", 2 * noisy_readings_},
                           {"measured_sd_rad", readings > 0 ? std::sqrt(noise_sum_sq_ / readings) : 0.0}};
    }
    if (!sticks_.empty()) {
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t i = 0; i < sticks_.size(); ++i) {
        nlohmann::json s = {{"module", sticks_[i].module}, {"time_s", sticks_[i].time_s}};
        if (held_[i]) s["held_rad"] = {held_[i]->h, held_[i]->v};
        list.push_back(s);
      }
      j["motor_sticks"] = list;
      j["stuck_cycles"] = stuck_cycles_;
    }
    return j;
  }

 private:
  std::vector<MotorStick> sticks_;
  std::vector<std::optional<JointAngles>> held_;
  double noise_sd_ = 0.0;
  std::mt19937_64 rng_;
  std::uint64_t noisy_readings_ = 0;
  double noise_sum_sq_ = 0.0;
  std::uint64_t stuck_cycles_ = 0;
};

}  // namespace vertebra::sim::lockstep
