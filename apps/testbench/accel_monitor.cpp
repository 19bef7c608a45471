#include "apps/testbench/accel_monitor.hpp"

namespace mppi::tb {

void AccelMonitor::scalar(uvm::AnalysisPort<uvm::ScalarCapture>& port, Store store) {
  const std::size_t i = scalars_.size();
  scalars_.push_back({std::move(store), {}});
  port.connect([this, i](const uvm::ScalarCapture& c) { scalars_[i].captures.push_back(c); });
}

void AccelMonitor::started(const AccelTransaction& item, unsigned gap) {
  for (InputState& s : inputs_) {
    const std::uint64_t now = s.in.reads();
    s.idle = now - s.at_done;
    s.at_start = now;
  }
  started_[item.id] = {item, gap};
}

void AccelMonitor::finished(const uvm::TxnTiming& timing) {
  auto it = started_.find(timing.id);
  if (it == started_.end()) return;  // the control agent reports a done without a start
  FinishedTransaction f;
  f.actual = std::move(it->second.first);
  f.gap = it->second.second;
  started_.erase(it);
  f.timing = timing;
  for (InputState& s : inputs_) {
    const std::uint64_t now = s.in.reads();
    f.reads.push_back({s.in.name, s.in.depth, now - s.at_start, s.idle, s.in.last_read()});
    s.at_done = now;
  }
  // u_out: the last in-range write of each word (the write-once check counts them).
  f.u_out_writes = u_out_.writes();
  f.u_out_depth = u_out_.depth();
  u_out_.clear_writes();
  AccelTransaction& a = f.actual;
  a.u_out.assign(f.u_out_depth, 0);
  for (const auto& w : f.u_out_writes)
    if (w.in_range) a.u_out[w.address] = signed_of(w.data, control_width_);
  // Scalars: the capture of the ap_done cycle, else the latest one (the ap_vld check reports).
  for (Scalar& s : scalars_) {
    const uvm::ScalarCapture* pick = s.captures.empty() ? nullptr : &s.captures.back();
    for (const auto& c : s.captures)
      if (c.cycle == timing.done) pick = &c;
    s.store(a, pick ? pick->value : 0);
    s.captures.clear();
  }
  publish(f);
}

}  // namespace mppi::tb
