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

// Centred moving average over offsets [-W/2, W-1-W/2], renormalised by the samples inside
// [0, N-1]: the count per t is a constant, so its reciprocal is a constant multiply.
template <class T>
T smoothed(const KernelParams& kp, const T* du, int t) {
  const KernelFormats& f = kp.fmt;
  if (kp.smoothing == KernelSmoothing::kNone) return du[t];
  const int before = kp.smoothing_window / 2;
  const int after = kp.smoothing_window - 1 - before;
  const int lo = t - before < 0 ? 0 : t - before;
  const int hi = t + after > kp.N - 1 ? kp.N - 1 : t + after;
  T sum = du[lo];
  for (int j = lo + 1; j <= hi; ++j) sum = add(sum, du[j], f.update);
  const double inv = 1.0 / (hi - lo + 1);
  return mul(sum, num<T>(inv, constant_format(inv, 20)), f.update);
}

// u_t + smoothed du_t, clamped to the limit.
template <class T>
T updated_control(const KernelParams& kp, const T& u, const T& du, double limit) {
  const Format c = kp.fmt.control;
  return clamp(add(u, du, c), num<T>(-limit, c), num<T>(limit, c));
}

// Stage 4's tail, everything after the sums: 1/S, du_t = acc_t / S, the moving average and the
// clamped update u_t + du_t. acc and u hold steer_t, accel_t interleaved (2N words each), and so
// does the result. The kernel runs it; rtl_gen traces it into the tail module.
template <class T>
std::vector<T> updated_sequence(const KernelParams& kp, const std::vector<T>& acc, const T& S, const std::vector<T>& u) {
  const KernelFormats& f = kp.fmt;
  const std::size_t N = static_cast<std::size_t>(kp.N);
  const T reciprocal = divide(num<T>(1.0, f.weight_sum), S, reciprocal_format(f), f.weight_sum);
  std::vector<T> du_steer, du_accel;
  for (std::size_t t = 0; t < N; ++t) {
    du_steer.push_back(normalise(kp, acc[2 * t], reciprocal));
    du_accel.push_back(normalise(kp, acc[2 * t + 1], reciprocal));
  }
  std::vector<T> u_new;
  for (std::size_t t = 0; t < N; ++t) {
    const int ti = static_cast<int>(t);
    u_new.push_back(updated_control(kp, u[2 * t], smoothed(kp, du_steer.data(), ti), kp.steer_max));
    u_new.push_back(updated_control(kp, u[2 * t + 1], smoothed(kp, du_accel.data(), ti), kp.accel_max));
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
