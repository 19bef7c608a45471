// TransactionCheck: the base of a check on finished transactions. AccelEnvironment::connect_checks
// subscribes each one to the expected items (at submit) and to AccelMonitor's finished
// transactions (at ap_done), and adds it as a component (so its check() runs at the end).
// A new check: a class in a file of this folder, and one line in connect_checks.
#pragma once

#include <string>
#include <utility>

#include "apps/testbench/finished_transaction.hpp"
#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"

namespace mppi::tb {

class TransactionCheck : public uvm::Component {
 public:
  TransactionCheck(std::string name, uvm::ReportServer& reports) : uvm::Component(std::move(name)), reports_(reports) {}
  virtual void expect(const AccelTransaction& /*expected*/) {}
  virtual void write(const FinishedTransaction& f) = 0;

 protected:
  void error(const std::string& text, std::uint64_t txn) { reports_.error(name(), text, txn); }
  uvm::ReportServer& reports_;
};

}  // namespace mppi::tb
