// Bicycle steps against hand-computed values, the cost terms, the angle wrapping.
#include <gtest/gtest.h>

#include <cmath>

#include "golden/dynamics.hpp"

using namespace mppi;

TEST(Dynamics, StraightLineStep) {
  const Params p = profile("paper");
  const State x = bicycle_step(State(1.0, 2.0, 0.0, 5.0), Control(0.0, 1.0), p);
  EXPECT_DOUBLE_EQ(x[0], 1.0 + 5.0 * 0.04);
  EXPECT_DOUBLE_EQ(x[1], 2.0);
  EXPECT_DOUBLE_EQ(x[2], 0.0);
  EXPECT_DOUBLE_EQ(x[3], 5.0 + 1.0 * 0.04);
}

TEST(Dynamics, TurningStepHandComputed) {
  const Params p = profile("paper");
  // yaw = pi/2, v = 4, steer = 0.3, accel = -2: x += 4 cos(pi/2) dt ~ 0, y += 4 dt = 0.16,
  // yaw += 4/2.5 tan(0.3) dt = 1.6 * 0.30933624960962325 * 0.04, v += -0.08.
  const State x = bicycle_step(State(0.0, 0.0, kPi / 2, 4.0), Control(0.3, -2.0), p);
  EXPECT_NEAR(x[0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(x[1], 0.16);
  EXPECT_NEAR(x[2], kPi / 2 + 1.6 * 0.30933624960962325 * 0.04, 1e-15);
  EXPECT_DOUBLE_EQ(x[3], 3.92);
}

TEST(Dynamics, ClampControl) {
  const Params p = profile("paper");
  const Control c = clamp_control(Control(1.0, -5.0), p);
  EXPECT_DOUBLE_EQ(c[0], 0.523);
  EXPECT_DOUBLE_EQ(c[1], -2.0);
  const Control d = clamp_control(Control(-0.1, 0.5), p);
  EXPECT_DOUBLE_EQ(d[0], -0.1);
  EXPECT_DOUBLE_EQ(d[1], 0.5);
}

TEST(Dynamics, WrapPiHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), kPi);  // (-pi, pi]: -pi maps to +pi
  EXPECT_NEAR(wrap_pi(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_pi(-3 * kPi / 2), kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_pi(0.1 - kTwoPi * 3), 0.1, 1e-14);
  EXPECT_NEAR(wrap_2pi(-0.1), kTwoPi - 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(wrap_2pi(kTwoPi), 0.0);
  for (double a = -20; a < 20; a += 0.01) {
    const double w = wrap_pi(a);
    ASSERT_GT(w, -kPi);
    ASSERT_LE(w, kPi);
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-12);
    const double z = wrap_2pi(a);
    ASSERT_GE(z, 0.0);
    ASSERT_LT(z, kTwoPi);
  }
}

TEST(Dynamics, TrackingCostWrapsYaw) {
  const std::array<double, 4> w{50, 50, 1, 20};
  // dx = 1, dy = -2, dyaw = 2pi - 0.1 -> -0.1 after wrapping, dv = 0.5.
  const double c = tracking_cost(1.0, -2.0, kTwoPi - 0.05, 5.5, Eigen::Vector4d(0, 0, 0.05, 5.0), w);
  EXPECT_NEAR(c, 50 * 1 + 50 * 4 + 1 * 0.01 + 20 * 0.25, 1e-12);
}

TEST(Dynamics, ControlCostBothForms) {
  Params p = profile("paper");
  // gamma = 100 * 0.02 = 2; gamma (u_s v_s / 0.075 + u_a v_a / 2).
  EXPECT_NEAR(control_cost(0.1, 1.0, 0.2, -0.5, p), 2.0 * (0.02 / 0.075 - 0.5 / 2.0), 1e-12);
  p.control_cost = ControlCost::kPaperR;
  p.R = {1.0, 0.1};
  EXPECT_NEAR(control_cost(0.1, 1.0, 0.2, -0.5, p), 0.04 + 0.1 * 0.25, 1e-12);
}

TEST(Dynamics, TerminalWeightsOnLastStep) {
  Params p = profile("ci");
  p.Qf = {1, 2, 3, 4};
  EXPECT_EQ(tracking_weights(p.N - 1, p)[1], 2.0);
  EXPECT_EQ(tracking_weights(0, p)[1], 50.0);
}
