// Monitor<Item>: turns pin activity into items and publishes them; scoreboards and coverage
// subscribe to `port`.
#pragma once

#include <string>
#include <utility>

#include "uvm_lite/component.hpp"

namespace mppi::uvm {

template <class Item>
class Monitor : public Component {
 public:
  explicit Monitor(std::string name) : Component(std::move(name)) {}
  AnalysisPort<Item> port;

 protected:
  void publish(const Item& item) { port.write(item); }
};

}  // namespace mppi::uvm
