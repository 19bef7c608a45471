// What the run-type subcommands share: the track set, controllers by name, JSON of results.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/closed_loop.hpp"
#include "golden/experiment.hpp"
#include "golden/track.hpp"
#include "hls/kernel_params.hpp"
#include "vectors/transaction_file.hpp"

namespace mppi::cli {

// The recorded tracks shipped with the project (vectors/tracks).
std::string default_tracks_dir();
// Every track*.csv of a directory, sorted by name; throws if there are none.
std::vector<Track> load_tracks(const std::string& dir);
// Track number (1-based) from a name like "track3"; 0 when the name has no number.
int track_number(const std::string& name);

// Every transaction file of a directory (or the one file named), each checked to carry exactly
// the parameters `p`.
std::vector<vectors::TransactionFile> load_recorded(const std::string& dir, const Params& p);

// Controller factory by name: golden, csim (the fixed-point kernel with `knobs`), csim-double.
// Throws on an unknown name.
ControllerFactory controller_factory(const std::string& name, const hls::FormatKnobs& knobs = {});

// Kernel format knobs from "state=12" style assignments (keys: state, control, cost, weight,
// cordic); throws std::invalid_argument naming the key.
hls::FormatKnobs parse_knobs(const std::vector<std::string>& assignments);
int& knob(hls::FormatKnobs& k, const std::string& name);

nlohmann::json to_json(const ClosedLoopResult& r, bool with_path);
nlohmann::json to_json(const ExperimentSummary& s);

// Parses "I/N" (shard I of N, 0-based I) into the two numbers; throws on a bad form.
void parse_shard(const std::string& text, int& index, int& count);

}  // namespace mppi::cli
