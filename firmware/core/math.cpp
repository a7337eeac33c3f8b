// Deterministic elementary functions (see math.hpp). Compiled with -ffp-contract=off so that no fused
// multiply-add changes a rounding between the host and the Cortex-M4.
#include "firmware/core/math.hpp"

#include <cstring>
#include <limits>

#include "firmware/core/stats.hpp"

namespace vertebra::core::math {
namespace {

constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 split so that k * kLn2Hi is exact for |k| < 2^20
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kInvLn2 = 1.44269504088896340736;
constexpr double kHalfLn2Pi = 0.918938533204672741780;  // ln(2 pi) / 2
constexpr double kSqrtHalf = 0.707106781186547524401;

// x = m * 2^e with m in [sqrt(1/2), sqrt(2)), for finite x > 0, by exact scalings by powers of two (constexpr,
// no bit casts; at most ~40 steps even for subnormals).
constexpr double split(double x, int& e) {
  e = 0;
  while (x >= 0x1p64) { x *= 0x1p-64; e += 64; }
  while (x < 0x1p-64) { x *= 0x1p64; e -= 64; }
  while (x >= 2.0) { x *= 0.5; ++e; }
  while (x < 1.0) { x *= 2.0; --e; }
  if (x >= 2.0 * kSqrtHalf) { x *= 0.5; ++e; }
  return x;
}

constexpr double ln_positive(double x) {
  int e = 0;
  const double m = split(x, e);
  // ln m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716: the odd series converges by s^2 <= 0.0295.
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double term = s;
  double sum = s;
  for (int k = 3; k <= 31; k += 2) {
    term *= s2;
    sum += term / k;
  }
  return static_cast<double>(e) * kLn2Hi + (static_cast<double>(e) * kLn2Lo + 2.0 * sum);
}

constexpr double pow2(int e) {
  double r = 1.0;
  if (e > 0) {
    while (e >= 64) { r *= 0x1p64; e -= 64; }
    while (e > 0) { r *= 2.0; --e; }
  } else {
    while (e <= -64) { r *= 0x1p-64; e += 64; }
    while (e < 0) { r *= 0.5; ++e; }
  }
  return r;
}

// ln(n!) for n <= kLnFactorialTable, summed at compile time (error below 1e-12 relative).
struct LnFactorialTable {
  double v[kLnFactorialTable + 1] = {};
  constexpr LnFactorialTable() {
    v[0] = 0.0;
    for (std::uint32_t n = 1; n <= kLnFactorialTable; ++n) v[n] = v[n - 1] + ln_positive(static_cast<double>(n));
  }
};
constexpr LnFactorialTable kLnFactorials{};

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double ldexp(double x, int e) {
  // Two steps so that 2^e itself never overflows or underflows when x * 2^e is representable.
  const int half = e / 2;
  return x * pow2(half) * pow2(e - half);
}

double ln(double x) {
  if (x != x || x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  if (x == kInf) return kInf;
  return ln_positive(x);
}

double exp(double x) {
  if (x != x) return kNaN;
  if (x > 709.782712893384) return kInf;
  if (x < -745.2) return 0.0;
  // x = k ln2 + r, |r| <= ln2 / 2; e^r by its Taylor series (|r|^18 / 18! < 1e-20).
  const double kd = x * kInvLn2;
  int k = static_cast<int>(kd);
  if (kd - static_cast<double>(k) >= 0.5) ++k;
  if (kd - static_cast<double>(k) < -0.5) --k;
  const double r = (x - static_cast<double>(k) * kLn2Hi) - static_cast<double>(k) * kLn2Lo;
  double term = 1.0;
  double sum = 1.0;
  for (int i = 1; i <= 18; ++i) {
    term *= r / i;
    sum += term;
  }
  return ldexp(sum, k);
}

double lgamma(double x) {
  if (!(x > 0.0)) return kNaN;
  if (x == kInf) return kInf;
  // Shift up to x >= 10 with Gamma(x) = Gamma(x + n) / (x (x+1) ... (x+n-1)), then Stirling's series; its
  // first omitted term is below 691 / (360360 x^11) < 2e-14 for x >= 10.
  double shift = 0.0;
  if (x < 10.0) {
    double product = 1.0;
    while (x < 10.0) {
      product *= x;
      x += 1.0;
    }
    shift = ln_positive(product);
  }
  const double inv = 1.0 / x;
  const double inv2 = inv * inv;
  const double series =
      inv * (1.0 / 12.0 - inv2 * (1.0 / 360.0 - inv2 * (1.0 / 1260.0 - inv2 * (1.0 / 1680.0 - inv2 / 1188.0))));
  return (x - 0.5) * ln_positive(x) - x + kHalfLn2Pi + series - shift;
}

namespace {

// The continued fraction of I_x(a, b) (DLMF 8.17.22), evaluated by the modified Lentz method. Converges fast
// for x < (a + 1) / (a + b + 2); the caller uses the symmetry I_x(a, b) = 1 - I_{1-x}(b, a) otherwise.
double beta_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;
  // cppcheck-suppress variableScope ; c carries the Lentz recurrence from one iteration to the next
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (d > -kTiny && d < kTiny) d = kTiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 500; ++m) {
    const double md = static_cast<double>(m);
    // even step: d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m))
    double num = md * (b - md) * x / ((a + 2.0 * md - 1.0) * (a + 2.0 * md));
    d = 1.0 + num * d;
    if (d > -kTiny && d < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (c > -kTiny && c < kTiny) c = kTiny;
    d = 1.0 / d;
    f *= d * c;
    // odd step: d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1))
    num = -(a + md) * (a + b + md) * x / ((a + 2.0 * md) * (a + 2.0 * md + 1.0));
    d = 1.0 + num * d;
    if (d > -kTiny && d < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (c > -kTiny && c < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    f *= delta;
    const double err = delta - 1.0;
    if (err < kEps && err > -kEps) break;
  }
  return f;
}

}  // namespace

double incomplete_beta(double a, double b, double x, double one_minus_x) {
  if (!(a > 0.0) || !(b > 0.0) || x != x || one_minus_x != one_minus_x) return kNaN;
  if (x <= 0.0) return 0.0;
  if (one_minus_x <= 0.0) return 1.0;
  const double ln_front = lgamma(a + b) - lgamma(a) - lgamma(b) + a * ln_positive(x) + b * ln_positive(one_minus_x);
  const double front = exp(ln_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, one_minus_x) / b;
}

float lnf(float x) {
  if (x != x || x < 0.0f) return std::numeric_limits<float>::quiet_NaN();
  if (x == 0.0f) return -std::numeric_limits<float>::infinity();
  if (x > std::numeric_limits<float>::max()) return x;
  // Same reduction as ln, in float; the series stops at s^11 (|s|^13/13 < 2e-11).
  int e = 0;
  float m = x;
  while (m >= 2.0f) { m *= 0.5f; ++e; }
  while (m < 1.0f) { m *= 2.0f; --e; }
  if (m >= 1.41421356f) { m *= 0.5f; ++e; }
  const float s = (m - 1.0f) / (m + 1.0f);
  const float s2 = s * s;
  const float sum = s * (1.0f + s2 * (1.0f / 3.0f + s2 * (0.2f + s2 * (1.0f / 7.0f + s2 * (1.0f / 9.0f + s2 / 11.0f)))));
  return static_cast<float>(e) * 0.693147182f + 2.0f * sum;
}

float expf(float x) {
  if (x != x) return x;
  if (x > 88.72f) return std::numeric_limits<float>::infinity();
  if (x < -103.9f) return 0.0f;
  const float kd = x * 1.44269504f;
  int k = static_cast<int>(kd);
  if (kd - static_cast<float>(k) >= 0.5f) ++k;
  if (kd - static_cast<float>(k) < -0.5f) --k;
  const float r = (x - static_cast<float>(k) * 0.693145752f) - static_cast<float>(k) * 1.42860677e-06f;
  float term = 1.0f;
  float sum = 1.0f;
  for (int i = 1; i <= 9; ++i) {
    term *= r / static_cast<float>(i);
    sum += term;
  }
  float scale = 1.0f;
  while (k > 0) { scale *= 2.0f; --k; }
  while (k < 0) { scale *= 0.5f; ++k; }
  return sum * scale;
}

}  // namespace vertebra::core::math

namespace vertebra::core {

double ln_factorial(std::uint32_t n) {
  if (n <= kLnFactorialTable) return math::kLnFactorials.v[n];
  return math::lgamma(static_cast<double>(n) + 1.0);
}

}  // namespace vertebra::core
