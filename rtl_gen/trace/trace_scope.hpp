// Where traced operations put their nodes, and how nodes are named, without the traced code
// knowing: a thread-local current graph set by TraceScope, and NameScope for the name path.
#pragma once

#include <string_view>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

// The graph under construction on this thread, or nullptr. Needed where a traced value is made
// from nothing (num<Sym>(v, fmt), word<Sym>(v)); operations on Syms use their operands' graph.
Graph* current_graph();
Graph& require_current_graph(const char* who);  // std::logic_error when there is none

// Makes `g` the current graph for its lifetime (nests: the previous one is restored).
class TraceScope {
 public:
  explicit TraceScope(Graph& g);
  ~TraceScope();
  TraceScope(const TraceScope&) = delete;
  TraceScope& operator=(const TraceScope&) = delete;

 private:
  Graph* previous_;
};

// Nodes created during its lifetime are named "<outer scopes>.<scope>.<label>".
class NameScope {
 public:
  NameScope(Graph& g, std::string_view scope);
  explicit NameScope(std::string_view scope);  // in the current graph
  ~NameScope();
  NameScope(const NameScope&) = delete;
  NameScope& operator=(const NameScope&) = delete;

 private:
  Graph* graph_;
};

}  // namespace mppi::rtl
