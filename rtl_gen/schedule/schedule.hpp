// Pipeline scheduling on the IR (as XLS: a pass of its own, before and apart from codegen).
//
// ASAP with chaining: node by node in id (topological) order, a node goes in the earliest stage
// where all its operands exist and its arrival time (the latest ready time among its operands,
// + its own delay) fits the logic a stage holds (stage_budget_ns: the period less a register's
// clock-to-Q and setup); otherwise in the next stage. An operand of the same stage is ready at
// its finish; one read from a register at once, except a DSP multiply's product, which ends its
// stage in the DSP's multiplier register and is ready dsp_out_ns into the next one
// (delay_model.hpp). Inputs and constants are at stage 0 and ready at time 0; constants are never
// registered. Outputs are placed in the last stage and registered, so latency = last stage + 1
// cycles, and every output has that latency.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/schedule/delay_model.hpp"

namespace mppi::rtl {

struct ScheduleOptions {
  double period_ns = 5.0;
  DelayModel model{};
};

struct Schedule {
  double period_ns = 0.0;
  int stages = 0;             // last stage + 1
  int latency = 0;            // cycles from in_valid to out_valid: = stages (outputs registered)
  double critical_ns = 0.0;   // the longest chained path of logic in any stage
  double arrival_ns = 0.0;    // predicted worst register-to-register arrival: clock-to-Q +
                              // critical_ns + setup (what the open STA of the module measures)
  // Pipeline registers balancing every skewed edge: a value used k stages after the one it is
  // produced in (an output: latency - its stage) needs k register stages; one delay line per
  // value, as long as its farthest use. Bits at the format widths (the emitter may trim bits
  // nothing reads).
  int64_t register_bits = 0;
  int64_t valid_bits = 0;     // the valid shift register: latency bits
  std::vector<double> finish_ns;   // per node: when its value is ready, within its stage
  std::vector<int> register_stages;  // per node: length of its delay line
};

// Writes every node's stage and delay into g (Graph::set_schedule). std::invalid_argument when
// a node's own delay exceeds the period (split it first: split_multiplies.hpp).
Schedule schedule(Graph& g, const ScheduleOptions& opt = {});

// How many register stages `user` reads `operand` through (0: the same stage); constants 0.
int read_distance(const Graph& g, int user, int operand, int latency);
// The graph's latency from its stages: last stage + 1 (0 when unscheduled).
int scheduled_latency(const Graph& g);

// Checks g's stored schedule against the period, recomputing every delay and arrival time: every
// node scheduled, inputs at stage 0, outputs in the last stage, every operand's stage <= its
// user's, stored delays equal to the model's, nothing chained after a multiply in its stage, no
// chained path within a stage longer than the stage's budget. One message per violation; empty
// when the schedule is valid.
std::vector<std::string> check_schedule(const Graph& g, double period_ns, const DelayModel& model = {});

// A summary line, then every stage: its nodes (dump_node) with their finish times.
std::string dump_schedule(const Graph& g, const Schedule& s);

}  // namespace mppi::rtl
