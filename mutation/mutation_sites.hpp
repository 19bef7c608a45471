// Internals of the mutant generator (mutation.hpp): the per-file site collector and the helpers
// the site finders of the datapath modules (mutation_datapath.cpp) and of the top level
// (mutation_top.cpp) share. Both work on the generator's syntax trees.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mutation/mutation.hpp"
#include "rtl_gen/codegen/vast.hpp"

namespace mppi::rtl::mutation_detail {

using vast::Expr;
using vast::ExprKind;
using vast::Item;
using vast::ItemKind;
using vast::RootContext;
using vast::Slot;
using vast::Stmt;
using vast::StmtKind;

std::string trim(std::string_view s);
bool starts_with(std::string_view s, std::string_view p);
bool ends_with(std::string_view s, std::string_view p);
// The bits of a sized literal worth flipping: the top eight significant bits and the one above
// (a flip far below the precision used is an equivalent mutant by construction; those tell
// nothing).
std::vector<int> flip_window(const vast::Expr& literal);
// The generator's simulation checks (rtl_gen accel_checks.cpp): observers, not design; no sites.
inline bool is_check(const vast::Item& it) { return it.mark.role == "check"; }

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

// What the top level's site finders read of its tree: declared widths, arrays, marked ports and
// registers, the FSM's states, who reads what, and each wire's definition.
struct TopScan {
  explicit TopScan(const vast::Module& m);
  std::map<std::string, int> width, high, readers;
  std::map<std::string, std::vector<int>> memory;  // arrays but the delay lines: dimensions
  std::map<std::string, vast::Mark> mark;          // of a register's or wire's declaration
  std::map<std::string, const vast::Expr*> definition;  // a wire's initialiser or continuous assign
  std::set<std::string> valid, address, inputs;
  std::vector<std::string> states;
  // m's value for key, 0 when it has none (a name nobody reads, a port without a range).
  static int get(const std::map<std::string, int>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? 0 : it->second;
  }
};

// Edits of the top level's items: one node of one root replaced, the signature made unique (`#n`
// on the n-th repeat), the site added to `sites`.
class TopEdits {
 public:
  explicit TopEdits(Sites& sites) : sites_(sites), m_(*sites.file().tree) {}
  void add(std::size_t item, const vast::RootContext& c, std::size_t node, vast::Expr with, MutationKind k,
           const std::string& target, const std::string& what);
  const vast::Module& module() const { return m_; }
  // The signal a root defines or feeds: a declared wire, an assigned signal, instance.port, or
  // "if" for a condition.
  static std::string owner(const vast::Item& it, const vast::RootContext& c);
  // The array or signal an indexed or sliced expression reads.
  static std::string base_name(const vast::Expr& e);

 private:
  Sites& sites_;
  const vast::Module& m_;
  std::map<std::string, int> seen_;
};

// The sites of a datapath module (one line per IR node) and of the top level mppi_accel.v: the
// structural kinds (mutation_top.cpp) and the protocol, reset, signedness and width kinds
// (mutation_top_control.cpp).
void datapath_sites(Sites& sites);
void top_sites(Sites& sites);
void top_control_sites(Sites& sites, const TopScan& scan);

}  // namespace mppi::rtl::mutation_detail
