// Stage 1 of the accelerator: per-trajectory xorshift32 and Box-Muller, exactly the definition of
// vectors/NOISE.md, in the kernel's formats. Templated on the number type T and word type W.
#pragma once

#include "hls/kernel_params.hpp"
#include "hls/math_functions.hpp"
#include "hls/word_ops.hpp"

namespace mppi::hls {

template <class W>
W fmix32(W h) {
  h = wxor(h, wshr(h, 16));
  h = wmul(h, word<W>(0x85EBCA6Bu));
  h = wxor(h, wshr(h, 13));
  h = wmul(h, word<W>(0xC2B2AE35u));
  return wxor(h, wshr(h, 16));
}

// Initial state of trajectory k at noise step s (NOISE.md section 1). Never zero.
template <class W>
W trajectory_state(W seed, W step, W k) {
  const W a = fmix32(wadd(seed, wmul(word<W>(0x9E3779B9u), wadd(step, word<W>(1u)))));
  const W b = fmix32(wxor(a, wmul(word<W>(0x85EBCA6Bu), wadd(k, word<W>(1u)))));
  return wselect(wzero(b), word<W>(0x6D2B79F5u), b);
}

template <class W>
W xorshift32(W& s) {
  s = wxor(s, wshl(s, 13));
  s = wxor(s, wshr(s, 17));
  s = wxor(s, wshl(s, 5));
  return s;
}

// Formats of the Box-Muller intermediates, derived from the kernel formats.
inline Format u1_format() { return ufix(25, 24, SignalClass::kNoise); }  // m1 / 2^24 in (0, 1]
inline Format u2_format() { return ufix(24, 24, SignalClass::kNoise); }  // m2 / 2^24 in [0, 1) turns
inline Format neg2ln_format(const KernelFormats& f) {                   // -2 ln U1 in [0, 33.3]
  return ufix(f.radius.f + 2 + 6, f.radius.f + 2, SignalClass::kNoise);
}

// One noise sample pair for the next horizon step of a trajectory: advances `state` by two words.
template <class T, class W>
void noise_pair(W& state, const KernelParams& kp, T& w_steer, T& w_accel) {
  const KernelFormats& f = kp.fmt;
  const W a = xorshift32(state);
  const W b = xorshift32(state);
  const T u1 = as_fraction(wadd(wshr(a, 8), word<W>(1u)), u1_format());
  const T u2 = as_fraction(wshr(b, 8), u2_format());
  const T r = sqrt_digit(neg2_ln(u1, f.ln_iterations, neg2ln_format(f)), f.radius);
  T s, c;
  cordic_sincos(u2, f.cordic_iterations, f.unit, s, c);
  // sigma first: sigma * sin stays within the unit format, R * that within the noise format.
  w_steer = mul(r, mul(s, num<T>(kp.sigma[0], f.unit), f.unit), f.noise);
  w_accel = mul(r, mul(c, num<T>(kp.sigma[1], f.unit), f.unit), f.noise);
}

}  // namespace mppi::hls
