// The tracing number type: running the hls datapath templates with T = W = Sym records their
// dataflow graph instead of computing. Every overload of number_ops.hpp, word_ops.hpp and
// modular.hpp that the datapaths use is here (found by argument-dependent lookup), and emits
// the nodes that reproduce the Fixed result exactly: an operation with a result format is the
// exact IR operation followed by one Resize, as in Fixed (hls/FIXED.md).
#pragma once

#include <cstdint>
#include <string>

#include "hls/number_ops.hpp"
#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/trace/trace_scope.hpp"

namespace mppi::hls {
struct KernelParams;
}

namespace mppi::rtl {

// A traced value: a node of a graph, with its format. Default-constructed: no node yet (so
// datapath code may declare `T s, c;` before assigning).
struct Sym {
  Graph* graph = nullptr;
  int id = -1;
  Format fmt{};
};

// A traced comparison result (a u1.0 node). Deliberately not convertible to bool: C++ control
// flow on a traced value does not compile, it has to be a select.
struct SymBool {
  Graph* graph = nullptr;
  int id = -1;
};

// The graph a traced value belongs to (std::logic_error for a default-constructed Sym).
Graph& graph_of(const Sym& v);

// Ports of the graph being traced (current_graph()).
Sym input(std::string port, Format fmt);
void output(std::string port, const Sym& v);
// Labels v's node ("rollout.x"), returns v: usable from datapath code (hls has the identity).
const Sym& name(const Sym& v, const char* label);

// ---- number_ops.hpp ---------------------------------------------------------------------------
Sym add(const Sym& a, const Sym& b, Format out, Round r = hls::kT, Overflow o = hls::kSat);
Sym sub(const Sym& a, const Sym& b, Format out, Round r = hls::kT, Overflow o = hls::kSat);
Sym mul(const Sym& a, const Sym& b, Format out, Round r = hls::kT, Overflow o = hls::kSat);
Sym neg(const Sym& a, Format out, Overflow o = hls::kSat);
Sym resize(const Sym& a, Format out, Round r, Overflow o);
Sym scale_pow2(const Sym& a, int n);
SymBool lt(const Sym& a, const Sym& b);
SymBool le(const Sym& a, const Sym& b);
Sym select(const SymBool& c, const Sym& a, const Sym& b);
Sym select(bool c, const Sym& a, const Sym& b);  // a configuration-time choice: no node
Sym min(const Sym& a, const Sym& b);
Sym max(const Sym& a, const Sym& b);
Sym clamp(const Sym& a, const Sym& lo, const Sym& hi);
Sym constant(double v, Format fmt, const Sym*);  // num<Sym>(v, fmt): from_double, in the current graph
Sym bxor(const Sym& a, const Sym& b);
Sym shl(const Sym& a, int n);
Sym shr(const Sym& a, int n);

// ---- word_ops.hpp -----------------------------------------------------------------------------
Sym wxor(const Sym& a, const Sym& b);
Sym wshl(const Sym& a, int n);
Sym wshr(const Sym& a, int n);
Sym wadd(const Sym& a, const Sym& b);
Sym wmul(const Sym& a, const Sym& b);
SymBool wzero(const Sym& a);
Sym wselect(const SymBool& c, const Sym& a, const Sym& b);
Sym wconst(uint32_t v, const Sym*);  // word<Sym>(v), in the current graph
Sym as_fraction(const Sym& w, Format fmt);

// ---- modular.hpp ------------------------------------------------------------------------------
Sym wrap(const Sym& a, Format fmt);

// ---- Name scopes for the hls functions --------------------------------------------------------
// Found before the hls templates (a non-template is the better match), each opens a NameScope
// named after the function and runs the hls template itself: nodes are then named
// "rollout.cordic_sincos_1.add" without the hls code knowing. Defined in sym_scopes.cpp.
void cordic_sincos(const Sym& turns, int iterations, Format out, Sym& sin_out, Sym& cos_out);
Sym neg2_ln(const Sym& u, int iterations, Format out);
Sym sqrt_digit(const Sym& x, Format out);
Sym exp_neg(const Sym& z, int iterations, Format out);
Sym divide(const Sym& a, const Sym& b, Format out);
Sym divide(const Sym& a, const Sym& b, Format out, Format operands);
Sym fmix32(Sym h);
Sym xorshift32(Sym& s);
Sym turns_difference(const Sym& a, const Sym& b, Format yaw_fmt);
Sym normalise(const hls::KernelParams& kp, const Sym& weighted_sum, const Sym& reciprocal);

}  // namespace mppi::rtl
