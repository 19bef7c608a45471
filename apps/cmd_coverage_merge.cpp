// mppi coverage-merge: functional coverage JSON of several runs (shards) added up into one, with
// a floor: exit status 1 when the merged coverage is below --fail-under percent.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "apps/subcommands.hpp"
#include "uvm_lite/coverage.hpp"

namespace mppi::cli {

void register_coverage_merge(CLI::App& app) {
  struct Opts {
    std::vector<std::string> inputs;
    std::string out;
    double fail_under = -1;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("coverage-merge", "add up functional coverage JSON (coverage.json of several shards)");
  cmd->add_option("inputs", o->inputs, "coverage.json files (format 2)")->required();
  cmd->add_option("--out", o->out, "write the merged coverage here: DIR/coverage.json and DIR/coverage.txt, or FILE.json");
  cmd->add_option("--fail-under", o->fail_under, "exit 1 when the merged coverage is below this percentage")
      ->check(CLI::Range(0.0, 100.0));
  cmd->callback([o] {
    std::optional<uvm::CoverageCollector> merged;
    for (const auto& path : o->inputs) {
      std::ifstream in(path);
      if (!in) throw std::runtime_error(path + ": cannot read");
      std::stringstream text;
      text << in.rdbuf();
      uvm::CoverageCollector c = [&] {
        try {
          return uvm::CoverageCollector::from_json(text.str());
        } catch (const std::exception& e) {
          throw std::runtime_error(path + ": " + e.what());
        }
      }();
      if (!merged) merged.emplace(std::move(c));
      else merged->merge(c);
    }
    std::fputs(merged->text().c_str(), stdout);
    if (!o->out.empty()) {
      const bool file = o->out.ends_with(".json");
      const std::string json = file ? o->out : o->out + "/coverage.json";
      const std::string text = file ? o->out.substr(0, o->out.size() - 5) + ".txt" : o->out + "/coverage.txt";
      if (!file) std::filesystem::create_directories(o->out);
      merged->write(text, json);
    }
    std::printf("coverage-merge: %zu file(s), %llu samples, coverage %.1f%%\n", o->inputs.size(),
                static_cast<unsigned long long>(merged->samples()), merged->coverage());
    if (o->fail_under >= 0 && merged->coverage() < o->fail_under) {
      char msg[128];
      std::snprintf(msg, sizeof msg, "coverage-merge: coverage %.1f%% is below --fail-under %.1f%%", merged->coverage(),
                    o->fail_under);
      throw std::runtime_error(msg);
    }
  });
}

}  // namespace mppi::cli
