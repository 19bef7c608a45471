// The value-range analysis and the pass built on it, on random small graphs run on every input:
// each node's value lies in its range, and the pass changes no output.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/ir/value_ranges.hpp"
#include "rtl_gen/passes/passes.hpp"

using namespace mppi;
using rtl::i128;

namespace {

hls::Format random_format(std::mt19937& rng) {
  std::uniform_int_distribution<int> w(1, 12), f(-2, 8), s(0, 1);
  const bool is_signed = s(rng) == 1;
  return is_signed ? hls::sfix(std::max(2, w(rng)), f(rng)) : hls::ufix(w(rng), f(rng));
}

// One node on random earlier ones; -1 when the formats do not allow it (too wide, say).
int random_node(rtl::Graph& g, std::mt19937& rng) {
  auto pick = [&] { return std::uniform_int_distribution<int>(0, static_cast<int>(g.size()) - 1)(rng); };
  const int a = pick(), b = pick();
  const hls::Format fa = g.node(a).fmt;
  auto like_a = [&](int x) { return g.resize(x, fa, hls::Round::kTrunc, hls::Overflow::kSat); };
  const hls::Round round = rng() % 2 ? hls::Round::kHalfUp : hls::Round::kTrunc;
  const hls::Overflow overflow = rng() % 2 ? hls::Overflow::kSat : hls::Overflow::kWrap;
  try {
    switch (rng() % 11) {
      case 0: return g.add(a, b);
      case 1: return g.sub(a, b);
      case 2: return g.mul(a, b);
      case 3: return g.neg(a);
      case 4:
      case 5: return g.resize(a, random_format(rng), round, overflow);
      case 6: return g.scale_pow2(a, static_cast<int>(rng() % 7) - 3);
      case 7: return rng() % 2 ? g.lt(a, b) : g.le(a, b);
      case 8: return g.select(g.lt(a, b), a, like_a(b));
      case 9: return g.min(a, like_a(b));
      default: return g.max(a, like_a(b));
    }
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

TEST(RtlValueRanges, EveryValueLiesInItsRangeAndThePassChangesNoOutput) {
  std::mt19937 rng(20261223);
  int rewrites = 0;
  for (int trial = 0; trial < 300; ++trial) {
    rtl::Graph g;
    const hls::Format fx = hls::sfix(5, 2), fy = hls::ufix(4, 1);
    g.input("x", fx);
    g.input("y", fy);
    g.constant(static_cast<i128>(rng() % 9) - 4, hls::sfix(4, 1));
    for (int k = 0; k < 12; ++k) random_node(g, rng);
    const std::size_t inner = g.size();
    for (std::size_t id = 0; id < inner; ++id) g.output("n" + std::to_string(id), static_cast<int>(id));
    const std::vector<rtl::ValueRange> ranges = rtl::value_ranges(g);
    rtl::Graph h = g;
    rewrites += static_cast<int>(rtl::apply_value_ranges(h).rewrites);
    h.verify();
    rtl::Interpreter ig(g), ih(h);
    for (i128 x = rtl::min_raw(fx); x <= rtl::max_raw(fx); ++x)
      for (i128 y = rtl::min_raw(fy); y <= rtl::max_raw(fy); ++y) {
        const std::vector<i128> in{x, y};
        const std::vector<i128> out = ig.run(in);
        for (std::size_t id = 0; id < inner; ++id) {
          ASSERT_GE(out[id], ranges[id].lo) << "trial " << trial << ", node " << id;
          ASSERT_LE(out[id], ranges[id].hi) << "trial " << trial << ", node " << id;
        }
        ASSERT_EQ(ih.run(in), out) << "trial " << trial;
      }
  }
  EXPECT_GT(rewrites, 100);  // the graphs do give the pass something to do
}

TEST(RtlValueRanges, ASaturationThatCannotHappenWrapsAndADecidedCompareIsAConstant) {
  rtl::Graph g;
  const int x = g.input("x", hls::ufix(4, 0));                   // 0..15
  const int s = g.add(x, g.constant(1, hls::ufix(1, 0)));         // 1..16
  const int fits = g.resize(s, hls::ufix(5, 0), hls::Round::kTrunc, hls::Overflow::kSat);
  const int may = g.resize(s, hls::ufix(4, 0), hls::Round::kTrunc, hls::Overflow::kSat);
  g.output("fits", fits);
  g.output("may", may);
  g.output("positive", g.lt(g.constant(0, hls::ufix(1, 0)), s));  // always
  g.output("big", g.le(g.constant(16, hls::ufix(5, 0)), s));      // only for x = 15
  const rtl::PassStats st = rtl::apply_value_ranges(g);
  EXPECT_EQ(st.rewrites, 2u);
  EXPECT_EQ(g.node(fits).overflow, hls::Overflow::kWrap);
  EXPECT_EQ(g.node(may).overflow, hls::Overflow::kSat);
  EXPECT_EQ(g.node(g.node(g.outputs()[2]).operands[0]).op, rtl::Op::kConst);
  EXPECT_NE(g.node(g.node(g.outputs()[3]).operands[0]).op, rtl::Op::kConst);
}

// add_sub's range is that of a + b and of a - b together, or of one of them when the condition
// is known: the ends are reached.
TEST(RtlValueRanges, AnAddSubSpansTheSumAndTheDifference) {
  rtl::Graph g;
  const hls::Format f = hls::sfix(8, 2), u = hls::ufix(6, 4);
  const int a = g.input("a", f), b = g.input("b", u), c = g.input("c", rtl::kBit);
  const int both = g.add_sub(c, a, b);
  const int sum = g.add_sub(g.constant(1, rtl::kBit), a, b), diff = g.add_sub(g.constant(0, rtl::kBit), a, b);
  const std::vector<rtl::ValueRange> r = rtl::value_ranges(g);
  const auto at = [&](int id) { return r[static_cast<std::size_t>(id)]; };
  const i128 a_lo = -128 * 4, a_hi = 127 * 4, b_hi = 63;  // in the result's 2^-4 units
  EXPECT_EQ(at(sum).lo, a_lo);
  EXPECT_EQ(at(sum).hi, a_hi + b_hi);
  EXPECT_EQ(at(diff).lo, a_lo - b_hi);
  EXPECT_EQ(at(diff).hi, a_hi);
  EXPECT_EQ(at(both).lo, a_lo - b_hi);
  EXPECT_EQ(at(both).hi, a_hi + b_hi);
}
