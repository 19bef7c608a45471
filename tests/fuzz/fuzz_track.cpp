// Fuzz entry point of the track CSV parser (vectors/tracks/README.md): any input either fails
// with a one-line "<name>:<line>:" error, or parses to a track that writes back to text parsing
// to the same waypoints, and on which the geometry queries the closed loop uses stay finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "golden/track.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  constexpr std::string_view kName = "fuzz.csv";
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  mppi::Track track;
  try {
    track = mppi::parse_track(input, std::string(kName));
  } catch (const std::runtime_error& e) {  // the documented error; anything else escapes and crashes
    mppi::fuzz::require_parse_error(e.what(), kName, input);
    return 0;
  }
  mppi::fuzz::require(track.size() >= 16, "a track of fewer than 16 waypoints was accepted");
  const mppi::Track again = mppi::parse_track(mppi::format_track(track), "again.csv");
  mppi::fuzz::require(again.wp == track.wp, "parse(format(track)) differs from track");
  mppi::fuzz::require(std::isfinite(track.length()) && track.length() > 0, "track length not finite and positive");
  for (int j = 0; j < 11; ++j) {
    const mppi::StartPoint sp = mppi::start_point(track, j);
    mppi::fuzz::require(sp.index >= 0 && sp.index < track.size() && sp.state.allFinite(), "bad start point");
    const int near = mppi::nearest_waypoint(track, sp.state[0], sp.state[1], sp.index, 64);
    mppi::fuzz::require(near >= 0 && near < track.size(), "nearest waypoint out of range");
    mppi::fuzz::require(std::isfinite(mppi::cross_track_error(track, sp.state[0], sp.state[1], near)),
                        "cross-track error not finite");
  }
  return 0;
}
