#include "uvm_lite/environment.hpp"

#include <string>

namespace mppi::uvm {

void Environment::reset_phase(unsigned cycles) {
  for (auto* c : components_) c->reset();
  clock_.reset(cycles);
  reports_.set_cycle(clock_.cycle());
}

void Environment::run_phase(std::uint64_t max_cycles) {
  if (!run_cycles(max_cycles)) {
    std::string busy;
    for (auto* c : components_)
      if (c->busy()) busy += (busy.empty() ? "" : ", ") + c->name();
    reports_.fatal("environment", "run phase still busy after " + std::to_string(max_cycles) + " cycles: " + busy);
  }
}

bool Environment::run_cycles(std::uint64_t cycles) {
  const std::uint64_t begin = clock_.cycle();
  for (;;) {
    const std::uint64_t t = clock_.cycle();
    reports_.set_cycle(t);
    if (!sampled_ || *sampled_ != t) {  // a run continued after run_cycles() stopped: cycle t is sampled
      for (auto* c : components_) c->sample(t);
      sampled_ = t;
    }
    bool busy = false;
    for (auto* c : components_) busy = busy || c->busy();
    if (!busy) return true;
    if (t - begin >= cycles) return false;
    clock_.posedge();
    reports_.set_cycle(t + 1);
    for (auto* c : components_) c->drive(t + 1);
    clock_.settle();
  }
}

void Environment::check_phase() {
  for (auto* c : components_) c->check();
}

}  // namespace mppi::uvm
