#include "apps/testbench/golden_check.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace mppi::tb {

namespace {

// The golden value in the field's format, for the report's hex column.
std::uint64_t raw_of(double v, const uvm::FieldFormat& f) {
  return static_cast<std::uint64_t>(static_cast<int64_t>(std::llround(std::ldexp(v, f.frac_bits))));
}

std::string note(double golden, double rtl, double tol, std::uint64_t golden_raw, std::uint64_t rtl_raw,
                 const uvm::FieldFormat& f) {
  char s[256];
  std::snprintf(s, sizeof s, "golden %s (%.9g), rtl %s (%.9g): |difference| %.3g exceeds the tolerance %.3g",
                uvm::to_hex(golden_raw, f.width).c_str(), golden, uvm::to_hex(rtl_raw, f.width).c_str(), rtl,
                std::fabs(rtl - golden), tol);
  return s;
}

}  // namespace

bool golden_applies(const AccelTransaction& expected) { return expected.golden && expected.csim_saturations == 0; }

std::optional<uvm::Mismatch> GoldenCheck::operator()(const AccelTransaction& expected, const AccelTransaction& actual) const {
  if (!golden_applies(expected)) return std::nullopt;
  const StepOutput& g = *expected.golden;
  const StepOutput r = actual.output_value();
  const auto fields = actual.fields();  // u_out, u0_steer, u0_accel, j_min, ...
  auto mismatch = [&](std::size_t field, std::size_t index, double gv, double rv, double tol) {
    const uvm::Field& f = fields[field];
    const std::uint64_t g = raw_of(gv, f.format), a = f.words[field == 0 ? index : 0];
    return uvm::Mismatch{f.name, index, g, a, f.format, note(gv, rv, tol, g, a, f.format)};
  };
  for (int t = 0; t < g.u_next.rows(); ++t)
    for (int i = 0; i < 2; ++i)
      if (!(std::fabs(r.u_next(t, i) - g.u_next(t, i)) <= tol_.du[i]))
        return mismatch(0, static_cast<std::size_t>(2 * t + i), g.u_next(t, i), r.u_next(t, i), tol_.du[i]);
  for (int i = 0; i < 2; ++i)
    if (!(std::fabs(r.u0(i) - g.u0(i)) <= tol_.du[i])) return mismatch(1 + i, 0, g.u0(i), r.u0(i), tol_.du[i]);
  if (!(std::fabs(r.j_min - g.j_min) <= tol_.j(g.j_min))) return mismatch(3, 0, g.j_min, r.j_min, tol_.j(g.j_min));
  return std::nullopt;
}

}  // namespace mppi::tb
