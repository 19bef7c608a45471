#include "rtl_gen/passes/rewrite.hpp"

#include <stdexcept>
#include <string>

namespace mppi::rtl {

int Rewriter::mapped(int old_id) const {
  const int id = map_.at(static_cast<std::size_t>(old_id));
  if (id < 0) throw std::logic_error("Rewriter: node " + std::to_string(old_id) + " not visited yet");
  return id;
}

std::vector<int> Rewriter::mapped_operands(const Node& n) const {
  std::vector<int> ops;
  ops.reserve(n.operands.size());
  for (int o : n.operands) ops.push_back(mapped(o));
  return ops;
}

int Rewriter::copy(const Node& n) {
  const int id = to_.clone(n, mapped_operands(n));
  map(n.id, id);
  return id;
}

void Rewriter::map(int old_id, int new_id) { map_.at(static_cast<std::size_t>(old_id)) = new_id; }

std::vector<std::vector<int>> user_lists(const Graph& g) {
  std::vector<std::vector<int>> users(g.size());
  for (const Node& n : g.nodes())
    for (int o : n.operands) users[static_cast<std::size_t>(o)].push_back(n.id);
  return users;
}

bool value_only_users(const Graph& g, const std::vector<int>& users) {
  for (int u : users) {
    const Op op = g.node(u).op;
    if (op != Op::kResize && op != Op::kLt && op != Op::kLe) return false;
  }
  return !users.empty();
}

}  // namespace mppi::rtl
