// Robot config parsing: the shipped files, and every kind of mistake reported with file, line and key.
#include <gtest/gtest.h>

#include <string>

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
  EXPECT_EQ(c.snake.segments, 6);
  EXPECT_DOUBLE_EQ(c.snake.segment_length, 0.10);
  EXPECT_DOUBLE_EQ(c.snake.segment_mass, 0.2);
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
  EXPECT_EQ(c.multiped.modules, 6);
  EXPECT_EQ(c.module_count(), 6);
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
