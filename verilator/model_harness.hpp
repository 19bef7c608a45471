// ModelHarness: one Verilated model with its context, its clock, a synchronous reset, a cycle
// count and a trace written only inside a window of cycles (a 10^7-cycle run dumps just the
// failing transaction). Time: the rising edge of cycle c is at 2c, the falling edge at 2c+1
// (units of the model's time precision).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <verilated.h>
#include "verilator/x_random_args.hpp"
#if MPPI_TRACE_FST
#include <verilated_fst_c.h>
#else
#include <verilated_vcd_c.h>
#endif

namespace mppi::vl {

// mppi_verilate() compiles exactly one of the two in (Verilator cannot have both in one model).
#if MPPI_TRACE_FST
using TraceFile = VerilatedFstC;
#else
using TraceFile = VerilatedVcdC;
#endif

#ifndef MPPI_TRACE_DEPTH
#define MPPI_TRACE_DEPTH 99
#endif

// Clock and reset pins; the default is the Vitis names (ap_clk, ap_rst active high).
struct VitisPins {
  template <class Top> static auto& clk(Top& t) { return t.ap_clk; }
  template <class Top> static auto& rst(Top& t) { return t.ap_rst; }
  static constexpr bool rst_active_high = true;
};

template <class Top, class Pins = VitisPins>
class ModelHarness {
 public:
  // args go to the context before the model exists: +verilator+seed+N and +verilator+rand+reset+N
  // act on the initial values the model's constructor draws.
  explicit ModelHarness(const std::vector<std::string>& args = {})
      : context_(std::make_unique<VerilatedContext>()) {
    std::vector<const char*> argv{"model"};
    for (const auto& a : args) argv.push_back(a.c_str());
    context_->commandArgs(static_cast<int>(argv.size()), argv.data());
    context_->traceEverOn(true);
    top_ = std::make_unique<Top>(context_.get());
    Pins::clk(*top_) = 0;
    context_->time(1);
    top_->eval();
  }
  ModelHarness(int argc, char** argv) : ModelHarness(std::vector<std::string>(argv, argv + argc)) {}
  ModelHarness(const ModelHarness&) = delete;
  ModelHarness& operator=(const ModelHarness&) = delete;
  ~ModelHarness() {
    close_trace();
    top_->final();
  }

  Top& top() { return *top_; }
  Top* operator->() { return top_.get(); }
  VerilatedContext& context() { return *context_; }
  std::uint64_t cycle() const { return cycle_; }

  // The two halves of tick(), for testbenches that drive inputs between the edges.
  void posedge() {
    ++cycle_;
    if (!tracing() && cycle_ >= from_ && cycle_ <= to_) open_trace();
    context_->time(2 * cycle_);
    Pins::clk(*top_) = 1;
    top_->eval();
    dump();
  }
  void settle() {
    context_->time(2 * cycle_ + 1);
    Pins::clk(*top_) = 0;
    top_->eval();
    dump();
    if (tracing() && cycle_ >= to_) close_trace();
  }
  // One full clock cycle.
  void tick() {
    posedge();
    settle();
  }

  // Synchronous reset held over `cycles` rising edges, released after the last one.
  void reset(unsigned cycles) {
    if (cycles == 0) return;
    Pins::rst(*top_) = Pins::rst_active_high ? 1 : 0;
    top_->eval();
    for (unsigned i = 0; i < cycles; ++i) {
      posedge();
      if (i + 1 == cycles) Pins::rst(*top_) = Pins::rst_active_high ? 0 : 1;
      settle();
    }
  }

  // Trace cycles [from, to] (times 2*from .. 2*to+1) into `file`; a window already under way
  // opens at once. One window at a time: a new one closes the current file.
  void trace_window(std::string file, std::uint64_t from,
                    std::uint64_t to = std::numeric_limits<std::uint64_t>::max()) {
    close_trace();
    file_ = std::move(file);
    from_ = from;
    to_ = to;
    if (cycle_ >= from_ && cycle_ <= to_) {
      open_trace();
      dump();
    }
  }
  void close_trace() {
    if (tracing()) trace_->close();
    from_ = std::numeric_limits<std::uint64_t>::max();
  }
  bool tracing() const { return trace_ && trace_->isOpen(); }

 private:
  void open_trace() {
    // Registered on first use, so runs that never trace pay nothing for it.
    if (!trace_) {
      trace_ = std::make_unique<TraceFile>();
      top_->trace(trace_.get(), MPPI_TRACE_DEPTH);
    }
    trace_->open(file_.c_str());
  }
  void dump() {
    if (tracing()) trace_->dump(context_->time());
  }

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Top> top_;
  std::unique_ptr<TraceFile> trace_;
  std::string file_;
  std::uint64_t from_ = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t to_ = 0;
  std::uint64_t cycle_ = 0;
};

}  // namespace mppi::vl
