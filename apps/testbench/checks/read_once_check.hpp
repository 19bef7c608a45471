// ReadOnceCheck: each input array is read word for word exactly once per transaction (depth
// reads between ap_start and ap_done), and never while no transaction is in progress
// (rtl_gen/ACCELERATOR.md: the load phase reads each word once into the register files).
#pragma once

#include "apps/testbench/checks/transaction_check.hpp"

namespace mppi::tb {

class ReadOnceCheck : public TransactionCheck {
 public:
  ReadOnceCheck(uvm::ReportServer& reports) : TransactionCheck("read_once", reports) {}
  void write(const FinishedTransaction& f) override {
    const std::uint64_t id = f.timing.id;
    for (const InputReads& r : f.reads) {
      if (r.while_idle)
        error(std::to_string(r.while_idle) + " read(s) of " + r.name + " while no transaction was in progress", id);
      if (r.in_transaction != r.depth)
        error(std::to_string(r.in_transaction) + " reads of " + r.name + " in the transaction (expected each of its " +
                  std::to_string(r.depth) + " words once)",
              id);
    }
  }
};

}  // namespace mppi::tb
