// Internals of the mutant generator (mutation.hpp): the site collector and the helpers shared by
// the site finders of the datapath modules (mutation_datapath.cpp, on their syntax trees) and of
// the top level (mutation_top.cpp, still on its text).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mutation/mutation.hpp"
#include "rtl_gen/codegen/vast.hpp"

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
std::vector<int> flip_window(const vast::Expr& literal);  // the same for a tree's literal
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
  // Item `item` of the file's tree replaced by `mutated`, which must print as the same lines but
  // one (std::logic_error otherwise): the site is that line.
  void add_item(std::size_t item, const vast::Item& mutated, MutationKind k, int stage, const std::string& target,
                const std::string& what) {
    const std::vector<std::string> before = vast::print_item(f_.tree->items.at(item), 2), after = vast::print_item(mutated, 2);
    std::size_t changed = before.size();
    for (std::size_t j = 0; j < before.size() && j < after.size(); ++j)
      if (before[j] != after[j]) {
        if (changed != before.size()) throw std::logic_error("mutation: a site changes two lines of " + f_.name);
        changed = j;
      }
    if (before.size() != after.size()) throw std::logic_error("mutation: a site changes the line count of " + f_.name);
    if (changed == before.size()) return;
    add(f_.item_lines.at(item) + changed, k, stage, target, what, after[changed]);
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
