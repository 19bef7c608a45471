#include "apps/csim/csim_accuracy.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mppi {

Tolerance kernel_tolerance(const hls::KernelParams& kp) {
  const hls::KernelFormats& f = kp.fmt;
  const double lsb_c = std::ldexp(1.0, -f.control.f), lsb_p = std::ldexp(1.0, -f.pos.f);
  const double lsb_j = std::ldexp(1.0, -f.cost.f), lsb_w = std::ldexp(1.0, -f.weight.f);
  const double e_c = std::ldexp(1.0, -f.cordic_iterations);
  const double q_max = std::max(*std::max_element(kp.Q.begin(), kp.Q.end()), *std::max_element(kp.Qf.begin(), kp.Qf.end()));
  const double dpos = 2 * lsb_p + 0.25 * e_c;
  const double dj = kp.N * (2 * q_max * 1.0 * dpos + 12 * lsb_j);
  const double weight_rel = dj / kp.lambda + 4 * lsb_w;
  Tolerance t{};
  double q_sum = 0;
  const std::array<double, 4> q_first = hls::step_weights(kp, 0), q_last = hls::step_weights(kp, kp.N - 1);
  for (std::size_t i = 0; i < 4; ++i) q_sum += std::max(q_first[i], q_last[i]);
  const double delta = kp.N * dpos;
  t.j_sqrt_coeff = 2 * delta * std::sqrt(kp.N * q_sum);
  t.j_const = kp.N * (q_sum * delta * delta + 12 * lsb_j);
  for (int i = 0; i < 2; ++i) {
    const double sigma = kp.sigma[static_cast<std::size_t>(i)];
    t.du[i] = sigma * (12 * lsb_c + 6 * e_c) + weight_rel * 5.8 * sigma + 8 * lsb_c;
  }
  return t;
}

CsimAccuracy measure_accuracy(const std::vector<vectors::TransactionFile>& files, const Params& p,
                              const hls::KernelFormats& fmt, CsimController::Arithmetic arithmetic, int lanes) {
  std::vector<const Transaction*> all;
  for (const auto& f : files)
    for (const auto& t : f.transactions) all.push_back(&t);
  const int n = static_cast<int>(all.size());
  CsimAccuracy acc;
  acc.transactions = n;
  const Tolerance tol = kernel_tolerance(kernel_params(p, lanes, fmt));
  double sum[2] = {0, 0};
  long long count = 0;
#pragma omp parallel
  {
    CsimController csim(p, lanes, arithmetic, fmt);
    CsimAccuracy local;
    double local_sum[2] = {0, 0};
    long long local_count = 0;
#pragma omp for schedule(dynamic, 4)
    for (int i = 0; i < n; ++i) {
      const Transaction& t = *all[static_cast<std::size_t>(i)];
      const StepOutput out = csim.solve(t.in);
      for (int c = 0; c < 2; ++c) {
        auto visit = [&](double a, double b) {
          const double d = std::fabs(a - b);
          local.max_du[c] = std::max(local.max_du[c], d);
          local_sum[c] += d;
        };
        for (int r = 0; r < out.u_next.rows(); ++r) visit(out.u_next(r, c), t.out.u_next(r, c));
        visit(out.u0[c], t.out.u0[c]);
      }
      local_count += out.u_next.rows() + 1;
      local.max_dj = std::max(local.max_dj, std::fabs(out.j_min - t.out.j_min));
      local.max_dj_ratio = std::max(local.max_dj_ratio, std::fabs(out.j_min - t.out.j_min) / tol.j(t.out.j_min));
    }
#pragma omp critical
    {
      for (int c = 0; c < 2; ++c) {
        acc.max_du[c] = std::max(acc.max_du[c], local.max_du[c]);
        sum[c] += local_sum[c];
      }
      count += local_count;
      acc.max_dj = std::max(acc.max_dj, local.max_dj);
      acc.max_dj_ratio = std::max(acc.max_dj_ratio, local.max_dj_ratio);
      for (int k = 0; k < static_cast<int>(hls::SignalClass::kCount); ++k)
        acc.saturation.count[k] += csim.saturation_total().count[k];
    }
  }
  for (int c = 0; c < 2; ++c) acc.mean_du[c] = count ? sum[c] / static_cast<double>(count) : 0.0;
  return acc;
}

}  // namespace mppi
