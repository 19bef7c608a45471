#include "apps/testbench/accel_transaction.hpp"

#include "hls/update_datapath.hpp"

namespace mppi::tb {

namespace {

uvm::FieldFormat field_format(const hls::Format& f) {
  return {static_cast<unsigned>(f.w), f.f, f.is_signed};
}
std::uint64_t word(int64_t raw) { return static_cast<std::uint64_t>(raw); }

}  // namespace

int64_t signed_of(std::uint64_t v, int w) {
  v &= w >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << w) - 1;
  return w < 64 && ((v >> (w - 1)) & 1) != 0 ? static_cast<int64_t>(v) - (int64_t{1} << w) : static_cast<int64_t>(v);
}
std::uint64_t port_bits(int64_t raw, int w) {
  return static_cast<std::uint64_t>(raw) & (w >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << w) - 1);
}

std::vector<uvm::Field> AccelTransaction::fields() const {
  const hls::KernelFormats& f = kp->fmt;
  std::vector<std::uint64_t> u;
  for (int64_t r : u_out) u.push_back(word(r));
  return {{"u_out", field_format(f.control), u},
          {"u0_steer", field_format(f.control), {word(u0[0])}},
          {"u0_accel", field_format(f.control), {word(u0[1])}},
          {"j_min", field_format(f.cost), {word(j_min)}},
          {"weight_sum", field_format(f.weight_sum), {word(weight_sum)}},
          {"health", field_format(hls::health_format(f)), {word(health)}}};
}

StepOutput AccelTransaction::output_value() const {
  hls::KernelOutput o;
  o.u_next = u_out;
  o.u0 = u0;
  o.j_min = j_min;
  o.weight_sum = weight_sum;
  o.health = health;
  StepOutput s;
  const auto u = o.u_next_value(*kp);
  s.u_next.resize(kp->N, 2);
  for (int t = 0; t < kp->N; ++t) s.u_next.row(t) << u[2 * t], u[2 * t + 1];
  const auto u0v = o.u0_value(*kp);
  s.u0 << u0v[0], u0v[1];
  s.j_min = o.j_min_value(*kp);
  s.weight_sum = o.weight_sum_value(*kp);
  s.health = o.health_value(*kp);
  return s;
}

AccelTransaction expected_by_csim(const AccelTransaction& t, hls::KernelOutput* out) {
  hls::KernelOutput o = hls::run_kernel_fixed(*t.kp, t.in);
  AccelTransaction e = t;
  e.u_out = o.u_next;
  e.u0 = o.u0;
  e.j_min = o.j_min;
  e.weight_sum = o.weight_sum;
  e.health = o.health;
  for (std::uint64_t c : o.saturation.count) e.csim_saturations += c;
  if (out) *out = std::move(o);
  return e;
}

}  // namespace mppi::tb
