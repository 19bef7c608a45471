// Options every subcommand that runs MPPI shares: --profile, --set key=value, --params FILE.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "golden/params.hpp"

namespace mppi::cli {

struct ParamOptions {
  std::string profile = "paper";
  std::vector<std::string> sets;
  std::string file;

  void add_to(CLI::App& cmd);
  Params resolve() const;  // profile, then file, then --set in order; validated
};

}  // namespace mppi::cli
