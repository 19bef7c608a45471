#include "golden/filters.hpp"

#include <algorithm>
#include <array>

namespace mppi {

ControlSeq moving_average(const ControlSeq& in, int window) {
  const int n = static_cast<int>(in.rows());
  const int before = window / 2;
  const int after = window - 1 - before;
  ControlSeq out(n, 2);
  for (int t = 0; t < n; ++t) {
    const int lo = std::max(0, t - before);
    const int hi = std::min(n - 1, t + after);
    Control sum = Control::Zero();
    for (int j = lo; j <= hi; ++j) sum += in.row(j).transpose();
    out.row(t) = (sum / static_cast<double>(hi - lo + 1)).transpose();
  }
  return out;
}

ControlSeq savitzky_golay5(const ControlSeq& in) {
  static constexpr std::array<double, 5> kTaps{-3.0, 12.0, 17.0, 12.0, -3.0};
  const int n = static_cast<int>(in.rows());
  ControlSeq out(n, 2);
  for (int t = 0; t < n; ++t) {
    Control sum = Control::Zero();
    for (int j = -2; j <= 2; ++j) {
      const int idx = std::clamp(t + j, 0, n - 1);
      sum += kTaps[static_cast<std::size_t>(j + 2)] * in.row(idx).transpose();
    }
    out.row(t) = (sum / 35.0).transpose();
  }
  return out;
}

ControlSeq smooth(const ControlSeq& du, const Params& p) {
  switch (p.smoothing) {
    case Smoothing::kNone: return du;
    case Smoothing::kMovingAverage: return moving_average(du, p.smoothing_window);
    case Smoothing::kSavitzkyGolay: return savitzky_golay5(du);
  }
  return du;
}

}  // namespace mppi
