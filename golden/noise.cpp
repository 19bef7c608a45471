#include "golden/noise.hpp"

#include <cmath>

#include "golden/types.hpp"

namespace mppi::noise {

NormalPair box_muller(UniformPair u) {
  constexpr double kScale = 1.0 / 16777216.0;  // 2^-24
  const double u1 = static_cast<double>(u.m1) * kScale;
  const double u2 = static_cast<double>(u.m2) * kScale;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double theta = kTwoPi * u2;
  return {r * std::sin(theta), r * std::cos(theta)};
}

}  // namespace mppi::noise
