#include "rtl_gen/trace/trace_scope.hpp"

#include <stdexcept>
#include <string>

namespace mppi::rtl {
namespace {
thread_local Graph* t_graph = nullptr;
}  // namespace

Graph* current_graph() { return t_graph; }

Graph& require_current_graph(const char* who) {
  if (t_graph == nullptr) throw std::logic_error(std::string(who) + ": no graph is being traced (use a TraceScope)");
  return *t_graph;
}

TraceScope::TraceScope(Graph& g) : previous_(t_graph) { t_graph = &g; }
TraceScope::~TraceScope() { t_graph = previous_; }

NameScope::NameScope(Graph& g, std::string_view scope) : graph_(&g) { graph_->push_scope(scope); }
NameScope::NameScope(std::string_view scope) : NameScope(require_current_graph("NameScope"), scope) {}
NameScope::~NameScope() { graph_->pop_scope(); }

}  // namespace mppi::rtl
