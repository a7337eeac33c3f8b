// The `vertebra` executable: --help everywhere, flag and file errors exit with status 2 and name the flag or
// file, flags override the TOML file, a sweep writes its files.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim {
namespace {

using vertebra::test::mentions;
using vertebra::test::Outcome;
using vertebra::test::vertebra;


TEST(Cli, HelpOnEverySubcommand) {
  const Outcome top = vertebra("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_TRUE(mentions(top, "gait"));
  EXPECT_TRUE(mentions(top, "sweep"));
  for (const char* sub : {"gait", "sweep"}) {
    const Outcome help = vertebra(std::string(sub) + " --help");
    EXPECT_EQ(help.status, 0) << sub;
    for (const char* flag : {"--robot", "--segments", "--friction", "--seconds", "--seed", "--out", "--amplitude",
                             "--phase-lag", "--swing-amplitude"}) {
      EXPECT_TRUE(mentions(help, flag)) << sub << " --help lacks " << flag;
    }
  }
}

TEST(Cli, NoSubcommandIsAUsageError) { EXPECT_EQ(vertebra("").status, 2); }

TEST(Cli, VersionNamesTheProjectVersionAndTheCommit) {
  const Outcome o = vertebra("--version");
  EXPECT_EQ(o.status, 0);
  EXPECT_TRUE(mentions(o, "vertebra 0.1.0 (")) << o.output;
  const std::string git = std::string("git -C ") + VERTEBRA_SOURCE_DIR + " ";
  if (::vertebra::test::run_shell(git + "rev-parse HEAD >/dev/null 2>&1").status != 0) {
    EXPECT_TRUE(mentions(o, "(unknown (not a git checkout))")) << o.output;
    return;
  }
  // The commit the build was made from: 12 hex digits (after a tag's "-g" when there is one), a commit of this
  // checkout's history, HEAD itself or, when HEAD moved on since the build, one of its ancestors.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(o.output, m, std::regex("[( g]([0-9a-f]{12})(-dirty)?\\)"))) << o.output;
  const std::string commit = m[1];
  EXPECT_EQ(::vertebra::test::run_shell(git + "merge-base --is-ancestor " + commit + " HEAD").status, 0)
      << commit << " (from --version: " << o.output << ") is not HEAD or one of its ancestors";
}

TEST(Cli, AnOutputDirectoryWithAnEarlierRunIsRefusedUnlessOverwritten) {
  const std::string out = test::scratch_dir() + "/run";
  const std::string run = "gait --robot configs/snake6.toml --seconds 1 --no-trajectory --out " + out;
  ASSERT_EQ(vertebra(run).status, 0);
  const Outcome again = vertebra(run);
  EXPECT_EQ(again.status, 2);
  EXPECT_TRUE(mentions(again, "--overwrite")) << again.output;
  EXPECT_EQ(vertebra(run + " --overwrite").status, 0);
}

TEST(Cli, BadGoalFlagsAreUsageErrors) {
  const std::string out = test::scratch_dir() + "/run";
  const std::string run = "gait --robot configs/snake6.toml --seconds 1 --out " + out;
  for (const char* bad : {" --goal 3", " --goal nan,1", " --heading 1e9", " --reward speed", " --goal 1,1 --heading 5"}) {
    const Outcome o = vertebra(run + bad);
    EXPECT_EQ(o.status, 2) << bad << "\n" << o.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/log.csv"));  // refused before anything was written
}

TEST(Cli, FlagErrorsNameTheFlagAndExitWithTwo) {
  const std::string dir = test::scratch_dir();
  const std::string base = "gait --robot configs/snake6.toml --out " + dir + " ";
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"gait --out " + dir, "--robot"},
      {"gait --robot configs/snake6.toml", "--out"},
      {base + "--seconds -1", "--seconds"},
      {base + "--seconds soon", "--seconds"},
      {base + "--seconds nan", "--seconds: 'nan' is not a finite number"},
      {base + "--seconds inf", "--seconds: 'inf' is not a finite number"},
      {base + "--step nan", "--step: 'nan' is not a finite number"},
      {base + "--period -nan", "--period"},
      {base + "--warmup inf", "--warmup: 'inf' is not a finite number"},
      {base + "--frame-rate nan", "--frame-rate"},
      {base + "--levels 2.5", "--levels: '2.5' is not a whole number"},
      {base + "--seed -1", "--seed"},
      {base + "--seed 1.5", "--seed"},
      {base + "--friction sticky", "--friction"},
      {base + "--segments 0", "--segments"},
      {base + "--segments 1", "--segments 1 is out of range [2, 25] for a snake"},
      {base + "--gait metachronal", "--gait metachronal does not drive a snake"},
      {base + "--gait crawl", "--gait"},
      {base + "--swing-amplitude 0.3", "--swing-amplitude is not a parameter of the serpenoid gait"},
      {base + "--amplitude 3", "--amplitude: 3 is out of range"},
      {base + "--step 0.003", "control.period"},
      {base + "--bogus", "--bogus"},
      {base + "--warmup 30", "--warmup"},
      {base + "--levels 1", "--levels"},
  };
  for (const auto& c : cases) {
    const Outcome outcome = vertebra(c.args);
    EXPECT_EQ(outcome.status, 2) << c.args << "\n" << outcome.output;
    EXPECT_TRUE(mentions(outcome, c.mention)) << c.args << "\n" << outcome.output;
  }
}

TEST(Cli, FileErrorsNameTheFile) {
  const std::string dir = test::scratch_dir();
  const Outcome missing = vertebra("gait --robot " + dir + "/nope.toml --out " + dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(mentions(missing, dir + "/nope.toml: cannot open")) << missing.output;

  const std::string bad = test::write_file(dir, "bad.toml", "[robot]\nkind = \"snake\"\n[servo]\ngian = 3\n");
  const Outcome invalid = vertebra("sweep --robot " + bad + " --out " + dir);
  EXPECT_EQ(invalid.status, 2);
  EXPECT_TRUE(mentions(invalid, bad + ":4:1: key 'servo.gian': unknown key")) << invalid.output;
}

TEST(Cli, FlagsOverrideTheFile) {
  const std::string dir = test::scratch_dir();
  const Outcome run = vertebra("gait --robot configs/snake6.toml --segments 4 --friction isotropic --seconds 1 "
                               "--seed 5 --amplitude 0.5 --out " + dir);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["modules"], 4);
  EXPECT_EQ(summary["joints"], 3);
  EXPECT_EQ(summary["friction"], "isotropic");
  EXPECT_EQ(summary["seed"], 5);
  EXPECT_DOUBLE_EQ(summary["gait_parameters"]["amplitude"].get<double>(), 0.5);
  const std::string log = test::read_file(dir + "/log.csv");
  EXPECT_NE(log.find("j3_v_target\n"), std::string::npos);
  EXPECT_EQ(log.find("j4_h"), std::string::npos);
}

TEST(Cli, SweepWritesItsFiles) {
  const std::string dir = test::scratch_dir();
  const Outcome run = vertebra("sweep --robot configs/multiped6.toml --swing-amplitude 0,0.5 --lift-amplitude 0.3 "
                               "--frequency 1 --phase-lag 1 --lift-phase 1.5708 --seconds 3 --warmup 1 --quiet --out " +
                               dir);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(mentions(run, "best:")) << run.output;
  const auto best = nlohmann::json::parse(test::read_file(dir + "/best.json"));
  EXPECT_EQ(best["gait"], "metachronal");
  EXPECT_EQ(best["points"], 2);
  EXPECT_DOUBLE_EQ(best["parameters"]["swing_amplitude"].get<double>(), 0.5);
  for (const char* file : {"sweep.csv", "log.csv", "summary.json", "trajectory.bin"}) {
    EXPECT_FALSE(test::read_file(dir + "/" + file).empty()) << file;
  }
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text) {
    if (c == sep) {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

// --limp holds a joint limp for the whole run: its motors are off, so it does not follow the gait, and the
// files say which joint it was; a joint the robot does not have is a usage error.
TEST(Cli, ALimpJointFollowsNoGait) {
  const std::string dir = test::scratch_dir();
  const Outcome run = vertebra("gait --robot configs/snake6.toml --limp 3 --seconds 3 --no-trajectory --out " + dir);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["limp_joints"], nlohmann::json::array({3}));
  // log.csv: joint 2 follows its target, joint 3 (limp) is pushed about by its neighbours only.
  const std::string log = test::read_file(dir + "/log.csv");
  const auto lines = split(log, '\n');
  const auto header = split(lines.at(0), ',');
  const auto column = [&header](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  double error2 = 0.0;
  double error3 = 0.0;
  int rows = 0;
  for (std::size_t i = 11; i + 1 < lines.size(); ++i) {  // after 1 s
    const auto cells = split(lines[i], ',');
    if (cells.size() != header.size()) continue;
    error2 += std::abs(std::stod(cells[column("j2_h")]) - std::stod(cells[column("j2_h_target")]));
    error3 += std::abs(std::stod(cells[column("j3_h")]) - std::stod(cells[column("j3_h_target")]));
    ++rows;
  }
  ASSERT_GT(rows, 10);
  EXPECT_LT(error2 / rows, 0.3);
  EXPECT_GT(error3 / rows, 2.0 * error2 / rows);

  const Outcome bad = vertebra("gait --robot configs/snake6.toml --limp 6 --seconds 1 --out " + dir + "/bad");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_TRUE(mentions(bad, "--limp 6: the robot's joints are 1..5")) << bad.output;
}

TEST(Cli, ASweepAroundALimpJointSaysSo) {
  const std::string dir = test::scratch_dir();
  const Outcome run = vertebra("sweep --robot configs/snake6.toml --limp 2 --amplitude 0.8 --frequency 1 "
                               "--phase-lag 0.8,1.0 --vertical-amplitude 0 --seconds 2 --warmup 1 --quiet --out " +
                               dir);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto best = nlohmann::json::parse(test::read_file(dir + "/best.json"));
  EXPECT_EQ(best["limp_joints"], nlohmann::json::array({2}));
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["limp_joints"], nlohmann::json::array({2}));
}

}  // namespace
}  // namespace vertebra::sim
