// The plugin side of AccelModel: one Verilated mppi_accel (class Vmppi_accel, whatever design
// it came from) in a vl::ModelHarness, with its ports copied to and from AccelPins around every
// eval. Compiled once per design by build_accel_plugin.sh; MPPI_ACCEL_INFO names the generator's
// info struct when there is one.
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "Vmppi_accel.h"
#include "verilator/accel_model.hpp"
#include "verilator/model_harness.hpp"

#ifdef MPPI_ACCEL_INFO_HEADER
#include MPPI_ACCEL_INFO_HEADER
#endif
#ifndef MPPI_ACCEL_DESIGN
#define MPPI_ACCEL_DESIGN "unnamed"
#endif
#ifndef MPPI_ACCEL_THREADS
#define MPPI_ACCEL_THREADS 1
#endif

namespace {

// The last failed assertion on this thread (vl_stop below), until the model that ran it
// takes it after its eval. Verilator runs vl_stop on the thread that called eval.
thread_local std::string t_failed_assertion;

// What the failed assertion's source line says of it: its trailing comment (the generated top
// writes what each check means there), or the statement itself; "" when the file is gone.
std::string source_note(const char* filename, int linenum) {
  std::ifstream in(filename ? filename : "");
  std::string line;
  for (int i = 0; i < linenum; ++i)
    if (!std::getline(in, line)) return "";
  const std::size_t comment = line.find("//");
  std::string note = comment == std::string::npos ? line : line.substr(comment + 2);
  note.erase(0, note.find_first_not_of(" \t"));
  note.erase(note.find_last_not_of(" \t\r") + 1);
  return note;
}

}  // namespace

// Verilator's runtime here is built with VL_USER_STOP (build_accel_plugin.sh), so a failed
// assertion ($error, $stop) comes here instead of aborting the process: the testbench reports it
// as a failure of the run (AccelModel::assertion_failure).
void vl_stop(const char* filename, int linenum, const char* /*hier*/) {
  if (!t_failed_assertion.empty()) return;
  t_failed_assertion = std::string(filename && filename[0] ? filename : "(unknown file)") + ":" + std::to_string(linenum);
  const std::string note = source_note(filename, linenum);
  if (!note.empty()) t_failed_assertion += " (" + note + ")";
}

namespace {

using mppi::vl::AccelInfo;
using mppi::vl::AccelPins;

AccelInfo design_info() {
  AccelInfo i;
  i.design = MPPI_ACCEL_DESIGN;
#ifdef MPPI_ACCEL_INFO
  i.K = MPPI_ACCEL_INFO::kK;
  i.N = MPPI_ACCEL_INFO::kN;
  i.P = MPPI_ACCEL_INFO::kP;
  i.G = MPPI_ACCEL_INFO::kG;
  i.cycles = MPPI_ACCEL_INFO::kCycles;
  i.model_cycles = MPPI_ACCEL_INFO::kModelCycles;
  i.clock_mhz = MPPI_ACCEL_INFO::kClockMhz;
#endif
  i.fst = MPPI_TRACE_FST != 0;
  i.coverage = VM_COVERAGE != 0;
  i.trace_depth = MPPI_TRACE_DEPTH;
  i.threads = MPPI_ACCEL_THREADS;
  return i;
}

class VerilatedAccel final : public mppi::vl::AccelModel {
 public:
  explicit VerilatedAccel(const std::vector<std::string>& args) : h_(args), info_(design_info()) {
    h_.set_clock_mhz(info_.clock_mhz);
    copy_out();
  }

  const AccelInfo& info() const override { return info_; }
  AccelPins& pins() override { return pins_; }
  void posedge() override {
    copy_in();
    h_.posedge();
    copy_out();
    take_assertion_failure();
  }
  void settle() override {
    copy_in();
    h_.settle();
    copy_out();
    take_assertion_failure();
  }
  void reset(unsigned cycles) override {
    pins_.ap_rst = true;
    for (unsigned i = 0; i < cycles; ++i) {
      posedge();
      settle();
    }
    pins_.ap_rst = false;
    copy_in();
    h_.top().eval();
    copy_out();
  }
  std::uint64_t cycle() const override { return h_.cycle(); }
  void trace_window(const std::string& file, std::uint64_t from, std::uint64_t to,
                    const mppi::vl::TraceOptions& options) override {
    h_.trace_window(file, from, to, options);
  }
  void close_trace() override { h_.close_trace(); }
  bool trace_written() const override { return h_.trace_written(); }
  void write_coverage(const std::string& file) override {
#if VM_COVERAGE
    h_.context().coveragep()->write(file.c_str());
#else
    throw std::logic_error("design '" + info_.design + "' is not a coverage build (" + file + ")");
#endif
  }
  void bare_cycle() override { h_.tick(); }
  const std::string& assertion_failure() const override { return assertion_failure_; }

 private:
  // The pins of hls/accel_interface.hpp: inputs to the model, outputs from it.
  void copy_in() {
    Vmppi_accel& t = h_.top();
#define MPPI_COPY_IN_(name, dir, role, width) MPPI_ACCEL_IF_##dir##_IN(t.name = pins_.name;)
    MPPI_ACCEL_PINS(MPPI_COPY_IN_)
#undef MPPI_COPY_IN_
  }
  void copy_out() {
    const Vmppi_accel& t = h_.top();
#define MPPI_COPY_OUT_(name, dir, role, width) MPPI_ACCEL_IF_##dir##_OUT(pins_.name = t.name;)
    MPPI_ACCEL_PINS(MPPI_COPY_OUT_)
#undef MPPI_COPY_OUT_
  }

  void take_assertion_failure() {
    if (t_failed_assertion.empty()) return;
    if (assertion_failure_.empty()) {
      assertion_failure_ = t_failed_assertion;
      h_.context().assertOn(false);
    }
    t_failed_assertion.clear();
  }

  mppi::vl::ModelHarness<Vmppi_accel> h_;
  AccelInfo info_;
  std::string assertion_failure_;
  AccelPins pins_;
};

}  // namespace

extern "C" __attribute__((visibility("default"))) void mppi_accel_create(std::unique_ptr<mppi::vl::AccelModel>* out,
                                                                        int argc, const char* const* argv) {
  *out = std::make_unique<VerilatedAccel>(std::vector<std::string>(argv, argv + argc));
}
