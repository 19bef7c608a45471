// ap_memory: ApMemory is the C++ array behind a Vitis ap_memory argument; ApMemoryPort<Bus>
// serves one of its ports (port 0, or port 1 of a dual-port RAM sharing the ApMemory): a read
// (ce, !we) in cycle t returns the word in cycle t+latency, q holding its value otherwise, as a
// BRAM does; a write (ce, we) stores d and is captured. Addresses outside the array are errors;
// an out-of-range read returns a poison word so the damage also shows in the results.
//
// A write-only port (an output array: Bus::kReadable false) has no q: ce without we there is a
// read of an output, a protocol error (reported once per port, with its first cycle).
//
// Bus: std::uint64_t address() const; bool ce() const; bool we() const; std::uint64_t d() const;
//      void q(std::uint64_t); optional static constexpr bool kReadable (default true)
//      (vitis_buses.hpp makes these for Vitis-named ports)
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"
#include "uvm_lite/sequence_item.hpp"

namespace mppi::uvm {

class ApMemory {
 public:
  struct Write {
    std::uint64_t address;
    std::uint64_t data;
    std::uint64_t cycle;
    bool in_range;
  };

  ApMemory(std::string name, std::size_t depth, unsigned width)
      : name_(std::move(name)), width_(width), words_(depth, 0) {}

  const std::string& name() const { return name_; }
  unsigned width() const { return width_; }
  std::size_t depth() const { return words_.size(); }
  std::vector<std::uint64_t>& words() { return words_; }
  const std::vector<std::uint64_t>& words() const { return words_; }
  // Words past the end of w become 0, so no word of a previous transaction survives.
  void load(const std::vector<std::uint64_t>& w) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] = i < w.size() ? w[i] : 0;
  }
  const std::vector<Write>& writes() const { return writes_; }
  void clear_writes() { writes_.clear(); }
  void record(const Write& w) { writes_.push_back(w); }

 private:
  std::string name_;
  unsigned width_;
  std::vector<std::uint64_t> words_;
  std::vector<Write> writes_;
};

// Whether a bus's port may read (Bus::kReadable, true when the bus does not say).
template <class Bus>
constexpr bool readable() {
  if constexpr (requires { Bus::kReadable; })
    return Bus::kReadable;
  else
    return true;
}

template <class Bus>
class ApMemoryPort : public Component {
 public:
  static constexpr std::uint64_t poison = 0xdeadbeefdeadbeefULL;

  ApMemoryPort(std::string name, Bus bus, ApMemory& memory, ReportServer& reports,
               unsigned latency = 1)
      : Component(std::move(name)), bus_(std::move(bus)), memory_(memory), reports_(reports),
        latency_(latency) {}

  void reset() override {
    pending_.clear();
    bus_.q(0);
  }

  void drive(std::uint64_t cycle) override {
    while (!pending_.empty() && pending_.front().due <= cycle) {
      bus_.q(pending_.front().data);
      pending_.pop_front();
    }
  }

  void sample(std::uint64_t cycle) override {
    if (!bus_.ce()) return;
    const std::uint64_t a = bus_.address();
    const bool in_range = a < memory_.depth();
    if (bus_.we()) {
      const std::uint64_t d = mask_to(bus_.d(), memory_.width());
      memory_.record({a, d, cycle, in_range});
      if (in_range)
        memory_.words()[a] = d;
      else
        reports_.error(name(), "write outside " + memory_.name() + ": address " +
                                   std::to_string(a) + " (depth " +
                                   std::to_string(memory_.depth()) + ")");
    } else if (!readable<Bus>()) {
      if (!read_of_output_reported_)
        reports_.error(name(), "ce0 without we0 on write-only " + memory_.name() + " (a read of an output array) in cycle " +
                                   std::to_string(cycle) + ", address " + std::to_string(a));
      read_of_output_reported_ = true;
    } else {
      ++reads_;
      last_read_ = cycle;
      if (!in_range)
        reports_.error(name(), "read outside " + memory_.name() + ": address " +
                                   std::to_string(a) + " (depth " +
                                   std::to_string(memory_.depth()) + ")");
      pending_.push_back({cycle + latency_,
                          mask_to(in_range ? memory_.words()[a] : poison, memory_.width())});
    }
  }

  std::uint64_t reads() const { return reads_; }
  // The cycle of the latest read (none before the first).
  std::optional<std::uint64_t> last_read_cycle() const { return last_read_; }

 private:
  struct Pending {
    std::uint64_t due;
    std::uint64_t data;
  };
  Bus bus_;
  ApMemory& memory_;
  ReportServer& reports_;
  unsigned latency_;
  std::deque<Pending> pending_;
  std::uint64_t reads_ = 0;
  std::optional<std::uint64_t> last_read_;
  bool read_of_output_reported_ = false;
};

}  // namespace mppi::uvm
