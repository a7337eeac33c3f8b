// `vertebra learn`: bad flags exit with status 2 and a message naming the flag; a short run writes every file
// (log.csv, learning.csv with the documented header, summary.json with its keys, rules/module_<i>.txt for every
// module).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

using vertebra::test::mentions;
using vertebra::test::Outcome;
using vertebra::test::vertebra;


TEST(CliLearn, Help) {
  const Outcome help = vertebra("learn --help");
  EXPECT_EQ(help.status, 0);
  for (const char* flag : {"--robot", "--segments", "--seconds", "--seed", "--out", "--kill", "--no-trajectory",
                           "--images", "--revive", "--stick", "--frame-loss", "--jitter", "--faulty-frames",
                           "--sensor-noise"}) {
    EXPECT_TRUE(mentions(help, flag)) << "learn --help lacks " << flag;
  }
}

TEST(CliLearn, BadFlagsExitWithTwoAndNameTheFlag) {
  const std::string dir = scratch_dir();
  const std::string base = "learn --robot configs/snake6.toml --seconds 1 --out " + dir + " ";
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"learn --seconds 1 --out " + dir, "--robot"},
      {"learn --robot configs/snake6.toml --seconds 1", "--out"},
      {"learn --robot configs/missing.toml --out " + dir, "configs/missing.toml"},
      {base + "--seconds -5", "--seconds"},
      {base + "--seconds later", "--seconds"},
      {base + "--seed minus-one", "--seed"},
      {base + "--segments 0", "--segments"},
      // 39 joints: more modules than the firmware supports; the range says so, the same for flag and file.
      {base + "--segments 40", "--segments 40 is out of range [2, 25] for a snake (the module firmware "
                               "drives at most 24 modules, one per joint)"},
      {base + "--kill 3", "--kill"},
      {base + "--kill x@2", "--kill"},
      {base + "--kill 3@soon", "--kill"},
      {base + "--kill 3@-1", "--kill"},
      {base + "--kill 0@1", "--kill 0@1: module 0 is not one of the robot's (1..5)"},
      {base + "--kill 3@nan", "--kill 3@nan: the time must be a finite number"},
      {base + "--kill 3@inf", "--kill 3@inf: the time must be a finite number"},
      {base + "--seconds nan", "--seconds: 'nan' is not a finite number"},
      {base + "--seconds inf", "--seconds: 'inf' is not a finite number"},
      {base + "--seconds -inf", "--seconds"},
      {base + "--step nan", "--step: 'nan' is not a finite number"},
      {base + "--period nan", "--period: 'nan' is not a finite number"},
      {base + "--period inf", "--period"},
      {base + "--heading nan", "--heading"},
      {base + "--seed 18446744073709551616", "--seed"},  // 2^64
      {base + "--kill 9@1", "9"},  // the snake has modules 1..5
      {base + "--revive 3", "--revive: '3' is not MODULE@SECONDS"},
      {base + "--revive 3@0.5", "--revive 3@0.5: module 3 is not stopped before then"},
      {base + "--kill 3@0.5 --revive 6@0.7", "--revive 6@0.7: module 6 is not one of the robot's (1..5)"},
      {base + "--stick 3@0.5=left", "--stick: '3@0.5=left' is not MODULE@SECONDS or MODULE@SECONDS=ANGLE"},
      {base + "--stick 3@soon", "--stick"},
      {base + "--stick 3@1=nan", "--stick 3@1=nan: the angle must be a finite number of radians"},
      {base + "--frame-loss lots", "--frame-loss"},
      {base + "--frame-loss 1.5", "--frame-loss 1.5: a probability in [0, 1) is needed"},
      {base + "--frame-loss 0.1 --faulty-frames reward,sync,bogus", "--faulty-frames reward,sync,bogus: \"bogus\" is not a message type"},
      {base + "--faulty-frames reward", "--faulty-frames reward: it only narrows --frame-loss or --jitter"},
      {base + "--jitter 0.5", "--jitter 0.5: seconds in [0, 0.1)"},
      {base + "--sensor-noise -0.1", "--sensor-noise -0.1"},
      {base + "--friction sticky", "--friction"},
      {base + "--bogus", "--bogus"},
      {base + "--images /proc/vertebra/images", "--images"},  // /proc takes no new directory
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(mentions(o, c.mention)) << c.args << "\n" << o.output;
  }
}

TEST(CliLearn, BadLearnerTablesExitWithTwo) {
  const std::string dir = scratch_dir();
  const std::string file =
      write_file(dir, "bad.toml", "[robot]\nkind = \"snake\"\n[learner]\nalpha = 2\nmystery = 1\n");
  const Outcome o = vertebra("learn --robot " + file + " --seconds 1 --out " + dir + "/out");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(mentions(o, file + ":4")) << o.output;
  EXPECT_TRUE(mentions(o, "learner.alpha")) << o.output;
  EXPECT_TRUE(mentions(o, file + ":5")) << o.output;
  EXPECT_TRUE(mentions(o, "learner.mystery")) << o.output;
}

void expect_run_files(const std::string& out, int modules, double seconds, double period) {
  for (const char* f : {"log.csv", "learning.csv", "summary.json", "trajectory.bin"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + f)) << f;
  }
  const auto learning = read_csv(out + "/learning.csv");
  ASSERT_FALSE(learning.empty());
  std::vector<std::string> header = {"t", "speed_mps", "reward", "common_rules", "specific_rules", "random_share"};
  for (int i = 1; i <= modules; ++i) {
    for (const char* col : {"_common", "_specific", "_random", "_output"}) {
      header.push_back("m" + std::to_string(i) + col);
    }
  }
  EXPECT_EQ(learning[0], header);
  const auto rows = static_cast<std::size_t>(std::lround(seconds / period));
  EXPECT_EQ(learning.size(), rows + 1);
  EXPECT_EQ(read_csv(out + "/log.csv").size(), rows + 1);
  for (std::size_t r = 1; r < learning.size(); ++r) ASSERT_EQ(learning[r].size(), header.size()) << "row " << r;

  const nlohmann::json s = nlohmann::json::parse(read_file(out + "/summary.json"));
  for (const char* key : {"net_speed_mps", "straightness", "path_speed_mps", "fraction_of_reference",
                          "reference_net_speed_mps", "time_to_half_reference_s", "time_to_80pct_reference_s",
                          "reward_speed_mps", "heading_speed_mps", "heading_time_to_80pct_own_s", "goal", "reward",
                          "common_rules", "specific_rules", "first_common_rule_s", "first_specific_rule_s",
                          "random_share_last_60s", "module_failures", "module_stats", "bus", "seconds", "seed",
                          "distance_m", "command_line", "version", "profile"}) {
    EXPECT_TRUE(s.contains(key)) << "summary.json lacks " << key;
  }
  EXPECT_TRUE(s["module_failures"].empty());
  EXPECT_EQ(s["module_stats"].size(), static_cast<std::size_t>(modules));
  EXPECT_TRUE(s["net_speed_mps"].is_number());
  EXPECT_TRUE(s["fraction_of_reference"].is_number());
  EXPECT_EQ(s["reward"], "goal");  // the heading-projected speed decides nothing by default
  EXPECT_NE(s["command_line"].get<std::string>().find("learn --robot"), std::string::npos);
  EXPECT_EQ(s["profile"]["neurons"]["alphabet"], "step");
  EXPECT_TRUE(s["profile"]["learner"].contains("optimism"));

  for (int i = 1; i <= modules; ++i) {
    const std::string rules = out + "/rules/module_" + std::to_string(i) + ".txt";
    ASSERT_TRUE(std::filesystem::is_regular_file(rules)) << rules;
    for (const std::string& line : split(read_file(rules), '\n')) {
      EXPECT_EQ(line.rfind("forall i: ", 0), 0u) << rules << ": " << line;
      EXPECT_NE(line.find("-> r="), std::string::npos) << rules << ": " << line;
    }
  }
}

TEST(CliLearn, AShortSnakeRunWritesEveryFile) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 6 --seed 2 --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(mentions(o, "net progress")) << o.output;
  expect_run_files(out, 5, 6.0, 0.1);
}

TEST(CliLearn, AShortMultipedRunWritesEveryFile) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/multiped6.toml --seconds 4 --seed 2 --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  expect_run_files(out, 6, 4.0, 0.1);
}

TEST(CliLearn, NoTrajectoryMeansNoTrajectoryFile) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 1 --no-trajectory --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/trajectory.bin"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/learning.csv"));
}

TEST(CliLearn, AKilledModuleIsReported) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 3 --kill 2@1.05 --no-trajectory --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(mentions(o, "module 2")) << o.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(out + "/summary.json"));
  ASSERT_EQ(s["module_failures"].size(), 1u);
  EXPECT_EQ(s["module_failures"][0]["module"], 2);
}

// The robot file's own count is checked against the same range as --segments, by every command.
TEST(CliLearn, TheFilesModuleCountIsCheckedLikeTheFlag) {
  const std::string dir = scratch_dir();
  std::string robot = read_file(source_path("tests/integration/data/snake6_shorthand.toml"));
  const std::size_t at = robot.find("segments = 6");
  ASSERT_NE(at, std::string::npos);
  robot.replace(at, 12, "segments = 30");
  const std::string file = write_file(dir, "snake30.toml", robot);
  const Outcome o = vertebra("learn --robot " + file + " --seconds 1 --out " + dir + "/out");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(mentions(o, "key 'robot.segments': 30 is out of range [2, 25]")) << o.output;
  EXPECT_TRUE(mentions(o, file + ":")) << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/log.csv"));
  // The simulator alone refuses it too: one range for every command.
  const Outcome gait = vertebra("gait --robot " + file + " --seconds 0.2 --no-trajectory --out " + dir + "/gait");
  EXPECT_EQ(gait.status, 2) << gait.output;
  EXPECT_TRUE(mentions(gait, "key 'robot.segments': 30 is out of range [2, 25]")) << gait.output;

  // The general form: a body with more jointed modules than the firmware drives.
  std::string general = read_file(source_path("configs/snake6.toml"));
  const std::size_t count = general.find("count = 6");
  ASSERT_NE(count, std::string::npos);
  general.replace(count, 9, "count = 30");
  const std::string long_file = write_file(dir, "long.toml", general);
  const Outcome long_run = vertebra("learn --robot " + long_file + " --seconds 1 --out " + dir + "/long");
  EXPECT_EQ(long_run.status, 2) << long_run.output;
  EXPECT_TRUE(mentions(long_run, "robot.module: the body has 29 jointed modules (the module firmware drives at most "
                                 "24 modules, one per joint)"))
      << long_run.output;
}

// Images of another robot are refused before the run and kept byte for byte; --fresh-images moves them aside
// under a name that says why and the run goes on.
TEST(CliLearn, ImagesOfAnotherRobotAreRefusedAndKept) {
  const std::string dir = scratch_dir();
  const std::string images = dir + "/images";
  const Outcome snake = vertebra("learn --robot configs/snake6.toml --seconds 3 --no-trajectory --out " + dir +
                                 "/snake --images " + images);
  ASSERT_EQ(snake.status, 0) << snake.output;
  const std::string one = images + "/module_1.image";
  const std::string saved = read_file(one);
  ASSERT_FALSE(saved.empty());

  const std::string multiped = "learn --robot configs/multiped6.toml --seconds 2 --no-trajectory --out " + dir +
                               "/multiped --images " + images;
  const Outcome refused = vertebra(multiped);
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_TRUE(mentions(refused, "module 1: " + one + ": image saved under another robot profile")) << refused.output;
  EXPECT_TRUE(mentions(refused, "--fresh-images")) << refused.output;
  EXPECT_FALSE(mentions(refused, "module 6:")) << refused.output;  // none there: nothing to refuse
  EXPECT_FALSE(mentions(refused, "net progress")) << refused.output;  // it did not run
  EXPECT_EQ(read_file(one), saved);
  EXPECT_FALSE(std::filesystem::exists(dir + "/multiped/summary.json"));

  const Outcome fresh = vertebra(multiped + " --fresh-images");
  EXPECT_EQ(fresh.status, 0) << fresh.output;
  // Said before the run's own report, not after it.
  const std::size_t moved = fresh.output.find("moved to " + one + ".other-profile");
  ASSERT_NE(moved, std::string::npos) << fresh.output;
  EXPECT_LT(moved, fresh.output.find("net progress")) << fresh.output;
  EXPECT_EQ(read_file(one + ".other-profile"), saved);
  const nlohmann::json s = nlohmann::json::parse(read_file(dir + "/multiped/summary.json"));
  EXPECT_EQ(s["images"]["moved_aside"], 5);
  EXPECT_EQ(s["images"]["saved"], 6);
  EXPECT_EQ(s["module_stats"][0]["image"]["restored_rules"], 0);
  EXPECT_EQ(s["module_stats"][0]["image"]["moved_aside"], one + ".other-profile");
}

// A learner image that cannot be saved makes the exit status 3, and the run says which one.
TEST(CliLearn, AFailedImageSaveExitsWithThree) {
  const std::string dir = scratch_dir();
  const std::string images = dir + "/images";
  // The save of module 1 writes module_1.image.tmp first: a folder of that name makes it fail (even as root).
  std::filesystem::create_directories(images + "/module_1.image.tmp/taken");
  const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 2 --no-trajectory --out " + dir +
                             "/run --images " + images);
  EXPECT_EQ(o.status, 3) << o.output;
  EXPECT_TRUE(mentions(o, "module 1: image not saved")) << o.output;
  EXPECT_TRUE(mentions(o, "1 learner image NOT saved")) << o.output;
  EXPECT_FALSE(mentions(o, "learner images in")) << o.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(dir + "/run/summary.json"));
  EXPECT_EQ(s["images"]["save_failures"], 1);
  EXPECT_EQ(s["images"]["saved"], 4);
  EXPECT_TRUE(s["module_stats"][0]["image"].contains("save_error"));
  EXPECT_FALSE(std::filesystem::exists(images + "/module_1.image"));
  EXPECT_TRUE(std::filesystem::exists(images + "/module_2.image"));
}

// Outputs that cannot be written are found before the run, and the directory is left as it was.
TEST(CliLearn, UnwritableOutputsFailBeforeTheRunAndLeaveNothing) {
  const std::string dir = scratch_dir();
  {
    const std::string out = dir + "/a";
    std::filesystem::create_directories(out);
    write_file(out, "rules", "a file where the rule folder goes\n");
    const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 1 --out " + out + " --overwrite");
    // --overwrite removed the file called rules; the run then writes its folder.
    EXPECT_EQ(o.status, 0) << o.output;
    EXPECT_TRUE(std::filesystem::is_directory(out + "/rules"));
  }
  {
    const std::string out = dir + "/b";
    std::filesystem::create_directories(out + "/summary.json/taken");
    const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 1 --out " + out + " --overwrite");
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_TRUE(mentions(o, out + "/summary.json: not a regular file")) << o.output;
    EXPECT_FALSE(mentions(o, "net progress")) << o.output;  // before the run
    EXPECT_FALSE(std::filesystem::exists(out + "/log.csv"));
    EXPECT_FALSE(std::filesystem::exists(out + "/.incomplete-run"));
  }
  {
    const std::string out = dir + "/c";
    std::filesystem::create_directories(out + "/rules/module_1.txt/taken");  // rules/ keeps other files
    const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 1 --out " + out + " --overwrite");
    EXPECT_NE(o.status, 0) << o.output;
    EXPECT_TRUE(mentions(o, "module_1.txt")) << o.output;
    // None of the run's files is left in OUT: no log.csv beside an old rules/.
    for (const char* f : {"log.csv", "learning.csv", "summary.json", "trajectory.bin", ".incomplete-run"}) {
      EXPECT_FALSE(std::filesystem::exists(out + "/" + f)) << f << "\n" << o.output;
    }
    EXPECT_FALSE(std::filesystem::exists(out + "/rules/module_2.txt")) << o.output;
  }
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
