// rtl_gen's scheduler, its checker and the delay model: the four datapaths schedule validly at
// 5 ns and 3 ns (after splitting the multiplies too slow for 3 ns, which must stay bit-exact),
// latency grows as the period shrinks, and hand-broken schedules are rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "rtl_gen/codegen/emit_datapaths.hpp"
#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/passes/split_multiplies.hpp"
#include "rtl_gen/schedule/delay_model.hpp"
#include "rtl_gen/schedule/schedule.hpp"
#include "tests/datapath_inputs.hpp"

using namespace mppi;
using rtl::i128;

namespace {

hls::KernelParams paper() {
  hls::KernelParams kp;
  kp.fmt = hls::make_formats({});
  kp.validate();
  return kp;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& line : v) s += line + "\n";
  return s;
}

// x * y, resized, times z: two multiplies in a chain, each one DSP (2.6 ns).
rtl::Graph two_multiplies() {
  rtl::Graph g;
  const hls::Format f = hls::sfix(18, 10);
  const int x = g.input("x", f), y = g.input("y", f), z = g.input("z", f);
  const int p = g.resize(g.mul(x, y), f, hls::Round::kTrunc, hls::Overflow::kWrap);
  g.output("r", g.resize(g.mul(p, z), f, hls::Round::kTrunc, hls::Overflow::kWrap));
  return g;
}

int find_op(const rtl::Graph& g, rtl::Op op, int nth = 0) {
  for (const rtl::Node& n : g.nodes())
    if (n.op == op && nth-- == 0) return n.id;
  return -1;
}

}  // namespace

TEST(RtlDelayModel, Numbers) {
  EXPECT_DOUBLE_EQ(rtl::adder_ns(32), 0.35 + 0.015 * 32);
  rtl::Graph g;
  const int a = g.input("a", hls::sfix(18, 0)), b = g.input("b", hls::sfix(27, 0));
  const int c = g.input("c", hls::sfix(40, 0)), d = g.input("d", hls::ufix(32, 0));
  const int one_dsp = g.mul(a, b);   // 17 x 26 magnitude bits: one tile
  const int wide = g.mul(c, c);      // 39 x 39: 2 x 3 tiles, 3 levels
  const int words = g.mul(d, d);     // 32 x 32: 2 x 2 tiles, 2 levels
  const int by_const = g.mul(c, g.constant(2621, hls::sfix(22, 0)));  // the constant has 12 bits
  const int wrap = g.resize(wide, hls::sfix(20, 0), hls::Round::kTrunc, hls::Overflow::kWrap);
  const int round = g.resize(a, hls::sfix(17, -1), hls::Round::kHalfUp, hls::Overflow::kWrap);
  const int sat = g.resize(a, hls::sfix(10, 0), hls::Round::kTrunc, hls::Overflow::kSat);
  const int no_sat = g.resize(a, hls::sfix(20, 0), hls::Round::kTrunc, hls::Overflow::kSat);  // cannot saturate
  const int never = g.lt(d, g.constant(0, hls::ufix(1, 0)));  // unsigned < 0: a constant
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, one_dsp), 2.6);
  EXPECT_EQ(rtl::mul_tiling(g, wide).tiles(), 6);
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, wide), 2.6 + 3 * 0.6);
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, words), 2.6 + 2 * 0.6);
  EXPECT_EQ(rtl::mul_tiling(g, by_const).tiles(), 2);  // 39 bits in 26-bit pieces x one 17-bit piece
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, wrap), 0.0);
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, round), rtl::adder_ns(18));  // s18 >> 1, rounded: s18
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, sat), rtl::adder_ns(18) + 0.35);
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, no_sat), 0.0);
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, never), 0.0);
}

TEST(RtlSchedule, DatapathsAreValidAt5And3Ns) {
  const hls::KernelParams kp = paper();
  std::map<std::string, std::map<double, int>> latency;
  for (const std::string& name : rtl::datapath_names()) {
    for (const double period : {10.0, 5.0, 4.0, 3.0}) {
      const rtl::DatapathBuild b = rtl::build_datapath(name, kp, period);
      const rtl::Graph& g = b.graph;
      const rtl::Schedule& s = b.schedule;
      EXPECT_TRUE(rtl::check_schedule(g, period).empty()) << name << " at " << period << " ns:\n"
                                                          << joined(rtl::check_schedule(g, period));
      EXPECT_EQ(s.latency, s.stages);
      EXPECT_EQ(s.latency, rtl::scheduled_latency(g));
      EXPECT_LE(s.critical_ns, period + 1e-9);
      EXPECT_GT(s.register_bits, 0);
      EXPECT_EQ(s.valid_bits, s.latency);
      for (int id : g.inputs()) EXPECT_EQ(g.node(id).stage, 0);
      for (int id : g.outputs()) EXPECT_EQ(g.node(id).stage, s.latency - 1);
      latency[name][period] = s.latency;
      if (period == 3.0) {
        EXPECT_GT(b.split_multiplies, 0u) << name << ": 3 ns needs the multiplies split";
      }
      if (period == 5.0) {
        EXPECT_EQ(b.split_multiplies, 0u) << name << ": every multiply fits 5 ns whole";
      }
    }
    std::cout << name << ": latency " << latency[name][10.0] << " / " << latency[name][5.0] << " / "
              << latency[name][4.0] << " / " << latency[name][3.0] << " cycles at 10 / 5 / 4 / 3 ns\n";
    EXPECT_LE(latency[name][10.0], latency[name][5.0]) << name;
    EXPECT_LE(latency[name][5.0], latency[name][4.0]) << name;
    EXPECT_LE(latency[name][4.0], latency[name][3.0]) << name;
    EXPECT_LT(latency[name][5.0], latency[name][3.0]) << name;
  }
}

// The graphs as scheduled (passes, split multiplies, passes) still give the C simulation's
// results: the split is exact. Subsets of the IR test's inputs, edge cases first.
TEST(RtlSchedule, ScheduledGraphsStayBitExact) {
  const hls::KernelParams kp = paper();
  const std::vector<test_inputs::Case> cases = {test_inputs::noise_case("default", kp), test_inputs::rollout_case("default", kp),
                                                test_inputs::weight_case("default", kp), test_inputs::seed_case("default", kp)};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const test_inputs::Case& c = cases[i];
    for (const double period : {5.0, 3.0}) {
      const rtl::DatapathBuild b = rtl::build_datapath(rtl::datapath_names()[i], kp, period);
      rtl::Interpreter interp(b.graph);
      std::vector<i128> out(interp.output_count());
      const std::size_t n = std::min<std::size_t>(c.inputs.size(), c.edges + 20000);
      std::size_t bad = 0;
      for (std::size_t k = 0; k < n; ++k) {
        interp.run(c.inputs[k], out);
        bad += out != c.expected[k];
      }
      EXPECT_EQ(bad, 0u) << c.label << " at " << period << " ns";
    }
  }
}

TEST(RtlSchedule, SplitMultiplyIsExact) {
  rtl::Graph g;
  const hls::Format f = hls::sfix(40, 16);
  const int a = g.input("a", f), b = g.input("b", hls::ufix(33, 3));
  const int p = g.mul(a, b);
  g.output("r", g.resize(p, hls::sfix(40, 16), hls::Round::kHalfUp, hls::Overflow::kSat));
  g.output("w", g.resize(p, hls::ufix(50, 30), hls::Round::kTrunc, hls::Overflow::kWrap));
  g.output("lt", g.lt(p, g.constant(-5, hls::sfix(8, 0))));
  rtl::Graph h = g;
  const rtl::PassStats st = rtl::split_slow_multiplies(h, {3.0, {}});
  h.verify();
  EXPECT_EQ(st.rewrites, 1u);
  EXPECT_EQ(h.count(rtl::Op::kMul), 2u * 2u);  // 39 bits in 26-bit pieces x 33 bits in 17-bit pieces
  for (const rtl::Node& n : h.nodes()) {
    if (n.op == rtl::Op::kMul) {
      EXPECT_LE(rtl::node_delay_ns(h, n.id), 3.0);
    }
  }
  rtl::Interpreter ig(g), ih(h);
  test_inputs::Gen gen;
  for (int i = 0; i < 200000; ++i) {
    const std::vector<i128> in = {gen.extreme(f), gen.extreme(hls::ufix(33, 3))};
    ASSERT_EQ(ig.run(in), ih.run(in)) << "a = " << rtl::raw_string(in[0]) << ", b = " << rtl::raw_string(in[1]);
  }
}

TEST(RtlSchedule, RegistersAndChaining) {
  rtl::Graph g = two_multiplies();
  const rtl::Schedule s = rtl::schedule(g, {5.0, {}});
  // Both multiplies (2.6 ns each) cannot chain in 5 ns: two stages; z waits one stage (18
  // bits), the result is registered once (18 bits).
  EXPECT_EQ(s.latency, 2);
  EXPECT_EQ(s.register_bits, 18 + 18 + 18);  // the first product's resize, z, the result
  EXPECT_TRUE(rtl::check_schedule(g, 5.0).empty()) << joined(rtl::check_schedule(g, 5.0));
  const rtl::Schedule slow = rtl::schedule(g, {6.0, {}});
  EXPECT_EQ(slow.latency, 1);  // chained: 5.2 ns
  EXPECT_NE(rtl::dump_schedule(g, slow).find("## stage 0"), std::string::npos);
}

TEST(RtlSchedule, CheckerRejectsBadSchedules) {
  rtl::Graph g = two_multiplies();
  rtl::schedule(g, {5.0, {}});
  const int m1 = find_op(g, rtl::Op::kMul, 0), m2 = find_op(g, rtl::Op::kMul, 1);
  ASSERT_EQ(g.node(m1).stage, 0);
  ASSERT_EQ(g.node(m2).stage, 1);

  // Both multiplies forced into stage 0 (with everything after them): 5.2 ns > 5 ns.
  rtl::Graph chained = g;
  for (const rtl::Node& n : chained.nodes()) chained.set_schedule(n.id, 0, n.delay_ns);
  const std::vector<std::string> v1 = rtl::check_schedule(chained, 5.0);
  ASSERT_FALSE(v1.empty());
  EXPECT_NE(joined(v1).find("beyond the clock period"), std::string::npos) << joined(v1);

  // An operand after its user.
  rtl::Graph late = g;
  late.set_schedule(late.inputs()[0], 1, 0.0);  // x at stage 1, its user (the first multiply) at 0
  const std::vector<std::string> v2 = rtl::check_schedule(late, 5.0);
  EXPECT_NE(joined(v2).find("from the later stage"), std::string::npos) << joined(v2);
  EXPECT_NE(joined(v2).find("is an input at stage 1"), std::string::npos) << joined(v2);

  // A delay understated to make a chain fit.
  rtl::Graph cheat = chained;
  cheat.set_schedule(m2, 0, 0.1);
  EXPECT_NE(joined(rtl::check_schedule(cheat, 5.0)).find("the model says"), std::string::npos);

  // Unscheduled, or an output before the last stage.
  EXPECT_FALSE(rtl::check_schedule(two_multiplies(), 5.0).empty());
  rtl::Graph early = g;
  early.set_schedule(early.outputs()[0], 0, 0.0);
  EXPECT_NE(joined(rtl::check_schedule(early, 5.0)).find("not the last"), std::string::npos);
}

TEST(RtlSchedule, NodeSlowerThanThePeriodIsAnError) {
  rtl::Graph g = two_multiplies();
  try {
    rtl::schedule(g, {2.0, {}});
    FAIL() << "a 2.6 ns multiply scheduled at 2 ns";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than the clock period"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rtl::schedule(g, {0.0, {}}), std::invalid_argument);
}
