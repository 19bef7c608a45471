// Switching activity of a simulation as SAIF 2.0 (IEEE 1801 annex: Switching Activity Interchange
// Format), the file Vivado's read_saif / report_power take. Computed from a VCD (IEEE 1364 §18),
// since Verilator writes VCD and FST only: per net bit, over a time window [begin, end),
//   T0, T1, TX  time spent at 0, at 1, at X or Z (in the VCD's timescale units),
//   TC          transitions 0 -> 1 and 1 -> 0 (changes from or to X do not count),
//   IG          glitches (always 0: a VCD has one value per net and timestamp).
// Vectors are bit-blasted (name[i], escaped name\[i\] in the file). Generic: knows nothing of the
// design; the VCD's scopes become the INSTANCE hierarchy.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace mppi::saif {

struct BitActivity {
  std::uint64_t t0 = 0, t1 = 0, tx = 0;  // time at 0, 1, X/Z inside the window
  std::uint64_t tc = 0;                  // 0 <-> 1 transitions inside the window
};

// One bit of one variable as the VCD declares it in its scope: "ap_clk", "x0_address0[1]",
// "acc_all[0][33]" (plain, unescaped). Nets of different scopes that the VCD aliases (one
// identifier code) share one BitActivity.
struct Net {
  std::string name;
  std::size_t bit = 0;  // index into Activity::bits
};

struct Instance {
  std::string name;
  std::vector<Net> nets;
  std::vector<Instance> children;
};

// The window in the VCD's time units. Unset: from the first to the last timestamp of the file.
// Values before `begin` set each bit's state at `begin` (X until the bit's first value);
// transitions at t with begin <= t < end count.
struct Window {
  std::optional<std::uint64_t> begin, end;
};

struct Activity {
  std::string timescale = "1 ps";  // as SAIF writes it: number, space, unit
  std::uint64_t begin = 0, end = 0;
  std::uint64_t duration() const { return end - begin; }
  std::vector<Instance> tops;      // the VCD's top-level scopes
  std::vector<BitActivity> bits;   // per distinct VCD bit (aliases counted once)
  std::size_t nets = 0;            // Net entries in all instances
};

// Reads a VCD and accumulates activity over the window. Throws std::runtime_error on a file that
// is not a VCD (no $enddefinitions, an undeclared identifier code) and std::invalid_argument on an
// empty window (end <= begin).
Activity read_vcd(std::istream& in, const Window& window = {});
Activity read_vcd_file(const std::string& path, const Window& window = {});

// The VCD's $timescale in seconds per unit ("1ps" -> 1e-12), read from the header only.
double vcd_timescale_seconds(const std::string& path);

struct Header {
  std::string design;       // DESIGN; empty: the first top scope's first child, else the top
  std::string date;         // DATE; empty: now, local time
  std::string vendor = "mppi-rtl";
  std::string program = "mppi";
  std::string version = "0";
};

// The SAIF 2.0 text: header (SAIFVERSION "2.0", DIRECTION "backward", DESIGN, DATE, VENDOR,
// PROGRAM_NAME, VERSION, DIVIDER /, TIMESCALE, DURATION), then the instances with their NETs.
std::string write_saif(const Activity& a, const Header& h = {});

// "x0_address0[1]" -> "x0_address0\[1\]": every character but letters, digits and _ escaped.
std::string escape_identifier(const std::string& name);

}  // namespace mppi::saif
