#include "uvm_lite/sequence_item.hpp"

#include <cmath>
#include <cstdio>

namespace mppi::uvm {

std::uint64_t mask_to(std::uint64_t raw, unsigned width) {
  return width >= 64 ? raw : raw & ((std::uint64_t{1} << width) - 1);
}

std::string to_hex(std::uint64_t raw, unsigned width) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%0*llx", static_cast<int>((width + 3) / 4),
                static_cast<unsigned long long>(mask_to(raw, width)));
  return buf;
}

double to_real(std::uint64_t raw, const FieldFormat& f) {
  const std::uint64_t m = mask_to(raw, f.width);
  double v = static_cast<double>(m);
  if (f.is_signed && f.width > 0 && f.width <= 64 && ((m >> (f.width - 1)) & 1))
    v = f.width == 64 ? static_cast<double>(static_cast<std::int64_t>(m))
                      : v - std::ldexp(1.0, static_cast<int>(f.width));
  return std::ldexp(v, -f.frac_bits);
}

}  // namespace mppi::uvm
