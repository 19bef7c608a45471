#include "apps/common_options.hpp"

namespace mppi::cli {

void ParamOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--profile", profile, "parameter profile: paper, large, ci")->capture_default_str();
  cmd.add_option("--set", sets, "override a parameter, key=value (repeatable), e.g. --set K=128");
  cmd.add_option("--params", file, "file of key=value lines applied after the profile");
}

Params ParamOptions::resolve() const {
  Params p = mppi::profile(profile);
  if (!file.empty()) apply_override_file(p, file);
  for (const auto& s : sets) apply_override(p, s);
  p.validate();
  return p;
}

}  // namespace mppi::cli
