// index.html of a regression: one static page, no script, no network: pass/fail per test, the
// cosim table, latency and interval per transaction as an inline SVG plot, functional coverage
// bars, and links to the RTL code-coverage report and to each failing test's trace and view.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "apps/testbench/regression_parts.hpp"
#include "common/atomic_file.hpp"
#include "common/text.hpp"
#include "uvm_lite/cosim_report.hpp"

namespace mppi::tb {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A link relative to the page when the file is under its directory.
std::string href(const fs::path& dir, const std::string& file) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(file), fs::absolute(dir), ec);
  return xml_escape(ec || rel.empty() ? file : rel.string());
}

// Latency (and interval) of every completed transaction, in test order: one dot each.
std::string plot(const std::vector<uvm::TxnTiming>& timings, double clock_mhz) {
  const int w = 900, h = 240, left = 70, bottom = 30;
  if (timings.empty()) return "<p>No completed transactions.</p>\n";
  std::uint64_t lo = timings.front().latency(), hi = lo;
  for (const auto& t : timings) {
    lo = std::min(lo, t.latency());
    hi = std::max(hi, t.latency());
    if (t.interval) {
      lo = std::min(lo, *t.interval);
      hi = std::max(hi, *t.interval);
    }
  }
  if (hi == lo) hi = lo + 1;
  const double span = static_cast<double>(hi - lo);
  const auto x = [&](std::size_t i) { return left + (w - left - 10) * (timings.size() == 1 ? 0.5 : static_cast<double>(i) / (timings.size() - 1)); };
  const auto y = [&](std::uint64_t v) { return 10 + (h - bottom - 10) * (1.0 - static_cast<double>(v - lo) / span); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" role=\"img\" "
    << "aria-label=\"latency and interval per transaction\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << w << "\" height=\"" << h << "\" fill=\"#fafafa\" stroke=\"#ccc\"/>\n";
  for (const auto& [v, label] : {std::pair{hi, hi}, std::pair{lo, lo}})
    s << "<text x=\"" << left - 6 << "\" y=\"" << y(v) + 4 << "\" text-anchor=\"end\" font-size=\"11\">" << label
      << "</text>\n";
  s << "<text x=\"" << left << "\" y=\"" << h - 8 << "\" font-size=\"11\">transaction 0 .. " << timings.size() - 1
    << " (cycles; " << fmt("%.1f", clock_mhz) << " MHz)</text>\n";
  for (std::size_t i = 0; i < timings.size(); ++i) {
    s << "<circle cx=\"" << fmt("%.1f", x(i)) << "\" cy=\"" << fmt("%.1f", y(timings[i].latency()))
      << "\" r=\"2\" fill=\"#1f77b4\"/>\n";
    if (timings[i].interval)
      s << "<circle cx=\"" << fmt("%.1f", x(i)) << "\" cy=\"" << fmt("%.1f", y(*timings[i].interval))
        << "\" r=\"2\" fill=\"#ff7f0e\"/>\n";
  }
  s << "</svg>\n<p><span style=\"color:#1f77b4\">&#9679; latency</span> "
    << "<span style=\"color:#ff7f0e\">&#9679; interval</span> (cycles)</p>\n";
  return s.str();
}

std::string coverage_bars(const uvm::CoverageCollector& c) {
  std::ostringstream s;
  s << "<table>\n<tr><th>coverpoint / cross</th><th>coverage</th><th></th><th>goal</th></tr>\n";
  const auto bar = [&](const std::string& name, double pct, double goal) {
    s << "<tr><td>" << xml_escape(name) << "</td><td class=\"num\">" << fmt("%.1f%%", pct)
      << "</td><td><div class=\"bar\"><div style=\"width:" << fmt("%.0f", pct) << "%;background:"
      << (pct >= goal ? "#2ca02c" : "#d62728") << "\"></div></div></td><td class=\"num\">" << fmt("%.0f%%", goal)
      << "</td></tr>\n";
  };
  for (const auto& p : c.points()) bar(p.name, p.coverage(), p.options.goal);
  for (const auto& x : c.crosses()) bar(x.name, x.coverage(), x.options.goal);
  s << "</table>\n";
  return s.str();
}

}  // namespace

void write_index_html(const RegressionOptions& o, const vl::AccelInfo& info, const std::vector<FileResult>& results,
                      const Aggregate& a) {
  const fs::path dir(o.out);
  const RegressionSummary& sum = a.summary;
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>mppi regress: "
    << xml_escape(info.design) << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1000px}"
    << "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}"
    << ".num{text-align:right}.pass{background:#dff0d8}.fail{background:#f2dede}.skipped{background:#eee}"
    << ".bar{width:300px;height:12px;background:#eee}.bar div{height:12px}pre{background:#f7f7f7;padding:8px}</style>"
    << "</head><body>\n<h1>RTL regression: design " << xml_escape(info.design) << " &mdash; "
    << (sum.pass ? "PASS" : "FAIL") << "</h1>\n<p>" << sum.passed << " of " << sum.transactions
    << " transactions passed in " << sum.files << " test(s)";
  if (sum.skipped_files) s << ", " << sum.skipped_files << " test(s) not run";
  s << "; " << sum.cycles << " cycles simulated; clock " << fmt("%.1f", info.clock_mhz) << " MHz. Reports: "
    << "<a href=\"cosim.txt\">cosim.txt</a>, <a href=\"transactions.csv\">transactions.csv</a>, "
    << "<a href=\"transactions.jsonl\">transactions.jsonl</a>, <a href=\"junit.xml\">junit.xml</a>, "
    << "<a href=\"coverage.txt\">coverage.txt</a>.</p>\n<h2>Tests</h2>\n<table>\n"
    << "<tr><th>test</th><th>result</th><th>passed</th><th>cycles</th><th>first error</th><th>waveform</th></tr>\n";
  for (const auto& f : results) {
    std::size_t pass = 0;
    for (const auto& t : f.records) pass += !failed(f, t);
    const std::string cls = f.skipped ? "skipped" : (pass == f.records.size() && f.errors == 0) ? "pass" : "fail";
    s << "<tr class=\"" << cls << "\"><td>" << xml_escape(f.name) << "</td><td>" << cls << "</td><td class=\"num\">"
      << pass << "/" << f.records.size() << "</td><td class=\"num\">" << f.cycles << "</td><td>"
      << xml_escape(f.errors ? first_error(f, std::nullopt) : "") << "</td><td>";
    if (!f.trace.empty())
      s << "<a href=\"" << href(dir, f.trace) << "\">trace</a> (cycles " << f.trace_from << ".." << f.trace_to
        << "), <a href=\"" << href(dir, vl::gtkw_path(f.trace)) << "\">view</a>";
    s << "</td></tr>\n";
  }
  s << "</table>\n<h2>Co-simulation table</h2>\n<pre>"
    << xml_escape(uvm::CosimReport(info.design, info.clock_mhz, a.timings, a.merged).text()) << "</pre>\n"
    << "<h2>Latency and interval: " << xml_escape(info.design) << "</h2>\n" << plot(a.timings, info.clock_mhz)
    << "<h2>Functional coverage: " << fmt("%.1f%%", a.coverage.collector().coverage()) << "</h2>\n"
    << coverage_bars(a.coverage.collector()) << "<h2>RTL code coverage</h2>\n";
  const fs::path code = dir / "coverage_html" / "index.html";
  if (o.coverage)
    s << "<p>Counters in <a href=\"coverage_rtl.dat\">coverage_rtl.dat</a>; <code>ci/coverage.sh " << xml_escape(o.out)
      << "/coverage_rtl.dat</code> makes the per-module report";
  else
    s << "<p>Not collected in this run (<code>mppi regress --coverage</code>, then <code>ci/coverage.sh</code>)";
  s << "; its HTML, when made: <a href=\"../coverage/html/index.html\">coverage/html/index.html</a>.</p>\n"
    << "</body></html>\n";
  write_file_atomic(dir / "index.html", s.str());
}

}  // namespace mppi::tb
