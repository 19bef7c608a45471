#include "rtl_gen/schedule/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "rtl_gen/ir/bit_demand.hpp"
#include "rtl_gen/ir/node_plan.hpp"

namespace mppi::rtl {
namespace {

// Slack for the comparisons with the period: the delays are sums of decimals.
constexpr double kEps = 1e-9;

std::string ns(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f ns", v);
  return buf;
}

std::string what(const Graph& g, int id) {
  const Node& n = g.node(id);
  return "node " + std::to_string(id) + " (" + to_string(n.op) + " " + n.fmt.str() + ", " + n.name + ")";
}

}  // namespace

int read_distance(const Graph& g, int user, int operand, int latency) {
  const Node& o = g.node(operand);
  if (o.op == Op::kConst) return 0;
  const Node& u = g.node(user);
  return (u.op == Op::kOutput ? latency : u.stage) - o.stage;
}

int scheduled_latency(const Graph& g) {
  int last = -1;
  for (const Node& n : g.nodes()) last = std::max(last, n.stage);
  return last + 1;
}

namespace {

constexpr double kNever = 1e30;  // a start that fits no stage

// When operand k of node n (in stage st) is ready for it, with the Yosys patterns of the delay
// model (rtl_gen/README.md, "Delay model").
double operand_ready(const Graph& g, const Node& n, std::size_t k, int st, const std::vector<int>& stage,
                     const std::vector<double>& finish, const DelayModel& m) {
  const int o = n.operands[k];
  const auto oi = static_cast<std::size_t>(o);
  const int src = behind_wiring(g, o);
  // A product read by a multiply the next cycle, directly or through wiring: Yosys then drives
  // the second DSP from the first's P register and cascades it (B -> PCOUT -> PCIN), 5.5 ns in
  // its STA (2026-12-23); one more register between them keeps that chain from a flip-flop.
  if (n.op == Op::kMul && registered_multiply(g, src, m) && st - stage[static_cast<std::size_t>(src)] == 1) return kNever;
  const bool same_stage = stage[oi] == st;
  if (same_stage && registered_multiply(g, o, m)) return kNever;
  const double ready = same_stage ? finish[oi] : register_ready_ns(g, o, st - stage[oi], m);
  if (n.op == Op::kSelect) return ready + (k == 0 ? shared_add_sub_ns(g, n.id, m) : 0.0);
  const bool after_select = same_stage && (n.op == Op::kLt || n.op == Op::kLe) && g.node(src).op == Op::kSelect &&
                            !is_sign_test(g, n.id) && !known_compare(g, n.id);
  return ready + (after_select ? m.compare_after_select_ns : 0.0);
}

// When node n, placed in stage st, can start: the latest of its operands' ready times. An
// operand of the same stage is ready at its finish, except a registered multiply, whose value
// exists only in the next stage (kNever); one from an earlier stage comes out of a register
// (register_ready_ns: at once, or dsp_out after a DSP's multiplier register).
double start_time(const Graph& g, const Node& n, int st, const std::vector<int>& stage, const std::vector<double>& finish,
                  const DelayModel& m) {
  double start = 0.0;
  for (std::size_t k = 0; k < n.operands.size(); ++k)
    if (g.node(n.operands[k]).op != Op::kConst) start = std::max(start, operand_ready(g, n, k, st, stage, finish, m));
  return start;
}

}  // namespace

Schedule schedule(Graph& g, const ScheduleOptions& opt) {
  if (!(opt.period_ns > 0.0)) throw std::invalid_argument("schedule: the clock period must be positive");
  const double budget = stage_budget_ns(opt.period_ns, opt.model);
  Schedule s;
  s.period_ns = opt.period_ns;
  s.finish_ns.assign(g.size(), 0.0);
  std::vector<int> stage(g.size(), 0);
  const std::vector<int> demand = demanded_bits(g);
  for (const Node& n : g.nodes()) {
    const auto i = static_cast<std::size_t>(n.id);
    const double d = node_delay_ns(g, n.id, opt.model, &demand);
    if (d > budget + kEps) {
      throw std::invalid_argument("schedule: " + what(g, n.id) + " needs " + ns(d) + ", more than the " + ns(budget) +
                                  " of logic a stage holds at a clock period of " + ns(opt.period_ns) +
                                  "; split it or lengthen the period");
    }
    int st = 0;
    for (int o : n.operands)
      if (g.node(o).op != Op::kConst) st = std::max(st, stage[static_cast<std::size_t>(o)]);
    // Later stages read the operands from registers; beyond srl_min_distance nothing changes,
    // so a node that fits none of those stages fits none at all.
    const int first = st;
    double start = start_time(g, n, st, stage, s.finish_ns, opt.model);
    while (start + d > budget + kEps) {
      if (st - first > opt.model.srl_min_distance)
        throw std::invalid_argument("schedule: " + what(g, n.id) + " needs " + ns(d) + " after its operands' registers (" +
                                    ns(start) + "), more than the " + ns(budget) + " of logic a stage holds at " +
                                    ns(opt.period_ns) + "; split it or lengthen the period");
      start = start_time(g, n, ++st, stage, s.finish_ns, opt.model);
    }
    stage[i] = st;
    s.finish_ns[i] = start + d;
    g.set_schedule(n.id, st, d);
  }
  int last = 0;
  for (const Node& n : g.nodes()) last = std::max(last, n.stage);
  // Outputs wait in the last stage (they are wiring) and are registered there.
  for (int id : g.outputs()) {
    const Node& o = g.node(g.node(id).operands[0]);
    g.set_schedule(id, last, 0.0);
    s.finish_ns[static_cast<std::size_t>(id)] = o.stage == last ? s.finish_ns[static_cast<std::size_t>(o.id)] : 0.0;
  }
  s.stages = last + 1;
  s.latency = s.stages;
  s.valid_bits = s.latency;
  s.register_stages.assign(g.size(), 0);
  for (const Node& n : g.nodes())
    for (int o : n.operands) {
      int& len = s.register_stages[static_cast<std::size_t>(o)];
      len = std::max(len, read_distance(g, n.id, o, s.latency));
    }
  for (const Node& n : g.nodes()) {
    s.register_bits += int64_t{n.fmt.w} * s.register_stages[static_cast<std::size_t>(n.id)];
    s.critical_ns = std::max(s.critical_ns, s.finish_ns[static_cast<std::size_t>(n.id)]);
  }
  s.arrival_ns = opt.model.clock_to_q_ns + s.critical_ns + opt.model.setup_ns;
  return s;
}

std::vector<std::string> check_schedule(const Graph& g, double period_ns, const DelayModel& model) {
  std::vector<std::string> bad;
  const double budget = stage_budget_ns(period_ns, model);
  int last = -1;
  for (const Node& n : g.nodes()) last = std::max(last, n.stage);
  std::vector<double> finish(g.size(), 0.0);
  std::vector<int> stage(g.size(), 0);
  const std::vector<int> demand = demanded_bits(g);
  for (const Node& n : g.nodes()) {
    const auto i = static_cast<std::size_t>(n.id);
    stage[i] = n.stage;
    if (n.stage < 0) {
      bad.push_back(what(g, n.id) + " is not scheduled");
      continue;
    }
    if (n.op == Op::kInput && n.stage != 0) bad.push_back(what(g, n.id) + " is an input at stage " + std::to_string(n.stage));
    if (n.op == Op::kOutput && n.stage != last) {
      bad.push_back(what(g, n.id) + " is an output at stage " + std::to_string(n.stage) + ", not the last (" +
                    std::to_string(last) + ")");
    }
    const double d = node_delay_ns(g, n.id, model, &demand);
    if (std::abs(d - n.delay_ns) > kEps) bad.push_back(what(g, n.id) + " has delay " + ns(n.delay_ns) + ", the model says " + ns(d));
    bool ordered = true;
    for (int o : n.operands) {
      const Node& on = g.node(o);
      if (on.op != Op::kConst && on.stage > n.stage) {
        bad.push_back(what(g, n.id) + " at stage " + std::to_string(n.stage) + " uses " + what(g, o) + " from the later stage " +
                      std::to_string(on.stage));
        ordered = false;
      }
    }
    if (!ordered || n.op == Op::kOutput) continue;
    const double start = start_time(g, n, n.stage, stage, finish, model);
    if (start >= kNever) {
      bad.push_back(what(g, n.id) + " at stage " + std::to_string(n.stage) +
                    " is chained after a multiply of the same stage (a multiply ends its stage in the DSP's register)");
      continue;
    }
    finish[i] = start + d;
    if (finish[i] > budget + kEps) {
      bad.push_back(what(g, n.id) + " at stage " + std::to_string(n.stage) + " arrives at " + ns(finish[i]) +
                    ", beyond the " + ns(budget) + " of logic a stage holds at a clock period of " + ns(period_ns));
    }
  }
  return bad;
}

}  // namespace mppi::rtl
