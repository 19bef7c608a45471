// 32-bit word operations of the noise generator, for both word types: uint32_t (the double
// policy's) and Fixed in ufix(32, 0) (the fixed policy's, and what the tracer records).
#pragma once

#include <cstdint>

#include "hls/number_ops.hpp"

namespace mppi::hls {

inline constexpr Format kWord = ufix(32, 0);

// uint32_t: native arithmetic modulo 2^32.
inline uint32_t wxor(uint32_t a, uint32_t b) { return a ^ b; }
inline uint32_t wshl(uint32_t a, int n) { return a << n; }
inline uint32_t wshr(uint32_t a, int n) { return a >> n; }
inline uint32_t wadd(uint32_t a, uint32_t b) { return a + b; }
inline uint32_t wmul(uint32_t a, uint32_t b) { return a * b; }
inline bool wzero(uint32_t a) { return a == 0u; }
inline uint32_t wselect(bool c, uint32_t a, uint32_t b) { return c ? a : b; }
inline uint32_t wconst(uint32_t v, const uint32_t*) { return v; }
// The word's low `bits` bits as an unsigned fraction in `fmt` (value = w * 2^-fmt.f).
inline double as_fraction(uint32_t w, Format fmt) { return std::ldexp(static_cast<double>(w), -fmt.f); }

// Fixed words.
inline Fixed wxor(Fixed a, Fixed b) { return bxor(a, b); }
inline Fixed wshl(Fixed a, int n) { return shl(a, n); }
inline Fixed wshr(Fixed a, int n) { return shr(a, n); }
inline Fixed wadd(Fixed a, Fixed b) { return add(a, b, kWord, kT, kWrap); }
inline Fixed wmul(Fixed a, Fixed b) { return mul(a, b, kWord, kT, kWrap); }
inline bool wzero(Fixed a) { return a.raw == 0; }
inline Fixed wselect(bool c, Fixed a, Fixed b) { return c ? a : b; }
inline Fixed wconst(uint32_t v, const Fixed*) { return Fixed{static_cast<int64_t>(v), kWord}; }
inline Fixed as_fraction(Fixed w, Format fmt) { return Fixed{w.raw, fmt}; }

template <class W>
W word(uint32_t v) {
  return wconst(v, static_cast<const W*>(nullptr));
}

}  // namespace mppi::hls
