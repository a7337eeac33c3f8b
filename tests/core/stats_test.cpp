// Statistics against values computed independently of the code under test:
// - Student t tails from the closed forms for integer degrees of freedom (Abramowitz & Stegun 26.7.3/26.7.4,
//   evaluated with the host's libm), and the textbook 95% quantiles (any t table: 6.314, 2.920, 2.353, ...).
// - Welch t and df computed by hand in the comments.
// - Fisher tails from exact integer binomial coefficients, and the "lady tasting tea" value 17/70.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "firmware/core/law_test.hpp"
#include "firmware/core/math.hpp"
#include "firmware/core/stats.hpp"

namespace vertebra::core {
namespace {

Stats stats_of(std::initializer_list<int> values) {
  Stats s;
  for (int v : values) s.add(static_cast<std::int16_t>(v), false);
  return s;
}

// P(T >= t) for integer df by A&S 26.7.3 (odd df) and 26.7.4 (even df): A(t|v) = P(|T| <= t).
double t_sf_closed_form(double t, int df) {
  const double theta = std::atan(t / std::sqrt(static_cast<double>(df)));
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  double a = 0.0;
  if (df % 2 == 1) {
    double sum = 0.0;
    if (df > 1) {
      double term = c;
      sum = term;
      for (int k = 3; k <= df - 2; k += 2) {
        term *= c * c * (k - 1) / k;
        sum += term;
      }
    }
    a = 2.0 / M_PI * (theta + s * sum);
  } else {
    double term = 1.0;
    double sum = 1.0;
    for (int k = 2; k <= df - 2; k += 2) {
      term *= c * c * (k - 1) / k;
      sum += term;
    }
    a = s * sum;
  }
  return (1.0 - a) / 2.0;
}

// Exact hypergeometric right tail with integer binomials (small populations only).
double fisher_exact_reference(unsigned a, unsigned drawn, unsigned successes, unsigned total) {
  auto choose = [](unsigned n, unsigned k) -> double {
    if (k > n) return 0.0;
    std::uint64_t r = 1;
    for (unsigned i = 1; i <= k; ++i) r = r * (n - k + i) / i;  // exact: each prefix is a binomial
    return static_cast<double>(r);
  };
  double tail = 0.0;
  for (unsigned k = a; k <= drawn && k <= successes; ++k) {
    tail += choose(successes, k) * choose(total - successes, drawn - k);
  }
  return tail / choose(total, drawn);
}

TEST(Stats, AddRemoveIsExact) {
  Stats s;
  s.add(-32768, true);
  s.add(32767, false);
  s.add(5, true);
  EXPECT_EQ(s.n, 3);
  EXPECT_EQ(s.sum, -32768 + 32767 + 5);
  EXPECT_EQ(s.sum_sq, 32768ll * 32768 + 32767ll * 32767 + 25);
  EXPECT_EQ(s.high, 2);
  s.remove(32767, false);
  s.remove(-32768, true);
  EXPECT_EQ(s, (Stats{25, 5, 1, 1}));
}

TEST(Stats, CompareMeansIsExact) {
  // Means compared by cross-multiplication: 1/3 < 1/2, and 1/3 == 2/6 exactly.
  Stats a{0, 1, 3, 0};
  Stats b{0, 1, 2, 0};
  EXPECT_EQ(compare_means(a, b), -1);
  EXPECT_EQ(compare_means(b, a), 1);
  EXPECT_EQ(compare_means(a, Stats{0, 2, 6, 0}), 0);
}

TEST(Stats, MeanAndStddev) {
  const Stats s = stats_of({10, 12, 14, 16, 18});
  EXPECT_FLOAT_EQ(mean_raw(s), 14.0f);
  EXPECT_FLOAT_EQ(stddev_raw(s), std::sqrt(10.0f));  // squared deviations 16+4+0+4+16 = 40, / 4
  EXPECT_EQ(stddev_raw(stats_of({3})), 0.0f);
}

TEST(Stats, WelchByHand) {
  // a = 10,12,14,16,18: mean 14, s^2 = 40/4 = 10, s^2/n = 2.
  // b = 8..15: mean 11.5, s^2 = 42/7 = 6, s^2/n = 0.75.
  // t = 2.5 / sqrt(2.75) = 1.5075567; df = 2.75^2 / (2^2/4 + 0.75^2/7) = 7.5625 / 1.0803571 = 7.
  const Stats a = stats_of({10, 12, 14, 16, 18});
  const Stats b = stats_of({8, 9, 10, 11, 12, 13, 14, 15});
  const WelchResult w = welch(a, b);
  EXPECT_NEAR(w.t, 1.5075567, 1e-5);
  EXPECT_NEAR(w.df, 7.0, 1e-4);
  const WelchResult reversed = welch(b, a);
  EXPECT_NEAR(reversed.t, -1.5075567, 1e-5);
  // One-sided p at df 7 from the closed form: between the table's 0.10 (1.415) and 0.05 (1.895) points.
  const double p = student_t_sf(w.t, w.df);
  EXPECT_NEAR(p, t_sf_closed_form(1.5075567, 7), 1e-6);
  EXPECT_GT(p, 0.05);
  EXPECT_LT(p, 0.10);
}

TEST(Stats, WelchEqualVariancesMatchesPooledFormula) {
  // Equal n and equal variances: Welch t equals the pooled t, df = 2n - 2.
  // a = 1..5 (mean 3, s^2 2.5), b = 3..7 (mean 5): t = -2 / sqrt(2.5/5 + 2.5/5) = -2, df = 8.
  const WelchResult w = welch(stats_of({1, 2, 3, 4, 5}), stats_of({3, 4, 5, 6, 7}));
  EXPECT_NEAR(w.t, -2.0, 1e-6);
  EXPECT_NEAR(w.df, 8.0, 1e-5);
}

TEST(Stats, WelchZeroVariance) {
  const WelchResult higher = welch(stats_of({5, 5, 5}), stats_of({1, 1}));
  EXPECT_TRUE(std::isinf(higher.t));
  EXPECT_GT(higher.t, 0.0f);
  const WelchResult equal = welch(stats_of({5, 5}), stats_of({5, 5, 5}));
  EXPECT_EQ(equal.t, 0.0f);
  // One variance zero: df = n - 1 of the other (b = 0,2,4: s^2 = 4, s^2/n = 4/3; a constant 10).
  const WelchResult one = welch(stats_of({10, 10, 10, 10}), stats_of({0, 2, 4}));
  EXPECT_NEAR(one.df, 2.0, 1e-5);
  EXPECT_NEAR(one.t, (10.0 - 2.0) / std::sqrt(4.0 / 3.0), 1e-4);
}

TEST(Stats, WelchLargeValuesStayExact) {
  // 1,024 samples of +-32767: the 64-bit sums must not overflow or lose the variance.
  Stats a;
  Stats b;
  for (int i = 0; i < 1024; ++i) {
    a.add(static_cast<std::int16_t>(i % 2 ? 32767 : -32767), false);
    b.add(static_cast<std::int16_t>(i % 2 ? 32767 : -32768), false);
  }
  EXPECT_EQ(a.sum, 0);
  EXPECT_NEAR(stddev_raw(a), 32767.0 * std::sqrt(1024.0 / 1023.0), 1.0);
  const WelchResult w = welch(a, b);
  EXPECT_GT(w.t, 0.0f);
  EXPECT_NEAR(w.df, 2046.0, 0.5);
}

TEST(Stats, StudentTailMatchesClosedForms) {
  for (int df : {1, 2, 3, 4, 5, 7, 10, 15, 30}) {
    for (double t : {0.0, 0.3, 1.0, 1.5, 2.0, 3.5, 8.0, 40.0}) {
      EXPECT_NEAR(student_t_sf(t, df), t_sf_closed_form(t, df), 1e-10) << "t=" << t << " df=" << df;
      EXPECT_NEAR(student_t_sf(-t, df), 1.0 - t_sf_closed_form(t, df), 1e-10);
    }
  }
  EXPECT_EQ(student_t_sf(std::numeric_limits<double>::infinity(), 3.0), 0.0);
  EXPECT_TRUE(std::isnan(student_t_sf(1.0, 0.0)));
}

TEST(Stats, StudentQuantilesMatchTheTable) {
  // One-sided 5% points from any Student t table.
  const std::pair<int, double> table[] = {{1, 6.314}, {2, 2.920}, {3, 2.353}, {4, 2.132}, {5, 2.015},
                                          {10, 1.812}, {20, 1.725}, {30, 1.697}, {120, 1.658}};
  for (const auto& [df, q] : table) EXPECT_NEAR(student_t_upper_quantile(0.05, df), q, 6e-4) << df;
  // One-sided 1% points.
  EXPECT_NEAR(student_t_upper_quantile(0.01, 1), 31.821, 1e-3);
  EXPECT_NEAR(student_t_upper_quantile(0.01, 10), 2.764, 1e-3);
  // And the quantile inverts the tail.
  for (double df : {1.0, 2.5, 7.0, 33.3, 500.0}) {
    for (double p : {0.001, 0.05, 0.2, 0.7}) {
      EXPECT_NEAR(student_t_sf(student_t_upper_quantile(p, df), df), p, 1e-9);
    }
  }
}

TEST(Stats, NormalTail) {
  EXPECT_NEAR(normal_sf(0.0), 0.5, 1e-15);
  EXPECT_NEAR(normal_sf(1.0), 0.5 * std::erfc(1.0 / std::sqrt(2.0)), 1e-13);
  EXPECT_NEAR(normal_sf(3.0), 0.5 * std::erfc(3.0 / std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(normal_sf(-2.0), 1.0 - 0.5 * std::erfc(2.0 / std::sqrt(2.0)), 1e-13);
  EXPECT_NEAR(normal_upper_quantile(0.05), 1.644853627, 1e-8);
  EXPECT_NEAR(normal_upper_quantile(0.025), 1.959963985, 1e-8);
  EXPECT_NEAR(normal_upper_quantile(1e-6), 4.753424309, 1e-7);
}

TEST(Stats, CriticalValues) {
  LawTest test;
  ASSERT_TRUE(test.configure(TestKind::kWelch, 0.05f, 2).ok());
  for (int df = 1; df <= 60; ++df) {
    EXPECT_NEAR(test.critical_t(static_cast<float>(df)), student_t_upper_quantile(0.05, df), 2e-5) << df;
  }
  // Between integers the chord in 1/df is never below the exact value (conservative); from df 3 on (Welch's
  // df is at least min(n) - 1 >= 4 with the default min support 5) it is within 0.3% of it.
  for (float df = 1.0f; df < 32.0f; df += 0.37f) {
    const double exact = student_t_upper_quantile(0.05, df);
    EXPECT_GE(test.critical_t(df), exact - 1e-5) << df;
    if (df >= 3.0f) {
      EXPECT_LE(test.critical_t(df), exact * 1.003) << df;
    }
  }
  EXPECT_NEAR(test.critical_t(1e6f), 1.6448536, 1e-5);
}

TEST(Stats, FisherTeaTasting) {
  // 8 cups, 4 with milk first, the lady picks 4 and gets 3 right: P(X >= 3) = (16 + 1) / 70.
  EXPECT_NEAR(fisher_right_tail(3, 4, 4, 8), 17.0 / 70.0, 1e-12);
  EXPECT_NEAR(fisher_right_tail(4, 4, 4, 8), 1.0 / 70.0, 1e-12);
  EXPECT_EQ(fisher_right_tail(0, 4, 4, 8), 1.0);
  EXPECT_EQ(fisher_right_tail(5, 4, 4, 8), 0.0);
}

TEST(Stats, FisherAgainstExactBinomials) {
  for (unsigned total : {10u, 23u, 40u, 60u}) {
    for (unsigned drawn = 1; drawn < total; drawn += 3) {
      for (unsigned successes = 1; successes < total; successes += 4) {
        for (unsigned a = 0; a <= drawn && a <= successes; ++a) {
          const double ref = fisher_exact_reference(a, drawn, successes, total);
          EXPECT_NEAR(fisher_right_tail(a, drawn, successes, total), ref, 1e-11 + 1e-9 * ref)
              << a << " " << drawn << " " << successes << " " << total;
        }
      }
    }
  }
}

TEST(Stats, LnFactorial) {
  double sum = 0.0;
  for (std::uint32_t n = 1; n <= 3000; ++n) {
    sum += std::log(static_cast<double>(n));
    ASSERT_NEAR(ln_factorial(n), sum, 1e-12 * sum + 1e-13) << n;
  }
  EXPECT_EQ(ln_factorial(0), 0.0);
}

TEST(Math, ElementaryFunctionsMatchLibm) {
  for (double x : {1e-300, 1e-10, 0.1, 0.5, 0.9999, 1.0, 1.5, 2.0, 10.0, 12345.678, 1e300}) {
    EXPECT_NEAR(math::ln(x), std::log(x), 4e-16 * std::fabs(std::log(x)) + 1e-300) << x;
  }
  for (double x : {-700.0, -20.0, -1.0, -1e-8, 0.0, 0.3, 1.0, 5.0, 100.0, 700.0}) {
    EXPECT_NEAR(math::exp(x), std::exp(x), 8e-16 * std::exp(x)) << x;
  }
  for (double x : {0.01, 0.5, 1.0, 2.0, 3.7, 10.0, 55.5, 1000.0}) {
    EXPECT_NEAR(math::lgamma(x), std::lgamma(x), 2e-14 * (1.0 + std::fabs(std::lgamma(x)))) << x;
  }
  for (float x : {1e-6f, 0.5f, 1.0f, 3.0f, 1000.0f, 1e20f}) {
    EXPECT_NEAR(math::lnf(x), std::log(x), 3e-7f * (1.0f + std::fabs(std::log(x)))) << x;
  }
  for (float x : {-50.0f, -5.0f, 0.0f, 0.7f, 10.0f, 80.0f}) {
    EXPECT_NEAR(math::expf(x), std::exp(x), 4e-7f * std::exp(x)) << x;
  }
  EXPECT_TRUE(std::isnan(math::ln(-1.0)));
  EXPECT_EQ(math::exp(-1000.0), 0.0);
  EXPECT_EQ(math::ldexp(3.0, -2), 0.75);
}

TEST(Math, IncompleteBetaSymmetryAndKnownValues) {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1-x)^b.
  for (double x : {0.1, 0.37, 0.5, 0.9}) {
    EXPECT_NEAR(math::incomplete_beta(1.0, 1.0, x, 1.0 - x), x, 1e-14);
    EXPECT_NEAR(math::incomplete_beta(3.0, 1.0, x, 1.0 - x), x * x * x, 1e-14);
    EXPECT_NEAR(math::incomplete_beta(1.0, 4.0, x, 1.0 - x), 1.0 - std::pow(1.0 - x, 4.0), 1e-14);
    EXPECT_NEAR(math::incomplete_beta(2.5, 7.0, x, 1.0 - x) + math::incomplete_beta(7.0, 2.5, 1.0 - x, x), 1.0,
                1e-13);
  }
}

}  // namespace
}  // namespace vertebra::core
