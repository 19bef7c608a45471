// The simulation half of formal/cut_sweep.py: every value of the cut, one per cycle, into the
// original and the mutant (sweep_top.v: both cut modules on one `sweep_cut` input, `diff` high
// when their observed wires differ). The cone from the cut to the observed wire is feed-forward
// with DELAY registers on every path (cut_sweep.py checks it with yosys), so `diff` in cycle
// t + DELAY belongs to the value fed in cycle t.
//   Output: "differ<TAB>value" for the first differing values (at most 8), then "values<TAB>N"
//   and "differing<TAB>M".
#include <cstdint>
#include <cstdio>
#include <vector>

#include "Vsweep_top.h"

#ifndef CUT_BITS
#error "CUT_BITS (the cut's width) is required"
#endif
#ifndef DELAY
#error "DELAY (registers from the cut to the observed wire) is required"
#endif

int main() {
  static_assert(CUT_BITS >= 1 && CUT_BITS <= 24, "a cut of 1 to 24 bits");
  Vsweep_top top;
  const std::uint64_t values = 1ULL << CUT_BITS;
  std::vector<std::uint32_t> fed(DELAY + 1, 0);  // the value fed DELAY cycles ago, by cycle mod DELAY + 1
  std::uint64_t differing = 0;
  int printed = 0;
  top.clk = 0;
  for (std::uint64_t t = 0; t < values + DELAY; ++t) {
    const std::uint32_t v = static_cast<std::uint32_t>(t < values ? t : 0);
    top.sweep_cut = v;
    fed[t % (DELAY + 1)] = v;
    top.eval();  // combinational: the diff of the value fed DELAY cycles ago (or now, DELAY 0)
    if (t >= DELAY && top.diff) {
      const std::uint32_t at = fed[(t - DELAY) % (DELAY + 1)];
      ++differing;
      if (printed++ < 8) std::printf("differ\t0x%X\n", at);
    }
    top.clk = 1;
    top.eval();
    top.clk = 0;
    top.eval();
  }
  std::printf("values\t%llu\ndiffering\t%llu\n", static_cast<unsigned long long>(values),
              static_cast<unsigned long long>(differing));
  return 0;
}
