// The exhaustive U1 sweep of noise.v mutants (formal/u1_sweep.py builds this against its
// generated sweep_top.v): every m1 in [1, 2^24] through the original and every mutant at once,
// one per cycle. sweep_top compares, per mutant, its probe (the output of the function it lies
// in: -2 ln U1 at stage LN_STAGE or R at stage R_STAGE; MUTANT_STAGES lists each mutant's) and the
// data outputs (stage LATENCY) with the original's.
//
// Pass 1: one state per m1 (first word a = (m1 - 1) 2^8 + low, low from m1): which mutants' probe
// differs for which m1; the original's probes are checked against hls::neg2_ln and
// hls::sqrt_digit for every m1 (a wrong probe or stage fails the run). Pass 2: every m1 whose probe
// differs in some mutant, with all 256 low bytes of a (so every state with that m1, since
// xorshift32 is a bijection): which states give different outputs.
//
// Writes one line per mutant: index, m1 values with a differing probe, states with differing
// outputs, the first such state (or -), the first 64 m1 values with a differing probe, and per m1
// with differing outputs m1:MASK, the 256-bit mask (hex, bit `low`) of the low bytes of the first
// word a = xorshift32(state) that show it.
// Exit 0 done, 1 the original disagrees with hls.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "Vsweep_top.h"
#include "golden/noise.hpp"
#include "hls/kernel_params.hpp"
#include "hls/noise_datapath.hpp"
#include "verilated.h"

namespace {

constexpr uint32_t kM1Count = 1u << 24;
constexpr std::size_t kChecked = 64;

struct MutantResult {
  uint64_t probe_m1 = 0, out_states = 0;
  int64_t first_state = -1;
  std::vector<uint32_t> probe_m1_values;  // the first kChecked
  std::vector<uint32_t> killing_m1;                    // m1 values with differing outputs
  std::vector<std::array<uint64_t, 4>> killing_lows;   // per such m1: bit `low` set when the
                                                        // first word (m1 - 1) 2^8 + low shows it
};

class Sweep {
 public:
  Sweep() : model_(std::make_unique<Vsweep_top>(&context_)) {}
  // Drives `states` one per cycle; as each state's values reach a stage (after the edge t, stage
  // s holds the state driven at t - s + 1), calls ln(index, the original's -2 ln U1), r(index, its
  // R), probe(index, mutant) when that mutant's probe differs, and out(index, diff bits).
  template <class LnFn, class RFn, class ProbeFn, class OutFn>
  void run(const std::vector<uint32_t>& states, LnFn ln, RFn r, ProbeFn probe, OutFn out) {
    static constexpr int kStages[MUTANTS] = {MUTANT_STAGES};
    const int64_t n = static_cast<int64_t>(states.size());
    if (n == 0) return;
    for (int64_t t = 0; t < n + LATENCY; ++t) {
      model_->state = states[static_cast<std::size_t>(t < n ? t : 0)];
      model_->clk = 0;
      model_->eval();
      model_->clk = 1;
      model_->eval();
      auto at = [&](int stage) { return t - stage + 1 >= 0 && t - stage + 1 < n; };
      if (at(LN_STAGE)) ln(t - LN_STAGE + 1, static_cast<uint64_t>(model_->ref_neg2_ln));
      if (at(R_STAGE)) r(t - R_STAGE + 1, static_cast<uint64_t>(model_->ref_sqrt_digit));
      const uint64_t diff = model_->probe_diff;
      for (int k = 0; diff != 0 && k < MUTANTS; ++k)
        if (((diff >> k) & 1u) != 0 && at(kStages[k])) probe(t - kStages[k] + 1, k);
      if (at(LATENCY)) out(t - LATENCY + 1, static_cast<uint64_t>(model_->out_diff));
    }
  }

 private:
  VerilatedContext context_;
  std::unique_ptr<Vsweep_top> model_;
};

uint32_t state_for(uint32_t m1, uint32_t low) { return mppi::noise::xorshift32_inverse(((m1 - 1u) << 8) | low); }

}  // namespace

int main() {
  using namespace mppi;
  hls::KernelParams kp;
  kp.fmt = hls::make_formats({});
  kp.validate();
  const hls::Format u1f = hls::u1_format(), lnf = hls::neg2ln_format(kp.fmt);
  std::vector<MutantResult> r(MUTANTS);
  std::vector<uint32_t> states(kM1Count);
  for (uint32_t i = 0; i < kM1Count; ++i) states[i] = state_for(i + 1u, (i * 0x9Du) & 0xFFu);
  Sweep sweep;
  uint64_t ref_mismatch = 0;
  std::vector<hls::Fixed> ln(kM1Count);  // hls's -2 ln U1 per m1, for the check of R
  auto mismatch = [&](const char* what, uint32_t m1, uint64_t rtl, int64_t want) {
    if (static_cast<uint64_t>(want) == rtl) return;
    if (ref_mismatch++ < 5)
      std::fprintf(stderr, "u1_sweep: m1 %u: the original's %s is 0x%llx, hls gives 0x%llx\n", m1, what,
                   static_cast<unsigned long long>(rtl), static_cast<unsigned long long>(want));
  };
  // Pass 2 runs the first kChecked m1 values of each mutant whose probe differs: a verdict needs
  // one killing state, or all of them checked (u1_sweep.py: unproven when more differ).
  std::vector<uint32_t> differing;
  sweep.run(
      states,
      [&](int64_t i, uint64_t rtl) {
        const uint32_t m1 = static_cast<uint32_t>(i) + 1u;
        ln[static_cast<std::size_t>(i)] = hls::neg2_ln(hls::Fixed{static_cast<int64_t>(m1), u1f}, kp.fmt.ln_iterations, lnf);
        mismatch("-2 ln U1", m1, rtl, ln[static_cast<std::size_t>(i)].raw);
      },
      [&](int64_t i, uint64_t rtl) {
        mismatch("R", static_cast<uint32_t>(i) + 1u, rtl, hls::sqrt_digit(ln[static_cast<std::size_t>(i)], kp.fmt.radius).raw);
      },
      [&](int64_t i, int k) {
        const uint32_t m1 = static_cast<uint32_t>(i) + 1u;
        if (r[k].probe_m1_values.size() < kChecked) {
          r[k].probe_m1_values.push_back(m1);
          differing.push_back(m1);
        }
        ++r[k].probe_m1;
      },
      [](int64_t, uint64_t) {});
  if (ref_mismatch != 0) {
    std::fprintf(stderr, "u1_sweep: the original's probes differ from hls for %llu m1 values\n",
                 static_cast<unsigned long long>(ref_mismatch));
    return 1;
  }
  std::sort(differing.begin(), differing.end());
  differing.erase(std::unique(differing.begin(), differing.end()), differing.end());
  std::fprintf(stderr, "u1_sweep: pass 1: %u m1 values, probes checked against hls; %zu differ in some mutant\n", kM1Count,
               differing.size());
  std::vector<uint32_t> all;
  for (uint32_t m1 : differing)
    for (uint32_t low = 0; low < 256; ++low) all.push_back(state_for(m1, low));
  sweep.run(
      all, [](int64_t, uint64_t) {}, [](int64_t, uint64_t) {}, [](int64_t, int) {},
      [&](int64_t i, uint64_t diff) {
        const uint32_t m1 = differing[static_cast<std::size_t>(i / 256)], low = static_cast<uint32_t>(i % 256);
        for (int k = 0; k < MUTANTS; ++k)
          if ((diff >> k) & 1u) {
            if (r[k].first_state < 0) r[k].first_state = all[static_cast<std::size_t>(i)];
            if (r[k].killing_m1.empty() || r[k].killing_m1.back() != m1) {
              r[k].killing_m1.push_back(m1);
              r[k].killing_lows.push_back({});
            }
            r[k].killing_lows.back()[low / 64] |= uint64_t{1} << (low % 64);
            ++r[k].out_states;
          }
      });
  for (int k = 0; k < MUTANTS; ++k) {
    std::printf("%d\t%llu\t%llu\t", k, static_cast<unsigned long long>(r[k].probe_m1),
                static_cast<unsigned long long>(r[k].out_states));
    if (r[k].first_state < 0)
      std::printf("-");
    else
      std::printf("0x%08llx", static_cast<unsigned long long>(r[k].first_state));
    std::printf("\t");
    for (std::size_t j = 0; j < r[k].probe_m1_values.size(); ++j) std::printf("%s%u", j ? "," : "", r[k].probe_m1_values[j]);
    std::printf("\t");
    for (std::size_t j = 0; j < r[k].killing_m1.size(); ++j) {
      const auto& m = r[k].killing_lows[j];
      std::printf("%s%u:%016llx%016llx%016llx%016llx", j ? "," : "", r[k].killing_m1[j], static_cast<unsigned long long>(m[3]),
                  static_cast<unsigned long long>(m[2]), static_cast<unsigned long long>(m[1]),
                  static_cast<unsigned long long>(m[0]));
    }
    std::printf("\n");
  }
  return 0;
}
