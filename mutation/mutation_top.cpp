// Mutant sites of the top level mppi_accel.v, found in its syntax tree (rtl_gen/codegen/accel_*.cpp)
// by node kinds and the emitters' marks: operators between signals, the marked datapath
// constants, feedback taps, loop start delays and the noise row offset, valid and enable bits
// (marked wires, registers, ports and module in_valid connections, conditions on them), ap_memory
// addresses and every memory index, FSM counts, counter steps and transitions. A site is the
// item with one expression node changed, printed (Sites::add_item); its signature names the node
// by its owner (the signal it defines, or instance.port) and the change, `#n` on a repeat.
#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "mutation/mutation_sites.hpp"

namespace mppi::rtl::mutation_detail {

namespace {

std::uint64_t top_of(int width) { return width >= 64 ? ~0ULL : (1ULL << width) - 1; }

class TopSites {
 public:
  TopSites(Sites& sites, const TopScan& scan)
      : edits_(sites), m_(*sites.file().tree), s_(scan) {}

  void all() {
    for (std::size_t i = 0; i < m_.items.size(); ++i) {
      const Item& it = m_.items[i];
      if (it.kind == ItemKind::kLocalparam || is_check(it)) continue;
      if (it.kind == ItemKind::kDecl && TopScan::get(s_.readers, it.decls.at(0).name) == 0) continue;  // waveform-only wires
      vast::for_each_root(it, [&](const Expr& root, const RootContext& c) { this->root(i, root, c); });
    }
  }

 private:
  static std::string owner(const Item& it, const RootContext& c) { return TopEdits::owner(it, c); }
  // Loop variables of the enclosing for statements (not addresses of the design).
  static std::set<std::string> loop_vars(const RootContext& c) {
    std::set<std::string> r;
    for (const auto* s : c.stmts)
      if (s->kind == vast::StmtKind::kFor) r.insert(s->var);
    return r;
  }

  void add(std::size_t i, const RootContext& c, std::size_t node, Expr with, MutationKind k, const std::string& target,
           const std::string& what) {
    edits_.add(i, c, node, std::move(with), k, target, what);
  }
  static Expr with_value(const Expr& lit, std::uint64_t v) { return vast::literal(lit.width, v, lit.base, lit.is_signed); }

  void root(std::size_t i, const Expr& r, const RootContext& c) {
    const Item& it = m_.items[i];
    const std::string who = owner(it, c);
    const bool loop = c.in_for();
    const std::set<std::string> vars = loop_vars(c);
    const bool transition = c.slot == Slot::kRhs && c.stmts.back()->lhs.is_ref("state") &&
                            std::any_of(c.stmts.begin(), c.stmts.end(), [](const vast::Stmt* s) { return s->mark.role == "fsm"; });
    // Whole-root sites: a valid bit stuck; an ap_memory address off by one.
    const bool valid_root = (c.slot == Slot::kDeclInit || c.slot == Slot::kAssignRhs || c.slot == Slot::kRhs) && s_.valid.count(who);
    if (valid_root || (c.slot == Slot::kConnection && r.mark.role == "valid"))
      for (const bool v : {false, true}) {
        const std::string name = c.slot == Slot::kConnection ? r.mark.target : who;
        add(i, c, 0, vast::bit(v), MutationKind::kValid, name + "=" + vast::print(vast::bit(v)),
            name + " stuck at " + (v ? "1" : "0"));
      }
    if (c.slot == Slot::kAssignRhs && s_.address.count(who))
      for (const char* op : {"+", "-"})
        add(i, c, 0, vast::binary(r, op, vast::dec(TopScan::get(s_.width, who), 1)), MutationKind::kAddress,
            who + op + "1", who + " " + op + " 1");

    vast::for_each_node(r, [&](const Expr& e, std::size_t n) {
      const Expr* rhs = e.args.size() == 2 ? &e.args[1] : nullptr;
      const bool lit_rhs = rhs && rhs->kind == ExprKind::kLiteral;
      // Operators between signals: + <-> -, < <-> > (a compare with a literal is an FSM count).
      if (e.kind == ExprKind::kBinary && !loop && c.slot != Slot::kLhs) {
        static const std::map<std::string, std::string> swap = {{"+", "-"}, {"-", "+"}, {"<", ">"}, {">", "<"}};
        const auto s = swap.find(e.text);
        if (s != swap.end() && !(lit_rhs && (e.text != "+" || rhs->value == 0))) {
          Expr m = e;
          m.text = s->second;
          add(i, c, n, m, MutationKind::kOperator, who + ":" + e.text + "->" + s->second,
              "'" + e.text + "' -> '" + s->second + "'");
        }
      }
      // The marked datapath constants: one bit flipped.
      if (e.kind == ExprKind::kLiteral && e.mark.role == "constant")
        for (const int b : flip_window(e)) {
          Expr m = e;
          m.value ^= vast::u128{1} << b;
          add(i, c, n, m, MutationKind::kConstant, e.mark.target + ":bit" + std::to_string(b),
              "constant " + vast::print(e) + " -> " + vast::print(m));
        }
      pipeline(i, c, e, n);
      // Conditions on valid bits stuck.
      if (c.slot == Slot::kIfCond && e.kind == ExprKind::kRef && e.text.ends_with("_valid"))
        for (const bool v : {false, true})
          add(i, c, n, vast::bit(v), MutationKind::kValid, "if:" + e.text + "=" + vast::print(vast::bit(v)),
              "condition " + e.text + " stuck at " + (v ? "1" : "0"));
      address(i, c, e, n, vars);
      // FSM and loop counts off by one: compares with a literal, counter steps.
      if (e.kind == ExprKind::kBinary && lit_rhs && !loop && rhs->mark.role != "offset") {
        const bool cmp = e.text == "==" || e.text == "<" || e.text == ">=";
        const bool step = e.text == "+" && rhs->value != 0 && (c.slot == Slot::kRhs);
        const std::uint64_t v = static_cast<std::uint64_t>(rhs->value);
        if (cmp || step)
          for (const int d : {-1, 1}) {
            if ((d < 0 && v == 0) || (d > 0 && v == top_of(rhs->width))) continue;
            Expr m = e;
            m.args[1] = with_value(*rhs, v + d);
            add(i, c, n, m, MutationKind::kFsm, who + ":" + (cmp ? e.text + std::to_string(v) : "step") + (d < 0 ? "-1" : "+1"),
                std::string(cmp ? "count " + e.text + " " : "counter step ") + std::to_string(v) + " -> " + std::to_string(v + d));
          }
      }
      // Transitions: state <= S_X goes to the next state instead.
      if (transition && n == 0 && e.kind == ExprKind::kRef) {
        const auto s = std::find(s_.states.begin(), s_.states.end(), e.text);
        if (s != s_.states.end()) {
          const std::string next = s_.states[static_cast<std::size_t>(s - s_.states.begin() + 1) % s_.states.size()];
          add(i, c, n, vast::ref(next), MutationKind::kFsm, "next:" + e.text + "->" + next, "transition to " + e.text + " -> " + next);
        }
      }
    });
  }

  // Pipeline alignment: a feedback tap one register short, a loop start delay one off, the noise
  // row read's offset one off.
  void pipeline(std::size_t i, const RootContext& c, const Expr& e, std::size_t n) {
    const auto k = static_cast<int>(e.value);
    if (e.kind == ExprKind::kNumber && e.mark.role == "tap" && k > 0)
      add(i, c, n, vast::number(k - 1), MutationKind::kPipeline, "tap:" + e.mark.target + ":" + std::to_string(k - 1),
          "feedback tap " + std::to_string(k) + " -> " + std::to_string(k - 1) + " (one register dropped)");
    if (e.kind == ExprKind::kNumber && e.mark.role == "start")
      for (const int d : {-1, 1})
        if (k + d >= 1 && k + d <= TopScan::get(s_.high, e.mark.target))
          add(i, c, n, vast::number(k + d), MutationKind::kPipeline, "start:" + std::to_string(k) + "->" + std::to_string(k + d),
              "loop start delay " + std::to_string(k) + " -> " + std::to_string(k + d) + " cycles");
    if (e.kind == ExprKind::kLiteral && e.mark.role == "offset")
      for (const int d : {-1, 1})
        add(i, c, n, with_value(e, static_cast<std::uint64_t>(e.value) + d), MutationKind::kPipeline,
            "offset:" + e.mark.target + (d < 0 ? "-1" : "+1"),
            "noise row read offset " + std::to_string(k) + " -> " + std::to_string(k + d));
  }

  // A memory or register-file index one higher: a constant index the next element (the previous
  // one at the top), an expression plus one in its own width (it wraps like the counter would).
  void address(std::size_t i, const RootContext& c, const Expr& e, std::size_t n, const std::set<std::string>& vars) {
    if (e.kind != ExprKind::kIndex) return;
    std::size_t dim = 0;
    const Expr* base = &e.args[0];
    while (base->kind == ExprKind::kIndex) base = &base->args[0], ++dim;
    if (base->kind != ExprKind::kRef || !s_.memory.count(base->text) || dim >= s_.memory.at(base->text).size()) return;
    const Expr& idx = e.args[1];
    Expr next;
    if (idx.kind == ExprKind::kNumber) {
      const auto k = static_cast<int>(idx.value);
      next = vast::number(k + 1 < s_.memory.at(base->text)[dim] ? k + 1 : k - 1);
    } else if (idx.kind == ExprKind::kRef && vars.count(idx.text)) {
      return;
    } else {
      const int w = idx.kind == ExprKind::kSlice ? idx.width - idx.lo + 1 : idx.kind == ExprKind::kRef ? TopScan::get(s_.width, idx.text) : 0;
      next = vast::binary(idx, "+", w > 0 ? vast::dec(w, 1) : vast::number(1));
    }
    Expr m = e;
    m.args[1] = next;
    const std::string mem = base->text + "[" + vast::print(idx) + "]";
    add(i, c, n, m, MutationKind::kAddress, mem + (dim > 0 ? ":dim" + std::to_string(dim) : "") + "+1",
        mem + " -> " + base->text + "[" + vast::print(next) + "]");
  }

  TopEdits edits_;
  const vast::Module& m_;
  const TopScan& s_;
};

}  // namespace

void top_sites(Sites& sites) {
  if (!sites.file().tree) throw std::invalid_argument("mutation: " + sites.file().name + " has no syntax tree");
  const TopScan scan(*sites.file().tree);
  TopSites(sites, scan).all();
  top_control_sites(sites, scan);
}

}  // namespace mppi::rtl::mutation_detail
