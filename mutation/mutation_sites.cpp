// Helpers of the mutant generator's site finders (mutation_sites.hpp).
#include "mutation/mutation_sites.hpp"

#include <algorithm>

#include "common/text.hpp"

namespace mppi::rtl::mutation_detail {

std::string trim(std::string_view s) { return std::string(mppi::trim(s)); }

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends_with(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

std::vector<int> flip_window(const vast::Expr& e) {
  const auto bit = [&](int b) { return ((e.value >> b) & 1) != 0; };
  const bool negative = e.is_signed && bit(e.width - 1);
  int m = 0;
  for (int b = e.width - 1; b >= 0; --b)
    if (bit(b) != negative) {
      m = b;
      break;
    }
  std::vector<int> r;
  for (int b = std::max(0, m - 7); b <= std::min(e.width - 1, m + 1); ++b) r.push_back(b);
  return r;
}

}  // namespace mppi::rtl::mutation_detail
