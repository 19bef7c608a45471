// mppi experiment: the paper's 55 closed-loop tests (5 tracks x 11 start points) for one
// controller, with progress, the paper-style table, JSON and one plot per track.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "apps/common_options.hpp"
#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"
#include "common/atomic_file.hpp"
#include "golden/svg_plot.hpp"

namespace mppi::cli {
namespace {

constexpr int kStartsPerTrack = 11;

// A counter's value by name, 0 when absent.
uint64_t counter(const ExperimentSummary& s, const std::string& name) {
  for (const auto& [n, v] : s.counters)
    if (n == name) return v;
  return 0;
}

// The paper-style table: one row per controller run here (the RTL's with its cycles per step and
// the latency they take at the design's clock), then the paper's Table I rows (its hardware, its
// tracks).
void print_table(const std::vector<std::pair<std::string, ExperimentSummary>>& rows) {
  std::printf("\n| %-24s | %5s | %7s | %14s | %14s | %15s | %11s | %16s |\n", "Controller", "Tests", "Success",
              "Avg error (cm)", "Max error (cm)", "Time/step (ms)", "Cycles/step", "Latency/step");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|%s|\n", std::string(26, '-').c_str(), std::string(7, '-').c_str(),
              std::string(9, '-').c_str(), std::string(16, '-').c_str(), std::string(16, '-').c_str(),
              std::string(17, '-').c_str(), std::string(13, '-').c_str(), std::string(18, '-').c_str());
  for (const auto& [controller, s] : rows) {
    const uint64_t steps = counter(s, "rtl.steps");
    char cycles[32] = "-", latency[32] = "-";
    if (steps > 0) {
      const double c = static_cast<double>(counter(s, "rtl.cycles")) / static_cast<double>(steps);
      std::snprintf(cycles, sizeof cycles, "%.0f", c);
      const double us = static_cast<double>(counter(s, "rtl.ps")) / static_cast<double>(steps) * 1e-6;
      std::snprintf(latency, sizeof latency, "%.2f us", us);
    }
    std::printf("| %-24s | %5d | %6.1f%% | %14.1f | %14.1f | %15.3f | %11s | %16s |\n", controller.c_str(), s.tests,
                100.0 * s.success_rate, s.mean_cross_track_cm, s.max_cross_track_cm, s.compute_mean_ms, cycles, latency);
  }
  std::printf("| %-24s | %5d | %6.1f%% | %14.1f | %14s | %15.2f | %11s | %16s |\n", "paper CPU (A78, 6 core)", 55, 93.0,
              61.6, "-", 17.37, "-", "-");
  std::printf("| %-24s | %5d | %6.1f%% | %14.1f | %14s | %15.2f | %11s | %16s |\n", "paper GPU (Orin Nano)", 55, 95.0,
              48.6, "-", 7.24, "-", "-");
  std::printf("| %-24s | %5d | %6.1f%% | %14.1f | %14s | %15.2f | %11s | %16s |\n", "paper FPGA (ZCU102)", 55, 96.0, 47.6,
              "-", 2.33, "-", "2.33 ms");
}

}  // namespace

void register_experiment(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::string tracks = default_tracks_dir();
    std::string controller = "golden";
    std::vector<std::string> kernel;
    std::string shard = "0/1";
    std::string out = "experiment-out";
    double min_success = 1.0;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("experiment", "run all closed-loop tests (every track x 11 start points)");
  o->params.add_to(*cmd);
  cmd->add_option("--tracks", o->tracks, "directory of track*.csv")->capture_default_str();
  cmd->add_option("--controller", o->controller, "golden, csim (fixed-point kernel), csim-double, rtl (the Verilated accelerator), rtl:<design>; "
                  "several, comma-separated, run one after another into one table")
      ->capture_default_str();
  cmd->add_option("--kernel", o->kernel, "csim format knob, e.g. state=12 (state, control, cost, weight, cordic)");
  cmd->add_option("--shard", o->shard, "run only shard I of N (test i goes to shard i mod N)")->capture_default_str();
  cmd->add_option("--out", o->out,
                  "directory for experiment_<controller>.json (per-test results, summary) and one SVG per track")
      ->capture_default_str();
  cmd->add_option("--min-success", o->min_success, "exit 1 when a controller's success rate is below this (0..1)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->callback([o] {
    const Params p = o->params.resolve();
    const std::vector<Track> tracks = load_tracks(o->tracks);
    int shard = 0, shards = 1;
    parse_shard(o->shard, shard, shards);
    const auto cases = experiment_cases(static_cast<int>(tracks.size()), kStartsPerTrack, shard, shards);
    std::vector<std::string> controllers;
    std::map<std::string, ControllerFactory> factories;  // all made first: a bad name fails before any run
    for (std::size_t from = 0; from <= o->controller.size();) {
      const std::size_t to = std::min(o->controller.find(',', from), o->controller.size());
      if (to > from) {
        const std::string c = o->controller.substr(from, to - from);
        factories.emplace(c, controller_factory(c, parse_knobs(o->kernel)));
        controllers.push_back(c);
      }
      from = to + 1;
    }
    if (controllers.empty()) throw std::invalid_argument("--controller: no controller named");
    auto run_one = [&](const std::string& controller) -> ExperimentSummary {
      std::printf("experiment: %zu tests, profile %s (K=%d, N=%d), controller %s\n", cases.size(),
                  o->params.profile.c_str(), p.K, p.N, controller.c_str());
      std::fflush(stdout);
      const auto t0 = std::chrono::steady_clock::now();
      const auto runs = run_experiment(
          tracks, cases, p, factories.at(controller), ClosedLoopOptions{},
          [&](int done, int total, const ClosedLoopResult& r) {
            const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::fprintf(stderr, "[%2d/%2d] %s start %2d: %-7s %5d steps, xte mean %5.1f cm, %.3f ms/step  (%.0f s, eta %.0f s)\n",
                         done, total, r.track.c_str(), r.start, r.success ? "success" : "FAILED", r.steps,
                         100 * r.mean_cross_track, r.compute_mean_ms, el, el / done * (total - done));
            if (!r.success) std::fprintf(stderr, "        %s\n", r.failure.c_str());
          });
      const ExperimentSummary s = summarise(runs);
      if (!s.counters.empty()) {
        std::printf("\ncounters over all tests:");
        for (const auto& [name, value] : s.counters) std::printf(" %s=%llu", name.c_str(), static_cast<unsigned long long>(value));
        std::printf("\n");
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("\nwall time %.1f s\n", wall);

      std::filesystem::create_directories(o->out);
      {
        nlohmann::json j = {{"controller", controller},
                            {"profile", o->params.profile},
                            {"params", to_assignments(p)},
                            {"shard", o->shard},
                            {"summary", to_json(s)},
                            {"wall_time_s", wall}};
        for (const auto& r : runs) j["tests"].push_back(to_json(r, false));
        write_file_atomic(o->out + "/experiment_" + controller + ".json", j.dump(1) + "\n");
      }
      {
        static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                         "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79"};
        std::map<std::string, std::vector<PlotSeries>> per_track;
        for (const auto& r : runs)
          per_track[r.track].push_back({"start " + std::to_string(r.start) + (r.success ? "" : " (failed)"),
                                        kColours[r.start % 11], r.path});
        for (const auto& t : tracks) {
          auto it = per_track.find(t.name);
          if (it == per_track.end()) continue;
          write_track_svg(o->out + "/" + t.name + "_" + controller + ".svg", t, it->second,
                          t.name + ": " + controller + " closed loop, " + o->params.profile + " profile");
        }
      }
      return s;
    };
    std::vector<std::pair<std::string, ExperimentSummary>> rows;
    for (const auto& c : controllers) rows.emplace_back(c, run_one(c));
    print_table(rows);
    for (const auto& [c, s] : rows)
      if (s.success_rate < o->min_success)
        throw std::runtime_error(c + ": success rate " + std::to_string(100.0 * s.success_rate) +
                                 "% is below the required " + std::to_string(100.0 * o->min_success) + "%");
  });
}

}  // namespace mppi::cli
