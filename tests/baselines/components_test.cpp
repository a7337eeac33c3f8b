// The baselines' parts without a robot: the oscillator chain locks onto its phase lags, SPSA climbs a smooth
// reward with one reward per trial, the evolution strategy finds a sphere's centre, tabular Q-learning finds the
// paying action, and the settings refuse what they cannot take, saying why. Everything is seeded.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim_host/baselines/cpg.hpp"
#include "sim_host/baselines/es.hpp"
#include "sim_host/baselines/qlearning.hpp"
#include "sim_host/baselines/settings.hpp"
#include "sim_host/baselines/spsa.hpp"

namespace vertebra::sim::baselines {
namespace {

double wrapped(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

TEST(CoupledOscillators, LockOntoTheirPhaseLags) {
  std::vector<OscillatorParams> p(5, OscillatorParams{1.0, 1.5, 0.8});
  p[2].frequency_hz = 1.6;  // a little detuned: the coupling holds it
  CoupledOscillators cpg(5, 4.0);
  for (int k = 0; k < 200; ++k) cpg.advance(p, 0.1);
  for (int i = 1; i < 5; ++i) {
    // Locked, each lags the one before it by about its phase lag (the detuned one pulls a little).
    EXPECT_NEAR(wrapped(cpg.phase(i - 1) - cpg.phase(i)), 0.8, 0.1) << "module " << i;
  }
  const JointAngles snake = cpg.targets(1, p[1], RobotKind::kSnake);
  EXPECT_DOUBLE_EQ(snake.h, std::sin(cpg.phase(1)));
  EXPECT_DOUBLE_EQ(snake.v, 0.0);
  const JointAngles leg = cpg.targets(1, p[1], RobotKind::kMultiped);
  EXPECT_DOUBLE_EQ(leg.v, kLiftAmplitude * std::sin(cpg.phase(1) + kLiftPhase));
}

TEST(ModuleSpsa, ClimbsASmoothRewardFromTwoTrialsAnIteration) {
  const auto reward = [](const std::vector<double>& u) {
    return -(u[0] - 0.7) * (u[0] - 0.7) - (u[1] - 0.2) * (u[1] - 0.2);
  };
  ModuleSpsa spsa({0.1, 0.9}, {false, false}, {0.2, 0.05}, 7);
  for (int i = 0; i < 300; ++i) {
    spsa.perturb();
    spsa.update(reward(spsa.trial(true)), reward(spsa.trial(false)));
  }
  EXPECT_NEAR(spsa.theta()[0], 0.7, 0.03);
  EXPECT_NEAR(spsa.theta()[1], 0.2, 0.03);
}

TEST(ModuleSpsa, ACircularParameterWraps) {
  ModuleSpsa spsa({0.98}, {true}, {1.0, 0.05}, 1);
  spsa.perturb();
  for (double u : {spsa.trial(true)[0], spsa.trial(false)[0]}) {
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(PlusEs, FindsTheCentreOfASphere) {
  PlusEs es({false, false, true}, {3, 6, 0.2}, 11);
  const auto fitness = [](const std::vector<double>& g) {
    double f = 0.0;
    for (double v : g) f -= (v - 0.3) * (v - 0.3);
    return f;
  };
  for (int i = 0; i < 600; ++i) es.tell(fitness(es.ask().genome));
  const std::optional<Individual>& best = es.best();
  ASSERT_TRUE(best);
  for (double v : best->genome) EXPECT_NEAR(v, 0.3, 0.03);
  EXPECT_EQ(es.evaluations(), 600);
  EXPECT_EQ(es.generation(), 100);
}

TEST(ModuleQ, LearnsWhichActionPays) {
  // Two states; action 2 pays 1 in either, the others nothing.
  ModuleQ q(2, 3, {0.2, 0.5, 0.1, true}, 3);
  int state = 0;
  for (int k = 0; k < 500; ++k) {
    const int a = q.act(state);
    const int next = 1 - state;
    q.learn(state, a, a == 2 ? 1.0 : 0.0, next, 0.5);
    state = next;
  }
  for (int s = 0; s < 2; ++s) {
    EXPECT_GT(q.value(s, 2), q.value(s, 0)) << "state " << s;
    EXPECT_GT(q.value(s, 2), q.value(s, 1)) << "state " << s;
  }
}

TEST(ModuleQ, TiesGoToTheFirstActionOrToAnyOfThem) {
  ModuleQ first(1, 4, {0.1, 0.9, 0.0, true}, 5);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(first.act(0), 0);
  ModuleQ any(1, 4, {0.1, 0.9, 0.0, false}, 5);
  std::vector<int> counts(4, 0);
  for (int k = 0; k < 400; ++k) ++counts[static_cast<std::size_t>(any.act(0))];
  for (int c : counts) EXPECT_GT(c, 60);
}

TEST(Settings, RefuseWhatTheyCannotTakeAndSayWhy) {
  BaselineSettings s;
  s.method = Method::kEs;
  ASSERT_TRUE(apply_setting(s, "lambda=8").ok());
  EXPECT_EQ(s.es.shape.lambda, 8);
  ASSERT_TRUE(apply_setting(s, "episode_s=12.5").ok());
  EXPECT_DOUBLE_EQ(s.es.episode_s, 12.5);
  const struct {
    const char* assignment;
    const char* mention;
  } cases[] = {
      {"gain=0.1", "a setting of --method spsa, not of es"},
      {"bogus=1", "unknown setting 'bogus'"},
      {"mu=2.5", "whole number"},
      {"mu=0", "must be in [1, 100]"},
      {"episode_s=nan", "not a finite number"},
      {"episode_s=", "NAME=VALUE"},
      {"=3", "NAME=VALUE"},
  };
  for (const auto& c : cases) {
    const Result<void> r = apply_setting(s, c.assignment);
    ASSERT_FALSE(r.ok()) << c.assignment;
    EXPECT_NE(r.error().message.find(c.mention), std::string::npos) << c.assignment << ": " << r.error().message;
  }
  EXPECT_EQ(settings_json(s)["lambda"], 8);
  EXPECT_FALSE(settings_json(s).contains("gain"));
  EXPECT_FALSE(parse_method("cmaes").ok());
  EXPECT_EQ(*parse_method("q"), Method::kQ);
}

}  // namespace
}  // namespace vertebra::sim::baselines
