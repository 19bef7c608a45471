#include "uvm_lite/test.hpp"

#include <exception>

namespace mppi::uvm {

int Test::run() {
  try {
    build();
    env().reset_phase(reset_cycles);
    env().run_phase(max_cycles);
    env().check_phase();
    check();
  } catch (const FatalError&) {
    // Already counted and printed by the report server.
  } catch (const std::exception& e) {
    try {
      reports_.fatal(name_, std::string("exception: ") + e.what());
    } catch (const FatalError&) {
    }
  }
  try {
    report();
  } catch (const std::exception& e) {
    reports_.error(name_, std::string("report phase: ") + e.what());
  }
  reports_.info(name_, reports_.summary());
  return reports_.exit_status();
}

}  // namespace mppi::uvm
