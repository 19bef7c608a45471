// Internals of the mutant generator (mutation.hpp): the text helpers shared by the site finders
// of the datapath modules (mutation_datapath.cpp) and of the top level (mutation_top.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mutation/mutation.hpp"

namespace mppi::rtl::mutation_detail {

std::string hash8(std::string_view s);  // FNV-1a, 8 hex digits
bool ident_char(char c);
std::string trim(std::string_view s);
bool starts_with(std::string_view s, std::string_view p);
bool ends_with(std::string_view s, std::string_view p);
std::vector<std::size_t> find_all(std::string_view s, std::string_view pat);
std::vector<std::size_t> find_word(std::string_view s, std::string_view id);  // whole identifiers
bool has_word(std::string_view s, std::string_view id);
std::string spliced(std::string_view s, std::size_t pos, std::size_t len, std::string_view with);
// The identifier ending just before position `end` (exclusive), skipping spaces.
std::string ident_before(std::string_view s, std::size_t end);
// Index of the bracket closing the one at `open` (same kind), or npos.
std::size_t matching(std::string_view s, std::size_t open);

// A sized literal W'[s](d|h)digits, as bits (LSB first).
struct Literal {
  std::size_t pos = 0, len = 0;
  int width = 0;
  bool is_signed = false;
  char base = 'h';
  std::vector<bool> bits;
  std::uint64_t value() const;
};
std::optional<Literal> literal_at(std::string_view s, std::size_t pos);
std::vector<Literal> literals_in(std::string_view s);
std::string render(const Literal& l);  // in its own base, width and signedness
// The bits worth flipping: the top eight significant bits and the one above (a flip far below
// the precision used is an equivalent mutant by construction; those tell nothing).
std::vector<int> flip_window(const Literal& l);
Literal with_value(Literal l, std::uint64_t v);

// Collects the sites of one file.
class Sites {
 public:
  Sites(const VerilogDesign::File& f, std::vector<MutationSite>& out) : f_(f), out_(out) {}
  void add(std::size_t index, MutationKind k, int stage, const std::string& target, const std::string& what,
           std::string mutated) {
    if (mutated == f_.lines[index]) return;
    MutationSite s;
    s.file = f_.name;
    s.line = index + 1;
    s.kind = k;
    s.stage = stage;
    s.signature = f_.name + ":" + std::string(kind_name(k)) + ":" + target;
    s.description = what;
    s.mutated = std::move(mutated);
    out_.push_back(std::move(s));
  }
  const VerilogDesign::File& file() const { return f_; }

 private:
  const VerilogDesign::File& f_;
  std::vector<MutationSite>& out_;
};

// The sites of a datapath module (one line per IR node) and of the top level mppi_accel.v.
void datapath_sites(Sites& sites);
void top_sites(Sites& sites);

}  // namespace mppi::rtl::mutation_detail
