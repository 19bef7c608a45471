// WriteOnceCheck: every word of the output array u_out written exactly once per transaction.
#pragma once

#include <vector>

#include "apps/testbench/checks/transaction_check.hpp"

namespace mppi::tb {

class WriteOnceCheck : public TransactionCheck {
 public:
  WriteOnceCheck(uvm::ReportServer& reports) : TransactionCheck("write_once", reports) {}
  void write(const FinishedTransaction& f) override {
    std::vector<int> writes(f.u_out_depth, 0);
    for (const auto& w : f.u_out_writes)
      if (w.in_range) ++writes[w.address];  // the port reports one out of range
    for (std::size_t i = 0; i < writes.size(); ++i)
      if (writes[i] != 1)
        error("u_out[" + std::to_string(i) + "] written " + std::to_string(writes[i]) + " times (expected once)",
              f.timing.id);
  }
};

}  // namespace mppi::tb
