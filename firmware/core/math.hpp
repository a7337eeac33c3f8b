// Elementary functions built from +, -, *, / only, so that they give the same bits on every IEEE 754 machine
// (libm's log/exp differ between glibc and newlib in the last bits). Accurate to a few ulp; used where the
// learner needs a transcendental value (critical values, hypergeometric terms), never in a per-sample loop.
#pragma once

#include <cstdint>

namespace vertebra::core::math {

double ln(double x);           // natural log; -inf for 0, NaN for negative or NaN
double exp(double x);          // e^x; 0 below -745, +inf above 709.78
double lgamma(double x);       // ln Gamma(x), x > 0
double ldexp(double x, int e); // x * 2^e
// Regularized incomplete beta I_x(a, b), with 1 - x passed separately so that x near 1 keeps its precision.
double incomplete_beta(double a, double b, double x, double one_minus_x);
float lnf(float x);
float expf(float x);

}  // namespace vertebra::core::math
