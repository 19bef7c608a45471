// uvm_lite and the Verilator harness on tests/rtl/tiny_adder.v (c[i] = a[i] + b[i] + offset,
// latency N+3, back-to-back interval N+4) and its broken variants: every check must fire on the
// variant built to trip it, and stay quiet on the correct design.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "Vtiny_adder_bug0.h"
#include "Vtiny_adder_bug1.h"
#include "Vtiny_adder_bug2.h"
#include "Vtiny_adder_bug3.h"
#include "Vtiny_adder_bug4.h"
#include "common/atomic_file.hpp"
#include "uvm_lite/ap_ctrl_hs.hpp"
#include "uvm_lite/ap_ctrl_hs_check.hpp"
#include "uvm_lite/assertion_check.hpp"
#include "uvm_lite/ap_vld_check.hpp"
#include "uvm_lite/ap_memory.hpp"
#include "uvm_lite/cosim_report.hpp"
#include "uvm_lite/coverage.hpp"
#include "uvm_lite/csv.hpp"
#include "uvm_lite/junit.hpp"
#include "uvm_lite/driver.hpp"
#include "uvm_lite/environment.hpp"
#include "uvm_lite/monitor.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/scalar.hpp"
#include "uvm_lite/scoreboard.hpp"
#include "uvm_lite/sequence.hpp"
#include "uvm_lite/test.hpp"
#include "uvm_lite/vitis_buses.hpp"
#include "verilator/model_harness.hpp"
#include "tests/common/scratch_dir.hpp"

namespace fs = std::filesystem;
namespace uvm = mppi::uvm;
namespace vl = mppi::vl;

namespace {

constexpr unsigned kN = 6;  // the DUT's default parameters
constexpr unsigned kW = 16;
constexpr std::uint64_t kLatency = kN + 3;
constexpr std::uint64_t kInterval = kN + 4;

MPPI_AP_MEMORY_RO_BUS(ABus, a, 0)
MPPI_AP_MEMORY_RO_BUS(BBus, b, 0)
MPPI_AP_MEMORY_WO_BUS(CBus, c, 0)
MPPI_SCALAR_IN_BUS(OffsetBus, offset)

struct AdderItem : uvm::SequenceItem {
  std::vector<std::uint64_t> a, b, c;
  std::uint64_t offset = 0;
  // Results shown as Q11.4 so a mismatch report has a fractional real value.
  std::vector<uvm::Field> fields() const override { return {{"c", {kW, 4, true}, c}}; }
};

AdderItem with_reference(AdderItem item) {
  item.c.resize(kN);
  for (unsigned i = 0; i < kN; ++i) item.c[i] = (item.a[i] + item.b[i] + item.offset) & 0xffff;
  return item;
}

AdderItem make_item(std::size_t k) {
  AdderItem it;
  for (unsigned i = 0; i < kN; ++i) {
    it.a.push_back((k * 37 + i * 11 + 3) & 0xffff);
    it.b.push_back((k * 1000 + i * 7 + 65500) & 0xffff);  // some sums wrap
  }
  it.offset = k * 5;
  return it;
}

// Set with chained calls: Options(3).with_gaps({0, 2}).
struct Options {
  explicit Options(std::size_t n = 4) : items(n) {}
  Options& with_gaps(std::vector<unsigned> g) { gaps = std::move(g); return *this; }
  Options& with_watchdog(std::uint64_t w) { watchdog = w; return *this; }
  Options& with_trace(std::uint64_t from, std::uint64_t to, std::string file) {
    trace = {{from, to}};
    trace_file = std::move(file);
    return *this;
  }
  Options& with_args(std::vector<std::string> a) { args = std::move(a); return *this; }
  Options& with_report(std::string prefix) { report_prefix = std::move(prefix); return *this; }

  std::size_t items;
  std::vector<unsigned> gaps;  // per item; missing entries are 0
  std::uint64_t watchdog = 1000;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> trace;  // window
  std::string trace_file;
  std::vector<std::string> args;  // to the Verilator context
  std::string report_prefix;      // write the cosim report files when set
};

struct Outcome {
  int status = 0;
  std::vector<uvm::TxnTiming> timings;
  std::size_t matched = 0, mismatched = 0;
  std::optional<uvm::MismatchReport> first;
  std::vector<uvm::Message> messages;
  std::size_t errors = 0, fatals = 0;
  std::optional<uvm::TxnTiming> timed_out;
  std::uint64_t timeout_cycle = 0;
  std::vector<uvm::ApMemory::Write> c_writes;
  std::string coverage_json;

  bool has(const std::string& needle) const {
    return std::any_of(messages.begin(), messages.end(),
                       [&](const uvm::Message& m) { return m.text.find(needle) != std::string::npos; });
  }
};

// The testbench: driver -> ap_ctrl_hs agent (+ memories, scalar) -> DUT -> monitor ->
// scoreboard and coverage.
template <class Top>
class AdderEnv : public uvm::Environment {
 public:
  class AdderDriver : public uvm::Driver<AdderItem> {
   public:
    AdderDriver(AdderEnv& env, uvm::Sequence<AdderItem>& seq)
        : uvm::Driver<AdderItem>("driver", seq), env_(env) {}

   protected:
    bool accept(const AdderItem& item, std::uint64_t) override {
      env_.items_[item.id] = item;
      env_.scoreboard.expect(with_reference(item));
      env_.ctrl.request(item.id, item.id < env_.gaps_.size() ? env_.gaps_[item.id] : 0);
      return true;
    }

   private:
    AdderEnv& env_;
  };

  // Builds the actual item from the captured writes when ap_done arrives.
  class AdderMonitor : public uvm::Monitor<AdderItem> {
   public:
    explicit AdderMonitor(AdderEnv& env) : uvm::Monitor<AdderItem>("monitor"), env_(env) {}
    void collect(std::uint64_t txn) {
      AdderItem actual = env_.items_.at(txn);
      actual.c = env_.c_mem.words();
      publish(actual);
    }

   private:
    AdderEnv& env_;
  };

  AdderEnv(Top& top, uvm::Clock& clock, uvm::ReportServer& rs, uvm::Sequence<AdderItem>& seq,
           const Options& o)
      : uvm::Environment(clock, rs),
        gaps_(o.gaps),
        ctrl("ctrl", {&top}, rs, {o.watchdog, true}),
        a_port("a_port", {&top}, a_mem, rs),
        b_port("b_port", {&top}, b_mem, rs),
        c_port("c_port", {&top}, c_mem, rs),
        offset("offset", {&top}, kW),
        driver(*this, seq),
        monitor(*this),
        scoreboard("scoreboard", rs) {
    for (uvm::Component* c : std::initializer_list<uvm::Component*>{
             &driver, &ctrl, &a_port, &b_port, &c_port, &offset, &scoreboard})
      add(*c);
    ctrl.on_start = [this](std::uint64_t txn, std::uint64_t) {
      const AdderItem& it = items_.at(txn);
      a_mem.load(it.a);
      b_mem.load(it.b);
      std::fill(c_mem.words().begin(), c_mem.words().end(), 0xbad0);  // missing writes show
      offset.set(it.offset);
    };
    ctrl.on_done = [this](std::uint64_t txn, std::uint64_t) { monitor.collect(txn); };
    monitor.port.connect([this](const AdderItem& it) { scoreboard.actual(it); });
    coverage.coverpoint("offset", uvm::uniform_bins("offset", 0, 39, 4));
    coverage.coverpoint("a0", {uvm::Bin::range("low", 0, 99), uvm::Bin::range("high", 100, 65535)});
    coverage.cross("offset_x_a0", {"offset", "a0"});
    monitor.port.connect([this](const AdderItem& it) {
      coverage.sample({static_cast<std::int64_t>(it.offset), static_cast<std::int64_t>(it.a[0])});
    });
  }

  std::vector<unsigned> gaps_;
  std::map<std::uint64_t, AdderItem> items_;
  uvm::ApMemory a_mem{"a", kN, kW}, b_mem{"b", kN, kW}, c_mem{"c", kN, kW};
  uvm::ApCtrlHsAgent<uvm::ApCtrlBus<Top>> ctrl;
  uvm::ApMemoryPort<ABus<Top>> a_port;
  uvm::ApMemoryPort<BBus<Top>> b_port;
  uvm::ApMemoryPort<CBus<Top>> c_port;
  uvm::ScalarDriver<OffsetBus<Top>> offset;
  AdderDriver driver;
  AdderMonitor monitor;
  uvm::Scoreboard<AdderItem> scoreboard;
  uvm::CoverageCollector coverage{"adder"};
};

template <class Top>
class AdderTest : public uvm::Test {
 public:
  AdderTest(uvm::ReportServer& rs, const Options& o, Outcome& out)
      : uvm::Test("adder_test", rs), options_(o), out_(out), harness_(o.args), clock_(harness_),
        sequence_(uvm::Sequence<AdderItem>::from_generator(o.items, make_item)) {}

 protected:
  void build() override {
    env_ = std::make_unique<AdderEnv<Top>>(harness_.top(), clock_, reports(), sequence_, options_);
    env_->ctrl.on_timeout = [this](const uvm::TxnTiming& t, std::uint64_t cycle) {
      out_.timed_out = t;
      out_.timeout_cycle = cycle;
    };
    if (options_.trace) harness_.trace_window(options_.trace_file, options_.trace->first,
                                              options_.trace->second);
  }
  uvm::Environment& env() override { return *env_; }
  void report() override {
    if (!options_.report_prefix.empty())
      uvm::CosimReport("tiny_adder", 250.0, env_->ctrl.completed(), reports())
          .write(options_.report_prefix, "uvm_lite.tiny_adder");
    out_.timings = env_->ctrl.completed();
    out_.matched = env_->scoreboard.matched();
    out_.mismatched = env_->scoreboard.mismatched();
    out_.first = env_->scoreboard.first_mismatch();
    out_.c_writes = env_->c_mem.writes();
    out_.coverage_json = env_->coverage.json();
  }

 private:
  Options options_;
  Outcome& out_;
  vl::ModelHarness<Top> harness_;
  uvm::HarnessClock<vl::ModelHarness<Top>> clock_;
  uvm::Sequence<AdderItem> sequence_;
  std::unique_ptr<AdderEnv<Top>> env_;
};

template <class Top>
Outcome run(const Options& o) {
  uvm::ReportServer rs(nullptr);
  Outcome out;
  AdderTest<Top> test(rs, o, out);
  out.status = test.run();
  out.messages = rs.messages();
  out.errors = rs.count(uvm::Severity::error);
  out.fatals = rs.count(uvm::Severity::fatal);
  return out;
}

using mppi::testing_support::scratch_dir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::uint64_t> vcd_times(const fs::path& p) {
  std::vector<std::uint64_t> t;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);)
    if (line.size() > 1 && line[0] == '#') t.push_back(std::stoull(line.substr(1)));
  return t;
}

// --- the correct design -------------------------------------------------------------------

TEST(UvmLiteAdder, ResultsScoreboardedAndLatencyMatchesTheDesign) {
  const Outcome out = run<Vtiny_adder_bug0>(Options(5));
  EXPECT_EQ(out.status, 0);
  EXPECT_EQ(out.errors, 0u);
  EXPECT_EQ(out.matched, 5u);
  EXPECT_EQ(out.mismatched, 0u);
  ASSERT_EQ(out.timings.size(), 5u);
  for (const auto& t : out.timings) {
    EXPECT_EQ(t.latency(), kLatency) << "transaction " << t.id;
    EXPECT_EQ(t.ready, t.done);  // a non-pipelined block: ready with done
  }
}

TEST(UvmLiteAdder, IntervalBackToBackAndWithGaps) {
  const Outcome b2b = run<Vtiny_adder_bug0>(Options(4));
  ASSERT_EQ(b2b.timings.size(), 4u);
  EXPECT_FALSE(b2b.timings[0].interval.has_value());
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(b2b.timings[i].interval, kInterval);
    EXPECT_EQ(b2b.timings[i].start, b2b.timings[i - 1].ready + 1);  // ap_start held high
  }
  const Outcome gapped = run<Vtiny_adder_bug0>(Options(4).with_gaps({7, 0, 3, 5}));
  EXPECT_EQ(gapped.status, 0);
  ASSERT_EQ(gapped.timings.size(), 4u);
  EXPECT_EQ(gapped.timings[1].interval, kInterval);
  EXPECT_EQ(gapped.timings[2].interval, kInterval + 3);
  EXPECT_EQ(gapped.timings[3].interval, kInterval + 5);
  for (const auto& t : gapped.timings) EXPECT_EQ(t.latency(), kLatency);
}

TEST(UvmLiteAdder, CosimReportFilesAreCompleteAndAtomic) {
  const fs::path dir = scratch_dir("report");
  const Outcome out =
      run<Vtiny_adder_bug0>(Options(3).with_gaps({0, 0, 2}).with_report((dir / "cosim").string()));
  ASSERT_EQ(out.status, 0);
  const std::string text = slurp(dir / "cosim.txt");
  EXPECT_NE(text.find("|   Verilog|    Pass|         9|       9.0|         9|        10|      11.0|        12|"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("0.036"), std::string::npos) << text;  // 9 cycles at 250 MHz in us
  const std::string csv = slurp(dir / "cosim.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_TRUE(csv.starts_with("format_version,transaction,")) << csv;
  EXPECT_NE(csv.find("\n2,2,"), std::string::npos);
  EXPECT_NE(csv.find(",9,12,0.0360,0.0480,pass\n"), std::string::npos) << csv;
  const std::string xml = slurp(dir / "cosim.xml");
  EXPECT_NE(xml.find("tests=\"4\" failures=\"0\" errors=\"0\" skipped=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("hostname=\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("sim_time_ns=36"), std::string::npos) << xml;  // 9 cycles at 250 MHz
  // Valid against the project's JUnit schema (Jenkins' junit-10 shape), when xmllint is here.
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    const std::string cmd = "xmllint --noout --schema " MPPI_SOURCE_DIR "/tests/junit/junit.xsd " + (dir / "cosim.xml").string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << xml;
  }
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

TEST(UvmLiteAdder, CoverageFromTheMonitorParses) {
  const Outcome out = run<Vtiny_adder_bug0>(Options(8));
  const auto j = nlohmann::json::parse(out.coverage_json);
  EXPECT_EQ(j["samples"], 8);
  // offsets 0,5,...,35: two in each of the four offset bins.
  for (const auto& b : j["coverpoints"][0]["bins"]) EXPECT_EQ(b["hits"], 2);
}

TEST(UvmLiteAdder, RandomInitialValuesDoNotChangeResults) {
  // The data registers have no reset; the valid bits that qualify them do.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Outcome out = run<Vtiny_adder_bug0>(Options(2).with_args(vl::x_random_args(seed)));
    EXPECT_EQ(out.status, 0) << "seed " << seed;
    EXPECT_EQ(out.matched, 2u);
  }
}

TEST(UvmLiteAdder, TraceWindowHoldsOnlyTheRequestedCycles) {
  const fs::path dir = scratch_dir("trace");
  const fs::path vcd = dir / "window.vcd";
  const Outcome out =
      run<Vtiny_adder_bug0>(Options(4).with_trace(20, 30, vcd.string()));
  ASSERT_EQ(out.status, 0);
  const auto times = vcd_times(vcd);
  ASSERT_FALSE(times.empty());
  EXPECT_EQ(times.front(), 2u * 20);
  EXPECT_EQ(times.back(), 2u * 30 + 1);
  EXPECT_EQ(times.size(), 2u * 11);  // both edges of cycles 20..30
  EXPECT_NE(slurp(vcd).find("ap_start"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ModelHarness, ResetCyclesAndReopenedTraceWindows) {
  const fs::path dir = scratch_dir("harness");
  vl::ModelHarness<Vtiny_adder_bug0> h;
  h.reset(3);
  EXPECT_EQ(h.cycle(), 3u);
  EXPECT_EQ(h->ap_rst, 0);
  EXPECT_EQ(h->ap_idle, 1);
  while (h.cycle() < 10) h.tick();
  h.trace_window((dir / "now.vcd").string(), 5, 12);  // already under way: opens at once
  while (h.cycle() < 15) h.tick();
  EXPECT_FALSE(h.tracing());
  h.trace_window((dir / "later.vcd").string(), 20, 21);  // the same trace object, reopened
  while (h.cycle() < 25) h.tick();
  EXPECT_EQ(vcd_times(dir / "now.vcd"), (std::vector<std::uint64_t>{21, 22, 23, 24, 25}));
  EXPECT_EQ(vcd_times(dir / "later.vcd"), (std::vector<std::uint64_t>{40, 41, 42, 43}));
  fs::remove_all(dir);
}

// --- the broken variants ------------------------------------------------------------------

TEST(UvmLiteAdder, WatchdogNamesTheTransactionAndTheHookGivesARerunWindow) {
  const Outcome out = run<Vtiny_adder_bug1>(Options(3).with_watchdog(50));
  EXPECT_NE(out.status, 0);
  EXPECT_EQ(out.fatals, 1u);
  EXPECT_TRUE(out.has("transaction 0: no ap_done within 50 cycles"));
  ASSERT_TRUE(out.timed_out.has_value());
  EXPECT_EQ(out.timed_out->id, 0u);
  EXPECT_EQ(out.timeout_cycle, out.timed_out->start + 50);
  EXPECT_TRUE(out.timings.empty());

  // Replay with the trace window the hook reported: vectors replay identically.
  const fs::path dir = scratch_dir("watchdog");
  const fs::path vcd = dir / "txn0.vcd";
  const Outcome again =
      run<Vtiny_adder_bug1>(Options(3).with_watchdog(50).with_trace(
          out.timed_out->start, out.timeout_cycle, vcd.string()));
  EXPECT_EQ(again.timeout_cycle, out.timeout_cycle);
  const auto times = vcd_times(vcd);
  ASSERT_FALSE(times.empty());
  EXPECT_EQ(times.front(), 2 * out.timed_out->start);
  EXPECT_LE(times.back(), 2 * out.timeout_cycle + 1);
  fs::remove_all(dir);
}

TEST(UvmLiteAdder, OutOfRangeWriteAndReadAreFlagged) {
  const Outcome out = run<Vtiny_adder_bug2>(Options(1));
  EXPECT_NE(out.status, 0);
  EXPECT_TRUE(out.has("write outside c: address 6 (depth 6)"));
  EXPECT_TRUE(out.has("read outside a: address 6 (depth 6)"));
  EXPECT_TRUE(out.has("read outside b: address 6 (depth 6)"));
  ASSERT_EQ(out.c_writes.size(), kN + 1);
  EXPECT_FALSE(out.c_writes.back().in_range);
}

TEST(UvmLiteAdder, ScoreboardReportsTheFirstMismatch) {
  const Outcome out = run<Vtiny_adder_bug3>(Options(3));
  EXPECT_NE(out.status, 0);
  EXPECT_EQ(out.mismatched, 3u);
  ASSERT_TRUE(out.first.has_value());
  const uvm::MismatchReport& r = *out.first;
  EXPECT_EQ(r.txn, 0u);
  EXPECT_EQ(r.mismatch.field, "c");
  EXPECT_EQ(r.mismatch.index, 2u);
  const AdderItem ref = with_reference(make_item(0));
  EXPECT_EQ(r.mismatch.expected, ref.c[2]);
  EXPECT_EQ(r.mismatch.actual, (ref.c[2] + 1) & 0xffff);
  EXPECT_EQ(r.cycle, out.timings.at(0).done);
  const std::string text = uvm::describe(r);
  EXPECT_NE(text.find("transaction 0 cycle " + std::to_string(r.cycle) + ": field 'c' index 2"),
            std::string::npos) << text;
  EXPECT_NE(text.find(uvm::to_hex(ref.c[2], kW)), std::string::npos) << text;
  std::ostringstream real;
  real << uvm::to_real(ref.c[2], {kW, 4, true});
  EXPECT_NE(text.find("(" + real.str() + ")"), std::string::npos) << text;
}

TEST(UvmLiteAdder, StateLeftOutOfResetIsFoundWithRandomInitialValues) {
  // Without random initial values the state starts at 0 = idle and nothing shows.
  EXPECT_EQ(run<Vtiny_adder_bug4>(Options(1)).status, 0);
  int detected = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Outcome out = run<Vtiny_adder_bug4>(Options(1).with_args(vl::x_random_args(seed)));
    detected += out.status != 0;
  }
  EXPECT_GT(detected, 0);  // a random 2-bit state is non-idle with probability 3/4
}

// --- the library on its own ---------------------------------------------------------------

TEST(UvmLiteReportServer, CountsAndExitStatus) {
  std::ostringstream log;
  uvm::ReportServer rs(&log);
  rs.set_cycle(42);
  rs.info("t", "hello");
  rs.warning("t", "careful");
  EXPECT_EQ(rs.count(uvm::Severity::info), 1u);
  EXPECT_EQ(rs.count(uvm::Severity::warning), 1u);
  EXPECT_EQ(rs.exit_status(), 0);
  rs.error("t", "broken", 7);
  EXPECT_EQ(rs.exit_status(), 1);
  EXPECT_TRUE(rs.failed(7));
  EXPECT_FALSE(rs.failed(8));
  EXPECT_THROW(rs.fatal("t", "stop"), uvm::FatalError);
  EXPECT_EQ(rs.count(uvm::Severity::fatal), 1u);
  EXPECT_EQ(rs.messages().size(), 3u);  // info is printed only, not stored
  EXPECT_NE(log.str().find("ERROR @42 [t] txn 7: broken"), std::string::npos) << log.str();
  EXPECT_EQ(log.str().find("hello"), std::string::npos);
}

TEST(UvmLiteCoverage, BinsCrossesAndGoals) {
  uvm::CoverageCollector cov("unit");
  cov.coverpoint("x", uvm::uniform_bins("x", 0, 9, 2));  // [0:4] [5:9]
  cov.coverpoint("y", {uvm::Bin::value("zero", 0), uvm::Bin::range("pos", 1, 100)},
                 {.at_least = 2, .goal = 50.0});
  cov.cross("x_y", {"x", "y"});
  cov.sample({1, 0});
  cov.sample({2, 50});
  cov.sample({7, 50});
  cov.sample({-1, 3});  // x outside every bin: y counts, the cross does not
  EXPECT_EQ(cov.point("x").bins[0].name, "x[0:4]");
  EXPECT_EQ(cov.point("x").bins[0].hits, 2u);
  EXPECT_EQ(cov.point("x").bins[1].hits, 1u);
  EXPECT_EQ(cov.point("y").bins[0].hits, 1u);
  EXPECT_EQ(cov.point("y").bins[1].hits, 3u);
  EXPECT_DOUBLE_EQ(cov.point("x").coverage(), 100.0);
  EXPECT_DOUBLE_EQ(cov.point("y").coverage(), 50.0);  // "zero" has 1 < at_least 2
  const auto& cross = cov.cross_of("x_y");
  ASSERT_EQ(cross.hits.size(), 4u);  // x fastest: (x0,zero) (x1,zero) (x0,pos) (x1,pos)
  EXPECT_EQ(cross.hits, (std::vector<std::uint64_t>{1, 0, 1, 1}));
  EXPECT_DOUBLE_EQ(cross.coverage(), 75.0);
  EXPECT_FALSE(cov.goals_met());  // the cross wants 100%
  cov.sample({8, 0});
  EXPECT_TRUE(cov.goals_met());

  const auto j = nlohmann::json::parse(cov.json());
  EXPECT_EQ(j["samples"], 5);
  EXPECT_EQ(j["goals_met"], true);
  EXPECT_EQ(j["crosses"][0]["of"], (nlohmann::json{"x", "y"}));
  EXPECT_EQ(j["crosses"][0]["bins"][1]["bins"], (nlohmann::json{"x[5:9]", "zero"}));
  EXPECT_EQ(j["crosses"][0]["bins"][1]["hits"], 1);
  EXPECT_EQ(j["coverpoints"][1]["at_least"], 2);
  EXPECT_NE(cov.text().find("goals met"), std::string::npos);
}

TEST(UvmLiteCoverage, BinsMayNotOverlapAndBoundsRead) {
  uvm::CoverageCollector cov("unit");
  EXPECT_THROW(cov.coverpoint("w", {uvm::Bin::range("few", 2, 2), uvm::Bin::range("some", 2, 8)}), std::invalid_argument);
  EXPECT_THROW(cov.coverpoint("e", {uvm::Bin::range("empty", 3, 2)}), std::invalid_argument);
  cov.coverpoint("s", {uvm::Bin::value("none", 0), uvm::Bin::at_least("some", 1)});
  cov.sample({5});
  EXPECT_NE(cov.text().find("some [1, +inf): 1"), std::string::npos) << cov.text();
  EXPECT_EQ(cov.text().find("9223372036854775807"), std::string::npos);
  const auto j = nlohmann::json::parse(cov.json());
  EXPECT_EQ(j["format_version"], 3);
  EXPECT_TRUE(j["coverpoints"][0]["bins"][1]["hi"].is_null());
}

// SystemVerilog's illegal_bins: not coverage (a coverpoint of only illegal bins is 100%), a hit
// fails goals_met, illegal_of names it before sampling, and format 3 JSON keeps the flag.
TEST(UvmLiteCoverage, IllegalBinsAreErrorsNotCoverage) {
  uvm::CoverageCollector cov("unit");
  cov.coverpoint("level", {uvm::Bin::value("low", 0), uvm::Bin::value("high", 1), uvm::Bin::illegal_range("broken", 2, 9)});
  cov.coverpoint("alarm", {uvm::Bin::illegal_range("some", 1, 5)});
  EXPECT_THROW(cov.cross("level_x_alarm", {"level", "alarm"}), std::invalid_argument);
  cov.sample({0, 0});
  cov.sample({1, 0});
  EXPECT_TRUE(cov.illegal_of({1, 0}).empty());
  EXPECT_DOUBLE_EQ(cov.point("level").coverage(), 100.0);  // "broken" is no bin to cover
  EXPECT_DOUBLE_EQ(cov.point("alarm").coverage(), 100.0);
  EXPECT_TRUE(cov.goals_met());
  EXPECT_EQ(cov.illegal_of({3, 2}), (std::vector<std::string>{"level.broken", "alarm.some"}));
  EXPECT_EQ(cov.illegal_hits(), 0u);  // illegal_of does not sample
  cov.sample({3, 0});
  EXPECT_EQ(cov.illegal_hits(), 1u);
  EXPECT_FALSE(cov.goals_met());
  EXPECT_NE(cov.text().find("!! illegal broken [2, 9]: 1"), std::string::npos) << cov.text();
  EXPECT_NE(cov.text().find("1 illegal bin hit(s)"), std::string::npos) << cov.text();
  const uvm::CoverageCollector back = uvm::CoverageCollector::from_json(cov.json());
  EXPECT_TRUE(back.point("level").bins[2].illegal);
  EXPECT_EQ(back.illegal_hits(), 1u);
  EXPECT_EQ(back.json(), cov.json());
  uvm::CoverageCollector legal("unit");  // the same bins, "broken" legal: not mergeable
  legal.coverpoint("level", {uvm::Bin::value("low", 0), uvm::Bin::value("high", 1), uvm::Bin::range("broken", 2, 9)});
  legal.coverpoint("alarm", {uvm::Bin::illegal_range("some", 1, 5)});
  EXPECT_THROW(legal.merge(cov), std::invalid_argument);
}

TEST(UvmLiteCoverage, MergeAddsHitsOfTheSameBins) {
  auto make = [] {
    uvm::CoverageCollector c("m");
    c.coverpoint("x", uvm::uniform_bins("x", 0, 9, 2));
    c.coverpoint("y", {uvm::Bin::value("zero", 0), uvm::Bin::at_least("pos", 1)});
    c.cross("x_y", {"x", "y"});
    return c;
  };
  uvm::CoverageCollector a = make(), b = make();
  a.sample({1, 0});
  b.sample({7, 3});
  b.sample({8, 0});
  uvm::CoverageCollector m = uvm::CoverageCollector::from_json(a.json());
  m.merge(uvm::CoverageCollector::from_json(b.json()));
  EXPECT_EQ(m.samples(), 3u);
  EXPECT_EQ(m.point("x").bins[1].hits, 2u);
  EXPECT_EQ(m.cross_of("x_y").hits, (std::vector<std::uint64_t>{1, 1, 0, 1}));
  EXPECT_EQ(m.json(), [&] { uvm::CoverageCollector c = make(); c.sample({1, 0}); c.sample({7, 3}); c.sample({8, 0}); return c.json(); }());
  uvm::CoverageCollector other("m");
  other.coverpoint("x", uvm::uniform_bins("x", 0, 9, 3));
  EXPECT_THROW(m.merge(other), std::invalid_argument);
}

TEST(UvmLiteReports, CsvQuotesAsRfc4180) {
  uvm::CsvWriter w(3, {"name", "note"});
  w.row({"a,b", "say \"hi\"\nthen go"});
  w.row({"plain", ""});
  EXPECT_EQ(w.text(), "format_version,name,note\n3,\"a,b\",\"say \"\"hi\"\"\nthen go\"\n3,plain,\n");
  const auto rows = uvm::parse_csv(w.text());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][1], "a,b");
  EXPECT_EQ(rows[1][2], "say \"hi\"\nthen go");
  EXPECT_EQ(rows[2][2], "");
  EXPECT_THROW(w.row({"one"}), std::logic_error);
}

TEST(UvmLiteReports, JUnitCountsComeFromTheCases) {
  uvm::JUnitSuite s;
  s.name = "suite";
  s.time = 1.5;
  s.properties = {{"sim_time_ns", "42"}};
  s.cases.push_back({"c", "ok", 0.25, uvm::JUnitCase::Result::pass, "", "", "", "", {}});
  s.cases.push_back({"c", "bad", 1e-7, uvm::JUnitCase::Result::failure, "x <> y", "csim", "field 'u' index 2\nmore", "trace: t.vcd", {{"sim_time_ns", "5"}}});
  s.cases.push_back({"c", "lost", 0, uvm::JUnitCase::Result::error, "not completed", "", "", "", {}});
  s.cases.push_back({"c", "later", 0, uvm::JUnitCase::Result::skipped, "not run", "", "", "", {}});
  const std::string x = uvm::junit_xml("all", {s});
  EXPECT_NE(x.find("<testsuites name=\"all\" tests=\"4\" failures=\"1\" errors=\"1\" skipped=\"1\" time=\"1.500000\">"), std::string::npos) << x;
  EXPECT_NE(x.find("<failure message=\"x &lt;&gt; y\" type=\"csim\">field &apos;u&apos; index 2\nmore</failure>"), std::string::npos) << x;
  EXPECT_NE(x.find("<system-out>sim_time_ns=5\ntrace: t.vcd</system-out>"), std::string::npos) << x;
  EXPECT_NE(x.find("time=\"0.000000\""), std::string::npos) << x;  // never 1e-07
  EXPECT_NE(x.find("timestamp=\"20"), std::string::npos) << x;
}

TEST(UvmLiteScoreboard, ToleranceAndLengthDifferences) {
  const std::vector<uvm::Field> e{{"v", {8, 0, true}, {0x7f, 0xff}}};
  const std::vector<uvm::Field> a{{"v", {8, 0, true}, {0x7f, 0x00}}};  // -1 vs 0
  EXPECT_TRUE(uvm::compare_fields(e, a).has_value());
  EXPECT_FALSE(uvm::compare_fields(e, a, 1).has_value());
  const std::vector<uvm::Field> shorter{{"v", {8, 0, true}, {0x7f}}};
  const auto m = uvm::compare_fields(e, shorter);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->index, 1u);
  EXPECT_NE(m->note.find("length expected 2 actual 1"), std::string::npos);
  EXPECT_DOUBLE_EQ(uvm::to_real(0xfff0, {16, 4, true}), -1.0);
  EXPECT_EQ(uvm::to_hex(0x2a, 16), "0x002a");
}

TEST(UvmLiteSequence, VectorFileAndGenerator) {
  auto v = uvm::Sequence<AdderItem>::from_vector({make_item(0), make_item(1)});
  EXPECT_EQ(v.next()->id, 0u);
  EXPECT_EQ(v.next()->id, 1u);
  EXPECT_FALSE(v.next().has_value());
  const fs::path dir = scratch_dir("sequence");
  mppi::write_file_atomic((dir / "items.txt").string(), "3\n9\n");
  auto f = uvm::Sequence<AdderItem>::from_file((dir / "items.txt").string(),
                                               [](std::istream& in) -> std::optional<AdderItem> {
                                                 AdderItem it;
                                                 if (!(in >> it.offset)) return std::nullopt;
                                                 return it;
                                               });
  EXPECT_EQ(f.next()->offset, 3u);
  const auto second = f.next();
  EXPECT_EQ(second->offset, 9u);
  EXPECT_EQ(second->id, 1u);
  EXPECT_FALSE(f.next().has_value());
  EXPECT_THROW(mppi::write_file_atomic((dir / "missing" / "x.txt").string(), "x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "missing"));
  fs::remove_all(dir);
}

}  // namespace

// The ap_vld contract: exactly once per transaction, in its ap_done cycle.
TEST(UvmLiteApVldCheck, ExactlyOnceInTheDoneCycle) {
  uvm::ReportServer rs(nullptr);
  uvm::ApVldCheck check("ap_vld", rs);
  uvm::AnalysisPort<uvm::ScalarCapture> j, s;
  check.watch("j", j);
  check.watch("s", s);
  uvm::TxnTiming t;
  t.id = 0;
  t.done = 10;
  j.write({1, 10});
  s.write({2, 10});
  check.done(t);
  EXPECT_EQ(rs.count(uvm::Severity::error), 0u);
  // Early (the port still holding the previous value), then in the done cycle too.
  t.id = 1;
  t.done = 20;
  j.write({1, 15});
  j.write({3, 20});
  s.write({4, 20});
  check.done(t);
  ASSERT_EQ(rs.count(uvm::Severity::error), 1u);
  EXPECT_NE(rs.messages().back().text.find("j_ap_vld high 1 time(s) outside the ap_done cycle 20 (first in cycle 15)"),
            std::string::npos)
      << rs.messages().back().text;
  // Missing in the done cycle, and a valid after the last ap_done.
  t.id = 2;
  t.done = 30;
  s.write({4, 30});
  check.done(t);
  EXPECT_NE(rs.messages().back().text.find("j_ap_vld low in the ap_done cycle 30"), std::string::npos);
  s.write({5, 31});
  check.check();
  EXPECT_NE(rs.messages().back().text.find("s_ap_vld high in cycle 31 after the last ap_done"), std::string::npos);
}

// A write-only port (an output array) takes writes; ce without we there is a read of an output:
// one error, with its first cycle.
struct WoPins {
  std::uint64_t address = 0, d = 0;
  bool ce = false, we = false;
};
struct WoBus {
  static constexpr bool kReadable = false;
  WoPins* p;
  std::uint64_t address() const { return p->address; }
  bool ce() const { return p->ce; }
  bool we() const { return p->we; }
  std::uint64_t d() const { return p->d; }
  void q(std::uint64_t) {}
};

TEST(UvmLiteApMemory, AReadOfAWriteOnlyPortIsAnError) {
  WoPins pins;
  uvm::ReportServer rs(nullptr);
  uvm::ApMemory out("out", 4, 8);
  uvm::ApMemoryPort<WoBus> port("out_port", WoBus{&pins}, out, rs);
  pins.ce = pins.we = true;
  pins.address = 1;
  pins.d = 7;
  port.sample(0);
  EXPECT_EQ(rs.count(uvm::Severity::error), 0u);
  EXPECT_EQ(out.words()[1], 7u);
  pins.we = false;
  port.sample(1);
  port.sample(2);
  ASSERT_EQ(rs.count(uvm::Severity::error), 1u);
  EXPECT_NE(rs.messages()[0].text.find("ce0 without we0 on write-only out (a read of an output array) in cycle 1, address 1"),
            std::string::npos);
  EXPECT_EQ(port.reads(), 0u);
}

// The design's own assertions: nothing while none failed; the first failure once, with the
// transaction in progress, or none while idle.
TEST(UvmLiteAssertionCheck, ReportsTheFirstFailureOnceWithItsTransaction) {
  std::string failure;
  uvm::TxnTiming t;
  t.id = 7;
  const uvm::TxnTiming* in_progress = &t;
  uvm::ReportServer rs(nullptr);
  uvm::AssertionCheck check("design_assertions", rs, failure, [&] { return in_progress; });
  check.sample(0);
  EXPECT_EQ(rs.count(uvm::Severity::error), 0u);
  failure = "top.v:12";
  check.sample(1);
  check.sample(2);
  ASSERT_EQ(rs.count(uvm::Severity::error), 1u);
  EXPECT_EQ(rs.messages()[0].text, "the design's assertion at top.v:12 failed in cycle 1 (transaction 7 in progress)");
  EXPECT_EQ(rs.messages()[0].txn, std::optional<std::uint64_t>(7));

  uvm::ReportServer idle(nullptr);
  in_progress = nullptr;
  uvm::AssertionCheck while_idle("design_assertions", idle, failure, [&] { return in_progress; });
  while_idle.sample(3);
  ASSERT_EQ(idle.count(uvm::Severity::error), 1u);
  EXPECT_FALSE(idle.messages()[0].txn.has_value());
  EXPECT_NE(idle.messages()[0].text.find("in cycle 3 (no transaction in progress)"), std::string::npos);
}

// The ap_ctrl_hs relations on a bus driven by hand.
TEST(UvmLiteApCtrlHsCheck, DoneOrReadyWhileIdle) {
  struct Pins {
    bool done = false, idle = true, ready = false;
  } pins;
  struct Bus {
    Pins* p;
    bool done() const { return p->done; }
    bool idle() const { return p->idle; }
    bool ready() const { return p->ready; }
  };
  uvm::ReportServer rs(nullptr);
  uvm::ApCtrlHsCheck<Bus> check("relations", Bus{&pins}, rs);
  check.sample(0);
  pins.idle = false;
  pins.done = pins.ready = true;
  check.sample(1);
  EXPECT_EQ(rs.count(uvm::Severity::error), 0u);
  pins.idle = true;
  check.sample(2);
  check.sample(3);  // once per relation
  ASSERT_EQ(rs.count(uvm::Severity::error), 2u);
  EXPECT_NE(rs.messages()[0].text.find("ap_done and ap_idle both high in cycle 2"), std::string::npos);
  EXPECT_NE(rs.messages()[1].text.find("ap_ready and ap_idle both high in cycle 2"), std::string::npos);
}
