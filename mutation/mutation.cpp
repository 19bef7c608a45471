// The mutant generator's public part (mutation.hpp): loading a design, the sites of every file
// (mutation_datapath.cpp, mutation_top.cpp), the seeded choice, writing mutants and the manifest.
// Signatures name the node or a hash of the original line, not its number, so
// mutation/equivalent.tsv survives unrelated edits.
#include "mutation/mutation.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "mutation/mutation_text.hpp"

namespace mppi::rtl {

namespace fs = std::filesystem;
using namespace mutation_detail;

std::string_view kind_name(MutationKind k) {
  switch (k) {
    case MutationKind::kOperator: return "operator";
    case MutationKind::kConstant: return "constant";
    case MutationKind::kPipeline: return "pipeline";
    case MutationKind::kValid: return "valid";
    case MutationKind::kSaturation: return "saturation";
    case MutationKind::kAddress: return "address";
    case MutationKind::kFsm: return "fsm";
  }
  return "?";
}

namespace {

// splitmix64: the same sequence with every compiler and standard library (std::shuffle and the
// distributions are not portable), so a seed names the same mutants everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t s_;
};

}  // namespace

VerilogDesign load_verilog_design(const fs::path& dir) {
  if (!fs::is_regular_file(dir / "mppi_accel.v"))
    throw std::runtime_error(dir.string() + ": no mppi_accel.v (not a generated accelerator directory)");
  VerilogDesign d;
  d.dir = dir;
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string n = e.path().filename().string();
    if (ends_with(n, ".v")) paths.push_back(e.path());
    if (starts_with(n, "mppi_accel") && ends_with(n, "_info.h")) d.companions.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  std::sort(d.companions.begin(), d.companions.end());
  for (const auto& p : paths) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error(p.string() + ": cannot read");
    VerilogDesign::File f;
    f.name = p.filename().string();
    for (std::string line; std::getline(in, line);) f.lines.push_back(line);
    d.files.push_back(std::move(f));
  }
  return d;
}

std::vector<MutationSite> find_mutation_sites(const VerilogDesign& d) {
  std::vector<MutationSite> r;
  for (const auto& f : d.files) {
    Sites s(f, r);
    if (f.name == "mppi_accel.v")
      top_sites(s);
    else
      datapath_sites(s);
  }
  std::stable_sort(r.begin(), r.end(), [](const MutationSite& a, const MutationSite& b) {
    return std::tie(a.file, a.line) < std::tie(b.file, b.line);
  });
  return r;
}

MutantSelection select_mutants(const std::vector<MutationSite>& sites, std::size_t count, std::uint64_t seed,
                               const std::function<bool(const MutationSite&)>& accept) {
  // pools[kind][stage]: site indices in a seeded Fisher-Yates order.
  std::map<MutationKind, std::map<int, std::vector<std::size_t>>> pools;
  for (std::size_t i = 0; i < sites.size(); ++i) pools[sites[i].kind][sites[i].stage].push_back(i);
  // One generator per pool, so that a change in one kind's sites leaves the others' choice alone.
  for (auto& [k, stages] : pools)
    for (auto& [s, v] : stages) {
      Rng rng(seed ^ (0x6d7574616e74ULL + (static_cast<std::uint64_t>(k) << 8) + static_cast<std::uint64_t>(s)));
      for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
    }

  struct Cursor {
    std::vector<std::vector<std::size_t>*> stages;
    std::vector<std::size_t> taken;
    std::size_t turn = 0;
  };
  // Kind i starts at its i-th stage, so that even a few mutants spread over the stages.
  std::map<MutationKind, Cursor> cursors;
  std::size_t kind_index = 0;
  for (auto& [k, stages] : pools) {
    for (auto& [s, v] : stages) {
      cursors[k].stages.push_back(&v);
      cursors[k].taken.push_back(0);
    }
    cursors[k].turn = kind_index++;
  }

  MutantSelection r;
  for (bool progress = true; progress && r.mutants.size() < count;) {
    progress = false;
    for (const MutationKind k : kAllMutationKinds) {
      if (r.mutants.size() >= count) break;
      auto it = cursors.find(k);
      if (it == cursors.end()) continue;
      Cursor& c = it->second;
      // The next stage of this kind with a site left; rejected sites are replaced from the same pool.
      for (std::size_t tries = 0; tries < c.stages.size(); ++tries) {
        const std::size_t s = c.turn++ % c.stages.size();
        auto& pool = *c.stages[s];
        bool took = false;
        while (c.taken[s] < pool.size()) {
          const MutationSite& site = sites[pool[c.taken[s]++]];
          if (!accept || accept(site)) {
            r.mutants.push_back(site);
            took = true;
            break;
          }
          r.discarded.push_back(site);
        }
        if (took) {
          progress = true;
          break;
        }
      }
    }
  }
  return r;
}

std::vector<std::string> mutated_lines(const VerilogDesign&, const VerilogDesign::File& f, const MutationSite& s) {
  std::vector<std::string> lines = f.lines;
  if (f.name == s.file) {
    if (s.line == 0 || s.line > lines.size()) throw std::invalid_argument("mutation site outside " + s.file);
    lines[s.line - 1] = s.mutated;
  }
  return lines;
}

void write_mutant(const VerilogDesign& d, const MutationSite& s, const fs::path& out_dir) {
  fs::create_directories(out_dir);
  for (const auto& f : d.files) {
    const fs::path p = out_dir / f.name;
    if (f.name != s.file) {
      fs::copy_file(d.dir / f.name, p, fs::copy_options::overwrite_existing);  // byte for byte
      continue;
    }
    std::ostringstream text;
    for (const auto& l : mutated_lines(d, f, s)) text << l << "\n";
    std::ofstream out(p, std::ios::trunc);
    out << text.str();
    if (!out) throw std::runtime_error(p.string() + ": cannot write");
  }
  for (const auto& c : d.companions) fs::copy_file(c, out_dir / c.filename(), fs::copy_options::overwrite_existing);
}

std::string mutant_id(std::size_t i) {
  const std::string n = std::to_string(i);
  std::string id = "m";  // appended, not "m" + ...: GCC 12 warns falsely (-Wrestrict) on that
  id.append(n.size() < 3 ? 3 - n.size() : 0, '0');
  return id += n;
}

std::string mutation_manifest(const VerilogDesign& d, const std::vector<MutationSite>& mutants) {
  const auto clean = [](std::string s) {
    std::replace(s.begin(), s.end(), '\t', ' ');
    return trim(s);
  };
  std::ostringstream o;
  o << "id\tsignature\tfile\tline\tkind\tstage\tdescription\toriginal\tmutated\n";
  for (std::size_t i = 0; i < mutants.size(); ++i) {
    const MutationSite& m = mutants[i];
    std::string original;
    for (const auto& f : d.files)
      if (f.name == m.file && m.line >= 1 && m.line <= f.lines.size()) original = f.lines[m.line - 1];
    o << mutant_id(i) << "\t" << m.signature << "\t" << m.file << "\t" << m.line << "\t" << kind_name(m.kind) << "\t" << m.stage
      << "\t" << clean(m.description) << "\t" << clean(original) << "\t" << clean(m.mutated) << "\n";
  }
  return o.str();
}

}  // namespace mppi::rtl
