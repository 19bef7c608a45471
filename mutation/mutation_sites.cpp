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

TopScan::TopScan(const vast::Module& m) {
  for (const auto& p : m.ports) {
    width[p.name] = p.range ? p.range->msb - p.range->lsb + 1 : 1;
    if (p.mark.role == "valid") valid.insert(p.name);
    if (p.mark.role == "address") address.insert(p.name);
    if (p.dir == vast::Direction::kInput) inputs.insert(p.name);
  }
  for (const Item& it : m.items) {
    if (it.kind == ItemKind::kLocalparam && it.mark.role == "fsm states")
      for (const auto& e : it.params) states.push_back(e.name);
    if (it.kind == ItemKind::kAssign && it.lhs.kind == ExprKind::kRef) definition[it.lhs.text] = &it.rhs;
    if (it.kind != ItemKind::kDecl) continue;
    for (const auto& d : it.decls) {
      width[d.name] = it.range ? it.range->msb - it.range->lsb + 1 : 1;
      high[d.name] = it.range ? it.range->msb : 0;
      mark[d.name] = it.mark;
      if (d.init) definition[d.name] = &*d.init;
      if (!d.dims.empty() && it.mark.role != "delay line") memory[d.name] = d.dims;
      if (it.mark.role == "valid") valid.insert(d.name);
    }
  }
  for (const Item& it : m.items) {
    if (is_check(it)) continue;  // a check reading a wire does not make it part of the design
    std::set<std::string> read;
    vast::for_each_root(it, [&](const Expr& r, const vast::RootContext&) {
      vast::for_each_node(r, [&](const Expr& e, std::size_t) {
        if (e.kind == ExprKind::kRef) read.insert(e.text);
      });
    });
    if (it.kind == ItemKind::kDecl)
      for (const auto& d : it.decls) read.erase(d.name);
    for (const auto& n : read) ++readers[n];
  }
}

void TopEdits::add(std::size_t i, const vast::RootContext& c, std::size_t node, Expr with, MutationKind k,
                   const std::string& target, const std::string& what) {
  Item m = m_.items[i];
  const Expr* root = nullptr;
  vast::for_each_root(m_.items[i], [&](const Expr& e, const vast::RootContext& rc) {
    if (rc.index == c.index) root = &e;
  });
  vast::replace_root(m, c.index, vast::replace_node(*root, node, std::move(with)));
  std::string sig = target;
  // Appended, not "#" + ...: GCC 12 warns falsely (-Wrestrict) on that.
  if (const int n = seen_[sig]++; n > 0) sig.append("#").append(std::to_string(n));
  sites_.add_item(i, m, k, c.stage ? c.stage : 2, sig, what + " (" + owner(m_.items[i], c) + ")");
}

std::string TopEdits::owner(const Item& it, const vast::RootContext& c) {
  switch (c.slot) {
    case Slot::kDeclInit: return c.decl->name;
    case Slot::kAssignLhs:
    case Slot::kAssignRhs: return vast::print(it.lhs);
    case Slot::kLhs:
    case Slot::kRhs: return base_name(c.stmts.back()->lhs);
    case Slot::kConnection: return it.name + "." + c.connection->port;
    case Slot::kIfCond: return "if";
    default: return "other";
  }
}

std::string TopEdits::base_name(const Expr& e) {
  const Expr* b = &e;
  while (!b->args.empty() && (b->kind == ExprKind::kIndex || b->kind == ExprKind::kSlice)) b = &b->args[0];
  return b->kind == ExprKind::kRef ? b->text : vast::print(e);
}

}  // namespace mppi::rtl::mutation_detail
