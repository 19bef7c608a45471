// The MPPI testbench (apps/testbench) on the Verilated accelerator plugins: the regression on
// subsets at ci and paper, identical results under five X seeds, reset in the middle of a
// transaction, back-to-back and gapped ap_start, a trace window with the stage signals named,
// and the failures it must report (a wrong expected value, a watchdog).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/csim/csim_controller.hpp"
#include "apps/testbench/accel_environment.hpp"
#include "apps/testbench/directed_transactions.hpp"
#include "apps/testbench/mppi_coverage.hpp"
#include "apps/testbench/noise_corners.hpp"
#include "apps/testbench/random_transactions.hpp"
#include "apps/testbench/regression.hpp"
#include "apps/testbench/test_setup.hpp"
#include "golden/noise.hpp"
#include "vectors/transaction_file.hpp"
#include "tests/common/scratch_dir.hpp"

using namespace mppi;
namespace fs = std::filesystem;

namespace {

const std::string kVectors = std::string(MPPI_VECTORS_DIR) + "/transactions";
const std::string kVectorsCi = std::string(MPPI_VECTORS_DIR) + "/transactions_ci";

using testing_support::scratch_dir;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

tb::RegressionOptions options(const std::string& vectors, const std::string& out) {
  tb::RegressionOptions o;
  o.vectors = vectors;
  o.out = out;
  o.quiet = true;
  return o;
}

TEST(Testbench, CiRegressionPasses) {
  const std::string out = scratch_dir("ci");
  std::ostringstream log;
  const tb::RegressionSummary s = tb::run_regression(options(kVectorsCi, out), log);
  EXPECT_TRUE(s.pass) << log.str();
  EXPECT_EQ(s.transactions, 100u);
  EXPECT_EQ(s.passed, 100u);
  for (const char* f : {"cosim.txt", "transactions.csv", "junit.xml", "coverage.txt", "coverage.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  EXPECT_NE(slurp(out + "/cosim.txt").find("Pass"), std::string::npos);
  std::printf("%s", log.str().c_str());
}

TEST(Testbench, PaperRegressionSubsetPasses) {
  const std::string out = scratch_dir("paper");
  tb::RegressionOptions o = options(kVectors, out);
  o.tests = "track1_start00,track3_start05,track5_start10";
  o.jobs = 2;
  std::ostringstream log;
  const tb::RegressionSummary s = tb::run_regression(o, log);
  EXPECT_TRUE(s.pass) << log.str();
  EXPECT_EQ(s.transactions, 60u);
  // Every latency is the generated FSM's count (2289 at paper, from the design's info header).
  const long long cycles = vl::load_accel_model(vl::accel_plugin_path("paper"))->info().cycles;
  EXPECT_EQ(cycles, 2289);
  char row[64];
  std::snprintf(row, sizeof row, "|%10lld|%10.1f|%10lld|", cycles, static_cast<double>(cycles), cycles);
  EXPECT_NE(slurp(out + "/cosim.txt").find(row), std::string::npos) << row << "\n" << slurp(out + "/cosim.txt");
}

// Random initial values (--x-initial unique) under five seeds: the same outputs and the same
// cycles as the zero-initialised run, transaction by transaction.
void check_x_seeds(const std::string& vectors, const std::string& tag) {
  tb::RegressionOptions o = options(vectors, scratch_dir("x_ref_" + tag));
  o.tests = "2";
  o.transactions = 5;
  std::ostringstream log;
  ASSERT_TRUE(tb::run_regression(o, log).pass) << log.str();
  const std::string reference = slurp(o.out + "/transactions.csv");
  for (std::uint64_t seed : {1u, 7u, 42u, 1234u, 987654321u}) {
    o.x_seed = seed;
    o.out = scratch_dir("x_" + tag + std::to_string(seed));
    const tb::RegressionSummary s = tb::run_regression(o, log);
    EXPECT_TRUE(s.pass) << "seed " << seed << "\n" << log.str();
    EXPECT_EQ(slurp(o.out + "/transactions.csv"), reference) << "seed " << seed;
  }
}
// The seeds do reach the model: before reset, the output registers hold per-seed random values
// (zero without a seed), so the identical results above are not identical by accident.
TEST(Testbench, XSeedsRandomiseUninitialisedState) {
  const auto plain = vl::load_accel_model(vl::accel_plugin_path("ci"));
  EXPECT_EQ(plain->pins().j_min, 0u);
  std::set<std::uint64_t> values;
  for (std::uint64_t seed : {1u, 7u, 42u, 1234u, 987654321u})
    values.insert(vl::load_accel_model(vl::accel_plugin_path("ci"), vl::x_random_args(seed))->pins().j_min);
  EXPECT_GE(values.size(), 4u);
}
TEST(Testbench, XSeedsGiveIdenticalResultsCi) { check_x_seeds(kVectorsCi, "ci"); }
TEST(Testbench, XSeedsGiveIdenticalResultsPaper) { check_x_seeds(kVectors, "paper"); }

// A direct environment on the ci model with the transactions of one recorded file.
struct Direct {
  Direct() : model(vl::load_accel_model(vl::accel_plugin_path("ci"))), clock(*model) {
    file = vectors::load_transactions(kVectorsCi + "/track2_start00.txt");
    kp = kernel_params(file.params, model->info().P);
  }
  tb::AccelTransaction item(std::size_t i, std::uint64_t id) const {
    tb::AccelTransaction t;
    t.id = id;
    t.source = "track2_start00#" + std::to_string(i);
    t.kp = std::make_shared<const hls::KernelParams>(kp);
    t.in = kernel_input(kp, file.transactions.at(i).in);
    t.golden = file.transactions.at(i).out;
    return t;
  }
  std::unique_ptr<vl::AccelModel> model;
  tb::AccelClock clock;
  vectors::TransactionFile file;
  hls::KernelParams kp;
};

TEST(Testbench, ResetInTheMiddleOfATransactionThenACleanOne) {
  Direct d;
  {
    uvm::ReportServer reports(nullptr);
    tb::AccelEnvironment env(*d.model, d.clock, reports, d.kp, {});
    env.submit(d.item(0, 0));
    env.reset_phase(4);
    // Halfway through the rollouts (the transaction takes 420 cycles at ci).
    ASSERT_FALSE(env.run_cycles(200));
    EXPECT_FALSE(d.model->pins().ap_idle);
    EXPECT_EQ(reports.count(uvm::Severity::error), 0u);
  }
  d.model->reset(3);  // reset mid-transaction
  EXPECT_TRUE(d.model->pins().ap_idle);
  EXPECT_FALSE(d.model->pins().ap_done);
  uvm::ReportServer reports(nullptr);
  tb::AccelEnvironment env(*d.model, d.clock, reports, d.kp, {});
  for (std::uint64_t i = 0; i < 3; ++i) env.submit(d.item(i + 1, i));
  env.reset_phase(0);  // no further reset: the one above must have been enough
  env.run_phase(100000);
  env.check_phase();
  EXPECT_EQ(reports.exit_status(), 0) << reports.summary() << (reports.messages().empty() ? "" : reports.messages()[0].text);
  EXPECT_EQ(env.exact().matched(), 3u);
  EXPECT_EQ(env.golden().matched(), 3u);
}

// Back to back (ap_start held high across ap_ready) and with idle gaps: correct results, and
// the interval is the latency + 1 (the ap_done cycle back to idle) + the gap.
TEST(Testbench, BackToBackAndGappedStarts) {
  Direct d;
  uvm::ReportServer reports(nullptr);
  tb::AccelEnvironment env(*d.model, d.clock, reports, d.kp, {});
  const unsigned gaps[] = {0, 0, 0, 5, 1, 17, 0};
  for (std::uint64_t i = 0; i < std::size(gaps); ++i) env.submit(d.item(i, i), gaps[i]);
  env.reset_phase(4);
  env.run_phase(100000);
  env.check_phase();
  ASSERT_EQ(reports.exit_status(), 0) << (reports.messages().empty() ? "" : reports.messages()[0].text);
  ASSERT_EQ(env.completed().size(), std::size(gaps));
  const auto latency = static_cast<std::uint64_t>(d.model->info().cycles);
  for (std::size_t i = 1; i < std::size(gaps); ++i) {
    ASSERT_TRUE(env.completed()[i].interval.has_value());
    EXPECT_EQ(*env.completed()[i].interval, latency + 1 + gaps[i]) << "transaction " << i;
  }
  EXPECT_EQ(env.exact().matched(), std::size(gaps));
}

// The scoreboard catches a wrong expected value and names the field, both values and the cycle.
TEST(Testbench, ScoreboardReportsAWrongOutput) {
  Direct d;
  uvm::ReportServer reports(nullptr);
  tb::AccelEnvironment env(*d.model, d.clock, reports, d.kp, {});
  tb::AccelTransaction t = d.item(3, 0);
  t.golden->u0(1) += 5.0;  // the golden reference now disagrees beyond the tolerance (1.26 at ci)
  env.submit(t);
  env.reset_phase(4);
  env.run_phase(100000);
  env.check_phase();
  EXPECT_EQ(env.exact().matched(), 1u);  // bit-exact against the C simulation still
  ASSERT_TRUE(env.golden().first_mismatch().has_value());
  const std::string text = uvm::describe(*env.golden().first_mismatch());
  EXPECT_NE(text.find("u0_accel"), std::string::npos) << text;
  EXPECT_NE(text.find("exceeds the tolerance"), std::string::npos) << text;
  EXPECT_NE(text.find("rtl 0x"), std::string::npos) << text;  // both values in hex and real
  EXPECT_NE(text.find("cycle "), std::string::npos) << text;
  EXPECT_EQ(reports.exit_status(), 1);
}

// A saturation in a class the kernel's formats keep from saturating (noise, weight, internal) is an
// illegal coverage bin, which AccelEnvironment::record reports as an error of the transaction:
// the RTL's saturations there are equivalent to truncations (mutation/equivalent.tsv) only while
// none acts.
TEST(Testbench, ASaturationThatCannotHappenIsAnIllegalBin) {
  Direct d;
  const tb::AccelTransaction t = d.item(3, 0);
  hls::KernelOutput csim;
  const tb::AccelTransaction e = tb::expected_by_csim(t, &csim);
  const tb::MppiCoverage cov(d.kp, d.model->info().G);
  EXPECT_TRUE(cov.collector().illegal_of(cov.values(e, csim, {})).empty());
  for (hls::SignalClass c : {hls::SignalClass::kNoise, hls::SignalClass::kWeight, hls::SignalClass::kInternal}) {
    hls::KernelOutput hit = csim;
    hit.saturation.count[static_cast<int>(c)] = 2;
    EXPECT_EQ(cov.collector().illegal_of(cov.values(e, hit, {})),
              std::vector<std::string>{std::string("saturation_") + hls::to_string(c) + ".some"});
  }
  hls::KernelOutput clamp = csim;  // a control saturation is a legal bin
  clamp.saturation.count[static_cast<int>(hls::SignalClass::kControl)] = 1;
  EXPECT_TRUE(cov.collector().illegal_of(cov.values(e, clamp, {})).empty());
}

// A watchdog below the design's latency: the transaction fails, named, instead of hanging.
TEST(Testbench, WatchdogFailsATransactionThatTakesTooLong) {
  tb::RegressionOptions o = options(kVectorsCi, scratch_dir("watchdog"));
  o.tests = "1";
  o.transactions = 2;
  o.watchdog = 100;
  std::ostringstream log;
  const tb::RegressionSummary s = tb::run_regression(o, log);
  EXPECT_FALSE(s.pass);
  EXPECT_NE(log.str().find("no ap_done within 100 cycles"), std::string::npos) << log.str();
  EXPECT_NE(slurp(o.out + "/junit.xml").find("<error message=\"not completed"), std::string::npos);  // never completed
}

// A trace window of one transaction: the file holds only that window, with the FSM phase and the
// four stage signals named.
TEST(Testbench, TraceWindowNamesTheStages) {
  tb::RegressionOptions o = options(kVectorsCi, scratch_dir("trace"));
  o.tests = "1";
  o.transactions = 2;
  o.start_mix = false;  // 4 reset cycles, back to back: the window below
  o.trace = o.out + "/t1.vcd";
  o.trace_from = 430;  // the second transaction: 4 reset cycles + 421 for the first
  o.trace_to = 800;   // inside the run (its last ap_done is near cycle 846)
  std::ostringstream log;
  ASSERT_TRUE(tb::run_regression(o, log).pass) << log.str();
  const std::string vcd = slurp(o.trace);
  ASSERT_FALSE(vcd.empty());
  for (const char* name : {" phase_name ", " stage1_noise ", " stage2_rollout ", " stage3_weight ", " stage4_update ",
                           " ap_start ", " ap_done ", " state "})
    EXPECT_NE(vcd.find(name), std::string::npos) << name;
  // Real time: cycle c's rising edge at c periods of the design's clock (200 MHz: 5000 ps),
  // the falling edge half a period later; nothing before the window, nothing after it.
  EXPECT_NE(vcd.find("$timescale 1ps $end"), std::string::npos);
  EXPECT_NE(vcd.find("\n#2150000\n"), std::string::npos);  // cycle 430
  EXPECT_NE(vcd.find("\n#4000000\n"), std::string::npos);  // cycle 800
  EXPECT_EQ(vcd.find("\n#2145000\n"), std::string::npos);  // cycle 429
  EXPECT_EQ(vcd.find("\n#4005000\n"), std::string::npos);  // cycle 801
  // The view beside it names the stage signals and shows phase_name as ASCII.
  const std::string view = slurp(o.out + "/t1.gtkw");
  EXPECT_NE(view.find("TOP.mppi_accel.phase_name[47:0]"), std::string::npos) << view;
  EXPECT_NE(view.find("@820\nTOP.mppi_accel.phase_name"), std::string::npos) << view;
  EXPECT_NE(view.find("TOP.mppi_accel.stage4_update"), std::string::npos) << view;
}

// The generator: deterministic, half of it inside the golden tolerance's domain, and it reaches
// the corners the recorded steps miss (checked on the coverage it produces).
TEST(Testbench, RandomTransactionsCloseTheCoverage) {
  const Params p = profile("ci");
  const tb::RandomTransactions a = tb::random_transactions(p, 40, 5), b = tb::random_transactions(p, 40, 5);
  ASSERT_EQ(a.file.transactions.size(), 40u);
  EXPECT_EQ(a.file.transactions[7].in.x0, b.file.transactions[7].in.x0);
  EXPECT_EQ(std::count(a.in_domain.begin(), a.in_domain.end(), true), 20);
  tb::RegressionOptions o = options(kVectorsCi, scratch_dir("random"));
  o.tests = "none";
  o.random_tests = 6;
  o.random_params = p;
  o.jobs = 2;
  std::ostringstream log;
  const tb::RegressionSummary s = tb::run_regression(o, log);
  EXPECT_TRUE(s.pass) << log.str();
  EXPECT_EQ(s.transactions, 120u);
  const std::string cov = slurp(o.out + "/coverage.txt");
  for (const char* bin : {"at_min [-1]: 0", "at_max [1]: 0", "over_50pct [257, 512]: 0"})
    EXPECT_EQ(cov.find(bin), std::string::npos) << bin << " not hit:\n" << cov;
}

TEST(Testbench, BadSelectionsAreErrors) {
  std::ostringstream log;
  tb::RegressionOptions o = options(kVectorsCi, scratch_dir("bad"));
  o.tests = "track9_start00";
  EXPECT_THROW(tb::run_regression(o, log), std::invalid_argument);  // a usage error (exit 2), with a suggestion
  o.tests = "all";
  o.design = "paper";  // K=512 against the ci vectors
  EXPECT_THROW(tb::run_regression(o, log), std::runtime_error);
  o.design = "/nonexistent/plugin.so";
  EXPECT_THROW(tb::run_regression(o, log), std::runtime_error);
  EXPECT_FALSE(fs::exists(fs::path(o.out) / "cosim.txt"));  // nothing written on bad input
}

}  // namespace

// The noise corners are reached by running the mixing back: fmix32 and xorshift32 inverted.
TEST(DirectedVectors, NoiseInversesReachTheChosenStates) {
  std::mt19937 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const uint32_t x = rng();
    ASSERT_EQ(noise::fmix32_inverse(noise::fmix32(x)), x);
    uint32_t s = x;
    noise::xorshift32(s);
    ASSERT_EQ(noise::xorshift32_inverse(s), x);
    const uint32_t step = rng(), k = rng() % 512, state = x | 1u;
    ASSERT_EQ(noise::trajectory_state(noise::seed_for_state(state, step, k), step, k), state);
  }
  const uint32_t seed = noise::seed_for_zero_state(77, 300);
  EXPECT_EQ(noise::trajectory_state(seed, 77, 300), noise::kZeroSeedReplacement);
  const tb::NoiseCornerHits h = tb::noise_corner_hits(seed, 77, 512, 16);
  ASSERT_TRUE(h.zero_state.has_value());
  EXPECT_EQ(*h.zero_state, 300);
}

// vectors/directed/ is what the generator makes for the paper design's P and G today (so a change
// of the design, the noise or the parameters shows here: regenerate with mppi directed).
TEST(DirectedVectors, CommittedFilesAreCurrent) {
  const vl::AccelInfo info = vl::load_accel_model(vl::accel_plugin_path("paper"))->info();
  const auto tests = tb::directed_tests(profile("paper"), info.P, info.G);
  ASSERT_EQ(tests.size(), 3u);
  const std::string dir = std::string(MPPI_VECTORS_DIR) + "/directed/";
  for (const auto& t : tests) {
    EXPECT_EQ(vectors::format_transactions(t.file), slurp(dir + t.name + ".txt")) << t.name;
    EXPECT_EQ(t.file.transactions.size(), t.reaches.size());
  }
  EXPECT_EQ(tb::directed_readme(tests, info.P, info.G), slurp(dir + "README.md"));
}

// The per-test start/idle mix: reproducible from the name, every kind of gap in each test.
TEST(Testbench, StartIdleMixPerTest) {
  tb::RegressionOptions o;
  const tb::TestSetup a = tb::test_setup(o, "track1_start00", 20), b = tb::test_setup(o, "track1_start00", 20);
  EXPECT_EQ(a.gaps, b.gaps);
  EXPECT_EQ(a.x_seed, b.x_seed);
  ASSERT_TRUE(a.x_seed.has_value());
  EXPECT_GE(a.reset_cycles, 1u);
  EXPECT_LE(a.reset_cycles, 16u);
  EXPECT_EQ(std::count(a.gaps.begin(), a.gaps.end(), 0u), 8);
  EXPECT_EQ(std::count(a.gaps.begin(), a.gaps.end(), 1u), 4);
  EXPECT_NE(tb::test_setup(o, "track1_start01", 20).x_seed, a.x_seed);
  o.start_mix = false;
  o.gap = 3;
  const tb::TestSetup c = tb::test_setup(o, "track1_start00", 5);
  EXPECT_EQ(c.gaps, std::vector<unsigned>(5, 3u));
  EXPECT_FALSE(c.x_seed.has_value());
  EXPECT_EQ(c.reset_cycles, 4u);
  EXPECT_FALSE(c.power_up_ones);
}

// The power-up corner: about one test in three (by name) starts with every register 1 and a
// one-cycle reset instead of an X seed; never when --seed fixes the X seed.
TEST(Testbench, StartIdleMixPowersUpAllOnesInSomeTests) {
  tb::RegressionOptions o;
  int ones = 0;
  for (int i = 0; i < 60; ++i) {
    const tb::TestSetup s = tb::test_setup(o, "track" + std::to_string(i % 12) + "_start" + std::to_string(i), 5);
    if (!s.power_up_ones) continue;
    ++ones;
    EXPECT_EQ(s.reset_cycles, 1u);
    EXPECT_FALSE(s.x_seed.has_value());
    EXPECT_EQ(s.describe().rfind("power-up all ones, reset 1, ", 0), 0u) << s.describe();
  }
  EXPECT_GE(ones, 10);
  EXPECT_LE(ones, 30);
  o.x_seed = 7;
  for (int i = 0; i < 60; ++i) EXPECT_FALSE(tb::test_setup(o, "t" + std::to_string(i), 5).power_up_ones);
}
