// The probabilistic-law test: one-sided comparisons of a rule R against the samples of each immediate sub-rule
// S that R does not cover (S \ R), which are independent of R's own samples.
//
// Welch: R beats S \ R when its mean is higher and t > t_crit(alpha, df). The critical values are computed once
//        by configure() (exactly, for df = 1..kExactDf, then interpolated linearly in 1/df, which is
//        conservative because t_crit is convex in 1/df; a four-term Cornish-Fisher expansion above kExactDf,
//        whose error there is below 1e-5), so a comparison costs a few float operations and one square root.
// Fisher: R beats S \ R when the right tail P(X >= high_R) of the hypergeometric law of its "high" count is
//        <= alpha; the tail is summed term by term with an early stop as soon as the answer is known.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/stats.hpp"
#include "firmware/core/work_units.hpp"

namespace vertebra::core {


class LawTest {
 public:
  static constexpr int kExactDf = 32;

  [[nodiscard]] ConfigStatus configure(TestKind kind, float alpha, std::uint16_t min_support);

  // Is R's reward significantly higher than that of `rest` (= S \ R)? Includes the min-support checks on both.
  // Adds the work done to `units`.
  bool beats(const Stats& r, const Stats& rest, std::uint32_t& units) const;

  // The Welch critical value used for df (>= 1).
  float critical_t(float df) const;

  TestKind kind() const { return kind_; }
  float alpha() const { return alpha_; }
  std::uint16_t min_support() const { return min_support_; }

  // The most one comparison can cost.
  std::uint32_t max_comparison_units() const {
    return kind_ == TestKind::kWelch ? kUnitsPerShortCircuit + kUnitsPerWelch
                                     : kUnitsPerShortCircuit + kUnitsPerFisherBase + kUnitsPerFisherTerm * kFisherMaxTerms;
  }

  // The p-value of one comparison (exact tail, for reports; not used by the learner's decisions).
  double p_value(const Stats& r, const Stats& rest) const;

 private:
  bool welch_beats(const Stats& r, const Stats& rest) const;
  bool fisher_beats(const Stats& r, const Stats& rest, std::uint32_t& terms) const;

  TestKind kind_ = TestKind::kWelch;
  float alpha_ = 0.05f;
  std::uint16_t min_support_ = 5;
  std::array<float, kExactDf + 1> critical_{};  // [df] for df = 1..kExactDf
  float z_ = 0.0f;                               // upper alpha quantile of the standard normal
};

}  // namespace vertebra::core
