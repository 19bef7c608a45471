// The parts of run_regression (regression.hpp), each its own step: selection of the tests
// (regression.cpp), the worker pool and the rerun of a failing test with a trace
// (regression_pool.cpp), aggregation of the per-test results and the report files
// (regression_report.cpp). Internal to apps/testbench; tests use regression.hpp.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "apps/testbench/accel_environment.hpp"
#include "apps/testbench/regression.hpp"
#include "uvm_lite/report_server.hpp"
#include "vectors/transaction_file.hpp"
#include "verilator/accel_model.hpp"

namespace mppi::tb {

// A test: a recorded file, or a generated one, loaded before anything runs.
struct TestInput {
  std::string name;
  vectors::TransactionFile file;
  std::vector<bool> golden_domain;  // per transaction; empty: all (recorded steps)
};

struct TraceWindow {
  std::string file;
  std::uint64_t from = 0, to = 0;
  bool view = true;  // a GTKWave view beside the file
};

// One test's outcome, as the worker left it.
struct FileResult {
  std::string name;
  std::vector<TransactionRecord> records;  // completed or not, in id order
  std::vector<uvm::Message> messages;      // warnings and worse
  std::size_t errors = 0;
  std::uint64_t cycles = 0;
  double csim_seconds = 0, sim_seconds = 0, wall_seconds = 0;
  std::vector<double> done_wall;  // per record: wall seconds from the run phase's start to its ap_done
  std::string trace;  // the failure trace written, if any (its view: vl::gtkw_path)
  std::uint64_t trace_from = 0, trace_to = 0;
  std::string trace_error;    // a --trace that wrote nothing (the window past the end)
  std::string saif;           // the SAIF written (--saif, the first test only): its summary line
  std::string saif_error;     // why it could not be written
  std::string coverage_file;  // this test's Verilator coverage counters (--coverage)
  std::string design;
  std::string setup;          // its start/idle mix (TestSetup::describe)
  bool skipped = false;       // not run (stop_on_first_failure)
};

// A transaction failed: not completed, or an error names it.
bool failed(const FileResult& f, const TransactionRecord& t);
// "[id] text" of the first error naming txn (any error when txn is empty); "" when none.
std::string first_error(const FileResult& f, std::optional<std::uint64_t> txn);

// --- selection (regression.cpp) ---
// The tests of this shard, loaded and checked to share K and N; throws on bad input.
std::vector<TestInput> select_inputs(const RegressionOptions& o);
// The design for the tests (o.design, or auto, in the flavour the trace and coverage options
// need), checked against their K and N.
vl::AccelInfo resolve_design(const RegressionOptions& o, const Params& params, std::string& design);
// Trace options checked before anything runs: the extensions, the window, a writable file.
void check_trace_options(const RegressionOptions& o);

// --- the worker pool (regression_pool.cpp) ---
// Every test through its own fresh model, o.jobs at a time, progress lines on `out`; a failing
// test is rerun with a trace window when o.trace_on_fail. Results in the order of `tests`.
std::vector<FileResult> run_pool(const RegressionOptions& o, const std::string& design, const vl::AccelInfo& info,
                                 const std::vector<TestInput>& tests, std::ostream& out);

// --- aggregation and reports (regression_report.cpp) ---
struct Aggregate {
  RegressionSummary summary;
  std::vector<uvm::TxnTiming> timings;  // the tests back to back, as one run
  uvm::ReportServer merged{nullptr};    // one error per failing transaction, and the loose ones
  MppiCoverage coverage;
  std::size_t golden_checked = 0;
  std::string first_failure;

  Aggregate(const hls::KernelParams& kp, int G) : coverage(kp, G) {}
};
void aggregate(const std::vector<FileResult>& results, Aggregate& a);
// The tests' coverage counters summed into one Verilator coverage file (same points add up).
void merge_coverage_files(const std::vector<std::string>& files, const std::string& out);
// Every report file, through the one writer of each kind; the final lines on `out`.
void write_reports(const RegressionOptions& o, const vl::AccelInfo& info, const std::vector<FileResult>& results,
                   const Aggregate& a);
// index.html: the same results as one static page (regression_html.cpp).
void write_index_html(const RegressionOptions& o, const vl::AccelInfo& info, const std::vector<FileResult>& results,
                      const Aggregate& a);
void print_summary(const RegressionOptions& o, const vl::AccelInfo& info, const Aggregate& a, std::ostream& out);

}  // namespace mppi::tb
