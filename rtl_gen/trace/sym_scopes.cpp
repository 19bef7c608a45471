// The name-scope wrappers of sym.hpp: a NameScope around the hls template of the same name.
#include "hls/math_functions.hpp"
#include "hls/noise_datapath.hpp"
#include "hls/rollout_datapath.hpp"
#include "hls/update_datapath.hpp"
#include "rtl_gen/trace/sym.hpp"

namespace mppi::rtl {

void cordic_sincos(const Sym& turns, int iterations, Format out, Sym& sin_out, Sym& cos_out) {
  NameScope scope(graph_of(turns), "cordic_sincos");
  hls::cordic_sincos<Sym>(turns, iterations, out, sin_out, cos_out);
}

Sym neg2_ln(const Sym& u, int iterations, Format out) {
  NameScope scope(graph_of(u), "neg2_ln");
  return hls::neg2_ln<Sym>(u, iterations, out);
}

Sym sqrt_digit(const Sym& x, Format out) {
  NameScope scope(graph_of(x), "sqrt_digit");
  return hls::sqrt_digit<Sym>(x, out);
}

Sym exp_neg(const Sym& z, int iterations, Format out) {
  NameScope scope(graph_of(z), "exp_neg");
  return hls::exp_neg<Sym>(z, iterations, out);
}

Sym divide(const Sym& a, const Sym& b, Format out) { return divide(a, b, out, hls::divide_default_operands(out)); }

Sym divide(const Sym& a, const Sym& b, Format out, Format operands) {
  NameScope scope(graph_of(a), "divide");
  return hls::divide<Sym>(a, b, out, operands);
}

Sym fmix32(Sym h) {
  NameScope scope(graph_of(h), "fmix32");
  return hls::fmix32<Sym>(h);
}

Sym xorshift32(Sym& s) {
  NameScope scope(graph_of(s), "xorshift32");
  return hls::xorshift32<Sym>(s);
}

Sym turns_difference(const Sym& a, const Sym& b, Format yaw_fmt) {
  NameScope scope(graph_of(a), "turns_difference");
  return hls::turns_difference<Sym>(a, b, yaw_fmt);
}

Sym normalise(const hls::KernelParams& kp, const Sym& weighted_sum, const Sym& reciprocal) {
  NameScope scope(graph_of(weighted_sum), "normalise");
  return hls::normalise<Sym>(kp, weighted_sum, reciprocal);
}

}  // namespace mppi::rtl
