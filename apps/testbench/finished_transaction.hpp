// FinishedTransaction: what AccelMonitor saw of one transaction, published on its analysis port
// at ap_done for every check (checks/) and the environment's records and coverage.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/testbench/accel_transaction.hpp"
#include "uvm_lite/ap_memory.hpp"
#include "uvm_lite/txn_timing.hpp"

namespace mppi::tb {

// One input array's reads around a transaction.
struct InputReads {
  std::string name;  // x0, u_in, xref
  std::size_t depth = 0;
  std::uint64_t in_transaction = 0;  // reads from its ap_start to its ap_done
  std::uint64_t while_idle = 0;      // reads between the previous ap_done and its ap_start
  std::optional<std::uint64_t> last_read;  // the cycle of the array's latest read
};

struct FinishedTransaction {
  AccelTransaction actual;  // the submitted item with the RTL's outputs (AccelMonitor::decode)
  uvm::TxnTiming timing;
  unsigned gap = 0;  // the idle cycles requested before its ap_start
  std::vector<InputReads> reads;
  // The output array's writes since the previous ap_done (so a write while idle shows here),
  // and its depth.
  std::vector<uvm::ApMemory::Write> u_out_writes;
  std::size_t u_out_depth = 0;
};

}  // namespace mppi::tb
