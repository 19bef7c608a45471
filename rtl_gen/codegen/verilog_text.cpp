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

using vast::Expr;

Expr shift_left(Expr e, int s) { return vast::paren(vast::binary(std::move(e), "<<", vast::number(s))); }

// r's bits shifted left by s within `width` bits.
Expr shifted(const Ref& r, int width, int s) {
  Expr e = cast(r, width);
  return s == 0 ? e : shift_left(std::move(e), s);
}

// Floor of x / 2^s (s > 0) in `width` bits; arithmetic shift for a signed value. Extended before
// the shift, truncated after it, so that no operand is context-extended.
Expr floor_shift(const Ref& x, int s, int width) {
  const std::string op = x.is_signed ? ">>>" : ">>";
  if (width >= x.width) return vast::paren(vast::binary(cast(x, width), op, vast::number(s)));
  return vast::cast(width, vast::binary(x.expr(), op, vast::number(s)));
}

// Addend operand i of an exact sum, aligned to the result's fraction count in k bits; none when
// it lies entirely above the k bits computed (it contributes nothing to them).
std::optional<Expr> addend(const Graph& g, const Node& n, std::size_t i, int k, const std::vector<Ref>& ops) {
  if (operand_demand(g, n.id, i, k) == 0) return std::nullopt;
  return shifted(ops[i], k, n.fmt.f - g.node(n.operands[i]).fmt.f);
}

Expr add_sub(const Graph& g, const Node& n, int k, const std::vector<Ref>& ops) {
  const std::optional<Expr> t[2] = {addend(g, n, 0, k, ops), addend(g, n, 1, k, ops)};
  const Expr zero = literal(0, k, false);
  if (n.op == Op::kAdd) {
    if (!t[0] && !t[1]) return zero;
    if (!t[0] || !t[1]) return t[0] ? *t[0] : *t[1];
    return vast::binary(*t[0], "+", *t[1]);
  }
  if (!t[1]) return t[0] ? *t[0] : zero;
  return vast::binary(t[0] ? *t[0] : zero, "-", *t[1]);
}

// cond ? a + b : a - b as one adder: a + (b ^ {k{~cond}}) + ~cond, a - b being a + ~b + 1.
// Yosys maps it to one carry chain whose LUTs take the condition with the operand bits, where a
// select between a sum and a difference maps to two chains and a multiplexer (rtl_gen/README.md).
// The carry-in is a concatenation, which is self-determined: a cast would widen cond before ~.
Expr add_sub_one_adder(const Graph& g, const Node& n, int k, const std::vector<Ref>& ops) {
  const std::optional<Expr> t[2] = {addend(g, n, 1, k, ops), addend(g, n, 2, k, ops)};
  // b aligned entirely above the k bits computed: a + b and a - b agree on them.
  if (!t[1]) return t[0] ? *t[0] : literal(0, k, false);
  const Expr not_cond = vast::unary("~", ops[0].expr());
  Expr b = vast::paren(vast::binary(*t[1], "^", vast::replicate(k, not_cond)));
  Expr carry = k == 1 ? not_cond : vast::concat({literal(0, k - 1, false), not_cond});
  Expr sum = t[0] ? vast::binary(*t[0], "+", std::move(b)) : std::move(b);
  return vast::binary(std::move(sum), "+", std::move(carry));
}

// An exact comparison across formats: both sides aligned to the finer fraction count in one
// width, signed when either is.
Expr compare(const Graph& g, const Node& n, const std::vector<Ref>& ops) {
  const Format a = g.node(n.operands[0]).fmt, b = g.node(n.operands[1]).fmt;
  const int f = std::max(a.f, b.f);
  const bool sgn = a.is_signed || b.is_signed;
  const int wa = a.w + (f - a.f) + (sgn && !a.is_signed ? 1 : 0);
  const int wb = b.w + (f - b.f) + (sgn && !b.is_signed ? 1 : 0);
  const int wc = std::max(wa, wb);
  const auto side = [&](const Ref& r, int shift) {
    Expr e = cast(r, wc);
    if (sgn && !r.is_signed) e = vast::signed_(std::move(e));
    return shift == 0 ? e : shift_left(std::move(e), shift);
  };
  return vast::binary(side(ops[0], f - a.f), n.op == Op::kLt ? "<" : "<=", side(ops[1], f - b.f));
}

NodeCode resize(const Graph& g, const Node& n, int k, const std::vector<Ref>& ops, const std::string& wire) {
  const ResizePlan p = plan_resize(g, n.id);
  const Ref& x = ops[0];
  const Format o = n.fmt;
  const bool whole = k == o.w;
  // The saturated result: `v` compared with the plan's thresholds, else `inner`.
  const auto saturated = [&](const Ref& v, Expr inner) {
    Expr e = std::move(inner);
    if (p.sat_low)
      e = vast::ternary(vast::paren(vast::binary(v.expr(), "<", literal(p.low, v.width, v.is_signed))),
                        literal(min_raw(o), k, o.is_signed && whole), std::move(e));
    if (p.sat_high)
      e = vast::ternary(vast::paren(vast::binary(v.expr(), ">", literal(p.high, v.width, v.is_signed))),
                        literal(max_raw(o), k, o.is_signed && whole), std::move(e));
    return e;
  };
  if (p.shift < 0) {
    const int s = -p.shift;
    Expr body = k <= s ? literal(0, k, false) : shifted(x, k, s);
    return {std::nullopt, p.saturates() ? saturated(x, std::move(body)) : std::move(body)};
  }
  const int s = p.shift;
  const auto rounded = [&](int width) {
    Expr e = s == 0 ? cast(x, width) : floor_shift(x, s, width);
    if (p.round_bit) {
      // Bit s-1 of the operand; beyond a signed operand's width, its sign.
      const int bit = std::min(s - 1, x.width - 1);
      e = vast::binary(std::move(e), "+", vast::cast(width, vast::index(x.expr(), bit)));
    }
    return e;
  };
  if (!p.saturates()) return {std::nullopt, rounded(k)};
  if (s == 0) return {std::nullopt, saturated(x, cast(x, k))};  // the operand itself (whole: saturation reads it all)
  const Ref v{wire + "_v", p.compared.w, p.compared.is_signed};
  return {declaration(vast::NetKind::kWire, v.name, v.width, v.is_signed, rounded(v.width)), saturated(v, cast(v, k))};
}

// A product's low k bits. Signed when the product is (either operand can be negative), with an
// unsigned operand given a zero sign bit first: then every operand's extension to k bits is a
// sign extension, which Yosys' wreduce takes off again, so the multiplier sees the operands'
// own widths and a one-tile product maps to one DSP (mixing an unsigned operand into a signed
// product would make the extension opaque and the DSP count double).
vast::Expr product(const Node& n, int k, const std::vector<Ref>& ops) {
  const auto side = [&](const Ref& r) {
    if (!n.fmt.is_signed || r.is_signed || r.width >= k) return cast(r, k);
    return vast::cast(k, vast::signed_(vast::concat({vast::literal(1, 0, 'b'), r.expr()})));
  };
  return vast::binary(side(ops[0]), "*", side(ops[1]));
}

}  // namespace

vast::Expr literal(i128 raw, int width, bool is_signed) {
  if (width < 1 || width > 128) throw std::invalid_argument("literal: width " + std::to_string(width));
  return vast::literal(width, static_cast<u128>(raw), 'h', is_signed);
}

vast::Item declaration(vast::NetKind net, const std::string& name, int width, bool is_signed, std::optional<vast::Expr> init) {
  vast::Item d = net == vast::NetKind::kWire ? vast::wire(name, std::nullopt, std::move(init)) : vast::reg(name);
  d.is_signed = is_signed;
  if (width > 1 || is_signed) d.range = vast::bits(width);
  return d;
}

std::optional<vast::Range> port_range(int width) {
  if (width > 1) return vast::bits(width);
  return std::nullopt;
}

vast::Expr cast(const Ref& r, int width) { return r.width == width ? r.expr() : vast::cast(width, r.expr()); }

NodeCode node_code(const Graph& g, int id, int k, const std::vector<Ref>& ops, const std::string& wire) {
  const Node& n = g.node(id);
  const bool whole = k == n.fmt.w;
  const auto narrowed = [&](Expr e) { return whole ? e : vast::cast(k, std::move(e)); };
  const auto code = [](Expr e) { return NodeCode{std::nullopt, std::move(e)}; };
  switch (n.op) {
    case Op::kInput: return code(n.fmt.is_signed ? vast::signed_(vast::ref(n.port)) : vast::ref(n.port));
    case Op::kConst: return code(literal(n.value, k, n.fmt.is_signed && whole));
    case Op::kAdd:
    case Op::kSub: return code(add_sub(g, n, k, ops));
    case Op::kAddSub: return code(add_sub_one_adder(g, n, k, ops));
    case Op::kMul: return code(product(n, k, ops));
    // Parenthesised: Yosys 0.23 reads "-24'(x)" as a cast of size -24.
    case Op::kNeg: return code(vast::unary("-", vast::paren(cast(ops[0], k))));
    case Op::kScalePow2:
    case Op::kOutput: return code(cast(ops[0], k));
    case Op::kXor: return code(vast::binary(cast(ops[0], k), "^", cast(ops[1], k)));
    case Op::kSelect: return code(vast::ternary(ops[0].expr(), cast(ops[1], k), cast(ops[2], k)));
    case Op::kShl:
      return code(k <= n.amount ? literal(0, k, false) : vast::binary(cast(ops[0], k), "<<", vast::number(n.amount)));
    case Op::kShr: {
      if (n.amount >= n.fmt.w) return code(literal(0, k, false));
      Expr e = vast::binary(ops[0].expr(), ">>", vast::number(n.amount));
      return code(ops[0].width == k ? std::move(e) : vast::cast(k, std::move(e)));
    }
    case Op::kMin:
      return code(narrowed(vast::ternary(vast::paren(vast::binary(ops[1].expr(), "<", ops[0].expr())), ops[1].expr(), ops[0].expr())));
    case Op::kMax:
      return code(narrowed(vast::ternary(vast::paren(vast::binary(ops[0].expr(), "<", ops[1].expr())), ops[1].expr(), ops[0].expr())));
    case Op::kLt:
    case Op::kLe: {
      const std::optional<bool> known = known_compare(g, id);
      if (known) return code(literal(*known ? 1 : 0, 1, false));
      if (is_sign_test(g, id)) {  // the sign bit of the one signed operand
        const Ref& x = ops[n.op == Op::kLt ? 0 : 1];
        Expr sign = vast::index(vast::ref(x.name), x.width - 1);
        return code(n.op == Op::kLt ? std::move(sign) : vast::unary("!", std::move(sign)));
      }
      return code(compare(g, n, ops));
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
