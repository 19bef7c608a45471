#include "apps/testbench/accel_environment.hpp"

#include <algorithm>
#include <initializer_list>
#include <stdexcept>

#include "apps/testbench/checks/latency_check.hpp"
#include "apps/testbench/checks/read_once_check.hpp"
#include "apps/testbench/checks/write_once_check.hpp"
#include "apps/testbench/checks/write_phase_check.hpp"
#include "apps/testbench/golden_check.hpp"
#include "hls/update_datapath.hpp"

namespace mppi::tb {

namespace {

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
      ctrl_("ap_ctrl_hs", {&model.pins()}, reports, {.watchdog_cycles = 0}),  // the watchdog is its own component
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
      monitor_("accel_monitor", u_out_, kp.fmt.control.w),
      protocol_("ap_ctrl_hs_relations", {&model.pins()}, reports),
      ap_vld_("ap_vld", reports),
      watchdog_("watchdog", reports, [this] { return ctrl_.oldest(); },
                watchdog_of(model.info(), kp, config.watchdog_cycles)),
      assertions_("design_assertions", reports, model.assertion_failure(),
                  [this] { return ctrl_.oldest(); }),
      coverage_(kp, model.info().G) {
  const vl::AccelInfo& info = model.info();
  if (info.K && (info.K != kp.K || info.N != kp.N))
    throw std::invalid_argument("the RTL model '" + info.design + "' is built for K=" + std::to_string(info.K) +
                                " N=" + std::to_string(info.N) + ", the transactions have K=" + std::to_string(kp.K) +
                                " N=" + std::to_string(kp.N));
  // Sampled in this order each cycle: the output monitors and the write port before the control
  // agent, whose ap_done publishes what they captured in that cycle.
  for (uvm::Component* c : std::initializer_list<uvm::Component*>{
           &x0_port_, &u_in_port_, &xref_port_, &u_out_port_, &seed_, &step_, &j_min_, &weight_sum_, &health_,
           &u0_steer_, &u0_accel_, &ctrl_, &monitor_})
    add(*c);
  // The monitor: input read counts, the scalar outputs into the item, ap_start and ap_done.
  monitor_.input({"x0", x0_.depth(), [this] { return x0_port_.reads(); }, [this] { return x0_port_.last_read_cycle(); }});
  monitor_.input(
      {"u_in", u_in_.depth(), [this] { return u_in_port_.reads(); }, [this] { return u_in_port_.last_read_cycle(); }});
  monitor_.input(
      {"xref", xref_.depth(), [this] { return xref_port_.reads(); }, [this] { return xref_port_.last_read_cycle(); }});
  const hls::KernelFormats& f = kp_->fmt;
  const int cw = f.control.w, jw = f.cost.w, sw = f.weight_sum.w, hw = hls::health_format(f).w;
  auto unsigned_of = [](std::uint64_t v, int w) { return static_cast<int64_t>(port_bits(static_cast<int64_t>(v), w)); };
  monitor_.scalar(j_min_.port, [jw](AccelTransaction& a, std::uint64_t v) { a.j_min = signed_of(v, jw); });
  monitor_.scalar(weight_sum_.port, [=](AccelTransaction& a, std::uint64_t v) { a.weight_sum = unsigned_of(v, sw); });
  monitor_.scalar(health_.port, [=](AccelTransaction& a, std::uint64_t v) { a.health = unsigned_of(v, hw); });
  monitor_.scalar(u0_steer_.port, [cw](AccelTransaction& a, std::uint64_t v) { a.u0[0] = signed_of(v, cw); });
  monitor_.scalar(u0_accel_.port, [cw](AccelTransaction& a, std::uint64_t v) { a.u0[1] = signed_of(v, cw); });
  ctrl_.on_start = [this](std::uint64_t id, std::uint64_t) { load_inputs(id); };
  ctrl_.started.connect([this](const uvm::TxnTiming& t) {
    const Pending& p = pending_.at(t.id);
    monitor_.started(p.item, p.gap);
  });
  ctrl_.finished.connect([this](const uvm::TxnTiming& t) { monitor_.finished(t); });
  connect_checks();
  monitor_.port.connect([this](const FinishedTransaction& ft) { record(ft); });
}

AccelEnvironment::~AccelEnvironment() = default;

template <class Check, class... Args>
Check& AccelEnvironment::check(Args&&... args) {
  auto owned = std::make_unique<Check>(std::forward<Args>(args)...);
  Check& c = *owned;
  expected_.connect([&c](const AccelTransaction& e) { c.expect(e); });
  monitor_.port.connect([&c](const FinishedTransaction& ft) { c.write(ft); });
  add(c);
  checks_.push_back(std::move(owned));
  return c;
}

void AccelEnvironment::connect_checks() {
  // Pin level (uvm_lite): the ap_ctrl_hs relations every cycle, each ap_vld exactly once per
  // transaction in its ap_done cycle, the watchdog, the design's own assertions.
  add(protocol_);
  ap_vld_.watch("j_min", j_min_.port);
  ap_vld_.watch("weight_sum", weight_sum_.port);
  ap_vld_.watch("health", health_.port);
  ap_vld_.watch("u0_steer", u0_steer_.port);
  ap_vld_.watch("u0_accel", u0_accel_.port);
  ctrl_.finished.connect([this](const uvm::TxnTiming& t) { ap_vld_.done(t); });
  add(ap_vld_);
  add(watchdog_);
  add(assertions_);
  // Per finished transaction (checks/).
  exact_ = &check<ScoreboardCheck>("csim_scoreboard", reports_);
  golden_ = &check<ScoreboardCheck>("golden_scoreboard", reports_, GoldenCheck(*kp_));
  check<ReadOnceCheck>(reports_);
  check<WriteOnceCheck>(reports_);
  check<WritePhaseCheck>(reports_);
  check<LatencyCheck>(reports_, config_.check_cycles ? model_.info().cycles : 0);
}

void AccelEnvironment::submit(const AccelTransaction& t, unsigned gap) {
  if (pending_.count(t.id) || records_.count(t.id))
    throw std::invalid_argument("transaction id " + std::to_string(t.id) + " submitted twice");
  Pending p{t, gap, {}};
  p.item.kp = kp_;
  const AccelTransaction e = expected_by_csim(p.item, &p.csim);
  expected_.write(e);
  records_[t.id] = {t.id, t.source, {}, false, golden_applies(e), {}, {}, {}, e.fields()};
  pending_.emplace(t.id, std::move(p));
  ctrl_.request(t.id, gap);
}

// The arrays as the host lays them out (rtl_gen/ACCELERATOR.md): every word its own format's
// raw integer, sign-extended to the port width.
void AccelEnvironment::load_inputs(std::uint64_t id) {
  const AccelTransaction& t = pending_.at(id).item;
  std::vector<std::uint64_t> x0, u, xref;
  for (int64_t r : t.in.x0) x0.push_back(port_bits(r, xw_));
  for (int64_t r : t.in.u) u.push_back(port_bits(r, kp_->fmt.control.w));
  for (int64_t r : t.in.xref) xref.push_back(port_bits(r, xw_));
  x0_.load(x0);
  u_in_.load(u);
  xref_.load(xref);
  seed_.set(t.in.seed);
  step_.set(t.in.step);
}

void AccelEnvironment::record(const FinishedTransaction& f) {
  TransactionRecord& r = records_.at(f.timing.id);
  r.timing = f.timing;
  r.completed = true;
  r.coverage = coverage_.values(f.actual, pending_.at(f.timing.id).csim, last_j_min_);
  for (const std::string& bin : coverage_.collector().illegal_of(r.coverage))
    reports_.error("coverage_illegal", "illegal coverage bin " + bin + " hit: the C simulation saturated a format that cannot saturate", f.timing.id);
  last_j_min_ = f.actual.j_min;
  r.rtl = f.actual.output_value();
  r.actual = f.actual.fields();
  pending_.erase(f.timing.id);
  if (on_record) on_record(r);
}

}  // namespace mppi::tb
