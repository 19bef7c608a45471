// Aggregation of the regression's per-test results (in test order, whatever the threads did)
// and its report files: the Vitis table, per-transaction CSV, JUnit XML, functional coverage.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "apps/testbench/regression_parts.hpp"
#include "common/atomic_file.hpp"
#include "common/text.hpp"
#include "uvm_lite/cosim_report.hpp"

namespace mppi::tb {

namespace fs = std::filesystem;

namespace {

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

void aggregate(const std::vector<FileResult>& results, Aggregate& a) {
  RegressionSummary& s = a.summary;
  s.files = results.size();
  std::uint64_t offset = 0, id = 0;
  for (const auto& f : results) {
    for (const auto& t : f.records) {
      ++s.transactions;
      a.golden_checked += t.golden_checked;
      if (failed(f, t)) {
        ++s.failed;
        if (a.first_failure.empty())
          a.first_failure = f.name + ": " + first_error(f, t.completed ? std::optional(t.id) : std::nullopt);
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
        a.timings.push_back(g);
        if (failed(f, t)) a.merged.error(f.name, first_error(f, t.id), id);
        a.coverage.sample(t.coverage);
      }
      ++id;
    }
    for (const auto& m : f.messages)
      if (m.severity >= uvm::Severity::error && !m.txn) a.merged.error(f.name, m.text);
    offset += f.cycles;
    s.cycles += f.cycles;
    s.sim_seconds += f.sim_seconds;
    s.csim_seconds += f.csim_seconds;
  }
  s.pass = s.failed == 0 && s.transactions > 0 && a.merged.exit_status() == 0;
}

void write_reports(const RegressionOptions& o, const vl::AccelInfo& info, const std::vector<FileResult>& results,
                   const Aggregate& a) {
  const uvm::CosimReport table(info.design, info.clock_mhz, a.timings, a.merged);
  fs::create_directories(o.out);
  const fs::path dir(o.out);
  write_file_atomic(dir / "cosim.txt", table.text());
  write_file_atomic(dir / "transactions.csv", csv(results, info.clock_mhz));
  const std::string xml = junit(results, info.clock_mhz);
  write_file_atomic(dir / "junit.xml", xml);
  if (!o.junit.empty()) write_file_atomic(o.junit, xml);
  a.coverage.collector().write((dir / "coverage.txt").string(), (dir / "coverage.json").string());
}

void print_summary(const RegressionOptions& o, const vl::AccelInfo& info, const Aggregate& a, std::ostream& out) {
  const RegressionSummary& s = a.summary;
  const fs::path dir(o.out);
  out << "\n" << uvm::CosimReport(info.design, info.clock_mhz, a.timings, a.merged).text();
  char line[512];
  std::snprintf(line, sizeof line,
                "\nregress: %zu/%zu transactions passed (bit-exact vs C simulation, within tolerance of golden) in %zu "
                "test(s); %s\n"
                "regress: %llu cycles simulated, %.1f kcycles/s per job (testbench included); C simulation %.1f s, "
                "RTL %.1f s, wall %.1f s\n",
                s.passed, s.transactions, s.files, s.pass ? "PASS" : "FAIL", static_cast<unsigned long long>(s.cycles),
                s.sim_seconds > 0 ? s.cycles / s.sim_seconds / 1e3 : 0.0, s.csim_seconds, s.sim_seconds, s.wall_seconds);
  out << line;
  out << "regress: golden tolerance checked on " << a.golden_checked << " of " << s.transactions
      << " (not applicable: no golden outputs, or saturation in the fixed-point formats)\n";
  out << "regress: functional coverage " << a.coverage.collector().coverage() << "% ("
      << (a.coverage.collector().goals_met() ? "all goals met" : "goals not all met") << "), see "
      << (dir / "coverage.txt").string() << "\n";
  if (!a.first_failure.empty()) out << "regress: first failure: " << a.first_failure << "\n";
  out << "regress: reports in " << o.out << " (cosim.txt, transactions.csv, junit.xml, coverage.txt/json)\n";
}

}  // namespace mppi::tb
