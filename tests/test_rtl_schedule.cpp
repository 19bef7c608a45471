// rtl_gen's scheduler, its checker and the delay model: the four datapaths schedule validly at
// 10, 5 and 4 ns (every multiply wider than one DSP split into tiles, which must stay
// bit-exact), latency grows as the period shrinks, and hand-broken schedules are rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "rtl_gen/codegen/emit_datapaths.hpp"
#include "rtl_gen/ir/bit_demand.hpp"
#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/ir/node_plan.hpp"
#include "rtl_gen/passes/compare_by_difference.hpp"
#include "rtl_gen/passes/fuse_add_subtract.hpp"
#include "rtl_gen/passes/split_multiplies.hpp"
#include "rtl_gen/passes/split_resizes.hpp"
#include "rtl_gen/schedule/delay_model.hpp"
#include "rtl_gen/schedule/schedule.hpp"
#include "tests/datapath_inputs.hpp"

using namespace mppi;
using rtl::i128;
using test_inputs::paper;

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& line : v) s += line + "\n";
  return s;
}

// x * y, resized, times z: two multiplies in a chain, each one DSP tile (registered).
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
  const rtl::DelayModel m;
  EXPECT_DOUBLE_EQ(rtl::adder_ns(32), 0.872 + 0.0285 * 32);
  EXPECT_DOUBLE_EQ(rtl::comparator_ns(32), 1.123 + 0.0097 * 32);
  EXPECT_DOUBLE_EQ(rtl::stage_budget_ns(5.0), 5.0 - 0.303 - 0.404);
  rtl::Graph g;
  const int a = g.input("a", hls::sfix(18, 0)), b = g.input("b", hls::sfix(25, 0));
  const int c = g.input("c", hls::sfix(40, 0)), d = g.input("d", hls::ufix(32, 0));
  const int one_dsp = g.mul(a, b);   // 17 x 24 magnitude bits: one DSP48E1 tile
  const int wide = g.mul(c, c);      // 39 x 39: 2 x 3 tiles
  const int words = g.mul(d, d);     // 32 x 32: 2 x 2 tiles
  const int by_const = g.mul(c, g.constant(2621, hls::sfix(22, 0)));  // the constant has 12 bits
  const int wrap = g.resize(wide, hls::sfix(20, 0), hls::Round::kTrunc, hls::Overflow::kWrap);
  const int round = g.resize(a, hls::sfix(17, -1), hls::Round::kHalfUp, hls::Overflow::kWrap);
  const int sat = g.resize(a, hls::sfix(10, 0), hls::Round::kTrunc, hls::Overflow::kSat);
  const int no_sat = g.resize(a, hls::sfix(20, 0), hls::Round::kTrunc, hls::Overflow::kSat);  // cannot saturate
  const int never = g.lt(d, g.constant(0, hls::ufix(1, 0)));  // unsigned < 0: a constant
  const int vs_const = g.lt(d, g.constant(7, hls::ufix(3, 0)));
  EXPECT_TRUE(rtl::registered_multiply(g, one_dsp));
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, one_dsp), m.dsp_setup_ns);
  EXPECT_EQ(rtl::mul_tiling(g, wide).tiles(), 6);
  EXPECT_FALSE(rtl::registered_multiply(g, wide));
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, wide), m.dsp_comb_ns + 5 * m.dsp_cascade_ns);
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, words), m.dsp_comb_ns + 3 * m.dsp_cascade_ns);
  EXPECT_EQ(rtl::mul_tiling(g, by_const).tiles(), 2);  // 39 bits in 24-bit pieces x one 17-bit piece
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, wrap), 0.0);
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, round), rtl::adder_ns(18));  // s18 >> 1, rounded: s18
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, sat), rtl::comparator_ns(18) + m.saturate_mux_ns);
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, no_sat), 0.0);
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, never), 0.0);
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, vs_const), m.compare_const_base_ns + m.compare_const_per_bit_ns * 32);
  // Out of registers: a flip-flop at once, a DSP's multiplier register late, a long delay line
  // (a LUT shift register) later.
  EXPECT_DOUBLE_EQ(rtl::register_ready_ns(g, a, 1), 0.0);
  EXPECT_DOUBLE_EQ(rtl::register_ready_ns(g, one_dsp, 1), m.dsp_out_ns * m.chaining.register_out);
  EXPECT_DOUBLE_EQ(rtl::register_ready_ns(g, one_dsp, 2), 0.0);
  EXPECT_DOUBLE_EQ(rtl::register_ready_ns(g, a, 3), m.srl_out_ns * m.chaining.register_out);
  // In a chain, each class costs its fitted share of its own delay.
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, one_dsp), m.chaining.dsp * m.dsp_setup_ns);
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, sat), m.chaining.resize * rtl::own_delay_ns(g, sat));
  EXPECT_DOUBLE_EQ(rtl::node_delay_ns(g, vs_const), m.chaining.compare * rtl::own_delay_ns(g, vs_const));
  // An adder is charged for the low bits its users read (bit demand), not its format's width.
  const int sum = g.add(d, d);  // u33
  const int low = g.resize(sum, hls::ufix(8, 0), hls::Round::kTrunc, hls::Overflow::kWrap);
  g.output("low", low);
  const std::vector<int> demand = rtl::demanded_bits(g);
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, sum), rtl::adder_ns(33));
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(g, sum, m, &demand), rtl::adder_ns(8));
}

// A comparison whose difference the graph computes becomes that difference's sign test (no
// comparator), bit for bit the same: le(a, b) with b - a, lt(a, b) with a - b.
TEST(RtlPasses, CompareByDifferenceIsExact) {
  rtl::Graph g;
  const hls::Format fa = hls::ufix(20, 16), fb = hls::sfix(19, 12);
  const int a = g.input("a", fa), b = g.input("b", fb);
  g.output("le", g.le(a, b));
  g.output("b_minus_a", g.sub(b, a));
  g.output("lt", g.lt(b, a));
  g.output("b_minus_a_again", g.sub(b, a));
  g.output("ge", g.le(b, a));  // needs a - b: not in the graph, kept
  rtl::Graph h = g;
  EXPECT_EQ(rtl::compare_by_difference(h).rewrites, 2u);
  h.verify();
  std::size_t sign_tests = 0;
  for (const rtl::Node& n : h.nodes()) {
    if (rtl::is_sign_test(h, n.id)) {
      ++sign_tests;
      EXPECT_DOUBLE_EQ(rtl::node_delay_ns(h, n.id), 0.0);
    }
  }
  EXPECT_EQ(sign_tests, 2u);
  rtl::Interpreter ig(g), ih(h);
  test_inputs::Gen gen;
  for (int i = 0; i < 200000; ++i) {
    const std::vector<i128> in = {gen.extreme(fa), gen.extreme(fb)};
    ASSERT_EQ(ig.run(in), ih.run(in)) << "a = " << rtl::raw_string(in[0]) << ", b = " << rtl::raw_string(in[1]);
  }
}



// A select of a + b and a - b (either way round, through equal resizes or none) becomes one
// add_sub, bit for bit the same; a pair something else reads, or of other operands, is kept.
TEST(RtlPasses, FuseAddSubtractIsExact) {
  rtl::Graph g;
  const hls::Format fa = hls::ufix(20, 16), fb = hls::sfix(19, 12), fs = hls::sfix(22, 14), fc = hls::sfix(12, 4);
  const int a = g.input("a", fa), b = g.input("b", fb), c = g.input("c", fc), d = g.input("d", fs);
  const int cond = g.lt(c, g.constant(0, fc));
  const auto wrap = [&](int x) { return g.resize(x, fs, hls::Round::kTrunc, hls::Overflow::kWrap); };
  g.output("sum_first", g.select(cond, wrap(g.add(a, b)), wrap(g.sub(a, b))));
  g.output("diff_first", g.select(g.lt(d, g.constant(0, fs)), g.sub(d, d), g.add(d, d)));
  g.output("unsigned_mixed", g.select(cond, g.resize(g.sub(a, a), fs, hls::Round::kHalfUp, hls::Overflow::kSat),
                                      g.resize(g.add(a, a), fs, hls::Round::kHalfUp, hls::Overflow::kSat)));
  const int shared = g.add(d, b);
  g.output("shared", g.select(cond, wrap(shared), wrap(g.sub(d, b))));
  g.output("shared_sum", shared);                                        // read elsewhere: kept
  g.output("others", g.select(cond, wrap(g.add(a, b)), wrap(g.sub(b, a))));  // not a pair: kept
  g.output("unequal", g.select(cond, wrap(g.add(d, b)), g.resize(g.sub(d, b), fs, hls::Round::kTrunc, hls::Overflow::kSat)));
  rtl::Graph h = g;
  EXPECT_EQ(rtl::fuse_add_subtract(h).rewrites, 3u);
  h.verify();
  EXPECT_EQ(h.count(rtl::Op::kAddSub), 3u);
  const rtl::DelayModel m;
  const int fused = find_op(h, rtl::Op::kAddSub);
  EXPECT_DOUBLE_EQ(rtl::own_delay_ns(h, fused, m), rtl::adder_ns(h.node(fused).fmt.w, m));
  rtl::Interpreter ig(g), ih(h);
  test_inputs::Gen gen;
  for (int i = 0; i < 200000; ++i) {
    const std::vector<i128> in = {gen.extreme(fa), gen.extreme(fb), gen.extreme(fc), gen.extreme(fs)};
    ASSERT_EQ(ig.run(in), ih.run(in)) << "a = " << rtl::raw_string(in[0]) << ", b = " << rtl::raw_string(in[1])
                                      << ", c = " << rtl::raw_string(in[2]) << ", d = " << rtl::raw_string(in[3]);
  }
}

TEST(RtlSchedule, DatapathsAreValidAt10And5And4Ns) {
  const hls::KernelParams kp = paper();
  std::map<std::string, std::map<double, int>> latency;
  for (const std::string& name : rtl::datapath_names()) {
    for (const double period : {10.0, 5.0, 4.0}) {
      const rtl::DatapathBuild b = rtl::build_datapath(name, kp, period);
      const rtl::Graph& g = b.graph;
      const rtl::Schedule& s = b.schedule;
      EXPECT_TRUE(rtl::check_schedule(g, period).empty()) << name << " at " << period << " ns:\n"
                                                          << joined(rtl::check_schedule(g, period));
      EXPECT_EQ(s.latency, s.stages);
      EXPECT_EQ(s.latency, rtl::scheduled_latency(g));
      EXPECT_LE(s.critical_ns, rtl::stage_budget_ns(period) + 1e-9);
      EXPECT_LE(s.arrival_ns, period + 1e-9);
      EXPECT_GT(s.register_bits, 0);
      EXPECT_EQ(s.valid_bits, s.latency);
      for (int id : g.inputs()) EXPECT_EQ(g.node(id).stage, 0);
      for (int id : g.outputs()) EXPECT_EQ(g.node(id).stage, s.latency - 1);
      latency[name][period] = s.latency;
      // No product cascades from DSP to DSP: every multiply is one tile.
      for (const rtl::Node& n : g.nodes())
        if (n.op == rtl::Op::kMul) {
          EXPECT_EQ(rtl::mul_tiling(g, n.id).tiles(), 1) << name << " " << n.name;
        }
    }
    std::cout << name << ": latency " << latency[name][10.0] << " / " << latency[name][5.0] << " / "
              << latency[name][4.0] << " cycles at 10 / 5 / 4 ns\n";
    EXPECT_LT(latency[name][10.0], latency[name][5.0]) << name;
    EXPECT_LT(latency[name][5.0], latency[name][4.0]) << name;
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
    for (const double period : {5.0, 4.0}) {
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
  const rtl::PassStats st = rtl::split_wide_multiplies(h);
  h.verify();
  EXPECT_EQ(st.rewrites, 1u);
  EXPECT_EQ(h.count(rtl::Op::kMul), 2u * 2u);  // 39 bits in 24-bit pieces x 33 bits in 17-bit pieces
  for (const rtl::Node& n : h.nodes())
    if (n.op == rtl::Op::kMul) {
      EXPECT_TRUE(rtl::registered_multiply(h, n.id));
    }
  rtl::Interpreter ig(g), ih(h);
  test_inputs::Gen gen;
  for (int i = 0; i < 200000; ++i) {
    const std::vector<i128> in = {gen.extreme(f), gen.extreme(hls::ufix(33, 3))};
    ASSERT_EQ(ig.run(in), ih.run(in)) << "a = " << rtl::raw_string(in[0]) << ", b = " << rtl::raw_string(in[1]);
  }
}

// A rounding and saturating resize too slow for one stage becomes the rounding, then the
// saturation: bit for bit the same.
TEST(RtlSchedule, SplitResizeIsExact) {
  rtl::Graph g;
  const hls::Format f = hls::sfix(48, 20);
  const int a = g.input("a", f);
  const int r = g.resize(a, hls::sfix(20, 4), hls::Round::kHalfUp, hls::Overflow::kSat);
  g.output("r", r);
  const double d = rtl::node_delay_ns(g, r);
  rtl::Graph h = g;
  EXPECT_EQ(rtl::split_slow_resizes(h, d + 0.01).rewrites, 0u);  // fits: kept whole
  EXPECT_EQ(rtl::split_slow_resizes(h, d - 0.01).rewrites, 1u);
  h.verify();
  EXPECT_EQ(h.count(rtl::Op::kResize), 2u);
  for (const rtl::Node& n : h.nodes())
    if (n.op == rtl::Op::kResize) {
      EXPECT_LT(rtl::node_delay_ns(h, n.id), d);
    }
  rtl::Interpreter ig(g), ih(h);
  test_inputs::Gen gen;
  for (int i = 0; i < 200000; ++i) {
    const std::vector<i128> in = {gen.extreme(f)};
    ASSERT_EQ(ig.run(in), ih.run(in)) << "a = " << rtl::raw_string(in[0]);
  }
}

TEST(RtlSchedule, RegistersAndChaining) {
  rtl::Graph g = two_multiplies();
  const rtl::Schedule s = rtl::schedule(g, {5.0, {}});
  // Each multiply ends its stage in the DSP's register; the second one reads the first product
  // (through its resize, wiring) one register later, not straight from the first DSP (Yosys
  // would cascade the two), and the output's resize of the second product comes out of its
  // register in time: four stages. Registers: the first product for two cycles and the second
  // for one (36 bits each), and 36 bits of z and the result.
  EXPECT_EQ(s.latency, 4);
  EXPECT_EQ(s.register_bits, 3 * g.node(find_op(g, rtl::Op::kMul, 0)).fmt.w + 18 + 18);
  EXPECT_TRUE(rtl::check_schedule(g, 5.0).empty()) << joined(rtl::check_schedule(g, 5.0));
  EXPECT_DOUBLE_EQ(s.arrival_ns, 0.303 + s.critical_ns + 0.404);
  EXPECT_NE(rtl::dump_schedule(g, s).find("## stage 0"), std::string::npos);
  // An adder after a multiply: not in the multiply's stage, and in the next one only after the
  // DSP's output delay.
  rtl::Graph h;
  const hls::Format f = hls::sfix(18, 0);
  const int x = h.input("x", f), y = h.input("y", f);
  const int sum = h.add(h.mul(x, y), h.mul(x, y));
  h.output("s", sum);
  const rtl::Schedule hs = rtl::schedule(h, {5.0, {}});
  EXPECT_EQ(h.node(sum).stage, 1);
  const rtl::DelayModel m;
  EXPECT_DOUBLE_EQ(hs.finish_ns[static_cast<std::size_t>(sum)],
                   m.dsp_out_ns * m.chaining.register_out + m.chaining.adder * rtl::adder_ns(h.node(sum).fmt.w));
}

// Patterns where Yosys builds more than the sum of the operations (the 2026-12-23 STA): a select
// between a + b and a - b (opt_share makes it a negation, a multiplexer and an adder after the
// condition) and a comparison of a select's output (a LUT tree).
TEST(RtlSchedule, SharedAddSubAndCompareAfterSelect) {
  rtl::Graph g;
  const hls::Format f = hls::sfix(24, 20);
  const int a = g.input("a", f), b = g.input("b", f), c = g.input("c", f);
  const int cond = g.lt(c, g.constant(0, f));
  const int sel = g.select(cond, g.resize(g.add(a, b), f, hls::Round::kTrunc, hls::Overflow::kWrap),
                           g.resize(g.sub(a, b), f, hls::Round::kTrunc, hls::Overflow::kWrap));
  const int cmp = g.le(sel, c);
  g.output("s", sel);
  g.output("le", cmp);
  const rtl::DelayModel m;
  const double extra = rtl::shared_add_sub_ns(g, sel, m);
  EXPECT_DOUBLE_EQ(extra, m.shared_add_sub_adders * rtl::node_delay_ns(g, g.node(g.node(sel).operands[1]).operands[0], m));
  EXPECT_EQ(rtl::shared_add_sub_ns(g, cmp, m), 0.0);  // not a select
  const rtl::Schedule s = rtl::schedule(g, {5.0, {}});
  EXPECT_TRUE(rtl::check_schedule(g, 5.0).empty()) << joined(rtl::check_schedule(g, 5.0));
  const auto fin = [&](int id) { return s.finish_ns[static_cast<std::size_t>(id)]; };
  // The condition (a sign test, wiring) is ready at once: the select ends after the two chains.
  EXPECT_DOUBLE_EQ(fin(sel), extra + rtl::node_delay_ns(g, sel, m));
  if (g.node(cmp).stage == g.node(sel).stage) {
    EXPECT_DOUBLE_EQ(fin(cmp), fin(sel) + m.compare_after_select_ns + rtl::node_delay_ns(g, cmp, m));
  }
  // A select between two unrelated sums is one LUT after them.
  rtl::Graph h;
  const int x = h.input("x", f), y = h.input("y", f), z = h.input("z", f);
  const int other = h.select(h.lt(z, h.constant(0, f)), h.resize(h.add(x, y), f, hls::Round::kTrunc, hls::Overflow::kWrap),
                             h.resize(h.sub(x, z), f, hls::Round::kTrunc, hls::Overflow::kWrap));
  h.output("o", other);
  EXPECT_EQ(rtl::shared_add_sub_ns(h, other, m), 0.0);
}

TEST(RtlSchedule, CheckerRejectsBadSchedules) {
  rtl::Graph g = two_multiplies();
  rtl::schedule(g, {5.0, {}});
  const int m1 = find_op(g, rtl::Op::kMul, 0), m2 = find_op(g, rtl::Op::kMul, 1);
  ASSERT_EQ(g.node(m1).stage, 0);
  ASSERT_EQ(g.node(m2).stage, 2);

  // Both multiplies forced into stage 0 (with everything after them): the second would chain
  // after the first's DSP register.
  rtl::Graph chained = g;
  for (const rtl::Node& n : chained.nodes()) chained.set_schedule(n.id, 0, n.delay_ns);
  const std::vector<std::string> v1 = rtl::check_schedule(chained, 5.0);
  ASSERT_FALSE(v1.empty());
  EXPECT_NE(joined(v1).find("chained after a multiply"), std::string::npos) << joined(v1);
  // A chain longer than a stage holds.
  rtl::Graph adders;
  int acc = adders.input("a", hls::sfix(32, 0));
  for (int i = 0; i < 4; ++i) acc = adders.resize(adders.add(acc, acc), hls::sfix(32, 0), hls::Round::kTrunc, hls::Overflow::kWrap);
  adders.output("r", acc);
  rtl::schedule(adders, {5.0, {}});
  for (const rtl::Node& n : adders.nodes()) adders.set_schedule(n.id, 0, n.delay_ns);
  EXPECT_NE(joined(rtl::check_schedule(adders, 5.0)).find("beyond the"), std::string::npos);

  // An operand after its user.
  rtl::Graph late = g;
  late.set_schedule(late.inputs()[0], 1, 0.0);  // x at stage 1, its user (the first multiply) at 0
  const std::vector<std::string> v2 = rtl::check_schedule(late, 5.0);
  EXPECT_NE(joined(v2).find("from the later stage"), std::string::npos) << joined(v2);
  EXPECT_NE(joined(v2).find("is an input at stage 1"), std::string::npos) << joined(v2);

  // A delay understated.
  rtl::Graph cheat = g;
  cheat.set_schedule(m2, 1, 0.1);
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
    rtl::schedule(g, {1.8, {}});
    FAIL() << "a 1.3 ns DSP setup (after the chaining factor) scheduled in the 1.1 ns a 1.8 ns stage holds";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("of logic a stage holds"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rtl::schedule(g, {0.0, {}}), std::invalid_argument);
}
