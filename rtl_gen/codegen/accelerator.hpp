// The top level `mppi_accel` of rtl_gen/ACCELERATOR.md: a Verilog template filled with one
// configuration's sizes, formats, constants and the scheduled depths of the datapath modules it
// instantiates (seed, noise, rollout, weight from emit_datapaths, and stage 4's tail).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hls/kernel_params.hpp"
#include "rtl_gen/codegen/emit_datapaths.hpp"
#include "rtl_gen/schedule/latency_model.hpp"

namespace mppi::rtl {

struct AcceleratorBuild {
  std::vector<EmittedDatapath> datapaths;  // seed, noise, rollout, weight (emit_datapaths order)
  EmittedDatapath tail;                    // trace_tail
  ModuleDepths depths;                     // their latencies (tail: the traced one)
  LatencyModel model;                      // predict_latency with these depths (ACCELERATOR.md)
  long long cycles = 0;                    // ap_start -> ap_done of the emitted module, exactly
  std::string cycles_formula;              // how `cycles` is made up
  std::size_t lint_waivers = 0;            // declarations in lint_off UNUSEDSIGNAL (dropped product bits)
  std::string verilog;                     // mppi_accel.v
};

// Writes the datapath modules (emit_datapaths), tail.v, tail_ports.h, mppi_accel.v and
// mppi_accel<suffix>_info.h (struct mppi_accel<suffix>_info: K, N, P, G, kCycles, kModelCycles,
// for testbenches) into out_dir, each only when changed, and returns the build. kp.validate()
// first; the module's interface and phases are ACCELERATOR.md's.
AcceleratorBuild emit_accelerator(const hls::KernelParams& kp, const std::filesystem::path& out_dir, double period_ns,
                                  const std::string& suffix = "");

}  // namespace mppi::rtl
