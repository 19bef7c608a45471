// Mutant sites of a datapath module, found in its syntax tree (verilog_emitter.hpp): every IR
// node's wire is a declaration marked {"node", wire, op, stage} (a resize's rounded value
// {"rounded", <wire>_v}), every register copy a statement
// marked {"register", value, "", distance}, the valid output an assign marked {"valid"}. From
// them: operators, constants, saturations and clamps, register reads one stage off, registers
// dropped from a delay line, the valid pipeline. Each site is the node's item with one
// expression changed, printed (Sites::add_item).
#include <functional>
#include <map>
#include <set>
#include <string>

#include "mutation/mutation_sites.hpp"

namespace mppi::rtl::mutation_detail {

namespace {

int datapath_stage(const std::string& file) {
  static const std::map<std::string, int> stages = {
      {"seed.v", 1}, {"noise.v", 1}, {"rollout.v", 2}, {"weight.v", 3}, {"tail.v", 4}, {"tail_word.v", 4}};
  const auto it = stages.find(file);
  return it == stages.end() ? 0 : it->second;
}

// "<name>_d<k>" -> (name, k), or k = 0 for a plain name.
std::pair<std::string, int> split_delay(const std::string& id) {
  const auto p = id.rfind("_d");
  if (p == std::string::npos || p + 2 >= id.size() || id.find_first_not_of("0123456789", p + 2) != std::string::npos)
    return {id, 0};
  return {id.substr(0, p), std::stoi(id.substr(p + 2))};
}
std::string delayed(const std::string& base, int k) { return k == 0 ? base : base + "_d" + std::to_string(k); }

// Every node of e, pre-order.
void visit(const Expr& e, const std::function<void(const Expr&)>& f) {
  f(e);
  for (const Expr& a : e.args) visit(a, f);
}
// e with every node for which `match` holds replaced by change(node).
Expr rewritten(Expr e, const std::function<bool(const Expr&)>& match, const std::function<Expr(Expr)>& change) {
  if (match(e)) return change(std::move(e));
  for (Expr& a : e.args) a = rewritten(std::move(a), match, change);
  return e;
}
int count_binary(const Expr& e, const std::string& op) {
  int n = 0;
  visit(e, [&](const Expr& x) { n += x.kind == ExprKind::kBinary && x.text == op; });
  return n;
}
bool reads(const Expr& e, const std::string& name) {
  bool r = false;
  visit(e, [&](const Expr& x) { r = r || x.is_ref(name); });
  return r;
}

// Whether e reads node `name` or one of its register copies.
bool reads_node(const Expr& e, const std::string& name) {
  bool r = false;
  visit(e, [&](const Expr& x) { r = r || (x.kind == ExprKind::kRef && split_delay(x.text).first == name); });
  return r;
}

// A node's wire: its item and its expression (the declaration's initialiser).
struct NodeWire {
  std::size_t item = 0;
  std::string name, op;
  int stage = 0;
  const Expr* expr = nullptr;
};

class DatapathSites {
 public:
  explicit DatapathSites(Sites& sites) : sites_(sites), m_(*sites.file().tree), stage_(datapath_stage(sites.file().name)) {
    for (std::size_t i = 0; i < m_.items.size(); ++i) {
      const vast::Item& it = m_.items[i];
      if (it.kind != vast::ItemKind::kDecl) continue;
      for (const auto& d : it.decls) {
        names_.insert(d.name);
        if (it.is_signed) signed_.insert(d.name);
      }
      // A node's wire, or a saturating resize's rounded value (its own wire, read once).
      const bool rounded = it.mark.role == "rounded";
      if ((it.mark.role == "node" || rounded) && !it.decls.empty() && it.decls[0].init)
        nodes_[it.mark.target] = {i, it.mark.target, rounded ? "rounded value" : it.mark.op, it.mark.stage, &*it.decls[0].init};
    }
  }

  void all() {
    for (const auto& entry : nodes_) node(entry.second);
    for (std::size_t i = 0; i < m_.items.size(); ++i) {
      const vast::Item& it = m_.items[i];
      if (it.kind == vast::ItemKind::kAssign && it.mark.role == "valid") valid_output(i);
      if (it.kind == vast::ItemKind::kAlways) dropped_registers(i), valid_reset(i);
    }
  }

 private:
  bool is_const(const Expr& e) const {
    const auto it = e.kind == ExprKind::kRef ? nodes_.find(e.text) : nodes_.end();
    return it != nodes_.end() && it->second.op == "const";
  }
  // The node's item with its expression replaced.
  void add(const NodeWire& n, MutationKind k, const std::string& target, const std::string& what, Expr with) {
    vast::Item it = m_.items[n.item];
    it.decls[0].init = std::move(with);
    sites_.add_item(n.item, it, k, stage_, target, what);
  }

  void node(const NodeWire& n) {
    const Expr& x = *n.expr;
    const std::string at = " in " + n.name + " (stage " + std::to_string(n.stage) + ")";
    const auto swap = [&](const std::string& from, const std::string& to, const std::string& what) {
      if (count_binary(x, from) != 1) return;
      add(n, MutationKind::kOperator, n.name, what + at,
          rewritten(x, [&](const Expr& e) { return e.kind == ExprKind::kBinary && e.text == from; },
                    [&](Expr e) { e.text = to; return e; }));
    };
    if (n.op == "add") swap("+", "-", "add -> sub");
    if (n.op == "sub") swap("-", "+", "sub -> add");
    if (n.op == "lt") swap("<", ">", "a < b -> a > b");
    if (n.op == "le") swap("<=", ">=", "a <= b -> a >= b");
    if (n.op == "min") swap("<", ">", "min -> max (compare reversed)");
    if (n.op == "max") swap("<", ">", "max -> min (compare reversed)");
    if (n.op == "add_sub") add_sub(n, at);
    if (n.op == "const") return constant(n, at);
    if (n.op == "input") return;
    signedness(n, at);
    corner(n, at);
    saturation(n, at);
    clamp(n, at);
    pipeline(n, at);
  }

  // An adder-subtractor, a + (b ^ {k{~c}}) + {0, ~c}: fixed to one direction, or turned round
  // (the faults the select of a + b and a - b had as its adder's and subtractor's operators).
  void add_sub(const NodeWire& n, const std::string& at) {
    const auto not_cond = [](const Expr& e) { return e.kind == ExprKind::kUnary && e.text == "~"; };
    bool any = false;
    visit(*n.expr, [&](const Expr& e) { any = any || not_cond(e); });
    if (!any) return;  // b outside the bits computed: a + b and a - b agree there
    const auto change = [&](const std::string& what, const std::string& how, const std::function<Expr(Expr)>& to) {
      add(n, MutationKind::kOperator, n.name + ":" + what, how + at, rewritten(*n.expr, not_cond, to));
    };
    change("always_add", "add_sub -> a + b whatever the condition", [](Expr) { return vast::bit(false); });
    change("always_sub", "add_sub -> a - b whatever the condition", [](Expr) { return vast::bit(true); });
    change("inverted", "add_sub -> the condition inverted", [](Expr e) { return e.args[0]; });
  }

  // A compare of two signed wires made unsigned ({a} < {b}: a concatenation is unsigned).
  void signedness(const NodeWire& n, const std::string& at) {
    if (n.op != "lt" && n.op != "le" && n.op != "min" && n.op != "max") return;
    const auto signed_compare = [&](const Expr& e) {
      return e.kind == ExprKind::kBinary && (e.text == "<" || e.text == "<=") && e.args[0].kind == ExprKind::kRef &&
             e.args[1].kind == ExprKind::kRef && signed_.count(e.args[0].text) && signed_.count(e.args[1].text);
    };
    bool any = false;
    visit(*n.expr, [&](const Expr& e) { any = any || signed_compare(e); });
    if (!any) return;
    add(n, MutationKind::kSignedness, n.name + ":unsigned", "signed compare made unsigned" + at,
        rewritten(*n.expr, signed_compare, [](Expr e) {
          for (Expr& a : e.args) a = vast::concat({std::move(a)});
          return e;
        }));
  }

  // The noise datapath's decisions against a constant (the zero-state replacement of the seed,
  // the range steps of -2 ln U1, the quadrant of U2): the boundary moved by one LSB.
  void corner(const NodeWire& n, const std::string& at) {
    if (stage_ != 1 || (n.op != "lt" && n.op != "le")) return;
    const Expr& x = *n.expr;
    if (x.kind != ExprKind::kBinary || (x.text != "<" && x.text != "<=") || !(is_const(x.args[0]) || is_const(x.args[1])))
      return;
    // A clamp's compare (select(v < c, c, v)) is the same at the boundary either way: v = c.
    const std::string& c = is_const(x.args[0]) ? x.args[0].text : x.args[1].text;
    for (const auto& [name, user] : nodes_)
      if (user.op == "select" && user.expr->kind == ExprKind::kTernary && reads_node(user.expr->args[0], n.name) &&
          (user.expr->args[1].is_ref(c) || user.expr->args[2].is_ref(c)))
        return;
    Expr m = x;
    m.text = x.text == "<" ? "<=" : "<";
    add(n, MutationKind::kCorner, n.name + ":boundary", "boundary moved: '" + x.text + "' -> '" + m.text + "'" + at, m);
  }

  // One bit of the literal flipped, in the window of flip_window.
  void constant(const NodeWire& n, const std::string& at) {
    const Expr& x = *n.expr;
    if (x.kind != ExprKind::kLiteral) return;
    for (const int b : flip_window(x)) {
      Expr m = x;
      m.value ^= vast::u128{1} << b;
      add(n, MutationKind::kConstant, n.name + ":bit" + std::to_string(b),
          "constant " + vast::print(x) + " -> " + vast::print(m) + " (bit " + std::to_string(b) + " flipped)" + at, m);
    }
  }

  // A saturating resize, (v > max) ? MAX : (v < min) ? MIN : v', keeps only its last arm.
  void saturation(const NodeWire& n, const std::string& at) {
    const Expr& x = *n.expr;
    if (n.op != "resize" || x.kind != ExprKind::kTernary || x.args[0].kind != ExprKind::kParen) return;
    const Expr* last = &x;
    while (last->kind == ExprKind::kTernary) last = &last->args[2];
    bool nested = false;
    visit(*last, [&](const Expr& e) { nested = nested || e.kind == ExprKind::kTernary; });
    if (!nested) add(n, MutationKind::kSaturation, n.name, "saturation removed (plain truncation)" + at, *last);
  }

  // min/max against a constant, and the lower clamp select(v < c, c, ...), keep the other value.
  void clamp(const NodeWire& n, const std::string& at) {
    if (n.op != "min" && n.op != "max" && n.op != "select") return;
    const bool narrowed = n.expr->kind == ExprKind::kCast;
    const Expr& x = narrowed ? n.expr->args[0] : *n.expr;
    if (x.kind != ExprKind::kTernary) return;
    const Expr &cond = x.args[0].kind == ExprKind::kParen ? x.args[0].args[0] : x.args[0], &a = x.args[1], &b = x.args[2];
    bool clamp = false;
    if (n.op != "select") {
      clamp = is_const(a) || is_const(b);
    } else if (is_const(a) && cond.kind == ExprKind::kRef && nodes_.count(cond.text)) {
      const NodeWire& c = nodes_.at(cond.text);
      clamp = (c.op == "lt" || c.op == "le") && reads(*c.expr, a.text);
    }
    if (!clamp) return;
    Expr keep = is_const(a) ? b : a;
    const std::string kept = vast::print(keep);
    if (narrowed) keep = vast::cast(n.expr->width, std::move(keep));
    add(n, MutationKind::kSaturation, n.name + ":clamp", "clamp removed (" + n.op + " against a constant -> " + kept + ")" + at,
        std::move(keep));
  }

  // One operand read a register stage earlier or later than scheduled, at every place the node
  // reads it (a node reads one register, not one per use).
  void pipeline(const NodeWire& n, const std::string& at) {
    std::set<std::string> operands;
    visit(*n.expr, [&](const Expr& e) {
      if (e.kind == ExprKind::kRef && names_.count(e.text)) operands.insert(e.text);
    });
    for (const std::string& id : operands) {
      const auto [base, k] = split_delay(id);
      const auto reread = [&, &id = id](const std::string& other) {
        return rewritten(*n.expr, [&](const Expr& e) { return e.is_ref(id); }, [&](Expr) { return vast::ref(other); });
      };
      if (k > 0 && names_.count(delayed(base, k - 1)))
        add(n, MutationKind::kPipeline, n.name + ":" + id + ":early",
            "operand " + id + " read one stage early (" + delayed(base, k - 1) + ", register dropped)" + at,
            reread(delayed(base, k - 1)));
      if (names_.count(delayed(base, k + 1)))
        add(n, MutationKind::kPipeline, n.name + ":" + id + ":late",
            "operand " + id + " read one stage late (" + delayed(base, k + 1) + ", register duplicated)" + at,
            reread(delayed(base, k + 1)));
    }
  }

  // out_valid = valid_d[L] stuck, or one cycle ahead of its data.
  void valid_output(std::size_t i) {
    const vast::Item& it = m_.items[i];
    if (it.rhs.kind != ExprKind::kIndex || it.rhs.args[1].kind != ExprKind::kNumber) return;
    const int L = static_cast<int>(it.rhs.args[1].value);
    const std::string& file = sites_.file().name;
    const auto with = [&](Expr rhs) {
      vast::Item m = it;
      m.rhs = std::move(rhs);
      return m;
    };
    for (const bool v : {false, true}) {
      const std::string lit = vast::print(vast::bit(v));
      sites_.add_item(i, with(vast::bit(v)), MutationKind::kValid, stage_, it.lhs.text + "=" + lit,
                      it.lhs.text + " stuck at " + (v ? "1" : "0") + " (" + file + ")");
    }
    if (L > 1)
      sites_.add_item(i, with(vast::index(it.rhs.args[0], L - 1)), MutationKind::kPipeline, stage_, it.lhs.text + ":ahead",
                      it.lhs.text + " one cycle ahead of the data (valid_d[" + std::to_string(L - 1) + "], " + file + ")");
  }

  // The valid pipeline not reset: it starts from its power-up value.
  void valid_reset(std::size_t i) {
    const vast::Item& it = m_.items[i];
    if (it.body.size() != 1 || it.body[0].kind != vast::StmtKind::kBlock || it.body[0].body.empty()) return;
    const vast::Stmt& s = it.body[0].body[0];
    if (s.kind != vast::StmtKind::kIf || !s.cond.is_ref("rst") || s.body.size() != 1 || !s.body[0].lhs.is_ref("valid_d")) return;
    vast::Item m = it;
    m.body[0].body[0].body[0].rhs = vast::ref("valid_d");
    sites_.add_item(i, m, MutationKind::kReset, stage_, "valid_d:reset:dropped",
                    "valid_d not reset (its power-up value, " + sites_.file().name + ")");
  }

  // One register taken out of a value's delay line, x_dk <= x_d(k-2) (every later tap shifts).
  void dropped_registers(std::size_t i) {
    const vast::Item& it = m_.items[i];
    if (it.body.size() != 1 || it.body[0].kind != vast::StmtKind::kBlock) return;
    const auto& stmts = it.body[0].body;
    for (std::size_t s = 0; s < stmts.size(); ++s) {
      const vast::Stmt& st = stmts[s];
      if (st.mark.role != "register" || st.lhs.kind != ExprKind::kRef) continue;
      const auto [base, k] = split_delay(st.lhs.text);
      if (k < 2 || !st.rhs.is_ref(delayed(base, k - 1))) continue;
      vast::Item m = it;
      m.body[0].body[s].rhs = vast::ref(delayed(base, k - 2));
      sites_.add_item(i, m, MutationKind::kPipeline, stage_, st.lhs.text + ":dropped",
                      "register " + st.rhs.text + " dropped from the delay line of " + base + " (" + st.lhs.text + " <= " +
                          delayed(base, k - 2) + ")");
    }
  }

  Sites& sites_;
  const vast::Module& m_;
  const int stage_;
  std::set<std::string> names_;          // every declared wire and reg
  std::set<std::string> signed_;         // those declared signed
  std::map<std::string, NodeWire> nodes_;  // by wire name
};

}  // namespace

void datapath_sites(Sites& sites) {
  if (!sites.file().tree) throw std::invalid_argument("mutation: " + sites.file().name + " has no syntax tree");
  DatapathSites(sites).all();
}

}  // namespace mppi::rtl::mutation_detail
