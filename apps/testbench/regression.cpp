#include "apps/testbench/regression.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "apps/csim/csim_controller.hpp"
#include "apps/testbench/accel_environment.hpp"
#include "apps/testbench/random_transactions.hpp"
#include "apps/testbench/test_setup.hpp"
#include "common/atomic_file.hpp"
#include "common/text.hpp"
#include "uvm_lite/cosim_report.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/test.hpp"
#include "vectors/transaction_file.hpp"

namespace mppi::tb {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct TraceWindow {
  std::string file;
  std::uint64_t from = 0, to = 0;
};

// One transaction file through one fresh model: the uvm test.
class FileTest final : public uvm::Test {
 public:
  FileTest(const std::string& name, uvm::ReportServer& reports, const RegressionOptions& o, const std::string& design,
           const vectors::TransactionFile& file, const std::vector<bool>& golden_domain, std::optional<TraceWindow> trace)
      : uvm::Test(name, reports), o_(o), design_(design), file_(file), domain_(golden_domain), trace_(std::move(trace)) {}

  void build() override {
    const std::size_t n = o_.transactions > 0 ? std::min<std::size_t>(o_.transactions, file_.transactions.size())
                                              : file_.transactions.size();
    setup = test_setup(o_, name(), n);
    reset_cycles = setup.reset_cycles;
    std::vector<std::string> args;
    if (setup.x_seed) args = vl::x_random_args(*setup.x_seed);
    model_ = vl::load_accel_model(vl::accel_plugin_path(design_), args);
    if (trace_) model_->trace_window(trace_->file, trace_->from, trace_->to);
    clock_ = std::make_unique<AccelClock>(*model_);
    const int lanes = model_->info().lanes();
    const hls::KernelParams kp = kernel_params(file_.params, lanes);
    env_ = std::make_unique<AccelEnvironment>(*model_, *clock_, reports(), kp, AccelEnvironment::Config{o_.watchdog, true});
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      AccelTransaction t;
      t.id = i;
      t.source = name() + "#" + std::to_string(i);
      t.kp = std::make_shared<const hls::KernelParams>(kp);
      t.in = kernel_input(kp, file_.transactions[i].in);
      if (domain_.empty() || domain_[i]) t.golden = file_.transactions[i].out;
      env_->submit(t, setup.gaps[i]);
    }
    csim_seconds = seconds_since(t0);
    run_start_ = Clock::now();
  }
  uvm::Environment& env() override { return *env_; }
  void report() override {
    sim_seconds = seconds_since(run_start_);
    if (model_) {
      cycles = model_->cycle();
      model_->close_trace();
    }
  }
  const AccelEnvironment* environment() const { return env_.get(); }
  const vl::AccelModel* model() const { return model_.get(); }

  double csim_seconds = 0, sim_seconds = 0;
  std::uint64_t cycles = 0;
  TestSetup setup;

 private:
  const RegressionOptions& o_;
  std::string design_;
  const vectors::TransactionFile& file_;
  const std::vector<bool>& domain_;  // per transaction: golden outputs apply; empty: all
  std::optional<TraceWindow> trace_;
  std::unique_ptr<vl::AccelModel> model_;
  std::unique_ptr<AccelClock> clock_;
  std::unique_ptr<AccelEnvironment> env_;
  Clock::time_point run_start_ = Clock::now();
};

struct FileResult {
  std::string name;
  std::vector<TransactionRecord> records;  // completed or not, in id order
  std::vector<uvm::Message> messages;      // warnings and worse
  std::size_t errors = 0;
  std::uint64_t cycles = 0;
  double csim_seconds = 0, sim_seconds = 0;
  std::string trace;  // the failure trace written, if any
  std::string design;
  std::string setup;  // TestSetup::describe()
};

std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

// A test: a recorded file, or a generated one, loaded before anything runs.
struct TestInput {
  std::string name;
  vectors::TransactionFile file;
  std::vector<bool> golden_domain;  // per transaction; empty: all (recorded steps)
};

FileResult run_file(const RegressionOptions& o, const std::string& design, const TestInput& input,
                    std::optional<TraceWindow> trace) {
  const vectors::TransactionFile& file = input.file;
  FileResult r;
  r.name = input.name;
  uvm::ReportServer reports(nullptr);  // messages go to the reports, not interleaved on stderr
  FileTest test(r.name, reports, o, design, file, input.golden_domain, std::move(trace));
  test.run();
  r.errors = reports.count(uvm::Severity::error) + reports.count(uvm::Severity::fatal);
  r.messages = reports.messages();
  r.cycles = test.cycles;
  r.csim_seconds = test.csim_seconds;
  r.sim_seconds = test.sim_seconds;
  r.setup = test.setup.describe();
  if (test.model()) r.design = test.model()->info().design;
  if (const AccelEnvironment* env = test.environment()) {
    for (const auto& [id, rec] : env->records()) r.records.push_back(rec);
  }
  // Transactions that failed: named by a message; an uncompleted one failed too.
  return r;
}

bool failed(const FileResult& f, const TransactionRecord& t) {
  if (!t.completed) return true;
  for (const auto& m : f.messages)
    if (m.severity >= uvm::Severity::error && m.txn == t.id) return true;
  return false;
}
std::string first_error(const FileResult& f, std::optional<std::uint64_t> txn) {
  for (const auto& m : f.messages)
    if (m.severity >= uvm::Severity::error && (!txn || m.txn == txn)) return "[" + m.id + "] " + m.text;
  return "";
}

std::string junit(const std::vector<FileResult>& files, double clock_mhz) {
  std::ostringstream s;
  std::size_t tests = 0, failures = 0;
  for (const auto& f : files)
    for (const auto& t : f.records) {
      ++tests;
      failures += failed(f, t);
    }
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"mppi_rtl_regression\" tests=\"" << tests
    << "\" failures=\"" << failures << "\">\n";
  for (const auto& f : files) {
    std::size_t ff = 0;
    for (const auto& t : f.records) ff += failed(f, t);
    s << " <testsuite name=\"" << xml_escape(f.name) << "\" tests=\"" << f.records.size() + 1 << "\" failures=\""
      << ff << "\" time=\"" << f.sim_seconds << "\">\n";
    for (const auto& t : f.records) {
      s << "  <testcase classname=\"" << xml_escape(f.name) << "\" name=\"transaction_" << t.id << "\" time=\""
        << (t.completed ? t.timing.latency() / clock_mhz * 1e-6 : 0.0) << "\"";
      if (failed(f, t)) {
        const std::string e = t.completed ? first_error(f, t.id) : "not completed: " + first_error(f, std::nullopt);
        s << ">\n   <failure message=\"" << xml_escape(e) << "\"/>\n  </testcase>\n";
      } else {
        s << "/>\n";
      }
    }
    // Errors not tied to a transaction (protocol, environment).
    std::string loose;
    for (const auto& m : f.messages)
      if (m.severity >= uvm::Severity::error && !m.txn) loose += "[" + m.id + "] " + m.text + "\n";
    s << "  <testcase classname=\"" << xml_escape(f.name) << "\" name=\"protocol\"";
    if (loose.empty())
      s << "/>\n";
    else
      s << ">\n   <failure message=\"" << xml_escape(loose.substr(0, loose.find('\n'))) << "\">" << xml_escape(loose)
        << "</failure>\n  </testcase>\n";
    s << " </testsuite>\n";
  }
  s << "</testsuites>\n";
  return s.str();
}

std::string csv(const std::vector<FileResult>& files, double clock_mhz) {
  std::ostringstream s;
  s << "test,transaction,start_cycle,ready_cycle,done_cycle,latency_cycles,interval_cycles,latency_us,"
       "u0_steer,u0_accel,j_min,status,first_error\n";
  for (const auto& f : files)
    for (const auto& t : f.records) {
      s << f.name << "," << t.id << ",";
      if (t.completed) {
        s << t.timing.start << "," << t.timing.ready << "," << t.timing.done << "," << t.timing.latency() << ","
          << (t.timing.interval ? std::to_string(*t.timing.interval) : "") << "," << t.timing.latency() / clock_mhz
          << "," << t.rtl.u0(0) << "," << t.rtl.u0(1) << "," << t.rtl.j_min << ",";
      } else {
        s << ",,,,,,,,,";
      }
      std::string e = failed(f, t) ? first_error(f, t.completed ? std::optional(t.id) : std::nullopt) : "";
      std::replace(e.begin(), e.end(), ',', ';');
      std::replace(e.begin(), e.end(), '"', '\'');
      s << (failed(f, t) ? "fail" : "pass") << ",\"" << e << "\"\n";
    }
  return s.str();
}

}  // namespace

std::string design_for(int K, int N) {
  for (const std::string& d : vl::built_accel_designs()) {
    const vl::AccelInfo info = vl::load_accel_model(vl::accel_plugin_path(d))->info();
    if (info.K == K && info.N == N) return d;
  }
  throw std::runtime_error("no built RTL design has K=" + std::to_string(K) + " N=" + std::to_string(N) +
                           " (generate one with mppi rtl-gen, or pass --design FILE.so)");
}

std::vector<std::string> select_tests(const std::string& dir, const std::string& tests) {
  // dir: one directory, or several separated by commas (their files in that order).
  std::vector<std::string> all;
  std::stringstream dirs(dir);
  for (std::string d; std::getline(dirs, d, ',');)
    if (!d.empty())
      for (std::string& f : vectors::list_transaction_files(d)) all.push_back(std::move(f));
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

RegressionSummary run_regression(const RegressionOptions& o, std::ostream& out) {
  const auto t0 = Clock::now();
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw std::runtime_error("--shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + ": out of range");
  if (o.jobs < 1) throw std::runtime_error("--jobs must be at least 1");
  // Every test loaded (and so checked) before any simulation or report: bad input fails here.
  std::vector<TestInput> all;
  if (o.tests != "none")
    for (const std::string& path : select_tests(o.vectors, o.tests)) all.push_back({stem_of(path), vectors::load_transactions(path), {}});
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
  std::vector<TestInput> tests;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(o.shards)) == o.shard) tests.push_back(std::move(all[i]));
  if (tests.empty()) throw std::runtime_error("shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + " has no tests");
  const Params params = tests.front().file.params;
  for (const TestInput& t : tests)
    if (t.file.params.K != params.K || t.file.params.N != params.N)
      throw std::runtime_error(t.name + ": K=" + std::to_string(t.file.params.K) + " N=" + std::to_string(t.file.params.N) +
                               ", but " + tests.front().name + " has K=" + std::to_string(params.K) + " N=" +
                               std::to_string(params.N));
  const std::string design = o.design == "auto" ? design_for(params.K, params.N) : o.design;
  const vl::AccelInfo info = vl::load_accel_model(vl::accel_plugin_path(design))->info();
  if (info.K && (info.K != params.K || info.N != params.N))
    throw std::runtime_error("design '" + info.design + "' is built for K=" + std::to_string(info.K) + " N=" +
                             std::to_string(info.N) + ", the vectors in " + o.vectors + " have K=" +
                             std::to_string(params.K) + " N=" + std::to_string(params.N));
  const double clock_mhz = info.clock_mhz;

  out << "regress: " << tests.size() << " test(s) from " << (o.tests == "none" ? std::string("the generator") : o.vectors)
      << (o.random_tests > 0 && o.tests != "none" ? " and the generator" : "") << " on design '" << info.design << "'";
  if (info.K) out << " (K=" << info.K << " N=" << info.N << " P=" << info.P << ", generated FSM " << info.cycles << " cycles)";
  out << ", " << o.jobs << " job(s)";
  if (o.x_seed) out << ", X seed " << *o.x_seed;
  if (o.start_mix)
    out << ", start/idle mix " << o.mix_seed << " (per test: gaps 0, 1, 2.." << o.max_gap << ", reset 1..16, "
        << (o.x_seed ? "" : "an X seed, ") << "shown with a failure)";
  out << "\n" << std::flush;

  std::vector<FileResult> results(tests.size());
  std::atomic<std::size_t> next{0}, finished{0};
  std::mutex print;
  std::string first_failure;
  auto worker = [&] {
    if (o.jobs > 1) omp_set_num_threads(1);  // the workers are the parallelism
    for (std::size_t i; (i = next++) < tests.size();) {
      std::optional<TraceWindow> trace;
      if (!o.trace.empty() && i == 0) trace = TraceWindow{o.trace, o.trace_from, o.trace_to};
      FileResult r = run_file(o, design, tests[i], trace);
      if (r.errors && o.trace_on_fail) {
        // Rerun the file with a window around its first failing transaction: the same inputs
        // and a fresh model make the rerun cycle-identical.
        std::uint64_t from = 0, to = 0;
        for (const auto& t : r.records)
          if (failed(r, t)) {
            from = t.timing.start > 10 ? t.timing.start - 10 : 0;
            to = t.completed ? t.timing.done + 10 : t.timing.start + std::max<std::uint64_t>(info.cycles, 1000) * 3;
            if (!t.completed) from = 0;
            break;
          }
        if (to == 0) to = r.cycles;
        const std::string file =
            (fs::path(o.out) / (r.name + "_fail" + (info.fst ? ".fst" : ".vcd"))).string();
        fs::create_directories(o.out);
        (void)run_file(o, design, tests[i], TraceWindow{file, from, to});  // only the trace is wanted
        r.trace = file + " (cycles " + std::to_string(from) + ".." + std::to_string(to) + ")";
      }
      const std::size_t done = ++finished;
      if (!o.quiet) {
        std::size_t pass = 0;
        for (const auto& t : r.records) pass += !failed(r, t);
        const std::lock_guard<std::mutex> lock(print);
        char line[256];
        std::snprintf(line, sizeof line, "[%3zu/%zu] %-16s %2zu/%zu pass  %8llu cycles  %6.1f kcycles/s  (%.0f s)\n", done,
                      tests.size(), r.name.c_str(), pass, r.records.size(), static_cast<unsigned long long>(r.cycles),
                      r.sim_seconds > 0 ? r.cycles / r.sim_seconds / 1e3 : 0.0, seconds_since(t0));
        out << line;
        if (r.errors) out << "          first error: " << first_error(r, std::nullopt) << " (" << r.setup << ")\n";
        if (!r.trace.empty()) out << "          trace: " << r.trace << "\n";
        out << std::flush;
      }
      results[i] = std::move(r);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min<int>(o.jobs, static_cast<int>(tests.size())); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  // Aggregate in file order, whatever the threads did.
  RegressionSummary s;
  s.files = results.size();
  std::vector<uvm::TxnTiming> timings;
  uvm::ReportServer merged(nullptr);
  std::uint64_t offset = 0, id = 0;
  const hls::KernelParams kp0 = kernel_params(params, info.lanes());
  MppiCoverage coverage(kp0, info.G);
  for (const auto& f : results) {
    for (const auto& t : f.records) {
      ++s.transactions;
      if (failed(f, t)) {
        ++s.failed;
        if (first_failure.empty()) first_failure = f.name + ": " + first_error(f, t.completed ? std::optional(t.id) : std::nullopt);
      } else {
        ++s.passed;
      }
      if (t.completed) {
        // One long run as the table sees it: files back to back.
        uvm::TxnTiming g = t.timing;
        g.id = id;
        g.start += offset;
        g.ready += offset;
        g.done += offset;
        timings.push_back(g);
        if (failed(f, t)) merged.error(f.name, first_error(f, t.id), id);
        coverage.sample(t.coverage);
      }
      ++id;
    }
    for (const auto& m : f.messages)
      if (m.severity >= uvm::Severity::error && !m.txn) merged.error(f.name, m.text);
    offset += f.cycles;
    s.cycles += f.cycles;
    s.sim_seconds += f.sim_seconds;
    s.csim_seconds += f.csim_seconds;
  }
  s.pass = s.failed == 0 && s.transactions > 0 && merged.exit_status() == 0;

  const uvm::CosimReport table(info.design, clock_mhz, timings, merged);
  fs::create_directories(o.out);
  const fs::path dir(o.out);
  write_file_atomic((dir / "cosim.txt").string(), table.text());
  write_file_atomic((dir / "transactions.csv").string(), csv(results, clock_mhz));
  const std::string xml = junit(results, clock_mhz);
  write_file_atomic((dir / "junit.xml").string(), xml);
  if (!o.junit.empty()) write_file_atomic(o.junit, xml);
  coverage.collector().write((dir / "coverage.txt").string(), (dir / "coverage.json").string());
  s.wall_seconds = seconds_since(t0);

  out << "\n" << table.text();
  char line[512];
  std::snprintf(line, sizeof line,
                "\nregress: %zu/%zu transactions passed (bit-exact vs C simulation, within tolerance of golden) in %zu "
                "test(s); %s\n"
                "regress: %llu cycles simulated, %.1f kcycles/s per job (testbench included); C simulation %.1f s, "
                "RTL %.1f s, wall %.1f s\n",
                s.passed, s.transactions, s.files, s.pass ? "PASS" : "FAIL", static_cast<unsigned long long>(s.cycles),
                s.sim_seconds > 0 ? s.cycles / s.sim_seconds / 1e3 : 0.0, s.csim_seconds, s.sim_seconds, s.wall_seconds);
  out << line;
  std::size_t golden_checked = 0;
  for (const auto& f : results)
    for (const auto& t : f.records) golden_checked += t.golden_checked;
  out << "regress: golden tolerance checked on " << golden_checked << " of " << s.transactions
      << " (not applicable: no golden outputs, or saturation in the fixed-point formats)\n";
  out << "regress: functional coverage " << coverage.collector().coverage() << "% ("
      << (coverage.collector().goals_met() ? "all goals met" : "goals not all met") << "), see " << (dir / "coverage.txt").string() << "\n";
  if (!first_failure.empty()) out << "regress: first failure: " << first_failure << "\n";
  out << "regress: reports in " << o.out << " (cosim.txt, transactions.csv, junit.xml, coverage.txt/json)\n";
  return s;
}

}  // namespace mppi::tb
