// Kinematic bicycle, forward Euler (REFERENCE.md section 2), and the tracking cost terms.
#pragma once

#include <cmath>

#include "golden/params.hpp"
#include "golden/types.hpp"

namespace mppi {

inline double clamp_abs(double v, double limit) { return v < -limit ? -limit : (v > limit ? limit : v); }

inline Control clamp_control(const Control& u, const Params& p) {
  return {clamp_abs(u[0], p.steer_max), clamp_abs(u[1], p.accel_max)};
}

// Angle difference wrapped to (-pi, pi].
inline double wrap_pi(double a) {
  double r = std::remainder(a, kTwoPi);  // [-pi, pi]
  if (r <= -kPi) r += kTwoPi;
  return r;
}

// Angle wrapped to [0, 2pi).
inline double wrap_2pi(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi) r = 0.0;  // fmod of a tiny negative can round up to 2pi
  return r;
}

// One Euler step on scalars, the single definition both solver paths use. `steer` and
// `accel` must already be clamped. Yaw is not wrapped here: costs wrap the difference, and the
// plant wraps its own state.
inline void bicycle_update(double& x, double& y, double& yaw, double& v, double steer, double accel,
                           const Params& p) {
  const double nx = x + v * std::cos(yaw) * p.dt;
  const double ny = y + v * std::sin(yaw) * p.dt;
  const double nyaw = yaw + (v / p.wheelbase) * std::tan(steer) * p.dt;
  const double nv = v + accel * p.dt;
  x = nx;
  y = ny;
  yaw = nyaw;
  v = nv;
}

inline State bicycle_step(const State& s, const Control& u, const Params& p) {
  State n = s;
  bicycle_update(n[0], n[1], n[2], n[3], u[0], u[1], p);
  return n;
}

// Quadratic tracking cost of a state against its reference with diagonal weights.
inline double tracking_cost(double x, double y, double yaw, double v, const Eigen::Vector4d& ref,
                            const std::array<double, 4>& w) {
  const double dx = x - ref[0];
  const double dy = y - ref[1];
  const double dyaw = wrap_pi(yaw - ref[2]);
  const double dv = v - ref[3];
  return w[0] * dx * dx + w[1] * dy * dy + w[2] * dyaw * dyaw + w[3] * dv * dv;
}

// Control term of one step: nominal u, sampled (clamped) control v.
inline double control_cost(double u_steer, double u_accel, double v_steer, double v_accel, const Params& p) {
  if (p.control_cost == ControlCost::kPaperR) return p.R[0] * v_steer * v_steer + p.R[1] * v_accel * v_accel;
  return p.gamma() * (u_steer * v_steer / p.sigma_var[0] + u_accel * v_accel / p.sigma_var[1]);
}

// Stage weights at horizon step t: Q for t < N-1, Qf for the terminal state x_N.
inline const std::array<double, 4>& tracking_weights(int t, const Params& p) {
  return t == p.N - 1 ? p.Qf : p.Q;
}

}  // namespace mppi
