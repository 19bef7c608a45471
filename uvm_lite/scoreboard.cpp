#include "uvm_lite/scoreboard.hpp"

#include <sstream>

namespace mppi::uvm {
namespace {

__int128 as_integer(std::uint64_t masked, const FieldFormat& f) {
  if (f.is_signed && f.width == 64) return static_cast<std::int64_t>(masked);
  if (f.is_signed && f.width > 0 && f.width < 64 && ((masked >> (f.width - 1)) & 1))
    return static_cast<__int128>(masked) - (static_cast<__int128>(1) << f.width);
  return masked;
}

}  // namespace

std::string describe(const MismatchReport& r) {
  const Mismatch& m = r.mismatch;
  std::ostringstream s;
  s << "transaction " << r.txn << " cycle " << r.cycle << ": field '" << m.field << "' index "
    << m.index;
  if (!m.note.empty()) {
    s << ": " << m.note;
  } else {
    s << ": expected " << to_hex(m.expected, m.format.width) << " ("
      << to_real(m.expected, m.format) << ") actual " << to_hex(m.actual, m.format.width) << " ("
      << to_real(m.actual, m.format) << ")";
  }
  return s.str();
}

std::optional<Mismatch> compare_fields(const std::vector<Field>& expected,
                                       const std::vector<Field>& actual,
                                       std::uint64_t tolerance) {
  if (expected.size() != actual.size())
    return Mismatch{"", 0, 0, 0, {}, "field count expected " + std::to_string(expected.size()) +
                                         " actual " + std::to_string(actual.size())};
  for (std::size_t f = 0; f < expected.size(); ++f) {
    const Field& e = expected[f];
    const Field& a = actual[f];
    const std::size_t n = std::min(e.words.size(), a.words.size());
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t x = mask_to(e.words[i], e.format.width);
      const std::uint64_t y = mask_to(a.words[i], e.format.width);
      // Compare as numbers, so a tolerance spans the sign boundary.
      const __int128 diff = as_integer(x, e.format) - as_integer(y, e.format);
      if (diff > tolerance || -diff > tolerance) return Mismatch{e.name, i, x, y, e.format, ""};
    }
    if (e.words.size() != a.words.size())
      return Mismatch{e.name, n, 0, 0, e.format,
                      "length expected " + std::to_string(e.words.size()) + " actual " +
                          std::to_string(a.words.size())};
  }
  return std::nullopt;
}

}  // namespace mppi::uvm
