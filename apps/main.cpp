// mppi: the project's command-line program. Errors print one line and exit non-zero.
#include <exception>
#include <iostream>

#include "apps/subcommands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mppi-rtl: MPPI golden model, fixed-point kernel, RTL generation and regression"};
  app.require_subcommand(1);
  mppi::cli::register_track_gen(app);
  mppi::cli::register_closed_loop(app);
  mppi::cli::register_experiment(app);
  mppi::cli::register_record(app);
  mppi::cli::register_bench(app);
  mppi::cli::register_precision(app);
  mppi::cli::register_csim_check(app);
  mppi::cli::register_rtl_gen(app);
  mppi::cli::register_regress(app);
  mppi::cli::register_mutate(app);
  mppi::cli::register_rtl_bench(app);
  mppi::cli::register_directed(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints as CLI11 does; a usage error is one line like every other error.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "mppi: error: " << e.what() << "\n";
    return e.get_exit_code();
  } catch (const std::exception& e) {
    std::cerr << "mppi: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
