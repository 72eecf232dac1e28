// Sine and cosine of one angle together, inlined, for the folded arm's forward kinematics
// (model/arm_chain.cc): a sine and a cosine per joint in every configuration check and TCP
// pose, among a search's most frequent calls; libm's sincos is an out-of-line call built for
// any argument, while joint angles need only the short reduction below.
//
// Reduction by multiples of pi/2 in two parts (Cody and Waite: the first part has 33
// significant bits, so k times it is exact for |k| < 2^20), then Taylor polynomials on
// |r| <= pi/4 through r^17 and r^18, whose first omitted terms are below 3e-17. Within 4e-16 of
// std::sin and std::cos for |x| <= 1e5 (tested), not bit-identical to them. Joint angles are
// within a few turns; beyond 1e6 the reduction loses accuracy, so larger arguments go to libm.
#pragma once

#include <cmath>

namespace jist {

namespace internal {
// c[0] + x (c[1] + x (c[2] + ...)).
template <int N>
inline double Horner(const double (&c)[N], double x) {
  double p = c[N - 1];
  for (int i = N - 2; i >= 0; --i) p = c[i] + x * p;
  return p;
}
}  // namespace internal

inline void SinCos(double x, double* sin_x, double* cos_x) {
  if (!(std::fabs(x) < 1e6)) {
    *sin_x = std::sin(x);
    *cos_x = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPiOver2Hi = 1.57079632673412561417e+00;  // 33 bits of pi/2
  constexpr double kPiOver2Lo = 6.07710050650619224932e-11;  // pi/2 - kPiOver2Hi
  const double k = std::nearbyint(x * kTwoOverPi);
  const double r = (x - k * kPiOver2Hi) - k * kPiOver2Lo;
  const double r2 = r * r;
  // sin r = r + r^3 (-1/3! + r^2/5! - ...), cos r = 1 + r^2 (-1/2! + r^2/4! - ...).
  constexpr double kSin[] = {-1.0 / 6,          1.0 / 120,          -1.0 / 5040,
                             1.0 / 362880,      -1.0 / 39916800,    1.0 / 6227020800,
                             -1.0 / 1307674368000, 1.0 / 355687428096000};
  constexpr double kCos[] = {-0.5,              1.0 / 24,           -1.0 / 720,
                             1.0 / 40320,       -1.0 / 3628800,     1.0 / 479001600,
                             -1.0 / 87178291200, 1.0 / 20922789888000, -1.0 / 6402373705728000};
  const double s = r + r * r2 * internal::Horner(kSin, r2);
  const double c = 1.0 + r2 * internal::Horner(kCos, r2);
  // The quadrant: x = k pi/2 + r.
  switch (static_cast<long long>(k) & 3) {
    case 0:
      *sin_x = s;
      *cos_x = c;
      break;
    case 1:
      *sin_x = c;
      *cos_x = -s;
      break;
    case 2:
      *sin_x = -s;
      *cos_x = -c;
      break;
    default:
      *sin_x = -c;
      *cos_x = s;
      break;
  }
}

}  // namespace jist
