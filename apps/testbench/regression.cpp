// The RTL regression: selection of the tests (here), the worker pool and rerun-on-fail
// (regression_pool.cpp), aggregation and the report files (regression_report.cpp).
#include "apps/testbench/regression.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "apps/csim/csim_controller.hpp"
#include "apps/testbench/random_transactions.hpp"
#include "apps/testbench/regression_parts.hpp"
#include "common/did_you_mean.hpp"
#include "uvm_lite/csv.hpp"

namespace mppi::tb {

namespace fs = std::filesystem;

namespace {

std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

std::string sizes(int K, int N) { return "K=" + std::to_string(K) + " N=" + std::to_string(N); }

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string name; std::getline(ss, name, ',');)
    if (!name.empty()) out.push_back(name);
  return out;
}

bool is_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

// "random_s42" -> 42.
std::optional<std::uint64_t> random_seed_of(const std::string& name) {
  if (!name.starts_with("random_s") || name.size() == 8) return std::nullopt;
  const std::string digits = name.substr(8);
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  return std::stoull(digits);
}

// The recorded tests selected, then the generated ones (named random_s<seed> in --tests, or
// --random N of them): every one loaded (and so checked).
std::vector<TestInput> load_inputs(const RegressionOptions& o) {
  std::vector<std::string> recorded;
  std::vector<std::uint64_t> seeds;
  for (const std::string& name : split(o.tests))
    if (const auto seed = random_seed_of(name)) seeds.push_back(*seed);
    else recorded.push_back(name);
  for (int j = 0; j < o.random_tests; ++j) seeds.push_back(o.random_seed + static_cast<std::uint64_t>(j));
  std::vector<TestInput> all;
  std::string list;
  for (const auto& r : recorded) list += (list.empty() ? "" : ",") + r;
  if (o.tests != "none" && !(list.empty() && !seeds.empty()))
    for (const std::string& path : select_tests(o.vectors, list.empty() ? "all" : list))
      all.push_back({stem_of(path), vectors::load_transactions(path), {}});
  // At the recorded vectors' parameters (the design's), or the profile the design was made for.
  const Params rp = all.empty() ? o.random_params : all.front().file.params;
  for (const std::uint64_t seed : seeds) {
    RandomTransactions r = random_transactions(rp, 20, seed);
    all.push_back({"random_s" + std::to_string(seed), std::move(r.file), std::move(r.in_domain)});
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
  if (o.start_mix)
    out << ", start/idle mix " << o.mix_seed << " (per test: gaps 0, 1, 2.." << o.max_gap << ", reset 1 cycle in half the tests, 1..16 in the rest, "
        << (o.x_seed ? "" : "an X seed or, one test in three, every register 1 at power-up and a 1-cycle reset, ")
        << "shown with a failure)";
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
  // dir: directories or files, comma-separated (their files in that order).
  std::vector<std::string> all;
  for (const std::string& d : split(dir)) {
    std::error_code ec;
    if (fs::is_regular_file(d, ec)) all.push_back(d);
    else if (fs::is_directory(d, ec))
      for (std::string& f : vectors::list_transaction_files(d)) all.push_back(std::move(f));
    else throw std::runtime_error(d + ": no such file or directory of transaction files");
  }
  if (all.empty()) throw std::runtime_error(dir + ": no transaction files");
  if (tests.empty() || tests == "all") return all;
  if (std::all_of(tests.begin(), tests.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const std::size_t n = std::stoul(tests);
    if (n == 0) throw std::runtime_error("--tests 0: nothing to run");
    all.resize(std::min(n, all.size()));
    return all;
  }
  std::vector<std::string> out, stems;
  for (const auto& p : all) stems.push_back(stem_of(p));
  for (const std::string& name : split(tests)) {
    bool found = false;
    for (const auto& p : all) {
      const std::string stem = stem_of(p);
      const bool match = is_glob(name) ? fnmatch(name.c_str(), stem.c_str(), 0) == 0
                                       : stem == name || fs::path(p).filename() == name || stem.starts_with(name + "_");
      if (match) {
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
        found = true;
      }
    }
    if (!found)
      throw std::invalid_argument("--tests: no transaction file '" + name + "' in " + dir + did_you_mean(name, stems));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string failed_tests(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error(csv_path + ": no report of a previous run to take the failed tests from");
  std::stringstream text;
  text << in.rdbuf();
  const auto rows = uvm::parse_csv(text.str());
  if (rows.empty() || rows[0].size() < 4 || rows[0][0] != "format_version" || rows[0][1] != "test")
    throw std::runtime_error(csv_path + ": not a transactions.csv of format 2");
  const auto status = std::find(rows[0].begin(), rows[0].end(), "status") - rows[0].begin();
  std::string list;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].size() == rows[0].size() && rows[i][static_cast<std::size_t>(status)] != "pass" &&
        (list.empty() || ("," + list + ",").find("," + rows[i][1] + ",") == std::string::npos))
      list += (list.empty() ? "" : ",") + rows[i][1];
  return list;
}

std::string design_flavour(const std::string& design, const std::string& ext, bool coverage) {
  if (design.find('/') != std::string::npos || design.ends_with(".so")) return design;  // a file: as it is
  const std::vector<std::string> built = vl::built_accel_designs();
  if (std::find(built.begin(), built.end(), design) == built.end()) {
    std::string names;
    for (const auto& b : built) names += (names.empty() ? "" : ", ") + b;
    throw std::invalid_argument("unknown design '" + design + "' (built: " + names + ", or a plugin .so file)" +
                                did_you_mean(design, built));
  }
  if (coverage && ext == ".fst") throw std::invalid_argument("--coverage plugins trace VCD only; name the trace .vcd");
  const std::string flavour = coverage ? design + "_cov" : ext == ".fst" ? design + "_fst" : design;
  if (!fs::exists(vl::accel_plugin_path(flavour)))
    throw std::runtime_error(vl::accel_plugin_path(flavour) + " is not built (" +
                             (coverage ? "configure with -DMPPI_RTL_COVERAGE=ON" : "configure with -DMPPI_FST_PLUGINS=ON") + ")");
  return flavour;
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
  const std::string ext = !o.trace.empty() ? fs::path(o.trace).extension().string()
                          : o.trace_on_fail ? "." + o.fail_trace_format : "";
  design = design_flavour(design, ext, o.coverage);
  const vl::AccelInfo info = vl::load_accel_model(vl::accel_plugin_path(design))->info();
  if (o.coverage && !info.coverage)
    throw std::invalid_argument("--coverage: " + design + " is not a coverage build (build_accel_plugin.sh --coverage)");
  if (!ext.empty() && (ext == ".fst") != info.fst)
    throw std::invalid_argument(design + " writes " + (info.fst ? "FST" : "VCD") + " traces; name the trace " +
                                (info.fst ? ".fst" : ".vcd"));
  if (!o.saif.empty() && info.fst)
    throw std::invalid_argument("--saif: " + design + " writes FST traces; the activity is read from a VCD model");
  if (info.K && (info.K != params.K || info.N != params.N))
    throw std::runtime_error("design '" + info.design + "' is built for " + sizes(info.K, info.N) + ", the vectors in " +
                             o.vectors + " have " + sizes(params.K, params.N));
  return info;
}

// A --trace-from / --trace-to window that holds no cycle.
void check_window(const RegressionOptions& o) {
  if (o.trace_from > o.trace_to)
    throw std::invalid_argument("--trace-from " + std::to_string(o.trace_from) + " is after --trace-to " +
                                std::to_string(o.trace_to) + ": the window is empty");
}

// `path` (the value of `option`) can be written: checked before anything runs, leaving no file.
void check_writable(const std::string& option, const std::string& path) {
  const bool existed = fs::exists(path);
  {
    std::ofstream probe(path, std::ios::app);
    if (!probe) throw std::runtime_error(option + " " + path + ": cannot write the file (does its directory exist?)");
  }
  if (!existed) fs::remove(path);
}

void check_trace_options(const RegressionOptions& o) {
  if (o.fail_trace_format != "vcd" && o.fail_trace_format != "fst")
    throw std::invalid_argument("--fail-trace-format " + o.fail_trace_format + ": vcd or fst");
  if (o.trace_depth < 0) throw std::invalid_argument("--trace-depth must be at least 1 (0: all levels)");
  if (!o.saif.empty()) {
    if (!o.trace.empty() && fs::path(o.trace).extension() == ".fst")
      throw std::invalid_argument("--saif needs the VCD model; name --trace *.vcd, or leave --trace out");
    if (o.trace_window_set) check_window(o);
    check_writable("--saif", o.saif);
  }
  if (o.trace.empty()) return;
  const std::string ext = fs::path(o.trace).extension().string();
  if (ext != ".vcd" && ext != ".fst")
    throw std::invalid_argument("--trace " + o.trace + ": unknown trace format '" + ext + "' (name it .vcd or .fst)");
  check_window(o);
  check_writable("--trace", o.trace);
}

RegressionSummary run_regression(const RegressionOptions& o_in, std::ostream& out) {
  const auto t0 = std::chrono::steady_clock::now();
  RegressionOptions o = o_in;
  if (o.rerun_failed) {
    o.tests = failed_tests((fs::path(o.out) / "transactions.csv").string());
    o.random_tests = 0;
    if (o.tests.empty()) {
      out << "regress: no test failed in " << (fs::path(o.out) / "transactions.csv").string() << "; nothing to rerun\n";
      RegressionSummary s;
      s.pass = true;
      return s;
    }
    out << "regress: rerunning the failed tests of the last run: " << o.tests << "\n";
  }
  check_trace_options(o);
  // Every test loaded (and so checked) before any simulation or report: bad input fails here.
  const std::vector<TestInput> tests = select_inputs(o);
  if (o.list) {
    for (const TestInput& t : tests) out << t.name << "\n";
    RegressionSummary s;
    s.files = tests.size();
    s.pass = true;
    return s;
  }
  const Params& params = tests.front().file.params;
  std::string design;
  const vl::AccelInfo info = resolve_design(o, params, design);
  print_header(o, info, tests.size(), out);
  const std::vector<FileResult> results = run_pool(o, design, info, tests, out);
  Aggregate a(kernel_params(params, info.lanes()), info.G);
  aggregate(results, a);
  if (o.coverage) {
    std::vector<std::string> files;
    for (const auto& r : results)
      if (!r.coverage_file.empty()) files.push_back(r.coverage_file);
    merge_coverage_files(files, (fs::path(o.out) / "coverage_rtl.dat").string());
    for (const auto& f : files) fs::remove(f);
  }
  a.summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_reports(o, info, results, a);
  print_summary(o, info, a, out);
  for (const auto& r : results)
    if (!r.saif.empty())
      out << "regress: switching activity (SAIF 2.0, for an energy estimate: ci/energy.sh) " << r.saif << "\n";
  for (const auto& r : results) {
    if (!r.trace_error.empty()) throw std::runtime_error(r.trace_error);
    if (!r.saif_error.empty()) throw std::runtime_error(r.saif_error);
  }
  return a.summary;
}

}  // namespace mppi::tb
