// A chain of coupled phase oscillators, one per module: the central pattern generator the SPSA baseline tunes
// (after "Distributed online learning of central pattern generators in modular robots", Christensen, Sproewitz
// and Ijspeert). Module i has an amplitude A_i, a frequency f_i and a phase lag psi_i behind its head-side
// neighbour; its phase follows
//   dphi_i/dt = 2 pi f_i + w sin(phi_{i-1} - psi_i - phi_i) + w sin(phi_{i+1} + psi_{i+1} - phi_i)
// (the terms of missing neighbours left out), so once locked each module lags the one before it by psi_i and a
// wave runs down the body. Each module needs only its neighbours' phases and its tail-side neighbour's lag:
// local communication, as on the robot's bus.
//
// A module's joint targets: the snake's horizontal A_i sin(phi_i) (vertical 0); the multiped's left leg swings
// A_i sin(phi_i) and lifts kLiftAmplitude sin(phi_i + kLiftPhase), the leg path of the step alphabet and of the
// sweep's best metachronal gait (the right leg follows in counterphase in the body).
#pragma once

#include <span>
#include <vector>

#include "sim_host/plant.hpp"

namespace vertebra::sim::baselines {

struct OscillatorParams {
  double amplitude = 0.0;     // rad
  double frequency_hz = 1.0;
  double phase_lag = 0.0;     // rad behind the head-side neighbour (unused for the head)
};

inline constexpr double kLiftAmplitude = 0.2;   // rad, the multiped's lift (robot_profile.hpp's leg path)
inline constexpr double kLiftPhase = 1.0472;    // rad, pi/3

class CoupledOscillators {
 public:
  // `coupling` is w in rad/s. Every phase starts at 0.
  CoupledOscillators(int modules, double coupling);

  // Integrates the phases over `seconds` (in Euler steps of at most 10 ms, well inside the coupling's stability).
  void advance(std::span<const OscillatorParams> params, double seconds);

  double phase(int module) const { return phases_[static_cast<std::size_t>(module)]; }
  int modules() const { return static_cast<int>(phases_.size()); }

  // Module `module`'s joint targets for a robot of `kind`.
  JointAngles targets(int module, const OscillatorParams& p, RobotKind kind) const;

 private:
  std::vector<double> phases_;
  std::vector<double> rates_;
  double coupling_;
};

}  // namespace vertebra::sim::baselines
