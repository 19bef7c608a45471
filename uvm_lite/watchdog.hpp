// Watchdog: no ap_done within `cycles` of a transaction's ap_start is a fatal error naming the
// transaction (the run stops: a hung design must not hang the test). It watches whatever
// `oldest` returns, the oldest transaction still in progress (ApCtrlHsAgent::oldest()); on_timeout
// runs just before the fatal, so the caller can dump a trace window or note where to rerun.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/txn_timing.hpp"

namespace mppi::uvm {

class Watchdog : public Component {
 public:
  using Oldest = std::function<const TxnTiming*()>;
  // cycles 0: off.
  Watchdog(std::string name, ReportServer& reports, Oldest oldest, std::uint64_t cycles)
      : Component(std::move(name)), reports_(reports), oldest_(std::move(oldest)), cycles_(cycles) {}

  std::function<void(const TxnTiming&, std::uint64_t cycle)> on_timeout;
  std::uint64_t cycles() const { return cycles_; }

  void sample(std::uint64_t cycle) override {
    if (cycles_ == 0) return;
    const TxnTiming* t = oldest_();
    if (!t || cycle - t->start < cycles_) return;
    if (on_timeout) on_timeout(*t, cycle);
    reports_.fatal(name(), "transaction " + std::to_string(t->id) + ": no ap_done within " + std::to_string(cycles_) +
                               " cycles of its ap_start at cycle " + std::to_string(t->start),
                   t->id);
  }

 private:
  ReportServer& reports_;
  Oldest oldest_;
  std::uint64_t cycles_;
};

}  // namespace mppi::uvm
