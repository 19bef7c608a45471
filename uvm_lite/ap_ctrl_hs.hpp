// ApCtrlHsAgent<Bus>: drives and checks the Vitis ap_ctrl_hs block protocol. Each request()ed
// transaction raises ap_start (after an optional idle gap) and holds it until ap_ready; ap_done
// completes the oldest transaction in flight. Measures latency (ap_start -> ap_done: done cycle
// minus first cycle of ap_start) and interval (ap_ready -> previous ap_ready). Back-to-back
// transactions keep ap_start high across ap_ready.
//
// Checks: ap_done with nothing in flight, ap_ready without ap_start, ap_idle high while a
// transaction is in progress or low while none is (with --x-initial unique and random reset
// values that catches control state left out of the reset), and its own Watchdog (watchdog.hpp):
// no ap_done within `watchdog_cycles` of a transaction's ap_start is a fatal error naming it
// (0: none here; add a uvm::Watchdog on oldest() as a component of its own instead); on_timeout
// runs just before, so the caller can dump a trace window or note where to rerun with one.
//
// Analysis ports: `started` (in the drive phase of the first ap_start cycle), `finished` (in the
// sample phase of the ap_done cycle, after the hooks), each with the transaction's timing.
//
// Bus: void start(bool); bool done() const; bool idle() const; bool ready() const;
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/txn_timing.hpp"
#include "uvm_lite/watchdog.hpp"

namespace mppi::uvm {

template <class Bus>
class ApCtrlHsAgent : public Component {
 public:
  struct Config {
    std::uint64_t watchdog_cycles = 1'000'000;
    bool check_idle = true;
  };
  using Hook = std::function<void(std::uint64_t txn, std::uint64_t cycle)>;

  ApCtrlHsAgent(std::string name, Bus bus, ReportServer& reports)
      : ApCtrlHsAgent(std::move(name), std::move(bus), reports, Config{}) {}
  ApCtrlHsAgent(std::string name, Bus bus, ReportServer& reports, Config config)
      : Component(name), bus_(std::move(bus)), reports_(reports), config_(config),
        watchdog_(std::move(name), reports, [this] { return oldest(); }, config.watchdog_cycles) {
    watchdog_.on_timeout = [this](const TxnTiming& t, std::uint64_t cycle) {
      if (on_timeout) on_timeout(t, cycle);
    };
  }

  // Queue transaction `txn`; its ap_start rises no earlier than `gap` cycles after the
  // previous ap_ready's cycle + 1 (gap 0 = back to back).
  void request(std::uint64_t txn, unsigned gap = 0) { queue_.push_back({txn, gap}); }

  Hook on_start;  // in the drive phase of the first ap_start cycle: apply the inputs here
  Hook on_ready;  // inputs consumed: the next transaction may load its inputs
  Hook on_done;   // outputs complete
  std::function<void(const TxnTiming&, std::uint64_t cycle)> on_timeout;

  AnalysisPort<TxnTiming> started, finished;

  const std::vector<TxnTiming>& completed() const { return completed_; }
  // The oldest transaction started and not yet done (nullptr when none): what a watchdog watches.
  const TxnTiming* oldest() const {
    if (!in_flight_.empty()) return &in_flight_.front();
    return current_ ? &*current_ : nullptr;
  }
  bool busy() const override { return !queue_.empty() || current_ || !in_flight_.empty(); }

  void reset() override { bus_.start(false); }

  void drive(std::uint64_t cycle) override {
    if (!current_ && !queue_.empty() && cycle >= free_from_ + queue_.front().gap) {
      current_ = TxnTiming{};
      current_->id = queue_.front().id;
      current_->start = cycle;
      queue_.pop_front();
      if (on_start) on_start(current_->id, cycle);
      started.write(*current_);
    }
    bus_.start(current_.has_value());
  }

  void sample(std::uint64_t cycle) override {
    const bool done = bus_.done(), ready = bus_.ready(), idle = bus_.idle();
    const bool in_progress = !in_flight_.empty() || (current_ && cycle > current_->start);
    const bool nothing = !current_ && in_flight_.empty();
    // Once per transaction / per quiet period: a wrong ap_idle tends to stay wrong.
    if (config_.check_idle && idle && in_progress && idle_flagged_ != oldest()->id) {
      idle_flagged_ = oldest()->id;
      reports_.error(name(), "ap_idle high while a transaction is in progress", oldest()->id);
    }
    if (config_.check_idle && !idle && nothing && !busy_flagged_) {
      busy_flagged_ = true;
      reports_.error(name(), "ap_idle low with no transaction in progress (uninitialised state?)");
    }
    if (!nothing) busy_flagged_ = false;
    if (ready) {
      if (!current_) {
        reports_.error(name(), "ap_ready without ap_start");
      } else {
        current_->ready = cycle;
        if (last_ready_) current_->interval = cycle - *last_ready_;
        last_ready_ = cycle;
        free_from_ = cycle + 1;
        in_flight_.push_back(*current_);
        current_.reset();
        if (on_ready) on_ready(in_flight_.back().id, cycle);
      }
    }
    if (done) {
      if (in_flight_.empty()) {
        reports_.error(name(), "ap_done without a started transaction");
      } else {
        completed_.push_back(in_flight_.front());
        in_flight_.pop_front();
        completed_.back().done = cycle;
        if (on_done) on_done(completed_.back().id, cycle);
        finished.write(completed_.back());
      }
    }
    watchdog_.sample(cycle);
  }

 private:
  struct Request {
    std::uint64_t id;
    unsigned gap;
  };
  Bus bus_;
  ReportServer& reports_;
  Config config_;
  std::deque<Request> queue_;
  std::optional<TxnTiming> current_;  // ap_start high, ap_ready not yet seen
  std::deque<TxnTiming> in_flight_;   // ap_ready seen, ap_done not yet
  std::vector<TxnTiming> completed_;
  std::optional<std::uint64_t> last_ready_;
  std::uint64_t free_from_ = 0;
  std::optional<std::uint64_t> idle_flagged_;
  bool busy_flagged_ = false;
  Watchdog watchdog_;
};

}  // namespace mppi::uvm
