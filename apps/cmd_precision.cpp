// mppi precision: sweep the kernel's word lengths one signal class at a time and report, per
// point, the error against golden on the recorded transactions (matched noise) and the
// closed-loop tracking with the fixed-point controller. The default knobs (hls/kernel_params.hpp)
// are the smallest per class that keep closed-loop error within 5% of golden, success no lower.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/common_options.hpp"
#include "apps/csim/csim_accuracy.hpp"
#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"
#include "common/atomic_file.hpp"
#include "golden/svg_plot.hpp"

namespace mppi::cli {
namespace {

struct Axis {
  std::string name;
  std::vector<int> values;
};

std::vector<Axis> default_axes() {
  return {{"state", {8, 10, 12, 14, 16, 18}},
          {"control", {8, 10, 12, 14, 16, 18}},
          {"cost", {0, 2, 4, 8, 12, 16}},
          {"weight", {8, 12, 16, 20, 24}},
          {"cordic", {8, 10, 12, 14, 16, 18}}};
}

// Every `stride`-th transaction of every file (stride 1: all 1,100).
std::vector<vectors::TransactionFile> subsample(std::vector<vectors::TransactionFile> files, int stride) {
  for (auto& f : files) {
    std::vector<Transaction> kept;
    for (std::size_t i = 0; i < f.transactions.size(); i += static_cast<std::size_t>(stride))
      kept.push_back(f.transactions[i]);
    f.transactions = std::move(kept);
  }
  return files;
}

}  // namespace

void register_precision(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::string vectors = std::string(MPPI_VECTORS_DIR) + "/transactions";
    std::string tracks = default_tracks_dir();
    std::vector<std::string> axes;
    int stride = 1;
    int tests = 5;
    std::string out = "precision-out";
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("precision", "sweep kernel word lengths: error vs golden and closed-loop tracking");
  o->params.add_to(*cmd);
  cmd->add_option("--vectors", o->vectors, "directory of recorded transactions")->capture_default_str();
  cmd->add_option("--tracks", o->tracks, "directory of track*.csv")->capture_default_str();
  cmd->add_option("--axis", o->axes, "sweep only these axes: state, control, cost, weight, cordic (repeatable)");
  cmd->add_option("--stride", o->stride, "use every S-th recorded transaction")->check(CLI::Range(1, 20))->capture_default_str();
  cmd->add_option("--tests", o->tests, "closed-loop tests per point (spread over the tracks; 0: none)")
      ->check(CLI::Range(0, 55))->capture_default_str();
  cmd->add_option("--out", o->out, "directory for precision.json and precision.svg")->capture_default_str();
  cmd->callback([o] {
    const Params p = o->params.resolve();
    std::vector<vectors::TransactionFile> files = load_recorded(o->vectors, p);
    files = subsample(std::move(files), o->stride);
    const std::vector<Track> tracks = load_tracks(o->tracks);
    // Closed-loop subset: evenly spread over the 55 tests.
    std::vector<TestCase> cases;
    const auto all = experiment_cases(static_cast<int>(tracks.size()), 11);
    for (int i = 0; i < o->tests; ++i)
      cases.push_back(all[static_cast<std::size_t>(i) * all.size() / static_cast<std::size_t>(o->tests)]);

    std::vector<Axis> axes = default_axes();
    if (!o->axes.empty()) {
      std::vector<Axis> chosen;
      for (const auto& name : o->axes) {
        hls::FormatKnobs probe;
        knob(probe, name);  // validates the name
        for (const auto& a : axes)
          if (a.name == name) chosen.push_back(a);
      }
      axes = chosen;
    }

    ExperimentSummary golden;
    if (!cases.empty()) {
      golden = summarise(run_experiment(tracks, cases, p, controller_factory("golden"), ClosedLoopOptions{}));
      std::printf("golden on %zu closed-loop tests: error %.2f cm, success %.0f%%\n", cases.size(),
                  golden.mean_cross_track_cm, 100 * golden.success_rate);
    }
    std::printf("\n| axis    | bits | max du steer | max du accel | mean du steer | mean du accel | saturations | xte (cm) | success | ok |\n");
    std::printf("|---------|------|--------------|--------------|---------------|---------------|-------------|----------|---------|----|\n");
    nlohmann::json rows = nlohmann::json::array();
    std::vector<PlotSeries> series;
    static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t ai = 0; ai < axes.size(); ++ai) {
      const Axis& axis = axes[ai];
      PlotSeries s{axis.name, kColours[ai % 5], {}};
      int smallest_ok = -1;
      for (int value : axis.values) {
        hls::FormatKnobs knobs;
        knob(knobs, axis.name) = value;
        const hls::KernelFormats fmt = hls::make_formats(knobs);
        const CsimAccuracy acc = measure_accuracy(files, p, fmt, CsimController::Arithmetic::kFixed);
        uint64_t sat = 0;
        std::ostringstream sat_text;
        for (int k = 0; k < static_cast<int>(hls::SignalClass::kCount); ++k) {
          sat += acc.saturation.count[k];
          if (acc.saturation.count[k])
            sat_text << hls::to_string(static_cast<hls::SignalClass>(k)) << "=" << acc.saturation.count[k] << " ";
        }
        ExperimentSummary cl;
        bool ok = true;
        if (!cases.empty()) {
          const ControllerFactory csim = [fmt](const Params& q) -> std::unique_ptr<Controller> {
            return std::make_unique<CsimController>(q, 4, CsimController::Arithmetic::kFixed, fmt);
          };
          cl = summarise(run_experiment(tracks, cases, p, csim, ClosedLoopOptions{}));
          ok = cl.mean_cross_track_cm <= 1.05 * golden.mean_cross_track_cm && cl.success_rate >= golden.success_rate;
          if (ok && smallest_ok < 0) smallest_ok = value;
        }
        std::printf("| %-7s | %4d | %12.3g | %12.3g | %13.3g | %13.3g | %11llu | %8.2f | %6.0f%% | %-2s |\n",
                    axis.name.c_str(), value, acc.max_du[0], acc.max_du[1], acc.mean_du[0], acc.mean_du[1],
                    static_cast<unsigned long long>(sat), cl.mean_cross_track_cm, 100 * cl.success_rate,
                    cases.empty() ? "-" : (ok ? "y" : "n"));
        std::fflush(stdout);
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "  [%s %d done, %.0f s]\n", axis.name.c_str(), value, el);
        rows.push_back({{"axis", axis.name},
                        {"value", value},
                        {"max_du", {acc.max_du[0], acc.max_du[1]}},
                        {"mean_du", {acc.mean_du[0], acc.mean_du[1]}},
                        {"saturations", sat_text.str()},
                        {"closed_loop", to_json(cl)},
                        {"ok", ok}});
        s.pts.push_back({static_cast<double>(value), std::max(acc.max_du[0], acc.max_du[1])});
      }
      if (!cases.empty())
        std::printf("| %-7s | smallest within 5%% of golden error and no lower success: %d |\n", axis.name.c_str(),
                    smallest_ok);
      series.push_back(std::move(s));
    }
    std::filesystem::create_directories(o->out);
    write_file_atomic(o->out + "/precision.json",
                      nlohmann::json{{"golden", to_json(golden)}, {"transactions_stride", o->stride},
                                     {"closed_loop_tests", o->tests}, {"points", rows}}
                              .dump(1) +
                          "\n");
    write_line_plot_svg(o->out + "/precision.svg", "kernel vs golden: max |du| against fraction bits / iterations",
                        "fraction bits (CORDIC: iterations)", "max |u_fixed - u_golden|", series, true);
  });
}

}  // namespace mppi::cli
