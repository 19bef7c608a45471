// mppi: the project's command-line program. Errors print one line and exit non-zero:
//   0  success (every check passed)
//   1  a check failed (a mismatch, a failed lap, success below --min-success, coverage below
//      --fail-under) or the run could not complete (a file that cannot be read or written)
//   2  usage error: an unknown subcommand, option or design, a bad option value; the line names
//      the nearest known one when there is one ("did you mean")
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/subcommands.hpp"
#include "common/did_you_mean.hpp"

namespace {

constexpr int kUsageError = 2;

std::vector<std::string> option_names(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* o : cmd.get_options()) {
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
    for (const auto& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

// A hint for the first argument that names no subcommand or no option of its subcommand.
std::string suggestion(const CLI::App& app, int argc, char** argv) {
  const CLI::App* sub = nullptr;
  std::vector<std::string> subs;
  for (const CLI::App* s : app.get_subcommands({})) subs.push_back(s->get_name());
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (!sub) {
      if (a.starts_with("-")) continue;
      for (const CLI::App* s : app.get_subcommands({}))
        if (s->get_name() == a) sub = s;
      if (!sub) return "unknown subcommand '" + a + "'" + mppi::did_you_mean(a, subs);
      continue;
    }
    if (!a.starts_with("-") || a == "-" || a == "--") continue;
    const std::string name = a.substr(0, a.find('='));
    const std::vector<std::string> known = option_names(*sub);
    bool found = name == "--help" || name == "-h";
    for (const auto& k : known) found = found || k == name;
    if (!found) return sub->get_name() + ": unknown option " + name + mppi::did_you_mean(name, known);
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mppi-rtl: MPPI golden model, fixed-point kernel, RTL generation and regression"};
  app.require_subcommand(1);
  app.footer("Exit status: 0 pass, 1 a check failed or the run could not complete, 2 usage error.\n");
  mppi::cli::register_track_gen(app);
  mppi::cli::register_closed_loop(app);
  mppi::cli::register_experiment(app);
  mppi::cli::register_record(app);
  mppi::cli::register_bench(app);
  mppi::cli::register_precision(app);
  mppi::cli::register_csim_check(app);
  mppi::cli::register_rtl_gen(app);
  mppi::cli::register_regress(app);
  mppi::cli::register_coverage_merge(app);
  mppi::cli::register_mutate(app);
  mppi::cli::register_rtl_bench(app);
  mppi::cli::register_directed(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints as CLI11 does; a usage error is one line like every other error.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    const std::string hint = suggestion(app, argc, argv);
    std::cerr << "mppi: error: " << (hint.empty() ? std::string(e.what()) : hint) << " (see mppi --help)\n";
    return kUsageError;
  } catch (const std::invalid_argument& e) {
    std::cerr << "mppi: error: " << e.what() << "\n";
    return kUsageError;
  } catch (const std::exception& e) {
    std::cerr << "mppi: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
