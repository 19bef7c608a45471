// `mppi track-gen`: generate a random closed track CSV (and optionally an SVG of it).
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/subcommands.hpp"
#include "golden/svg_plot.hpp"
#include "golden/track.hpp"

namespace mppi::cli {
namespace {

struct TrackGenArgs {
  TrackGenOptions opt;
  std::string out, name, svg;
};

std::string fmt(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return std::string(buf, res.ptr);
}

void run(const TrackGenArgs& a) {
  const std::string name = a.name.empty() ? std::filesystem::path(a.out).stem().string() : a.name;
  const Track track = generate_track(a.opt, name);
  const TrackStats st = track_stats(track);
  // Cannot happen for a star-shaped curve; checked so a broken generator never writes a file.
  if (st.self_intersects) throw std::runtime_error("generated track '" + name + "' self-intersects");

  // The parameters go into the file so it documents how to regenerate itself.
  const std::vector<std::string> comments{
      "generator=mppi track-gen",
      "name=" + name,
      "seed=" + std::to_string(a.opt.seed),
      "mean_radius=" + fmt(a.opt.mean_radius),
      "min_radius=" + fmt(a.opt.min_radius),
      "spacing=" + fmt(a.opt.spacing),
      "v_ref=" + fmt(a.opt.v_ref),
      "harmonics=" + std::to_string(a.opt.harmonics),
  };
  save_track(track, a.out, comments);
  if (!a.svg.empty()) write_track_svg(a.svg, track, {}, name + " (seed " + std::to_string(a.opt.seed) + ")");

  std::cout << name << ": " << track.size() << " waypoints, length " << fixed(st.length, 2) << " m, min radius "
            << fixed(st.min_radius, 2) << " m, max curvature " << fixed(st.max_curvature, 4)
            << " 1/m, self-intersection " << (st.self_intersects ? "yes" : "no") << "\n";
}

}  // namespace

void register_track_gen(CLI::App& app) {
  // shared_ptr: the callback runs after this function returns, CLI11 writes into these fields.
  auto args = std::make_shared<TrackGenArgs>();
  CLI::App* cmd = app.add_subcommand("track-gen", "generate a random closed track CSV");
  cmd->add_option("--seed", args->opt.seed, "random seed (uint32)")->required()->check(CLI::Range(0u, 4294967295u));
  cmd->add_option("--out", args->out, "output track CSV")->required();
  cmd->add_option("--name", args->name, "track name (default: stem of --out)");
  cmd->add_option("--mean-radius", args->opt.mean_radius, "mean radius of the polar curve, m")->capture_default_str();
  cmd->add_option("--min-radius", args->opt.min_radius, "lower bound on the radius of curvature, m")
      ->capture_default_str();
  cmd->add_option("--spacing", args->opt.spacing, "waypoint spacing, m")->capture_default_str();
  cmd->add_option("--v-ref", args->opt.v_ref, "reference speed stored with every waypoint, m/s")->capture_default_str();
  cmd->add_option("--harmonics", args->opt.harmonics, "highest harmonic of r(theta)")->capture_default_str();
  cmd->add_option("--svg", args->svg, "also write an SVG plot of the track");
  cmd->callback([args]() { run(*args); });
}

}  // namespace mppi::cli
