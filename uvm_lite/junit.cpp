#include "uvm_lite/junit.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "common/text.hpp"

namespace mppi::uvm {

namespace {

struct Counts {
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double time = 0;
  void add(const JUnitCase& c) {
    ++tests;
    failures += c.result == JUnitCase::Result::failure;
    errors += c.result == JUnitCase::Result::error;
    skipped += c.result == JUnitCase::Result::skipped;
    time += c.time;
  }
};

// The counts as attributes, in the order the schema lists them.
std::string count_attributes(const Counts& n, double time) {
  return " tests=\"" + std::to_string(n.tests) + "\" failures=\"" + std::to_string(n.failures) + "\" errors=\"" +
         std::to_string(n.errors) + "\" skipped=\"" + std::to_string(n.skipped) + "\" time=\"" + junit_time(time) + "\"";
}

void properties(std::ostringstream& s, const Properties& p, const char* indent) {
  if (p.empty()) return;
  s << indent << "<properties>\n";
  for (const auto& [name, value] : p)
    s << indent << "  <property name=\"" << xml_escape(name) << "\" value=\"" << xml_escape(value) << "\"/>\n";
  s << indent << "</properties>\n";
}

const char* element_of(JUnitCase::Result r) {
  switch (r) {
    case JUnitCase::Result::failure: return "failure";
    case JUnitCase::Result::error: return "error";
    case JUnitCase::Result::skipped: return "skipped";
    case JUnitCase::Result::pass: break;
  }
  return "";
}

void testcase(std::ostringstream& s, const JUnitCase& c) {
  s << "    <testcase classname=\"" << xml_escape(c.classname) << "\" name=\"" << xml_escape(c.name) << "\" time=\""
    << junit_time(c.time) << "\"";
  if (c.result == JUnitCase::Result::pass && c.system_out.empty() && c.properties.empty()) {
    s << "/>\n";
    return;
  }
  s << ">\n";
  // junit-10 has no per-case properties: they go first in system-out, one "name=value" a line.
  std::string out;
  for (const auto& [name, value] : c.properties) out += name + "=" + value + "\n";
  out += c.system_out;
  if (c.result != JUnitCase::Result::pass) {
    const char* e = element_of(c.result);
    s << "      <" << e << " message=\"" << xml_escape(c.message) << "\"";
    if (!c.type.empty()) s << " type=\"" << xml_escape(c.type) << "\"";
    s << ">" << xml_escape(c.body.empty() ? c.message : c.body) << "</" << e << ">\n";
  }
  if (!out.empty()) s << "      <system-out>" << xml_escape(out) << "</system-out>\n";
  s << "    </testcase>\n";
}

}  // namespace

std::string junit_time(double seconds) {
  if (!(seconds > 0)) return "0.000000";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f", seconds);
  return buf;
}

std::string junit_timestamp_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string junit_hostname() {
  std::array<char, 256> buf{};
  if (gethostname(buf.data(), buf.size() - 1) != 0 || buf[0] == '\0') return "localhost";
  return buf.data();
}

std::string junit_xml(const std::string& name, const std::vector<JUnitSuite>& suites) {
  Counts total;
  double total_time = 0;
  for (const auto& suite : suites) {
    for (const auto& c : suite.cases) total.add(c);
    total_time += suite.time;
  }
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" << xml_escape(name) << "\""
    << count_attributes(total, total_time) << ">\n";
  const std::string now = junit_timestamp_now(), host = junit_hostname();
  for (const auto& suite : suites) {
    Counts n;
    for (const auto& c : suite.cases) n.add(c);
    s << "  <testsuite name=\"" << xml_escape(suite.name) << "\"" << count_attributes(n, suite.time)
      << " timestamp=\"" << xml_escape(suite.timestamp.empty() ? now : suite.timestamp) << "\" hostname=\""
      << xml_escape(suite.hostname.empty() ? host : suite.hostname) << "\">\n";
    properties(s, suite.properties, "    ");
    for (const auto& c : suite.cases) testcase(s, c);
    if (!suite.system_out.empty()) s << "    <system-out>" << xml_escape(suite.system_out) << "</system-out>\n";
    s << "  </testsuite>\n";
  }
  s << "</testsuites>\n";
  return s.str();
}

}  // namespace mppi::uvm
