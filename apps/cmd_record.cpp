// mppi record: the golden closed loop of every test, its first steps written as transactions.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "apps/common_options.hpp"
#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"
#include "golden/mppi_solver.hpp"
#include "vectors/transaction_file.hpp"

namespace mppi::cli {

void register_record(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::string tracks = default_tracks_dir();
    std::string out = std::string(MPPI_BINARY_DIR) + "/recorded";  // never the source tree by default
    int steps = 20;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("record", "record the first control steps of every golden closed loop as vectors");
  o->params.add_to(*cmd);
  cmd->add_option("--tracks", o->tracks, "directory of track*.csv")->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (vectors/transactions to replace the recorded set)")
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "transactions per test")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->callback([o] {
    const Params p = o->params.resolve();
    const std::vector<Track> tracks = load_tracks(o->tracks);
    std::filesystem::create_directories(o->out);
    const auto cases = experiment_cases(static_cast<int>(tracks.size()), 11);
    std::size_t bytes = 0;
    int done = 0;
    for (const auto& c : cases) {
      const Track& track = tracks[static_cast<std::size_t>(c.track)];
      ClosedLoopOptions opt;
      opt.seed = test_seed(c.track + 1, c.start);
      opt.record_steps = o->steps;
      opt.max_steps = o->steps;
      MppiSolver solver(p);
      ClosedLoopResult r = run_closed_loop(solver, track, c.start, p, opt);
      vectors::TransactionFile f;
      f.profile = o->params.profile;
      f.params = p;
      f.track = track.name;
      f.start = c.start;
      f.transactions = std::move(r.transactions);
      char name[64];
      std::snprintf(name, sizeof name, "%s_start%02d.txt", track.name.c_str(), c.start);
      const std::string path = o->out + "/" + name;
      vectors::save_transactions(f, path);
      bytes += std::filesystem::file_size(path);
      std::fprintf(stderr, "[%2d/%2zu] %s: %zu transactions\n", ++done, cases.size(), path.c_str(),
                   f.transactions.size());
    }
    std::printf("recorded %zu tests x %d transactions into %s (%.2f MiB)\n", cases.size(), o->steps, o->out.c_str(),
                static_cast<double>(bytes) / (1024.0 * 1024.0));
  });
}

}  // namespace mppi::cli
