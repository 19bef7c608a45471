// mppi-rtl-gen-datapaths: writes the kernel's datapaths as Verilog modules, their schedules and
// testbench port headers (emit_datapaths.hpp) for the default (paper profile) formats; with
// --accel, the top level mppi_accel too (accelerator.hpp) for the given K, N and lanes P (the
// other kernel parameters hls::KernelParams' defaults).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "rtl_gen/codegen/accelerator.hpp"
#include "rtl_gen/codegen/emit_datapaths.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Generate the MPPI kernel's datapath modules (Verilog), schedules and port headers"};
  std::string out_dir;
  double period_ns = 5.0;
  app.add_option("--out", out_dir, "output directory")->required();
  std::string suffix;
  app.add_option("--period", period_ns, "target clock period in ns")->check(CLI::PositiveNumber);
  app.add_option("--model-suffix", suffix, "suffix of the Verilated class names in the port headers (V<module><suffix>)");
  bool accel = false;
  mppi::hls::KernelParams kp;
  app.add_flag("--accel", accel, "also write the top level mppi_accel.v (and tail.v)");
  app.add_option("--K", kp.K, "trajectories (with --accel)")->check(CLI::PositiveNumber);
  app.add_option("--N", kp.N, "horizon steps (with --accel)")->check(CLI::PositiveNumber);
  app.add_option("--P", kp.P, "rollout lanes (with --accel)")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    kp.fmt = mppi::hls::make_formats({});
    kp.validate();
    if (accel) {
      const auto a = mppi::rtl::emit_accelerator(kp, out_dir, period_ns, suffix);
      std::printf("mppi_accel K=%d N=%d P=%d G=%d: tail latencies %d + %d, %lld cycles ap_start -> ap_done (model %lld)\n",
                  kp.K, kp.N, kp.P, a.model.G, a.depths.tail, a.depths.tail_word, a.cycles, a.model.total);
      return 0;
    }
    for (const auto& e : mppi::rtl::emit_datapaths(kp, out_dir, period_ns, suffix)) {
      const auto& s = e.build.schedule;
      std::printf("%-8s %5zu nodes, %2d stages (latency %d), %6lld register bits (%lld emitted), critical %.3f ns\n",
                  e.build.name.c_str(), e.build.graph.size(), s.stages, s.latency, static_cast<long long>(s.register_bits),
                  static_cast<long long>(e.emitted.register_bits), s.critical_ns);
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "mppi-rtl-gen-datapaths: %s\n", ex.what());
    return 1;
  }
  return 0;
}
