// The plugin side of AccelModel: one Verilated mppi_accel (class Vmppi_accel, whatever design
// it came from) in a vl::ModelHarness, with its ports copied to and from AccelPins around every
// eval. Compiled once per design by build_accel_plugin.sh; MPPI_ACCEL_INFO names the generator's
// info struct when there is one.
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
  }
  void settle() override {
    copy_in();
    h_.settle();
    copy_out();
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

 private:
  void copy_in() {
    Vmppi_accel& t = h_.top();
    t.ap_rst = pins_.ap_rst;
    t.ap_start = pins_.ap_start;
    t.x0_q0 = pins_.x0_q0;
    t.u_in_q0 = pins_.u_in_q0;
    t.xref_q0 = pins_.xref_q0;
    t.seed = pins_.seed;
    t.step = pins_.step;
  }
  void copy_out() {
    const Vmppi_accel& t = h_.top();
    pins_.ap_done = t.ap_done;
    pins_.ap_idle = t.ap_idle;
    pins_.ap_ready = t.ap_ready;
    pins_.x0_address0 = t.x0_address0;
    pins_.x0_ce0 = t.x0_ce0;
    pins_.u_in_address0 = t.u_in_address0;
    pins_.u_in_ce0 = t.u_in_ce0;
    pins_.xref_address0 = t.xref_address0;
    pins_.xref_ce0 = t.xref_ce0;
    pins_.u_out_address0 = t.u_out_address0;
    pins_.u_out_ce0 = t.u_out_ce0;
    pins_.u_out_we0 = t.u_out_we0;
    pins_.u_out_d0 = t.u_out_d0;
    pins_.j_min = t.j_min;
    pins_.j_min_ap_vld = t.j_min_ap_vld;
    pins_.weight_sum = t.weight_sum;
    pins_.weight_sum_ap_vld = t.weight_sum_ap_vld;
    pins_.health = t.health;
    pins_.health_ap_vld = t.health_ap_vld;
    pins_.u0_steer = t.u0_steer;
    pins_.u0_steer_ap_vld = t.u0_steer_ap_vld;
    pins_.u0_accel = t.u0_accel;
    pins_.u0_accel_ap_vld = t.u0_accel_ap_vld;
  }

  mppi::vl::ModelHarness<Vmppi_accel> h_;
  AccelInfo info_;
  AccelPins pins_;
};

}  // namespace

extern "C" __attribute__((visibility("default"))) void mppi_accel_create(std::unique_ptr<mppi::vl::AccelModel>* out,
                                                                        int argc, const char* const* argv) {
  *out = std::make_unique<VerilatedAccel>(std::vector<std::string>(argv, argv + argc));
}
