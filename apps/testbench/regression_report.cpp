// Aggregation of the regression's per-test results (in test order, whatever the threads did)
// and its report files, each through the one writer of its kind: the Vitis table (CosimReport),
// transactions.csv (uvm::CsvWriter), transactions.jsonl, junit.xml (uvm::junit_xml), functional
// coverage (CoverageCollector). apps/testbench/REPORTS.md documents every column and field.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/testbench/regression_parts.hpp"
#include "common/atomic_file.hpp"
#include "uvm_lite/cosim_report.hpp"
#include "uvm_lite/csv.hpp"
#include "uvm_lite/junit.hpp"

namespace mppi::tb {

namespace fs = std::filesystem;

namespace {

constexpr int kFormatVersion = 2;  // of transactions.csv, transactions.jsonl, junit.xml's properties

// The shortest decimal that reads back as the same double.
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string hex_words(const uvm::Field& f) {
  std::string s;
  for (auto w : f.words) {
    if (!s.empty()) s += ' ';
    s += uvm::to_hex(w, f.format.width);
  }
  return s;
}

const uvm::Field* field(const std::vector<uvm::Field>& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

// The output fields of a transaction, in AccelTransaction::fields order.
const char* const kFields[] = {"u_out", "u0_steer", "u0_accel", "j_min", "weight_sum", "health"};

std::vector<std::string> errors_of(const FileResult& f, std::uint64_t txn) {
  std::vector<std::string> out;
  for (const auto& m : f.messages)
    if (m.severity >= uvm::Severity::error && m.txn == txn) out.push_back("[" + m.id + "] " + m.text);
  return out;
}

std::string status_of(const FileResult& f, const TransactionRecord& t) {
  return !t.completed ? "error" : failed(f, t) ? "fail" : "pass";
}

std::string transactions_csv(const std::vector<FileResult>& files, double clock_mhz) {
  std::vector<std::string> cols{"test", "transaction", "status", "start_cycle", "ready_cycle", "done_cycle",
                                "latency_cycles", "interval_cycles", "latency_us"};
  for (const char* f : kFields) {
    if (std::string(f) != "u_out") cols.push_back(f);
    cols.push_back(std::string(f) + "_hex");
    cols.push_back(std::string(f) + "_expected_hex");
  }
  cols.insert(cols.end(), {"first_error", "trace"});
  uvm::CsvWriter csv(kFormatVersion, cols);
  for (const auto& f : files)
    for (const auto& t : f.records) {
      std::vector<std::string> row{f.name, std::to_string(t.id), status_of(f, t)};
      if (t.completed)
        row.insert(row.end(), {std::to_string(t.timing.start), std::to_string(t.timing.ready),
                               std::to_string(t.timing.done), std::to_string(t.timing.latency()),
                               t.timing.interval ? std::to_string(*t.timing.interval) : "",
                               num(static_cast<double>(t.timing.latency()) / clock_mhz)});
      else
        row.insert(row.end(), {"", "", "", "", "", ""});
      for (const char* name : kFields) {
        const uvm::Field* a = t.completed ? field(t.actual, name) : nullptr;
        const uvm::Field* e = field(t.expected, name);
        if (std::string(name) != "u_out")
          row.push_back(a && !a->words.empty() ? num(uvm::to_real(a->words[0], a->format)) : "");
        row.push_back(a ? hex_words(*a) : "");
        row.push_back(e ? hex_words(*e) : "");
      }
      const bool fail = failed(f, t);
      row.push_back(fail ? first_error(f, t.completed ? std::optional(t.id) : std::nullopt) : "");
      row.push_back(fail && !f.trace.empty() ? f.trace : "");
      csv.row(row);
    }
  return csv.text();
}

nlohmann::json field_json(const uvm::Field* a, const uvm::Field* e) {
  const uvm::Field& any = a ? *a : *e;
  nlohmann::json j{{"width", any.format.width}, {"frac_bits", any.format.frac_bits}, {"signed", any.format.is_signed}};
  for (const auto& [key, f] : {std::pair{"actual", a}, std::pair{"expected", e}}) {
    if (!f) continue;
    nlohmann::json hex = nlohmann::json::array(), real = nlohmann::json::array();
    for (auto w : f->words) {
      hex.push_back(uvm::to_hex(w, f->format.width));
      real.push_back(uvm::to_real(w, f->format));
    }
    j[std::string(key) + "_hex"] = hex;
    j[key] = real;
  }
  return j;
}

std::string transactions_jsonl(const std::vector<FileResult>& files, double clock_mhz) {
  std::string out;
  for (const auto& f : files)
    for (const auto& t : f.records) {
      nlohmann::json j{{"format_version", kFormatVersion}, {"test", f.name}, {"transaction", t.id},
                       {"source", t.source}, {"status", status_of(f, t)}, {"golden_checked", t.golden_checked},
                       {"errors", errors_of(f, t.id)}};
      if (t.completed) {
        j["cycles"] = {{"start", t.timing.start}, {"ready", t.timing.ready}, {"done", t.timing.done},
                       {"latency", t.timing.latency()}};
        if (t.timing.interval) j["cycles"]["interval"] = *t.timing.interval;
        j["latency_us"] = static_cast<double>(t.timing.latency()) / clock_mhz;
      }
      nlohmann::json outputs = nlohmann::json::object();
      for (const char* name : kFields) {
        const uvm::Field* a = t.completed ? field(t.actual, name) : nullptr;
        const uvm::Field* e = field(t.expected, name);
        if (a || e) outputs[name] = field_json(a, e);
      }
      j["outputs"] = outputs;
      if (failed(f, t) && !f.trace.empty()) j["trace"] = {{"file", f.trace}, {"view", vl::gtkw_path(f.trace)}};
      out += j.dump() + "\n";
    }
  return out;
}

uvm::JUnitCase transaction_case(const std::string& design, const FileResult& f, std::size_t i, double clock_mhz) {
  const TransactionRecord& t = f.records[i];
  uvm::JUnitCase c;
  c.classname = design + "." + f.name;
  c.name = "transaction_" + std::to_string(t.id);
  c.time = f.done_wall[i] - (i > 0 ? f.done_wall[i - 1] : 0.0);
  if (t.completed) {
    c.properties = {{"sim_time_ns", num(static_cast<double>(t.timing.latency()) * 1e3 / clock_mhz)},
                    {"start_cycle", std::to_string(t.timing.start)},
                    {"done_cycle", std::to_string(t.timing.done)},
                    {"latency_cycles", std::to_string(t.timing.latency())}};
  }
  if (!failed(f, t)) return c;
  const std::vector<std::string> errors = errors_of(f, t.id);
  c.result = t.completed ? uvm::JUnitCase::Result::failure : uvm::JUnitCase::Result::error;
  c.message = t.completed ? (errors.empty() ? "failed" : errors.front())
                          : "not completed: " + first_error(f, std::nullopt);
  const auto bracket = c.message.find(']');
  if (c.message.starts_with("[") && bracket != std::string::npos) c.type = c.message.substr(1, bracket - 1);
  for (const auto& e : errors) c.body += e + "\n";
  if (!t.completed) c.body += c.message + "\n";
  // The trace covers the test's first failing transaction.
  bool first = true;
  for (std::size_t k = 0; k < i; ++k) first = first && !failed(f, f.records[k]);
  if (first && !f.trace.empty())
    c.system_out = "trace: " + f.trace + " (cycles " + std::to_string(f.trace_from) + ".." + std::to_string(f.trace_to) +
                   ")\nview: " + vl::gtkw_path(f.trace) + "\ngtkwave " + f.trace + " " + vl::gtkw_path(f.trace) + "\n";
  return c;
}

std::string junit(const std::vector<FileResult>& files, const vl::AccelInfo& info, const RegressionOptions& o) {
  std::vector<uvm::JUnitSuite> suites;
  for (const auto& f : files) {
    uvm::JUnitSuite s;
    s.name = f.name;
    s.time = f.wall_seconds;
    s.properties = {{"format_version", std::to_string(kFormatVersion)},
                    {"design", info.design},
                    {"clock_mhz", num(info.clock_mhz)},
                    {"cycles", std::to_string(f.cycles)},
                    {"sim_time_ns", num(static_cast<double>(f.cycles) * 1e3 / info.clock_mhz)}};
    if (o.x_seed) s.properties.emplace_back("x_seed", std::to_string(*o.x_seed));
    if (!f.setup.empty()) s.properties.emplace_back("start_idle_mix", f.setup);
    if (f.skipped) {
      uvm::JUnitCase c{info.design + "." + f.name, "test", 0, uvm::JUnitCase::Result::skipped,
                       "not run: --stop-on-first-failure after an earlier failure", "", "", "", {}};
      s.cases.push_back(c);
      suites.push_back(std::move(s));
      continue;
    }
    for (std::size_t i = 0; i < f.records.size(); ++i) s.cases.push_back(transaction_case(info.design, f, i, info.clock_mhz));
    // Errors not tied to a transaction (protocol, environment).
    uvm::JUnitCase p{info.design + "." + f.name, "protocol", 0, uvm::JUnitCase::Result::pass, "", "", "", "", {}};
    for (const auto& m : f.messages)
      if (m.severity >= uvm::Severity::error && !m.txn) p.body += "[" + m.id + "] " + m.text + "\n";
    if (!p.body.empty()) {
      p.result = uvm::JUnitCase::Result::failure;
      p.message = p.body.substr(0, p.body.find('\n'));
      p.type = "protocol";
    }
    s.cases.push_back(p);
    if (!f.trace.empty()) s.system_out = "trace: " + f.trace + "\nview: " + vl::gtkw_path(f.trace) + "\n";
    suites.push_back(std::move(s));
  }
  return uvm::junit_xml("mppi_rtl_regression", suites);
}

}  // namespace

void aggregate(const std::vector<FileResult>& results, Aggregate& a) {
  RegressionSummary& s = a.summary;
  std::uint64_t offset = 0, id = 0;
  for (const auto& f : results) {
    if (f.skipped) {
      ++s.skipped_files;
      continue;
    }
    ++s.files;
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
      if (m.severity >= uvm::Severity::error && !m.txn) {
        a.merged.error(f.name, m.text);
        // An error of no transaction (protocol, an assertion while idle) is a failure too.
        if (a.first_failure.empty()) a.first_failure = f.name + ": [" + m.id + "] " + m.text;
      }
    offset += f.cycles;
    s.cycles += f.cycles;
    s.sim_seconds += f.sim_seconds;
    s.csim_seconds += f.csim_seconds;
  }
  s.pass = s.failed == 0 && s.transactions > 0 && a.merged.exit_status() == 0 && s.skipped_files == 0;
}

void merge_coverage_files(const std::vector<std::string>& files, const std::string& out) {
  // Verilator's coverage data: a header line, then "C '<point>' <count>" per point.
  std::map<std::string, unsigned long long> counts;
  std::vector<std::string> order;
  for (const auto& path : files) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": no coverage data written");
    for (std::string line; std::getline(in, line);) {
      if (!line.starts_with("C '")) continue;
      const auto end = line.rfind("' ");
      if (end == std::string::npos || end < 3) continue;
      const std::string key = line.substr(0, end + 1);
      if (!counts.count(key)) order.push_back(key);
      counts[key] += std::stoull(line.substr(end + 2));
    }
  }
  std::string text = "# SystemC::Coverage-3\n";
  for (const auto& k : order) text += k + " " + std::to_string(counts[k]) + "\n";
  write_file_atomic(out, text);
}

void write_reports(const RegressionOptions& o, const vl::AccelInfo& info, const std::vector<FileResult>& results,
                   const Aggregate& a) {
  const uvm::CosimReport table(info.design, info.clock_mhz, a.timings, a.merged);
  fs::create_directories(o.out);
  const fs::path dir(o.out);
  write_file_atomic(dir / "cosim.txt", table.text());
  write_file_atomic(dir / "transactions.csv", transactions_csv(results, info.clock_mhz));
  write_file_atomic(dir / "transactions.jsonl", transactions_jsonl(results, info.clock_mhz));
  const std::string xml = junit(results, info, o);
  write_file_atomic(dir / "junit.xml", xml);
  if (!o.junit.empty()) write_file_atomic(o.junit, xml);
  a.coverage.collector().write((dir / "coverage.txt").string(), (dir / "coverage.json").string());
  write_index_html(o, info, results, a);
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
  if (s.skipped_files)
    out << "regress: stopped after the first failure (--stop-on-first-failure): " << s.skipped_files
        << " test(s) not run\n";
  out << "regress: golden tolerance checked on " << a.golden_checked << " of " << s.transactions
      << " (not applicable: no golden outputs, or saturation in the fixed-point formats)\n";
  char cov[64];
  std::snprintf(cov, sizeof cov, "%.1f", a.coverage.collector().coverage());
  out << "regress: functional coverage " << cov << "% of bins hit (mean over coverpoints and crosses; "
      << (a.coverage.collector().goals_met() ? "all goals met" : "goals not all met") << "), see "
      << (dir / "coverage.txt").string() << "\n";
  if (o.coverage) out << "regress: RTL code coverage counters in " << (dir / "coverage_rtl.dat").string() << " (ci/coverage.sh)\n";
  if (!a.first_failure.empty()) out << "regress: first failure: " << a.first_failure << "\n";
  out << "regress: reports in " << o.out
      << " (index.html, cosim.txt, transactions.csv/.jsonl, junit.xml, coverage.txt/json" << (o.coverage ? ", coverage_rtl.dat" : "")
      << ")\n";
}

}  // namespace mppi::tb
