#include "uvm_lite/report_server.hpp"

#include <iostream>
#include <sstream>

namespace mppi::uvm {

const char* to_string(Severity s) {
  switch (s) {
    case Severity::info: return "INFO";
    case Severity::warning: return "WARNING";
    case Severity::error: return "ERROR";
    case Severity::fatal: return "FATAL";
  }
  return "?";
}

ReportServer::ReportServer(std::ostream* out) : out_(out) {}
ReportServer::ReportServer() : out_(&std::cerr) {}

void ReportServer::report(Severity s, std::string_view id, std::string_view text,
                          std::optional<std::uint64_t> txn) {
  ++counts_[static_cast<int>(s)];
  if (out_ && (s != Severity::info || verbose_)) {
    *out_ << to_string(s) << " @" << cycle_ << " [" << id << "]";
    if (txn) *out_ << " txn " << *txn;
    *out_ << ": " << text << '\n';
  }
  if (s >= Severity::error && txn) failed_.insert(*txn);
  if (s != Severity::info && messages_.size() < max_stored)
    messages_.push_back({s, std::string(id), std::string(text), cycle_, txn});
}

void ReportServer::info(std::string_view id, std::string_view text,
                        std::optional<std::uint64_t> txn) {
  report(Severity::info, id, text, txn);
}
void ReportServer::warning(std::string_view id, std::string_view text,
                           std::optional<std::uint64_t> txn) {
  report(Severity::warning, id, text, txn);
}
void ReportServer::error(std::string_view id, std::string_view text,
                         std::optional<std::uint64_t> txn) {
  report(Severity::error, id, text, txn);
}
void ReportServer::fatal(std::string_view id, std::string_view text,
                         std::optional<std::uint64_t> txn) {
  report(Severity::fatal, id, text, txn);
  throw FatalError(std::string(id) + ": " + std::string(text));
}

bool ReportServer::failed(std::uint64_t txn) const { return failed_.count(txn) > 0; }

std::string ReportServer::summary() const {
  std::ostringstream s;
  s << "info " << count(Severity::info) << ", warnings " << count(Severity::warning)
    << ", errors " << count(Severity::error) << ", fatal " << count(Severity::fatal) << ": "
    << (exit_status() == 0 ? "PASS" : "FAIL");
  return s.str();
}

}  // namespace mppi::uvm
