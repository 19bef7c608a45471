// TxnTiming: the cycles of one ap_ctrl_hs transaction, as the control agent measured them.
#pragma once

#include <cstdint>
#include <optional>

namespace mppi::uvm {

struct TxnTiming {
  std::uint64_t id = 0;
  std::uint64_t start = 0;  // first cycle with ap_start high
  std::uint64_t ready = 0;  // cycle of ap_ready
  std::uint64_t done = 0;   // cycle of ap_done
  std::optional<std::uint64_t> interval;  // none for the first transaction
  std::uint64_t latency() const { return done - start; }
};

}  // namespace mppi::uvm
