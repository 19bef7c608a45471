// The worker pool of the regression: each test through its own fresh model (a uvm::Test), the
// tests spread over o.jobs threads, one progress line per finished test, and the rerun of a
// failing test with a trace window around its first failing transaction.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>

#include "apps/csim/csim_controller.hpp"
#include "apps/testbench/regression_parts.hpp"
#include "apps/testbench/test_setup.hpp"
#include "common/atomic_file.hpp"
#include "common/saif.hpp"
#include "uvm_lite/test.hpp"

namespace mppi::tb {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// One transaction file through one fresh model: the uvm test.
class FileTest final : public uvm::Test {
 public:
  FileTest(uvm::ReportServer& reports, const RegressionOptions& o, const std::string& design, const TestInput& input,
           std::optional<TraceWindow> trace)
      : uvm::Test(input.name, reports), o_(o), design_(design), input_(input), trace_(std::move(trace)) {}

  void build() override {
    const auto& txns = input_.file.transactions;
    const std::size_t n = o_.transactions > 0 ? std::min<std::size_t>(o_.transactions, txns.size()) : txns.size();
    setup = test_setup(o_, name(), n);
    reset_cycles = setup.reset_cycles;
    std::vector<std::string> args;
    if (setup.power_up_ones)
      args = vl::x_ones_args();
    else if (setup.x_seed)
      args = vl::x_random_args(*setup.x_seed);
    model_ = vl::load_accel_model(vl::accel_plugin_path(design_), args);
    if (trace_) {
      vl::TraceOptions t{o_.trace_depth, std::nullopt};
      if (trace_->view) t.view = vl::mppi_accel_view();
      model_->trace_window(trace_->file, trace_->from, trace_->to, t);
    }
    clock_ = std::make_unique<AccelClock>(*model_);
    const hls::KernelParams kp = kernel_params(input_.file.params, model_->info().lanes());
    env_ = std::make_unique<AccelEnvironment>(*model_, *clock_, reports(), kp, AccelEnvironment::Config{o_.watchdog, true});
    env_->on_record = [this](const TransactionRecord& r) { done_wall[r.id] = seconds_since(run_start_); };
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      AccelTransaction t;
      t.id = i;
      t.source = name() + "#" + std::to_string(i);
      t.kp = std::make_shared<const hls::KernelParams>(kp);
      t.in = kernel_input(kp, txns[i].in);
      if (input_.golden_domain.empty() || input_.golden_domain[i]) t.golden = txns[i].out;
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
      trace_written = model_->trace_written();
      if (!coverage_file.empty()) model_->write_coverage(coverage_file);
    }
  }
  const AccelEnvironment* environment() const { return env_.get(); }
  const vl::AccelModel* model() const { return model_.get(); }

  double csim_seconds = 0, sim_seconds = 0;
  std::uint64_t cycles = 0;
  bool trace_written = false;
  TestSetup setup;
  std::string coverage_file;            // write the coverage counters here at the end
  std::map<std::uint64_t, double> done_wall;  // per transaction: its ap_done, seconds into the run

 private:
  const RegressionOptions& o_;
  std::string design_;
  const TestInput& input_;
  std::optional<TraceWindow> trace_;
  std::unique_ptr<vl::AccelModel> model_;
  std::unique_ptr<AccelClock> clock_;
  std::unique_ptr<AccelEnvironment> env_;
  Clock::time_point run_start_ = Clock::now();
};

FileResult run_file(const RegressionOptions& o, const std::string& design, const TestInput& input,
                    std::optional<TraceWindow> trace, bool coverage = false) {
  const auto t0 = Clock::now();
  FileResult r;
  r.name = input.name;
  uvm::ReportServer reports(nullptr);  // messages go to the reports, not interleaved on stderr
  FileTest test(reports, o, design, input, trace);
  if (coverage) {
    fs::create_directories(o.out);
    test.coverage_file = r.coverage_file = (fs::path(o.out) / (".coverage_" + input.name + ".dat")).string();
  }
  test.run();
  if (trace && !test.trace_written)
    r.trace_error = "--trace " + trace->file + ": nothing written, the window " + std::to_string(trace->from) + ".." +
                    std::to_string(trace->to) + " is past the end of " + input.name + " (cycles 0.." +
                    std::to_string(test.cycles) + ")";
  r.errors = reports.count(uvm::Severity::error) + reports.count(uvm::Severity::fatal);
  r.messages = reports.messages();
  r.cycles = test.cycles;
  r.csim_seconds = test.csim_seconds;
  r.sim_seconds = test.sim_seconds;
  r.setup = test.setup.describe();
  if (test.model()) r.design = test.model()->info().design;
  if (const AccelEnvironment* env = test.environment())
    for (const auto& [id, rec] : env->records()) {
      r.records.push_back(rec);
      const auto w = test.done_wall.find(id);
      r.done_wall.push_back(w == test.done_wall.end() ? test.sim_seconds : w->second);
    }
  r.wall_seconds = seconds_since(t0);
  return r;
}

// The window around the first failing transaction: from 10 cycles before its ap_start to 10
// after its ap_done (from reset to three design lengths on, when it never completed).
TraceWindow failure_window(const RegressionOptions& o, const vl::AccelInfo& info, const FileResult& r) {
  TraceWindow w{(fs::path(o.out) / (r.name + "_fail" + (info.fst ? ".fst" : ".vcd"))).string(), 0, 0};
  for (const auto& t : r.records)
    if (failed(r, t)) {
      w.from = t.completed && t.timing.start > 10 ? t.timing.start - 10 : 0;
      w.to = t.completed ? t.timing.done + 10 : t.timing.start + std::max<std::uint64_t>(info.cycles, 1000) * 3;
      break;
    }
  if (w.to == 0) w.to = r.cycles;
  return w;
}

// Rerun the file with a window around its first failing transaction: the same inputs and a
// fresh model make the rerun cycle-identical. Only the trace is wanted from it.
void rerun_with_trace(const RegressionOptions& o, const std::string& design, const vl::AccelInfo& info,
                      const TestInput& input, FileResult& r) {
  const TraceWindow w = failure_window(o, info, r);
  fs::create_directories(o.out);
  (void)run_file(o, design, input, w);
  r.trace = w.file;
  r.trace_from = w.from;
  r.trace_to = w.to;
}

// The switching activity of the first test as SAIF: a rerun (cycle-identical, as for the failure
// trace) tracing a temporary VCD beside the SAIF from one cycle before the window, so every bit's
// value at the window's start is known and a clock's first edge inside it counts; the VCD is
// converted over exactly the window's cycles [from, to] (times from x period to (to + 1) x period)
// and the SAIF written whole (write_file_atomic), the VCD removed.
void write_saif_of(const RegressionOptions& o, const std::string& design, const vl::AccelInfo& info,
                   const TestInput& input, FileResult& r) {
  std::uint64_t from = o.trace_from, to = o.trace_to;
  if (!o.trace_window_set) {
    const TransactionRecord* first = nullptr;
    for (const auto& t : r.records)
      if (t.completed) {
        first = &t;
        break;
      }
    if (!first || first->timing.done <= first->timing.start) {
      r.saif_error = "--saif " + o.saif + ": " + input.name +
                     " completed no transaction to take the window from (give --trace-from and --trace-to)";
      return;
    }
    from = first->timing.start;
    to = first->timing.done - 1;
  }
  to = std::min(to, r.cycles);
  if (from > to) {
    r.saif_error = "--saif " + o.saif + ": nothing written, the window " + std::to_string(from) + ".." +
                   std::to_string(o.trace_to) + " is past the end of " + input.name + " (cycles 0.." +
                   std::to_string(r.cycles) + ")";
    return;
  }
  const std::string vcd = o.saif + ".tmp." + std::to_string(::getpid()) + ".vcd";
  const auto t0 = Clock::now();
  try {
    const FileResult rerun = run_file(o, design, input, TraceWindow{vcd, from > 0 ? from - 1 : 0, to, false});
    if (!rerun.trace_error.empty()) throw std::runtime_error(rerun.trace_error);
    // The harness's period (model_harness.hpp, set_clock_mhz) in the trace's time unit.
    const double unit = saif::vcd_timescale_seconds(vcd);
    const auto half = std::max<long long>(std::llround(1.0 / unit / (info.clock_mhz * 1e6) / 2), 1);
    const std::uint64_t period = 2 * static_cast<std::uint64_t>(half);
    const std::uint64_t vcd_bytes = fs::file_size(vcd);
    const saif::Activity a = saif::read_vcd_file(vcd, saif::Window{from * period, (to + 1) * period});
    const std::string text = saif::write_saif(a, {"mppi_accel", "", "mppi-rtl", "mppi regress", MPPI_VERSION});
    fs::remove(vcd);
    write_file_atomic(o.saif, text);
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: cycles %llu..%llu of %s (%llu cycles, DURATION %llu x %s), %zu nets in %zu bits; %.1f MB, "
                  "from a %.1f MB VCD in %.1f s",
                  o.saif.c_str(), static_cast<unsigned long long>(from), static_cast<unsigned long long>(to),
                  input.name.c_str(), static_cast<unsigned long long>(to - from + 1),
                  static_cast<unsigned long long>(a.duration()), a.timescale.c_str(), a.nets, a.bits.size(),
                  static_cast<double>(text.size()) / 1e6, static_cast<double>(vcd_bytes) / 1e6, seconds_since(t0));
    r.saif = line;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(vcd, ec);
    r.saif_error = std::string("--saif ") + o.saif + ": " + e.what();
  }
}

void print_progress(std::ostream& out, std::size_t done, std::size_t total, const FileResult& r, double elapsed) {
  std::size_t pass = 0;
  for (const auto& t : r.records) pass += !failed(r, t);
  char line[256];
  std::snprintf(line, sizeof line, "[%3zu/%zu] %-16s %2zu/%zu pass  %8llu cycles  %6.1f kcycles/s  (%.0f s)\n", done, total,
                r.name.c_str(), pass, r.records.size(), static_cast<unsigned long long>(r.cycles),
                r.sim_seconds > 0 ? r.cycles / r.sim_seconds / 1e3 : 0.0, elapsed);
  out << line;
  if (r.errors) out << "          first error: " << first_error(r, std::nullopt) << " (" << r.setup << ")\n";
  if (!r.trace.empty())
    out << "          trace: " << r.trace << " (cycles " << r.trace_from << ".." << r.trace_to << "), view "
        << vl::gtkw_path(r.trace) << "\n";
  if (!r.saif.empty()) out << "          saif: " << r.saif << "\n";
  out << std::flush;
}

}  // namespace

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

std::vector<FileResult> run_pool(const RegressionOptions& o, const std::string& design, const vl::AccelInfo& info,
                                 const std::vector<TestInput>& tests, std::ostream& out) {
  const auto t0 = Clock::now();
  std::vector<FileResult> results(tests.size());
  for (std::size_t i = 0; i < tests.size(); ++i) {
    results[i].name = tests[i].name;
    results[i].skipped = true;  // until a worker runs it
  }
  std::atomic<std::size_t> next{0}, finished{0};
  std::atomic<bool> stop{false};
  std::mutex print;
  auto worker = [&] {
    if (o.jobs > 1) omp_set_num_threads(1);  // the workers are the parallelism
    for (std::size_t i; !stop && (i = next++) < tests.size();) {
      std::optional<TraceWindow> trace;
      if (!o.trace.empty() && i == 0) trace = TraceWindow{o.trace, o.trace_from, o.trace_to};
      FileResult r = run_file(o, design, tests[i], trace, o.coverage);
      if (r.errors && o.stop_on_first_failure) stop = true;
      if (r.errors && o.trace_on_fail) rerun_with_trace(o, design, info, tests[i], r);
      if (!o.saif.empty() && i == 0) write_saif_of(o, design, info, tests[i], r);
      const std::size_t done = ++finished;
      if (!o.quiet) {
        const std::lock_guard<std::mutex> lock(print);
        print_progress(out, done, tests.size(), r, seconds_since(t0));
      }
      results[i] = std::move(r);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min<int>(o.jobs, static_cast<int>(tests.size())); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

}  // namespace mppi::tb
