// Mutant sites of the top level mppi_accel.v of the kinds a bench blind to the protocol, or fed
// only recorded data, lets through (issue 13): output valid timing, the ap_ctrl_hs handshake,
// reliance on reset, signedness of compares, register widths. Found in the syntax tree like
// mutation_top.cpp's, by the ports' and registers' marks (valid ports, the FSM's states, the
// accumulators of accel_weighting.cpp) and by node kinds.
#include <set>
#include <string>

#include "mutation/mutation_sites.hpp"

namespace mppi::rtl::mutation_detail {

namespace {

bool is_handshake(const std::string& name) { return name == "ap_done" || name == "ap_idle" || name == "ap_ready"; }

// Whether statement `inner` lies in the body (not the else) of `outer`, an if statement.
bool in_then(const Stmt& outer, const Stmt* inner) {
  const auto contains = [&](const std::vector<Stmt>& body, const auto& self) -> bool {
    for (const Stmt& s : body) {
      if (&s == inner) return true;
      if (self(s.body, self) || self(s.else_body, self)) return true;
      for (const auto& ci : s.items)
        if (self(ci.body, self)) return true;
    }
    return false;
  };
  return contains(outer.body, contains);
}

class ControlSites {
 public:
  ControlSites(Sites& sites, const TopScan& scan) : edits_(sites), m_(*sites.file().tree), scan_(scan) {
    for (const Item& it : m_.items) {
      if (is_check(it)) continue;
      vast::for_each_root(it, [&](const Expr& r, const RootContext& c) {
        if (is_clear(r, c) && !in_reset(c)) cleared_outside_reset_.insert(TopEdits::base_name(c.stmts.back()->lhs));
      });
    }
  }

  void all() {
    for (std::size_t i = 0; i < m_.items.size(); ++i) {
      if (is_check(m_.items[i])) continue;
      vast::for_each_root(m_.items[i], [&](const Expr& root, const RootContext& c) {
        outputs(i, root, c);
        start(i, root, c);
        reset(i, root, c);
        signedness(i, root, c);
        width(i, root, c);
      });
    }
  }

 private:
  // The FSM state an expression tests first (state == S_X), through wire definitions.
  std::string tested_state(const Expr& e, int depth = 0) const {
    std::string found;
    vast::for_each_node(e, [&](const Expr& x, std::size_t) {
      if (!found.empty()) return;
      if (x.kind == ExprKind::kBinary && x.text == "==" && x.args[0].is_ref("state") && x.args[1].kind == ExprKind::kRef)
        found = x.args[1].text;
      else if (x.kind == ExprKind::kRef && depth < 3 && scan_.definition.count(x.text))
        found = tested_state(*scan_.definition.at(x.text), depth + 1);
    });
    return found;
  }
  std::string previous_state(const std::string& s) const {
    const auto& st = scan_.states;
    for (std::size_t k = 0; k < st.size(); ++k)
      if (st[k] == s) return st[(k + st.size() - 1) % st.size()];
    return "";
  }

  // A control output (the valid-marked ports: ap_done/idle/ready, *_ap_vld, ce/we) also high in
  // the state before the one it reports, or while idle. (Not ap_idle low as soon as ap_start
  // rises: that is Vitis HLS's own ap_idle, ~ap_start in the idle state, legal ap_ctrl_hs, so no
  // checker may flag it; a 2026-12-23 mutation run had it survive, as it must.)
  void outputs(std::size_t i, const Expr& r, const RootContext& c) {
    if (c.slot != Slot::kAssignRhs) return;
    const std::string who = vast::print(m_.items[i].lhs);
    // A write enable alone writes nothing (ap_memory writes need ce0 too): its ce0 sibling's site
    // is the fault.
    if (!scan_.valid.count(who) || who.ends_with("_we0")) return;
    const MutationKind k = is_handshake(who) ? MutationKind::kHandshake : MutationKind::kTiming;
    const std::string own = tested_state(r), before = previous_state(own);
    if (!before.empty())
      edits_.add(i, c, 0, vast::binary(vast::paren(r), "||", vast::eq(vast::ref("state"), vast::ref(before))), k,
                 who + ":also_" + before, who + " also high in " + before + ", the state before " + own);
    if (who != "ap_idle" && who != "ap_ready" && own != "S_IDLE" && before != "S_IDLE")
      edits_.add(i, c, 0, vast::binary(vast::paren(r), "||", vast::ref("ap_idle")), k, who + ":also_idle",
                 who + " also high while idle");
  }

  // The FSM: the start taken without ap_start; from S_DONE with ap_start held, straight to the
  // first busy state (skipping idle, where the scalar inputs are sampled).
  void start(std::size_t i, const Expr& r, const RootContext& c) {
    if (c.slot == Slot::kIfCond && r.is_ref("ap_start"))
      edits_.add(i, c, 0, vast::bit(true), MutationKind::kHandshake, "if:ap_start=1'b1", "a start taken without ap_start");
    const auto& st = scan_.states;
    if (c.slot != Slot::kRhs || st.size() < 2 || !c.stmts.back()->lhs.is_ref("state") || !r.is_ref(st[0]) || in_reset(c))
      return;
    edits_.add(i, c, 0, vast::ternary(vast::ref("ap_start"), vast::ref(st[1]), vast::ref(st[0])), MutationKind::kHandshake,
               "next:" + st[0] + "->ap_start?" + st[1], "with ap_start held, " + st[1] + " follows without a cycle in " + st[0]);
  }

  static bool in_reset(const RootContext& c) {
    for (std::size_t j = 0; j + 1 < c.stmts.size(); ++j)
      if (c.stmts[j]->kind == StmtKind::kIf && c.stmts[j]->cond.is_ref("ap_rst") && in_then(*c.stmts[j], c.stmts[j + 1]))
        return true;
    return false;
  }

  static bool is_clear(const Expr& r, const RootContext& c) {
    return c.slot == Slot::kRhs && r.kind == ExprKind::kLiteral && r.value == 0;
  }

  // A register's clear (r <= 0) replaced by r <= r: in the reset branch the register starts from
  // its power-up value (only where nothing else clears it: a register cleared again at each start
  // does not rely on its reset); elsewhere (a per-transaction restart) it keeps the last
  // transaction's value and so relies on the reset. A reset by ternary loses its reset arm.
  void reset(std::size_t i, const Expr& r, const RootContext& c) {
    if (c.slot != Slot::kRhs) return;
    const Stmt& s = *c.stmts.back();
    const std::string reg = TopEdits::base_name(s.lhs);
    if (r.kind == ExprKind::kTernary && r.args[0].is_ref("ap_rst")) {
      edits_.add(i, c, 0, r.args[2], MutationKind::kReset, "reset:" + reg + ":dropped", reg + " not reset (its power-up value)");
      return;
    }
    if (!is_clear(r, c) || reg == "state") return;
    const bool at_reset = in_reset(c);
    if (at_reset && cleared_outside_reset_.count(reg)) return;
    edits_.add(i, c, 0, s.lhs, MutationKind::kReset, (at_reset ? "reset:" : "restart:") + vast::print(s.lhs) + ":dropped",
               at_reset ? reg + " not reset (its power-up value)"
                        : reg + " not cleared outside reset (kept: the reset's value, or the last transaction's)");
  }

  // A signed compare ($signed(a) < $signed(b)) made unsigned.
  void signedness(std::size_t i, const Expr& r, const RootContext& c) {
    const std::string who = TopEdits::owner(m_.items[i], c);
    vast::for_each_node(r, [&](const Expr& e, std::size_t n) {
      static const std::set<std::string> compares = {"<", ">", "<=", ">="};
      if (e.kind != ExprKind::kBinary || !compares.count(e.text) || e.args[0].kind != ExprKind::kSigned ||
          e.args[1].kind != ExprKind::kSigned)
        return;
      edits_.add(i, c, n, vast::binary(e.args[0].args[0], e.text, e.args[1].args[0]), MutationKind::kSignedness,
                 who + ":unsigned" + e.text, "signed compare '" + e.text + "' made unsigned");
    });
  }

  // Narrower: a register loaded from an input port by one bit (its top bit lost, read as zero), a
  // weight sum to one bit short of its largest value (its mark: accel_weighting.cpp).
  void width(std::size_t i, const Expr& r, const RootContext& c) {
    if (c.slot != Slot::kRhs) return;
    const std::string reg = TopEdits::base_name(c.stmts.back()->lhs);
    const auto mark = scan_.mark.find(reg);
    const int w = TopScan::get(scan_.width, reg);
    if (w < 2) return;
    const std::string port = TopEdits::base_name(r);
    const bool from_input = (r.kind == ExprKind::kRef || r.kind == ExprKind::kSlice) && scan_.inputs.count(port);
    if (from_input) {
      const Expr narrow = r.kind == ExprKind::kSlice ? vast::slice(r.args[0], r.width - 1, r.lo)
                                                     : vast::slice(r, TopScan::get(scan_.width, port) - 2, 0);
      edits_.add(i, c, 0, narrow, MutationKind::kWidth, "input:" + reg + ":narrow",
                 reg + " one bit narrower (" + port + "'s top bit lost)");
      return;
    }
    // The accumulators' marks (accel_weighting.cpp) give the width to narrow to.
    if (mark == scan_.mark.end() || mark->second.role != "accumulator" || r.kind != ExprKind::kBinary) return;
    const int to = mark->second.stage;
    if (to < 1 || to >= w) return;
    edits_.add(i, c, 0, vast::cast(to, r), MutationKind::kWidth, "accumulator:" + reg + ":narrow",
               reg + " " + std::to_string(to) + " bits wide, not " + std::to_string(w) + " (one bit short of the sum of all weights at 1.0)");
  }

  TopEdits edits_;
  const vast::Module& m_;
  const TopScan& scan_;
  std::set<std::string> cleared_outside_reset_;  // registers cleared (<= 0) outside the reset branch
};

}  // namespace

void top_control_sites(Sites& sites, const TopScan& scan) { ControlSites(sites, scan).all(); }

}  // namespace mppi::rtl::mutation_detail
