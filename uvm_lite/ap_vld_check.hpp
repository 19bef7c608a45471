// ApVldCheck: the Vitis ap_vld contract for scalar outputs of a block-level (ap_ctrl_hs)
// design: the value is valid exactly when <name>_ap_vld is high, and a block-level design's
// outputs are valid with ap_done. So each watched ap_vld is high exactly once per transaction,
// in its ap_done cycle: never earlier (while the port may still hold the previous transaction's
// value), never twice, never after the last ap_done.
//
//   uvm::ApVldCheck vld("ap_vld", reports);
//   vld.watch("j_min", j_min_monitor.port);   // any ScalarOutputMonitor's port
//   ctrl.finished.connect([&](const uvm::TxnTiming& t) { vld.done(t); });
//
// Sample order: the output monitors before the control agent (so the ap_done cycle's captures
// are in when done() runs).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/scalar.hpp"
#include "uvm_lite/txn_timing.hpp"

namespace mppi::uvm {

class ApVldCheck : public Component {
 public:
  ApVldCheck(std::string name, ReportServer& reports) : Component(std::move(name)), reports_(reports) {}

  void watch(const std::string& output, AnalysisPort<ScalarCapture>& port) {
    const std::size_t i = outputs_.size();
    outputs_.push_back({output, {}});
    port.connect([this, i](const ScalarCapture& c) { outputs_[i].cycles.push_back(c.cycle); });
  }

  // A transaction's ap_done: every output's valid cycles since the previous ap_done.
  void done(const TxnTiming& t) {
    for (Output& o : outputs_) {
      std::size_t at_done = 0;
      std::string other;
      for (std::uint64_t c : o.cycles) {
        if (c == t.done)
          ++at_done;
        else if (other.empty())
          other = std::to_string(c);
      }
      if (at_done == 0)
        reports_.error(name(), o.name + "_ap_vld low in the ap_done cycle " + std::to_string(t.done), t.id);
      if (!other.empty())
        reports_.error(name(), o.name + "_ap_vld high " + std::to_string(o.cycles.size() - at_done) +
                                   " time(s) outside the ap_done cycle " + std::to_string(t.done) +
                                   " (first in cycle " + other + ")",
                       t.id);
      o.cycles.clear();
    }
  }

  // Valid after the last ap_done, with no transaction to own it.
  void check() override {
    for (const Output& o : outputs_)
      if (!o.cycles.empty())
        reports_.error(name(), o.name + "_ap_vld high in cycle " + std::to_string(o.cycles.front()) +
                                   " after the last ap_done");
  }

 private:
  struct Output {
    std::string name;
    std::vector<std::uint64_t> cycles;
  };
  ReportServer& reports_;
  std::vector<Output> outputs_;
};

}  // namespace mppi::uvm
