// Each subcommand registers itself on the root CLI11 app; main.cpp lists them.
#pragma once

#include <CLI/CLI.hpp>

namespace mppi::cli {

void register_track_gen(CLI::App& app);
void register_closed_loop(CLI::App& app);
void register_experiment(CLI::App& app);
void register_record(CLI::App& app);
void register_bench(CLI::App& app);
void register_precision(CLI::App& app);
void register_csim_check(CLI::App& app);
void register_rtl_gen(CLI::App& app);
void register_regress(CLI::App& app);
void register_mutate(CLI::App& app);
void register_coverage_merge(CLI::App& app);
void register_rtl_bench(CLI::App& app);
void register_directed(CLI::App& app);

}  // namespace mppi::cli
