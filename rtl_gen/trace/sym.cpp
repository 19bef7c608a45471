// The Sym overloads: each emits the nodes whose evaluation is the Fixed operation's result.
#include "rtl_gen/trace/sym.hpp"

#include <stdexcept>

#include "hls/word_ops.hpp"

namespace mppi::rtl {
namespace {

Graph& graph_of(const Sym& a, const Sym& b) {
  Graph& g = graph_of(a);
  if (&graph_of(b) != &g) throw std::logic_error("Sym: operands from different graphs");
  return g;
}

Sym value(Graph& g, int id) { return Sym{&g, id, g.node(id).fmt}; }

void require_same(const char* op, const Sym& a, const Sym& b) {
  if (!(a.fmt == b.fmt)) hls::format_mismatch(op, a.fmt, b.fmt);
}

}  // namespace

Graph& graph_of(const Sym& v) {
  if (v.graph == nullptr || v.id < 0) throw std::logic_error("Sym: value used before it was assigned");
  return *v.graph;
}

Sym input(std::string port, Format fmt) {
  Graph& g = require_current_graph("input");
  return value(g, g.input(std::move(port), fmt));
}

void output(std::string port, const Sym& v) { graph_of(v).output(std::move(port), v.id); }

const Sym& name(const Sym& v, const char* label) {
  graph_of(v).set_label(v.id, label);
  return v;
}

// add/sub/mul/neg: the exact operation, then the one resize (as the Fixed overloads).
Sym add(const Sym& a, const Sym& b, Format out, Round r, Overflow o) {
  Graph& g = graph_of(a, b);
  return value(g, g.resize(g.add(a.id, b.id), out, r, o));
}

Sym sub(const Sym& a, const Sym& b, Format out, Round r, Overflow o) {
  Graph& g = graph_of(a, b);
  return value(g, g.resize(g.sub(a.id, b.id), out, r, o));
}

Sym mul(const Sym& a, const Sym& b, Format out, Round r, Overflow o) {
  Graph& g = graph_of(a, b);
  return value(g, g.resize(g.mul(a.id, b.id), out, r, o));
}

Sym neg(const Sym& a, Format out, Overflow o) {
  Graph& g = graph_of(a);
  return value(g, g.resize(g.neg(a.id), out, hls::kT, o));
}

Sym resize(const Sym& a, Format out, Round r, Overflow o) {
  Graph& g = graph_of(a);
  return value(g, g.resize(a.id, out, r, o));
}

Sym scale_pow2(const Sym& a, int n) {
  Graph& g = graph_of(a);
  return value(g, g.scale_pow2(a.id, n));
}

SymBool lt(const Sym& a, const Sym& b) {
  Graph& g = graph_of(a, b);
  return SymBool{&g, g.lt(a.id, b.id)};
}

SymBool le(const Sym& a, const Sym& b) {
  Graph& g = graph_of(a, b);
  return SymBool{&g, g.le(a.id, b.id)};
}

Sym select(const SymBool& c, const Sym& a, const Sym& b) {
  Graph& g = graph_of(a, b);
  if (c.graph != &g || c.id < 0) throw std::logic_error("select: condition from another graph");
  return value(g, g.select(c.id, a.id, b.id));
}

Sym select(bool c, const Sym& a, const Sym& b) {
  require_same("select", a, b);
  return c ? a : b;
}

Sym min(const Sym& a, const Sym& b) {
  Graph& g = graph_of(a, b);
  return value(g, g.min(a.id, b.id));
}

Sym max(const Sym& a, const Sym& b) {
  Graph& g = graph_of(a, b);
  return value(g, g.max(a.id, b.id));
}

// Fixed's clamp is (a < lo) ? lo : (hi < a ? hi : a), and the inner choice is min(a, hi).
Sym clamp(const Sym& a, const Sym& lo, const Sym& hi) {
  require_same("clamp", a, lo);
  require_same("clamp", a, hi);
  Graph& g = graph_of(a, lo);
  if (&graph_of(hi) != &g) throw std::logic_error("clamp: operands from different graphs");
  return value(g, g.select(g.lt(a.id, lo.id), lo.id, g.min(a.id, hi.id)));
}

Sym constant(double v, Format fmt, const Sym*) {
  Graph& g = require_current_graph("num<Sym>");
  return value(g, g.constant(hls::from_double(v, fmt).raw, fmt));  // the Fixed constant's bits
}

Sym bxor(const Sym& a, const Sym& b) {
  Graph& g = graph_of(a, b);
  return value(g, g.bxor(a.id, b.id));
}

Sym shl(const Sym& a, int n) {
  Graph& g = graph_of(a);
  return value(g, g.shl(a.id, n));
}

Sym shr(const Sym& a, int n) {
  Graph& g = graph_of(a);
  return value(g, g.shr(a.id, n));
}

Sym wxor(const Sym& a, const Sym& b) { return bxor(a, b); }
Sym wshl(const Sym& a, int n) { return shl(a, n); }
Sym wshr(const Sym& a, int n) { return shr(a, n); }
Sym wadd(const Sym& a, const Sym& b) { return add(a, b, hls::kWord, hls::kT, hls::kWrap); }
Sym wmul(const Sym& a, const Sym& b) { return mul(a, b, hls::kWord, hls::kT, hls::kWrap); }

// raw == 0. For an unsigned word that is raw <= 0; a signed value also needs 0 <= raw.
SymBool wzero(const Sym& a) {
  Graph& g = graph_of(a);
  const int zero = g.constant(0, a.fmt);
  const int below = g.le(a.id, zero);
  if (!a.fmt.is_signed) return SymBool{&g, below};
  return SymBool{&g, g.select(below, g.le(zero, a.id), g.constant(0, kBit))};
}

Sym wselect(const SymBool& c, const Sym& a, const Sym& b) { return select(c, a, b); }

Sym wconst(uint32_t v, const Sym*) {
  Graph& g = require_current_graph("word<Sym>");
  return value(g, g.constant(v, hls::kWord));
}

// Fixed relabels the raw integer with `fmt`. Here: the same relabelling (ScalePow2), then, if
// `fmt` is narrower, dropping the bits above it (a wrapping resize at the same fraction count).
// The two agree whenever the raw fits `fmt`, which is when the Fixed value is a valid one.
Sym as_fraction(const Sym& w, Format fmt) {
  Graph& g = graph_of(w);
  int id = g.scale_pow2(w.id, w.fmt.f - fmt.f);
  if (!(g.node(id).fmt == fmt)) id = g.resize(id, fmt, hls::kT, hls::kWrap);
  return value(g, id);
}

Sym wrap(const Sym& a, Format fmt) { return resize(a, fmt, hls::kT, hls::kWrap); }

}  // namespace mppi::rtl
