#include "rtl_gen/codegen/verilog_text.hpp"

#include <algorithm>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>

#include "rtl_gen/ir/bit_demand.hpp"
#include "rtl_gen/ir/node_plan.hpp"

namespace mppi::rtl::verilog {
namespace {

std::string hex(u128 v) {
  static const char digits[] = "0123456789abcdef";
  std::string s;
  do {
    s.insert(s.begin(), digits[static_cast<int>(v & 15)]);
    v >>= 4;
  } while (v != 0);
  return s;
}

std::string paren(const std::string& s) { return "(" + s + ")"; }

// r's bits shifted left by s within `width` bits.
std::string shifted(const Ref& r, int width, int s) {
  const std::string e = cast(r, width);
  return s == 0 ? e : paren(e + " << " + std::to_string(s));
}

// Floor of x / 2^s (s > 0) in `width` bits; arithmetic shift for a signed value. Extended before
// the shift, truncated after it, so that no operand is context-extended.
std::string floor_shift(const Ref& x, int s, int width) {
  const std::string op = x.is_signed ? " >>> " : " >> ";
  if (width >= x.width) return paren(cast(x, width) + op + std::to_string(s));
  return std::to_string(width) + "'" + paren(x.name + op + std::to_string(s));
}

std::string add_sub(const Graph& g, const Node& n, int k, const std::vector<Ref>& ops) {
  std::string t[2];
  for (std::size_t i = 0; i < 2; ++i) {
    if (operand_demand(g, n.id, i, k) > 0) t[i] = shifted(ops[i], k, n.fmt.f - g.node(n.operands[i]).fmt.f);
  }
  // An operand aligned entirely above the k bits computed contributes nothing to them.
  const std::string zero = literal(0, k, false);
  if (n.op == Op::kAdd) {
    if (t[0].empty() && t[1].empty()) return zero;
    if (t[0].empty() || t[1].empty()) return t[0].empty() ? t[1] : t[0];
    return t[0] + " + " + t[1];
  }
  if (t[1].empty()) return t[0].empty() ? zero : t[0];
  return (t[0].empty() ? zero : t[0]) + " - " + t[1];
}

// An exact comparison across formats: both sides aligned to the finer fraction count in one
// width, signed when either is.
std::string compare(const Graph& g, const Node& n, const std::vector<Ref>& ops) {
  const Format a = g.node(n.operands[0]).fmt, b = g.node(n.operands[1]).fmt;
  const int f = std::max(a.f, b.f);
  const bool sgn = a.is_signed || b.is_signed;
  const int wa = a.w + (f - a.f) + (sgn && !a.is_signed ? 1 : 0);
  const int wb = b.w + (f - b.f) + (sgn && !b.is_signed ? 1 : 0);
  const int wc = std::max(wa, wb);
  const auto side = [&](const Ref& r, int shift) {
    std::string e = cast(r, wc);
    if (sgn && !r.is_signed) e = "$signed" + paren(e);
    return shift == 0 ? e : paren(e + " << " + std::to_string(shift));
  };
  return side(ops[0], f - a.f) + (n.op == Op::kLt ? " < " : " <= ") + side(ops[1], f - b.f);
}

NodeCode resize(const Graph& g, const Node& n, int k, const std::vector<Ref>& ops, const std::string& wire) {
  const ResizePlan p = plan_resize(g, n.id);
  const Ref& x = ops[0];
  const Format o = n.fmt;
  const bool whole = k == o.w;
  // The saturated result: `v` compared with the plan's thresholds, else `inner`.
  const auto saturated = [&](const Ref& v, const std::string& inner) {
    std::string e = inner;
    if (p.sat_low) e = paren(v.name + " < " + literal(p.low, v.width, v.is_signed)) + " ? " + literal(min_raw(o), k, o.is_signed && whole) + " : " + e;
    if (p.sat_high) e = paren(v.name + " > " + literal(p.high, v.width, v.is_signed)) + " ? " + literal(max_raw(o), k, o.is_signed && whole) + " : " + e;
    return e;
  };
  if (p.shift < 0) {
    const int s = -p.shift;
    const std::string body = k <= s ? literal(0, k, false) : shifted(x, k, s);
    return {"", p.saturates() ? saturated(x, body) : body};
  }
  const int s = p.shift;
  const auto rounded = [&](int width) {
    std::string e = s == 0 ? cast(x, width) : floor_shift(x, s, width);
    if (p.round_bit) {
      // Bit s-1 of the operand; beyond a signed operand's width, its sign.
      const int bit = std::min(s - 1, x.width - 1);
      e += " + " + std::to_string(width) + "'(" + x.name + "[" + std::to_string(bit) + "])";
    }
    return e;
  };
  if (!p.saturates()) return {"", rounded(k)};
  if (s == 0) return {"", saturated(x, cast(x, k))};  // the operand itself (whole: saturation reads it all)
  const Ref v{wire + "_v", p.compared.w, p.compared.is_signed};
  return {"wire " + range(v.width, v.is_signed) + v.name + " = " + rounded(v.width) + ";", saturated(v, cast(v, k))};
}

// A product's low k bits. Signed when the product is (either operand can be negative), with an
// unsigned operand given a zero sign bit first: then every operand's extension to k bits is a
// sign extension, which Yosys' wreduce takes off again, so the multiplier sees the operands'
// own widths and a one-tile product maps to one DSP (mixing an unsigned operand into a signed
// product would make the extension opaque and the DSP count double).
std::string product(const Node& n, int k, const std::vector<Ref>& ops) {
  const auto side = [&](const Ref& r) {
    if (!n.fmt.is_signed || r.is_signed || r.width >= k) return cast(r, k);
    return std::to_string(k) + "'($signed({1'b0, " + r.name + "}))";
  };
  return side(ops[0]) + " * " + side(ops[1]);
}

}  // namespace

std::string literal(i128 raw, int width, bool is_signed) {
  if (width < 1 || width > 128) throw std::invalid_argument("literal: width " + std::to_string(width));
  const u128 mask = width == 128 ? ~u128{0} : (u128{1} << width) - 1;
  return std::to_string(width) + (is_signed ? "'sh" : "'h") + hex(static_cast<u128>(raw) & mask);
}

std::string range(int width, bool is_signed) {
  std::string s = is_signed ? "signed " : "";
  if (width > 1 || is_signed) {  // piecewise: GCC 12 warns falsely on "[" + string
    s += '[';
    s += std::to_string(width - 1);
    s += ":0] ";
  }
  return s;
}

std::string cast(const Ref& r, int width) { return r.width == width ? r.name : std::to_string(width) + "'" + paren(r.name); }

NodeCode node_code(const Graph& g, int id, int k, const std::vector<Ref>& ops, const std::string& wire) {
  const Node& n = g.node(id);
  const bool whole = k == n.fmt.w;
  const auto narrowed = [&](const std::string& e) { return whole ? e : std::to_string(k) + "'" + paren(e); };
  switch (n.op) {
    case Op::kInput: return {"", n.fmt.is_signed ? "$signed(" + n.port + ")" : n.port};
    case Op::kConst: return {"", literal(n.value, k, n.fmt.is_signed && whole)};
    case Op::kAdd:
    case Op::kSub: return {"", add_sub(g, n, k, ops)};
    case Op::kMul: return {"", product(n, k, ops)};
    // Parenthesised: Yosys 0.23 reads "-24'(x)" as a cast of size -24.
    case Op::kNeg: return {"", "-(" + cast(ops[0], k) + ")"};
    case Op::kScalePow2:
    case Op::kOutput: return {"", cast(ops[0], k)};
    case Op::kXor: return {"", cast(ops[0], k) + " ^ " + cast(ops[1], k)};
    case Op::kSelect: return {"", ops[0].name + " ? " + cast(ops[1], k) + " : " + cast(ops[2], k)};
    case Op::kShl:
      return {"", k <= n.amount ? literal(0, k, false) : cast(ops[0], k) + " << " + std::to_string(n.amount)};
    case Op::kShr: {
      if (n.amount >= n.fmt.w) return {"", literal(0, k, false)};
      const std::string e = ops[0].name + " >> " + std::to_string(n.amount);
      return {"", ops[0].width == k ? e : std::to_string(k) + "'" + paren(e)};
    }
    case Op::kMin: return {"", narrowed(paren(ops[1].name + " < " + ops[0].name) + " ? " + ops[1].name + " : " + ops[0].name)};
    case Op::kMax: return {"", narrowed(paren(ops[0].name + " < " + ops[1].name) + " ? " + ops[1].name + " : " + ops[0].name)};
    case Op::kLt:
    case Op::kLe: {
      const std::optional<bool> known = known_compare(g, id);
      if (known) return {"", literal(*known ? 1 : 0, 1, false)};
      if (is_sign_test(g, id)) {  // the sign bit of the one signed operand
        const Ref& x = ops[n.op == Op::kLt ? 0 : 1];
        const std::string sign = x.name + "[" + std::to_string(x.width - 1) + "]";
        return {"", n.op == Op::kLt ? sign : "!" + sign};
      }
      return {"", compare(g, n, ops)};
    }
    case Op::kResize: return resize(g, n, k, ops, wire);
  }
  throw std::logic_error("node_code: unknown op");
}

bool valid_port_name(const std::string& name) {
  static const std::set<std::string> reserved = {
      // Verilog / SystemVerilog keywords a port name could plausibly be, and the emitter's own names.
      "always", "and", "assign", "begin", "bit", "buf", "byte", "case", "cell", "config", "const", "default", "do",
      "else", "end", "endcase", "endfunction", "endmodule", "event", "for", "force", "function", "generate", "if",
      "initial", "inout", "input", "int", "integer", "logic", "module", "nand", "negedge", "nor", "not", "or",
      "output", "parameter", "posedge", "real", "reg", "release", "repeat", "signed", "string", "supply0",
      "supply1", "table", "task", "time", "tri", "type", "unsigned", "wait", "while", "wire", "wor", "xnor", "xor",
      "clk", "rst", "in_valid", "out_valid", "valid_d"};
  if (name.empty() || reserved.count(name) != 0) return false;
  const auto ident = [](char c, bool first) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || (!first && c >= '0' && c <= '9');
  };
  for (std::size_t i = 0; i < name.size(); ++i)
    if (!ident(name[i], i == 0)) return false;
  // The emitter's wire names end in _n<id>, maybe with _d<k> or _v; a port must not look like one.
  return !std::regex_search(name, std::regex("_n[0-9]+(_d[0-9]+|_v)?$"));
}

}  // namespace mppi::rtl::verilog
