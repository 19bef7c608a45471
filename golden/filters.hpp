// Temporal smoothing of the control update du (N x 2), applied column by column.
#pragma once

#include "golden/params.hpp"
#include "golden/types.hpp"

namespace mppi {

// Centred moving average: out[t] = mean of in[j] for j in [t - W/2, t + W - 1 - W/2] within
// [0, N-1]. Edges are renormalised by the number of samples actually in the window.
ControlSeq moving_average(const ControlSeq& in, int window);

// 5-point quadratic Savitzky-Golay, taps [-3, 12, 17, 12, -3] / 35 (MPPI-Generic's). Samples
// outside [0, N-1] take the nearest edge value, so a constant sequence passes unchanged.
ControlSeq savitzky_golay5(const ControlSeq& in);

// The filter the parameters select.
ControlSeq smooth(const ControlSeq& du, const Params& p);

}  // namespace mppi
