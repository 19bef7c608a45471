#include "apps/csim/csim_controller.hpp"

#include <stdexcept>

namespace mppi {

hls::KernelParams kernel_params(const Params& p, int lanes, const hls::KernelFormats& fmt) {
  if (p.iterations != 1)
    throw std::invalid_argument("parameter 'iterations': the fixed-point kernel runs one iteration per step");
  if (p.smoothing == Smoothing::kSavitzkyGolay)
    throw std::invalid_argument("parameter 'smoothing': the fixed-point kernel implements ma and none, not sg");
  hls::KernelParams k;
  k.K = p.K;
  k.N = p.N;
  k.P = lanes;
  k.dt = p.dt;
  k.wheelbase = p.wheelbase;
  k.steer_max = p.steer_max;
  k.accel_max = p.accel_max;
  k.lambda = p.lambda;
  k.exp_clamp = p.exp_clamp;
  k.sigma = {p.sigma(0), p.sigma(1)};
  k.Q = p.Q;
  k.Qf = p.Qf;
  k.control_cost_gamma = p.control_cost == ControlCost::kReferenceGamma;
  if (k.control_cost_gamma) k.gamma_over_var = {p.gamma() / p.sigma_var[0], p.gamma() / p.sigma_var[1]};
  k.R = p.R;
  k.smoothing = p.smoothing == Smoothing::kNone ? hls::KernelSmoothing::kNone : hls::KernelSmoothing::kMovingAverage;
  k.smoothing_window = p.smoothing_window;
  k.fmt = fmt;
  k.validate();
  return k;
}

hls::KernelInput kernel_input(const hls::KernelParams& kp, const StepInput& in) {
  std::vector<double> u, xref;
  for (int t = 0; t < in.u.rows(); ++t) {
    u.push_back(in.u(t, 0));
    u.push_back(in.u(t, 1));
  }
  for (int t = 0; t < in.xref.rows(); ++t)
    for (int j = 0; j < 4; ++j) xref.push_back(in.xref(t, j));
  return hls::quantise_input(kp, {in.x0[0], in.x0[1], in.x0[2], in.x0[3]}, u, xref, in.seed, in.step);
}

CsimController::CsimController(const Params& p, int lanes, Arithmetic arithmetic, const hls::KernelFormats& fmt)
    : kp_(kernel_params(p, lanes, fmt)), arithmetic_(arithmetic) {}

Counters CsimController::counters() const {
  Counters c;
  for (int i = 0; i < static_cast<int>(hls::SignalClass::kCount); ++i)
    c.push_back({std::string("saturation.") + hls::to_string(static_cast<hls::SignalClass>(i)), total_.count[i]});
  return c;
}

StepOutput CsimController::solve(const StepInput& in) {
  const hls::KernelInput kin = kernel_input(kp_, in);
  StepOutput out;
  out.u_next.resize(kp_.N, 2);
  if (arithmetic_ == Arithmetic::kFixed) {
    last_ = hls::run_kernel_fixed(kp_, kin);
    for (int i = 0; i < static_cast<int>(hls::SignalClass::kCount); ++i) total_.count[i] += last_.saturation.count[i];
    const auto u = last_.u_next_value(kp_);
    for (int t = 0; t < kp_.N; ++t) out.u_next.row(t) << u[2 * t], u[2 * t + 1];
    const auto u0 = last_.u0_value(kp_);
    out.u0 << u0[0], u0[1];
    out.j_min = last_.j_min_value(kp_);
    out.weight_sum = last_.weight_sum_value(kp_);
    out.health = last_.health_value(kp_);
  } else {
    const hls::KernelOutputDouble d = hls::run_kernel_double(kp_, kin);
    for (int t = 0; t < kp_.N; ++t) out.u_next.row(t) << d.u_next[2 * t], d.u_next[2 * t + 1];
    out.u0 << d.u0[0], d.u0[1];
    out.j_min = d.j_min;
    out.weight_sum = d.weight_sum;
    out.health = d.health;
  }
  return out;
}

}  // namespace mppi
