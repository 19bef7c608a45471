// The emitter's Verilog of hand-built graphs, simulated by Icarus Verilog against the IR
// interpreter: for the ops whose emission has cases no generated datapath reaches (add_sub with
// a one-bit result, with b aligned above the bits computed, with no a), every case bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rtl_gen/codegen/verilog_emitter.hpp"
#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/schedule/schedule.hpp"
#include "tests/common/scratch_dir.hpp"
#include "tests/datapath_inputs.hpp"

using namespace mppi;
using rtl::i128;

namespace {

constexpr int kVectors = 4000;

std::string hex(i128 raw, int width) {  // two's complement in `width` bits
  const rtl::u128 bits = static_cast<rtl::u128>(raw) & (width >= 128 ? ~rtl::u128{0} : ((rtl::u128{1} << width) - 1));
  std::string s;
  for (int d = (width + 3) / 4 - 1; d >= 0; --d) s += "0123456789abcdef"[(bits >> (4 * d)) & 15];
  return s;
}

i128 from_hex(const std::string& s, hls::Format f) {
  rtl::u128 v = 0;
  for (char c : s) v = (v << 4) | static_cast<rtl::u128>(std::stoi(std::string(1, c), nullptr, 16));
  if (f.is_signed && ((v >> (f.w - 1)) & 1)) v |= ~rtl::u128{0} << f.w;
  return static_cast<i128>(v);
}

// A testbench streaming one input vector per cycle (II = 1) and printing every valid output.
std::string testbench(const rtl::Graph& g, const std::string& top, const std::string& vectors) {
  std::ostringstream tb;
  int bits = 0;
  for (int id : g.inputs()) bits += g.node(id).fmt.w;
  tb << "module tb;\n  reg clk = 0, rst = 1, in_valid = 0;\n  reg [" << bits - 1 << ":0] v [0:" << kVectors - 1
     << "];\n  reg [" << bits - 1 << ":0] cur = 0;\n  wire out_valid;\n";
  std::string ports = ".clk(clk), .rst(rst), .in_valid(in_valid), .out_valid(out_valid)", fmt, args;
  int lsb = bits;
  for (int id : g.inputs()) {
    const rtl::Node& n = g.node(id);
    lsb -= n.fmt.w;
    ports += ", ." + n.port + "(cur[" + std::to_string(lsb + n.fmt.w - 1) + ":" + std::to_string(lsb) + "])";
  }
  for (int id : g.outputs()) {
    const rtl::Node& n = g.node(id);
    tb << "  wire [" << n.fmt.w - 1 << ":0] " << n.port << ";\n";
    ports += ", ." + n.port + "(" + n.port + ")";
    fmt += std::string(fmt.empty() ? "" : " ") + "%h";
    args += ", " + n.port;
  }
  tb << "  " << top << " dut(" << ports << ");\n  integer i;\n  always #1 clk = ~clk;\n"
     << "  always @(posedge clk) if (out_valid) $display(\"" << fmt << "\"" << args << ");\n"
     << "  initial begin\n    $readmemh(\"" << vectors << "\", v);\n    @(negedge clk) rst = 0;\n"
     << "    for (i = 0; i < " << kVectors << "; i = i + 1) begin in_valid = 1; cur = v[i]; @(negedge clk); end\n"
     << "    in_valid = 0;\n    repeat (64) @(negedge clk);\n    $finish;\n  end\nendmodule\n";
  return tb.str();
}

// Emits g, simulates it on random and extreme inputs, and compares every output with the interpreter.
void expect_icarus_matches_interpreter(rtl::Graph g, const std::string& top) {
  const auto dir = testing_support::scratch_dir("icarus_" + top);
  const rtl::Schedule s = rtl::schedule(g, {5.0, {}});
  std::ofstream(dir / (top + ".v")) << rtl::emit_verilog(g, s, {top, "a hand-built graph"}).verilog;
  test_inputs::Gen gen;
  std::vector<std::vector<i128>> ins;
  std::ofstream vec(dir / "vectors.hex");
  for (int i = 0; i < kVectors; ++i) {
    std::vector<i128> in;
    rtl::u128 word = 0;  // the inputs' bits concatenated, the first input highest
    int bits = 0;
    for (int id : g.inputs()) {
      const hls::Format f = g.node(id).fmt;
      in.push_back(gen.extreme(f));
      word = (word << f.w) | (static_cast<rtl::u128>(in.back()) & ((rtl::u128{1} << f.w) - 1));
      bits += f.w;
    }
    ins.push_back(in);
    vec << hex(static_cast<i128>(word), bits) << "\n";
  }
  vec.close();
  std::ofstream(dir / "tb.v") << testbench(g, top, (dir / "vectors.hex").string());
  const std::string cmd = std::string(MPPI_IVERILOG_EXE) + " -g2012 -o " + (dir / "sim").string() + " " +
                          (dir / "tb.v").string() + " " + (dir / (top + ".v")).string() + " && vvp -n " +
                          (dir / "sim").string();
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr) << cmd;
  std::ostringstream out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out << buf;
  ASSERT_EQ(pclose(p), 0) << cmd << "\n" << out.str();
  rtl::Interpreter interp(g);
  std::istringstream lines(out.str());
  std::string line;
  int i = 0;
  while (std::getline(lines, line) && i < kVectors) {
    if (line.empty() || line.find("$finish") != std::string::npos) continue;
    std::istringstream fields(line);
    const std::vector<i128> want = interp.run(ins[static_cast<std::size_t>(i)]);
    for (std::size_t o = 0; o < g.outputs().size(); ++o) {
      std::string h;
      fields >> h;
      const rtl::Node& n = g.node(g.outputs()[o]);
      ASSERT_EQ(from_hex(h, n.fmt), want[o]) << "vector " << i << ", output " << n.port << ": " << line;
    }
    ++i;
  }
  EXPECT_EQ(i, kVectors) << out.str();
}

}  // namespace

TEST(RtlIcarus, AddSubMatchesTheInterpreterInEveryEmittedForm) {
  rtl::Graph g;
  const hls::Format fa = hls::sfix(14, 8), fb = hls::ufix(10, 0), fc = hls::sfix(9, 3);
  const int a = g.input("a", fa), b = g.input("b", fb), c = g.input("c", fc), bit = g.input("cond", rtl::kBit);
  const int cond = g.lt(c, g.constant(0, fc));
  g.output("whole", g.add_sub(cond, a, c));                                       // every bit
  const auto low_bits = [&](int x, int w) { return g.resize(x, hls::sfix(w, 8), hls::Round::kTrunc, hls::Overflow::kWrap); };
  g.output("b_above", low_bits(g.add_sub(bit, a, b), 8));  // b's bits start at bit 8: only a counts
  g.output("a_above", low_bits(g.add_sub(bit, b, a), 8));  // no a: cond ? b : -b
  g.output("low", low_bits(g.add_sub(cond, a, b), 11));
  g.output("one_bit", g.resize(g.add_sub(bit, a, a), hls::ufix(1, 8), hls::Round::kTrunc, hls::Overflow::kWrap));
  g.output("one_bit_no_a", g.resize(g.add_sub(bit, c, a), hls::ufix(1, 8), hls::Round::kTrunc, hls::Overflow::kWrap));
  g.output("rounded", g.resize(g.add_sub(cond, b, a), hls::sfix(12, 2), hls::Round::kHalfUp, hls::Overflow::kSat));
  g.verify();
  expect_icarus_matches_interpreter(g, "fused");
}
