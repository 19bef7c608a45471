// The generated datapath modules (rtl_gen, in the build tree; at 5 ns and at 4 ns), Verilated,
// against the C simulation (hls, T = Fixed) and the IR interpreter, bit for bit: every edge-case and random
// vector of datapath_inputs.hpp, one per cycle (II = 1). out_valid must rise exactly `latency`
// cycles after in_valid (the schedule's), also with bubbles in the input stream and a reset
// in the middle of it.
#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "noise_4ns_ports.h"
#include "noise_ports.h"
#include "rollout_4ns_ports.h"
#include "rollout_ports.h"
#include "rtl_gen/codegen/emit_datapaths.hpp"
#include "rtl_gen/codegen/verilog_emitter.hpp"
#include "rtl_gen/ir/interpreter.hpp"
#include "seed_4ns_ports.h"
#include "seed_ports.h"
#include "tests/datapath_inputs.hpp"
#include "verilated.h"
#include "weight_4ns_ports.h"
#include "weight_ports.h"

using namespace mppi;
using rtl::i128;
using test_inputs::paper;
using test_inputs::Case;

namespace {

i128 sign_extended(uint64_t bits, int width, bool is_signed) {
  const i128 v = static_cast<i128>(bits);
  return is_signed && ((bits >> (width - 1)) & 1) != 0 ? v - (i128{1} << width) : v;
}

template <class Ports>
class Bench {
 public:
  Bench() : context_(std::make_unique<VerilatedContext>()), model_(std::make_unique<typename Ports::Model>(context_.get())) {
    model_->clk = 0;
    model_->rst = 1;
    model_->in_valid = 0;
    model_->eval();
  }
  typename Ports::Model& model() { return *model_; }
  // One cycle: inputs as set, then the rising edge.
  void tick() {
    model_->clk = 0;
    model_->eval();
    model_->clk = 1;
    model_->eval();
  }
  void set(const std::vector<i128>& in) {
    uint64_t raw[Ports::kInputs];
    for (int i = 0; i < Ports::kInputs; ++i) raw[i] = static_cast<uint64_t>(in[static_cast<std::size_t>(i)]);
    Ports::set_inputs(*model_, raw);
  }
  std::vector<i128> get() const {
    uint64_t raw[Ports::kOutputs];
    Ports::get_outputs(*model_, raw);
    std::vector<i128> out;
    for (int i = 0; i < Ports::kOutputs; ++i) out.push_back(sign_extended(raw[i], Ports::kOutputWidths[i], Ports::kOutputSigned[i]));
    return out;
  }

 private:
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<typename Ports::Model> model_;
};

std::string values(const std::vector<i128>& v) {
  std::string s;
  for (i128 x : v) {
    s += ' ';  // piecewise: GCC 12 warns falsely on " " + string
    s += rtl::raw_string(x);
  }
  return s;
}

// The module's ports and latency are the graph's and the schedule's.
template <class Ports>
void check_interface(const rtl::DatapathBuild& b) {
  const rtl::Graph& g = b.graph;
  EXPECT_EQ(Ports::kLatency, b.schedule.latency);
  EXPECT_DOUBLE_EQ(Ports::kPeriodNs, b.schedule.period_ns);
  ASSERT_EQ(static_cast<std::size_t>(Ports::kInputs), g.inputs().size());
  ASSERT_EQ(static_cast<std::size_t>(Ports::kOutputs), g.outputs().size());
  for (int i = 0; i < Ports::kInputs; ++i) {
    const rtl::Node& n = g.node(g.inputs()[static_cast<std::size_t>(i)]);
    EXPECT_EQ(Ports::kInputNames[i], rtl::port_name(n, Ports::kModule));
    EXPECT_EQ(Ports::kInputWidths[i], n.fmt.w);
    EXPECT_EQ(Ports::kInputSigned[i], n.fmt.is_signed);
  }
  for (int i = 0; i < Ports::kOutputs; ++i) {
    const rtl::Node& n = g.node(g.outputs()[static_cast<std::size_t>(i)]);
    EXPECT_EQ(Ports::kOutputNames[i], rtl::port_name(n, Ports::kModule));
    EXPECT_EQ(Ports::kOutputWidths[i], n.fmt.w);
    EXPECT_EQ(Ports::kOutputSigned[i], n.fmt.is_signed);
  }
}

// Every vector of c, one per cycle after a few idle ones; each output checked against the
// Fixed result and the interpreter's, out_valid against in_valid `latency` cycles before.
template <class Ports>
void stream(const Case& c, const rtl::DatapathBuild& b) {
  constexpr int kL = Ports::kLatency;
  constexpr int kIdle = 3;
  rtl::Interpreter interp(b.graph);
  Bench<Ports> bench;
  bench.tick();  // reset
  bench.model().rst = 0;
  const int n = static_cast<int>(c.inputs.size());
  std::size_t checked = 0, failures = 0;
  for (int t = 0; t < kIdle + n + kL; ++t) {
    const int in = t - kIdle;
    const bool valid = in >= 0 && in < n;
    bench.model().in_valid = valid ? 1 : 0;
    bench.set(valid ? c.inputs[static_cast<std::size_t>(in)] : c.inputs[static_cast<std::size_t>(t % n)]);  // idle: any data
    bench.tick();
    const int out = t - kIdle - kL + 1;  // the vector the outputs hold after this edge
    const bool expect_valid = out >= 0 && out < n;
    if (bench.model().out_valid != (expect_valid ? 1 : 0)) {
      ADD_FAILURE() << c.label << ": out_valid = " << int(bench.model().out_valid) << " after edge " << t + 1 << ", expected "
                    << expect_valid << " (latency " << kL << ")";
      if (++failures > 5) return;
    }
    if (!expect_valid) continue;
    const std::vector<i128>& in_vec = c.inputs[static_cast<std::size_t>(out)];
    const std::vector<i128> rtl_out = bench.get();
    const std::vector<i128> ir_out = interp.run(in_vec);
    const std::vector<i128>& fixed = c.expected[static_cast<std::size_t>(out)];
    if (rtl_out != fixed || ir_out != fixed) {
      ADD_FAILURE() << c.label << ", vector " << out << " (inputs" << values(in_vec) << "): Verilated" << values(rtl_out)
                    << ", interpreter" << values(ir_out) << ", Fixed" << values(fixed);
      if (++failures > 5) return;
    }
    ++checked;
  }
  EXPECT_EQ(checked, c.inputs.size());
  std::cout << c.label << ": " << checked << " vectors (" << c.edges << " edge cases) bit-exact through " << Ports::kModule
            << ".v, latency " << kL << " cycles at " << Ports::kPeriodNs << " ns\n";
}

// Random bubbles in in_valid and two resets: out_valid is in_valid delayed by exactly `latency`
// edges, cleared by rst; the data of every valid output is still right.
template <class Ports>
void bubbles_and_reset(const Case& c) {
  constexpr int kL = Ports::kLatency;
  Bench<Ports> bench;
  bench.tick();
  bench.model().rst = 0;
  std::mt19937 rng(7);
  std::deque<int> pipe(kL, 0);  // reference valid pipeline, oldest at the back; -1: no vector
  std::deque<int> index(kL, -1);
  int next = 0;
  std::size_t valid_outputs = 0;
  for (int t = 0; t < 4000; ++t) {
    const bool rst = t == 1500 || t == 1501 || t == 3000;
    const bool valid = !rst && std::uniform_int_distribution<int>(0, 9)(rng) < 7;
    const int in = valid ? next++ % static_cast<int>(c.inputs.size()) : -1;
    bench.model().rst = rst ? 1 : 0;
    bench.model().in_valid = valid ? 1 : 0;
    bench.set(c.inputs[static_cast<std::size_t>(in >= 0 ? in : t % static_cast<int>(c.inputs.size()))]);
    bench.tick();
    if (rst) {
      std::fill(pipe.begin(), pipe.end(), 0);
    } else {
      pipe.push_front(valid ? 1 : 0);
      index.push_front(in);
      pipe.pop_back();
      index.pop_back();
    }
    ASSERT_EQ(int(bench.model().out_valid), pipe.back()) << c.label << ": after edge " << t + 1;
    if (pipe.back() != 0) {
      ASSERT_EQ(bench.get(), c.expected[static_cast<std::size_t>(index.back())]) << c.label << ": after edge " << t + 1;
      ++valid_outputs;
    }
  }
  EXPECT_GT(valid_outputs, 2000u);
}

template <class Ports>
void check_module(const Case& c) {
  const rtl::DatapathBuild b = rtl::build_datapath(Ports::kModule, paper(), Ports::kPeriodNs);
  check_interface<Ports>(b);
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_GE(c.inputs.size(), test_inputs::kRandom);
  stream<Ports>(c, b);
  bubbles_and_reset<Ports>(c);
}

}  // namespace

TEST(RtlDatapaths, Noise) { check_module<noise_ports>(test_inputs::noise_case("default", paper())); }
TEST(RtlDatapaths, Rollout) { check_module<rollout_ports>(test_inputs::rollout_case("default", paper())); }
TEST(RtlDatapaths, Weight) { check_module<weight_ports>(test_inputs::weight_case("default", paper())); }
TEST(RtlDatapaths, Seed) { check_module<seed_ports>(test_inputs::seed_case("default", paper())); }

// The same modules generated for 4 ns: deeper pipelines (and a rounding resize split in two).
TEST(RtlDatapaths4ns, Noise) { check_module<noise_4ns_ports>(test_inputs::noise_case("default", paper())); }
TEST(RtlDatapaths4ns, Rollout) { check_module<rollout_4ns_ports>(test_inputs::rollout_case("default", paper())); }
TEST(RtlDatapaths4ns, Weight) { check_module<weight_4ns_ports>(test_inputs::weight_case("default", paper())); }
TEST(RtlDatapaths4ns, Seed) { check_module<seed_4ns_ports>(test_inputs::seed_case("default", paper())); }
