// ApCtrlHsCheck<Bus>: the ap_ctrl_hs output relations, every cycle, for any design on the
// interface (the control agent checks them against its own transactions: ap_done without a
// start, ap_ready without ap_start, ap_idle against the transactions in progress):
// - ap_done and ap_idle never high together (a transaction finishing is not idle);
// - ap_ready and ap_idle never high together (a design taking its inputs is not idle);
// - ap_idle rises only after an ap_done or with nothing started since reset: checked by the
//   agent (ap_idle low with no transaction in progress).
// Each relation is reported once per run (a broken relation tends to stay broken), naming the
// first cycle.
//
// Bus: bool done() const; bool idle() const; bool ready() const;  (ApCtrlBus)
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"

namespace mppi::uvm {

template <class Bus>
class ApCtrlHsCheck : public Component {
 public:
  ApCtrlHsCheck(std::string name, Bus bus, ReportServer& reports)
      : Component(std::move(name)), bus_(std::move(bus)), reports_(reports) {}

  void sample(std::uint64_t cycle) override {
    const bool done = bus_.done(), idle = bus_.idle(), ready = bus_.ready();
    if (done && idle) flag(0, cycle, "ap_done and ap_idle both high");
    if (ready && idle) flag(1, cycle, "ap_ready and ap_idle both high");
  }

 private:
  void flag(int which, std::uint64_t cycle, const std::string& what) {
    if (flagged_[which]) return;
    flagged_[which] = true;
    reports_.error(name(), what + " in cycle " + std::to_string(cycle));
  }
  Bus bus_;
  ReportServer& reports_;
  bool flagged_[2] = {false, false};
};

}  // namespace mppi::uvm
