// rtl_gen's IR against the bit-accurate C simulation: every traced datapath, before and after
// the passes and after each pass on its own, must give the Fixed results bit for bit on random
// and edge-case inputs; plus the passes and the format rules on small hand-made graphs.
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "hls/noise_datapath.hpp"
#include "hls/rollout_datapath.hpp"
#include "hls/update_datapath.hpp"
#include "rtl_gen/ir/dump.hpp"
#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/trace/datapaths.hpp"
#include "rtl_gen/trace/sym.hpp"
#include "tests/datapath_inputs.hpp"

using namespace mppi;
using rtl::i128;

namespace {

using namespace mppi::test_inputs;

constexpr std::size_t kPassSubset = 20000;  // for the passes run one at a time

hls::KernelParams params(const hls::FormatKnobs& knobs) {
  hls::KernelParams kp;
  kp.fmt = hls::make_formats(knobs);
  kp.validate();
  return kp;
}

const std::vector<std::pair<std::string, hls::FormatKnobs>>& precisions() {
  static const std::vector<std::pair<std::string, hls::FormatKnobs>> p = {
      {"default", hls::FormatKnobs{}}, {"knobs{12,12,8,16,12}", hls::FormatKnobs{12, 12, 8, 16, 12}}};
  return p;
}

// ---- Checks -----------------------------------------------------------------------------------

// Interprets g on the first `count` samples; true when every output matches the Fixed one.
bool matches(const rtl::Graph& g, const Case& c, std::size_t count, const std::string& what) {
  rtl::Interpreter interp(g);
  std::vector<i128> out(interp.output_count());
  count = std::min(count, c.inputs.size());
  for (std::size_t i = 0; i < count; ++i) {
    interp.run(c.inputs[i], out);
    for (std::size_t j = 0; j < out.size(); ++j) {
      if (out[j] != c.expected[i][j]) {
        std::string in;
        for (i128 v : c.inputs[i]) {
          in += ' ';  // piecewise: GCC 12 warns falsely on " " + string
          in += rtl::raw_string(v);
        }
        ADD_FAILURE() << c.label << ", " << what << ": sample " << i << " (inputs" << in << "), output '"
                      << g.node(g.outputs()[j]).port << "' = " << rtl::raw_string(out[j]) << ", Fixed "
                      << rtl::raw_string(c.expected[i][j]);
        return false;
      }
    }
  }
  return true;
}

void check_case(const Case& c) {
  c.graph.verify();
  EXPECT_TRUE(matches(c.graph, c, c.inputs.size(), "unoptimised"));

  // Each pass on its own.
  const std::vector<std::pair<std::string, std::function<rtl::PassStats(rtl::Graph&)>>> passes = {
      {"fold_constants", rtl::fold_constants},
      {"simplify", rtl::simplify},
      {"value_ranges", rtl::apply_value_ranges},
      {"cse", rtl::eliminate_common_subexpressions},
      {"dce", rtl::eliminate_dead_nodes},
      {"strength_reduction", [](rtl::Graph& g) { return rtl::reduce_constant_multiplies(g); }},
      // Every constant multiply as shifts and adds, however many: exercises the digit recoding.
      {"strength_reduction(all)", [](rtl::Graph& g) { return rtl::reduce_constant_multiplies(g, {1000}); }},
  };
  for (const auto& [name, pass] : passes) {
    rtl::Graph g = c.graph;
    const rtl::PassStats st = pass(g);
    g.verify();
    EXPECT_EQ(st.before, c.graph.size());
    EXPECT_EQ(st.after, g.size());
    EXPECT_TRUE(matches(g, c, kPassSubset, name)) << rtl::to_string(st);
  }

  rtl::Graph g = c.graph;
  const std::vector<rtl::PassStats> stats = rtl::run_default_pipeline(g);
  std::cout << c.label << ": " << c.graph.size() << " -> " << g.size() << " nodes (" << stats.size()
            << " pass runs; mul " << c.graph.count(rtl::Op::kMul) << " -> " << g.count(rtl::Op::kMul) << ")\n";
  EXPECT_LT(g.size(), c.graph.size());
  EXPECT_TRUE(matches(g, c, c.inputs.size(), "optimised"));
}

template <class MakeCase>
void check_datapath(MakeCase make) {
  for (const auto& [label, knobs] : precisions()) {
    const Case c = make(label, params(knobs));
    ASSERT_EQ(c.inputs.size(), c.edges + kRandom);
    check_case(c);
  }
}

}  // namespace

TEST(RtlIrDatapath, NoiseMatchesFixed) { check_datapath(noise_case); }
TEST(RtlIrDatapath, RolloutMatchesFixed) { check_datapath(rollout_case); }
TEST(RtlIrDatapath, WeightMatchesFixed) { check_datapath(weight_case); }
TEST(RtlIrDatapath, SeedMatchesFixed) { check_datapath(seed_case); }

TEST(RtlIrDatapath, PortsAndNames) {
  const rtl::Graph g = rtl::trace_rollout(params({}));
  ASSERT_EQ(g.inputs().size(), 17u);
  ASSERT_EQ(g.outputs().size(), 5u);
  EXPECT_EQ(g.find_input("ref_yaw"), 9);
  EXPECT_EQ(g.find_output("cost_next"), 4);
  EXPECT_EQ(g.node(g.inputs()[2]).fmt, hls::make_formats({}).yaw);
  // Both CORDICs are scoped and numbered; every wire name is unique.
  bool first = false, second = false;
  std::set<std::string> wires;
  for (const rtl::Node& n : g.nodes()) {
    first = first || n.name.rfind("rollout.cordic_sincos.", 0) == 0;
    second = second || n.name.rfind("rollout.cordic_sincos_1.", 0) == 0;
    EXPECT_EQ(n.stage, -1);
    wires.insert(g.wire_name(n.id));
  }
  EXPECT_TRUE(first && second);
  EXPECT_EQ(wires.size(), g.size());
  EXPECT_NE(rtl::dump(g).find("rollout.divide.le"), std::string::npos);
}

// ---- Hand-made graphs -------------------------------------------------------------------------

TEST(RtlIrFormats, ExactResultsAreJustWideEnough) {
  using hls::sfix;
  using hls::ufix;
  EXPECT_EQ(rtl::add_format(ufix(8, 0), ufix(8, 0)), ufix(9, 0));
  EXPECT_EQ(rtl::add_format(sfix(8, 0), ufix(8, 0)), sfix(10, 0));
  EXPECT_EQ(rtl::add_format(sfix(8, 4), sfix(8, 0)), sfix(13, 4));  // aligned: s12.4 + s8.4
  EXPECT_EQ(rtl::sub_format(ufix(8, 0), ufix(8, 0)), sfix(9, 0));
  EXPECT_EQ(rtl::mul_format(sfix(8, 2), sfix(8, 3)), sfix(16, 5));
  EXPECT_EQ(rtl::mul_format(ufix(8, 0), ufix(8, 0)), ufix(16, 0));
  EXPECT_EQ(rtl::mul_format(ufix(1, 0), sfix(8, 0)), sfix(8, 0));
  EXPECT_EQ(rtl::neg_format(sfix(8, 0)), sfix(9, 0));
  EXPECT_EQ(rtl::neg_format(ufix(8, 0)), sfix(9, 0));
  EXPECT_EQ(rtl::mul_format(sfix(63, 0), sfix(63, 0)), sfix(126, 0));
  EXPECT_THROW(rtl::mul_format(sfix(126, 0), sfix(2, 0)), std::invalid_argument);
  EXPECT_THROW(rtl::add_format(sfix(8, 70), sfix(8, 0)), std::invalid_argument);  // as hls add
}

TEST(RtlIrInterpreter, WideIntermediatesAndRejection) {
  rtl::Graph g;
  const hls::Format s63 = hls::sfix(63, 0);
  const int a = g.input("a", s63), b = g.input("b", s63);
  const int p = g.mul(a, b);  // s126.0
  EXPECT_EQ(g.node(p).fmt, hls::sfix(126, 0));
  g.output("hi", g.resize(g.scale_pow2(p, -70), hls::sfix(60, 0), hls::Round::kHalfUp, hls::Overflow::kSat));
  g.output("lo", g.resize(p, hls::ufix(40, 0), hls::Round::kTrunc, hls::Overflow::kWrap));
  g.output("lt", g.lt(p, g.constant(0, hls::sfix(2, -100))));  // exact across 100 fraction bits
  EXPECT_THROW(g.mul(p, a), std::invalid_argument);                // 189 bits
  g.verify();
  rtl::Interpreter interp(g);
  const i128 m = rtl::min_raw(s63);
  const std::vector<i128> out = interp.run(std::vector<i128>{m, m});  // 2^124
  EXPECT_EQ(out[0], i128{1} << 54);
  EXPECT_EQ(out[1], 0);
  EXPECT_EQ(out[2], 0);
  const std::vector<i128> out2 = interp.run(std::vector<i128>{m, i128{3} << 60});  // -3 * 2^122
  EXPECT_EQ(out2[0], -(i128{3} << 52));
  EXPECT_EQ(out2[1], 0);
  EXPECT_EQ(out2[2], 1);
  const std::vector<i128> out3 = interp.run(std::vector<i128>{m, i128{-3}});  // 3 * 2^62 = 0.0117 * 2^70
  EXPECT_EQ(out3[0], 0);
  EXPECT_EQ(out3[1], 0);
  EXPECT_EQ(out3[2], 0);
  EXPECT_THROW(interp.run(std::vector<i128>{i128{1} << 62, 0}), std::invalid_argument);  // outside s63
}

TEST(RtlIrPasses, ConstantFolding) {
  rtl::Graph g;
  const hls::Format f = hls::sfix(8, 4);
  const int x = g.input("x", f);
  const int k = g.resize(g.add(g.constant(40, f), g.constant(-8, hls::sfix(6, 2))), f, hls::Round::kHalfUp,
                         hls::Overflow::kSat);  // 2.5 + -2 = 0.5
  g.output("y", g.add(x, k));
  const rtl::PassStats st = rtl::fold_constants(g);
  EXPECT_EQ(st.rewrites, 2u);
  const rtl::Node& folded = g.node(g.node(g.node(g.outputs()[0]).operands[0]).operands[1]);
  EXPECT_EQ(folded.op, rtl::Op::kConst);
  EXPECT_EQ(folded.value, 8);  // 0.5 in s8.4
  rtl::eliminate_dead_nodes(g);
  EXPECT_EQ(g.size(), 4u);  // x, 0.5, add, output
  EXPECT_EQ(rtl::Interpreter(g).run(std::vector<i128>{16})[0], 24);
}

TEST(RtlIrPasses, CseMergesADuplicatedExpression) {
  rtl::Graph g;
  const hls::Format f = hls::sfix(10, 2);
  const int a = g.input("a", f), b = g.input("b", f);
  const int s1 = g.resize(g.mul(a, b), f, hls::Round::kTrunc, hls::Overflow::kSat);
  const int s2 = g.resize(g.mul(b, a), f, hls::Round::kTrunc, hls::Overflow::kSat);  // commuted
  const int s3 = g.resize(g.mul(a, b), f, hls::Round::kHalfUp, hls::Overflow::kSat);  // differs
  g.output("y", g.add(g.add(s1, s2), s3));
  const std::size_t before = g.size();
  const rtl::PassStats st = rtl::eliminate_common_subexpressions(g);
  EXPECT_EQ(st.rewrites, 3u);  // the second and third mul, the second resize
  EXPECT_EQ(g.size(), before - 3);
  EXPECT_EQ(g.count(rtl::Op::kMul), 1u);
  EXPECT_EQ(g.count(rtl::Op::kResize), 2u);
  // 1.75 * -1.5 = -2.625: truncated -2.75 (raw -11) twice, rounded half up -2.5 (raw -10).
  const auto out = rtl::Interpreter(g).run(std::map<std::string, i128>{{"a", 7}, {"b", -6}});
  EXPECT_EQ(out.at("y"), -32);
}

TEST(RtlIrPasses, DceRemovesAnUnusedNode) {
  rtl::Graph g;
  const int a = g.input("a", hls::sfix(8, 0));
  const int unused_in = g.input("unused", hls::sfix(8, 0));
  g.neg(a);  // no user
  g.output("y", g.add(a, unused_in));
  g.mul(a, a);  // no user, after the output
  const rtl::PassStats st = rtl::eliminate_dead_nodes(g);
  EXPECT_EQ(st.rewrites, 2u);
  EXPECT_EQ(g.size(), 4u);  // inputs stay, they are the interface
  EXPECT_EQ(g.count(rtl::Op::kNeg), 0u);
  EXPECT_EQ(g.count(rtl::Op::kMul), 0u);
}

TEST(RtlIrPasses, StrengthReductionIsExactForEveryInput) {
  // x * c for constants of 1..3 signed digits and signs, on every 10-bit input.
  for (const int64_t c : {0, 1, -1, 2, 3, -3, 7, 10, -10, 96, -96, 255, -32768, 0x5555}) {
    for (const bool x_signed : {true, false}) {
      rtl::Graph g;
      const hls::Format xf = x_signed ? hls::sfix(10, 3) : hls::ufix(10, 3);
      const int x = g.input("x", xf);
      const int k = g.constant(c, hls::sfix(17, 5));
      const int p = g.mul(x, k);
      g.output("r", g.resize(p, hls::sfix(20, 4), hls::Round::kHalfUp, hls::Overflow::kSat));
      g.output("w", g.resize(p, hls::ufix(12, 9), hls::Round::kTrunc, hls::Overflow::kWrap));
      g.output("lt", g.lt(p, g.constant(3, hls::sfix(4, 1))));
      rtl::Graph h = g;
      const rtl::PassStats st = rtl::reduce_constant_multiplies(h, {8});
      h.verify();
      EXPECT_EQ(st.rewrites, 1u) << c;
      EXPECT_EQ(h.count(rtl::Op::kMul), 0u) << c;
      rtl::Interpreter ig(g), ih(h);
      for (i128 v = rtl::min_raw(xf); v <= rtl::max_raw(xf); ++v) {
        ASSERT_EQ(ig.run(std::vector<i128>{v}), ih.run(std::vector<i128>{v})) << "c = " << c << ", x = " << int64_t(v);
      }
    }
  }
  // Not when a user depends on the product's format, nor when it would take too many adders.
  rtl::Graph g;
  const int x = g.input("x", hls::sfix(8, 0));
  g.output("p", g.mul(x, g.constant(3, hls::sfix(4, 0))));
  g.output("q", g.resize(g.mul(x, g.constant(0x55, hls::sfix(8, 0))), hls::sfix(16, 0), hls::Round::kTrunc,
                         hls::Overflow::kSat));
  EXPECT_EQ(rtl::reduce_constant_multiplies(g).rewrites, 0u);
}

TEST(RtlIrPasses, PipelineReachesAFixedPoint) {
  rtl::Graph g = rtl::trace_weight(params({}));
  rtl::run_default_pipeline(g);
  const std::size_t n = g.size();
  const std::vector<rtl::PassStats> again = rtl::run_default_pipeline(g);
  for (const rtl::PassStats& s : again) EXPECT_EQ(s.rewrites, 0u) << rtl::to_string(s);
  EXPECT_EQ(g.size(), n);
}

// ---- The tracer -------------------------------------------------------------------------------

namespace {
// Datapath-style code (as if in namespace hls): name() is found for every number type and is the
// identity except for the tracer.
template <class T>
T twice(const T& a, hls::Format f) {
  using hls::add;
  using hls::name;
  return name(add(a, a, f), "twice");
}
}  // namespace

TEST(RtlIrTrace, NameIsUsableFromDatapathCode) {
  const hls::Format f = hls::sfix(8, 4);
  EXPECT_EQ(twice(hls::Fixed{12, f}, f).raw, 24);
  EXPECT_EQ(twice(0.75, f), 1.5);
  rtl::Graph g;
  rtl::TraceScope t(g);
  rtl::NameScope s("lane");
  const rtl::Sym y = twice(rtl::input("a", f), f);
  EXPECT_EQ(g.node(y.id).name, "lane.twice");
  EXPECT_EQ(g.node(y.id).op, rtl::Op::kResize);
}

TEST(RtlIrTrace, ScopesAndCurrentGraph) {
  static_assert(!std::is_convertible_v<rtl::SymBool, bool>, "a traced compare must not become a C++ bool");
  EXPECT_EQ(rtl::current_graph(), nullptr);
  EXPECT_THROW(hls::num<rtl::Sym>(1.0, hls::sfix(8, 4)), std::logic_error);
  rtl::Graph outer, inner;
  {
    rtl::TraceScope t1(outer);
    const rtl::Sym a = rtl::input("a", hls::sfix(8, 4));
    {
      rtl::TraceScope t2(inner);
      EXPECT_EQ(rtl::current_graph(), &inner);
      rtl::NameScope s("lane");
      rtl::name(hls::num<rtl::Sym>(0.5, hls::sfix(8, 4)), "half");
    }
    EXPECT_EQ(rtl::current_graph(), &outer);
    {
      rtl::NameScope s("step");
      const rtl::Sym b = rtl::add(a, hls::num<rtl::Sym>(0.25, hls::sfix(8, 4)), hls::sfix(8, 4));
      rtl::name(b, "b");
      rtl::output("b", b);
    }
    EXPECT_THROW(rtl::add(a, rtl::Sym{&inner, 0, hls::sfix(8, 4)}, hls::sfix(8, 4)), std::logic_error);
    EXPECT_THROW(rtl::select(rtl::lt(a, a), a, rtl::resize(a, hls::sfix(9, 4), hls::kT, hls::kSat)), std::logic_error);
  }
  EXPECT_EQ(rtl::current_graph(), nullptr);
  EXPECT_EQ(inner.node(0).name, "lane.half");
  EXPECT_EQ(outer.node(outer.node(outer.outputs()[0]).operands[0]).name, "step.b");
  EXPECT_EQ(outer.node(outer.outputs()[0]).name, "step.b");
}
