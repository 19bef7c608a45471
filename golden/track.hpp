// Race tracks: closed centrelines sampled every 0.25 m as (x, y, yaw, v_ref).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "golden/types.hpp"

namespace mppi {

struct Track {
  std::string name;                 // e.g. "track1"
  std::vector<Eigen::Vector4d> wp;  // waypoints (x, y, yaw in [0, 2pi), v_ref); closed: wp.back() -> wp.front()
  double spacing = 0.25;            // nominal distance between consecutive waypoints, m

  int size() const { return static_cast<int>(wp.size()); }
  int wrap(long long i) const;      // index modulo size(), always in [0, size())
  double length() const;            // closed polyline length, m
};

// Start point j of `count` on a track: evenly spaced along its length, lateral offset
// -1.0 + 2.0 * j / (count - 1) m to the left of the centreline, heading along it, v = 0.
struct StartPoint {
  int index = 0;          // waypoint the start is abeam of
  double offset = 0.0;    // lateral offset, m (positive = left)
  State state = State::Zero();
};
StartPoint start_point(const Track& track, int j, int count = 11);

// Nearest waypoint to (x, y) among indices [from, from + window) taken modulo size().
int nearest_waypoint(const Track& track, double x, double y, int from, int window);

// Distance from (x, y) to the closed centreline polyline, searching the segments within
// `half_window` of waypoint `near` (both directions).
double cross_track_error(const Track& track, double x, double y, int near, int half_window = 32);

// Track CSV: '#' comment lines (the first "# mppi-track 1"), a header "x,y,yaw,v_ref", rows.
// load_track throws std::runtime_error naming the file and line on malformed input.
Track load_track(const std::string& path);
// The same parser on text in memory (fuzzing, tests); `path` names the source in errors and
// gives the track its name (the file stem).
Track parse_track(std::string_view text, const std::string& path);
void save_track(const Track& track, const std::string& path, const std::vector<std::string>& comments = {});
// The text save_track writes (it throws std::invalid_argument on a value load_track would refuse).
std::string format_track(const Track& track, const std::vector<std::string>& comments = {});

// Smooth random closed track (star-shaped polar curve r(theta) with random harmonics, so it never
// self-intersects), resampled every `spacing` m, radius of curvature >= min_radius everywhere.
struct TrackGenOptions {
  uint32_t seed = 1;
  double mean_radius = 40.0;   // m
  double min_radius = 9.0;     // m, radius-of-curvature bound (>= 8 m required)
  double spacing = 0.25;       // m
  double v_ref = 5.0;          // m/s
  int harmonics = 5;
};
Track generate_track(const TrackGenOptions& opt, const std::string& name);

// Curvature statistics of a sampled track (from consecutive yaw differences over arc length).
struct TrackStats {
  double length = 0.0;
  double min_radius = 0.0;      // smallest radius of curvature, m
  double max_curvature = 0.0;   // 1/m
  bool self_intersects = false;
};
TrackStats track_stats(const Track& track);

}  // namespace mppi
