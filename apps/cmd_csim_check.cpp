// mppi csim-check: every recorded transaction through the fixed-point kernel (C simulation),
// compared with the recorded golden outputs within the documented tolerance (kernel_tolerance).
// Exit status non-zero when any transaction is outside it.
#include <chrono>
#include <cstdio>

#include "apps/common_options.hpp"
#include "apps/csim/csim_accuracy.hpp"
#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"

namespace mppi::cli {

void register_csim_check(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::string vectors = std::string(MPPI_VECTORS_DIR) + "/transactions";
    std::vector<std::string> kernel;
    int lanes = 4;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("csim-check", "recorded transactions through the C simulation vs golden, within tolerance");
  o->params.add_to(*cmd);
  cmd->add_option("--vectors", o->vectors, "recorded transactions: a directory of files, or one file")->capture_default_str();
  cmd->add_option("--kernel", o->kernel, "format knob, e.g. state=12 (state, control, cost, weight, cordic)");
  cmd->add_option("--lanes", o->lanes, "lane count P (results do not depend on it)")->capture_default_str();
  cmd->callback([o] {
    const Params p = o->params.resolve();
    const std::vector<vectors::TransactionFile> files = load_recorded(o->vectors, p);
    const hls::KernelFormats fmt = hls::make_formats(parse_knobs(o->kernel));
    const Tolerance tol = kernel_tolerance(kernel_params(p, o->lanes, fmt));
    const auto t0 = std::chrono::steady_clock::now();
    const CsimAccuracy acc = measure_accuracy(files, p, fmt, CsimController::Arithmetic::kFixed, o->lanes);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool ok = acc.max_du[0] <= tol.du[0] && acc.max_du[1] <= tol.du[1] && acc.max_dj_ratio <= 1.0;
    std::printf("csim-check: %d transactions from %zu files, %.1f s (%.1f ms per transaction)\n", acc.transactions,
                files.size(), wall, 1000.0 * wall / acc.transactions);
    std::printf("| %-14s | %12s | %12s | %12s |\n", "output", "max |diff|", "mean |diff|", "tolerance");
    std::printf("|----------------|--------------|--------------|--------------|\n");
    std::printf("| %-14s | %12.3g | %12.3g | %12.3g |\n", "u steer", acc.max_du[0], acc.mean_du[0], tol.du[0]);
    std::printf("| %-14s | %12.3g | %12.3g | %12.3g |\n", "u accel", acc.max_du[1], acc.mean_du[1], tol.du[1]);
    std::printf("| %-14s | %12.3g | %12s | %11.0f%% |\n", "Jmin", acc.max_dj, "-", 100.0 * acc.max_dj_ratio);
    std::printf("saturation events:");
    for (int k = 0; k < static_cast<int>(hls::SignalClass::kCount); ++k)
      std::printf(" %s=%llu", hls::to_string(static_cast<hls::SignalClass>(k)),
                  static_cast<unsigned long long>(acc.saturation.count[k]));
    std::printf("\n%s\n", ok ? "PASS: every transaction within tolerance" : "FAIL: outside tolerance");
    if (!ok) throw std::runtime_error("csim-check: the kernel is outside its tolerance of golden");
  });
}

}  // namespace mppi::cli
