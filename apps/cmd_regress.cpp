// mppi regress: the RTL regression over the recorded transactions (apps/testbench/regression.hpp).
// Exit status 0 only when every transaction passed both checks; 2 for a usage error.
#include <iostream>
#include <stdexcept>

#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"
#include "apps/testbench/regression.hpp"
#include "verilator/accel_model.hpp"

namespace mppi::cli {

void register_regress(CLI::App& app) {
  struct Opts {
    tb::RegressionOptions r;
    std::string shard = "0/1";
    std::uint64_t seed = 0;
    std::string random_profile = "paper";
    std::vector<std::string> random_sets;
    bool no_mix = false;
  };
  auto o = std::make_shared<Opts>();
  o->r.vectors = std::string(MPPI_VECTORS_DIR) + "/transactions," + MPPI_VECTORS_DIR + "/directed";
  std::string designs;
  for (const auto& d : vl::built_accel_designs()) designs += (designs.empty() ? "" : ", ") + d;
  auto* cmd = app.add_subcommand("regress", "recorded transactions through the Verilated accelerator: bit-exact vs the C "
                                            "simulation, within tolerance of golden; cycle table and reports");
  cmd->add_option("--design", o->r.design, "built design (" + designs + "), a model plugin .so, or auto")->capture_default_str();
  cmd->add_option("--vectors", o->r.vectors, "transaction files: directories or files, comma-separated (the recorded "
                                             "and the directed ones)")->capture_default_str();
  cmd->add_option("--tests", o->r.tests,
                  "all, none, a count (the first N files), or names and globs, comma-separated (track1_*,track2,"
                  "random_s7)")
      ->capture_default_str();
  cmd->add_flag("--list", o->r.list, "print the selected tests (after --tests and --shard) and stop");
  cmd->add_flag("--rerun-failed", o->r.rerun_failed, "run the tests that failed in --out's last transactions.csv");
  cmd->add_flag("-x,--stop-on-first-failure", o->r.stop_on_first_failure,
                "start no new test after one fails (the rest are reported skipped)");
  cmd->add_option("--random", o->r.random_tests, "also run this many generated tests of 20 constrained-random transactions")
      ->capture_default_str();
  cmd->add_option("--random-seed", o->r.random_seed, "seed of the first generated test")->capture_default_str();
  cmd->add_option("--random-profile", o->random_profile, "parameters of generated tests when --tests none")
      ->capture_default_str();
  cmd->add_option("--random-set", o->random_sets, "override a parameter of the generated tests, key=value (repeatable), e.g. --random-set smoothing_window=25");
  cmd->add_option("--shard", o->shard, "run only shard I of N (file i goes to shard i mod N)")->capture_default_str();
  cmd->add_option("--transactions", o->r.transactions, "per file, 0 = all")->capture_default_str();
  cmd->add_option("--jobs,-j", o->r.jobs, "worker threads, each with its own model")->capture_default_str();
  auto* gap = cmd->add_option("--gap", o->r.gap, "the same idle cycles between ap_ready and every next ap_start "
                                                 "(0: back to back); turns the start/idle mix off");
  cmd->add_flag("--no-mix", o->no_mix, "no start/idle mix: back to back (or --gap), 4 reset cycles, no X randomisation "
                                    "unless --seed");
  cmd->add_option("--mix-seed", o->r.mix_seed, "seed of the per-test start/idle mix (gaps 0, 1 and 2..300, reset "
                                               "1..16 cycles, an X seed per test)")
      ->capture_default_str();
  cmd->add_option("--watchdog", o->r.watchdog, "cycles without ap_done before a transaction fails (0: from the design)")
      ->capture_default_str();
  auto* seed = cmd->add_option("--seed", o->seed, "random X initial values with this +verilator+seed+ in every test "
                                                  "(default: a seed per test from the mix)");
  cmd->add_option("--out", o->r.out, "report directory")->capture_default_str();
  cmd->add_option("--junit", o->r.junit, "also write the JUnit XML to this file");
  cmd->add_flag("--trace-on-fail", o->r.trace_on_fail,
                "rerun a failing test tracing its first failing transaction (<out>/<test>_fail.vcd and .gtkw)");
  cmd->add_option("--fail-trace-format", o->r.fail_trace_format, "vcd or fst, for --trace-on-fail")->capture_default_str();
  cmd->add_option("--trace", o->r.trace, "trace the first selected test into this file: .vcd or .fst (the extension "
                                         "picks the format), with a GTKWave view .gtkw beside it");
  auto* from = cmd->add_option("--trace-from", o->r.trace_from, "first traced cycle (of that test's run)");
  auto* to = cmd->add_option("--trace-to", o->r.trace_to, "last traced cycle");
  cmd->add_option("--saif", o->r.saif, "switching activity (SAIF 2.0, for Vivado's read_saif or ci/energy.sh) of the "
                                       "first selected test over --trace-from..--trace-to, by default its first "
                                       "transaction (ap_start to ap_done)");
  cmd->add_option("--trace-depth", o->r.trace_depth, "hierarchy levels traced (0: all)")->capture_default_str();
  cmd->add_flag("--coverage", o->r.coverage,
                "RTL code coverage (the design's coverage plugin, -DMPPI_RTL_COVERAGE=ON): <out>/coverage_rtl.dat");
  cmd->add_flag("--quiet,-q", o->r.quiet, "no per-test progress lines");
  // A later value of an option replaces an earlier one, so a script's defaults can be
  // overridden by arguments appended after them (ci/regress.sh).
  for (CLI::Option* opt : cmd->get_options())
    if (opt->get_expected_max() == 1) opt->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->callback([o, seed, gap, from, to] {
    o->r.trace_window_set = from->count() > 0 || to->count() > 0;
    parse_shard(o->shard, o->r.shard, o->r.shards);
    if (gap->count() || o->no_mix) o->r.start_mix = false;
    o->r.random_params = profile(o->random_profile);
    for (const auto& set : o->random_sets) apply_override(o->r.random_params, set);
    o->r.random_params.validate();
    if (seed->count()) o->r.x_seed = o->seed;
    const tb::RegressionSummary s = tb::run_regression(o->r, std::cout);
    if (!s.pass) throw std::runtime_error("regress: " + std::to_string(s.failed) + " of " + std::to_string(s.transactions) +
                                          " transactions failed" +
                                          (s.skipped_files ? ", " + std::to_string(s.skipped_files) + " test(s) not run" : ""));
  });
}

}  // namespace mppi::cli
