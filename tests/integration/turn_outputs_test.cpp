// The step alphabet's turn outputs (app::Turn): scripted, the head's "turn left" must turn the body
// counterclockwise and "turn right" clockwise, on both robots, against the plain wave on the same seed. This is
// what fixes kSnakeLeftSign and kMultipedLeftSign: a sign that does not match the body fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "firmware/app/robot_profile.hpp"
#include "sim_host/plant.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

// The body's yaw change in rad (counterclockwise positive) over `seconds` of the wave, every follower
// continuing it and the head taking `head_output` each period.
// The shipped robot's step profile, with the turn outputs.
app::RobotProfile with_turns(const LoadedConfig& config) {
  const auto n = static_cast<std::uint8_t>(profile_of(config).modules);
  return config.robot.kind == RobotKind::kSnake ? app::snake_step_profile(n, 6, 5, 1.0f, 0, 3, true)
                                                : app::multiped_step_profile(n, 6, 5, 1.2f, 0.2f, 1.0472f, 5, true);
}

double yaw_change(const std::string& robot, std::uint8_t head_output, double seconds) {
  const LoadedConfig config = shipped(robot);
  const app::RobotProfile profile = with_turns(config);
  EXPECT_EQ(profile.turn_outputs, 2);
  EXPECT_EQ(profile.validate(), app::ProfileError::kOk);
  auto created = Plant::create(config.robot, 1);
  EXPECT_TRUE(created.ok());
  Plant plant = std::move(created.value());
  std::vector<std::uint8_t> phase(static_cast<std::size_t>(profile.modules), 0);
  Vec3 heading = plant.heading();
  double yaw = 0.0;
  const int periods = static_cast<int>(std::lround(seconds / config.robot.control.period));
  for (int k = 0; k < periods; ++k) {
    std::vector<std::uint8_t> next(phase.size());
    for (std::uint8_t j = 0; j < profile.modules; ++j) {
      core::Levels<app::Cap> levels;
      levels.fill(core::kAbsent);
      const std::size_t slot = profile.phase_slot(j);
      levels[slot] = j == 0 ? phase[0] : phase[j - 1u];  // the head's own last phase, a follower's feeder's
      next[j] = profile.target_index(j, j == 0 ? head_output : std::uint8_t{0}, levels);
      const hal::JointTargets t = profile.alphabet[next[j]];
      plant.set_targets(j, t.horizontal, t.vertical);
    }
    phase = next;
    plant.advance();
    const Vec3 h = plant.heading();
    yaw += std::atan2(heading.x * h.y - heading.y * h.x, dot(heading, h));
    heading = h;
  }
  return yaw;
}

void expect_turns(const std::string& robot) {
  const LoadedConfig config = shipped(robot);
  const app::RobotProfile plain = with_turns(config);
  const auto left = static_cast<std::uint8_t>(plain.deviations() + static_cast<int>(app::Turn::kLeft));
  const auto right = static_cast<std::uint8_t>(plain.deviations() + static_cast<int>(app::Turn::kRight));
  const double wave = yaw_change(robot, 0, 20.0);
  const double to_left = yaw_change(robot, left, 20.0);
  const double to_right = yaw_change(robot, right, 20.0);
  std::printf("%s: yaw over 20 s: wave %.2f rad, turn left %.2f, turn right %.2f\n", robot.c_str(), wave, to_left,
              to_right);
  // At least 0.5 rad (29 degrees) more than the wave's own drift, in 20 s (measured: snake6 about 15 rad,
  // multiped6 about 1 rad; with the other sign each turns the wrong way by as much).
  EXPECT_GT(to_left - wave, 0.5) << robot << ": turn left must turn the body counterclockwise";
  EXPECT_LT(to_right - wave, -0.5) << robot << ": turn right must turn the body clockwise";
}

TEST(TurnOutputs, TheSnakesTurnsSteerItsBody) { expect_turns("snake6"); }
TEST(TurnOutputs, TheMultipedsTurnsSteerItsBody) { expect_turns("multiped6"); }

}  // namespace
}  // namespace vertebra::sim::lockstep::test
