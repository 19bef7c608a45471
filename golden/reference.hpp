// Reference points for one control step: the nominal rollout (unperturbed u, clamped) and a
// forward-window nearest-waypoint search per step, shared by all K samples (REFERENCE.md s.2).
#pragma once

#include "golden/params.hpp"
#include "golden/track.hpp"
#include "golden/types.hpp"

namespace mppi {

// Row t is the waypoint nearest to the nominal state after step t, searched in the window
// [previous index, previous index + ref_window), starting from `from_index` (the vehicle's).
RefSeq reference_points(const Track& track, const State& x0, const ControlSeq& u, int from_index,
                        const Params& p);

}  // namespace mppi
