// The RTL regression: selection of the tests (here), the worker pool and rerun-on-fail
// (regression_pool.cpp), aggregation and the report files (regression_report.cpp).
#include "apps/testbench/regression.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "apps/csim/csim_controller.hpp"
#include "apps/testbench/random_transactions.hpp"
#include "apps/testbench/regression_parts.hpp"

namespace mppi::tb {

namespace fs = std::filesystem;

namespace {

std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

std::string sizes(int K, int N) { return "K=" + std::to_string(K) + " N=" + std::to_string(N); }

// The recorded tests selected, then the generated ones: every one loaded (and so checked).
std::vector<TestInput> load_inputs(const RegressionOptions& o) {
  std::vector<TestInput> all;
  if (o.tests != "none")
    for (const std::string& path : select_tests(o.vectors, o.tests))
      all.push_back({stem_of(path), vectors::load_transactions(path), {}});
  if (o.random_tests > 0) {
    // At the recorded vectors' parameters (the design's), or the profile the design was made for.
    const Params rp = all.empty() ? o.random_params : all.front().file.params;
    for (int j = 0; j < o.random_tests; ++j) {
      const std::uint64_t seed = o.random_seed + static_cast<std::uint64_t>(j);
      RandomTransactions r = random_transactions(rp, 20, seed);
      all.push_back({"random_s" + std::to_string(seed), std::move(r.file), std::move(r.in_domain)});
    }
  }
  if (all.empty()) throw std::runtime_error("--tests none and no --random tests: nothing to run");
  return all;
}

void print_header(const RegressionOptions& o, const vl::AccelInfo& info, std::size_t tests, std::ostream& out) {
  out << "regress: " << tests << " test(s) from " << (o.tests == "none" ? std::string("the generator") : o.vectors)
      << (o.random_tests > 0 && o.tests != "none" ? " and the generator" : "") << " on design '" << info.design << "'";
  if (info.K) out << " (K=" << info.K << " N=" << info.N << " P=" << info.P << ", generated FSM " << info.cycles << " cycles)";
  out << ", " << o.jobs << " job(s)";
  if (o.x_seed) out << ", X seed " << *o.x_seed;
  out << "\n" << std::flush;
}

}  // namespace

std::string design_for(int K, int N) {
  for (const std::string& d : vl::built_accel_designs()) {
    const vl::AccelInfo info = vl::load_accel_model(vl::accel_plugin_path(d))->info();
    if (info.K == K && info.N == N) return d;
  }
  throw std::runtime_error("no built RTL design has " + sizes(K, N) +
                           " (generate one with mppi rtl-gen, or pass --design FILE.so)");
}

std::vector<std::string> select_tests(const std::string& dir, const std::string& tests) {
  std::vector<std::string> all = vectors::list_transaction_files(dir);
  if (all.empty()) throw std::runtime_error(dir + ": no transaction files");
  if (tests.empty() || tests == "all") return all;
  if (std::all_of(tests.begin(), tests.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const std::size_t n = std::stoul(tests);
    if (n == 0) throw std::runtime_error("--tests 0: nothing to run");
    all.resize(std::min(n, all.size()));
    return all;
  }
  std::vector<std::string> out;
  std::stringstream ss(tests);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    bool found = false;
    for (const auto& p : all)
      if (stem_of(p) == name || fs::path(p).filename() == name || stem_of(p).starts_with(name + "_")) {
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
        found = true;
      }
    if (!found) throw std::runtime_error("--tests: no transaction file '" + name + "' in " + dir);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<TestInput> select_inputs(const RegressionOptions& o) {
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw std::runtime_error("--shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + ": out of range");
  if (o.jobs < 1) throw std::runtime_error("--jobs must be at least 1");
  std::vector<TestInput> all = load_inputs(o);
  std::vector<TestInput> tests;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(o.shards)) == o.shard) tests.push_back(std::move(all[i]));
  if (tests.empty()) throw std::runtime_error("shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + " has no tests");
  const Params& p = tests.front().file.params;
  for (const TestInput& t : tests)
    if (t.file.params.K != p.K || t.file.params.N != p.N)
      throw std::runtime_error(t.name + ": " + sizes(t.file.params.K, t.file.params.N) + ", but " + tests.front().name +
                               " has " + sizes(p.K, p.N));
  return tests;
}

vl::AccelInfo resolve_design(const RegressionOptions& o, const Params& params, std::string& design) {
  design = o.design == "auto" ? design_for(params.K, params.N) : o.design;
  const vl::AccelInfo info = vl::load_accel_model(vl::accel_plugin_path(design))->info();
  if (info.K && (info.K != params.K || info.N != params.N))
    throw std::runtime_error("design '" + info.design + "' is built for " + sizes(info.K, info.N) + ", the vectors in " +
                             o.vectors + " have " + sizes(params.K, params.N));
  return info;
}

RegressionSummary run_regression(const RegressionOptions& o, std::ostream& out) {
  const auto t0 = std::chrono::steady_clock::now();
  // Every test loaded (and so checked) before any simulation or report: bad input fails here.
  const std::vector<TestInput> tests = select_inputs(o);
  const Params& params = tests.front().file.params;
  std::string design;
  const vl::AccelInfo info = resolve_design(o, params, design);
  print_header(o, info, tests.size(), out);
  const std::vector<FileResult> results = run_pool(o, design, info, tests, out);
  Aggregate a(kernel_params(params, info.lanes()));
  aggregate(results, a);
  write_reports(o, info, results, a);
  a.summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_summary(o, info, a, out);
  return a.summary;
}

}  // namespace mppi::tb
