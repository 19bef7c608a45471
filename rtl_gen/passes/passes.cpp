// The default pass pipeline and the statistics' text form.
#include "rtl_gen/passes/passes.hpp"

#include <functional>

namespace mppi::rtl {

std::string to_string(const PassStats& s) {
  return s.pass + ": " + std::to_string(s.before) + " -> " + std::to_string(s.after) + " nodes, " +
         std::to_string(s.rewrites) + " rewrites";
}

std::vector<PassStats> run_default_pipeline(Graph& g, const PipelineOptions& opt) {
  const std::vector<std::function<PassStats(Graph&)>> passes = {
      fold_constants,
      simplify,
      apply_value_ranges,
      eliminate_common_subexpressions,
      [&opt](Graph& h) { return reduce_constant_multiplies(h, opt.strength); },
      eliminate_dead_nodes,
  };
  std::vector<PassStats> all;
  for (int round = 0; round < opt.max_rounds; ++round) {
    std::size_t rewrites = 0;
    for (const auto& pass : passes) {
      all.push_back(pass(g));
      rewrites += all.back().rewrites;
      if (opt.verify) g.verify();
    }
    if (rewrites == 0) break;
  }
  return all;
}

}  // namespace mppi::rtl
