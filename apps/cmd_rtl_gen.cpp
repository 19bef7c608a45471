// mppi rtl-gen: the accelerator's top level mppi_accel.v (rtl_gen/ACCELERATOR.md) and its
// datapath modules as Verilog for a profile, lane count and clock, their schedule report, and
// the latency model with the emitted module's exact cycle count as JSON.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "apps/common_options.hpp"
#include "apps/csim/csim_controller.hpp"
#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"
#include "common/atomic_file.hpp"
#include "rtl_gen/codegen/accelerator.hpp"
#include "rtl_gen/codegen/emit_datapaths.hpp"
#include "rtl_gen/schedule/latency_model.hpp"

namespace mppi::cli {
void register_rtl_gen(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::vector<std::string> kernel;
    int lanes = 4;
    double period = 5.0;
    std::string out = "rtl-out";
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("rtl-gen", "write the top level mppi_accel and its datapath modules (Verilog), schedule report and latency model");
  o->params.add_to(*cmd);
  cmd->add_option("--kernel", o->kernel, "format knob, e.g. state=12 (state, control, cost, weight, cordic)");
  cmd->add_option("--lanes", o->lanes, "rollout lanes P")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--period", o->period, "target clock period, ns")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->callback([o] {
    const Params p = o->params.resolve();
    const hls::KernelParams kp = kernel_params(p, o->lanes, hls::make_formats(parse_knobs(o->kernel)));
    std::filesystem::create_directories(o->out);
    const rtl::AcceleratorBuild acc = rtl::emit_accelerator(kp, o->out, o->period);
    std::vector<rtl::EmittedDatapath> modules = acc.datapaths;
    modules.push_back(acc.tail);
    modules.push_back(acc.tail_word);
    const rtl::ModuleDepths d = acc.depths;
    nlohmann::json jm = nlohmann::json::object();
    std::printf("| %-9s | %6s | %7s | %13s | %11s |\n", "module", "nodes", "latency", "register bits", "critical ns");
    std::printf("|-----------|--------|---------|---------------|-------------|\n");
    for (const auto& e : modules) {
      const auto& s = e.build.schedule;
      std::printf("| %-9s | %6zu | %7d | %13lld | %11.3f |\n", e.build.name.c_str(), e.build.graph.size(), s.latency,
                  static_cast<long long>(e.emitted.register_bits), s.critical_ns);
      jm[e.build.name] = {{"nodes", e.build.graph.size()}, {"latency", s.latency},
                          {"register_bits", e.emitted.register_bits}, {"critical_ns", s.critical_ns}};
    }
    const rtl::LatencyModel& m = acc.model;
    std::printf("\nlatency model (top level of rtl_gen/ACCELERATOR.md):\n  %s\n", m.formula.c_str());
    std::printf("  K=%d N=%d P=%d G=%d: load %lld + rollout %lld + weighting %lld + update %lld (tail %d + tail_word %d)\n",
                m.K, m.N, m.P, m.G, m.load, m.rollout, m.weighting, m.update, d.tail, d.tail_word);
    std::printf("  predicted %lld cycles = %.2f us at %.0f MHz; lane utilisation %.1f%%; target <= %.0f cycles: %s\n",
                m.total, m.total * o->period / 1000.0, 1000.0 / o->period, 100.0 * m.lane_utilisation, m.target,
                m.total <= m.target ? "met" : "MISSED");
    std::printf("  mppi_accel.v as emitted: %lld cycles ap_start -> ap_done = %s\n", acc.cycles, acc.cycles_formula.c_str());
    const nlohmann::json j = {
        {"profile", o->params.profile}, {"K", m.K}, {"N", m.N}, {"P", m.P}, {"period_ns", o->period},
        {"modules", jm},
        {"latency_model",
         {{"formula", m.formula}, {"G", m.G}, {"groups", m.groups}, {"load", m.load}, {"rollout", m.rollout},
          {"weighting", m.weighting}, {"update", m.update}, {"tail", d.tail}, {"tail_word", d.tail_word}, {"total_cycles", m.total},
          {"lane_utilisation", m.lane_utilisation}, {"target_cycles", m.target}}},
        {"top_level",
         {{"module", "mppi_accel"}, {"file", "mppi_accel.v"}, {"cycles", acc.cycles}, {"cycles_formula", acc.cycles_formula},
          {"lint_waivers", acc.lint_waivers}}}};
    write_file_atomic(o->out + "/latency_model.json", j.dump(1) + "\n");
    std::printf("wrote %s: mppi_accel.v, %zu modules, schedule.txt, schedule.json, latency_model.json\n", o->out.c_str(),
                modules.size());
  });
}

}  // namespace mppi::cli
