// mppi bench: golden time per control step over a K x N grid at 1 and 2 threads, and the
// speed-up of the SoA/OpenMP path over the plain scalar loop, measured in the same run.
// Paths are interleaved per repetition and the minimum is kept, which is what survives a
// noisy machine best.
#include <omp.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "apps/common_options.hpp"
#include "apps/subcommands.hpp"
#include "common/atomic_file.hpp"
#include "golden/mppi_solver.hpp"

#include <nlohmann/json.hpp>

namespace mppi::cli {
namespace {

StepInput bench_input(const Params& p) {
  StepInput in;
  in.x0 << 0.0, 0.5, 0.1, 3.0;
  in.u = ControlSeq::Constant(p.N, 2, 0.05);
  in.xref = RefSeq::Zero(p.N, 4);
  for (int t = 0; t < p.N; ++t) in.xref.row(t) << 0.2 * (t + 1), 0.0, 0.0, 5.0;
  in.seed = 7;
  return in;
}

double time_once(MppiSolver& s, const StepInput& in, int calls) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < calls; ++i) s.solve(in);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / calls;
}

// "256,512": positive integers; anything else names the option.
std::vector<int> parse_list(const std::string& option, const std::string& s) {
  std::vector<int> v;
  for (std::size_t from = 0;;) {
    const std::size_t comma = std::min(s.find(',', from), s.size());
    int x = 0;
    const auto r = std::from_chars(s.data() + from, s.data() + comma, x);
    if (r.ec != std::errc() || r.ptr != s.data() + comma || x < 1)
      throw std::invalid_argument(option + " '" + s + "': expected comma-separated positive integers");
    v.push_back(x);
    if (comma == s.size()) return v;
    from = comma + 1;
  }
}

}  // namespace

void register_bench(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::string ks = "256,512,1024,2048", ns = "16,32,64", threads = "1,2";
    int repeats = 5;
    double min_ms = 50.0;
    std::string json;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("bench", "golden MPPI time per control step; SoA/OpenMP vs scalar speed-up");
  o->params.add_to(*cmd);
  cmd->add_option("--K", o->ks, "comma-separated K values")->capture_default_str();
  cmd->add_option("--N", o->ns, "comma-separated N values")->capture_default_str();
  cmd->add_option("--threads", o->threads, "comma-separated thread counts")->capture_default_str();
  cmd->add_option("--repeats", o->repeats, "repetitions (minimum kept)")->capture_default_str();
  cmd->add_option("--min-ms", o->min_ms, "time per repetition and path, ms")->capture_default_str();
  cmd->add_option("--json", o->json, "write the table as JSON");
  cmd->callback([o] {
    const Params base = o->params.resolve();
    nlohmann::json rows = nlohmann::json::array();
    std::printf("| %5s | %3s | %7s | %12s | %12s | %8s |\n", "K", "N", "threads", "scalar ms", "soa/omp ms",
                "speed-up");
    std::printf("|-------|-----|---------|--------------|--------------|----------|\n");
    for (int K : parse_list("--K", o->ks))
      for (int N : parse_list("--N", o->ns)) {
        Params p = base;
        p.K = K;
        p.N = N;
        p.validate();
        const StepInput in = bench_input(p);
        MppiSolver scalar(p, MppiSolver::Path::kScalar);
        MppiSolver soa(p, MppiSolver::Path::kSoaOpenMp);
        omp_set_num_threads(1);
        const double probe = time_once(scalar, in, 1);
        const int calls = std::max(1, static_cast<int>(o->min_ms / std::max(probe, 1e-3)));
        for (int th : parse_list("--threads", o->threads)) {
          double best_scalar = 1e300, best_soa = 1e300;
          for (int r = 0; r < o->repeats; ++r) {
            best_scalar = std::min(best_scalar, time_once(scalar, in, calls));
            omp_set_num_threads(th);
            best_soa = std::min(best_soa, time_once(soa, in, calls));
            omp_set_num_threads(1);
          }
          std::printf("| %5d | %3d | %7d | %12.3f | %12.3f | %7.2fx |\n", K, N, th, best_scalar, best_soa,
                      best_scalar / best_soa);
          std::fflush(stdout);
          rows.push_back({{"K", K}, {"N", N}, {"threads", th}, {"scalar_ms", best_scalar}, {"soa_omp_ms", best_soa},
                          {"speedup", best_scalar / best_soa}});
        }
      }
    if (!o->json.empty()) write_file_atomic(o->json, rows.dump(1) + "\n");
  });
}

}  // namespace mppi::cli
