// The top level `mppi_accel` of rtl_gen/ACCELERATOR.md, built as a syntax tree (vast.hpp) by
// one emitter per phase (accel_layout.hpp: load, seed and noise, rollout lanes, running minimum,
// weighting, lane-sum tree, tail and writes, FSM) from one configuration's sizes, formats,
// constants and the scheduled depths of the datapath modules it instantiates (seed, noise,
// rollout, weight from emit_datapaths, and stage 4's tail). Its ports come from
// hls/accel_interface.hpp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hls/kernel_params.hpp"
#include "rtl_gen/codegen/emit_datapaths.hpp"
#include "rtl_gen/codegen/vast.hpp"
#include "rtl_gen/schedule/latency_model.hpp"

namespace mppi::rtl {

struct AcceleratorBuild {
  std::vector<EmittedDatapath> datapaths;  // seed, noise, rollout, weight (emit_datapaths order)
  EmittedDatapath tail;                    // trace_tail: 1/S and health, once per transaction
  EmittedDatapath tail_word;               // trace_tail_word: one word of the update, streamed
  ModuleDepths depths;                     // their latencies
  LatencyModel model;                      // predict_latency with these depths (ACCELERATOR.md)
  long long cycles = 0;                    // ap_start -> ap_done of the emitted module, exactly
  std::string cycles_formula;              // how `cycles` is made up
  std::size_t lint_waivers = 0;            // declarations in lint_off UNUSEDSIGNAL (dropped product bits)
  vast::Module top;                        // mppi_accel
  std::string verilog;                     // mppi_accel.v: print(top)
  std::string info_name;                   // mppi_accel<suffix>_info.h
  std::string info_header;                 // its text
};

// The whole design in memory, nothing written: the datapath modules and tail as built by
// build_datapaths, the top level and its info header (struct mppi_accel<suffix>_info: K, N, P,
// G, kCycles, kModelCycles, kClockMhz, for testbenches). kp.validate() first; the module's
// interface and phases are ACCELERATOR.md's.
AcceleratorBuild build_accelerator(const hls::KernelParams& kp, double period_ns, const std::string& suffix = "");

// build_accelerator, then writes the datapath modules (write_datapaths), tail.v, tail_word.v, their _ports.h,
// mppi_accel.v and the info header into out_dir, each only when changed.
AcceleratorBuild emit_accelerator(const hls::KernelParams& kp, const std::filesystem::path& out_dir, double period_ns,
                                  const std::string& suffix = "");

}  // namespace mppi::rtl
