// The whole flow for the kernel's datapaths: trace -> passes -> split slow multiplies -> passes
// -> schedule -> emit, and the files mppi-rtl-gen-datapaths writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hls/kernel_params.hpp"
#include "rtl_gen/codegen/verilog_emitter.hpp"
#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/schedule/delay_model.hpp"
#include "rtl_gen/schedule/schedule.hpp"

namespace mppi::rtl {

// noise, rollout, weight, seed (datapaths.hpp).
const std::vector<std::string>& datapath_names();

struct DatapathBuild {
  std::string name;
  std::size_t traced_nodes = 0;     // as traced
  std::size_t optimised_nodes = 0;  // after the default passes
  std::size_t split_multiplies = 0;  // multiplies wider than one DSP, split into tiles
  std::size_t split_resizes = 0;     // rounding + saturating resizes too slow for one stage
  std::size_t compares_by_difference = 0;  // comparisons that became sign tests of a difference
  std::size_t fused_add_subtracts = 0;     // selects of a + b and a - b that became one add_sub
  Graph graph;                       // scheduled
  Schedule schedule;
};

// name: one of datapath_names() or "tail" (trace_tail, emitted with the top level:
// accelerator.hpp). std::invalid_argument for an unknown name, or (from schedule) a node slower than the period.
DatapathBuild build_datapath(const std::string& name, const hls::KernelParams& kp, double period_ns,
                             const DelayModel& model = {});

struct EmittedDatapath {
  DatapathBuild build;
  EmitResult emitted;
};

// Every datapath of datapath_names(), built and emitted (the trees and their text), nothing written.
std::vector<EmittedDatapath> build_datapaths(const hls::KernelParams& kp, double period_ns);

// Writes <name>.v and <name><suffix>_ports.h (verilator_ports.hpp) for every datapath,
// schedule.txt (dump_schedule of each) and schedule.json (per datapath: nodes, stages, latency,
// register bits) into out_dir, each only if its content changed (so that dependent builds stay
// up to date without rebuilding).
void write_datapaths(const std::vector<EmittedDatapath>& all, const std::filesystem::path& out_dir, double period_ns,
                     const std::string& model_suffix = "");

// build_datapaths, then write_datapaths.
std::vector<EmittedDatapath> emit_datapaths(const hls::KernelParams& kp, const std::filesystem::path& out_dir,
                                            double period_ns, const std::string& model_suffix = "");

}  // namespace mppi::rtl
