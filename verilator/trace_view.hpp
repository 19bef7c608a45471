// GTKWave views of a trace: a save file (.gtkw) written beside each trace, with groups of the
// signals that matter picked by name from the trace's own hierarchy (so the view follows the
// design as the generator changes it) and each shown in its radix (hex, signed decimal, ASCII).
// Header only, no Verilator dependency: the plugins (accel_plugin.cpp) and tests use it.
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mppi::vl {

// A variable of a trace: its full dotted name as GTKWave spells it ("TOP.mppi_accel.x0_ce0",
// "TOP.mppi_accel.x0_address0[1:0]") and its width in bits.
struct TraceVar {
  std::string name;
  unsigned width = 1;
};

enum class Radix { binary, hex, signed_decimal, decimal, ascii };

// One group of the view: the variables of `scope` (a dotted scope, e.g. "TOP.mppi_accel") whose
// base name (without the bit range) matches `pattern` (ECMAScript regex, whole name), in the order
// of the pattern's alternatives when it is a plain list a|b|c, else in trace order.
struct ViewGroup {
  std::string name;
  std::string pattern;
  Radix radix = Radix::hex;
};

struct TraceView {
  std::string scope;
  std::vector<ViewGroup> groups;
};

// What a trace window writes besides the dump: its depth (hierarchy levels; 0: all the build
// traced, MPPI_TRACE_DEPTH) and the GTKWave view written beside it (gtkw_path) when it closes.
struct TraceOptions {
  int depth = 0;
  std::optional<TraceView> view;
};

// "t.vcd" -> "t.gtkw".
inline std::string gtkw_path(const std::string& trace) {
  const auto slash = trace.find_last_of('/');
  const auto dot = trace.find_last_of('.');
  return (dot == std::string::npos || (slash != std::string::npos && dot < slash) ? trace : trace.substr(0, dot)) +
         ".gtkw";
}

// The variables of a VCD file, read from its header (up to $enddefinitions).
inline std::vector<TraceVar> read_vcd_vars(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the trace");
  std::vector<TraceVar> vars;
  std::vector<std::string> scope;
  std::string tok;
  while (in >> tok) {
    if (tok == "$scope") {
      std::string kind, name;
      in >> kind >> name;
      scope.push_back(name);
    } else if (tok == "$upscope") {
      if (!scope.empty()) scope.pop_back();
    } else if (tok == "$var") {
      std::string type, width, id, name, next;
      in >> type >> width >> id >> name >> next;
      if (next != "$end") {
        name += next;  // the bit range, "[3:0]"
        while (in >> next && next != "$end") name += next;
      }
      std::string full;
      for (const auto& s : scope) full += s + ".";
      vars.push_back({full + name, static_cast<unsigned>(std::stoul(width))});
    } else if (tok == "$enddefinitions") {
      break;
    }
  }
  return vars;
}

namespace detail {

inline std::string base_name(const std::string& full) {
  const auto dot = full.find_last_of('.');
  std::string b = dot == std::string::npos ? full : full.substr(dot + 1);
  const auto br = b.find('[');
  return br == std::string::npos ? b : b.substr(0, br);
}

inline std::string scope_of(const std::string& full) {
  const auto dot = full.find_last_of('.');
  return dot == std::string::npos ? "" : full.substr(0, dot);
}

// GTKWave's trace flags (analyzer.h): TR_HEX 0x2, TR_DEC 0x4, TR_BIN 0x8, TR_RJUSTIFY 0x20,
// TR_SIGNED 0x400, TR_ASCII 0x800, TR_GRP_BEGIN 0x800000, TR_GRP_END 0x1000000, TR_BLANK 0x200.
inline const char* flags(Radix r, unsigned width) {
  if (width <= 1) return "@28";
  switch (r) {
    case Radix::binary: return "@28";
    case Radix::hex: return "@22";
    case Radix::signed_decimal: return "@424";
    case Radix::decimal: return "@24";
    case Radix::ascii: return "@820";
  }
  return "@22";
}

}  // namespace detail

// The save file's text: the dump file, the time span, then each group (skipped when nothing in
// the trace matches it).
inline std::string gtkw_text(const std::string& dumpfile, const std::vector<TraceVar>& vars, const TraceView& view,
                             std::uint64_t time_from = 0) {
  std::ostringstream s;
  s << "[*] GTKWave save file written with the trace (verilator/trace_view.hpp)\n"
    << "[dumpfile] \"" << dumpfile << "\"\n"
    << "[timestart] " << time_from << "\n"
    << "[size] 1600 900\n[pos] -1 -1\n"
    << "[treeopen] " << view.scope << ".\n"
    << "[sst_width] 260\n[signals_width] 300\n[sst_expanded] 1\n[sst_vpaned_height] 250\n";
  for (const ViewGroup& g : view.groups) {
    const std::regex re(g.pattern);
    // A plain list of names keeps the list's order.
    std::vector<std::string> order;
    if (g.pattern.find_first_of("\\[]()*+?.^$") == std::string::npos) {
      std::stringstream ss(g.pattern);
      for (std::string n; std::getline(ss, n, '|');) order.push_back(n);
    }
    std::vector<const TraceVar*> picked;
    auto in_scope = [&](const TraceVar& v) { return detail::scope_of(v.name) == view.scope; };
    if (!order.empty()) {
      for (const auto& n : order)
        for (const auto& v : vars)
          if (in_scope(v) && detail::base_name(v.name) == n) picked.push_back(&v);
    } else {
      for (const auto& v : vars)
        if (in_scope(v) && std::regex_match(detail::base_name(v.name), re)) picked.push_back(&v);
    }
    if (picked.empty()) continue;
    s << "@800200\n-" << g.name << "\n";
    for (const TraceVar* v : picked) s << detail::flags(g.radix, v->width) << "\n" << v->name << "\n";
    s << "@1000200\n-" << g.name << "\n";
  }
  s << "[pattern_trace] 1\n[pattern_trace] 0\n";
  return s.str();
}

// The view of mppi_accel (rtl_gen/ACCELERATOR.md): the ap_ctrl_hs handshake, the memory ports,
// the FSM phase as ASCII, the four stage signals, per-lane valids, the scalar inputs and outputs.
inline TraceView mppi_accel_view() {
  return {"TOP.mppi_accel",
          {{"ap_ctrl_hs", "ap_clk|ap_rst|ap_start|ap_ready|ap_done|ap_idle", Radix::binary},
           {"FSM phase", "phase_name", Radix::ascii},
           {"MPPI stages", "stage1_noise|stage2_rollout|stage3_weight|stage4_update", Radix::binary},
           {"memory x0", "x0_(ce0|address0|q0)", Radix::hex},
           {"memory u_in", "u_in_(ce0|address0|q0)", Radix::hex},
           {"memory xref", "xref_(ce0|address0|q0)", Radix::hex},
           {"memory u_out", "u_out_(ce0|we0|address0|d0)", Radix::hex},
           {"lanes (valid)", "l[0-9]+_[a-z_]*valid", Radix::binary},
           {"scalar inputs", "seed|step", Radix::hex},
           {"scalar outputs (valid)", "j_min_ap_vld|weight_sum_ap_vld|health_ap_vld|u0_steer_ap_vld|u0_accel_ap_vld",
            Radix::binary},
           {"scalar outputs", "u0_steer|u0_accel|j_min", Radix::signed_decimal},
           {"scalar outputs (unsigned)", "weight_sum|health", Radix::decimal},
           {"FSM state", "state", Radix::decimal}}};
}

}  // namespace mppi::vl
