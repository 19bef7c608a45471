// Driver<Item>: pulls items from a Sequence and hands each to accept() until it is taken; the
// run phase stays open until the sequence is exhausted.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "uvm_lite/component.hpp"
#include "uvm_lite/sequence.hpp"

namespace mppi::uvm {

template <class Item>
class Driver : public Component {
 public:
  Driver(std::string name, Sequence<Item>& sequence)
      : Component(std::move(name)), sequence_(sequence) {}

  void drive(std::uint64_t cycle) override {
    if (!pending_ && !exhausted_) {
      pending_ = sequence_.next();
      exhausted_ = !pending_;
    }
    if (pending_ && accept(*pending_, cycle)) pending_.reset();
  }
  bool busy() const override { return !exhausted_ || pending_.has_value(); }

 protected:
  // Called each cycle with the next item until it returns true (the item is taken).
  virtual bool accept(const Item& item, std::uint64_t cycle) = 0;

 private:
  Sequence<Item>& sequence_;
  std::optional<Item> pending_;
  bool exhausted_ = false;
};

}  // namespace mppi::uvm
