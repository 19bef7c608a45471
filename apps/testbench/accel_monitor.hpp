// AccelMonitor: turns mppi_accel's pin activity into finished transactions. At each ap_start it
// notes the input arrays' read counts; its scalar subscriptions keep each ap_vld output's
// latest capture; at ap_done it decodes the outputs (u_out from the write port's captures, the
// scalars from their ap_done-cycle capture) into an AccelTransaction and publishes a
// FinishedTransaction on `port`. It reports nothing: the checks (checks/) judge.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "apps/testbench/finished_transaction.hpp"
#include "uvm_lite/ap_memory.hpp"
#include "uvm_lite/monitor.hpp"
#include "uvm_lite/scalar.hpp"

namespace mppi::tb {

class AccelMonitor : public uvm::Monitor<FinishedTransaction> {
 public:
  struct Input {
    std::string name;
    std::size_t depth;
    std::function<std::uint64_t()> reads;
    std::function<std::optional<std::uint64_t>()> last_read;
  };
  // How a scalar output's raw port value lands in the item.
  using Store = std::function<void(AccelTransaction&, std::uint64_t raw)>;

  AccelMonitor(std::string name, uvm::ApMemory& u_out, int control_width)
      : uvm::Monitor<FinishedTransaction>(std::move(name)), u_out_(u_out), control_width_(control_width) {}

  void input(Input in) { inputs_.push_back({std::move(in), 0, 0, 0}); }
  void scalar(uvm::AnalysisPort<uvm::ScalarCapture>& port, Store store);

  // The control agent's events; `item` is the submitted transaction, `gap` its requested gap.
  void started(const AccelTransaction& item, unsigned gap);
  void finished(const uvm::TxnTiming& timing);

 private:
  struct InputState {
    Input in;
    std::uint64_t at_start, at_done, idle;
  };
  struct Scalar {
    Store store;
    std::vector<uvm::ScalarCapture> captures;  // since the previous ap_done
  };
  uvm::ApMemory& u_out_;
  int control_width_;
  std::vector<InputState> inputs_;
  std::vector<Scalar> scalars_;
  std::map<std::uint64_t, std::pair<AccelTransaction, unsigned>> started_;
};

}  // namespace mppi::tb
