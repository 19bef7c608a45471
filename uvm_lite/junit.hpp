// JUnit XML: the one writer of every JUnit report of the project (the regression, CosimReport).
// The shape is Jenkins' junit-10.xsd (tests/junit/junit.xsd is a schema of that shape, checked
// by xmllint in ctest): <testsuites> of <testsuite>s, each with name, tests, failures, errors,
// skipped, time, timestamp and hostname, optional <properties>, the <testcase>s and
// <system-out>. The counts are computed from the test cases, so they always agree. `time` is
// wall-clock seconds everywhere; simulated time goes into properties (as cocotb's sim_time_ns).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mppi::uvm {

using Properties = std::vector<std::pair<std::string, std::string>>;

struct JUnitCase {
  enum class Result { pass, failure, error, skipped };
  std::string classname, name;
  double time = 0;  // wall seconds
  Result result = Result::pass;
  std::string message;     // the failure/error/skipped element's message attribute (one line)
  std::string type;        // its type attribute, e.g. the failing check
  std::string body;        // its text: the full mismatch report
  std::string system_out;  // e.g. the trace and .gtkw paths
  Properties properties;   // e.g. sim_time_ns, latency_cycles
};

struct JUnitSuite {
  std::string name;
  double time = 0;         // wall seconds
  std::string timestamp;   // ISO 8601, UTC; empty: now
  std::string hostname;    // empty: this host
  Properties properties;
  std::vector<JUnitCase> cases;
  std::string system_out;
};

// The document: <testsuites name=...> holding every suite, totals summed from the cases.
std::string junit_xml(const std::string& name, const std::vector<JUnitSuite>& suites);

// "2026-12-15T03:04:05" (UTC), this machine's host name, and a time as the schema's
// SUREFIRE_TIME wants it: plain decimal, no exponent ("0.000123").
std::string junit_timestamp_now();
std::string junit_hostname();
std::string junit_time(double seconds);

}  // namespace mppi::uvm
