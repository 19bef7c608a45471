// AssertionCheck: the design's own assertions, as its simulator reports them (Verilator --assert:
// a failed assert, $error or $stop), every cycle. The first failure is an error naming its cycle
// and the transaction in progress, if any (`oldest`, ApCtrlHsAgent::oldest(): one whose ap_start
// the design took in that cycle counts); later ones are not reported (one fault, one report).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/txn_timing.hpp"

namespace mppi::uvm {

class AssertionCheck : public Component {
 public:
  using Oldest = std::function<const TxnTiming*()>;
  // `failure`: where and what failed, or "" while nothing has; the simulator keeps it (read, not
  // copied, every cycle) and outlives the check.
  AssertionCheck(std::string name, ReportServer& reports, const std::string& failure, Oldest oldest)
      : Component(std::move(name)), reports_(reports), failure_(failure), oldest_(std::move(oldest)) {}

  void sample(std::uint64_t cycle) override {
    if (reported_) return;
    if (failure_.empty()) return;
    reported_ = true;
    const TxnTiming* t = oldest_();
    const std::optional<std::uint64_t> txn = t ? std::optional<std::uint64_t>(t->id) : std::nullopt;
    reports_.error(name(),
                   "the design's assertion at " + failure_ + " failed in cycle " + std::to_string(cycle) +
                       (t ? " (transaction " + std::to_string(t->id) + " in progress)" : " (no transaction in progress)"),
                   txn);
  }

 private:
  ReportServer& reports_;
  const std::string& failure_;
  Oldest oldest_;
  bool reported_ = false;
};

}  // namespace mppi::uvm
