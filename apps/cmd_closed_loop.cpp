// mppi closed-loop: one test (a track and a start point) driven by one controller. Exit status 1
// when the lap fails.
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "apps/common_options.hpp"
#include "apps/run_support.hpp"
#include "apps/subcommands.hpp"
#include "common/atomic_file.hpp"
#include "golden/svg_plot.hpp"

namespace mppi::cli {

void register_closed_loop(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::string track;
    int start = 0;
    std::string controller = "golden";
    std::vector<std::string> kernel;
    std::string json, plot;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("closed-loop", "run one closed-loop lap: a track, a start point, a controller");
  o->params.add_to(*cmd);
  cmd->add_option("--track", o->track, "track CSV file")->required();
  cmd->add_option("--start", o->start, "start point 0..10")->check(CLI::Range(0, 10))->capture_default_str();
  cmd->add_option("--controller", o->controller, "golden, csim (fixed-point kernel), csim-double, rtl (the Verilated accelerator) or rtl:<design or plugin .so>")->capture_default_str();
  cmd->add_option("--kernel", o->kernel, "csim format knob, e.g. state=12 (state, control, cost, weight, cordic)");
  cmd->add_option("--json", o->json, "write the result (with the driven path) as JSON");
  cmd->add_option("--plot", o->plot, "write an SVG of the track and the driven path");
  cmd->callback([o] {
    const Params p = o->params.resolve();
    const Track track = load_track(o->track);
    ClosedLoopOptions opt;
    opt.seed = test_seed(track_number(track.name), o->start);
    auto controller = controller_factory(o->controller, parse_knobs(o->kernel))(p);
    const ClosedLoopResult r = run_closed_loop(*controller, track, o->start, p, opt);
    std::printf("%s start %d (%s): %s, %d steps, lap %.2f s, cross-track mean %.1f cm max %.1f cm, "
                "compute %.3f ms/step (p50 %.3f, p99 %.3f)\n",
                track.name.c_str(), o->start, controller->name().c_str(),
                r.success ? "success" : ("FAILED: " + r.failure).c_str(), r.steps, r.lap_time,
                100 * r.mean_cross_track, 100 * r.max_cross_track, r.compute_mean_ms, r.compute_p50_ms,
                r.compute_p99_ms);
    if (!o->json.empty()) write_file_atomic(o->json, to_json(r, true).dump(1) + "\n");
    if (!o->plot.empty())
      write_track_svg(o->plot, track, {{controller->name(), "#d62728", r.path}},
                      track.name + " start " + std::to_string(o->start));
    if (!r.success) throw std::runtime_error("closed-loop: the lap failed: " + r.failure);
  });
}

}  // namespace mppi::cli
