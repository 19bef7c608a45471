// mppi mutate: mutants of a generated accelerator directory (mutation/mutation.hpp) for
// ci/mutation.sh: out/m000/, out/m001/... (each the whole design with one line changed) and
// out/mutants.tsv. Every mutant is linted with Verilator first; one that does not parse is
// discarded (out/discarded.tsv) and replaced by another site of the same kind and stage.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "apps/subcommands.hpp"
#include "common/atomic_file.hpp"
#include "mutation/mutation.hpp"

namespace mppi::cli {

namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string r = "'";
  for (const char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

// verilator --lint-only -Wno-fatal on a mutant directory: only a parse or elaboration error
// rejects it (a width warning is part of many honest mutants).
bool lints(const fs::path& dir, const rtl::VerilogDesign& d) {
  std::string cmd = "verilator --lint-only -Wno-fatal --top-module mppi_accel";
  for (const auto& f : d.files) cmd += " " + quoted((dir / f.name).string());
  cmd += " >" + quoted((dir / "lint.log").string()) + " 2>&1";
  return std::system(cmd.c_str()) == 0;
}

std::string site_line(const rtl::MutationSite& s) {
  return s.signature + "\t" + std::string(rtl::kind_name(s.kind)) + "\t" + std::to_string(s.stage) + "\t" + s.file + ":" +
         std::to_string(s.line) + "\t" + s.description + "\n";
}

}  // namespace

void register_mutate(CLI::App& app) {
  struct Opts {
    std::string rtl, out;
    std::size_t count = 60;
    std::uint64_t seed = 1;
    bool list = false, no_lint = false;
    std::vector<std::string> select;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("mutate", "mutants of a generated mppi_accel design (one changed line each) and their manifest");
  cmd->add_option("--rtl", o->rtl, "directory of the generated design (mppi_accel.v and its modules)")->required();
  cmd->add_option("--out", o->out, "output directory: m000/, m001/..., mutants.tsv");
  cmd->add_option("--count", o->count, "number of mutants")->check(CLI::Range(std::size_t{1}, std::size_t{100000}))->capture_default_str();
  cmd->add_option("--seed", o->seed, "selection seed (the same seed gives the same mutants)")->capture_default_str();
  cmd->add_option("--select", o->select, "exactly these site signatures (see --list; a trailing * matches a prefix), instead of a seeded choice");
  cmd->add_flag("--list", o->list, "print every candidate site (signature, kind, stage, file:line, change) and stop");
  cmd->add_flag("--no-lint", o->no_lint, "do not lint the mutants with Verilator");
  cmd->callback([o] {
    const rtl::VerilogDesign d = rtl::load_verilog_design(o->rtl);
    const std::vector<rtl::MutationSite> sites = rtl::find_mutation_sites(d);
    if (o->list) {
      for (const auto& s : sites) std::fputs(site_line(s).c_str(), stdout);
      return;
    }
    if (o->out.empty()) throw std::runtime_error("mutate: --out DIR is required (or --list)");
    const fs::path out(o->out);
    fs::create_directories(out);
    // Stale mutants of an earlier run would be taken for this run's (only m<digits> is removed).
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string n = e.path().filename().string();
      if (e.is_directory() && n.size() > 1 && n[0] == 'm' && n.find_first_not_of("0123456789", 1) == std::string::npos)
        fs::remove_all(e.path());
    }
    const fs::path staging = out / "lint";
    const auto accept = [&](const rtl::MutationSite& s) {
      if (o->no_lint) return true;
      fs::remove_all(staging);
      rtl::write_mutant(d, s, staging);
      return lints(staging, d);
    };

    rtl::MutantSelection sel;
    if (!o->select.empty()) {
      for (const auto& sig : o->select) {
        // A trailing '*' takes the first site with that prefix: top-level signatures end in a
        // hash of their line, which a template edit changes.
        const bool prefix = sig.ends_with("*");
        const std::string key = prefix ? sig.substr(0, sig.size() - 1) : sig;
        const auto it = std::find_if(sites.begin(), sites.end(), [&](const rtl::MutationSite& s) {
          return prefix ? s.signature.starts_with(key) : s.signature == key;
        });
        if (it == sites.end()) throw std::runtime_error("mutate: no site with signature '" + sig + "' (see --list)");
        if (!accept(*it)) throw std::runtime_error("mutate: " + sig + " does not lint (" + (staging / "lint.log").string() + ")");
        sel.mutants.push_back(*it);
      }
    } else {
      sel = rtl::select_mutants(sites, o->count, o->seed, accept);
    }
    fs::remove_all(staging);

    for (std::size_t i = 0; i < sel.mutants.size(); ++i) {
      rtl::write_mutant(d, sel.mutants[i], out / rtl::mutant_id(i));
    }
    write_file_atomic((out / "mutants.tsv").string(), rtl::mutation_manifest(d, sel.mutants));
    std::string discarded = "signature\tkind\tstage\tsite\tdescription\n";
    for (const auto& s : sel.discarded) discarded += site_line(s);
    write_file_atomic((out / "discarded.tsv").string(), discarded);

    std::map<std::string, int> per_kind, per_stage;
    for (const auto& m : sel.mutants) ++per_kind[std::string(rtl::kind_name(m.kind))], ++per_stage["stage " + std::to_string(m.stage)];
    std::string kinds, stages;
    for (const auto& [k, n] : per_kind) kinds += (kinds.empty() ? "" : ", ") + k + " " + std::to_string(n);
    for (const auto& [k, n] : per_stage) stages += (stages.empty() ? "" : ", ") + k + " " + std::to_string(n);
    std::printf("mutate: %zu mutants of %zu sites in %s (%zu discarded: did not lint)\n", sel.mutants.size(), sites.size(),
                o->out.c_str(), sel.discarded.size());
    std::printf("mutate: by kind: %s\nmutate: by stage: %s\n", kinds.c_str(), stages.c_str());
  });
}

}  // namespace mppi::cli
