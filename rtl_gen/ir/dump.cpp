#include "rtl_gen/ir/dump.hpp"

#include <cstdio>

namespace mppi::rtl {
namespace {

std::string attributes(const Node& n) {
  std::string s;
  for (std::size_t i = 0; i < n.operands.size(); ++i) s += (i ? " %" : "%") + std::to_string(n.operands[i]);
  auto add = [&s](const std::string& a) { s += (s.empty() ? "" : " ") + a; };
  switch (n.op) {
    case Op::kInput:
    case Op::kOutput: add("'" + n.port + "'"); break;
    case Op::kConst: add(raw_string(n.value)); break;
    case Op::kResize:
      add(n.round == Round::kTrunc ? "trunc" : "halfup");
      add(n.overflow == Overflow::kWrap ? "wrap" : "sat");
      break;
    case Op::kScalePow2: add("2^" + std::to_string(n.amount)); break;
    case Op::kShl:
    case Op::kShr: add(std::to_string(n.amount)); break;
    default: break;
  }
  return s;
}

}  // namespace

std::string dump_node(const Graph& g, int id) {
  const Node& n = g.node(id);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%5d  %-10s %-26s %-9s ", n.id, to_string(n.op), attributes(n).c_str(),
                n.fmt.str().c_str());
  std::string line = buf;
  line += n.name;
  line += "  stage " + std::to_string(n.stage);
  if (n.delay_ns != 0.0) {
    std::snprintf(buf, sizeof buf, " delay %.3f ns", n.delay_ns);
    line += buf;
  }
  return line;
}

std::string dump(const Graph& g) {
  std::string s = "# " + std::to_string(g.size()) + " nodes, " + std::to_string(g.inputs().size()) + " inputs, " +
                  std::to_string(g.outputs().size()) + " outputs\n";
  for (const Node& n : g.nodes()) s += dump_node(g, n.id) + "\n";
  return s;
}

}  // namespace mppi::rtl
