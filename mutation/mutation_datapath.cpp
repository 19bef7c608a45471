// Mutant sites of a datapath module, from its per-node lines `wire ... = expr;  // stage S, op,
// format` (verilog_emitter.hpp): operators, constants, saturations and clamps, register reads
// one stage off, the valid pipeline.
#include <cctype>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include "mutation/mutation_text.hpp"

namespace mppi::rtl::mutation_detail {

namespace {

struct NodeLine {
  std::size_t index = 0;
  std::string name, op;
  int stage = 0;
  std::size_t rhs = 0, rhs_len = 0;  // the expression between " = " and ";  // stage"
  std::string_view expr(const std::string& line) const { return std::string_view(line).substr(rhs, rhs_len); }
};

std::optional<NodeLine> parse_node(const std::string& line, std::size_t index) {
  const std::string t = trim(line);
  if (!starts_with(t, "wire ")) return std::nullopt;
  const auto eq = line.find(" = ");
  const auto mark = line.find(";  // stage ", eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || mark == std::string::npos) return std::nullopt;
  NodeLine n;
  n.index = index;
  n.name = ident_before(line, eq);
  n.rhs = eq + 3;
  n.rhs_len = mark - n.rhs;
  std::size_t p = mark + 12;
  n.stage = std::atoi(line.c_str() + p);
  p = line.find(", ", p);
  if (p == std::string::npos) return std::nullopt;
  const auto e = line.find(',', p + 2);
  n.op = line.substr(p + 2, e == std::string::npos ? std::string::npos : e - p - 2);
  return n;
}

std::set<std::string> declared_names(const VerilogDesign::File& f) {
  std::set<std::string> r;
  for (const auto& line : f.lines) {
    const std::string t = trim(line);
    if (!starts_with(t, "wire ") && !starts_with(t, "reg ")) continue;
    const auto e = t.find_first_of("=;");
    if (e != std::string::npos) r.insert(ident_before(t, e));
  }
  return r;
}

int datapath_stage(const std::string& file) {
  static const std::map<std::string, int> stages = {
      {"seed.v", 1}, {"noise.v", 1}, {"rollout.v", 2}, {"weight.v", 3}, {"tail.v", 4}};
  const auto it = stages.find(file);
  return it == stages.end() ? 0 : it->second;
}

// "<name>_d<k>" -> (name, k), or k = 0 for a plain name.
std::pair<std::string, int> split_delay(const std::string& id) {
  const auto p = id.rfind("_d");
  if (p == std::string::npos || p + 2 >= id.size() ||
      id.find_first_not_of("0123456789", p + 2) != std::string::npos)
    return {id, 0};
  return {id.substr(0, p), std::stoi(id.substr(p + 2))};
}
std::string delayed(const std::string& base, int k) { return k == 0 ? base : base + "_d" + std::to_string(k); }

}  // namespace

void datapath_sites(Sites& sites) {
  const VerilogDesign::File& f = sites.file();
  const int stage = datapath_stage(f.name);
  const std::set<std::string> names = declared_names(f);
  std::map<std::string, NodeLine> nodes;
  for (std::size_t i = 0; i < f.lines.size(); ++i)
    if (auto n = parse_node(f.lines[i], i)) nodes[n->name] = *n;
  const auto is_const = [&](const std::string& id) {
    const auto it = nodes.find(id);
    return it != nodes.end() && it->second.op == "const";
  };

  for (const auto& entry : nodes) {
    const NodeLine& n = entry.second;
    const std::string& name = n.name;
    const std::string& line = f.lines[n.index];
    const std::string_view x = n.expr(line);
    const std::string at = " in " + name + " (stage " + std::to_string(n.stage) + ")";
    const auto swap = [&](std::string_view from, std::string_view to, const std::string& what) {
      const auto p = find_all(x, from);
      if (p.size() == 1)
        sites.add(n.index, MutationKind::kOperator, stage, name, what + at, spliced(line, n.rhs + p[0], from.size(), to));
    };
    if (n.op == "add") swap(" + ", " - ", "add -> sub");
    if (n.op == "sub") swap(" - ", " + ", "sub -> add");
    if (n.op == "lt") swap(" < ", " > ", "a < b -> a > b");
    if (n.op == "le") swap(" <= ", " >= ", "a <= b -> a >= b");
    if (n.op == "min") swap(" < ", " > ", "min -> max (compare reversed)");
    if (n.op == "max") swap(" < ", " > ", "max -> min (compare reversed)");

    if (n.op == "const") {
      const auto l = literal_at(x, 0);
      if (l && l->len == x.size())
        for (const int b : flip_window(*l)) {
          Literal m = *l;
          m.bits[b] = !m.bits[b];
          sites.add(n.index, MutationKind::kConstant, stage, name + ":bit" + std::to_string(b),
                    "constant " + std::string(x) + " -> " + render(m) + " (bit " + std::to_string(b) + " flipped)" + at,
                    spliced(line, n.rhs, x.size(), render(m)));
        }
      continue;
    }
    if (n.op == "input") continue;

    // Saturation: keep only the plain truncation, the last arm of the emitted compare-select.
    if (n.op == "resize" && starts_with(x, "(") && x.find(" ? ") != std::string_view::npos) {
      const auto p = x.rfind(" : ");
      if (p != std::string_view::npos && x.find('?', p) == std::string_view::npos)
        sites.add(n.index, MutationKind::kSaturation, stage, name, "saturation removed (plain truncation)" + at,
                  spliced(line, n.rhs, x.size(), x.substr(p + 3)));
    }
    // Clamps: min/max against a constant, and the lower clamp select(v < c, c, ...).
    if (n.op == "min" || n.op == "max" || n.op == "select") {
      const auto q = x.find(" ? "), c = x.find(" : ");
      if (q != std::string_view::npos && c != std::string_view::npos && c > q) {
        const std::string a = trim(x.substr(q + 3, c - q - 3)), b = trim(x.substr(c + 3));
        std::string cond = trim(x.substr(0, q));
        if (starts_with(cond, "(")) cond = cond.substr(1, cond.size() - 2);
        bool clamp = false;
        if (n.op != "select") {
          clamp = is_const(a) || is_const(b);
        } else if (is_const(a) && nodes.count(cond)) {
          const NodeLine& cn = nodes.at(cond);
          clamp = (cn.op == "lt" || cn.op == "le") && has_word(cn.expr(f.lines[cn.index]), a);
        }
        if (clamp) {
          const std::string keep = is_const(a) ? b : a;
          sites.add(n.index, MutationKind::kSaturation, stage, name + ":clamp",
                    "clamp removed (" + n.op + " against a constant -> " + keep + ")" + at,
                    spliced(line, n.rhs, x.size(), keep));
        }
      }
    }

    // Pipeline: one operand read a register stage earlier or later than scheduled, at every
    // place the node reads it (a node reads one register, not one per use).
    std::map<std::string, std::vector<std::size_t>> uses;  // operand -> positions in the expression
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!ident_char(x[i]) || (i > 0 && (ident_char(x[i - 1]) || x[i - 1] == '\''))) continue;
      std::size_t e = i;
      while (e < x.size() && ident_char(x[e])) ++e;
      const std::string id(x.substr(i, e - i));
      if (names.count(id) && !std::isdigit(static_cast<unsigned char>(id[0]))) uses[id].push_back(i);
      i = e - 1;
    }
    for (const auto& [id, pos] : uses) {
      const auto [base, k] = split_delay(id);
      const auto reread = [&, &id = id, &pos = pos](const std::string& other) {
        std::string m = line;
        for (auto p = pos.rbegin(); p != pos.rend(); ++p) m = spliced(m, n.rhs + *p, id.size(), other);
        return m;
      };
      if (k > 0 && names.count(delayed(base, k - 1)))
        sites.add(n.index, MutationKind::kPipeline, stage, name + ":" + id + ":early",
                  "operand " + id + " read one stage early (" + delayed(base, k - 1) + ", register dropped)" + at,
                  reread(delayed(base, k - 1)));
      if (names.count(delayed(base, k + 1)))
        sites.add(n.index, MutationKind::kPipeline, stage, name + ":" + id + ":late",
                  "operand " + id + " read one stage late (" + delayed(base, k + 1) + ", register duplicated)" + at,
                  reread(delayed(base, k + 1)));
    }
  }

  // The valid pipeline: out_valid stuck, or one cycle ahead of its data.
  for (std::size_t i = 0; i < f.lines.size(); ++i) {
    const std::string& line = f.lines[i];
    const std::string t = trim(line);
    if (!starts_with(t, "assign out_valid = valid_d[")) continue;
    const auto p = line.find("valid_d[");
    const auto e = line.find(']', p);
    const int L = std::stoi(line.substr(p + 8, e - p - 8));
    for (const char* v : {"1'b0", "1'b1"})
      sites.add(i, MutationKind::kValid, stage, std::string("out_valid=") + v,
                "out_valid stuck at " + std::string(v).substr(3) + " (" + f.name + ")",
                spliced(line, p, e + 1 - p, v));
    if (L > 1)
      sites.add(i, MutationKind::kPipeline, stage, "out_valid:ahead",
                "out_valid one cycle ahead of the data (valid_d[" + std::to_string(L - 1) + "], " + f.name + ")",
                spliced(line, p, e + 1 - p, "valid_d[" + std::to_string(L - 1) + "]"));
  }
  // Delay lines: one register taken out of a value's chain (every later tap shifts).
  for (std::size_t i = 0; i < f.lines.size(); ++i) {
    const std::string& line = f.lines[i];
    const auto a = line.find(" <= ");
    if (a == std::string::npos || !ends_with(line, ";")) continue;
    const std::string lhs = trim(line.substr(0, a)), rhs = trim(line.substr(a + 4, line.size() - a - 5));
    const auto [base, k] = split_delay(lhs);
    if (k < 2 || rhs != delayed(base, k - 1)) continue;
    sites.add(i, MutationKind::kPipeline, stage, lhs + ":dropped",
              "register " + rhs + " dropped from the delay line of " + base + " (" + lhs + " <= " + delayed(base, k - 2) + ")",
              spliced(line, a + 4, rhs.size(), delayed(base, k - 2)));
  }
}

}  // namespace mppi::rtl::mutation_detail
