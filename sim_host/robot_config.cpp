#include "sim_host/robot_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim_host/body_plan.hpp"
#include "sim_host/config_error.hpp"
#include "sim_host/toml_reader.hpp"

namespace vertebra::sim {
namespace {

constexpr double kMaxSize = 10.0;       // m
constexpr double kMaxMass = 1000.0;     // kg
constexpr double kMaxJointLimit = 1.4;  // rad: "well inside +/-90 degrees" (80 degrees)
constexpr double kMaxServoGain = 1000.0;   // 1/s
constexpr double kMaxServoSpeed = 100.0;   // rad/s
constexpr double kMaxServoTorque = 1000.0; // N m

void read_world(TableReader& t, WorldConfig& w) {
  t.number("gravity", w.gravity, -100.0, 100.0);
  t.number("step", w.step, kStepRange.min, kStepRange.max);
  t.integer("solver_iterations", w.solver_iterations, kSolverIterationsRange.min, kSolverIterationsRange.max);
  t.number("erp", w.erp, 0.0, 1.0);
  t.number("cfm", w.cfm, 0.0, 1.0);
  t.number("contact_erp", w.contact_erp, 0.0, 1.0);
  t.number("contact_cfm", w.contact_cfm, 0.0, 1.0);
  t.integer("contacts_per_geom", w.contacts_per_geom, 1, 8);
  t.number("settle_time", w.settle_time, 0.0, 10.0);
  t.finish();
}

void read_friction(TableReader& t, FrictionConfig& f) {
  std::string model(to_string(f.model));
  if (t.choice("model", model, {"anisotropic", "isotropic"})) {
    f.model = model == "isotropic" ? FrictionModel::kIsotropic : FrictionModel::kAnisotropic;
  }
  t.number("mu_along", f.mu_along, 0.0, 100.0);
  t.number("mu_across", f.mu_across, 0.0, 100.0);
  t.number("mu_isotropic", f.mu_isotropic, 0.0, 100.0);
  t.finish();
}

void read_legs(TableReader& t, LegConfig& leg) {
  t.number("thigh_length", leg.thigh_length, 0.0, kMaxSize, true);
  t.number("shin_length", leg.shin_length, 0.0, kMaxSize, true);
  t.number("thickness", leg.thickness, 0.0, kMaxSize, true);
  t.number("mass", leg.mass, 0.0, kMaxMass, true);
  t.finish();
}

// One [[robot.module]] entry. Its defaults are the entry before it's, so that a body lists only what changes.
void read_module(TableReader& t, ModuleConfig& m, ConfigErrors& errors) {
  t.integer("count", m.count, 1, kMaxBodyModules);
  t.number("length", m.length, 0.0, kMaxSize, true);
  t.number("width", m.width, 0.0, kMaxSize, true);
  t.number("height", m.height, 0.0, kMaxSize, true);
  t.number("mass", m.mass, 0.0, kMaxMass, true);
  t.number("gap", m.gap, 0.0, kMaxSize);
  std::string joint = m.joint == Attachment::kRigid ? "rigid" : "universal";
  if (t.choice("joint", joint, {"universal", "rigid"})) {
    m.joint = joint == "rigid" ? Attachment::kRigid : Attachment::kUniversal;
  }
  t.number("axes_roll", m.axes_roll, -std::numbers::pi, std::numbers::pi);
  const auto optional = [&t](std::string_view key, std::optional<double>& out, double max, bool positive) {
    double value = 0.0;
    if (t.number(key, value, 0.0, max, positive)) out = value;
  };
  optional("horizontal_limit", m.horizontal_limit, kMaxJointLimit, true);
  optional("vertical_limit", m.vertical_limit, kMaxJointLimit, true);
  if (const toml::table* servo = t.table("servo")) {
    TableReader sv(servo, t.file(), t.dotted("servo"), errors);
    double value = 0.0;
    if (sv.number("gain", value, 0.0, kMaxServoGain, true)) m.servo_gain = value;
    if (sv.number("max_speed", value, 0.0, kMaxServoSpeed, true)) m.servo_max_speed = value;
    if (sv.number("max_torque", value, 0.0, kMaxServoTorque)) m.servo_max_torque = value;
    sv.finish();
  }
  // legs = { ... } gives the module legs (the entry before it's dimensions for the keys it leaves out),
  // legs = false takes them away.
  if (t.is_boolean("legs")) {
    bool legs = m.legs;
    t.boolean("legs", legs);
    if (legs) {
      errors.add(t.where("legs"), t.dotted("legs"), "true is not a leg: give the legs as a table, legs = { ... }");
    }
    m.legs = false;
  } else if (const toml::table* legs = t.table("legs")) {
    m.legs = true;
    TableReader l(legs, t.file(), t.dotted("legs"), errors);
    read_legs(l, m.leg);
  }
  t.finish();
}

void read_body(TableReader& t, RobotConfig& c, ConfigErrors& errors) {
  c.body.name = "body";
  if (!t.has("name")) {
    errors.add(t.where("name"), t.dotted("name"), "missing (a general body is named, e.g. name = \"quadruped\")");
  }
  t.name("name", c.body.name);
  const toml::array* modules = t.table_array("module");
  if (modules == nullptr) return;
  ModuleConfig defaults;
  std::size_t index = 0;
  for (const toml::node& node : *modules) {
    ++index;
    TableReader m(node.as_table(), t.file(), t.dotted("module") + "[" + std::to_string(index) + "]", errors);
    ModuleConfig module = defaults;
    module.count = 1;
    read_module(m, module, errors);
    c.body.modules.push_back(module);
    defaults = module;
  }
}

void read_robot(TableReader& t, RobotConfig& c, ConfigErrors& errors) {
  t.number("horizontal_limit", c.limits.horizontal, 0.0, kMaxJointLimit, true);
  t.number("vertical_limit", c.limits.vertical, 0.0, kMaxJointLimit, true);
  if (t.has("module")) {
    if (t.has("kind")) {
      errors.add(t.where("kind"), t.dotted("kind"),
                 "a body given by [[robot.module]] has no kind: what its modules drive follows from them");
      t.reserve("kind");
    }
    read_body(t, c, errors);
    t.finish();
    return;
  }
  std::string kind(to_string(c.kind));
  if (!t.has("kind")) {
    errors.add(t.where("kind"), t.dotted("kind"),
               "missing (\"snake\" or \"multiped\", or a body given module by module in [[robot.module]])");
  }
  if (t.choice("kind", kind, {"snake", "multiped"})) {
    c.kind = kind == "multiped" ? RobotKind::kMultiped : RobotKind::kSnake;
  }
  if (c.kind == RobotKind::kSnake) {
    SnakeConfig& s = c.snake;
    t.integer("segments", s.segments, kSnakeSegments.min, kSnakeSegments.max);
    t.number("segment_length", s.segment_length, 0.0, kMaxSize, true);
    t.number("segment_width", s.segment_width, 0.0, kMaxSize, true);
    t.number("segment_height", s.segment_height, 0.0, kMaxSize, true);
    t.number("segment_mass", s.segment_mass, 0.0, kMaxMass, true);
    t.number("gap", s.gap, 0.0, kMaxSize);
  } else {
    MultipedConfig& m = c.multiped;
    t.integer("modules", m.modules, kMultipedModules.min, kMultipedModules.max);
    t.number("module_length", m.module_length, 0.0, kMaxSize, true);
    t.number("module_width", m.module_width, 0.0, kMaxSize, true);
    t.number("module_height", m.module_height, 0.0, kMaxSize, true);
    t.number("module_mass", m.module_mass, 0.0, kMaxMass, true);
    t.number("gap", m.gap, 0.0, kMaxSize);
    t.number("thigh_length", m.thigh_length, 0.0, kMaxSize, true);
    t.number("shin_length", m.shin_length, 0.0, kMaxSize, true);
    t.number("leg_thickness", m.leg_thickness, 0.0, kMaxSize, true);
    t.number("leg_mass", m.leg_mass, 0.0, kMaxMass, true);
  }
  t.finish();
}

void read_servo(TableReader& t, ServoConfig& s) {
  t.number("gain", s.gain, 0.0, kMaxServoGain, true);
  t.number("max_speed", s.max_speed, 0.0, kMaxServoSpeed, true);
  t.number("max_torque", s.max_torque, 0.0, kMaxServoTorque);
  t.finish();
}

void read_control(TableReader& t, ControlConfig& c) {
  t.number("period", c.period, kPeriodRange.min, kPeriodRange.max);
  t.finish();
}

std::string number_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

std::string_view to_string(FrictionModel model) {
  return model == FrictionModel::kIsotropic ? "isotropic" : "anisotropic";
}

std::string_view to_string(RobotKind kind) { return kind == RobotKind::kMultiped ? "multiped" : "snake"; }

int RobotConfig::module_count() const {
  if (general()) {
    int n = 0;
    for (const ModuleConfig& m : body.modules) n += m.count;
    return n;
  }
  return kind == RobotKind::kSnake ? snake.segments : multiped.modules;
}

bool RobotConfig::resizable() const { return !general() || body.modules.size() == 1; }

void RobotConfig::set_module_count(int count) {
  if (general()) {
    if (body.modules.size() == 1) body.modules.front().count = count;
  } else if (kind == RobotKind::kSnake) {
    snake.segments = count;
  } else {
    multiped.modules = count;
  }
}

std::string RobotConfig::name() const {
  return (general() ? body.name : std::string(to_string(kind))) + std::to_string(module_count());
}

int steps_per_period(const RobotConfig& config) {
  return static_cast<int>(std::lround(config.control.period / config.world.step));
}

Result<LoadedConfig> load_robot_config(const std::string& path) {
  auto parsed = parse_toml_file(path);
  if (!parsed) return parsed.error();
  const toml::table& root_table = **parsed;

  LoadedConfig loaded;
  loaded.path = path;
  loaded.table = *parsed;
  loaded.robot.source = path;

  ConfigErrors errors;
  TableReader root(&root_table, path, "", errors);
  // [robot] first: its kind decides which keys the table may hold.
  const toml::table* robot = root.table("robot");
  if (robot == nullptr && !root.has("robot")) {
    errors.add({path, 0, 0}, "robot",
               "missing table (it must give at least kind = \"snake\" or \"multiped\", or a body in [[robot.module]])");
  }
  {
    TableReader t(robot, path, "robot", errors);
    if (robot != nullptr) read_robot(t, loaded.robot, errors);
  }
  {
    TableReader t(root.table("world"), path, "world", errors);
    read_world(t, loaded.robot.world);
  }
  {
    TableReader t(root.table("friction"), path, "friction", errors);
    read_friction(t, loaded.robot.friction);
  }
  {
    TableReader t(root.table("servo"), path, "servo", errors);
    read_servo(t, loaded.robot.servo);
  }
  {
    TableReader t(root.table("control"), path, "control", errors);
    read_control(t, loaded.robot.control);
  }
  for (std::string_view reserved : kReservedTables) root.reserve(reserved);
  root.finish();

  if (errors.empty() && loaded.robot.general()) {
    auto kind = actuation(body_plan(loaded.robot));
    if (kind) {
      loaded.robot.kind = *kind;
    } else {
      errors.add(path + ": robot.module: " + kind.error().message);
    }
  }
  if (errors.empty()) {
    if (auto valid = validate(loaded.robot); !valid) {
      errors.add(path + ": " + valid.error().message);
    }
  }
  if (!errors.empty()) return Error{errors.joined()};
  return loaded;
}

IntRange module_count_range(RobotKind kind) { return kind == RobotKind::kSnake ? kSnakeSegments : kMultipedModules; }

std::string module_count_note(RobotKind kind) {
  return " (the module firmware drives at most " + std::to_string(kMaxModules) + " modules" +
         (kind == RobotKind::kSnake ? ", one per joint)" : ")");
}

namespace {

Result<void> validate_general(const RobotConfig& c) {
  const BodyPlan plan = body_plan(c);
  if (plan.modules.size() > static_cast<std::size_t>(kMaxBodyModules)) {
    return Error{"robot.module: " + std::to_string(plan.modules.size()) + " modules, more than " +
                 std::to_string(kMaxBodyModules)};
  }
  auto kind = actuation(plan);
  if (!kind) return Error{"robot.module: " + kind.error().message};
  if (*kind != c.kind) return Error{"the robot's kind is not what its modules drive (set it from actuation())"};
  const int neurons = static_cast<int>(plan.drives.size());
  if (neurons > kMaxModules) {
    return Error{"robot.module: the body has " + std::to_string(neurons) + " jointed modules" +
                 module_count_note(c.kind)};
  }
  double highest = 0.0;
  for (const ModuleConfig& m : plan.modules) highest = std::max(highest, m.height);
  for (std::size_t i = 0; i < plan.modules.size(); ++i) {
    const ModuleConfig& m = plan.modules[i];
    if (!m.legs) continue;
    const std::string where = "robot.module: module " + std::to_string(i + 1) + "'s legs.";
    if (!(m.leg.shin_length > highest / 2.0)) {
      return Error{where + "shin_length = " + number_text(m.leg.shin_length) +
                   " must exceed half of the highest module's height, or the body rests on the ground"};
    }
    if (!(m.leg.thickness < m.leg.thigh_length) || !(m.leg.thickness < m.leg.shin_length)) {
      return Error{where + "thickness = " + number_text(m.leg.thickness) +
                   " must be smaller than its thigh_length and shin_length"};
    }
  }
  return {};
}

}  // namespace

Result<void> validate(const RobotConfig& c) {
  if (c.general()) {
    if (auto valid = validate_general(c); !valid) return valid;
  } else {
    const bool snake = c.kind == RobotKind::kSnake;
    const IntRange range = module_count_range(c.kind);
    const int value = snake ? c.snake.segments : c.multiped.modules;
    if (value < range.min || value > range.max) {
      return Error{std::string(snake ? "robot.segments" : "robot.modules") + " = " + std::to_string(value) +
                   " is out of range [" + std::to_string(range.min) + ", " + std::to_string(range.max) + "]" +
                   module_count_note(c.kind)};
    }
  }
  if (!(c.world.step > 0.0) || !(c.control.period >= c.world.step)) {
    return Error{"control.period = " + number_text(c.control.period) + " must be at least world.step = " +
                 number_text(c.world.step)};
  }
  const double steps = c.control.period / c.world.step;
  if (std::abs(steps - std::round(steps)) > 1e-6 * steps) {
    return Error{"control.period = " + number_text(c.control.period) + " is not a whole number of world.step = " +
                 number_text(c.world.step)};
  }
  if (!c.general() && c.kind == RobotKind::kMultiped) {
    const MultipedConfig& m = c.multiped;
    if (!(m.shin_length > m.module_height / 2.0)) {
      return Error{"robot.shin_length = " + number_text(m.shin_length) +
                   " must exceed half of robot.module_height, or the body rests on the ground"};
    }
    if (!(m.leg_thickness < m.thigh_length) || !(m.leg_thickness < m.shin_length)) {
      return Error{"robot.leg_thickness = " + number_text(m.leg_thickness) +
                   " must be smaller than robot.thigh_length and robot.shin_length"};
    }
  }
  return {};
}

}  // namespace vertebra::sim
