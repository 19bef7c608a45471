// Modular wrapping to a format's range, for every number policy. Fixed point wraps for free
// (keep the low bits); double has to be told, so the double run follows the same algorithm.
#pragma once

#include <cmath>

#include "hls/number_ops.hpp"

namespace mppi::hls {

inline Fixed wrap(const Fixed& a, Format fmt) { return resize(a, fmt, kT, kWrap); }

// The value reduced modulo 2^(w - f) into [lo, lo + 2^(w-f)), lo = -2^(w-f-1) if signed, else 0.
inline double wrap(double a, Format fmt) {
  const double range = std::ldexp(1.0, fmt.w - fmt.f);
  const double lo = fmt.is_signed ? -range / 2 : 0.0;
  return a - range * std::floor((a - lo) / range);
}

}  // namespace mppi::hls
