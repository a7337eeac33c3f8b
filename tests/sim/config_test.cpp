// Robot config parsing: the shipped files, and every kind of mistake reported with file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "sim_host/body_plan.hpp"
#include "sim_host/robot_config.hpp"
#include "sim_host/toml_reader.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

using test::scratch_dir;
using test::write_file;

constexpr const char* kMinimalSnake = "[robot]\nkind = \"snake\"\n";

std::string load_error(const std::string& path) {
  auto loaded = load_robot_config(path);
  EXPECT_FALSE(loaded.ok()) << path << " loaded although it is wrong";
  return loaded.ok() ? std::string() : loaded.error().message;
}

TEST(Config, ShippedSnakeHasTheSeedsBody) {
  const RobotConfig c = test::shipped("snake6");
  EXPECT_EQ(c.kind, RobotKind::kSnake);
  ASSERT_TRUE(c.general());
  EXPECT_EQ(c.module_count(), 6);
  const BodyPlan plan = body_plan(c);
  ASSERT_EQ(plan.modules.size(), 6u);
  EXPECT_DOUBLE_EQ(plan.modules[0].length, 0.10);
  EXPECT_DOUBLE_EQ(plan.modules[5].mass, 0.2);
  EXPECT_EQ(plan.drives.size(), 5u);  // one neuron per joint
  EXPECT_EQ(plan.groups.size(), 6u);  // six rigid bodies
  EXPECT_TRUE(uniform(plan));
  EXPECT_EQ(c.friction.model, FrictionModel::kAnisotropic);
  EXPECT_DOUBLE_EQ(c.friction.mu_along, 0.1);
  EXPECT_DOUBLE_EQ(c.friction.mu_across, 1.0);
  EXPECT_DOUBLE_EQ(c.control.period, 0.1);
  EXPECT_EQ(steps_per_period(c), 20);
  EXPECT_EQ(c.name(), "snake6");
}

TEST(Config, ShippedMultipedHasTwelveLegs) {
  const RobotConfig c = test::shipped("multiped6");
  EXPECT_EQ(c.kind, RobotKind::kMultiped);
  EXPECT_EQ(c.module_count(), 6);
  const BodyPlan plan = body_plan(c);
  EXPECT_EQ(plan.drives.size(), 6u);  // one neuron per leg pair
  EXPECT_EQ(plan.groups.size(), 1u);  // one rigid trunk
  for (const ModuleConfig& m : plan.modules) EXPECT_TRUE(m.legs);
  EXPECT_EQ(c.name(), "multiped6");
}

TEST(Config, MissingKeysTakeDefaults) {
  const std::string path = write_file(scratch_dir(), "minimal.toml", kMinimalSnake);
  auto loaded = load_robot_config(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->robot.snake.segments, SnakeConfig{}.segments);
  EXPECT_DOUBLE_EQ(loaded->robot.world.step, WorldConfig{}.step);
  EXPECT_EQ(loaded->robot.source, path);
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  const std::string path = write_file(scratch_dir(), "bad.toml", std::string(kMinimalSnake) + "[world]\nstepp = 0.002\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find(path + ":4:1: key 'world.stepp': unknown key"), std::string::npos) << error;
}

TEST(Config, UnknownTableIsAnError) {
  const std::string path = write_file(scratch_dir(), "bad.toml", std::string(kMinimalSnake) + "\n[wrold]\nstep = 0.002\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find(path + ":4:"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'wrold': unknown key"), std::string::npos) << error;
}

TEST(Config, KeyOfTheOtherRobotKindIsUnknown) {
  const std::string path = write_file(scratch_dir(), "bad.toml", "[robot]\nkind = \"snake\"\nmodules = 4\n");
  EXPECT_NE(load_error(path).find(path + ":3:1: key 'robot.modules': unknown key"), std::string::npos);
}

TEST(Config, WrongTypeNamesBothTypes) {
  const std::string path = write_file(scratch_dir(), "bad.toml", std::string(kMinimalSnake) + "[world]\nstep = \"fast\"\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find(path + ":4:"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'world.step': expected a number, got a string"), std::string::npos) << error;
}

TEST(Config, FloatWhereAnIntegerIsNeeded) {
  const std::string path = write_file(scratch_dir(), "bad.toml", "[robot]\nkind = \"snake\"\nsegments = 6.5\n");
  EXPECT_NE(load_error(path).find("key 'robot.segments': expected an integer, got a float"), std::string::npos);
}

TEST(Config, OutOfRangeValueShowsTheRange) {
  const std::string path = write_file(scratch_dir(), "bad.toml", "[robot]\nkind = \"snake\"\nsegments = 100\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find(path + ":3:"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'robot.segments': 100 is out of range [2, 25]"), std::string::npos) << error;
}

TEST(Config, JointLimitMustStayWellInsideNinetyDegrees) {
  const std::string path =
      write_file(scratch_dir(), "bad.toml", "[robot]\nkind = \"snake\"\nhorizontal_limit = 1.6\n");
  EXPECT_NE(load_error(path).find("key 'robot.horizontal_limit': 1.6 is out of range"), std::string::npos);
}

TEST(Config, BadChoiceListsTheChoices) {
  const std::string path =
      write_file(scratch_dir(), "bad.toml", std::string(kMinimalSnake) + "[friction]\nmodel = \"sticky\"\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find("key 'friction.model': \"sticky\" is not one of \"anisotropic\", \"isotropic\""),
            std::string::npos)
      << error;
}

TEST(Config, MissingFileIsNamed) {
  const std::string path = scratch_dir() + "/does-not-exist.toml";
  const std::string error = load_error(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

TEST(Config, SyntaxErrorGivesTheLine) {
  const std::string path = write_file(scratch_dir(), "bad.toml", std::string(kMinimalSnake) + "[world\nstep = 1\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find(path + ":3:"), std::string::npos) << error;
  EXPECT_NE(error.find("TOML syntax error"), std::string::npos) << error;
}

TEST(Config, ASyntaxErrorIsOneLineEvenWhenItQuotesANewline) {
  // toml++ quotes what it stopped at; here "n" and the newline after it (found by fuzz_robot_toml).
  const std::string path = write_file(scratch_dir(), "bad.toml", "[world]\nstep =n\n\n[robot]\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find(path + ":2:"), std::string::npos) << error;
  EXPECT_NE(error.find("TOML syntax error"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find("\\n"), std::string::npos) << error;  // the newline, written as an escape
}

// The general form: a body module by module. An entry's keys default to the entry before it's.
constexpr const char* kWorm =
    "[robot]\nname = \"worm\"\n"
    "[[robot.module]]\nlength = 0.2\nwidth = 0.1\n"
    "[[robot.module]]\ncount = 3\nlength = 0.1\ngap = 0.01\n";

TEST(Config, AGeneralBodyIsReadModuleByModule) {
  const std::string path = write_file(scratch_dir(), "worm.toml", kWorm);
  auto loaded = load_robot_config(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const RobotConfig& c = loaded->robot;
  EXPECT_EQ(c.kind, RobotKind::kSnake);  // its modules drive joints
  EXPECT_EQ(c.name(), "worm4");
  EXPECT_FALSE(c.resizable());
  const BodyPlan plan = body_plan(c);
  ASSERT_EQ(plan.modules.size(), 4u);
  EXPECT_DOUBLE_EQ(plan.modules[0].length, 0.2);
  EXPECT_DOUBLE_EQ(plan.modules[1].length, 0.1);
  EXPECT_DOUBLE_EQ(plan.modules[3].width, 0.1);  // from the first entry
  EXPECT_DOUBLE_EQ(plan.modules[3].gap, 0.01);
  EXPECT_EQ(plan.drives.size(), 3u);
  EXPECT_FALSE(uniform(plan));
}

TEST(Config, AGeneralBodyOfOneRepeatedModuleIsResizable) {
  const std::string path = write_file(scratch_dir(), "worm.toml",
                                      "[robot]\nname = \"worm\"\n[[robot.module]]\ncount = 5\n");
  auto loaded = load_robot_config(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  RobotConfig c = loaded->robot;
  ASSERT_TRUE(c.resizable());
  c.set_module_count(9);
  EXPECT_EQ(c.name(), "worm9");
  EXPECT_EQ(body_plan(c).drives.size(), 8u);
  EXPECT_TRUE(validate(c).ok());
  c.set_module_count(1);  // one module: nothing to drive
  ASSERT_FALSE(validate(c).ok());
  EXPECT_NE(validate(c).error().message.find("nothing to drive"), std::string::npos) << validate(c).error().message;
}

TEST(Config, AGeneralBodyHasNoKind) {
  const std::string both = write_file(scratch_dir(), "both.toml",
                                      "[robot]\nkind = \"snake\"\nname = \"worm\"\n[[robot.module]]\ncount = 3\n");
  const std::string error = load_error(both);
  EXPECT_NE(error.find(both + ":2:8: key 'robot.kind': a body given by [[robot.module]] has no kind"), std::string::npos)
      << error;
  EXPECT_EQ(error.find("unknown key"), std::string::npos) << error;
}

TEST(Config, AGeneralBodyNamesItsMistakes) {
  const std::string path = write_file(scratch_dir(), "bad.toml",
                                      "[robot]\nname = \"Worm2\"\n"
                                      "[[robot.module]]\ncount = 0\njoint = \"hinge\"\nlegs = true\nlenght = 1\n"
                                      "[[robot.module]]\nlegs = { thigh_length = -1, toes = 5 }\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find("key 'robot.name': \"Worm2\" is not a name"), std::string::npos) << error;
  EXPECT_NE(error.find(path + ":4:9: key 'robot.module[1].count': 0 is out of range [1, 64]"), std::string::npos)
      << error;
  EXPECT_NE(error.find("key 'robot.module[1].joint': \"hinge\" is not one of \"universal\", \"rigid\""),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("key 'robot.module[1].legs': true is not a leg"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'robot.module[1].lenght': unknown key"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'robot.module[2].legs.thigh_length': -1 is out of range"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'robot.module[2].legs.toes': unknown key"), std::string::npos) << error;
}

TEST(Config, AModuleHasItsOwnJointAxesLimitsAndServo) {
  const std::string path = write_file(scratch_dir(), "worm.toml",
                                      "[robot]\nname = \"worm\"\nhorizontal_limit = 1.0\n[servo]\ngain = 8\n"
                                      "[[robot.module]]\n"
                                      "[[robot.module]]\naxes_roll = 1.5\nhorizontal_limit = 0.5\n"
                                      "servo = { gain = 5, max_torque = 2 }\n"
                                      "[[robot.module]]\naxes_roll = 0\n");
  auto loaded = load_robot_config(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const BodyPlan plan = body_plan(loaded->robot);
  ASSERT_EQ(plan.drives.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.drives[0].axes_roll, 1.5);
  EXPECT_DOUBLE_EQ(plan.drives[0].limits.horizontal, 0.5);
  EXPECT_DOUBLE_EQ(plan.drives[0].limits.vertical, 1.2);  // the robot's
  EXPECT_DOUBLE_EQ(plan.drives[0].servo.gain, 5.0);
  EXPECT_DOUBLE_EQ(plan.drives[0].servo.max_torque, 2.0);
  EXPECT_DOUBLE_EQ(plan.drives[0].servo.max_speed, 6.0);
  // The third entry keeps the second's overrides (an entry defaults to the one before it) but not its roll.
  EXPECT_DOUBLE_EQ(plan.drives[1].axes_roll, 0.0);
  EXPECT_DOUBLE_EQ(plan.drives[1].limits.horizontal, 0.5);
  EXPECT_DOUBLE_EQ(plan.drives[1].servo.gain, 5.0);
  EXPECT_FALSE(uniform(plan));

  const std::string bad = write_file(scratch_dir(), "bad.toml",
                                     "[robot]\nname = \"worm\"\n[[robot.module]]\ncount = 3\naxes_roll = 4\n"
                                     "horizontal_limit = 2\nservo = { gian = 1, max_speed = 0 }\n");
  const std::string error = load_error(bad);
  EXPECT_NE(error.find("key 'robot.module[1].axes_roll': 4 is out of range"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'robot.module[1].horizontal_limit': 2 is out of range (0, 1.4]"), std::string::npos)
      << error;
  EXPECT_NE(error.find("key 'robot.module[1].servo.gian': unknown key"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'robot.module[1].servo.max_speed': 0 is out of range (0, 100]"), std::string::npos)
      << error;
}

TEST(Config, AGeneralBodyMustBeNamed) {
  const std::string path = write_file(scratch_dir(), "bad.toml", "[robot]\n[[robot.module]]\ncount = 3\n");
  EXPECT_NE(load_error(path).find("key 'robot.name': missing"), std::string::npos);
}

TEST(Config, AGeneralBodyDrivesJointsOrLegsNotBoth) {
  const std::string path = write_file(
      scratch_dir(), "bad.toml",
      "[robot]\nname = \"centaur\"\n[[robot.module]]\ncount = 3\nlegs = { shin_length = 0.06 }\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find("robot.module: the body drives both joints (behind modules 1, 2) and legs (of modules 1, 2, 3)"),
            std::string::npos)
      << error;
}

TEST(Config, AGeneralBodysLegsMustHoldItUp) {
  const std::string path = write_file(scratch_dir(), "bad.toml",
                                      "[robot]\nname = \"low\"\n[[robot.module]]\ncount = 2\njoint = \"rigid\"\n"
                                      "height = 0.2\nlegs = { shin_length = 0.05 }\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find("module 1's legs.shin_length = 0.05 must exceed half of the highest module's height"),
            std::string::npos)
      << error;
}

TEST(Config, AnEmptyModuleListIsNotABody) {
  const std::string path = write_file(scratch_dir(), "bad.toml", "[robot]\nname = \"none\"\nmodule = []\n");
  EXPECT_NE(load_error(path).find("key 'robot.module': expected an array of tables"), std::string::npos);
}

TEST(Config, MissingRobotKind) {
  const std::string path = write_file(scratch_dir(), "bad.toml", "[robot]\nsegments = 6\n");
  EXPECT_NE(load_error(path).find("key 'robot.kind': missing"), std::string::npos);
}

TEST(Config, EveryMistakeOfAFileIsReported) {
  const std::string path = write_file(scratch_dir(), "bad.toml",
                                      "[robot]\nkind = \"snake\"\nsegments = 1\n[servo]\ngain = -1\nspeed = 3\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find("robot.segments"), std::string::npos) << error;
  EXPECT_NE(error.find("servo.gain"), std::string::npos) << error;
  EXPECT_NE(error.find("servo.speed"), std::string::npos) << error;
}

TEST(Config, ControlPeriodMustBeWholeSteps) {
  const std::string path = write_file(scratch_dir(), "bad.toml",
                                      std::string(kMinimalSnake) + "[world]\nstep = 0.003\n[control]\nperiod = 0.1\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find("control.period"), std::string::npos) << error;
  EXPECT_NE(error.find("whole number of world.step"), std::string::npos) << error;
}

TEST(Config, ReservedTablesAreKeptForTheLearner) {
  const std::string path = write_file(scratch_dir(), "learn.toml",
                                      std::string(kMinimalSnake) +
                                          "[learner]\nalpha = 0.05\nwindow = 400\n[neurons]\nlevels = 5\n");
  auto loaded = load_robot_config(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_NE(loaded->table, nullptr);
  EXPECT_EQ(loaded->path, path);
  const toml::table* learner = loaded->table->get_as<toml::table>("learner");
  ASSERT_NE(learner, nullptr);

  // The learner's own parser reads its table with the same reader and reports in the same style.
  ConfigErrors errors;
  TableReader reader(learner, loaded->path, "learner", errors);
  double alpha = 0.0;
  EXPECT_TRUE(reader.number("alpha", alpha, 0.0, 1.0, true));
  EXPECT_DOUBLE_EQ(alpha, 0.05);
  reader.finish();
  ASSERT_EQ(errors.messages().size(), 1u);
  EXPECT_EQ(errors.messages()[0], path + ":5:1: key 'learner.window': unknown key");
}

TEST(Config, ValidateChecksOverrides) {
  RobotConfig c = test::shipped("snake6");
  EXPECT_TRUE(validate(c).ok());
  c.set_module_count(1);
  EXPECT_FALSE(validate(c).ok());
  c.set_module_count(12);
  c.control.period = 0.0123;
  ASSERT_FALSE(validate(c).ok());
  EXPECT_NE(validate(c).error().message.find("control.period"), std::string::npos);
}

}  // namespace
}  // namespace vertebra::sim
