// The robot-and-world description read from a TOML file (configs/snake6.toml, configs/multiped6.toml). Units are
// SI (m, kg, s, rad, N m). Every key has a default (the values below); a key the parser does not know is an
// error, except in the tables reserved for other parsers ([learner], [neurons]), which are kept in `table` for
// them. docs/simulator.md lists every key.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/core/capacity.hpp"
#include "sim_host/result.hpp"

namespace toml {
inline namespace v3 {
class table;
}
}  // namespace toml

namespace vertebra::sim {

// The ranges of the values both the robot file and a flag can set, stated once: the TOML reader checks the
// key and the flag's validator the flag against the same constant.
struct IntRange {
  int min;
  int max;
};
struct RealRange {
  double min;
  double max;
};
// The module count is the module firmware's capacity (one neuron a module), for every command: a robot the
// simulator builds can also learn. A snake of N segments has N - 1 jointed modules.
inline constexpr int kMaxModules = static_cast<int>(core::NodeCapacity::kNeurons);  // 24
inline constexpr IntRange kSnakeSegments{2, kMaxModules + 1};  // robot.segments, --segments
inline constexpr IntRange kMultipedModules{1, kMaxModules};    // robot.modules, --segments
// A general body's modules ([[robot.module]]), jointed or not; at most kMaxModules of them drive something.
inline constexpr int kMaxBodyModules = 64;
inline constexpr RealRange kStepRange{1e-4, 0.02};  // world.step, --step (s)
inline constexpr RealRange kPeriodRange{1e-4, 10.0};  // control.period, --period (s)
inline constexpr IntRange kSolverIterationsRange{1, 1000};  // world.solver_iterations, --solver-iterations

enum class FrictionModel { kAnisotropic, kIsotropic };
enum class RobotKind { kSnake, kMultiped };

std::string_view to_string(FrictionModel model);
std::string_view to_string(RobotKind kind);

struct WorldConfig {
  double gravity = -9.81;        // m/s^2 along the world's z axis
  double step = 0.005;           // s, fixed physics step (docs/simulator.md shows why 5 ms)
  int solver_iterations = 10;    // dWorldQuickStep iterations
  double erp = 0.2;              // joint error reduction
  double cfm = 1e-5;             // joint constraint force mixing
  double contact_erp = 0.5;      // ground contact softness (dContactSoftERP)
  double contact_cfm = 1e-4;     // ground contact softness (dContactSoftCFM)
  int contacts_per_geom = 4;     // at most this many ground contacts per collision box
  double settle_time = 0.5;      // s simulated before t = 0 with all targets at 0, so runs start at rest
};

struct FrictionConfig {
  FrictionModel model = FrictionModel::kAnisotropic;
  double mu_along = 0.1;     // anisotropic: along a body's long axis (scales / passive wheels slide)
  double mu_across = 1.0;    // anisotropic: across it
  double mu_isotropic = 0.5; // isotropic: every direction
};

struct SnakeConfig {
  int segments = 6;
  double segment_length = 0.10;  // m, along the body
  double segment_width = 0.05;   // m
  double segment_height = 0.04;  // m
  double segment_mass = 0.2;     // kg
  double gap = 0.005;            // m between neighbouring segments (the universal joint sits in the middle)
};

struct MultipedConfig {
  int modules = 6;
  double module_length = 0.10;  // m, along the body
  double module_width = 0.06;   // m
  double module_height = 0.04;  // m
  double module_mass = 0.2;     // kg
  double gap = 0.005;           // m between neighbouring modules (rigidly joined)
  double thigh_length = 0.05;   // m, the L's horizontal bar, from the module's side outwards
  double shin_length = 0.06;    // m, the L's vertical bar, from the thigh down to the foot
  double leg_thickness = 0.015; // m, square cross-section of both bars
  double leg_mass = 0.05;       // kg per leg
};

// The general modular body ([[robot.module]] in the file): a chain of modules from the head, each a box with
// an optional pair of L-shaped legs, attached to the module before it either by a motorised universal joint or
// rigidly. Consecutive entries may repeat a module (`count`). The seed's snake and multiped are two bodies of
// this form (configs/snake6.toml, configs/multiped6.toml); `kind = "snake"` and `kind = "multiped"` with their
// own keys are a shorter way to write them (body_plan.hpp expands either form into one list of modules).
enum class Attachment { kUniversal, kRigid };

struct LegConfig {
  double thigh_length = 0.05;   // m, the L's horizontal bar, from the module's side outwards
  double shin_length = 0.06;    // m, the L's vertical bar, from the thigh down to the foot
  double thickness = 0.015;     // m, square cross-section of both bars
  double mass = 0.05;           // kg per leg
};

struct ModuleConfig {
  int count = 1;                // this many identical modules in a row
  double length = 0.10;         // m, along the body
  double width = 0.05;          // m
  double height = 0.04;         // m
  double mass = 0.2;            // kg
  double gap = 0.005;           // m to the module before it (unused for the head)
  Attachment joint = Attachment::kUniversal;  // to the module before it (unused for the head)
  // The universal joint's axes turned about the body's long axis, rad: 0 puts the first axis (h) vertical and
  // the second (v) lateral, pi/2 the first lateral and the second vertical (a pitch-yaw module of a modular
  // snake). For the joint to the module before it.
  double axes_roll = 0.0;
  bool legs = false;
  LegConfig leg;
  // Overrides, for this module's joints (the one to the module before it, or its legs), of [robot]'s joint
  // limits and of [servo]; unset: the robot's.
  std::optional<double> horizontal_limit;
  std::optional<double> vertical_limit;
  std::optional<double> servo_gain;
  std::optional<double> servo_max_speed;
  std::optional<double> servo_max_torque;
};

struct BodyConfig {
  std::string name;                   // the reference speeds' key is the name and the module count: "snake6"
  std::vector<ModuleConfig> modules;  // empty: the body is the snake or multiped shorthand of RobotConfig::kind
};

struct JointLimitsConfig {
  double horizontal = 1.2;  // rad, stop at +/- this (well inside 90 degrees); targets are clamped to it
  double vertical = 1.2;    // rad
};

// A hobby-servo-like position servo: velocity = gain * (target - angle), capped at max_speed, applied with at most
// max_torque (ODE's dParamFMax), recomputed every physics step.
struct ServoConfig {
  double gain = 10.0;      // 1/s
  double max_speed = 6.0;  // rad/s
  double max_torque = 1.0; // N m
};

struct ControlConfig {
  double period = 0.1;  // s between controller decisions (a whole number of physics steps)
};

struct RobotConfig {
  std::string source;  // the file it came from ("" when built in code)
  WorldConfig world;
  FrictionConfig friction;
  // What the modules drive, and so which output alphabets, gaits and baselines apply: the joints of a spine
  // (kSnake) or pairs of legs (kMultiped). With a general body it follows from the body (body_plan.hpp).
  RobotKind kind = RobotKind::kSnake;
  SnakeConfig snake;        // kind = "snake" shorthand
  MultipedConfig multiped;  // kind = "multiped" shorthand
  BodyConfig body;          // the general form; when it lists modules, snake and multiped are unused
  JointLimitsConfig limits;
  ServoConfig servo;
  ControlConfig control;

  // Segments of a snake, modules of a multiped or of a general body.
  int module_count() const;
  // Whether set_module_count() applies: always for the shorthands, for a general body when it is one repeated
  // module (a single [[robot.module]] entry).
  bool resizable() const;
  void set_module_count(int count);
  // "snake6", "multiped6": the key of configs/reference_speeds.toml.
  std::string name() const;
  bool general() const { return !body.modules.empty(); }
};

// The whole file: the robot, plus the parsed TOML document so the learning code can read its own tables with
// the same TableReader and error style.
struct LoadedConfig {
  RobotConfig robot;
  std::shared_ptr<const toml::table> table;
  std::string path;
};

// Top-level tables the robot parser accepts without reading them.
inline constexpr std::string_view kReservedTables[] = {"learner", "neurons"};

Result<LoadedConfig> load_robot_config(const std::string& path);

// Checks the relations between keys, after command-line overrides (counts in range, the control period a whole
// number of steps). Messages name the key.
Result<void> validate(const RobotConfig& config);

// The range of robot.segments (snake) or robot.modules (multiped), and why it ends there (for messages).
IntRange module_count_range(RobotKind kind);
std::string module_count_note(RobotKind kind);

// Physics steps per control period (period / step, rounded).
int steps_per_period(const RobotConfig& config);

}  // namespace vertebra::sim
