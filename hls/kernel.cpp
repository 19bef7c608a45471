#include "hls/kernel.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "hls/noise_datapath.hpp"
#include "hls/rollout_datapath.hpp"
#include "hls/update_datapath.hpp"

namespace mppi::hls {
namespace {

int64_t quantise(double v, Format fmt, const char* field) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string("kernel input '") + field + "' is not finite");
  return from_double(v, fmt).raw;
}

int64_t quantise_yaw(double radians, Format fmt, const char* field) {
  if (!std::isfinite(radians)) throw std::invalid_argument(std::string("kernel input '") + field + "' is not finite");
  const double turns = radians / kTwoPiD;
  // Round to the format's grid first, then wrap the integer: exact modular reduction.
  const double scaled = std::floor(std::ldexp(turns, fmt.f) + 0.5);
  const double range = std::ldexp(1.0, fmt.w);
  double r = std::fmod(scaled, range);
  if (r < 0) r += range;
  if (fmt.is_signed && r >= range / 2) r -= range;
  return static_cast<int64_t>(r);
}

// A raw input as a value of the number type: Fixed carries the raw integer, double its value.
Fixed input_value(int64_t raw, Format fmt, const Fixed*) { return Fixed{raw, fmt}; }
double input_value(int64_t raw, Format fmt, const double*) { return std::ldexp(static_cast<double>(raw), -fmt.f); }
template <class T>
T input(int64_t raw, Format fmt) {
  return input_value(raw, fmt, static_cast<const T*>(nullptr));
}

int64_t raw_of(const Fixed& v) { return v.raw; }

template <class T>
struct KernelResult {
  std::vector<T> u_next;
  T u0[2];
  T j_min, weight_sum, health;
  int k_min = 0;        // the first trajectory with cost j_min
  int exp_clamped = 0;  // trajectories whose weight exponent hit exp_clamp
  std::vector<T> acc;   // the weighted noise sums
};

// Step operands: shared by every trajectory (a register file in the RTL).
template <class T>
std::vector<StepOperands<T>> step_operands(const KernelParams& kp, const KernelInput& in) {
  const KernelFormats& f = kp.fmt;
  std::vector<StepOperands<T>> ops(static_cast<std::size_t>(kp.N));
  for (int t = 0; t < kp.N; ++t) {
    auto& op = ops[static_cast<std::size_t>(t)];
    op.u = {input<T>(in.u[2 * t], f.control), input<T>(in.u[2 * t + 1], f.control)};
    op.ref = {input<T>(in.xref[4 * t], f.pos), input<T>(in.xref[4 * t + 1], f.pos),
              input<T>(in.xref[4 * t + 2], f.yaw), input<T>(in.xref[4 * t + 3], f.vel)};
    const std::array<double, 4> q = step_weights(kp, t);
    op.q = {num<T>(q[0], f.cost), num<T>(q[1], f.cost), num<T>(q[2], f.cost), num<T>(q[3], f.cost)};
  }
  return ops;
}

// Stages 1-3 for trajectory k: its noise into w_steer/w_accel[k N + t], its state after each
// step into `path` when given; returns its cost.
template <class T, class W>
T rollout_trajectory(const KernelParams& kp, const KernelInput& in, const std::vector<StepOperands<T>>& ops, int k,
                     T* w_steer, T* w_accel, std::vector<LaneState<T>>* path) {
  const KernelFormats& f = kp.fmt;
  W state = trajectory_state(word<W>(in.seed), word<W>(in.step), word<W>(static_cast<uint32_t>(k)));
  LaneState<T> s{input<T>(in.x0[0], f.pos), input<T>(in.x0[1], f.pos), input<T>(in.x0[2], f.yaw),
                 input<T>(in.x0[3], f.vel), num<T>(0.0, f.cost)};
  for (int t = 0; t < kp.N; ++t) {
    const std::size_t i = static_cast<std::size_t>(k) * static_cast<std::size_t>(kp.N) + static_cast<std::size_t>(t);
    noise_pair(state, kp, w_steer[i], w_accel[i]);
    rollout_step(kp, ops[static_cast<std::size_t>(t)], w_steer[i], w_accel[i], s);
    if (path) path->push_back(s);
  }
  return s.cost;
}

// The kernel, once, over the number type T and the PRNG word type W.
template <class T, class W>
KernelResult<T> run(const KernelParams& kp, const KernelInput& in) {
  const KernelFormats& f = kp.fmt;
  const int K = kp.K, N = kp.N, P = kp.P;
  const std::size_t KN = static_cast<std::size_t>(K) * static_cast<std::size_t>(N);
  const std::vector<StepOperands<T>> ops = step_operands<T>(kp, in);

  // Stages 1-3, trajectory by trajectory; the noise is kept for stage 4. Trajectory k belongs to
  // lane k mod P, which only shapes stage 4's reduction; trajectories are independent, so the host
  // runs them on its threads (each counting its own saturations).
  std::vector<T> cost(static_cast<std::size_t>(K)), w_steer(KN), w_accel(KN);
  SaturationCounters* const parent = saturation_counters();
#pragma omp parallel
  {
    SaturationCounters local;
    if (parent) set_saturation_counters(&local);
#pragma omp for schedule(static)
    for (int k = 0; k < K; ++k)
      cost[static_cast<std::size_t>(k)] = rollout_trajectory<T, W>(kp, in, ops, k, w_steer.data(), w_accel.data(), nullptr);
    if (parent) {
      set_saturation_counters(parent);
#pragma omp critical(mppi_kernel_saturation)
      for (int c = 0; c < static_cast<int>(SignalClass::kCount); ++c) parent->count[c] += local.count[c];
    }
  }

  // Stage 4: running minimum, then per-lane weight and weighted-noise sums, then the lanes'
  // sums added together (exact: see update_datapath.hpp).
  T j_min = cost[0];
  int k_min = 0;
  for (int k = 1; k < K; ++k) {
    if (lt(cost[static_cast<std::size_t>(k)], j_min)) k_min = k;
    j_min = min(j_min, cost[static_cast<std::size_t>(k)]);
  }
  // Observed for coverage only: (J - Jmin) / lambda at or beyond the clamp, as trajectory_weight
  // computes it.
  int exp_clamped = 0;
  const T clamp_cost = num<T>(kp.exp_clamp * kp.lambda, f.cost);
  for (int k = 0; k < K; ++k) exp_clamped += le(clamp_cost, sub(cost[static_cast<std::size_t>(k)], j_min, f.cost));
  std::vector<T> lane_sum(static_cast<std::size_t>(P), num<T>(0.0, f.weight_sum));
  std::vector<T> lane_acc(static_cast<std::size_t>(P) * 2 * N, num<T>(0.0, f.update));
  for (int k = 0; k < K; ++k) {
    const std::size_t lane = static_cast<std::size_t>(k % P);
    const T e = trajectory_weight(kp, cost[static_cast<std::size_t>(k)], j_min);
    lane_sum[lane] = add(lane_sum[lane], e, f.weight_sum);
    for (int t = 0; t < N; ++t) {
      const std::size_t i = static_cast<std::size_t>(k) * N + t;
      T& a0 = lane_acc[(lane * N + t) * 2];
      T& a1 = lane_acc[(lane * N + t) * 2 + 1];
      a0 = add(a0, mul(e, w_steer[i], f.update), f.update);
      a1 = add(a1, mul(e, w_accel[i], f.update), f.update);
    }
  }
  T weight_sum = lane_sum[0];
  for (int p = 1; p < P; ++p) weight_sum = add(weight_sum, lane_sum[static_cast<std::size_t>(p)], f.weight_sum);
  std::vector<T> acc(lane_acc.begin(), lane_acc.begin() + 2 * N);
  for (int p = 1; p < P; ++p)
    for (int i = 0; i < 2 * N; ++i) {
      T& a = acc[static_cast<std::size_t>(i)];
      a = add(a, lane_acc[static_cast<std::size_t>(p) * 2 * N + static_cast<std::size_t>(i)], f.update);
    }
  std::vector<T> u(static_cast<std::size_t>(2 * N));
  for (int t = 0; t < N; ++t) {
    u[2 * static_cast<std::size_t>(t)] = ops[static_cast<std::size_t>(t)].u[0];
    u[2 * static_cast<std::size_t>(t) + 1] = ops[static_cast<std::size_t>(t)].u[1];
  }
  const std::vector<T> u_new = updated_sequence(kp, acc, weight_sum, u);

  KernelResult<T> r;
  r.u0[0] = u_new[0];
  r.u0[1] = u_new[1];
  for (int i = 0; i < 2 * N; ++i) r.u_next.push_back(u_new[static_cast<std::size_t>(shifted_index(i, N))]);
  r.j_min = j_min;
  r.k_min = k_min;
  r.exp_clamped = exp_clamped;
  r.acc = acc;
  r.weight_sum = weight_sum;
  r.health = health(kp, weight_sum);
  return r;
}

}  // namespace

KernelFormats make_formats(const FormatKnobs& k) {
  KernelFormats f;
  f.pos = sfix(10 + k.state_f, k.state_f, SignalClass::kState);
  f.yaw = sfix(k.state_f + 2, k.state_f + 2, SignalClass::kState);
  f.vel = sfix(6 + k.state_f, k.state_f, SignalClass::kState);
  f.control = sfix(5 + k.control_f, k.control_f, SignalClass::kControl);
  f.noise = sfix(5 + k.control_f, k.control_f, SignalClass::kNoise);
  f.unit = sfix(3 + k.control_f + 1, k.control_f + 1, SignalClass::kNoise);
  f.radius = ufix(3 + k.control_f + 1, k.control_f + 1, SignalClass::kNoise);
  f.cost = sfix(24 + k.cost_f, k.cost_f, SignalClass::kCost);
  f.weight = ufix(1 + k.weight_f, k.weight_f, SignalClass::kWeight);
  f.weight_sum = ufix(16 + k.weight_f, k.weight_f, SignalClass::kWeight);
  f.update = sfix(16 + k.weight_f + 6, k.weight_f + 6, SignalClass::kWeight);
  f.cordic_iterations = k.cordic;
  f.ln_iterations = (k.control_f + 3) / 2 + 4;  // neg2_ln's error falls like 4^-n (hls/FIXED.md)
  f.exp_iterations = k.weight_f + 1;            // exp_neg's error ~2^-n
  return f;
}

void KernelParams::validate() const {
  auto fail = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("kernel parameter '" + field + "': " + why);
  };
  if (K < 1) fail("K", "must be positive");
  if (N < 1) fail("N", "must be positive");
  if (P < 1) fail("P", "must be positive");
  if (K % P != 0) fail("K", std::to_string(K) + " is not a multiple of the lane count P = " + std::to_string(P));
  if (!(lambda > 0)) fail("lambda", "must be positive");
  if (!(dt > 0)) fail("dt", "must be positive");
  if (!(wheelbase > 0)) fail("wheelbase", "must be positive");
  if (!(steer_max > 0 && steer_max < 1.5)) fail("steer_max", "must be in (0, 1.5)");
  if (!(accel_max > 0)) fail("accel_max", "must be positive");
  if (smoothing_window < 1) fail("smoothing_window", "must be at least 1");
  if (!(std::isfinite(exp_clamp) && exp_clamp > 0)) fail("exp_clamp", "must be positive and finite");
  for (double s : sigma)
    if (!(std::isfinite(s) && s >= 0)) fail("sigma", "standard deviations must be finite and non-negative");
  for (const auto* weights : {&Q, &Qf})
    for (double q : *weights)
      if (!(std::isfinite(q) && q >= 0)) fail(weights == &Q ? "Q" : "Qf", "weights must be finite and non-negative");
  for (double r : R)
    if (!(std::isfinite(r) && r >= 0)) fail("R", "weights must be finite and non-negative");
  for (double g : gamma_over_var)
    if (!std::isfinite(g)) fail("gamma_over_var", "must be finite (gamma divided by a zero variance?)");
  // Every format must be representable before any arithmetic (max_value of a 64-bit format
  // would shift past the sign bit); too many fraction bits from a knob show up here.
  const std::pair<const char*, Format> formats[] = {
      {"fmt.pos", fmt.pos},         {"fmt.yaw", fmt.yaw},       {"fmt.vel", fmt.vel},
      {"fmt.control", fmt.control}, {"fmt.noise", fmt.noise},   {"fmt.unit", fmt.unit},
      {"fmt.radius", fmt.radius},   {"fmt.cost", fmt.cost},     {"fmt.weight", fmt.weight},
      {"fmt.weight_sum", fmt.weight_sum}, {"fmt.update", fmt.update}};
  for (const auto& [name, f] : formats)
    if (f.w < 1 || f.w > 63)
      fail(name, "format " + f.str() + " has a width outside 1..63 (too many fraction bits?)");
  if (fmt.cordic_iterations < 0 || fmt.ln_iterations < 0 || fmt.exp_iterations < 0)
    fail("fmt", "iteration counts must be non-negative");
  if (fmt.weight_sum.f != fmt.weight.f) fail("fmt.weight_sum", "needs the weight's fraction bits (exact sums)");
  // The stage-4 sums must be exact (no saturation): K weights of at most 1, and K products
  // e * w with |w| <= sigma * R_max, R_max = sqrt(-2 ln 2^-24) = 5.77 (vectors/NOISE.md).
  const double w_max = 5.77 * (sigma[0] > sigma[1] ? sigma[0] : sigma[1]);
  if (static_cast<double>(K) > fmt.weight_sum.max_value())
    fail("K", std::to_string(K) + " trajectories overflow the weight-sum format " + fmt.weight_sum.str());
  if (static_cast<double>(K) * w_max > fmt.update.max_value())
    fail("K", std::to_string(K) + " trajectories can overflow the update-sum format " + fmt.update.str());
}

KernelInput quantise_input(const KernelParams& kp, const std::array<double, 4>& x0, const std::vector<double>& u,
                           const std::vector<double>& xref, uint32_t seed, uint32_t step) {
  const KernelFormats& f = kp.fmt;
  if (u.size() != static_cast<std::size_t>(2 * kp.N))
    throw std::invalid_argument("kernel input 'u' has " + std::to_string(u.size()) + " values, expected " +
                                std::to_string(2 * kp.N));
  if (xref.size() != static_cast<std::size_t>(4 * kp.N))
    throw std::invalid_argument("kernel input 'xref' has " + std::to_string(xref.size()) + " values, expected " +
                                std::to_string(4 * kp.N));
  KernelInput in;
  in.x0 = {quantise(x0[0], f.pos, "x0.x"), quantise(x0[1], f.pos, "x0.y"), quantise_yaw(x0[2], f.yaw, "x0.yaw"),
           quantise(x0[3], f.vel, "x0.v")};
  for (double v : u) in.u.push_back(quantise(v, f.control, "u"));
  for (int t = 0; t < kp.N; ++t) {
    in.xref.push_back(quantise(xref[4 * t], f.pos, "xref.x"));
    in.xref.push_back(quantise(xref[4 * t + 1], f.pos, "xref.y"));
    in.xref.push_back(quantise_yaw(xref[4 * t + 2], f.yaw, "xref.yaw"));
    in.xref.push_back(quantise(xref[4 * t + 3], f.vel, "xref.v"));
  }
  in.seed = seed;
  in.step = step;
  return in;
}

std::vector<std::array<double, 4>> trajectory_path_fixed(const KernelParams& kp, const KernelInput& in, int k) {
  kp.validate();
  if (k < 0 || k >= kp.K) throw std::invalid_argument("trajectory_path_fixed: k out of range");
  const std::size_t n = static_cast<std::size_t>(k + 1) * static_cast<std::size_t>(kp.N);
  std::vector<Fixed> w_steer(n), w_accel(n);
  std::vector<LaneState<Fixed>> path;
  rollout_trajectory<Fixed, Fixed>(kp, in, step_operands<Fixed>(kp, in), k, w_steer.data(), w_accel.data(), &path);
  auto value = [](const Fixed& v) { return std::ldexp(static_cast<double>(v.raw), -v.fmt.f); };
  std::vector<std::array<double, 4>> r;
  for (const LaneState<Fixed>& s : path) r.push_back({value(s.x), value(s.y), value(s.yaw) * kTwoPiD, value(s.v)});
  return r;
}

KernelOutput run_kernel_fixed(const KernelParams& kp, const KernelInput& in) {
  kp.validate();
  KernelOutput out;
  set_saturation_counters(&out.saturation);
  KernelResult<Fixed> r;
  try {
    r = run<Fixed, Fixed>(kp, in);
  } catch (...) {
    set_saturation_counters(nullptr);
    throw;
  }
  set_saturation_counters(nullptr);
  for (const Fixed& v : r.u_next) out.u_next.push_back(raw_of(v));
  out.u0 = {raw_of(r.u0[0]), raw_of(r.u0[1])};
  out.j_min = raw_of(r.j_min);
  out.k_min = r.k_min;
  for (const Fixed& v : r.acc) out.acc.push_back(raw_of(v));
  out.exp_clamped = r.exp_clamped;
  out.weight_sum = raw_of(r.weight_sum);
  out.health = raw_of(r.health);
  return out;
}

KernelOutputDouble run_kernel_double(const KernelParams& kp, const KernelInput& in) {
  kp.validate();
  const KernelResult<double> r = run<double, uint32_t>(kp, in);
  KernelOutputDouble out;
  out.u_next = r.u_next;
  out.u0 = {r.u0[0], r.u0[1]};
  out.j_min = r.j_min;
  out.weight_sum = r.weight_sum;
  out.health = r.health;
  return out;
}

std::vector<double> KernelOutput::u_next_value(const KernelParams& kp) const {
  std::vector<double> v;
  for (int64_t r : u_next) v.push_back(std::ldexp(static_cast<double>(r), -kp.fmt.control.f));
  return v;
}
std::array<double, 2> KernelOutput::u0_value(const KernelParams& kp) const {
  return {std::ldexp(static_cast<double>(u0[0]), -kp.fmt.control.f),
          std::ldexp(static_cast<double>(u0[1]), -kp.fmt.control.f)};
}
double KernelOutput::j_min_value(const KernelParams& kp) const {
  return std::ldexp(static_cast<double>(j_min), -kp.fmt.cost.f);
}
double KernelOutput::weight_sum_value(const KernelParams& kp) const {
  return std::ldexp(static_cast<double>(weight_sum), -kp.fmt.weight_sum.f);
}
double KernelOutput::health_value(const KernelParams& kp) const {
  return std::ldexp(static_cast<double>(health), -health_format(kp.fmt).f);
}

}  // namespace mppi::hls
