// Welch statistics and the tails of the t, normal and hypergeometric laws. Compiled with -ffp-contract=off
// and -fno-math-errno (sqrtf is then the IEEE instruction on both host and Cortex-M4F).
#include "firmware/core/stats.hpp"

#include <limits>

#include "firmware/core/math.hpp"

namespace vertebra::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr double kInvSqrtPi = 0.564189583547756286948;
constexpr double kInvSqrt2Pi = 0.398942280401432677940;
constexpr double kInvSqrt2 = 0.707106781186547524401;
constexpr double kLnPi = 1.14472988584940017414;

// M2 = n * sum(r^2) - (sum r)^2 = n^2 * (biased variance), exact in 64 bits for n <= 65535 and |r| <= 32768.
std::int64_t scaled_m2(const Stats& s) {
  return static_cast<std::int64_t>(s.n) * s.sum_sq - static_cast<std::int64_t>(s.sum) * s.sum;
}

// Variance of the mean, s^2 / n = M2 / (n^2 (n - 1)).
float variance_of_mean(const Stats& s) {
  const float n = static_cast<float>(s.n);
  return static_cast<float>(scaled_m2(s)) / (n * n * (n - 1.0f));
}

// erfc(x) for x >= 0: the series erf(x) = 2/sqrt(pi) e^{-x^2} sum (2x^2)^k x / (1*3*...*(2k+1)) (all terms
// positive, so no cancellation) below 2.5, and the continued fraction
// erfc(x) = e^{-x^2}/sqrt(pi) / (x + (1/2)/(x + 1/(x + (3/2)/(x + ...)))) above.
double erfc_nonnegative(double x) {
  const double gauss = math::exp(-x * x);
  if (x < 2.5) {
    const double two_x2 = 2.0 * x * x;
    double term = x;
    double sum = x;
    for (int k = 1; k < 200; ++k) {
      term *= two_x2 / (2.0 * k + 1.0);
      sum += term;
      if (term < sum * 1e-17) break;
    }
    return 1.0 - 2.0 * kInvSqrtPi * gauss * sum;
  }
  double f = x;
  for (int k = 80; k >= 1; --k) f = x + (0.5 * k) / f;
  return gauss * kInvSqrtPi / f;
}

// Solves sf(x) = p for a decreasing tail function, by Newton steps (sf' = -pdf) kept inside a bracket
// [lo, hi] with sf(lo) >= p >= sf(hi), falling back to bisection when a step would leave it.
template <class Sf, class Pdf>
double invert_tail(double p, Sf sf, Pdf pdf, double lo, double hi, double x) {
  for (int i = 0; i < 200; ++i) {
    const double f = sf(x) - p;
    if (f == 0.0) return x;
    if (f > 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    const double d = pdf(x);
    double next = d > 0.0 ? x + f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = next - x;
    const double scale = (x < 0.0 ? -x : x) + 1.0;
    x = next;
    if ((step < 0.0 ? -step : step) <= 1e-14 * scale) break;
  }
  return x;
}

}  // namespace

float mean_raw(const Stats& s) {
  return s.n > 0 ? static_cast<float>(s.sum) / static_cast<float>(s.n) : 0.0f;
}

float stddev_raw(const Stats& s) {
  if (s.n < 2) return 0.0f;
  const float n = static_cast<float>(s.n);
  return __builtin_sqrtf(static_cast<float>(scaled_m2(s)) / (n * (n - 1.0f)));
}

float upper_bound_raw(const Stats& s, float c) {
  if (s.n < 2) return mean_raw(s);
  return mean_raw(s) + c * stddev_raw(s) / __builtin_sqrtf(static_cast<float>(s.n));
}

WelchResult welch(const Stats& a, const Stats& b) {
  WelchResult result;
  if (a.n < 2 || b.n < 2) return result;
  const float na = static_cast<float>(a.n);
  const float nb = static_cast<float>(b.n);
  const float diff = static_cast<float>(a.sum) / na - static_cast<float>(b.sum) / nb;
  const float va = variance_of_mean(a);
  const float vb = variance_of_mean(b);
  const float se2 = va + vb;
  if (!(se2 > 0.0f)) {
    const int c = compare_means(a, b);
    result.t = c > 0 ? kInfF : (c < 0 ? -kInfF : 0.0f);
    result.df = na + nb - 2.0f;
    return result;
  }
  result.t = diff / __builtin_sqrtf(se2);
  result.df = se2 * se2 / (va * va / (na - 1.0f) + vb * vb / (nb - 1.0f));
  return result;
}

double student_t_sf(double t, double df) {
  if (t != t || !(df > 0.0)) return kNaN;
  if (t < 0.0) return 1.0 - student_t_sf(-t, df);
  const double t2 = t * t;
  if (t2 > std::numeric_limits<double>::max()) return 0.0;
  const double denominator = df + t2;
  return 0.5 * math::incomplete_beta(0.5 * df, 0.5, df / denominator, t2 / denominator);
}

double student_t_upper_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0) || !(df > 0.0)) return kNaN;
  if (p > 0.5) return -student_t_upper_quantile(1.0 - p, df);
  if (p == 0.5) return 0.0;
  const double ln_c = math::lgamma(0.5 * (df + 1.0)) - math::lgamma(0.5 * df) - 0.5 * (math::ln(df) + kLnPi);
  auto sf = [df](double t) { return student_t_sf(t, df); };
  auto pdf = [df, ln_c](double t) { return math::exp(ln_c - 0.5 * (df + 1.0) * math::ln(1.0 + t * t / df)); };
  double hi = 1.0;
  while (sf(hi) > p && hi < 1e15) hi *= 2.0;
  return invert_tail(p, sf, pdf, 0.0, hi, 0.5 * hi);
}

double normal_sf(double z) {
  if (z != z) return kNaN;
  if (z < 0.0) return 1.0 - normal_sf(-z);
  return 0.5 * erfc_nonnegative(z * kInvSqrt2);
}

double normal_upper_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) return kNaN;
  if (p > 0.5) return -normal_upper_quantile(1.0 - p);
  if (p == 0.5) return 0.0;
  auto pdf = [](double z) { return kInvSqrt2Pi * math::exp(-0.5 * z * z); };
  return invert_tail(p, normal_sf, pdf, 0.0, 40.0, 1.0);
}

double hypergeometric_ln_pmf(std::uint32_t a, std::uint32_t drawn, std::uint32_t successes, std::uint32_t total) {
  if (drawn > total || successes > total || a > drawn || a > successes) return -std::numeric_limits<double>::infinity();
  const std::uint32_t failures = total - successes;
  if (drawn - a > failures) return -std::numeric_limits<double>::infinity();
  auto ln_choose = [](std::uint32_t n, std::uint32_t k) {
    return ln_factorial(n) - ln_factorial(k) - ln_factorial(n - k);
  };
  return ln_choose(successes, a) + ln_choose(failures, drawn - a) - ln_choose(total, drawn);
}

double fisher_right_tail(std::uint32_t a, std::uint32_t drawn, std::uint32_t successes, std::uint32_t total) {
  if (drawn > total || successes > total) return kNaN;
  const std::uint32_t failures = total - successes;
  const std::uint32_t lowest = drawn > failures ? drawn - failures : 0u;
  const std::uint32_t highest = drawn < successes ? drawn : successes;
  if (a <= lowest) return 1.0;
  if (a > highest) return 0.0;
  // Terms from P(X = a) upwards by the ratio P(k+1)/P(k) = (K-k)(n-k) / ((k+1)(N-K-n+k+1)), which decreases
  // in k; once it is below 1/2 and the term is negligible, the rest is below the term.
  double term = math::exp(hypergeometric_ln_pmf(a, drawn, successes, total));
  double sum = 0.0;
  for (std::uint32_t k = a; k <= highest; ++k) {
    sum += term;
    if (k == highest) break;
    const double ratio = (static_cast<double>(successes - k) * static_cast<double>(drawn - k)) /
                         (static_cast<double>(k + 1u) * static_cast<double>(failures + k + 1u - drawn));
    term *= ratio;
    if (ratio < 0.5 && term < sum * 1e-17) break;
  }
  return sum > 1.0 ? 1.0 : sum;
}

}  // namespace vertebra::core
