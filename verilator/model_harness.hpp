// ModelHarness: one Verilated model with its context, its clock, a synchronous reset, a cycle
// count and a trace written only inside a window of cycles (a 10^7-cycle run dumps just the
// failing transaction), with a GTKWave view (.gtkw) beside it when asked.
// Time: with set_clock_mhz(f), cycle c's rising edge is at c periods of 1/f and its falling edge
// half a period later, in the model's time precision (1 ps unless the Verilog says otherwise),
// so a trace's time axis is real time. Without it, a period is 2 units (edges at 2c and 2c+1).
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <verilated.h>
#include "verilator/trace_view.hpp"
#include "verilator/x_random_args.hpp"
#if MPPI_TRACE_FST
#include <verilated_fst_c.h>
#include "gtkwave/fstapi.h"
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

// The trace file extension this build writes: ".fst" or ".vcd".
inline const char* trace_extension() { return MPPI_TRACE_FST ? ".fst" : ".vcd"; }

// The variables of a trace this build wrote (VCD header, or the FST hierarchy).
inline std::vector<TraceVar> read_trace_vars(const std::string& path) {
#if MPPI_TRACE_FST
  void* ctx = fstReaderOpen(path.c_str());
  if (!ctx) throw std::runtime_error(path + ": cannot read the FST trace");
  std::vector<TraceVar> vars;
  std::vector<std::string> scope;
  while (const fstHier* h = fstReaderIterateHier(ctx)) {
    if (h->htyp == FST_HT_SCOPE) {
      scope.emplace_back(h->u.scope.name);
    } else if (h->htyp == FST_HT_UPSCOPE) {
      if (!scope.empty()) scope.pop_back();
    } else if (h->htyp == FST_HT_VAR) {
      std::string full;
      for (const auto& sc : scope) full += sc + ".";
      for (const char* c = h->u.var.name; *c; ++c)
        if (*c != ' ') full += *c;  // "x0_address0 [1:0]" -> "x0_address0[1:0]"
      vars.push_back({full, h->u.var.length});
    }
  }
  fstReaderClose(ctx);
  return vars;
#else
  return read_vcd_vars(path);
#endif
}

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
    // Verilator registers a model's scopes (the assertions' names) in the thread's current
    // context: make it this model's, here and when the model goes (several models, one thread).
    Verilated::threadContextp(context_.get());
    top_ = std::make_unique<Top>(context_.get());
    Pins::clk(*top_) = 0;
    context_->time(half_period_);
    top_->eval();
  }
  ModelHarness(int argc, char** argv) : ModelHarness(std::vector<std::string>(argv, argv + argc)) {}
  ModelHarness(const ModelHarness&) = delete;
  ModelHarness& operator=(const ModelHarness&) = delete;
  ~ModelHarness() {
    try {
      close_trace();
    } catch (const std::exception&) {
      // A view that cannot be written: the trace itself is complete; nothing to do here.
    }
    top_->final();
    Verilated::threadContextp(context_.get());
    top_.reset();
  }

  Top& top() { return *top_; }
  Top* operator->() { return top_.get(); }
  VerilatedContext& context() { return *context_; }
  std::uint64_t cycle() const { return cycle_; }

  // The clock: one cycle is one period of `mhz`, in units of the context's time precision
  // (rounded to a whole, even number of units so both edges fall on units). Call before tracing.
  void set_clock_mhz(double mhz) {
    if (!(mhz > 0)) throw std::invalid_argument("clock frequency must be positive");
    const double units_per_second = std::pow(10.0, -static_cast<double>(context_->timeprecision()));
    const auto half = static_cast<std::uint64_t>(std::llround(units_per_second / (mhz * 1e6) / 2));
    half_period_ = std::max<std::uint64_t>(half, 1);
  }
  std::uint64_t period() const { return 2 * half_period_; }  // time units per cycle
  // The time of cycle c's rising edge.
  std::uint64_t edge_time(std::uint64_t c) const { return c * period(); }

  // The two halves of tick(), for testbenches that drive inputs between the edges.
  void posedge() {
    ++cycle_;
    if (!tracing() && cycle_ >= from_ && cycle_ <= to_) open_trace();
    context_->time(edge_time(cycle_));
    Pins::clk(*top_) = 1;
    top_->eval();
    dump();
  }
  void settle() {
    context_->time(edge_time(cycle_) + half_period_);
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

  // Trace cycles [from, to] (times edge_time(from) .. the falling edge of `to`) into `file`; a
  // window already under way opens at once. One window at a time: a new one closes the current
  // file. Throws std::invalid_argument for an empty window or a file whose extension is not
  // this build's format, std::runtime_error for a file that cannot be written (checked now,
  // not when the window opens).
  void trace_window(std::string file, std::uint64_t from, std::uint64_t to = std::numeric_limits<std::uint64_t>::max(),
                    TraceOptions options = {}) {
    close_trace();
    if (to < from)
      throw std::invalid_argument("trace window " + std::to_string(from) + ".." + std::to_string(to) + " is empty");
    if (std::filesystem::path(file).extension() != trace_extension())
      throw std::invalid_argument(file + ": this model writes " + std::string(trace_extension() + 1) +
                                  " traces; name the file *" + trace_extension());
    if (options.depth == 0) options.depth = MPPI_TRACE_DEPTH;
    if (options.depth < 1 || options.depth > MPPI_TRACE_DEPTH)
      throw std::invalid_argument("trace depth " + std::to_string(options.depth) + " outside 1.." +
                                  std::to_string(MPPI_TRACE_DEPTH) + " (the depth this model was built with)");
    {
      std::ofstream probe(file, std::ios::app);
      if (!probe) throw std::runtime_error(file + ": cannot write the trace (" + std::strerror(errno) + ")");
    }
    std::filesystem::remove(file);  // no stale file: the trace exists only once its window opened
    file_ = std::move(file);
    from_ = from;
    to_ = to;
    options_ = std::move(options);
    opened_ = false;
    if (cycle_ >= from_ && cycle_ <= to_) {
      open_trace();
      dump();
    }
  }
  void close_trace() {
    if (tracing()) {
      trace_->close();
      if (options_.view) write_view();
    }
    from_ = std::numeric_limits<std::uint64_t>::max();
  }
  bool tracing() const { return trace_ && trace_->isOpen(); }
  // The window opened (so the file was written) since the last trace_window().
  bool trace_written() const { return opened_; }

 private:
  void open_trace() {
    // Registered on first use, so runs that never trace pay nothing for it.
    if (!trace_) {
      trace_ = std::make_unique<TraceFile>();
      top_->trace(trace_.get(), options_.depth);
    }
    trace_->open(file_.c_str());
    if (!trace_->isOpen()) throw std::runtime_error(file_ + ": cannot write the trace");
    opened_ = true;
    window_start_ = context_->time();
  }
  void write_view() {
    const std::string abs = std::filesystem::absolute(file_).string();
    const std::string text = gtkw_text(abs, read_trace_vars(file_), *options_.view, window_start_);
    std::ofstream out(gtkw_path(file_));
    out << text;
    if (!out) throw std::runtime_error(gtkw_path(file_) + ": cannot write the GTKWave view");
  }
  void dump() {
    if (tracing()) trace_->dump(context_->time());
  }

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Top> top_;
  std::unique_ptr<TraceFile> trace_;
  std::string file_;
  TraceOptions options_;
  bool opened_ = false;
  std::uint64_t window_start_ = 0;
  std::uint64_t half_period_ = 1;
  std::uint64_t from_ = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t to_ = 0;
  std::uint64_t cycle_ = 0;
};

}  // namespace mppi::vl
