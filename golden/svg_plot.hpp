// Minimal SVG plots: a track with driven paths, and x/y line plots. No dependencies.
#pragma once

#include <string>
#include <vector>

#include "golden/track.hpp"

namespace mppi {

struct PlotSeries {
  std::string label;
  std::string color;                  // CSS colour, e.g. "#d62728"
  std::vector<Eigen::Vector2d> pts;   // data coordinates
};

// Track centreline (grey) with its +/-2 m failure corridor, the start points, and each path.
// Writes atomically (temporary file, then rename); throws std::runtime_error on I/O failure.
void write_track_svg(const std::string& path, const Track& track, const std::vector<PlotSeries>& paths,
                     const std::string& title);

// Line plot with axes, ticks and a legend; log_y for error-vs-width sweeps.
void write_line_plot_svg(const std::string& path, const std::string& title, const std::string& xlabel,
                         const std::string& ylabel, const std::vector<PlotSeries>& series, bool log_y = false);

}  // namespace mppi
