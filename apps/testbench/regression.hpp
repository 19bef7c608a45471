// The RTL regression: recorded transaction files (one "test" each) through the Verilated
// accelerator in AccelEnvironment, files spread over worker threads (each its own model), with
// progress, a Vitis-cosim table, per-transaction CSV, JUnit XML and coverage reports. Every
// file runs on a fresh model after reset, so its cycles (and a trace window) are reproducible
// on a rerun of that file alone.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "golden/params.hpp"

namespace mppi::tb {

struct RegressionOptions {
  std::string design = "auto";   // a built design (vl::accel_plugin_path), a plugin file, or auto:
                                 // the built design with the vectors' K and N
  std::string vectors;           // directories or files of transactions, comma-separated (their files in that order)
  std::string tests = "all";     // "all", "none", a count (the first N files), or names and globs
                                 // (track1_*, track2), comma-separated; random_s<seed> names a generated test
  int random_tests = 0;          // also this many generated tests of 20 (random_transactions.hpp)
  std::uint64_t random_seed = 1; // the first generated test's seed (then +1 each)
  Params random_params;          // their parameters when no recorded test is selected
  int shard = 0, shards = 1;     // file i (in name order, after --tests) runs in shard i mod shards
  int transactions = 0;          // per file, 0: all
  int jobs = 1;                  // worker threads
  unsigned gap = 0;              // idle cycles between ap_ready and the next ap_start (start_mix off)
  // Start/idle variety per test (test_setup.hpp): mixed gaps (0, 1, 2..max_gap), a random reset
  // length and random X initial values, from a seed per test (its name and mix_seed).
  bool start_mix = true;
  std::uint64_t mix_seed = 1;
  unsigned max_gap = 300;
  std::uint64_t watchdog = 0;    // cycles; 0: from the design's cycle count
  std::optional<std::uint64_t> x_seed;  // random X initial values with this seed (all tests)
  std::string out = "regress";   // report directory
  std::string junit;             // also write the JUnit XML here
  bool trace_on_fail = false;    // rerun a failing file tracing its first failing transaction ...
  std::string fail_trace_format = "vcd";  // ... into <out>/<test>_fail.vcd or .fst
  std::string trace;             // trace the first selected file (.vcd or .fst: the format) ...
  std::uint64_t trace_from = 0, trace_to = std::numeric_limits<std::uint64_t>::max();  // ... over these cycles
  int trace_depth = 0;           // hierarchy levels traced, 0: all
  bool trace_window_set = false; // trace_from or trace_to given (else --saif takes the first transaction)
  std::string saif;              // switching activity (SAIF 2.0) of the first selected file over the trace
                                 // window, or its first transaction (ap_start to ap_done) when none is set
  bool coverage = false;         // RTL code coverage (the design's _cov plugin): <out>/coverage_rtl.dat
  bool list = false;             // print the selected tests and stop
  bool rerun_failed = false;     // select the tests that failed in <out>/transactions.csv
  bool stop_on_first_failure = false;  // no new test starts after a failure; the rest are skipped
  bool quiet = false;            // no per-file progress lines
};

struct RegressionSummary {
  std::size_t files = 0, transactions = 0, passed = 0, failed = 0;
  std::size_t skipped_files = 0;  // not run after a failure (stop_on_first_failure)
  std::uint64_t cycles = 0;       // simulated, all files
  double sim_seconds = 0;         // wall time in the run phases (testbench included), summed over workers
  double csim_seconds = 0;        // wall time of the expected outputs (C simulation)
  double wall_seconds = 0;
  bool pass = false;
};

// Runs, prints progress and the table to `out`, writes the reports; throws std::runtime_error
// on bad input (a file, a design, a selection) before any report is written.
RegressionSummary run_regression(const RegressionOptions& o, std::ostream& out);

// The built design (vl::built_accel_designs) for these sizes; throws when there is none.
std::string design_for(int K, int N);

// The files of `vectors` (a directory, or one file) selected by `tests` (names, globs, a count);
// throws naming an unknown test. Names of generated tests (random_s<seed>) are left to the caller.
std::vector<std::string> select_tests(const std::string& vectors, const std::string& tests);

// The tests that failed in a regression's transactions.csv (format 2), comma-separated.
std::string failed_tests(const std::string& transactions_csv);

// The plugin of `design` (a built name or a .so) for a trace format (".vcd", ".fst", "" for
// none) and coverage: built names get their flavour (libmppi_accel_<d>_fst.so, _cov.so).
std::string design_flavour(const std::string& design, const std::string& trace_extension, bool coverage);

}  // namespace mppi::tb
