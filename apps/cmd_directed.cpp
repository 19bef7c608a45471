// mppi directed: the directed transactions (apps/testbench/directed_transactions.hpp) for a
// built design's P and G, written as transaction files with their README (vectors/directed/).
#include <filesystem>
#include <iostream>

#include "apps/common_options.hpp"
#include "apps/subcommands.hpp"
#include "apps/testbench/directed_transactions.hpp"
#include "common/atomic_file.hpp"
#include "verilator/accel_model.hpp"

namespace mppi::cli {

void register_directed(CLI::App& app) {
  struct Opts {
    ParamOptions params;
    std::string design = "paper";
    std::string out = std::string(MPPI_VECTORS_DIR) + "/directed";
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("directed", "directed transactions reaching the noise corners and value classes the "
                                             "recorded and random ones miss, for a design's lanes and slots");
  o->params.add_to(*cmd);
  cmd->add_option("--design", o->design, "built design or model plugin .so whose P and G to target")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->callback([o] {
    const Params p = o->params.resolve();
    const vl::AccelInfo info = vl::load_accel_model(vl::accel_plugin_path(o->design))->info();
    if (info.K && (info.K != p.K || info.N != p.N))
      throw std::runtime_error("directed: design '" + info.design + "' has K=" + std::to_string(info.K) + " N=" +
                               std::to_string(info.N) + ", the parameters K=" + std::to_string(p.K) + " N=" +
                               std::to_string(p.N));
    const auto tests = tb::directed_tests(p, info.P, info.G);
    std::filesystem::create_directories(o->out);
    for (const auto& t : tests) {
      vectors::TransactionFile f = t.file;
      f.profile = o->params.profile;
      vectors::save_transactions(f, o->out + "/" + t.name + ".txt");
      std::cout << "directed: " << o->out << "/" << t.name << ".txt: " << t.reaches.size() << " transactions\n";
    }
    write_file_atomic(o->out + "/README.md", tb::directed_readme(tests, info.P, info.G));
  });
}

}  // namespace mppi::cli
