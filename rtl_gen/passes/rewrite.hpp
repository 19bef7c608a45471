// How every pass transforms a graph: by rebuilding it node by node, so that a node replaced by
// several new ones still sees its operands first and the ids stay a topological order.
#pragma once

#include <vector>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

class Rewriter {
 public:
  explicit Rewriter(const Graph& from) : from_(&from), map_(from.size(), -1) {}

  const Graph& from() const { return *from_; }
  Graph& to() { return to_; }
  // The new node standing for an old one (already visited).
  int mapped(int old_id) const;
  std::vector<int> mapped_operands(const Node& n) const;
  // A copy of old node n (op, attributes, name) on the mapped operands; maps n to it.
  int copy(const Node& n);
  void map(int old_id, int new_id);
  Graph finish() { return std::move(to_); }

 private:
  const Graph* from_;
  Graph to_;
  std::vector<int> map_;
};

// The users of every node, by id.
std::vector<std::vector<int>> user_lists(const Graph& g);

// Users that depend on the value alone, not on the operand's format (resize, lt, le): a node
// only they read may be rebuilt in a wider exact format.
bool value_only_users(const Graph& g, const std::vector<int>& users);

}  // namespace mppi::rtl
