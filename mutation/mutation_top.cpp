// Mutant sites of the top level mppi_accel.v, by the statement shapes of its template
// (accelerator.cpp): operators between signals, datapath constants, feedback taps and start
// delays, valid and enable bits, memory and ap_memory addresses, FSM counts and transitions.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include "mutation/mutation_text.hpp"

namespace mppi::rtl::mutation_detail {

namespace {

struct TopInfo {
  std::map<std::string, int> width;               // vectors and ports
  std::map<std::string, int> high;                 // a vector's MSB index ([55:1] -> 55)
  std::map<std::string, std::vector<int>> memory;  // array name -> dimensions
  std::vector<std::string> states;                 // S_* in localparam order
};

TopInfo scan_top(const VerilogDesign::File& f) {
  TopInfo info;
  bool in_localparam = false;  // a localparam list may continue over lines up to its ';'
  for (const auto& line : f.lines) {
    std::string t = trim(line.substr(0, line.find("//")));
    if (starts_with(t, "localparam") || in_localparam) {
      in_localparam = t.find(';') == std::string::npos;
      for (const auto p : find_all(t, "S_")) {
        const std::size_t e = t.find_first_of(" =", p);
        if (e != std::string::npos && t.compare(e, 3, " = ") == 0) info.states.push_back(t.substr(p, e - p));
      }
      continue;
    }
    bool declaration = false;
    for (const char* kw : {"input wire ", "output wire ", "output reg ", "wire ", "reg "})
      if (starts_with(t, kw)) {
        t = t.substr(std::string(kw).size());
        declaration = true;
        break;
      }
    if (!declaration) continue;
    if (starts_with(t, "signed ")) t = t.substr(7);
    int hi = 0, w = 1;
    if (starts_with(t, "[")) {
      const auto c = t.find(':'), e = t.find(']');
      if (c == std::string::npos || e == std::string::npos) continue;
      hi = std::atoi(t.c_str() + 1);
      w = hi - std::atoi(t.c_str() + c + 1) + 1;
      t = trim(t.substr(e + 1));
    }
    std::size_t ne = 0;
    while (ne < t.size() && ident_char(t[ne])) ++ne;
    const std::string name = t.substr(0, ne);
    if (name.empty()) continue;
    // An array: "name [0:31][0:127];".
    std::string rest = trim(t.substr(name.size()));
    if (starts_with(rest, "[")) {
      std::vector<int> dims;
      for (std::size_t p = 0; (p = rest.find("[0:", p)) != std::string::npos; ++p) dims.push_back(std::atoi(rest.c_str() + p + 3) + 1);
      info.memory[name] = dims;
      continue;
    }
    // "a, b;" declares several of one width.
    for (std::size_t p = 0; p < t.size();) {
      std::size_t e = p;
      while (e < t.size() && ident_char(t[e])) ++e;
      if (e > p) info.width[t.substr(p, e - p)] = w, info.high[t.substr(p, e - p)] = hi;
      if (e >= t.size() || t[e] != ',') break;
      p = t.find_first_not_of(' ', e + 1);
      if (p == std::string::npos) break;
    }
  }
  return info;
}

// Which kernel stage a top-level line serves (the template's naming: sl_/nl_ seed and noise
// loops, rl_/ro_ rollout, wc/nr weighting, wi/tail update).
int top_stage(std::string_view code) {
  const auto has = [&](std::string_view s) { return code.find(s) != std::string_view::npos; };
  for (const char* w : {"tail_sent", "tail_out_valid", "un_rf", "wi", "S_all", "acc_all", "S_TREE", "S_TAIL", "S_WRITE",
                        "S_DONE", "ap_done", "ap_idle", "ap_ready", "health", "weight_sum", "u0_steer", "u0_accel"})
    if (has_word(code, w)) return 4;
  for (const char* s : {"u_out_", "_ap_vld", "u_tail", "u_next_"})
    if (has(s)) return 4;
  for (const char* w : {"wc", "nr", "rd_valid", "wc_issue", "S_WEIGHT"})
    if (has_word(code, w)) return 3;
  for (const char* s : {"_weight", "_cq", "_nq", "_e_valid", "_S ", "_acc["})
    if (has(s)) return 3;
  for (const char* s : {"sl_", "nl_", "_seed", "_noise", "_state_", "_nmem", "seed_r", "step_r"})
    if (has(s)) return 1;
  return 2;
}

bool valid_like(const std::string& id) {
  static const std::set<std::string> named = {"loading", "wc_issue", "cost_write", "ap_done", "ap_idle", "ap_ready"};
  return ends_with(id, "_valid") || ends_with(id, "_ce0") || ends_with(id, "_we0") || ends_with(id, "_ap_vld") ||
         named.count(id);
}

std::string short_code(std::string_view code) {
  std::string t = trim(code);
  return t.size() > 90 ? t.substr(0, 87) + "..." : t;
}

// An index one higher: a constant index the next element (the previous one at the top), an
// expression plus one in its own width (so it wraps like the address counter would). Empty for
// the for loops' own variables, which are not addresses of the design.
std::string index_plus_one(const std::string& idx, int depth, const TopInfo& info) {
  if (idx == "b" || idx == "s" || starts_with(idx, "s ")) return "";
  if (idx.find_first_not_of("0123456789") == std::string::npos) {
    const int k = std::stoi(idx);
    return std::to_string(k + 1 < depth ? k + 1 : k - 1);
  }
  int w = 0;
  if (const auto b = idx.find('['); b != std::string::npos && idx.back() == ']' && idx.find(':') != std::string::npos)
    w = std::atoi(idx.c_str() + b + 1) - std::atoi(idx.c_str() + idx.find(':') + 1) + 1;
  else if (info.width.count(idx))
    w = info.width.at(idx);
  return idx + (w > 0 ? " + " + std::to_string(w) + "'d1" : " + 1");
}

}  // namespace

void top_sites(Sites& sites) {
  const VerilogDesign::File& f = sites.file();
  const TopInfo info = scan_top(f);
  // How many lines read each identifier: a wire no other line reads (the waveform-only
  // signals) is unobservable, and so is any mutation of it.
  std::map<std::string, int> readers;
  for (const auto& line : f.lines) {
    std::set<std::string> ids;
    const std::string_view code = std::string_view(line).substr(0, std::min(line.find("//"), line.size()));
    for (std::size_t a = 0; a < code.size(); ++a) {
      if (!ident_char(code[a]) || (a > 0 && ident_char(code[a - 1]))) continue;
      std::size_t b = a;
      while (b < code.size() && ident_char(code[b])) ++b;
      ids.insert(std::string(code.substr(a, b - a)));
      a = b;
    }
    for (const auto& id : ids) ++readers[id];
  }
  std::map<std::string, int> copies;  // identical lines (the lanes' shared wiring) get a copy number
  bool in_state_case = false;
  std::string lane;
  for (std::size_t i = 0; i < f.lines.size(); ++i) {
    const std::string& line = f.lines[i];
    const std::size_t cend = std::min(line.find("//"), line.size());
    const std::string_view code = std::string_view(line).substr(0, cend);
    const std::string t = trim(code);
    const int copy = copies[line]++;
    if (starts_with(trim(line), "// ---- lane ")) lane = trim(line).substr(8, trim(line).find(':') - 8);
    if (starts_with(trim(line), "// Running minimum")) lane.clear();
    if (t.find("case (state)") != std::string::npos) in_state_case = true;
    if (t == "endcase") in_state_case = false;
    if (t.empty() || starts_with(t, "input ") || starts_with(t, "output ") || starts_with(t, "localparam") ||
        starts_with(t, "module ") || ((starts_with(t, "reg ") || starts_with(t, "wire ")) && t.find(" = ") == std::string::npos))
      continue;
    if (starts_with(t, "wire ")) {
      const std::string lhs = ident_before(code, code.find(" = "));
      if (readers[lhs] < 2) continue;
    }
    const int stage = top_stage(code);
    const std::string h = "@" + hash8(line) + (copy ? "." + std::to_string(copy) : "");
    const std::string where = "'" + short_code(code) + "'" + (lane.empty() ? "" : " (" + lane + ")");
    const bool loop = t.find("for (") != std::string::npos;
    const auto add = [&](MutationKind k, const std::string& target, const std::string& what, std::string mutated) {
      sites.add(i, k, stage, target + h, what + " in " + where, std::move(mutated));
    };

    // Operators between signals: + <-> -, < <-> > (a compare with a literal is an FSM count).
    if (!loop) {
      const std::pair<const char*, const char*> ops[] = {{" + ", " - "}, {" - ", " + "}, {" < ", " > "}, {" > ", " < "}};
      for (const auto& [from, to] : ops) {
        int occ = 0;
        for (const auto p : find_all(code, from)) {
          const auto lit = literal_at(code, p + 3);
          if (lit && (std::string_view(from) != " + " || lit->value() == 0)) continue;
          add(MutationKind::kOperator, std::string("op") + from[1] + std::to_string(occ++),
              std::string("'") + from[1] + "' -> '" + to[1] + "'", spliced(line, p, 3, to));
        }
      }
    }

    // Constants of the datapath: the cost weights Q, the lane's trajectory stride and offset,
    // the initial cost, the accumulators' reset values.
    {
      std::vector<Literal> lits;
      const bool q = t.find("rl_final ?") != std::string::npos;
      for (const auto& l : literals_in(code)) {
        const std::string_view before = code.substr(0, l.pos);
        const bool lane_k = t.find("_k = ") != std::string::npos && (ends_with(before, "* ") || ends_with(before, "+ "));
        const bool cost0 = ends_with(before, ".cost(rl_t0 ? ");
        const bool reset = (t.find("_S <= ") != std::string::npos || t.find("_acc[b] <= ") != std::string::npos) &&
                           ends_with(before, "<= ");
        if (q || lane_k || cost0 || reset) lits.push_back(l);
      }
      int occ = 0;
      for (const auto& l : lits) {
        for (const int b : flip_window(l)) {
          Literal m = l;
          m.bits[b] = !m.bits[b];
          add(MutationKind::kConstant, "const" + std::to_string(occ) + ":bit" + std::to_string(b),
              "constant " + render(l) + " -> " + render(m), spliced(line, l.pos, l.len, render(m)));
        }
        ++occ;
      }
    }

    // Pipeline alignment: the feedback delay lines' taps, the loops' start delays, the noise
    // row read's offset against the weight module's latency.
    for (const auto p : find_all(code, "_dl[")) {
      if (!starts_with(t, "assign ")) break;
      const auto e = code.find(']', p);
      const int k = std::atoi(line.c_str() + p + 4);
      if (k > 0)
        add(MutationKind::kPipeline, "tap" + std::to_string(k - 1),
            "feedback tap " + std::to_string(k) + " -> " + std::to_string(k - 1) + " (one register dropped)",
            spliced(line, p + 4, e - p - 4, std::to_string(k - 1)));
    }
    if (starts_with(t, "wire ") && t.find("_start = start_d[") != std::string::npos) {
      const auto p = code.find("start_d[") + 8;
      const auto e = code.find(']', p);
      const int k = std::atoi(line.c_str() + p), hi = info.high.count("start_d") ? info.high.at("start_d") : k;
      for (const int d : {-1, 1})
        if (k + d >= 1 && k + d <= hi)
          add(MutationKind::kPipeline, "start" + std::to_string(k + d),
              "loop start delay " + std::to_string(k) + " -> " + std::to_string(k + d) + " cycles",
              spliced(line, p, e - p, std::to_string(k + d)));
    }
    if (t.find("nr <= ") != std::string::npos)
      for (const auto p : find_all(code, " >= ")) {
        const auto l = literal_at(code, p + 4);
        if (!l) continue;
        for (const int d : {-1, 1})
          add(MutationKind::kPipeline, "nr" + std::to_string(d),
              "noise row read offset " + std::to_string(l->value()) + " -> " + std::to_string(l->value() + d),
              spliced(line, l->pos, l->len, render(with_value(*l, l->value() + d))));
      }

    // Valid and enable bits stuck: their definitions, the modules' in_valid, the conditions.
    {
      std::string lhs;
      std::size_t rhs = 0;
      if (starts_with(t, "assign ") || starts_with(t, "wire ")) {
        const auto eq = code.find(" = ");
        if (eq != std::string_view::npos) lhs = ident_before(code, eq), rhs = eq + 3;
      } else if (const auto nb = code.find(" <= "); nb != std::string_view::npos && ends_with(t, ";") &&
                                                    t.find("if (") == std::string::npos) {
        lhs = ident_before(code, nb), rhs = nb + 4;
      }
      if (!lhs.empty() && valid_like(lhs)) {
        const auto semi = code.rfind(';');
        for (const char* v : {"1'b0", "1'b1"})
          add(MutationKind::kValid, lhs + "=" + v, lhs + " stuck at " + std::string(v).substr(3),
              spliced(line, rhs, semi - rhs, v));
      }
      for (const auto p : find_all(code, ".in_valid(")) {
        const auto e = matching(code, p + 9);
        if (e == std::string_view::npos) continue;
        for (const char* v : {"1'b0", "1'b1"})
          add(MutationKind::kValid, "in_valid" + std::to_string(p) + "=" + v,
              "module in_valid stuck at " + std::string(v).substr(3), spliced(line, p + 10, e - p - 10, v));
      }
      for (const auto p : find_all(code, "if (")) {
        const auto e = matching(code, p + 3);
        if (e == std::string_view::npos) continue;
        const std::string_view cond = code.substr(p + 4, e - p - 4);
        for (std::size_t a = 0; a < cond.size(); ++a) {
          if (!ident_char(cond[a]) || (a > 0 && ident_char(cond[a - 1]))) continue;
          std::size_t b = a;
          while (b < cond.size() && ident_char(cond[b])) ++b;
          const std::string id(cond.substr(a, b - a));
          if (ends_with(id, "_valid"))
            for (const char* v : {"1'b0", "1'b1"})
              add(MutationKind::kValid, "if:" + id + "=" + v, "condition " + id + " stuck at " + std::string(v).substr(3),
                  spliced(line, p + 4 + a, id.size(), v));
          a = b;
        }
      }
    }

    // Addresses off by one: the ap_memory address outputs and every register-file or memory
    // index (not the delay lines' or the loops' own variables).
    if (starts_with(t, "assign ") && t.find("_address0 = ") != std::string::npos) {
      const auto eq = code.find(" = ") + 3, semi = code.rfind(';');
      const std::string port = ident_before(code, eq - 3);
      const std::string w = std::to_string(info.width.count(port) ? info.width.at(port) : 32);
      for (const char* op : {" + ", " - "})
        add(MutationKind::kAddress, port + op[1] + "1", port + std::string(op) + "1",
            spliced(line, semi, 0, std::string(op) + w + "'d1"));
    }
    for (const auto& [mem, dims] : info.memory) {
      if (ends_with(mem, "_dl")) continue;
      for (const auto p : find_word(code, mem)) {
        std::size_t open = p + mem.size();
        for (std::size_t dim = 0; dim < dims.size() && open < code.size() && code[open] == '['; ++dim) {
          const auto close = matching(code, open);
          if (close == std::string_view::npos) break;
          const std::string idx(code.substr(open + 1, close - open - 1));
          const std::string repl = index_plus_one(idx, dims[dim], info);
          if (!repl.empty())
            add(MutationKind::kAddress, mem + "[" + idx + "]" + std::to_string(dim) + "@" + std::to_string(p),
                mem + "[" + idx + "] -> " + mem + "[" + repl + "]", spliced(line, open + 1, idx.size(), repl));
          open = close + 1;
        }
      }
    }

    // FSM and loop counts off by one: compares with a literal, counter steps, transitions.
    if (!loop && t.find("nr <= ") == std::string::npos) {
      for (const char* cmp : {" == ", " < ", " >= "})
        for (const auto p : find_all(code, cmp)) {
          const auto l = literal_at(code, p + std::string_view(cmp).size());
          if (!l) continue;
          const std::uint64_t v = l->value(), top = l->width >= 64 ? ~0ULL : (1ULL << l->width) - 1;
          for (const int d : {-1, 1}) {
            if ((d < 0 && v == 0) || (d > 0 && v == top)) continue;
            add(MutationKind::kFsm, "cmp" + std::to_string(p) + (d < 0 ? "-1" : "+1"),
                "count " + trim(cmp) + " " + std::to_string(v) + " -> " + std::to_string(v + d),
                spliced(line, l->pos, l->len, render(with_value(*l, v + d))));
          }
        }
      if (code.find(" <= ") != std::string_view::npos)
        for (const auto p : find_all(code, " + ")) {
          const auto l = literal_at(code, p + 3);
          if (!l || l->value() == 0) continue;
          for (const int d : {-1, 1})
            add(MutationKind::kFsm, "step" + std::to_string(p) + (d < 0 ? "-1" : "+1"),
                "counter step " + std::to_string(l->value()) + " -> " + std::to_string(l->value() + d),
                spliced(line, l->pos, l->len, render(with_value(*l, l->value() + d))));
        }
    }
    if (in_state_case && !info.states.empty())
      for (const auto p : find_all(code, "state <= S_")) {
        const std::size_t b = p + 9;
        std::size_t e = b;
        while (e < code.size() && ident_char(code[e])) ++e;
        const std::string s(code.substr(b, e - b));
        const auto it = std::find(info.states.begin(), info.states.end(), s);
        if (it == info.states.end()) continue;
        const std::string next = info.states[(it - info.states.begin() + 1) % info.states.size()];
        add(MutationKind::kFsm, "next:" + s + "->" + next, "transition to " + s + " -> " + next,
            spliced(line, b, s.size(), next));
      }
  }
}


}  // namespace mppi::rtl::mutation_detail
