// WritePhaseCheck: u_out is written only in the write phase: while the transaction is in
// progress (from its ap_start to its ap_done, never while idle before it) and after the last read
// of every input array (a result word cannot be final before all the inputs it depends on are
// in: rtl_gen/ACCELERATOR.md, the update phase follows the load). A write before that is the
// previous transaction's value or a partial result, even if rewritten later.
#pragma once

#include "apps/testbench/checks/transaction_check.hpp"

namespace mppi::tb {

class WritePhaseCheck : public TransactionCheck {
 public:
  WritePhaseCheck(uvm::ReportServer& reports) : TransactionCheck("write_phase", reports) {}
  void write(const FinishedTransaction& f) override {
    std::uint64_t loaded = f.timing.start;  // the last input read of the transaction
    for (const InputReads& r : f.reads)
      if (r.last_read && *r.last_read >= f.timing.start && *r.last_read > loaded) loaded = *r.last_read;
    for (const auto& w : f.u_out_writes) {
      if (w.cycle < f.timing.start || w.cycle > f.timing.done) {
        error("u_out[" + std::to_string(w.address) + "] written in cycle " + std::to_string(w.cycle) +
                  ", outside the transaction (" + std::to_string(f.timing.start) + ".." + std::to_string(f.timing.done) +
                  ")",
              f.timing.id);
        return;
      }
      if (w.cycle <= loaded) {
        error("u_out[" + std::to_string(w.address) + "] written in cycle " + std::to_string(w.cycle) +
                  ", before the last input read (cycle " + std::to_string(loaded) + ")",
              f.timing.id);
        return;
      }
    }
  }
};

}  // namespace mppi::tb
