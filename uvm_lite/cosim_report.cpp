#include "uvm_lite/cosim_report.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "common/atomic_file.hpp"
#include "uvm_lite/csv.hpp"
#include "uvm_lite/junit.hpp"

namespace mppi::uvm {

namespace {

std::string num(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// One cell of the Vitis table: right-aligned in `width`.
std::string cell(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

}  // namespace

CycleStats stats_of(const std::vector<std::uint64_t>& values) {
  CycleStats s;
  if (values.empty()) return s;
  s.count = values.size();
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  double sum = 0;
  for (auto v : values) sum += static_cast<double>(v);
  s.avg = sum / static_cast<double>(values.size());
  return s;
}

CosimReport::CosimReport(std::string design, double clock_mhz, std::vector<TxnTiming> timings,
                         const ReportServer& reports)
    : design_(std::move(design)), clock_mhz_(clock_mhz), timings_(std::move(timings)),
      reports_(reports) {}

bool CosimReport::pass() const { return reports_.exit_status() == 0 && !timings_.empty(); }

CycleStats CosimReport::latency() const {
  std::vector<std::uint64_t> v;
  for (const auto& t : timings_) v.push_back(t.latency());
  return stats_of(v);
}

CycleStats CosimReport::interval() const {
  std::vector<std::uint64_t> v;
  for (const auto& t : timings_)
    if (t.interval) v.push_back(*t.interval);
  return stats_of(v);
}

std::uint64_t CosimReport::total_cycles() const {
  if (timings_.empty()) return 0;
  std::uint64_t first = timings_.front().start, last = timings_.front().done;
  for (const auto& t : timings_) {
    first = std::min(first, t.start);
    last = std::max(last, t.done);
  }
  return last - first;
}

std::string CosimReport::text() const {
  // A row of the Vitis table: min/avg/max of latency and interval, then the total; in cycles
  // (averages to one decimal) or in microseconds.
  const auto row = [&](const std::string& rtl, const std::string& status, bool in_us) {
    const auto v = [&](double x, int decimals) {
      return in_us ? num(us(x), 3) : num(x, decimals);
    };
    std::vector<std::string> cells{cell(rtl, 10), cell(status, 8)};
    for (const CycleStats& st : {latency(), interval()}) {
      const bool na = st.count == 0;
      cells.push_back(cell(na ? "NA" : v(static_cast<double>(st.min), 0), 10));
      cells.push_back(cell(na ? "NA" : v(st.avg, 1), 10));
      cells.push_back(cell(na ? "NA" : v(static_cast<double>(st.max), 0), 10));
    }
    cells.push_back(cell(timings_.empty() ? "NA" : v(static_cast<double>(total_cycles()), 0), 14));
    std::string r = "|";
    for (const auto& c : cells) (r += c) += '|';
    return r + '\n';
  };
  const std::string rule =
      "+----------+--------+------------------------------+------------------------------+"
      "--------------+\n";
  std::ostringstream s;
  s << "Co-simulation report: " << design_ << " (" << timings_.size() << " transactions, clock "
    << num(clock_mhz_, 1) << " MHz)\n"
    << rule
    << "|          |        |           Latency            |           Interval           |"
       "  Total time  |\n"
    << "|   RTL    | Status |       min|       avg|       max|       min|       avg|       max|"
       "              |\n"
    << rule << row("Verilog", pass() ? "Pass" : "Fail", false) << row("(us)", "", true) << rule
    << "Messages: " << reports_.summary() << "\n";
  return s.str();
}

std::string CosimReport::csv() const {
  CsvWriter csv(2, {"transaction", "start_cycle", "ready_cycle", "done_cycle", "latency_cycles", "interval_cycles",
                    "latency_us", "interval_us", "status"});
  for (const auto& t : timings_)
    csv.row({std::to_string(t.id), std::to_string(t.start), std::to_string(t.ready), std::to_string(t.done),
             std::to_string(t.latency()), t.interval ? std::to_string(*t.interval) : "",
             num(us(static_cast<double>(t.latency())), 4),
             t.interval ? num(us(static_cast<double>(*t.interval)), 4) : "", reports_.failed(t.id) ? "fail" : "pass"});
  return csv.text();
}

std::string CosimReport::junit(const std::string& suite) const {
  std::set<std::uint64_t> completed;
  for (const auto& t : timings_) completed.insert(t.id);
  JUnitSuite s;
  s.name = suite;
  s.properties = {{"design", design_}, {"clock_mhz", num(clock_mhz_, 3)},
                  {"sim_time_ns", num(us(static_cast<double>(total_cycles())) * 1e3, 3)}};
  for (const auto& t : timings_) {
    JUnitCase c;
    c.classname = design_;
    c.name = "transaction_" + std::to_string(t.id);
    c.properties = {{"sim_time_ns", num(us(static_cast<double>(t.latency())) * 1e3, 3)},
                    {"latency_cycles", std::to_string(t.latency())}};
    for (const auto& m : reports_.messages())
      if (m.severity >= Severity::error && m.txn == t.id) c.body += "[" + m.id + "] " + m.text + "\n";
    if (reports_.failed(t.id)) {
      c.result = JUnitCase::Result::failure;
      c.message = c.body.empty() ? "failed" : c.body.substr(0, c.body.find('\n'));
    }
    s.cases.push_back(std::move(c));
  }
  // Errors not attached to a completed transaction (a timed-out one, the protocol).
  JUnitCase p;
  p.classname = design_;
  p.name = "protocol";
  std::size_t protocol_errors = 0;
  for (const auto& m : reports_.messages())
    if (m.severity >= Severity::error && (!m.txn || !completed.count(*m.txn))) {
      ++protocol_errors;
      p.body += std::string(to_string(m.severity)) + " @" + std::to_string(m.cycle) + " [" + m.id + "] " + m.text + "\n";
    }
  if (protocol_errors) {
    p.result = JUnitCase::Result::failure;
    p.message = std::to_string(protocol_errors) + " error(s): " + p.body.substr(0, p.body.find('\n'));
  }
  s.cases.push_back(std::move(p));
  return junit_xml(suite, {s});
}

void CosimReport::write(const std::string& prefix, const std::string& suite) const {
  write_file_atomic(prefix + ".txt", text());
  write_file_atomic(prefix + ".csv", csv());
  write_file_atomic(prefix + ".xml", junit(suite));
}

}  // namespace mppi::uvm
