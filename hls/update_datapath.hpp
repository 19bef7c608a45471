// Stage 4 of the accelerator: weights from costs, the weighted noise sums, the normaliser,
// smoothing and the clamped, shifted update. Templated on the number type T.
//
// Reduction order: every sum here (the weight sum S and the per-step sums of e_k w_t^(k)) adds
// terms that were each rounded once to the accumulator's format, in an accumulator wide enough
// never to round or saturate. Fixed-point addition is then exact and associative, so any order
// (lanes in any tree, trajectories in any interleaving) gives the same bits: the RTL may reduce
// in whatever order its schedule likes, and the result does not depend on the lane count P.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "hls/kernel_params.hpp"
#include "hls/math_functions.hpp"

namespace mppi::hls {

// A format with `bits` significant bits for a positive constant v: the fraction count puts the
// leading one in the top bit.
inline Format constant_format(double v, int bits, SignalClass cls = SignalClass::kInternal) {
  const int lead = static_cast<int>(std::floor(std::log2(v)));  // v in [2^lead, 2^(lead+1))
  return ufix(bits, bits - 1 - lead, cls);
}

// Formats of stage 4's intermediates, derived from the kernel formats.
inline Format exponent_format(const KernelFormats& f) { return ufix(f.weight.f + 7, f.weight.f + 2, SignalClass::kWeight); }
inline Format reciprocal_format(const KernelFormats& f) { return ufix(f.weight_sum.f + 2, f.weight_sum.f + 1, SignalClass::kWeight); }
inline Format health_format(const KernelFormats& f) { return ufix(f.weight.f + 1, f.weight.f, SignalClass::kWeight); }

// e = exp(-min((J - Jmin) / lambda, exp_clamp)); J >= Jmin, so only the upper clamp can act.
template <class T>
T trajectory_weight(const KernelParams& kp, const T& J, const T& Jmin) {
  const KernelFormats& f = kp.fmt;
  const T d = sub(J, Jmin, f.cost);
  const T z_wide = mul(d, num<T>(1.0 / kp.lambda, constant_format(1.0 / kp.lambda, 24)), f.cost);
  const T z = resize(min(z_wide, num<T>(kp.exp_clamp, f.cost)), exponent_format(f), kT, kSat);
  return exp_neg(z, f.exp_iterations, f.weight);
}

// du_t = (sum_k e_k w_t^(k)) * (1 / S).
template <class T>
T normalise(const KernelParams& kp, const T& weighted_sum, const T& reciprocal) {
  return mul(weighted_sum, reciprocal, kp.fmt.update);
}

// The centred moving average over offsets [-W/2, W-1-W/2] of steps, renormalised by the samples
// inside [0, N-1], is computed one word at a time from W taps (no smoothing: one tap, itself).
// Tap k of word s (steer_t, accel_t interleaved) is word s + 2 (k - before) of the sequence, 0
// outside it: a zero adds nothing to an exact sum, so every word has the same W-tap datapath and
// the RTL streams the words through one copy of it (rtl_gen/ACCELERATOR.md, phase 5).
inline bool smoothed(const KernelParams& kp) { return kp.smoothing != KernelSmoothing::kNone; }
inline int smoothing_taps(const KernelParams& kp) { return smoothed(kp) ? kp.smoothing_window : 1; }
inline int smoothing_before(const KernelParams& kp) { return smoothed(kp) ? kp.smoothing_window / 2 : 0; }
// The number of taps of step t inside [0, N-1].
inline int smoothing_count(const KernelParams& kp, int t) {
  const int before = smoothing_before(kp), after = smoothing_taps(kp) - 1 - before;
  const int lo = t - before < 0 ? 0 : t - before;
  const int hi = t + after > kp.N - 1 ? kp.N - 1 : t + after;
  return hi - lo + 1;
}

// 1 / count as a constant of 20 significant bits (its leading one on top), and one format that
// holds every count's constant exactly (the finest fraction, the largest value), so the product
// with the window sum, exact before its one rounding, is the constant multiply's.
inline Format smoothing_constant_format(int count) { return constant_format(1.0 / count, 20); }
inline Format smoothing_reciprocal_format(const KernelParams& kp) {
  int frac = 0, lead = -64;
  for (int t = 0; t < kp.N; ++t) {
    const Format c = smoothing_constant_format(smoothing_count(kp, t));
    frac = c.f > frac ? c.f : frac;
    lead = c.w - 1 - c.f > lead ? c.w - 1 - c.f : lead;
  }
  return ufix(frac + lead + 1, frac, SignalClass::kInternal);
}
template <class T>
T smoothing_reciprocal(const KernelParams& kp, int t) {
  const int count = smoothing_count(kp, t);
  return resize(num<T>(1.0 / count, smoothing_constant_format(count)), smoothing_reciprocal_format(kp), kT, kSat);
}

// 1 / S, the normaliser of every word.
template <class T>
T tail_reciprocal(const KernelParams& kp, const T& S) {
  const KernelFormats& f = kp.fmt;
  return divide(num<T>(1.0, f.weight_sum), S, reciprocal_format(f), f.weight_sum);
}

// One word of the updated sequence: u + the smoothed du over its taps (du = tap x 1/S), clamped
// to [lo, hi]. count_reciprocal is smoothing_reciprocal of its step, given exactly when smoothed(kp).
template <class T>
T updated_word(const KernelParams& kp, const std::vector<T>& taps, const T& reciprocal, const std::optional<T>& count_reciprocal,
               const T& u, const T& lo, const T& hi) {
  const KernelFormats& f = kp.fmt;
  T sum = normalise(kp, taps[0], reciprocal);
  for (std::size_t k = 1; k < taps.size(); ++k) sum = add(sum, normalise(kp, taps[k], reciprocal), f.update);
  const T du = count_reciprocal ? mul(sum, *count_reciprocal, f.update) : sum;
  return clamp(add(u, du, f.control), lo, hi);
}

// The clamp limits of word s: steer (even s) or accel (odd s).
inline double word_limit(const KernelParams& kp, int s) { return s % 2 == 0 ? kp.steer_max : kp.accel_max; }

// Stage 4's tail, everything after the sums: 1/S, du_t = acc_t / S, the moving average and the
// clamped update u_t + du_t, word by word. acc and u hold steer_t, accel_t interleaved (2N words
// each), and so does the result. The kernel runs it; rtl_gen traces one word of it into the tail
// module (updated_word with 1/S in front).
template <class T>
std::vector<T> updated_sequence(const KernelParams& kp, const std::vector<T>& acc, const T& S, const std::vector<T>& u) {
  const Format c = kp.fmt.control;
  const int words = 2 * kp.N;
  const T reciprocal = tail_reciprocal(kp, S);
  const T zero = num<T>(0.0, kp.fmt.update);
  std::vector<T> u_new;
  for (int s = 0; s < words; ++s) {
    std::vector<T> taps;
    for (int k = 0; k < smoothing_taps(kp); ++k) {
      const int i = s + 2 * (k - smoothing_before(kp));
      taps.push_back(i >= 0 && i < words ? acc[static_cast<std::size_t>(i)] : zero);
    }
    const double limit = word_limit(kp, s);
    const std::optional<T> count_reciprocal = smoothed(kp) ? std::optional<T>(smoothing_reciprocal<T>(kp, s / 2)) : std::nullopt;
    u_new.push_back(updated_word(kp, taps, reciprocal, count_reciprocal, u[static_cast<std::size_t>(s)],
                                 num<T>(-limit, c), num<T>(limit, c)));
  }
  return u_new;
}

// Word i of the next control step's warm start is word shifted_index(i) of the updated sequence:
// shifted by one step, the last step repeated.
inline int shifted_index(int i, int N) { return i + 2 < 2 * N ? i + 2 : 2 * N - 2 + (i & 1); }

// The health output S / K: the mean weight.
template <class T>
T health(const KernelParams& kp, const T& S) {
  const double inv_k = 1.0 / kp.K;
  return mul(S, num<T>(inv_k, constant_format(inv_k, 24)), health_format(kp.fmt));
}

}  // namespace mppi::hls
