// The generated top level mppi_accel (rtl_gen/codegen/accelerator.hpp, in the build tree), Verilated at
// profile ci (K = 64, N = 8, P = 2) and paper (K = 512, N = 16, P = 4), driven through its
// ap_ctrl_hs and ap_memory ports like a Vitis kernel: the testbench serves x0, u_in and xref
// with read latency 1, collects the u_out writes and the scalars at ap_done, and requires them
// bit for bit equal to hls::run_kernel_fixed for the same quantised inputs: random plausible
// inputs at both profiles, and recorded transactions (vectors/transactions) at paper. The measured
// ap_start -> ap_done cycles must equal the generator's count and be near the latency model.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "apps/csim/csim_controller.hpp"
#include "hls/kernel.hpp"
#include "vectors/transaction_file.hpp"
#include "verilator/accel_model.hpp"

using namespace mppi;

namespace {

// Two's complement bits of raw in width w, and back.
uint64_t bits(int64_t raw, int w) { return static_cast<uint64_t>(raw) & ((w >= 64 ? 0 : (uint64_t{1} << w)) - 1); }
int64_t signed_of(uint64_t v, int w) {
  return ((v >> (w - 1)) & 1) != 0 ? static_cast<int64_t>(v) - (int64_t{1} << w) : static_cast<int64_t>(v);
}

hls::KernelParams params(int K, int N, int P) {
  hls::KernelParams kp;  // the generator's: hls defaults with K, N, P (rtl_gen/CMakeLists.txt)
  kp.K = K;
  kp.N = N;
  kp.P = P;
  kp.fmt = hls::make_formats({});
  kp.validate();
  return kp;
}

// A plausible control step: a car somewhere on the map, a reference ahead of it along its
// heading at about its speed, a control sequence inside the limits; any seed and noise step.
hls::KernelInput random_input(const hls::KernelParams& kp, std::mt19937_64& rng) {
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const double pi = 3.14159265358979323846;
  const std::array<double, 4> x0{U(-200, 200), U(-200, 200), U(-pi, pi), U(0, 15)};
  std::vector<double> u, xref;
  for (int t = 0; t < kp.N; ++t) {
    u.push_back(U(-0.9, 0.9) * kp.steer_max);
    u.push_back(U(-0.9, 0.9) * kp.accel_max);
  }
  const double v_ref = x0[3] + U(-3, 3);
  for (int t = 0; t < kp.N; ++t) {
    const double s = v_ref * kp.dt * (t + 1);
    const double yaw = x0[2] + U(-0.2, 0.2);
    xref.push_back(x0[0] + s * std::cos(yaw) + U(-1, 1));
    xref.push_back(x0[1] + s * std::sin(yaw) + U(-1, 1));
    xref.push_back(yaw);
    xref.push_back(v_ref);
  }
  return hls::quantise_input(kp, x0, u, xref, static_cast<uint32_t>(rng()), static_cast<uint32_t>(rng() % 100000));
}

struct Result {
  std::vector<int64_t> u_out;
  std::vector<int> writes;  // per address
  int64_t j_min = 0, weight_sum = 0, health = 0;
  std::array<int64_t, 2> u0{};
  long long cycles = 0;
};

// A hand-written driver (not uvm_lite's, which apps/testbench uses): two independent
// testbenches agreeing is part of the evidence.
class Bench {
 public:
  Bench(const hls::KernelParams& kp, vl::AccelModel& model) : kp_(kp), model_(model), m_(&model.pins()) {
    m_->ap_start = 0;
    model_.reset(3);
    tick(nullptr, nullptr);
  }

  Result run(const hls::KernelInput& in) {
    const hls::KernelFormats& f = kp_.fmt;
    const int XW = std::max({f.pos.w, f.yaw.w, f.vel.w});
    // The arrays as the host lays them out (ACCELERATOR.md): every word its own format's raw
    // integer, sign-extended to the port width.
    Memories mem;
    for (int64_t r : in.x0) mem.x0.push_back(bits(r, XW));
    for (int64_t r : in.u) mem.u.push_back(bits(r, f.control.w));
    for (int64_t r : in.xref) mem.xref.push_back(bits(r, XW));
    Result res;
    res.u_out.assign(static_cast<std::size_t>(2 * kp_.N), 0);
    res.writes.assign(static_cast<std::size_t>(2 * kp_.N), 0);
    EXPECT_TRUE(m_->ap_idle);
    m_->seed = in.seed;
    m_->step = in.step;
    m_->ap_start = 1;
    const long long limit = 100000;
    while (res.cycles < limit) {
      tick(&mem, &res);
      ++res.cycles;
      m_->ap_start = 0;  // sampled by the first edge (the module was idle)
      if (m_->ap_done) break;
    }
    EXPECT_LT(res.cycles, limit) << "no ap_done";
    EXPECT_TRUE(m_->ap_ready);
    EXPECT_TRUE(m_->j_min_ap_vld && m_->weight_sum_ap_vld && m_->health_ap_vld);
    res.j_min = signed_of(m_->j_min, f.cost.w);
    res.weight_sum = static_cast<int64_t>(m_->weight_sum);
    res.health = static_cast<int64_t>(m_->health);
    res.u0 = {signed_of(m_->u0_steer, f.control.w), signed_of(m_->u0_accel, f.control.w)};
    tick(nullptr, nullptr);  // back to idle
    EXPECT_TRUE(m_->ap_idle);
    EXPECT_FALSE(m_->ap_done);
    return res;
  }

 private:
  struct Memories {
    std::vector<uint64_t> x0, u, xref;
  };
  // One clock: the ports' requests seen before the edge are served after it (read latency 1);
  // a write is taken at the edge.
  void tick(const Memories* mem, Result* res) {
    const bool x0_ce = m_->x0_ce0, u_ce = m_->u_in_ce0, xref_ce = m_->xref_ce0;
    const std::size_t x0_a = m_->x0_address0, u_a = m_->u_in_address0, xref_a = m_->xref_address0;
    if (res && m_->u_out_ce0 && m_->u_out_we0) {
      const std::size_t a = m_->u_out_address0;
      EXPECT_LT(a, res->u_out.size());
      if (a < res->u_out.size()) {
        res->u_out[a] = signed_of(m_->u_out_d0, kp_.fmt.control.w);
        ++res->writes[a];
      }
    }
    model_.posedge();
    if (mem) {
      if (x0_ce) m_->x0_q0 = mem->x0.at(x0_a);
      if (u_ce) m_->u_in_q0 = mem->u.at(u_a);
      if (xref_ce) m_->xref_q0 = mem->xref.at(xref_a);
    }
    model_.settle();
  }

  hls::KernelParams kp_;
  vl::AccelModel& model_;
  vl::AccelPins* m_;
};

void check_inputs(vl::AccelModel& model, const hls::KernelParams& kp, const std::vector<hls::KernelInput>& inputs) {
  const vl::AccelInfo& info = model.info();
  Bench bench(kp, model);
  for (std::size_t n = 0; n < inputs.size(); ++n) {
    const hls::KernelInput& in = inputs[n];
    const hls::KernelOutput want = hls::run_kernel_fixed(kp, in);
    const Result got = bench.run(in);
    for (int i = 0; i < 2 * kp.N; ++i) {
      EXPECT_EQ(got.writes[static_cast<std::size_t>(i)], 1) << "u_out[" << i << "] writes, transaction " << n;
      EXPECT_EQ(got.u_out[static_cast<std::size_t>(i)], want.u_next[static_cast<std::size_t>(i)])
          << "u_out[" << i << "], transaction " << n;
    }
    EXPECT_EQ(got.u0[0], want.u0[0]) << "transaction " << n;
    EXPECT_EQ(got.u0[1], want.u0[1]) << "transaction " << n;
    EXPECT_EQ(got.j_min, want.j_min) << "transaction " << n;
    EXPECT_EQ(got.weight_sum, want.weight_sum) << "transaction " << n;
    EXPECT_EQ(got.health, want.health) << "transaction " << n;
    // The FSM's own count exactly; the latency model (ACCELERATOR.md) within a few cycles.
    EXPECT_EQ(got.cycles, info.cycles) << "transaction " << n;
    EXPECT_LE(std::llabs(got.cycles - info.model_cycles), 3) << "transaction " << n;
    if (n == 0) {
      std::printf("transaction 0: j_min %lld, weight_sum %lld, health %lld, u0 %lld %lld\n",
                  static_cast<long long>(got.j_min), static_cast<long long>(got.weight_sum),
                  static_cast<long long>(got.health), static_cast<long long>(got.u0[0]), static_cast<long long>(got.u0[1]));
      std::printf("K=%d N=%d P=%d G=%d: measured %lld cycles ap_start -> ap_done, generator %lld, latency model %lld\n",
                  kp.K, kp.N, kp.P, info.G, got.cycles, info.cycles, info.model_cycles);
    }
    if (::testing::Test::HasFailure()) return;  // one transaction's report is enough
  }
}

void check_profile(const std::string& design, int transactions, uint64_t rng_seed) {
  const auto model = vl::load_accel_model(vl::accel_plugin_path(design));
  const vl::AccelInfo& info = model->info();
  const hls::KernelParams kp = params(info.K, info.N, info.P);
  std::mt19937_64 rng(rng_seed);
  std::vector<hls::KernelInput> inputs;
  for (int n = 0; n < transactions; ++n) inputs.push_back(random_input(kp, rng));
  check_inputs(*model, kp, inputs);
}

TEST(RtlAccel, CiBitExact) { check_profile("ci", 50, 20261213); }
TEST(RtlAccel, PaperBitExact) { check_profile("paper", 10, 7); }

}  // namespace

namespace {

// Recorded closed-loop steps (paper profile) through the same bridge as the C simulation's
// controller; the generated paper module has hls::KernelParams' defaults, which must be what
// the recorded parameters give (checked: the bits would differ otherwise, and the sizes here).
TEST(RtlAccel, PaperRecorded) {
  const auto file = vectors::load_transactions(std::string(MPPI_VECTORS_DIR) + "/transactions/track1_start00.txt");
  const auto model = vl::load_accel_model(vl::accel_plugin_path("paper"));
  const hls::KernelParams kp = kernel_params(file.params, model->info().P);
  ASSERT_EQ(kp.K, model->info().K);
  ASSERT_EQ(kp.N, model->info().N);
  std::vector<hls::KernelInput> inputs;
  for (std::size_t i = 0; i < file.transactions.size() && inputs.size() < 10; ++i)
    inputs.push_back(kernel_input(kp, file.transactions[i].in));
  ASSERT_GE(inputs.size(), 2u);
  check_inputs(*model, kp, inputs);
}

}  // namespace
