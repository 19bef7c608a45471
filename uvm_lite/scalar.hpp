// Scalar ports (Vitis ap_none inputs, ap_vld outputs). ScalarDriver::set() applies the value
// at once, so setting it from ApCtrlHsAgent::on_start reaches the DUT with that ap_start
// whatever the component order. ScalarOutputMonitor captures a value each cycle its ap_vld is
// high.
//
// Input bus: void set(std::uint64_t). Output bus: std::uint64_t value() const; bool vld() const.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "uvm_lite/component.hpp"
#include "uvm_lite/sequence_item.hpp"

namespace mppi::uvm {

template <class Bus>
class ScalarDriver : public Component {
 public:
  // width: the port's; values are masked to it (Verilator assumes unused bits are zero).
  ScalarDriver(std::string name, Bus bus, unsigned width, std::uint64_t initial = 0)
      : Component(std::move(name)), bus_(std::move(bus)), width_(width),
        value_(mask_to(initial, width)) {}
  void set(std::uint64_t v) {
    value_ = mask_to(v, width_);
    bus_.set(value_);
  }
  std::uint64_t value() const { return value_; }
  void reset() override { bus_.set(value_); }

 private:
  Bus bus_;
  unsigned width_;
  std::uint64_t value_;
};

// One cycle of an ap_vld output with its valid high.
struct ScalarCapture {
  std::uint64_t value;
  std::uint64_t cycle;
};

template <class Bus>
class ScalarOutputMonitor : public Component {
 public:
  using Capture = ScalarCapture;
  ScalarOutputMonitor(std::string name, Bus bus) : Component(std::move(name)), bus_(std::move(bus)) {}
  void sample(std::uint64_t cycle) override {
    if (bus_.vld()) {
      captures_.push_back({bus_.value(), cycle});
      port.write(captures_.back());
    }
  }
  const std::vector<Capture>& captures() const { return captures_; }
  AnalysisPort<Capture> port;

 private:
  Bus bus_;
  std::vector<Capture> captures_;
};

}  // namespace mppi::uvm
