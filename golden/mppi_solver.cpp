#include "golden/mppi_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "golden/dynamics.hpp"
#include "golden/filters.hpp"
#include "golden/noise.hpp"

namespace mppi {
namespace {

// Trajectories per SoA block: the state of a block lives in small arrays the compiler can keep
// in cache while the horizon loop runs over them.
constexpr int kBlock = 64;

bool all_finite(const auto& m) { return m.allFinite(); }

}  // namespace

void check_step_input(const StepInput& in, const Params& p) {
  if (in.u.rows() != p.N || in.u.cols() != 2)
    throw std::invalid_argument("control sequence u has " + std::to_string(in.u.rows()) + " rows, profile N is " +
                                std::to_string(p.N));
  if (in.xref.rows() != p.N || in.xref.cols() != 4)
    throw std::invalid_argument("reference xref has " + std::to_string(in.xref.rows()) + " rows, profile N is " +
                                std::to_string(p.N));
  if (!all_finite(in.x0)) throw std::invalid_argument("x0 is not finite");
  if (!all_finite(in.u)) throw std::invalid_argument("u has a non-finite value");
  if (!all_finite(in.xref)) throw std::invalid_argument("xref has a non-finite value");
}

MppiSolver::MppiSolver(const Params& p, Path path) : p_(p), path_(path) {
  p_.validate();
  const std::size_t kn = static_cast<std::size_t>(p_.K) * static_cast<std::size_t>(p_.N);
  w_steer_.resize(kn);
  w_accel_.resize(kn);
  cost_.resize(static_cast<std::size_t>(p_.K));
  weight_.resize(static_cast<std::size_t>(p_.K));
}

void MppiSolver::sample_noise(uint32_t seed, uint32_t noise_step) {
  const int K = p_.K;
  const double s0 = p_.sigma(0), s1 = p_.sigma(1);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < K; ++k) {
    uint32_t s = noise::trajectory_state(seed, noise_step, static_cast<uint32_t>(k));
    for (int t = 0; t < p_.N; ++t) {
      const noise::NormalPair g = noise::box_muller(noise::next_uniform_pair(s));
      const std::size_t i = static_cast<std::size_t>(t) * static_cast<std::size_t>(K) + static_cast<std::size_t>(k);
      w_steer_[i] = s0 * g.steer;
      w_accel_[i] = s1 * g.accel;
    }
  }
}

void MppiSolver::rollout_soa(const StepInput& in, const ControlSeq& u) {
  const int K = p_.K, N = p_.N;
#pragma omp parallel for schedule(static)
  for (int b = 0; b < K; b += kBlock) {
    const int n = std::min(kBlock, K - b);
    std::array<double, kBlock> x, y, yaw, v, J;
    for (int j = 0; j < n; ++j) {
      x[j] = in.x0[0];
      y[j] = in.x0[1];
      yaw[j] = in.x0[2];
      v[j] = in.x0[3];
      J[j] = 0.0;
    }
    for (int t = 0; t < N; ++t) {
      const double us = u(t, 0), ua = u(t, 1);
      const Eigen::Vector4d ref = in.xref.row(t).transpose();
      const auto& q = tracking_weights(t, p_);
      const double* ws = &w_steer_[static_cast<std::size_t>(t) * K + b];
      const double* wa = &w_accel_[static_cast<std::size_t>(t) * K + b];
      for (int j = 0; j < n; ++j) {
        const double vs = clamp_abs(us + ws[j], p_.steer_max);
        const double va = clamp_abs(ua + wa[j], p_.accel_max);
        bicycle_update(x[j], y[j], yaw[j], v[j], vs, va, p_);
        J[j] += tracking_cost(x[j], y[j], yaw[j], v[j], ref, q) + control_cost(us, ua, vs, va, p_);
      }
    }
    for (int j = 0; j < n; ++j) cost_[static_cast<std::size_t>(b + j)] = J[j];
  }
}

void MppiSolver::rollout_scalar(const StepInput& in, const ControlSeq& u, uint32_t noise_step) {
  const int K = p_.K, N = p_.N;
  const double s0 = p_.sigma(0), s1 = p_.sigma(1);
  for (int k = 0; k < K; ++k) {
    uint32_t s = noise::trajectory_state(in.seed, noise_step, static_cast<uint32_t>(k));
    double x = in.x0[0], y = in.x0[1], yaw = in.x0[2], v = in.x0[3], J = 0.0;
    for (int t = 0; t < N; ++t) {
      const noise::NormalPair g = noise::box_muller(noise::next_uniform_pair(s));
      const double ws = s0 * g.steer, wa = s1 * g.accel;
      const std::size_t i = static_cast<std::size_t>(t) * K + k;
      w_steer_[i] = ws;
      w_accel_[i] = wa;
      const double us = u(t, 0), ua = u(t, 1);
      const double vs = clamp_abs(us + ws, p_.steer_max);
      const double va = clamp_abs(ua + wa, p_.accel_max);
      bicycle_update(x, y, yaw, v, vs, va, p_);
      const Eigen::Vector4d ref = in.xref.row(t).transpose();
      J += tracking_cost(x, y, yaw, v, ref, tracking_weights(t, p_)) + control_cost(us, ua, vs, va, p_);
    }
    cost_[static_cast<std::size_t>(k)] = J;
  }
}

ControlSeq MppiSolver::weighted_update(double& j_min, double& weight_sum) {
  const int K = p_.K, N = p_.N;
  j_min = *std::min_element(cost_.begin(), cost_.end());
  // Serial, in k order: the reductions are deterministic whatever the thread count.
  weight_sum = 0.0;
  for (int k = 0; k < K; ++k) {
    const double e = std::clamp(-(cost_[k] - j_min) / p_.lambda, -p_.exp_clamp, p_.exp_clamp);
    weight_[k] = std::exp(e);
    weight_sum += weight_[k];
  }
  // weight_sum >= 1 (the best trajectory has weight exp(0)), so the division is safe.
  const double inv = 1.0 / weight_sum;
  ControlSeq du(N, 2);
  for (int t = 0; t < N; ++t) {
    const double* ws = &w_steer_[static_cast<std::size_t>(t) * K];
    const double* wa = &w_accel_[static_cast<std::size_t>(t) * K];
    double ss = 0.0, sa = 0.0;
    for (int k = 0; k < K; ++k) {
      const double a = weight_[k] * inv;
      ss += a * ws[k];
      sa += a * wa[k];
    }
    du(t, 0) = ss;
    du(t, 1) = sa;
  }
  return du;
}

StepOutput MppiSolver::solve(const StepInput& in) {
  check_step_input(in, p_);
  ControlSeq u = in.u;
  StepOutput out;
  for (int it = 0; it < p_.iterations; ++it) {
    const uint32_t noise_step = in.step * static_cast<uint32_t>(p_.iterations) + static_cast<uint32_t>(it);
    if (path_ == Path::kSoaOpenMp) {
      sample_noise(in.seed, noise_step);
      rollout_soa(in, u);
    } else {
      rollout_scalar(in, u, noise_step);
    }
    const ControlSeq du = smooth(weighted_update(out.j_min, out.weight_sum), p_);
    // The whole sequence is kept within the limits (the reference clamps only u_0): a feasible
    // nominal keeps the fixed-point control format bounded.
    for (int t = 0; t < p_.N; ++t) {
      u(t, 0) = clamp_abs(u(t, 0) + du(t, 0), p_.steer_max);
      u(t, 1) = clamp_abs(u(t, 1) + du(t, 1), p_.accel_max);
    }
  }
  out.u0 = u.row(0).transpose();
  out.u_next.resize(p_.N, 2);
  for (int t = 0; t + 1 < p_.N; ++t) out.u_next.row(t) = u.row(t + 1);
  out.u_next.row(p_.N - 1) = u.row(p_.N - 1);
  out.health = out.weight_sum / p_.K;
  return out;
}

}  // namespace mppi
