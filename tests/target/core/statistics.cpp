// Target-side checks of the statistics behind the law test, on the Cortex-M4F's single-precision FPU and soft
// double. Reference values were computed independently with mpmath 1.3 at 40 digits (t tails through the
// regularized incomplete beta, Fisher tails by summing binomial products exactly), or are closed forms:
// Student's t with 1 df is Cauchy, sf(1) = 1/4; with 2 df, sf(t) = 1/2 - t / (2 sqrt(t^2 + 2)).
#include <cstdint>
#include <initializer_list>

#include "firmware/core/config.hpp"
#include "firmware/core/law_test.hpp"
#include "firmware/core/stats.hpp"
#include "tests/target/harness/target_test.hpp"

namespace {

namespace core = vertebra::core;

core::Stats stats_of(std::initializer_list<std::int16_t> rewards, std::initializer_list<bool> high = {}) {
  core::Stats s;
  auto h = high.begin();
  for (std::int16_t r : rewards) {
    const bool is_high = h != high.end() ? *h++ : false;
    s.add(r, is_high);
  }
  return s;
}

// A set of n rewards, `high_count` of them binarised high.
core::Stats counts(std::uint16_t n, std::uint16_t high_count, std::int16_t high_reward, std::int16_t low_reward) {
  core::Stats s;
  for (std::uint16_t i = 0; i < n; ++i) s.add(i < high_count ? high_reward : low_reward, i < high_count);
  return s;
}

}  // namespace

VTEST(Statistics, ExactSumsAddAndRemove) {
  core::Stats s = stats_of({120, -40, 300});
  VCHECK_EQ(s.n, 3u);
  VCHECK_EQ(s.sum, 380);
  VCHECK_EQ(s.sum_sq, 120 * 120 + 40 * 40 + 300 * 300);
  s.remove(-40, false);
  VCHECK(s == stats_of({120, 300}));
  const core::Stats whole = stats_of({1, 2, 3, 4});
  const core::Stats part = stats_of({2, 4});
  VCHECK(core::minus(whole, part) == stats_of({1, 3}));
  VCHECK_EQ(core::compare_means(stats_of({1, 2}), stats_of({3})), -1);
  VCHECK_EQ(core::compare_means(stats_of({3, 3}), stats_of({3})), 0);
  VCHECK_EQ(core::compare_means(stats_of({32767, 32767}), stats_of({-32768})), 1);
  VCHECK_NEAR(core::mean_raw(stats_of({1, 2, 3, 4})), 2.5, 1e-6);
  VCHECK_NEAR(core::stddev_raw(stats_of({1, 2, 3, 4})), 1.2909944487, 1e-6);
}

VTEST(Statistics, WelchAgainstReference) {
  // {1,2,3,4} vs {0,0,1,1,3}: t = 1.7718732697, df = 6.3905529954 (mpmath).
  const core::WelchResult w = core::welch(stats_of({1, 2, 3, 4}), stats_of({0, 0, 1, 1, 3}));
  VCHECK_NEAR(w.t, 1.7718732697, 1e-5);
  VCHECK_NEAR(w.df, 6.3905529954, 1e-4);
  // Raw rewards of a typical size: t = 2.3239432045, df = 5.2358729485.
  const core::WelchResult w2 =
      core::welch(stats_of({120, -40, 300, 80, 55, 210}), stats_of({10, -20, 35, 0, 5, -15, 25}));
  VCHECK_NEAR(w2.t, 2.3239432045, 1e-5);
  VCHECK_NEAR(w2.df, 5.2358729485, 1e-4);
  // Both variances zero: t is infinite in the direction of the difference, df = na + nb - 2.
  const core::WelchResult flat = core::welch(stats_of({5, 5, 5}), stats_of({2, 2}));
  VCHECK_GT(flat.t, 1e30f);
  VCHECK_NEAR(flat.df, 3.0, 0.0);
}

VTEST(Statistics, StudentTTails) {
  VCHECK_NEAR(core::student_t_sf(1.0, 1.0), 0.25, 1e-12);
  VCHECK_NEAR(core::student_t_sf(2.0, 2.0), 0.0917517095361370, 1e-12);
  VCHECK_NEAR(core::student_t_sf(2.5, 7.3), 0.0198251173328002, 1e-12);
  VCHECK_NEAR(core::student_t_sf(1.7718732697, 6.3905529954), 0.0618849923, 1e-9);
  VCHECK_NEAR(core::student_t_sf(0.0, 5.0), 0.5, 1e-12);
  VCHECK_NEAR(core::student_t_sf(-2.0, 2.0), 1.0 - 0.0917517095361370, 1e-12);
  VCHECK_NEAR(core::student_t_upper_quantile(0.05, 10.0), 1.8124611228116764, 1e-9);
  VCHECK_NEAR(core::student_t_upper_quantile(0.01, 3.0), 4.5407028585681336, 1e-9);
}

VTEST(Statistics, NormalTails) {
  VCHECK_NEAR(core::normal_sf(1.96), 0.0249978951482204, 1e-12);
  VCHECK_NEAR(core::normal_sf(0.0), 0.5, 1e-14);
  VCHECK_NEAR(core::normal_upper_quantile(0.05), 1.6448536269514727, 1e-9);
  VCHECK_NEAR(core::normal_upper_quantile(0.001), 3.0902323061678135, 1e-9);
}

VTEST(Statistics, LnFactorial) {
  VCHECK_NEAR(core::ln_factorial(0), 0.0, 0.0);
  VCHECK_NEAR(core::ln_factorial(1), 0.0, 0.0);
  VCHECK_NEAR(core::ln_factorial(10), 15.104412573075515, 1e-12);
  VCHECK_NEAR(core::ln_factorial(2000), 13206.524350513807, 1e-8);      // beyond the table: Stirling
  VCHECK_NEAR(core::ln_factorial(100000), 1051299.2218991219, 1e-6);
}

VTEST(Statistics, FisherRightTail) {
  // Lady tasting tea: 8 cups, 4 with milk first, 4 chosen, 3 right: P = 17/70.
  VCHECK_NEAR(core::fisher_right_tail(3, 4, 4, 8), 17.0 / 70.0, 1e-6);
  VCHECK_NEAR(core::fisher_right_tail(9, 12, 20, 60), 0.00129373452456532, 1e-8);
  VCHECK_NEAR(core::fisher_right_tail(30, 40, 100, 300), 7.617345913971937e-09, 1e-13);
  VCHECK_NEAR(core::fisher_right_tail(0, 4, 4, 8), 1.0, 1e-6);  // P(X >= 0) = 1
}

VTEST(LawTest, WelchCriticalValuesAndDecisions) {
  core::LawTest law;
  VREQUIRE(law.configure(core::TestKind::kWelch, 0.05f, 5).ok());
  VCHECK_NEAR(law.critical_t(10.0f), 1.8124611228, 1e-5);
  // Between integers the chord in 1/df lies above the curve (conservative): t_crit(10.5) in (t(11), t(10)).
  VCHECK_GT(law.critical_t(10.5f), law.critical_t(11.0f));
  VCHECK_LT(law.critical_t(10.5f), law.critical_t(10.0f));
  // Far above the table the expansion approaches z(0.05) = 1.6448536.
  VCHECK_NEAR(law.critical_t(1e6f), 1.6448536270, 1e-4);
  std::uint32_t units = 0;
  const core::Stats strong = stats_of({900, 1000, 1100, 950, 1050, 1000});
  const core::Stats weak = stats_of({0, 100, -100, 50, -50, 0, 20});
  VCHECK(law.beats(strong, weak, units));
  VCHECK(!law.beats(weak, strong, units));   // a lower mean never beats
  VCHECK_GT(units, 0u);
  const core::Stats thin = stats_of({900, 1000, 1100, 950});  // n = 4 < min_support 5
  VCHECK(!law.beats(thin, weak, units));
  // Welch example above: t = 1.77 with df = 6.39 is not significant at 0.05 (one-sided p = 0.062).
  VREQUIRE(law.configure(core::TestKind::kWelch, 0.05f, 2).ok());
  VCHECK(!law.beats(stats_of({1, 2, 3, 4}), stats_of({0, 0, 1, 1, 3}), units));
  VREQUIRE(law.configure(core::TestKind::kWelch, 0.07f, 2).ok());
  VCHECK(law.beats(stats_of({1, 2, 3, 4}), stats_of({0, 0, 1, 1, 3}), units));
}

VTEST(LawTest, FisherDecisions) {
  core::LawTest law;
  VREQUIRE(law.configure(core::TestKind::kFisher, 0.05f, 5).ok());
  std::uint32_t units = 0;
  // R: 12 samples, 9 high; rest: 48 samples, 11 high (20 high of 60): p = 0.0012937 < 0.05.
  VCHECK(law.beats(counts(12, 9, 10, -10), counts(48, 11, 10, -10), units));
  // Tea: R 4 samples 3 high, rest 4 samples 1 high: p = 17/70 > 0.05 (and n = 4 < 5 anyway at min support 2).
  VREQUIRE(law.configure(core::TestKind::kFisher, 0.05f, 2).ok());
  VCHECK(!law.beats(counts(4, 3, 10, -10), counts(4, 1, 10, -10), units));
  VREQUIRE(law.configure(core::TestKind::kFisher, 0.25f, 2).ok());
  VCHECK(law.beats(counts(4, 3, 10, -10), counts(4, 1, 10, -10), units));
  VCHECK_NEAR(law.p_value(counts(4, 3, 10, -10), counts(4, 1, 10, -10)), 17.0 / 70.0, 1e-6);
}

VTEST(LawTest, BadParametersAreRefused) {
  core::LawTest law;
  VCHECK(law.configure(core::TestKind::kWelch, 0.0f, 5).error == core::ConfigError::kBadAlpha);
  VCHECK(law.configure(core::TestKind::kWelch, 0.6f, 5).error == core::ConfigError::kBadAlpha);
  VCHECK(law.configure(core::TestKind::kWelch, 0.05f, 1).error == core::ConfigError::kBadMinSupport);
  VCHECK(law.configure(static_cast<core::TestKind>(7), 0.05f, 5).error == core::ConfigError::kBadTest);
}
