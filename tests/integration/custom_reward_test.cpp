// A learning run with a custom reward (Mission::custom_reward): the example's reward
// (examples/custom_reward/stay_on_line.hpp) is what log.csv records and what the modules are paid, summary.json
// says "custom", and a hook that returns the built-in reward gives the run without a hook, byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "examples/custom_reward/stay_on_line.hpp"
#include "protocol/units.hpp"
#include "sim_host/recorder.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

constexpr double kSeconds = 15.0;
constexpr std::uint64_t kSeed = 5;

std::string csv_number(double value) {
  std::string text;
  append_csv_number(text, value);
  return text;
}

// The column `name` of a CSV file, without its header.
std::vector<std::string> column(const std::string& path, const std::string& name) {
  const auto rows = read_csv(path);
  std::vector<std::string> values;
  if (rows.empty()) return values;
  std::size_t index = 0;
  while (index < rows[0].size() && rows[0][index] != name) ++index;
  if (index == rows[0].size()) return values;
  for (std::size_t r = 1; r < rows.size(); ++r) values.push_back(rows[r].at(index));
  return values;
}

// What a module is paid for `mps`: the REWARD frame's 1e-4 m/s units, clamped (plant_node.hpp).
double as_paid(double mps) {
  const double raw = std::round(mps * protocol::kSpeedUnitsPerMps);
  const double bound = protocol::kMaxSpeedRaw;
  return std::fmax(-bound, std::fmin(bound, raw)) / 10000.0;
}

TEST(CustomRewardRun, TheLogRecordsAndTheModulesArePaidWhatTheHookReturned) {
  const std::string out = scratch_dir();
  std::vector<double> returned;
  int charged = 0;  // periods where the charge for drifting made a difference
  Mission mission;
  const CustomReward reward = examples::stay_on_line(1.0);
  mission.custom_reward = [&returned, &charged, reward](const RewardInput& input) {
    returned.push_back(reward(input));
    if (std::abs(returned.back() - input.step.reward_mps) > 1e-6) ++charged;
    return returned.back();
  };
  mission.custom_reward_name = "stay_on_line";
  const nlohmann::json summary = learn("snake6", kSeconds, kSeed, out, {}, "", mission);
  ASSERT_FALSE(summary.empty());
  EXPECT_EQ(summary.value("reward", std::string()), "custom");
  EXPECT_EQ(summary.value("custom_reward_name", std::string()), "stay_on_line");
  const nlohmann::json written = nlohmann::json::parse(read_file(out + "/summary.json"));
  EXPECT_EQ(written.value("reward", std::string()), "custom");
  EXPECT_EQ(written.value("custom_reward_name", std::string()), "stay_on_line");

  const std::vector<std::string> logged = column(out + "/log.csv", "speed_mps");
  const std::vector<std::string> paid = column(out + "/learning.csv", "reward");
  ASSERT_EQ(logged.size(), returned.size());
  ASSERT_EQ(paid.size(), returned.size());
  ASSERT_GE(returned.size(), 100u);
  for (std::size_t k = 0; k < returned.size(); ++k) {
    EXPECT_EQ(logged[k], csv_number(returned[k])) << "log.csv, period " << k;
    EXPECT_EQ(paid[k], csv_number(as_paid(returned[k]))) << "learning.csv, period " << k;
  }
  EXPECT_GT(charged, 0);  // so the files above do show the hook's reward, not the built-in one
}

TEST(CustomRewardRun, AHookReturningTheBuiltInRewardChangesNothingButTheName) {
  const std::string plain = scratch_dir("plain");
  const std::string hooked = scratch_dir("hooked");
  const nlohmann::json a = learn("snake6", kSeconds, kSeed, plain);
  Mission mission;
  mission.custom_reward = [](const RewardInput& input) { return input.step.reward_mps; };
  const nlohmann::json b = learn("snake6", kSeconds, kSeed, hooked, {}, "", mission);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  for (const char* file : {"log.csv", "learning.csv", "decisions.csv"}) {
    const std::string fa = read_file(plain + "/" + file);
    ASSERT_GT(fa.size(), 1000u) << file;
    EXPECT_TRUE(fa == read_file(hooked + "/" + file)) << file << " differs";
  }
  for (int m = 1; m <= 5; ++m) {
    const std::string rules = "/rules/module_" + std::to_string(m) + ".txt";
    EXPECT_EQ(read_file(plain + rules), read_file(hooked + rules)) << rules;
  }
  nlohmann::json sa = nlohmann::json::parse(read_file(plain + "/summary.json"));
  nlohmann::json sb = nlohmann::json::parse(read_file(hooked + "/summary.json"));
  EXPECT_EQ(sa.value("reward", std::string()), "goal");
  EXPECT_EQ(sb.value("reward", std::string()), "custom");
  EXPECT_FALSE(sa.contains("custom_reward_name"));
  EXPECT_FALSE(sb.contains("custom_reward_name"));  // none was given
  // Apart from the name and the wall clock, the two summaries agree.
  for (nlohmann::json* s : {&sa, &sb}) {
    for (const char* key : {"reward", "wall_seconds", "real_time_factor"}) s->erase(key);
  }
  EXPECT_EQ(sa, sb);
}

RewardInput at(Vec3 period_start, Vec3 end, const WorldGoal& goal) {
  RewardInput input;
  input.step.period = 0.1;
  input.step.com = end;
  input.step.goal_speed_mps = 0.3;
  input.period_start_com = period_start;
  input.goal = goal;
  input.run_start_com = {1.0, 2.0, 0.05};
  input.run_start_heading = {0.0, 1.0, 0.0};
  return input;
}

TEST(StayOnLine, ChargesTheGrowthOfTheOffsetFromTheStartLine) {
  WorldGoal along_x;  // a direction: +x from the start (1, 2)
  RewardInput input = at({1.5, 2.1, 0.0}, {1.6, 2.3, 0.0}, along_x);
  EXPECT_NEAR(examples::line_offset_m(input, input.step.com), 0.3, 1e-12);
  EXPECT_NEAR(examples::stay_on_line_reward(input, 1.0), 0.3 - 0.2 / 0.1, 1e-12);
  EXPECT_NEAR(examples::stay_on_line_reward(input, 0.0), 0.3, 1e-12);
  // Either side of the line is off it: coming back from the right is paid as coming back from the left.
  input = at({1.5, 1.7, 0.0}, {1.6, 1.9, 0.0}, along_x);
  EXPECT_NEAR(examples::stay_on_line_reward(input, 0.5), 0.3 + 0.5 * 0.2 / 0.1, 1e-12);

  WorldGoal point;  // a point: the line runs from the start (1, 2) towards (1, 5), along +y
  point.kind = Goal::Kind::kPoint;
  point.point = {1.0, 5.0, 0.0};
  input = at({1.0, 3.0, 0.0}, {0.9, 3.5, 0.0}, point);
  EXPECT_NEAR(examples::line_offset_m(input, input.step.com), 0.1, 1e-12);
  // A point at the start gives no line: the start heading (+y) is taken instead.
  point.point = {1.0, 2.0, 0.0};
  input = at({1.0, 3.0, 0.0}, {1.25, 3.0, 0.0}, point);
  EXPECT_NEAR(examples::line_offset_m(input, input.step.com), 0.25, 1e-12);
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
