// Exact reward statistics of a set of window samples, and the statistical functions the law test uses.
//
// Rewards are int16, so n, sum r and sum r^2 are exact integers: adding and removing samples never drifts and
// the host and a Cortex-M4 hold bit-identical statistics. The floating-point functions below are compiled once
// (stats.cpp, math.cpp) without FMA contraction and use only +, -, *, / and sqrt, which IEEE 754 rounds the same
// everywhere, so they too agree bit for bit between host and target.
#pragma once

#include <cstdint>

namespace vertebra::core {

struct Stats {
  std::int64_t sum_sq = 0;  // sum of r^2 (raw units)
  std::int32_t sum = 0;     // sum of r (raw units)
  std::uint16_t n = 0;      // samples
  std::uint16_t high = 0;   // samples binarised "high" (for the Fisher test)

  constexpr void add(std::int16_t r, bool is_high) {
    sum_sq += static_cast<std::int64_t>(r) * r;
    sum += r;
    n = static_cast<std::uint16_t>(n + 1u);
    high = static_cast<std::uint16_t>(high + (is_high ? 1u : 0u));
  }
  constexpr void remove(std::int16_t r, bool is_high) {
    sum_sq -= static_cast<std::int64_t>(r) * r;
    sum -= r;
    n = static_cast<std::uint16_t>(n - 1u);
    high = static_cast<std::uint16_t>(high - (is_high ? 1u : 0u));
  }
  friend constexpr bool operator==(const Stats&, const Stats&) = default;
};

// The samples of `whole` not in `part` (part must be a subset of whole).
constexpr Stats minus(const Stats& whole, const Stats& part) {
  Stats d;
  d.sum_sq = whole.sum_sq - part.sum_sq;
  d.sum = whole.sum - part.sum;
  d.n = static_cast<std::uint16_t>(whole.n - part.n);
  d.high = static_cast<std::uint16_t>(whole.high - part.high);
  return d;
}

// Exact comparison of the means a.sum/a.n and b.sum/b.n (both n > 0): -1, 0 or +1.
constexpr int compare_means(const Stats& a, const Stats& b) {
  const std::int64_t left = static_cast<std::int64_t>(a.sum) * b.n;
  const std::int64_t right = static_cast<std::int64_t>(b.sum) * a.n;
  return left < right ? -1 : (left > right ? 1 : 0);
}

// Mean reward in raw units (0 for an empty set).
float mean_raw(const Stats& s);
// Sample standard deviation in raw units (0 for n < 2).
float stddev_raw(const Stats& s);
// The optimistic bound mean + c sd / sqrt(n) in raw units (n >= 2; the mean alone for n < 2).
float upper_bound_raw(const Stats& s, float c);

// Welch's t statistic for "mean of a > mean of b" and the Welch-Satterthwaite degrees of freedom.
// Both n must be >= 2. When both variances are 0, t is +inf/-inf/0 by the sign of the difference and df is
// na + nb - 2.
struct WelchResult {
  float t = 0.0f;
  float df = 0.0f;
};
WelchResult welch(const Stats& a, const Stats& b);

// Upper tail P(T >= t) of Student's t with df degrees of freedom (df > 0), through the regularized incomplete
// beta function: P(T >= t) = I_{df/(df+t^2)}(df/2, 1/2) / 2 for t >= 0.
double student_t_sf(double t, double df);
// The t with student_t_sf(t, df) = p, for 0 < p < 1 (safeguarded Newton iteration).
double student_t_upper_quantile(double p, double df);
// Upper tail P(Z >= z) of the standard normal and its inverse (0 < p < 1).
double normal_sf(double z);
double normal_upper_quantile(double p);

// Fisher's exact test, one-sided: P(X >= a) for X hypergeometric with population `total`, `successes` of them
// "high", and `drawn` drawn (here: drawn = samples covered by R, a = high ones among them).
double fisher_right_tail(std::uint32_t a, std::uint32_t drawn, std::uint32_t successes, std::uint32_t total);
// ln P(X = a) for that hypergeometric law (-inf outside its support).
double hypergeometric_ln_pmf(std::uint32_t a, std::uint32_t drawn, std::uint32_t successes, std::uint32_t total);

// ln(n!) (double): exact table up to kLnFactorialTable, Stirling's series beyond.
inline constexpr std::uint32_t kLnFactorialTable = 1024;
double ln_factorial(std::uint32_t n);

}  // namespace vertebra::core
