#include "apps/testbench/test_setup.hpp"

#include <algorithm>
#include <random>

namespace mppi::tb {

namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace

TestSetup test_setup(const RegressionOptions& o, const std::string& test, std::size_t transactions) {
  TestSetup s;
  s.x_seed = o.x_seed;
  if (!o.start_mix) {
    s.gaps.assign(transactions, o.gap);
    return s;
  }
  std::mt19937_64 rng(fnv1a(test) ^ (o.mix_seed * 0x9E3779B97F4A7C15ULL));
  s.reset_cycles = 1 + static_cast<unsigned>(rng() % 16);
  // Half the tests get the one-cycle reset: a longer one settles the state before any register
  // that lacks a reset samples it, and hides the fault (a valid register loaded from the
  // powered-up state, e.g. lc_valid <= loading, fires only when the state powers up in S_LOAD).
  if (fnv1a(test + "#one-cycle reset") % 2 == 0) s.reset_cycles = 1;
  // Verilator's seed is a 31-bit positive number; 0 would mean "no randomisation".
  const std::uint64_t x = 1 + rng() % 0x7FFFFFFEULL;
  if (!s.x_seed) s.x_seed = x;
  if (!o.x_seed && fnv1a(test + "#power-up ones") % 3 == 0) {
    s.power_up_ones = true;
    s.x_seed.reset();
    s.reset_cycles = 1;
  }
  const unsigned max_gap = std::max(2u, o.max_gap);
  for (std::size_t i = 0; i < transactions; ++i) {
    const std::size_t k = i % 5;
    s.gaps.push_back(k < 2 ? 0u : k == 2 ? 1u : 2u + static_cast<unsigned>(rng() % (max_gap - 1)));
  }
  std::shuffle(s.gaps.begin(), s.gaps.end(), rng);
  return s;
}

std::string TestSetup::describe() const {
  std::size_t zero = 0, one = 0, more = 0;
  unsigned top = 0;
  for (unsigned g : gaps) {
    (g == 0 ? zero : g == 1 ? one : more)++;
    top = std::max(top, g);
  }
  std::string d = power_up_ones ? std::string("power-up all ones") : x_seed ? "x seed " + std::to_string(*x_seed) : std::string("no x seed");
  d += ", reset " + std::to_string(reset_cycles) + ", gaps 0 x" + std::to_string(zero) + ", 1 x" + std::to_string(one);
  if (more) d += ", 2.." + std::to_string(top) + " x" + std::to_string(more);
  return d;
}

}  // namespace mppi::tb
