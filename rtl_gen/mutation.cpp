// Mutant sites of the generated Verilog, found on the text: the datapath modules by their
// per-node lines (verilog_emitter.hpp), mppi_accel.v by its template's statement shapes
// (accelerator.cpp). Every site rewrites one line; signatures name the node or a hash of the
// original line, not its number, so mutation_equivalent.tsv survives unrelated edits.
#include "mutation.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace mppi::rtl {

namespace fs = std::filesystem;

std::string_view kind_name(MutationKind k) {
  switch (k) {
    case MutationKind::kOperator: return "operator";
    case MutationKind::kConstant: return "constant";
    case MutationKind::kPipeline: return "pipeline";
    case MutationKind::kValid: return "valid";
    case MutationKind::kSaturation: return "saturation";
    case MutationKind::kAddress: return "address";
    case MutationKind::kFsm: return "fsm";
  }
  return "?";
}

namespace {

// splitmix64: the same sequence with every compiler and standard library (std::shuffle and the
// distributions are not portable), so a seed names the same mutants everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t s_;
};

std::string hash8(std::string_view s) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", h);
  return buf;
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends_with(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

std::vector<std::size_t> find_all(std::string_view s, std::string_view pat) {
  std::vector<std::size_t> r;
  for (auto p = s.find(pat); p != std::string_view::npos; p = s.find(pat, p + 1)) r.push_back(p);
  return r;
}

// Occurrences of identifier `id` as a whole word.
std::vector<std::size_t> find_word(std::string_view s, std::string_view id) {
  std::vector<std::size_t> r;
  for (const auto p : find_all(s, id)) {
    const bool left = p == 0 || !ident_char(s[p - 1]);
    const bool right = p + id.size() >= s.size() || !ident_char(s[p + id.size()]);
    if (left && right) r.push_back(p);
  }
  return r;
}
bool has_word(std::string_view s, std::string_view id) { return !find_word(s, id).empty(); }

std::string spliced(std::string_view s, std::size_t pos, std::size_t len, std::string_view with) {
  std::string r(s.substr(0, pos));
  r += with;
  r += s.substr(pos + len);
  return r;
}

// The identifier ending just before position `end` (exclusive), skipping spaces.
std::string ident_before(std::string_view s, std::size_t end) {
  while (end > 0 && s[end - 1] == ' ') --end;
  std::size_t b = end;
  while (b > 0 && ident_char(s[b - 1])) --b;
  return std::string(s.substr(b, end - b));
}

// Index of the bracket closing the one at `open` (same kind), or npos.
std::size_t matching(std::string_view s, std::size_t open) {
  const char o = s[open], c = o == '(' ? ')' : o == '[' ? ']' : '}';
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == o) ++depth;
    if (s[i] == c && --depth == 0) return i;
  }
  return std::string_view::npos;
}

// A sized literal W'[s](d|h)digits, as bits (LSB first).
struct Literal {
  std::size_t pos = 0, len = 0;
  int width = 0;
  bool is_signed = false;
  char base = 'h';
  std::vector<bool> bits;
  std::uint64_t value() const {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bits.size() && i < 64; ++i) v |= std::uint64_t{bits[i]} << i;
    return v;
  }
};

std::optional<Literal> literal_at(std::string_view s, std::size_t pos) {
  std::size_t i = pos;
  if (pos > 0 && (ident_char(s[pos - 1]) || s[pos - 1] == '\'')) return std::nullopt;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  if (i == pos || i >= s.size() || s[i] != '\'') return std::nullopt;
  Literal l;
  l.pos = pos;
  l.width = std::stoi(std::string(s.substr(pos, i - pos)));
  ++i;
  if (i < s.size() && s[i] == 's') l.is_signed = true, ++i;
  if (i >= s.size() || (s[i] != 'h' && s[i] != 'd')) return std::nullopt;
  l.base = s[i++];
  const std::size_t d = i;
  while (i < s.size() && std::isxdigit(static_cast<unsigned char>(s[i]))) ++i;
  if (i == d || l.width <= 0 || l.width > 128) return std::nullopt;
  const std::string digits(s.substr(d, i - d));
  l.len = i - pos;
  l.bits.assign(static_cast<std::size_t>(l.width), false);
  if (l.base == 'h') {
    for (std::size_t k = 0; k < digits.size(); ++k) {
      const int v = std::stoi(digits.substr(digits.size() - 1 - k, 1), nullptr, 16);
      for (int b = 0; b < 4; ++b)
        if (4 * k + b < l.bits.size()) l.bits[4 * k + b] = (v >> b) & 1;
    }
  } else {
    if (l.width > 64 || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    const std::uint64_t v = std::stoull(digits);
    for (int b = 0; b < l.width; ++b) l.bits[b] = (v >> b) & 1;
  }
  return l;
}

std::vector<Literal> literals_in(std::string_view s) {
  std::vector<Literal> r;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (auto l = literal_at(s, i)) {
      r.push_back(*l);
      i += l->len - 1;
    }
  return r;
}

std::string render(const Literal& l) {
  std::string r = std::to_string(l.width) + "'" + (l.is_signed ? "s" : "") + l.base;
  if (l.base == 'd') return r + std::to_string(l.value());
  std::string hex;
  for (std::size_t k = 0; 4 * k < l.bits.size(); ++k) {
    int v = 0;
    for (int b = 0; b < 4; ++b)
      if (4 * k + b < l.bits.size() && l.bits[4 * k + b]) v |= 1 << b;
    hex.insert(hex.begin(), "0123456789abcdef"[v]);
  }
  const auto nz = hex.find_first_not_of('0');
  return r + (nz == std::string::npos ? "0" : hex.substr(nz));
}

// The bits worth flipping: the top eight significant bits and the one above (a flip far below
// the precision used is an equivalent mutant by construction; those tell nothing).
std::vector<int> flip_window(const Literal& l) {
  const bool negative = l.is_signed && l.bits.back();
  int m = 0;
  for (int b = l.width - 1; b >= 0; --b)
    if (l.bits[b] != negative) {
      m = b;
      break;
    }
  std::vector<int> r;
  for (int b = std::max(0, m - 7); b <= std::min(l.width - 1, m + 1); ++b) r.push_back(b);
  return r;
}

Literal with_value(Literal l, std::uint64_t v) {
  for (int b = 0; b < l.width; ++b) l.bits[b] = b < 64 && ((v >> b) & 1);
  return l;
}

// Collects the sites of one file.
class Sites {
 public:
  Sites(const VerilogDesign::File& f, std::vector<MutationSite>& out) : f_(f), out_(out) {}
  void add(std::size_t index, MutationKind k, int stage, const std::string& target, const std::string& what,
           std::string mutated) {
    if (mutated == f_.lines[index]) return;
    MutationSite s;
    s.file = f_.name;
    s.line = index + 1;
    s.kind = k;
    s.stage = stage;
    s.signature = f_.name + ":" + std::string(kind_name(k)) + ":" + target;
    s.description = what;
    s.mutated = std::move(mutated);
    out_.push_back(std::move(s));
  }
  const VerilogDesign::File& file() const { return f_; }

 private:
  const VerilogDesign::File& f_;
  std::vector<MutationSite>& out_;
};

// ---- datapath modules (one line per IR node) ----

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

    // Pipeline: one operand read a register stage earlier or later than scheduled.
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!ident_char(x[i]) || (i > 0 && (ident_char(x[i - 1]) || x[i - 1] == '\''))) continue;
      std::size_t e = i;
      while (e < x.size() && ident_char(x[e])) ++e;
      const std::string id(x.substr(i, e - i));
      const std::size_t pos = i;
      i = e - 1;
      if (!names.count(id) || std::isdigit(static_cast<unsigned char>(id[0]))) continue;
      const auto [base, k] = split_delay(id);
      const int occ = seen[id]++;
      const std::string tag = occ ? "#" + std::to_string(occ) : "";
      if (k > 0 && names.count(delayed(base, k - 1)))
        sites.add(n.index, MutationKind::kPipeline, stage, name + ":" + id + "->" + delayed(base, k - 1) + tag,
                  "operand " + id + " read one stage early (" + delayed(base, k - 1) + ", register dropped)" + at,
                  spliced(line, n.rhs + pos, id.size(), delayed(base, k - 1)));
      if (names.count(delayed(base, k + 1)))
        sites.add(n.index, MutationKind::kPipeline, stage, name + ":" + id + "->" + delayed(base, k + 1) + tag,
                  "operand " + id + " read one stage late (" + delayed(base, k + 1) + ", register duplicated)" + at,
                  spliced(line, n.rhs + pos, id.size(), delayed(base, k + 1)));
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
      sites.add(i, MutationKind::kPipeline, stage, "out_valid:early",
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
    sites.add(i, MutationKind::kPipeline, stage, lhs + "<=" + delayed(base, k - 2),
              "register " + rhs + " dropped from the delay line of " + base + " (" + lhs + " <= " + delayed(base, k - 2) + ")",
              spliced(line, a + 4, rhs.size(), delayed(base, k - 2)));
  }
}

// ---- the top level mppi_accel.v ----

struct TopInfo {
  std::map<std::string, int> width;               // vectors and ports
  std::map<std::string, int> high;                 // a vector's MSB index ([55:1] -> 55)
  std::map<std::string, std::vector<int>> memory;  // array name -> dimensions
  std::vector<std::string> states;                 // S_* in localparam order
};

TopInfo scan_top(const VerilogDesign::File& f) {
  TopInfo info;
  for (const auto& line : f.lines) {
    std::string t = trim(line.substr(0, line.find("//")));
    if (starts_with(t, "localparam")) {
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
          std::string repl;
          if (idx == "b" || idx == "s" || starts_with(idx, "s ")) {
          } else if (idx.find_first_not_of("0123456789") == std::string::npos) {
            const int k = std::stoi(idx);
            repl = std::to_string(k + 1 < dims[dim] ? k + 1 : k - 1);
          } else {
            int w = 0;
            if (const auto b = idx.find('['); b != std::string::npos && idx.back() == ']' && idx.find(':') != std::string::npos)
              w = std::atoi(idx.c_str() + b + 1) - std::atoi(idx.c_str() + idx.find(':') + 1) + 1;
            else if (info.width.count(idx))
              w = info.width.at(idx);
            repl = idx + (w > 0 ? " + " + std::to_string(w) + "'d1" : " + 1");
          }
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

}  // namespace

VerilogDesign load_verilog_design(const fs::path& dir) {
  if (!fs::is_regular_file(dir / "mppi_accel.v"))
    throw std::runtime_error(dir.string() + ": no mppi_accel.v (not a generated accelerator directory)");
  VerilogDesign d;
  d.dir = dir;
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string n = e.path().filename().string();
    if (ends_with(n, ".v")) paths.push_back(e.path());
    if (starts_with(n, "mppi_accel") && ends_with(n, "_info.h")) d.companions.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  std::sort(d.companions.begin(), d.companions.end());
  for (const auto& p : paths) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error(p.string() + ": cannot read");
    VerilogDesign::File f;
    f.name = p.filename().string();
    for (std::string line; std::getline(in, line);) f.lines.push_back(line);
    d.files.push_back(std::move(f));
  }
  return d;
}

std::vector<MutationSite> find_mutation_sites(const VerilogDesign& d) {
  std::vector<MutationSite> r;
  for (const auto& f : d.files) {
    Sites s(f, r);
    if (f.name == "mppi_accel.v")
      top_sites(s);
    else
      datapath_sites(s);
  }
  std::stable_sort(r.begin(), r.end(), [](const MutationSite& a, const MutationSite& b) {
    return std::tie(a.file, a.line) < std::tie(b.file, b.line);
  });
  return r;
}

MutantSelection select_mutants(const std::vector<MutationSite>& sites, std::size_t count, std::uint64_t seed,
                               const std::function<bool(const MutationSite&)>& accept) {
  // pools[kind][stage]: site indices in a seeded Fisher-Yates order.
  std::map<MutationKind, std::map<int, std::vector<std::size_t>>> pools;
  for (std::size_t i = 0; i < sites.size(); ++i) pools[sites[i].kind][sites[i].stage].push_back(i);
  Rng rng(seed ^ 0x6d7574616e74ULL);
  for (auto& [k, stages] : pools)
    for (auto& [s, v] : stages)
      for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);

  struct Cursor {
    std::vector<std::vector<std::size_t>*> stages;
    std::vector<std::size_t> taken;
    std::size_t turn = 0;
  };
  std::map<MutationKind, Cursor> cursors;
  for (auto& [k, stages] : pools)
    for (auto& [s, v] : stages) {
      cursors[k].stages.push_back(&v);
      cursors[k].taken.push_back(0);
    }

  MutantSelection r;
  for (bool progress = true; progress && r.mutants.size() < count;) {
    progress = false;
    for (const MutationKind k : kAllMutationKinds) {
      if (r.mutants.size() >= count) break;
      auto it = cursors.find(k);
      if (it == cursors.end()) continue;
      Cursor& c = it->second;
      // The next stage of this kind with a site left; rejected sites are replaced from the same pool.
      for (std::size_t tries = 0; tries < c.stages.size(); ++tries) {
        const std::size_t s = c.turn++ % c.stages.size();
        auto& pool = *c.stages[s];
        bool took = false;
        while (c.taken[s] < pool.size()) {
          const MutationSite& site = sites[pool[c.taken[s]++]];
          if (!accept || accept(site)) {
            r.mutants.push_back(site);
            took = true;
            break;
          }
          r.discarded.push_back(site);
        }
        if (took) {
          progress = true;
          break;
        }
      }
    }
  }
  return r;
}

std::vector<std::string> mutated_lines(const VerilogDesign&, const VerilogDesign::File& f, const MutationSite& s) {
  std::vector<std::string> lines = f.lines;
  if (f.name == s.file) {
    if (s.line == 0 || s.line > lines.size()) throw std::invalid_argument("mutation site outside " + s.file);
    lines[s.line - 1] = s.mutated;
  }
  return lines;
}

void write_mutant(const VerilogDesign& d, const MutationSite& s, const fs::path& out_dir) {
  fs::create_directories(out_dir);
  for (const auto& f : d.files) {
    const fs::path p = out_dir / f.name;
    if (f.name != s.file) {
      fs::copy_file(d.dir / f.name, p, fs::copy_options::overwrite_existing);  // byte for byte
      continue;
    }
    std::ostringstream text;
    for (const auto& l : mutated_lines(d, f, s)) text << l << "\n";
    std::ofstream out(p, std::ios::trunc);
    out << text.str();
    if (!out) throw std::runtime_error(p.string() + ": cannot write");
  }
  for (const auto& c : d.companions) fs::copy_file(c, out_dir / c.filename(), fs::copy_options::overwrite_existing);
}

std::string mutant_id(std::size_t i) {
  const std::string n = std::to_string(i);
  return "m" + std::string(n.size() < 3 ? 3 - n.size() : 0, '0') + n;
}

std::string mutation_manifest(const VerilogDesign& d, const std::vector<MutationSite>& mutants) {
  const auto clean = [](std::string s) {
    std::replace(s.begin(), s.end(), '\t', ' ');
    return trim(s);
  };
  std::ostringstream o;
  o << "id\tsignature\tfile\tline\tkind\tstage\tdescription\toriginal\tmutated\n";
  for (std::size_t i = 0; i < mutants.size(); ++i) {
    const MutationSite& m = mutants[i];
    std::string original;
    for (const auto& f : d.files)
      if (f.name == m.file && m.line >= 1 && m.line <= f.lines.size()) original = f.lines[m.line - 1];
    o << mutant_id(i) << "\t" << m.signature << "\t" << m.file << "\t" << m.line << "\t" << kind_name(m.kind) << "\t" << m.stage
      << "\t" << clean(m.description) << "\t" << clean(original) << "\t" << clean(m.mutated) << "\n";
  }
  return o.str();
}

}  // namespace mppi::rtl
