#include "apps/testbench/accel_environment.hpp"

#include <algorithm>
#include <initializer_list>
#include <stdexcept>

#include "hls/update_datapath.hpp"

namespace mppi::tb {

namespace {

int64_t signed_of(std::uint64_t v, int w) {
  v &= w >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << w) - 1;
  return ((v >> (w - 1)) & 1) != 0 ? static_cast<int64_t>(v) - (int64_t{1} << w) : static_cast<int64_t>(v);
}
std::uint64_t bits(int64_t raw, int w) {
  return static_cast<std::uint64_t>(raw) & ((w >= 64 ? 0 : (std::uint64_t{1} << w)) - 1);
}
// The input ports, in the order of the read-count arrays.
constexpr const char* kInputNames[] = {"x0", "u_in", "xref"};

int state_width(const hls::KernelFormats& f) { return std::max({f.pos.w, f.yaw.w, f.vel.w}); }

std::uint64_t watchdog_of(const vl::AccelInfo& info, const hls::KernelParams& kp, std::uint64_t configured) {
  if (configured) return configured;
  const long long known = std::max(info.cycles, info.model_cycles);
  // Without the generator's count: a bound no sensible schedule reaches (one trajectory-step
  // per cycle per lane is the design point; this allows 8 cycles each on one lane).
  return known > 0 ? static_cast<std::uint64_t>(2 * known + 1000) : static_cast<std::uint64_t>(8LL * kp.K * kp.N + 10000);
}

}  // namespace

AccelEnvironment::AccelEnvironment(vl::AccelModel& model, uvm::Clock& clock, uvm::ReportServer& reports,
                                   const hls::KernelParams& kp, Config config)
    : uvm::Environment(clock, reports),
      model_(model),
      reports_(reports),
      kp_(std::make_shared<const hls::KernelParams>(kp)),
      config_(config),
      xw_(state_width(kp.fmt)),
      x0_("x0", 4, static_cast<unsigned>(xw_)),
      u_in_("u_in", static_cast<std::size_t>(2 * kp.N), static_cast<unsigned>(kp.fmt.control.w)),
      xref_("xref", static_cast<std::size_t>(4 * kp.N), static_cast<unsigned>(xw_)),
      u_out_("u_out", static_cast<std::size_t>(2 * kp.N), static_cast<unsigned>(kp.fmt.control.w)),
      ctrl_("ap_ctrl_hs", {&model.pins()}, reports, {.watchdog_cycles = watchdog_of(model.info(), kp, config.watchdog_cycles)}),
      x0_port_("x0_port", {&model.pins()}, x0_, reports),
      u_in_port_("u_in_port", {&model.pins()}, u_in_, reports),
      xref_port_("xref_port", {&model.pins()}, xref_, reports),
      u_out_port_("u_out_port", {&model.pins()}, u_out_, reports),
      seed_("seed", {&model.pins()}, 32),
      step_("step", {&model.pins()}, 32),
      j_min_("j_min", {&model.pins()}),
      weight_sum_("weight_sum", {&model.pins()}),
      health_("health", {&model.pins()}),
      u0_steer_("u0_steer", {&model.pins()}),
      u0_accel_("u0_accel", {&model.pins()}),
      exact_("csim_scoreboard", reports),
      golden_("golden_scoreboard", reports, GoldenCheck(kp)),
      coverage_(kp) {
  const vl::AccelInfo& info = model.info();
  if (info.K && (info.K != kp.K || info.N != kp.N))
    throw std::invalid_argument("the RTL model '" + info.design + "' is built for K=" + std::to_string(info.K) +
                                " N=" + std::to_string(info.N) + ", the transactions have K=" + std::to_string(kp.K) +
                                " N=" + std::to_string(kp.N));
  // Sampled in this order each cycle: the output monitors and the write port before the control
  // agent, whose on_done collects what they captured in the ap_done cycle.
  for (uvm::Component* c : std::initializer_list<uvm::Component*>{
           &x0_port_, &u_in_port_, &xref_port_, &u_out_port_, &seed_, &step_, &j_min_, &weight_sum_, &health_,
           &u0_steer_, &u0_accel_, &ctrl_, &exact_, &golden_})
    add(*c);
  ctrl_.on_start = [this](std::uint64_t id, std::uint64_t) { start(id); };
  ctrl_.on_done = [this](std::uint64_t id, std::uint64_t cycle) { done(id, cycle); };
}

void AccelEnvironment::submit(const AccelTransaction& t, unsigned gap) {
  if (items_.count(t.id)) throw std::invalid_argument("transaction id " + std::to_string(t.id) + " submitted twice");
  hls::KernelOutput csim;
  AccelTransaction e = expected_by_csim(t, &csim);
  exact_.expect(e);
  golden_.expect(e);
  items_[t.id] = t;
  items_[t.id].kp = kp_;
  csim_[t.id] = std::move(csim);
  records_[t.id] = {t.id, t.source, {}, false, golden_applies(e), {}, {}, {}, e.fields()};
  ctrl_.request(t.id, gap);
}

// The arrays as the host lays them out (rtl_gen/ACCELERATOR.md): every word its own format's
// raw integer, sign-extended to the port width.
void AccelEnvironment::start(std::uint64_t id) {
  const AccelTransaction& t = items_.at(id);
  std::vector<std::uint64_t> x0, u, xref;
  for (int64_t r : t.in.x0) x0.push_back(bits(r, xw_));
  for (int64_t r : t.in.u) u.push_back(bits(r, kp_->fmt.control.w));
  for (int64_t r : t.in.xref) xref.push_back(bits(r, xw_));
  x0_.load(x0);
  u_in_.load(u);
  xref_.load(xref);
  u_out_.clear_writes();
  // on_start runs in the drive phase of the ap_start cycle: the counts are those of the idle time
  // since the previous ap_done.
  const std::array<std::uint64_t, 3> now{x0_port_.reads(), u_in_port_.reads(), xref_port_.reads()};
  for (int i = 0; i < 3; ++i)
    if (now[i] != reads_at_done_[i])
      reports_.error(std::string(kInputNames[i]) + "_port", std::to_string(now[i] - reads_at_done_[i]) + " read(s) of " +
                                                          kInputNames[i] + " while no transaction was in progress", id);
  reads_at_start_ = now;
  seed_.set(t.in.seed);
  step_.set(t.in.step);
}

void AccelEnvironment::done(std::uint64_t id, std::uint64_t cycle) {
  AccelTransaction a = items_.at(id);
  const hls::KernelFormats& f = kp_->fmt;
  // u_out: every word written exactly once since this transaction's ap_start.
  const std::size_t n2 = static_cast<std::size_t>(2 * kp_->N);
  std::vector<int> writes(n2, 0);
  a.u_out.assign(n2, 0);
  for (const auto& w : u_out_.writes()) {
    if (!w.in_range) continue;  // the port reported it
    ++writes[w.address];
    a.u_out[w.address] = signed_of(w.data, f.control.w);
  }
  for (std::size_t i = 0; i < n2; ++i)
    if (writes[i] != 1)
      reports_.error("u_out_port", "u_out[" + std::to_string(i) + "] written " + std::to_string(writes[i]) +
                                       " times (expected once)", id);
  u_out_.clear_writes();
  // The inputs: each word read once.
  const std::array<std::uint64_t, 3> now{x0_port_.reads(), u_in_port_.reads(), xref_port_.reads()};
  const std::array<std::size_t, 3> depth{x0_.depth(), u_in_.depth(), xref_.depth()};
  for (int i = 0; i < 3; ++i)
    if (now[i] - reads_at_start_[i] != depth[i])
      reports_.error(std::string(kInputNames[i]) + "_port", std::to_string(now[i] - reads_at_start_[i]) + " reads of " +
                                                          kInputNames[i] + " in the transaction (expected each of its " +
                                                          std::to_string(depth[i]) + " words once)", id);
  reads_at_done_ = now;
  // The scalars: valid in the ap_done cycle.
  auto scalar = [&](const auto& monitor, int w, bool is_signed) -> int64_t {
    const auto& c = monitor.captures();
    if (c.empty() || c.back().cycle != cycle) {
      reports_.error(monitor.name(), monitor.name() + "_ap_vld low in the ap_done cycle", id);
      return 0;
    }
    return is_signed ? signed_of(c.back().value, w) : static_cast<int64_t>(c.back().value & ((std::uint64_t{1} << w) - 1));
  };
  a.j_min = scalar(j_min_, f.cost.w, true);
  a.weight_sum = scalar(weight_sum_, f.weight_sum.w, false);
  a.health = scalar(health_, hls::health_format(f).w, false);
  a.u0 = {scalar(u0_steer_, f.control.w, true), scalar(u0_accel_, f.control.w, true)};
  exact_.actual(a);
  golden_.actual(a);

  TransactionRecord& r = records_.at(id);
  r.timing = ctrl_.completed().back();
  r.completed = true;
  r.coverage = coverage_.values(a, csim_.at(id));
  r.rtl = a.output_value();
  r.actual = a.fields();
  const long long want = model_.info().cycles;
  if (config_.check_cycles && want > 0 && static_cast<long long>(r.timing.latency()) != want)
    reports_.error("ap_ctrl_hs", "latency " + std::to_string(r.timing.latency()) +
                                     " cycles, the generated FSM takes " + std::to_string(want), id);
  items_.erase(id);
  csim_.erase(id);
  if (on_record) on_record(r);
}

}  // namespace mppi::tb
