#pragma once
// Bessel functions for the Green functions. J0, J1, Y0, Y1 from the C library (POSIX j0 ...,
// about 30 ns each against about 2.7 us for std::cyl_bessel_j in libstdc++); K0 and K1 for
// x >= 2 by the rational approximations of Abramowitz & Stegun 9.8.6 and 9.8.8 (relative error
// below 2.2e-7), below 2 from the standard library.
#include <math.h>

#include <cmath>

namespace seaway::hydro {

inline double besselJ0(double x) {
  return ::j0(x);
}
inline double besselJ1(double x) {
  return ::j1(x);
}
inline double besselY0(double x) {
  return ::y0(x);
}
inline double besselY1(double x) {
  return ::y1(x);
}

inline double besselK0(double x) {
  if (x < 2.0)
    return std::cyl_bessel_k(0.0, x);
  const double t = 2.0 / x;
  const double p =
      1.25331414 +
      t * (-0.07832358 +
           t * (0.02189568 +
                t * (-0.01062446 + t * (0.00587872 + t * (-0.00251540 + t * 0.00053208)))));
  return std::exp(-x) / std::sqrt(x) * p;
}

inline double besselK1(double x) {
  if (x < 2.0)
    return std::cyl_bessel_k(1.0, x);
  const double t = 2.0 / x;
  const double p =
      1.25331414 +
      t * (0.23498619 +
           t * (-0.03655620 +
                t * (0.01504268 + t * (-0.00780353 + t * (0.00325614 + t * -0.00068245)))));
  return std::exp(-x) / std::sqrt(x) * p;
}

}  // namespace seaway::hydro
