// Internals of the top level's emitter (accelerator.hpp): the sizes every phase reads, and one
// function per phase of rtl_gen/ACCELERATOR.md, each returning its part of mppi_accel as
// syntax-tree items (vast.hpp) in the order they are printed. accelerator.cpp puts them together.
//
// Kernel stages (Item::stage, Stmt::stage, for mutation/): 1 noise (seed and noise loops, the
// noise memories), 2 rollout and cost (load, rollout loop, cost memories, running minimum),
// 3 weights (weight module, MACs), 4 update (lane sums, tail, writes, done).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "hls/accel_interface.hpp"
#include "hls/kernel_params.hpp"
#include "rtl_gen/codegen/vast.hpp"
#include "rtl_gen/schedule/latency_model.hpp"

namespace mppi::rtl::accel {

// One configuration's sizes: the kernel's, the modules' latencies, and every counter's and
// word's width.
struct Layout {
  const hls::KernelParams* kp = nullptr;
  double period_ns = 0;
  int K = 0, N = 0, P = 0;
  int per_lane = 0;      // K / P trajectories per lane
  int G = 0;             // trajectories in flight per lane
  int groups = 0;        // ceil(per_lane / G)
  ModuleDepths depths;   // seed, noise, rollout, weight, tail latencies
  int loop_delay = 0;    // seed + noise + rollout latency: the rollout outputs' delay after the phase starts
  int loops_start = 0;   // the load address la at which the loops start (the load overlaps them)
  // The weighting's readers per lane, R (weighting_readers). Reader r weights the lane's trajectories i = r (mod R), from memories of its own.
  int readers = 1;
  int reader_depth = 0;    // K / (P R): the trajectories of one reader
  int weighting_end = 0;   // wc's last value: reader_depth + L_weight, + 1 for the readers' sum when R = 2
  // The cycles the weighting waits for the running minimum's registers after the last cost
  // write (weighting_wait; 0 up to P = 8).
  int weighting_wait = 0;
  // Word widths: the formats', and the widest state word (x0 and xref words).
  int pos_w = 0, yaw_w = 0, vel_w = 0, control_w = 0, noise_w = 0, cost_w = 0, weight_w = 0, weight_sum_w = 0;
  int update_w = 0, health_w = 0, reciprocal_w = 0, state_word_w = 0;
  int rollout_state_w = 0;  // x, y, yaw, v, cost side by side (the rollout feedback)
  // Counter and address widths.
  int u_address_w = 0;     // 2N words
  int xref_address_w = 0;  // 4N words
  int load_count_w = 0;    // the load address la: 0 .. 4N
  int slot_w = 0;          // a loop's slot j: 0 .. G-1
  int step_w = 0;          // a loop's step t: 0 .. N-1
  int trajectory_w = 0;    // a loop's trajectory i = base + j: 0 .. groups G
  int lane_address_w = 0;  // a reader's memory address: 0 .. K/(P R) - 1
  int weight_count_w = 0;  // the weighting counter wc: 0 .. weighting_end
  int write_count_w = 0;   // the write counter wi: 0 .. 2N
  // The tail's smoothing taps (accel_tail.cpp): word s's tap k is acc_all[2k] once s words are
  // fed. acc_all (tail_chain words) is the end of one shift chain: the readers' sums, read out
  // one bank per cycle into registers, through lane_word_stages registered adder levels (of up
  // to 4 terms each) that add all readers' words; it starts with zeros, so tail_history zero words sit before
  // word 0 (the steps before the first). tail_fill shifts bring word 0 to tap tail_history; the
  // tail's in_valid waits tail_delay cycles when they take longer than 1/S (L_tail + 1).
  int tail_history = 0, tail_chain = 0, lane_word_stages = 0, tail_fill = 0, tail_delay = 0;
  int tail_fill_w = 0;  // the fill counter's width: 0 .. tail_fill
  // e * w_t: the exact product, and the bits the update format drops from it (kTrunc).
  int product_w = 0, product_shift = 0;
  hls::accel::Widths interface_widths;  // for the port widths (hls/accel_interface.hpp)
};

Layout make_layout(const hls::KernelParams& kp, double period_ns, const ModuleDepths& depths, int G, int groups);

// The parts of mppi_accel, in print order. `modules` maps a datapath's name to its emitted
// module, whose port list the instances follow.
using Section = std::vector<vast::Item>;
using Modules = std::map<std::string, const vast::Module*>;

void header_and_ports(const Layout& l, vast::Module& m);  // the header comment and the port list
Section control_signals(const Layout& l);                 // FSM states, ap_ctrl_hs and ap_vld outputs
Section load_phase(const Layout& l);                      // x0, u_in, xref into register files
Section loop_schedule(const Layout& l);                   // the seed/noise/rollout loop counters
Section lane_seed_and_noise(const Layout& l, int lane, const Modules& modules);
Section lane_rollout(const Layout& l, int lane, const Modules& modules);
Section lane_memories(const Layout& l, int lane);         // noise and cost memories
// The names of a lane's reader-owned signals: `base` for R = 1, `base_r` for reader r of two.
std::string reader_name(const Layout& l, const std::string& base, int reader);
std::string noise_memory(const Layout& l, int lane, int step, int reader);  // step t's noise memory
Section running_minimum(const Layout& l);
Section weighting_counters(const Layout& l);
Section lane_weighting(const Layout& l, int lane, const Modules& modules, std::size_t& lint_waivers);
Section lane_sum_tree(const Layout& l);
// The tail module's one in_valid: the first S_TAIL cycle, or tail_delay fill shifts into it.
vast::Expr tail_start(const Layout& l);
Section tail_and_writes(const Layout& l, const Modules& modules);
Section phase_fsm(const Layout& l);
Section waveform_view(const Layout& l, std::size_t& lint_waivers);
// Simulation-only assertions (accel_checks.cpp): nothing in flight while idle, over the top
// level's `items` so far (its loops, start delay line, valid registers and every instance's
// out_valid); a loop restarted only when stopped, its slot and step 0 then.
Section top_checks(const Layout& l, const std::vector<vast::Item>& items);

// The rollout phase's loop counters (ACCELERATOR.md) and the shift register of their starts.
// Seed, noise and rollout loops, the rollout loop's prefetch (rp: one cycle ahead of rl, it reads
// the rollout's step inputs into registers), the rollout outputs.
inline constexpr const char* kLoopCounters[] = {"sl", "nl", "rp", "rl", "ro"};
inline constexpr const char* kStartDelayLine = "start_d";

// ---- building blocks (accel_blocks.cpp) -----------------------------------------------------

// "l<p>_": the lane's prefix.
std::string lane_prefix(int lane);
// e (from bits) zero-extended to `to` bits: {n'd0, e}.
vast::Expr zero_extended(vast::Expr e, int from, int to);
// The low `want` bits of e (of `have` bits): e[want-1:0], or e itself.
vast::Expr low_bits(vast::Expr e, int have, int want);
vast::Mark mark(std::string role, std::string target);
// A declaration marked as a valid bit (mutation/: stuck-at sites).
vast::Item valid_wire(std::string name, std::optional<vast::Expr> init = std::nullopt);
// The loop counter `c` of ACCELERATOR.md ("three loop counters, one schedule"): slot j wraps at
// G, step t at N, the group base advances by G, so trajectory i = base + j needs no divider;
// valid for i < K/P (`<c>_valid`, `<c>_i`; left out without with_valid). Started by `<c>_start`.
Section loop_counter(const Layout& l, const std::string& c, int stage, bool with_valid = true);
// A delay line of `depth` registers (>= 0) from `in` to the wire `out` (declared by the caller).
Section delay_line(const std::string& name, int width, int depth, vast::Expr in, const std::string& out);
// An instance of `module` connecting every port of it from `by_port` in the module's order;
// std::logic_error for a port left out or one the module lacks. Ports in `breaks` start a line.
vast::Item instance_of(const vast::Module& module, const std::string& name, std::map<std::string, vast::Expr> by_port,
                       const std::set<std::string>& breaks = {});
const vast::Module& module_named(const Modules& modules, const std::string& name);

}  // namespace mppi::rtl::accel
