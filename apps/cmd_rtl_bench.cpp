// mppi rtl-bench: how fast the Verilated accelerator simulates, and what the testbench costs on
// top. Each repetition times, in the same run, (a) a bare loop of the model's eval with ap_start
// held high (the design working back to back, no testbench) and (b) the same number of
// transactions through AccelEnvironment (agents, memories, monitors, scoreboards; the expected
// outputs computed before the clock starts); reports cycles per second of both and the overhead
// ratio, median over the repetitions (this machine is noisy).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "apps/csim/csim_controller.hpp"
#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"
#include "apps/testbench/accel_environment.hpp"
#include "apps/testbench/regression.hpp"
#include "vectors/transaction_file.hpp"

namespace mppi::cli {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

void register_rtl_bench(CLI::App& app) {
  struct Opts {
    std::string design = "auto";
    std::string vectors = std::string(MPPI_VECTORS_DIR) + "/transactions/track1_start00.txt";
    int transactions = 20;
    int repeat = 5;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("rtl-bench", "simulation speed of the Verilated accelerator, bare and under the testbench");
  cmd->add_option("--design", o->design, "built design, plugin .so, or auto (from the vectors' K and N)")->capture_default_str();
  cmd->add_option("--vectors", o->vectors, "transactions to replay: a file, or a directory (its first file)")
      ->capture_default_str();
  cmd->add_option("--transactions", o->transactions, "transactions per repetition")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->add_option("--repeat", o->repeat, "repetitions (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->callback([o] {
    using Clock = std::chrono::steady_clock;
    const vectors::TransactionFile file = vectors::load_transactions(tb::select_tests(o->vectors, "1").front());
    const std::string design =
        tb::design_flavour(o->design == "auto" ? tb::design_for(file.params.K, file.params.N) : o->design, "", false);
    const auto probe = vl::load_accel_model(vl::accel_plugin_path(design));
    const hls::KernelParams kp = kernel_params(file.params, probe->info().lanes());
    std::printf("rtl-bench: design '%s' (K=%d N=%d P=%d), %d transactions x %d repetitions, Verilator threads %d\n",
                probe->info().design.c_str(), kp.K, kp.N, kp.P, o->transactions, o->repeat, probe->info().threads);
    std::vector<double> bare_rate, tb_rate, ratio;
    for (int r = 0; r < o->repeat; ++r) {
      // (b) the testbench
      auto model = vl::load_accel_model(vl::accel_plugin_path(design));
      tb::AccelClock clock(*model);
      uvm::ReportServer reports(nullptr);
      tb::AccelEnvironment env(*model, clock, reports, kp, {});
      for (int i = 0; i < o->transactions; ++i) {
        tb::AccelTransaction t;
        t.id = static_cast<std::uint64_t>(i);
        t.kp = std::make_shared<const hls::KernelParams>(kp);
        t.in = kernel_input(kp, file.transactions[static_cast<std::size_t>(i) % file.transactions.size()].in);
        env.submit(t);
      }
      env.reset_phase(4);
      const std::uint64_t c0 = model->cycle();
      const auto t0 = Clock::now();
      env.run_phase(100'000'000);
      const double tb_s = std::chrono::duration<double>(Clock::now() - t0).count();
      const std::uint64_t cycles = model->cycle() - c0;
      if (reports.exit_status() != 0) throw std::runtime_error("rtl-bench: the testbench run failed: " + reports.summary());
      // (a) the bare loop over as many cycles
      auto bare = vl::load_accel_model(vl::accel_plugin_path(design));
      bare->reset(4);
      bare->pins().ap_start = true;
      bare->posedge();
      bare->settle();
      const auto t1 = Clock::now();
      for (std::uint64_t c = 0; c < cycles; ++c) bare->bare_cycle();
      const double bare_s = std::chrono::duration<double>(Clock::now() - t1).count();
      bare_rate.push_back(cycles / bare_s);
      tb_rate.push_back(cycles / tb_s);
      ratio.push_back(tb_s / bare_s);
      std::printf("  repetition %d: %llu cycles, bare %.1f kcycles/s, testbench %.1f kcycles/s, overhead %+.1f%%\n", r + 1,
                  static_cast<unsigned long long>(cycles), cycles / bare_s / 1e3, cycles / tb_s / 1e3, 100.0 * (tb_s / bare_s - 1));
    }
    std::printf("rtl-bench: median bare %.1f kcycles/s, testbench %.1f kcycles/s, testbench overhead %+.1f%% "
                "(median of the per-repetition ratios)\n",
                median(bare_rate) / 1e3, median(tb_rate) / 1e3, 100.0 * (median(ratio) - 1));
  });
}

}  // namespace mppi::cli
