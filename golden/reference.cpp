#include "golden/reference.hpp"

#include "golden/dynamics.hpp"

namespace mppi {

RefSeq reference_points(const Track& track, const State& x0, const ControlSeq& u, int from_index,
                        const Params& p) {
  RefSeq xref(p.N, 4);
  State x = x0;
  int idx = from_index;
  for (int t = 0; t < p.N; ++t) {
    x = bicycle_step(x, clamp_control(u.row(t).transpose(), p), p);
    idx = nearest_waypoint(track, x[0], x[1], idx, p.ref_window);
    xref.row(t) = track.wp[static_cast<std::size_t>(idx)].transpose();
  }
  return xref;
}

}  // namespace mppi
