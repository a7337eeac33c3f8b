// The one-sided comparisons of the law test (see law_test.hpp). Compiled with -ffp-contract=off.
#include "firmware/core/law_test.hpp"

#include "firmware/core/math.hpp"

namespace vertebra::core {

ConfigStatus LawTest::configure(TestKind kind, float alpha, std::uint16_t min_support) {
  if (kind != TestKind::kWelch && kind != TestKind::kFisher) return {ConfigError::kBadTest};
  if (!(alpha >= 1e-6f && alpha <= 0.5f)) return {ConfigError::kBadAlpha};
  if (min_support < 2) return {ConfigError::kBadMinSupport};
  kind_ = kind;
  alpha_ = alpha;
  min_support_ = min_support;
  critical_.fill(0.0f);
  z_ = 0.0f;
  if (kind == TestKind::kWelch) {
    const double a = static_cast<double>(alpha);
    z_ = static_cast<float>(normal_upper_quantile(a));
    for (int df = 1; df <= kExactDf; ++df) {
      critical_[static_cast<std::size_t>(df)] = static_cast<float>(student_t_upper_quantile(a, df));
    }
  }
  return {};
}

float LawTest::critical_t(float df) const {
  if (!(df >= 1.0f)) return df != df ? __builtin_inff() : critical_[1];
  if (df >= static_cast<float>(kExactDf)) {
    // Cornish-Fisher expansion of the t quantile in 1/df (Abramowitz & Stegun 26.7.5).
    const float z = z_;
    const float z2 = z * z;
    const float z3 = z2 * z;
    const float z5 = z3 * z2;
    const float z7 = z5 * z2;
    const float z9 = z7 * z2;
    const float g1 = (z3 + z) / 4.0f;
    const float g2 = (5.0f * z5 + 16.0f * z3 + 3.0f * z) / 96.0f;
    const float g3 = (3.0f * z7 + 19.0f * z5 + 17.0f * z3 - 15.0f * z) / 384.0f;
    const float g4 = (79.0f * z9 + 776.0f * z7 + 1482.0f * z5 - 1920.0f * z3 - 945.0f * z) / 92160.0f;
    const float u = 1.0f / df;
    return z + u * (g1 + u * (g2 + u * (g3 + u * g4)));
  }
  const auto low = static_cast<std::size_t>(df);  // 1..kExactDf-1
  const float at_low = critical_[low];
  if (static_cast<float>(low) == df) return at_low;
  // Linear in 1/df between the neighbouring integers: t_crit is convex in 1/df, so the chord lies above the
  // curve and the test stays on the conservative side.
  const float at_high = critical_[low + 1];
  const float inv = 1.0f / df;
  const float inv_low = 1.0f / static_cast<float>(low);
  const float inv_high = 1.0f / static_cast<float>(low + 1);
  const float w = (inv - inv_high) / (inv_low - inv_high);
  return at_high + w * (at_low - at_high);
}

bool LawTest::beats(const Stats& r, const Stats& rest, std::uint32_t& units) const {
  units += kUnitsPerShortCircuit;
  if (r.n < min_support_ || rest.n < min_support_) return false;
  if (kind_ == TestKind::kWelch) {
    if (compare_means(r, rest) <= 0) return false;
    units += kUnitsPerWelch;
    return welch_beats(r, rest);
  }
  // Fisher: R's share of high rewards must be above the rest's.
  if (static_cast<std::uint64_t>(r.high) * rest.n <= static_cast<std::uint64_t>(rest.high) * r.n) return false;
  std::uint32_t terms = 0;
  const bool result = fisher_beats(r, rest, terms);
  units += kUnitsPerFisherBase + kUnitsPerFisherTerm * terms;
  return result;
}

bool LawTest::welch_beats(const Stats& r, const Stats& rest) const {
  const WelchResult w = welch(r, rest);
  return w.t > critical_t(w.df);
}

bool LawTest::fisher_beats(const Stats& r, const Stats& rest, std::uint32_t& terms) const {
  const std::uint32_t drawn = r.n;
  const std::uint32_t total = static_cast<std::uint32_t>(r.n) + rest.n;
  const std::uint32_t successes = static_cast<std::uint32_t>(r.high) + rest.high;
  const std::uint32_t failures = total - successes;
  const std::uint32_t highest = drawn < successes ? drawn : successes;
  std::uint32_t k = r.high;
  float term = math::expf(static_cast<float>(hypergeometric_ln_pmf(k, drawn, successes, total)));
  float sum = 0.0f;
  const float alpha = alpha_;
  // Sum P(X = k) upwards; stop as soon as the tail is known to be above alpha, or known to stay below it
  // (the ratio of consecutive terms decreases, so the rest is at most term / (1 - ratio)).
  while (terms < kFisherMaxTerms) {
    sum += term;
    ++terms;
    if (sum > alpha) return false;
    if (k == highest) return true;
    const float ratio = (static_cast<float>(successes - k) * static_cast<float>(drawn - k)) /
                        (static_cast<float>(k + 1u) * static_cast<float>(failures + k + 1u - drawn));
    term *= ratio;
    if (ratio < 1.0f && sum + term / (1.0f - ratio) <= alpha) return true;
    ++k;
  }
  return false;  // undecided within the term budget: not significant (conservative)
}

double LawTest::p_value(const Stats& r, const Stats& rest) const {
  if (r.n < min_support_ || rest.n < min_support_) return 1.0;
  if (kind_ == TestKind::kWelch) {
    if (compare_means(r, rest) <= 0) return 1.0;
    const WelchResult w = welch(r, rest);
    return student_t_sf(static_cast<double>(w.t), static_cast<double>(w.df));
  }
  return fisher_right_tail(r.high, r.n, static_cast<std::uint32_t>(r.high) + rest.high,
                           static_cast<std::uint32_t>(r.n) + rest.n);
}

}  // namespace vertebra::core
