#include "sim_host/snake.hpp"

#include <string>

#include "sim_host/world.hpp"

namespace vertebra::sim {

RobotModel build_snake(World& world, const RobotConfig& config) {
  const SnakeConfig& s = config.snake;
  RobotModel model;
  model.kind = RobotKind::kSnake;
  const double pitch = s.segment_length + s.gap;
  const double z = s.segment_height / 2.0;
  const Vec3 size{s.segment_length, s.segment_width, s.segment_height};
  for (int i = 0; i < s.segments; ++i) {
    make_body(model, world, "segment" + std::to_string(i + 1), {-i * pitch, 0.0, z}, {BoxSpec{size, {}, {1, 0, 0}}},
              s.segment_mass);
  }
  for (int i = 0; i + 1 < s.segments; ++i) {
    const Vec3 anchor{-i * pitch - s.segment_length / 2.0 - s.gap / 2.0, 0.0, z};
    // ODE measures a universal joint's angles as body 1's rotation relative to body 2; with body 1 on the head
    // side, axis1 = +z and axis2 = -y give the conventions of robot_model.hpp.
    dJointID joint = make_universal(world, model, i, i + 1, anchor, {0, 0, 1}, {0, -1, 0}, config.limits);
    model.actuators.push_back({joint, i, 1.0, "joint" + std::to_string(i + 1)});
  }
  model.command_count = s.segments - 1;
  model.head_body = 0;
  model.tail_body = s.segments - 1;
  model.heading_body = -1;
  model.body_length = s.segments * s.segment_length + (s.segments - 1) * s.gap;
  return model;
}

}  // namespace vertebra::sim
