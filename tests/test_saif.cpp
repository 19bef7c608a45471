// common/saif: switching activity from a hand-written VCD with known answers (T0, T1, TX, TC per
// bit over the whole file and over a window), aliases shared between scopes, vectors bit-blasted
// and escaped in the SAIF 2.0 text, short vector values extended, and the errors.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "common/saif.hpp"

namespace {

using mppi::saif::Activity;
using mppi::saif::BitActivity;
using mppi::saif::Instance;

// clk: 0 [0,5) 1 [5,10) 0 [10,15) 1 [15,20) 0 [20,25)
// d[1]: x [0,5) 0 [5,10) 1 [10,20) 0 [20,25)    d[0]: 0 [0,5) 1 [5,10) 0 [10,20) 1 [20,25)
// (the last change, "b1", is one character for two bits: extended to 01)
const char* kVcd = R"($date today $end
$version hand-written $end
$timescale 1ns $end
$scope module top $end
$var wire 1 ! clk $end
$var wire 2 " d [1:0] $end
$scope module sub $end
$var wire 1 ! c $end
$var wire 4 # w [3:0] $end
$upscope $end
$upscope $end
$enddefinitions $end
#0
$dumpvars
0!
bx0 "
b1111 #
$end
#5
1!
b01 "
#10
0!
b10 "
#15
1!
#20
0!
b1 "
#25
)";

const BitActivity& bit(const Activity& a, const Instance& inst, const std::string& name) {
  for (const auto& n : inst.nets)
    if (n.name == name) return a.bits[n.bit];
  throw std::runtime_error("no net " + name + " in " + inst.name);
}

Activity read(const std::string& text, mppi::saif::Window w = {}) {
  std::istringstream in(text);
  return mppi::saif::read_vcd(in, w);
}

TEST(Saif, KnownActivityOverTheWholeFile) {
  const Activity a = read(kVcd);
  EXPECT_EQ(a.timescale, "1 ns");
  EXPECT_EQ(a.begin, 0u);
  EXPECT_EQ(a.end, 25u);
  ASSERT_EQ(a.tops.size(), 1u);
  const Instance& top = a.tops[0];
  const BitActivity& clk = bit(a, top, "clk");
  EXPECT_EQ(clk.t0, 15u);
  EXPECT_EQ(clk.t1, 10u);
  EXPECT_EQ(clk.tx, 0u);
  EXPECT_EQ(clk.tc, 4u);
  const BitActivity& d1 = bit(a, top, "d[1]");
  EXPECT_EQ(d1.t0, 10u);
  EXPECT_EQ(d1.t1, 10u);
  EXPECT_EQ(d1.tx, 5u);
  EXPECT_EQ(d1.tc, 2u);  // x -> 0 at 5 is no transition
  const BitActivity& d0 = bit(a, top, "d[0]");
  EXPECT_EQ(d0.t0, 15u);
  EXPECT_EQ(d0.t1, 10u);
  EXPECT_EQ(d0.tc, 3u);
  // The alias in the sub-scope is the same net.
  ASSERT_EQ(top.children.size(), 1u);
  const BitActivity& c = bit(a, top.children[0], "c");
  EXPECT_EQ(&c, &clk);
  const BitActivity& w3 = bit(a, top.children[0], "w[3]");
  EXPECT_EQ(w3.t1, 25u);
  EXPECT_EQ(w3.tc, 0u);
  EXPECT_EQ(a.nets, 1u + 2u + 1u + 4u);
  EXPECT_EQ(a.bits.size(), 1u + 2u + 4u);
}

TEST(Saif, WindowClipsTimeAndCountsTransitionsInside) {
  const Activity a = read(kVcd, {7, 17});
  EXPECT_EQ(a.duration(), 10u);
  const BitActivity& clk = bit(a, a.tops[0], "clk");
  EXPECT_EQ(clk.t1, 5u);  // [7,10) and [15,17)
  EXPECT_EQ(clk.t0, 5u);
  EXPECT_EQ(clk.tc, 2u);  // at 10 and 15
  const BitActivity& d0 = bit(a, a.tops[0], "d[0]");
  EXPECT_EQ(d0.t1, 3u);
  EXPECT_EQ(d0.t0, 7u);
  EXPECT_EQ(d0.tc, 1u);
  // A transition exactly at the window's start counts; one at its end does not.
  const Activity b = read(kVcd, {5, 10});
  EXPECT_EQ(bit(b, b.tops[0], "clk").tc, 1u);
  EXPECT_EQ(bit(b, b.tops[0], "clk").t1, 5u);
  // A window past the file's end holds the last values.
  const Activity c = read(kVcd, {20, 40});
  EXPECT_EQ(bit(c, c.tops[0], "clk").t0, 20u);
  EXPECT_EQ(bit(c, c.tops[0], "clk").tc, 1u);
}

TEST(Saif, WritesSaif2WithEscapedBitBlastedNames) {
  const Activity a = read(kVcd);
  const std::string s = mppi::saif::write_saif(a, {"top", "Mon Jan 01 00:00:00 2026", "v", "p", "1.2"});
  for (const char* want : {"(SAIFILE", "(SAIFVERSION \"2.0\")", "(DIRECTION \"backward\")", "(DESIGN \"top\")",
                           "(DATE \"Mon Jan 01 00:00:00 2026\")", "(VENDOR \"v\")", "(PROGRAM_NAME \"p\")",
                           "(VERSION \"1.2\")", "(DIVIDER / )", "(TIMESCALE 1 ns)", "(DURATION 25)",
                           "(INSTANCE top", "(INSTANCE sub", "(clk (T0 15) (T1 10) (TX 0) (TC 4) (IG 0))",
                           "(d\\[1\\] (T0 10) (T1 10) (TX 5) (TC 2) (IG 0))", "(c (T0 15) (T1 10) (TX 0) (TC 4) (IG 0))"})
    EXPECT_NE(s.find(want), std::string::npos) << want << "\n" << s;
  // Balanced parentheses (escaped characters aside).
  int depth = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
    } else if (s[i] == '(') {
      ++depth;
    } else if (s[i] == ')') {
      EXPECT_GE(--depth, 0);
    }
  }
  EXPECT_EQ(depth, 0);
  EXPECT_EQ(mppi::saif::escape_identifier("acc_all[0][33]"), "acc_all\\[0\\]\\[33\\]");
}

TEST(Saif, Errors) {
  EXPECT_THROW(read(kVcd, {10, 10}), std::invalid_argument);
  EXPECT_THROW(read(kVcd, {30, 20}), std::invalid_argument);
  EXPECT_THROW(read("just text\n"), std::runtime_error);
  EXPECT_THROW(read("$scope module t $end $var wire 1 ! a $end $upscope $end $enddefinitions $end #0 1?\n"),
               std::runtime_error);
  EXPECT_THROW(mppi::saif::read_vcd_file("/nonexistent/x.vcd"), std::runtime_error);
}

}  // namespace
