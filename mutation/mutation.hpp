// Fault injection for the regression: mutants of the generated Verilog (mppi_accel.v and its
// datapath modules), each one changed line of an otherwise exact copy of the design, so that
// ci/mutation.sh can show which faults the RTL regression catches. Works on the emitted text,
// which is regular: one `wire ... = expr;  // stage S, op, format` line per IR node in the
// datapath modules (verilog_emitter.hpp), and a fixed template for the top level
// (accelerator.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace mppi::rtl {

enum class MutationKind {
  kOperator,    // add <-> sub, < <-> >, <= <-> >=
  kConstant,    // one bit of a constant flipped
  kPipeline,    // a value read one register stage earlier or later than scheduled
  kValid,       // a valid / enable bit stuck at 0 or 1
  kSaturation,  // a saturating resize or a clamp replaced by plain truncation
  kAddress,     // a memory / register-file / ap_memory address off by one
  kFsm,         // an FSM transition or a loop count off by one
};
inline constexpr MutationKind kAllMutationKinds[] = {
    MutationKind::kOperator, MutationKind::kConstant, MutationKind::kPipeline, MutationKind::kValid,
    MutationKind::kSaturation, MutationKind::kAddress, MutationKind::kFsm};

// "operator", "constant", "pipeline", "valid", "saturation", "address", "fsm".
std::string_view kind_name(MutationKind k);

// The design's Verilog files, as lines (without the newline), and the other files a mutant
// needs beside them (the generator's mppi_accel*_info.h, so the testbench checks the latency).
struct VerilogDesign {
  struct File {
    std::string name;  // file name within the design directory
    std::vector<std::string> lines;
  };
  std::filesystem::path dir;
  std::vector<File> files;                      // every *.v, sorted by name
  std::vector<std::filesystem::path> companions;  // copied unchanged
};

// Reads every *.v of `dir` and its mppi_accel*_info.h; std::runtime_error (one line) when the
// directory has no mppi_accel.v.
VerilogDesign load_verilog_design(const std::filesystem::path& dir);

// One possible mutant: line `line` of `file` replaced by `mutated`.
struct MutationSite {
  std::string file;
  std::size_t line = 0;  // 1-based
  MutationKind kind{};
  int stage = 0;          // the kernel stage it belongs to: 1 noise, 2 rollout/cost, 3 weight, 4 tail/update
  // Stable across runs and seeds: file:kind:target, the target a node name plus the change
  // (pipeline reads end in :early, :late or :dropped, so that a class of them can be globbed in
  // mutation/equivalent.tsv) or, in mppi_accel.v, the change plus a hash of the original line.
  std::string signature;
  std::string description;
  std::string mutated;    // the whole replacement line
};

// Every site of the design, in file and line order. Each differs from the original line and is
// meant to be valid Verilog (the caller lints it: select_mutants' accept).
std::vector<MutationSite> find_mutation_sites(const VerilogDesign& d);

struct MutantSelection {
  std::vector<MutationSite> mutants;
  std::vector<MutationSite> discarded;  // rejected by accept (e.g. failed to lint), replaced by others
};

// `count` sites, deterministic for a seed: the kinds in turn, and within a kind the stages in
// turn, each (kind, stage) pool in a seeded shuffle order; a site accept() rejects is discarded
// and the next one of the same pool taken. Fewer than `count` only when the sites run out.
MutantSelection select_mutants(const std::vector<MutationSite>& sites, std::size_t count, std::uint64_t seed,
                               const std::function<bool(const MutationSite&)>& accept = {});

// The design's lines with `s` applied (for the file s.file), or unchanged for another file.
std::vector<std::string> mutated_lines(const VerilogDesign& d, const VerilogDesign::File& f, const MutationSite& s);

// Writes the whole design with `s` applied into `out_dir` (created; existing files replaced).
void write_mutant(const VerilogDesign& d, const MutationSite& s, const std::filesystem::path& out_dir);

// "m000", "m001"...: the mutant directories' names, by position in the selection.
std::string mutant_id(std::size_t i);

// Tab-separated manifest, a header line then one line per mutant: id (m000...), signature, file,
// line, kind, stage, description, original line, mutated line (both trimmed).
std::string mutation_manifest(const VerilogDesign& d, const std::vector<MutationSite>& mutants);

}  // namespace mppi::rtl
