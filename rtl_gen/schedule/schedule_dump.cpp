// The schedule as text: per stage, its nodes with their delays and finish times.
#include <cstdio>

#include "rtl_gen/ir/dump.hpp"
#include "rtl_gen/schedule/schedule.hpp"

namespace mppi::rtl {

std::string dump_schedule(const Graph& g, const Schedule& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "# %zu nodes; clock %.3f ns; %d stages, latency %d cycles; critical path %.3f ns; "
                "pipeline registers %lld bits (+ %lld valid)\n",
                g.size(), s.period_ns, s.stages, s.latency, s.critical_ns, static_cast<long long>(s.register_bits),
                static_cast<long long>(s.valid_bits));
  std::string out = buf;
  for (int st = 0; st < s.stages; ++st) {
    double worst = 0.0;
    std::size_t count = 0;
    for (const Node& n : g.nodes()) {
      if (n.stage != st) continue;
      worst = std::max(worst, s.finish_ns[static_cast<std::size_t>(n.id)]);
      ++count;
    }
    std::snprintf(buf, sizeof buf, "## stage %d: %zu nodes, latest finish %.3f ns\n", st, count, worst);
    out += buf;
    for (const Node& n : g.nodes()) {
      if (n.stage != st) continue;
      const auto i = static_cast<std::size_t>(n.id);
      std::snprintf(buf, sizeof buf, "  finish %.3f ns", s.finish_ns[i]);
      out += dump_node(g, n.id) + buf;
      if (s.register_stages[i] > 0) out += ", registered " + std::to_string(s.register_stages[i]) + "x";
      out += "\n";
    }
  }
  return out;
}

}  // namespace mppi::rtl
