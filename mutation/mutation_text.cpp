// Text helpers of the mutant generator: identifiers, brackets, sized literals (mutation_text.hpp).
#include "common/text.hpp"
#include "mutation/mutation_text.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace mppi::rtl::mutation_detail {

std::string hash8(std::string_view s) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", h);
  return buf;
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string trim(std::string_view s) { return std::string(mppi::trim(s)); }

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends_with(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

std::vector<std::size_t> find_all(std::string_view s, std::string_view pat) {
  std::vector<std::size_t> r;
  for (auto p = s.find(pat); p != std::string_view::npos; p = s.find(pat, p + 1)) r.push_back(p);
  return r;
}

std::vector<std::size_t> find_word(std::string_view s, std::string_view id) {
  std::vector<std::size_t> r;
  for (const auto p : find_all(s, id)) {
    const bool left = p == 0 || !ident_char(s[p - 1]);
    const bool right = p + id.size() >= s.size() || !ident_char(s[p + id.size()]);
    if (left && right) r.push_back(p);
  }
  return r;
}
bool has_word(std::string_view s, std::string_view id) { return !find_word(s, id).empty(); }

std::string spliced(std::string_view s, std::size_t pos, std::size_t len, std::string_view with) {
  std::string r(s.substr(0, pos));
  r += with;
  r += s.substr(pos + len);
  return r;
}

std::string ident_before(std::string_view s, std::size_t end) {
  while (end > 0 && s[end - 1] == ' ') --end;
  std::size_t b = end;
  while (b > 0 && ident_char(s[b - 1])) --b;
  return std::string(s.substr(b, end - b));
}

std::size_t matching(std::string_view s, std::size_t open) {
  const char o = s[open], c = o == '(' ? ')' : o == '[' ? ']' : '}';
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == o) ++depth;
    if (s[i] == c && --depth == 0) return i;
  }
  return std::string_view::npos;
}

std::uint64_t Literal::value() const {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bits.size() && i < 64; ++i) v |= std::uint64_t{bits[i]} << i;
  return v;
}

std::optional<Literal> literal_at(std::string_view s, std::size_t pos) {
  std::size_t i = pos;
  if (pos > 0 && (ident_char(s[pos - 1]) || s[pos - 1] == '\'')) return std::nullopt;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  if (i == pos || i >= s.size() || s[i] != '\'') return std::nullopt;
  Literal l;
  l.pos = pos;
  l.width = std::stoi(std::string(s.substr(pos, i - pos)));
  ++i;
  if (i < s.size() && s[i] == 's') l.is_signed = true, ++i;
  if (i >= s.size() || (s[i] != 'h' && s[i] != 'd')) return std::nullopt;
  l.base = s[i++];
  const std::size_t d = i;
  while (i < s.size() && std::isxdigit(static_cast<unsigned char>(s[i]))) ++i;
  if (i == d || l.width <= 0 || l.width > 128) return std::nullopt;
  const std::string digits(s.substr(d, i - d));
  l.len = i - pos;
  l.bits.assign(static_cast<std::size_t>(l.width), false);
  if (l.base == 'h') {
    for (std::size_t k = 0; k < digits.size(); ++k) {
      const int v = std::stoi(digits.substr(digits.size() - 1 - k, 1), nullptr, 16);
      for (int b = 0; b < 4; ++b)
        if (4 * k + b < l.bits.size()) l.bits[4 * k + b] = (v >> b) & 1;
    }
  } else {
    if (l.width > 64 || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    const std::uint64_t v = std::stoull(digits);
    for (int b = 0; b < l.width; ++b) l.bits[b] = (v >> b) & 1;
  }
  return l;
}

std::vector<Literal> literals_in(std::string_view s) {
  std::vector<Literal> r;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (auto l = literal_at(s, i)) {
      r.push_back(*l);
      i += l->len - 1;
    }
  return r;
}

std::string render(const Literal& l) {
  std::string r = std::to_string(l.width) + "'" + (l.is_signed ? "s" : "") + l.base;
  if (l.base == 'd') return r + std::to_string(l.value());
  std::string hex;
  for (std::size_t k = 0; 4 * k < l.bits.size(); ++k) {
    int v = 0;
    for (int b = 0; b < 4; ++b)
      if (4 * k + b < l.bits.size() && l.bits[4 * k + b]) v |= 1 << b;
    hex.insert(hex.begin(), "0123456789abcdef"[v]);
  }
  const auto nz = hex.find_first_not_of('0');
  return r + (nz == std::string::npos ? "0" : hex.substr(nz));
}

std::vector<int> flip_window(const Literal& l) {
  const bool negative = l.is_signed && l.bits.back();
  int m = 0;
  for (int b = l.width - 1; b >= 0; --b)
    if (l.bits[b] != negative) {
      m = b;
      break;
    }
  std::vector<int> r;
  for (int b = std::max(0, m - 7); b <= std::min(l.width - 1, m + 1); ++b) r.push_back(b);
  return r;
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

Literal with_value(Literal l, std::uint64_t v) {
  for (int b = 0; b < l.width; ++b) l.bits[b] = b < 64 && ((v >> b) & 1);
  return l;
}


}  // namespace mppi::rtl::mutation_detail
