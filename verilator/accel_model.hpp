// AccelModel: the Verilated mppi_accel behind a plain interface, so the testbench and the `mppi`
// program compile without Verilator headers and load any build of the design at run time: the
// generated ci and paper designs, Verilog from elsewhere (-DMPPI_RTL_DIR) or a mutant. Each build
// is a plugin (a shared object made by build_accel_plugin.sh) exporting mppi_accel_create().
//
// The pins are the design's ports (hls/accel_interface.hpp, the list the generator's port list
// also comes from) as plain members named like the ports, so uvm_lite's bus adapters
// (vitis_buses.hpp) work on AccelPins as on a Verilated top.
// Inputs written here reach the model at the next posedge()/settle(); outputs are the values
// after the last of them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hls/accel_interface.hpp"
#include "verilator/trace_view.hpp"
#include "verilator/x_random_args.hpp"

namespace mppi::vl {

// Generated from hls/accel_interface.hpp's port list (MPPI_ACCEL_PINS): every port but the
// clock, one bit as bool and wider ports as 64-bit words; ap_rst starts asserted, the rest at 0.
struct AccelPins {
#define MPPI_ACCEL_PIN_(name, dir, role, width)                      \
  ::mppi::hls::accel::PinType<::mppi::hls::accel::Width::width> name = \
      ::mppi::hls::accel::pin_initial(::mppi::hls::accel::Role::role);
  MPPI_ACCEL_PINS(MPPI_ACCEL_PIN_)
#undef MPPI_ACCEL_PIN_
};

// The clock assumed for Verilog from elsewhere, whose info header does not give one: the
// generator's target (5 ns).
inline constexpr double kAssumedClockMhz = 200.0;

// What the build knows of the design: its sizes, clock and the generator's cycle counts (0 when
// the Verilog came from elsewhere without an info header).
struct AccelInfo {
  std::string design;  // e.g. "paper", or the RTL directory
  int K = 0, N = 0, P = 0, G = 0;
  long long cycles = 0;        // the generated FSM's ap_start -> ap_done
  long long model_cycles = 0;  // rtl_gen's latency model
  double clock_mhz = kAssumedClockMhz;  // the clock the design was generated for
  bool fst = false;            // traces are FST (else VCD)
  bool coverage = false;       // built with Verilator --coverage (write_coverage)
  int trace_depth = 99;        // the deepest trace the build allows (TraceOptions::depth)
  int threads = 1;             // Verilator --threads
  // The lane count for the C simulation's parameters: the design's, or any (4) when unknown,
  // since the kernel's results do not depend on it (hls/update_datapath.hpp).
  int lanes() const { return P > 0 ? P : 4; }
};

class AccelModel {
 public:
  virtual ~AccelModel() = default;
  virtual const AccelInfo& info() const = 0;
  virtual AccelPins& pins() = 0;
  // The rising edge of the next cycle (cycle() increments), and the falling edge after it; the
  // pins are copied in before and out after each.
  virtual void posedge() = 0;
  virtual void settle() = 0;
  // ap_rst held over `cycles` rising edges.
  virtual void reset(unsigned cycles) = 0;
  virtual std::uint64_t cycle() const = 0;
  // Trace cycles [from, to] into file (vl::ModelHarness::trace_window: time in periods of
  // info().clock_mhz; throws on an unwritable file, an empty window, a depth past the build's or
  // an extension other than the plugin's format), with options.view written beside it.
  virtual void trace_window(const std::string& file, std::uint64_t from, std::uint64_t to,
                            const TraceOptions& options = {}) = 0;
  virtual void close_trace() = 0;
  // The window opened since the last trace_window(), so the file exists.
  virtual bool trace_written() const = 0;
  // Verilator's coverage counters so far into `file` (a coverage build, info().coverage; else
  // throws std::logic_error).
  virtual void write_coverage(const std::string& file) = 0;
  // A bare eval of the model with no pin copies: the baseline of the testbench-overhead figure.
  virtual void bare_cycle() = 0;
  // The first of the design's own assertions that failed (a Verilog assert, $error or $stop;
  // the plugins are built with Verilator --assert) as "file:line (its source line's comment)";
  // empty while none has. Read it
  // after each posedge() or settle(): that is the cycle it failed in. The first failure turns
  // the model's assertions off, so one fault prints one message.
  virtual const std::string& assertion_failure() const = 0;
};

// Loads the plugin at `path` and makes a model; `args` go to the VerilatedContext before the
// model exists (e.g. vl::x_random_args(seed)). Throws std::runtime_error naming the file.
std::unique_ptr<AccelModel> load_accel_model(const std::string& path, const std::vector<std::string>& args = {});

// The plugin of a design built with the project ("ci", "paper", "external" with -DMPPI_RTL_DIR),
// or `name` itself when it names a file.
std::string accel_plugin_path(const std::string& name);
// The designs this build made, in the order configured.
std::vector<std::string> built_accel_designs();

}  // namespace mppi::vl

// The one symbol a plugin exports; sets *out.
extern "C" void mppi_accel_create(std::unique_ptr<mppi::vl::AccelModel>* out, int argc, const char* const* argv);
