#include "rtl_gen/codegen/emit_datapaths.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "rtl_gen/codegen/verilator_ports.hpp"
#include "rtl_gen/passes/compare_by_difference.hpp"
#include "rtl_gen/passes/fuse_add_subtract.hpp"
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/passes/split_multiplies.hpp"
#include "rtl_gen/passes/split_resizes.hpp"
#include "rtl_gen/trace/datapaths.hpp"

namespace mppi::rtl {
namespace {

Graph trace(const std::string& name, const hls::KernelParams& kp) {
  if (name == "noise") return trace_noise(kp);
  if (name == "rollout") return trace_rollout(kp);
  if (name == "weight") return trace_weight(kp);
  if (name == "seed") return trace_seed(kp);
  if (name == "tail") return trace_tail(kp);  // not in datapath_names(): the top level emits them
  if (name == "tail_word") return trace_tail_word(kp);
  throw std::invalid_argument("unknown datapath '" + name + "'");
}

const char* description(const std::string& name) {
  if (name == "noise") return "one noise_pair (two xorshift32 steps, Box-Muller: -2 ln, sqrt, CORDIC)";
  if (name == "rollout") return "one rollout_step (bicycle model step and stage cost)";
  if (name == "weight") return "trajectory_weight: exp(-(J - Jmin) / lambda)";
  return "trajectory_state: the PRNG state of trajectory k at noise step `step`";
}

}  // namespace

const std::vector<std::string>& datapath_names() {
  static const std::vector<std::string> names = {"noise", "rollout", "weight", "seed"};
  return names;
}

DatapathBuild build_datapath(const std::string& name, const hls::KernelParams& kp, double period_ns, const DelayModel& model) {
  DatapathBuild b;
  b.name = name;
  b.graph = trace(name, kp);
  b.traced_nodes = b.graph.size();
  run_default_pipeline(b.graph);
  b.optimised_nodes = b.graph.size();
  const PassStats split = split_wide_multiplies(b.graph, {model});
  b.split_multiplies = split.rewrites;
  if (split.rewrites > 0) run_default_pipeline(b.graph);  // fold the constants' pieces, merge shared ones
  b.compares_by_difference = compare_by_difference(b.graph).rewrites;
  if (b.compares_by_difference > 0) run_default_pipeline(b.graph);  // one zero constant per format
  b.fused_add_subtracts = fuse_add_subtract(b.graph).rewrites;
  // Every node must fit a stage even when its operand comes out of a slow register (a DSP's or a
  // shift register's): resizes slower than that are split.
  b.split_resizes =
      split_slow_resizes(b.graph, stage_budget_ns(period_ns, model) - slowest_register_ns(model), model).rewrites;
  b.schedule = schedule(b.graph, {period_ns, model});
  return b;
}

std::vector<EmittedDatapath> build_datapaths(const hls::KernelParams& kp, double period_ns) {
  std::vector<EmittedDatapath> all;
  for (const std::string& name : datapath_names()) {
    EmittedDatapath e{build_datapath(name, kp, period_ns), {}};
    e.emitted = emit_verilog(e.build.graph, e.build.schedule, {name, description(name)});
    all.push_back(std::move(e));
  }
  return all;
}

void write_datapaths(const std::vector<EmittedDatapath>& all, const std::filesystem::path& out_dir, double period_ns,
                     const std::string& model_suffix) {
  std::filesystem::create_directories(out_dir);
  std::string text;
  nlohmann::json js;
  js["clock_period_ns"] = period_ns;
  js["delay_model"] = "rtl_gen/schedule/delay_model.hpp: calibrated to Yosys sta of 7-series cells (no routing): an open estimate";
  for (const EmittedDatapath& e : all) {
    const std::string& name = e.build.name;
    const Graph& g = e.build.graph;
    const Schedule& s = e.build.schedule;
    write_if_changed(out_dir / (name + ".v"), e.emitted.verilog);
    write_if_changed(out_dir / (name + model_suffix + "_ports.h"), emit_verilator_ports(g, s, name, model_suffix));
    text += "#### " + name + "\n" + dump_schedule(g, s) + "\n";
    nlohmann::json d;
    d["traced_nodes"] = e.build.traced_nodes;
    d["optimised_nodes"] = e.build.optimised_nodes;
    d["split_multiplies"] = e.build.split_multiplies;
    d["split_resizes"] = e.build.split_resizes;
    d["compares_by_difference"] = e.build.compares_by_difference;
    d["fused_add_subtracts"] = e.build.fused_add_subtracts;
    d["nodes"] = g.size();
    d["stages"] = s.stages;
    d["latency_cycles"] = s.latency;
    d["critical_path_ns"] = std::round(s.critical_ns * 1000.0) / 1000.0;
    d["predicted_arrival_ns"] = std::round(s.arrival_ns * 1000.0) / 1000.0;
    d["register_bits"] = s.register_bits;
    d["register_bits_emitted"] = e.emitted.register_bits;
    d["valid_bits"] = s.valid_bits;
    int dsp = 0;  // DSP tiles by the delay model's tiling rule (full products: an upper bound)
    for (const Node& n : g.nodes())
      if (n.op == Op::kMul) dsp += mul_tiling(g, n.id).tiles();
    d["dsp_tiles"] = dsp;
    d["wires_emitted"] = e.emitted.wires;
    d["nodes_not_emitted"] = e.emitted.not_emitted;
    d["lint_waivers"] = e.emitted.lint_waivers;
    nlohmann::json per_stage = nlohmann::json::array();
    for (int st = 0; st < s.stages; ++st) {
      std::size_t count = 0;
      for (const Node& n : g.nodes()) count += n.stage == st;
      per_stage.push_back(count);
    }
    d["nodes_per_stage"] = per_stage;
    js["datapaths"][name] = d;
  }
  write_if_changed(out_dir / "schedule.txt", text);
  write_if_changed(out_dir / "schedule.json", js.dump(2) + "\n");
}

std::vector<EmittedDatapath> emit_datapaths(const hls::KernelParams& kp, const std::filesystem::path& out_dir, double period_ns,
                                            const std::string& model_suffix) {
  std::vector<EmittedDatapath> all = build_datapaths(kp, period_ns);
  write_datapaths(all, out_dir, period_ns, model_suffix);
  return all;
}

}  // namespace mppi::rtl
