// Stages 2 and 3 of the accelerator: one trajectory-step of the bicycle rollout and its stage
// cost, the body a rollout lane retires every cycle. Templated on the number type T.
#pragma once

#include <array>

#include "hls/kernel_params.hpp"
#include "hls/math_functions.hpp"
#include "hls/modular.hpp"

namespace mppi::hls {


// What a lane carries per trajectory: the state (yaw in turns) and the running cost.
template <class T>
struct LaneState {
  T x, y, yaw, v, cost;
};

// Step-dependent operands, shared by every trajectory at horizon step t.
template <class T>
struct StepOperands {
  std::array<T, 2> u;    // nominal control u_t
  std::array<T, 4> ref;  // reference (x, y, yaw in turns, v)
  std::array<T, 4> q;    // tracking weights (Q, or Qf at the last step); q[2] already in 1/turn^2
};

// Yaw is kept in turns in a signed format with no integer bits, [-1/2, 1/2): the modular
// arithmetic of that format does the wrapping golden/ does with remainder(). Golden wraps the
// difference to (-pi, pi], this to [-pi, pi): only the two ends differ, and their squares agree.
template <class T>
T turns_difference(const T& a, const T& b, Format yaw_fmt) {
  return wrap(sub(a, b, yaw_fmt, kT, kWrap), yaw_fmt);
}

template <class T>
void rollout_step(const KernelParams& kp, const StepOperands<T>& op, const T& w_steer, const T& w_accel,
                  LaneState<T>& s) {
  const KernelFormats& f = kp.fmt;
  // Sampled control, clamped to the limits before the dynamics.
  const T vs = clamp(add(op.u[0], w_steer, f.control), num<T>(-kp.steer_max, f.control),
                     num<T>(kp.steer_max, f.control));
  const T va = clamp(add(op.u[1], w_accel, f.control), num<T>(-kp.accel_max, f.control),
                     num<T>(kp.accel_max, f.control));
  // sin/cos of yaw (already in turns) and of the steering angle (radians -> turns).
  T sy, cy, ss, cs;
  cordic_sincos(s.yaw, f.cordic_iterations, f.unit, sy, cy);
  cordic_sincos(mul(vs, num<T>(1.0 / kTwoPiD, f.unit), f.yaw), f.cordic_iterations, f.unit, ss, cs);
  const T tan_steer = divide(ss, cs, f.unit, f.unit);  // |steer| <= 0.523: cos >= 0.866, |tan| <= 0.58

  // Forward Euler, new values from old. v * dt first: one constant multiply shared by x and y.
  const T vdt = mul(s.v, num<T>(kp.dt, f.vel), f.vel);
  const T x = add(s.x, mul(vdt, cy, f.pos), f.pos);
  const T y = add(s.y, mul(vdt, sy, f.pos), f.pos);
  const T yaw_rate = mul(vdt, num<T>(1.0 / (kp.wheelbase * kTwoPiD), f.unit), f.unit);  // turns per unit tan
  const T yaw = wrap(add(s.yaw, mul(yaw_rate, tan_steer, f.yaw), f.yaw, kT, kWrap), f.yaw);
  const T v = add(s.v, mul(va, num<T>(kp.dt, f.vel), f.vel), f.vel);

  // Stage cost on the new state against this step's reference point.
  const T dx = sub(x, op.ref[0], f.pos);
  const T dy = sub(y, op.ref[1], f.pos);
  const T dyaw = turns_difference(yaw, op.ref[2], f.yaw);
  const T dv = sub(v, op.ref[3], f.vel);
  const Format c = f.cost;
  T stage = mul(op.q[0], mul(dx, dx, c), c);
  stage = add(stage, mul(op.q[1], mul(dy, dy, c), c), c);
  stage = add(stage, mul(op.q[2], mul(dyaw, dyaw, c), c), c);
  stage = add(stage, mul(op.q[3], mul(dv, dv, c), c), c);
  T control;
  if (kp.control_cost_gamma) {  // a configuration choice, fixed at generation time
    control = add(mul(mul(op.u[0], vs, c), num<T>(kp.gamma_over_var[0], c), c),
                  mul(mul(op.u[1], va, c), num<T>(kp.gamma_over_var[1], c), c), c);
  } else {
    control = add(mul(mul(vs, vs, c), num<T>(kp.R[0], c), c), mul(mul(va, va, c), num<T>(kp.R[1], c), c), c);
  }
  s.cost = add(s.cost, add(stage, control, c), c);
  s.x = x;
  s.y = y;
  s.yaw = yaw;
  s.v = v;
}

}  // namespace mppi::hls
