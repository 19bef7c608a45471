// Inputs for the traced datapaths (rtl_gen/trace/datapaths.hpp) and the bit-accurate C simulation's
// outputs for them: random and edge-case vectors per datapath, shared by the IR tests
// (test_rtl_ir.cpp) and the Verilated modules' tests (test_rtl_datapaths.cpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "golden/noise.hpp"
#include "hls/noise_datapath.hpp"
#include "hls/rollout_datapath.hpp"
#include "hls/update_datapath.hpp"
#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/trace/datapaths.hpp"

namespace mppi::test_inputs {

using rtl::i128;

using Sample = std::vector<i128>;

// A datapath at one configuration: its traced graph, inputs (graph input order) and the Fixed
// simulation's outputs for them (graph output order). Edge cases come first.
struct Case {
  std::string label;
  rtl::Graph graph;
  std::vector<Sample> inputs;
  std::vector<Sample> expected;
  std::size_t edges = 0;
};

inline constexpr std::size_t kRandom = 100000;

// The kernel's parameters with the default (paper) formats.
inline hls::KernelParams paper() {
  hls::KernelParams kp;
  kp.fmt = hls::make_formats({});
  kp.validate();
  return kp;
}

// ---- Input generation -------------------------------------------------------------------------

struct Gen {
  std::mt19937_64 rng{20240607};
  i128 raw(double v, hls::Format f) { return hls::from_double(v, f).raw; }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  i128 uniform_raw(hls::Format f) {
    return std::uniform_int_distribution<int64_t>(static_cast<int64_t>(rtl::min_raw(f)),
                                                   static_cast<int64_t>(rtl::max_raw(f)))(rng);
  }
  // The format's ends, zero and their neighbours, or anything in range.
  i128 extreme(hls::Format f) {
    const i128 lo = rtl::min_raw(f), hi = rtl::max_raw(f);
    const i128 pick[] = {lo, lo + 1, hi, hi - 1, 0, 1, f.is_signed ? -1 : 2};
    const auto i = std::uniform_int_distribution<int>(0, 9)(rng);
    return i < 7 ? std::clamp(pick[i], lo, hi) : uniform_raw(f);  // clamped: a 1-bit format has no 2
  }
  uint32_t word() { return static_cast<uint32_t>(rng()); }
};

inline std::vector<hls::Format> input_formats(const rtl::Graph& g) {
  std::vector<hls::Format> f;
  for (int id : g.inputs()) f.push_back(g.node(id).fmt);
  return f;
}

// ---- The four datapaths -----------------------------------------------------------------------

inline Case noise_case(const std::string& label, const hls::KernelParams& kp) {
  Case c{"noise " + label, rtl::trace_noise(kp), {}, {}, 0};
  Gen gen;
  std::vector<uint32_t> states = {0u, 1u, 0xFFFFFFFFu, 0x80000000u, 0x7FFFFFFFu};
  // First word a: u1 = (a >> 8) + 1 at its ends; second word b: u2 = b >> 8 at the octant folds.
  for (uint32_t top : {0u, 1u, 2u, 0x7FFFFFu, 0x800000u, 0xFFFFFEu, 0xFFFFFFu}) {
    for (uint32_t low : {0u, 0xFFu, 0x5Au}) states.push_back(noise::xorshift32_inverse((top << 8) | low));
  }
  for (uint32_t k = 0; k <= 8; ++k) {
    for (int d : {-1, 0, 1}) {
      const uint32_t u2 = (k << 21) + static_cast<uint32_t>(d);
      if (u2 <= 0xFFFFFFu) states.push_back(noise::xorshift32_inverse(noise::xorshift32_inverse((u2 << 8) | 0x33u)));
    }
  }
  c.edges = states.size();
  while (states.size() < c.edges + kRandom) states.push_back(gen.word());
  for (uint32_t s : states) {
    hls::Fixed st{static_cast<int64_t>(s), hls::kWord}, ws, wa;
    hls::noise_pair(st, kp, ws, wa);
    c.inputs.push_back({s});
    c.expected.push_back({st.raw, ws.raw, wa.raw});
  }
  return c;
}

inline Case rollout_case(const std::string& label, const hls::KernelParams& kp) {
  Case c{"rollout " + label, rtl::trace_rollout(kp), {}, {}, 0};
  const hls::KernelFormats& f = kp.fmt;
  const std::vector<hls::Format> fmts = input_formats(c.graph);
  Gen gen;
  // Edge cases: every input at or near its format's ends (or anywhere in range), then yaw at
  // the fold points of the CORDIC (k/8 turn and one LSB either side).
  for (int i = 0; i < 20000; ++i) {
    Sample s;
    for (const hls::Format& fm : fmts) s.push_back(gen.extreme(fm));
    c.inputs.push_back(s);
  }
  for (int k = -4; k <= 4; ++k) {
    for (int d : {-1, 0, 1}) {
      Sample s;
      for (const hls::Format& fm : fmts) s.push_back(gen.uniform_raw(fm));
      const i128 yaw = (i128{k} << (f.yaw.f - 3)) + d;
      if (rtl::fits(yaw, f.yaw)) s[2] = yaw;
      c.inputs.push_back(s);
    }
  }
  c.edges = c.inputs.size();
  // Realistic: positions within +-100 m, any yaw, v in [-1, 10], controls within their limits,
  // references near the car, the kernel's weights or random ones, noise within +-8.
  const double yaw_weight = hls::step_weights(kp, 0)[2];  // the kernel's, 1/turn^2
  for (std::size_t i = 0; i < kRandom; ++i) {
    const double x = gen.uniform(-100, 100), y = gen.uniform(-100, 100);
    const bool kernel_q = gen.uniform(0, 1) < 0.5;
    c.inputs.push_back({gen.raw(x, f.pos), gen.raw(y, f.pos), gen.uniform_raw(f.yaw), gen.raw(gen.uniform(-1, 10), f.vel),
                        gen.raw(gen.uniform(0, 2e5), f.cost), gen.raw(gen.uniform(-kp.steer_max, kp.steer_max), f.control),
                        gen.raw(gen.uniform(-kp.accel_max, kp.accel_max), f.control),
                        gen.raw(x + gen.uniform(-10, 10), f.pos), gen.raw(y + gen.uniform(-10, 10), f.pos),
                        gen.uniform_raw(f.yaw), gen.raw(gen.uniform(0, 10), f.vel),
                        gen.raw(kernel_q ? kp.Q[0] : gen.uniform(0, 100), f.cost),
                        gen.raw(kernel_q ? kp.Q[1] : gen.uniform(0, 100), f.cost),
                        gen.raw(kernel_q ? yaw_weight : gen.uniform(0, 100), f.cost),
                        gen.raw(kernel_q ? kp.Q[3] : gen.uniform(0, 100), f.cost), gen.raw(gen.uniform(-8, 8), f.noise),
                        gen.raw(gen.uniform(-8, 8), f.noise)});
  }
  for (const Sample& in : c.inputs) {
    std::vector<hls::Fixed> v;
    for (std::size_t i = 0; i < in.size(); ++i) v.push_back(hls::Fixed{static_cast<int64_t>(in[i]), fmts[i]});
    hls::LaneState<hls::Fixed> s{v[0], v[1], v[2], v[3], v[4]};
    hls::StepOperands<hls::Fixed> op;
    op.u = {v[5], v[6]};
    op.ref = {v[7], v[8], v[9], v[10]};
    op.q = {v[11], v[12], v[13], v[14]};
    hls::rollout_step(kp, op, v[15], v[16], s);
    c.expected.push_back({s.x.raw, s.y.raw, s.yaw.raw, s.v.raw, s.cost.raw});
  }
  return c;
}

inline Case weight_case(const std::string& label, const hls::KernelParams& kp) {
  Case c{"weight " + label, rtl::trace_weight(kp), {}, {}, 0};
  const hls::Format cf = kp.fmt.cost;
  Gen gen;
  for (int i = 0; i < 5000; ++i) c.inputs.push_back({gen.extreme(cf), gen.extreme(cf)});
  for (int i = 0; i < 5000; ++i) {  // J - Jmin from 0 to a few LSBs, and around the exp clamp
    const i128 jmin = gen.raw(gen.uniform(0, 1e5), cf);
    const double around = i % 2 == 0 ? 0.0 : kp.exp_clamp * kp.lambda;
    const i128 d = gen.raw(around, cf) + std::uniform_int_distribution<int>(-8, 8)(gen.rng);
    c.inputs.push_back({jmin + (d < 0 && around == 0.0 ? -d : d), jmin});
  }
  c.edges = c.inputs.size();
  for (std::size_t i = 0; i < kRandom; ++i) {
    const double jmin = gen.uniform(0, 1e5);
    c.inputs.push_back({gen.raw(jmin + gen.uniform(0, 3000), cf), gen.raw(jmin, cf)});
  }
  for (const Sample& in : c.inputs) {
    const hls::Fixed e =
        hls::trajectory_weight(kp, hls::Fixed{static_cast<int64_t>(in[0]), cf}, hls::Fixed{static_cast<int64_t>(in[1]), cf});
    c.expected.push_back({e.raw});
  }
  return c;
}

inline Case seed_case(const std::string& label, const hls::KernelParams& kp) {
  Case c{"seed " + label, rtl::trace_seed(kp), {}, {}, 0};
  Gen gen;
  const uint32_t ends[] = {0u, 1u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFEu, 0xFFFFFFFFu};
  for (uint32_t a : ends)
    for (uint32_t b : ends)
      for (uint32_t k : ends) c.inputs.push_back({a, b, k});
  // Seeds whose mixed word b is zero, where the datapath substitutes a constant.
  for (uint32_t i = 0; i < 64; ++i) {
    const uint32_t step = gen.word() % 1000, k = i * 37u;
    const uint32_t seed = noise::seed_for_zero_state(step, k);
    c.inputs.push_back({seed, step, k});
  }
  c.edges = c.inputs.size();
  for (std::size_t i = 0; i < kRandom; ++i) c.inputs.push_back({gen.word(), gen.word() % 4096, gen.word() % 8192});
  std::size_t zero_hits = 0;
  for (const Sample& in : c.inputs) {
    auto w = [](i128 v) { return hls::Fixed{static_cast<int64_t>(v), hls::kWord}; };
    const hls::Fixed s = hls::trajectory_state(w(in[0]), w(in[1]), w(in[2]));
    zero_hits += s.raw == noise::kZeroSeedReplacement;
    c.expected.push_back({s.raw});
  }
  EXPECT_GE(zero_hits, 64u) << "the b == 0 edge cases were not reached";
  return c;
}

}  // namespace mppi::test_inputs
