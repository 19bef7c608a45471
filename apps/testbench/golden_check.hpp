// GoldenCheck: the RTL's outputs against the recorded golden (Eigen, double) outputs of the
// same step, within the documented kernel tolerance (apps/csim_accuracy.hpp, kernel_tolerance:
// per control on u_next and u0, Cauchy-Schwarz bound on Jmin). The scoreboard's comparator for
// the second check; the first is bit-exact against the C simulation.
#pragma once

#include <optional>

#include "apps/csim/csim_accuracy.hpp"
#include "apps/testbench/accel_transaction.hpp"
#include "uvm_lite/scoreboard.hpp"

namespace mppi::tb {

// Whether the golden check applies to an expected item (see operator() below).
bool golden_applies(const AccelTransaction& expected);

class GoldenCheck {
 public:
  explicit GoldenCheck(const hls::KernelParams& kp) : tol_(kernel_tolerance(kp)) {}
  // `expected` carries the golden outputs; nullopt when within tolerance, or when the check does
  // not apply: no golden outputs, or a saturating transaction (the tolerance is derived for
  // values inside their formats; golden has no formats).
  std::optional<uvm::Mismatch> operator()(const AccelTransaction& expected, const AccelTransaction& actual) const;
  const Tolerance& tolerance() const { return tol_; }

 private:
  Tolerance tol_;
};

}  // namespace mppi::tb
