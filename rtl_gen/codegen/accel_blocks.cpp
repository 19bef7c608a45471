// Building blocks of the top level (accel_layout.hpp): the loop counter, delay lines, checked
// instances, small expression helpers.
#include <stdexcept>

#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

std::string lane_prefix(int lane) { return "l" + std::to_string(lane) + "_"; }

Expr zero_extended(Expr e, int from, int to) {
  if (to == from) return e;
  return concat({dec(to - from, 0), std::move(e)});
}

Expr low_bits(Expr e, int have, int want) { return have > want ? slice(std::move(e), want - 1, 0) : e; }

Mark mark(std::string role, std::string target) { return Mark{std::move(role), std::move(target), "", -1}; }

Item valid_wire(std::string name, std::optional<Expr> init) {
  const std::string target = name;
  return wire(std::move(name), std::nullopt, std::move(init)).with_mark(mark("valid", target));
}

Section loop_counter(const Layout& l, const std::string& c, int stage, bool with_valid) {
  const auto r = [&](const char* field) { return ref(c + field); };
  const int gw = l.slot_w, tw = l.step_w, iw = l.trajectory_w;
  const auto restart = [&](bool active) {
    return std::vector<Stmt>{assign(r("_active"), bit(active)), assign(r("_j"), dec(gw, 0)).on_same_line(),
                             assign(r("_t"), dec(tw, 0)).on_same_line(), assign(r("_base"), dec(iw, 0)).on_same_line()};
  };
  // j wraps at G; then t steps, wrapping at N, when the base moves to the next group.
  const Stmt next_slot = if_(
      r("_last_j"),
      {assign(r("_j"), dec(gw, 0)),
       if_(r("_last_t"), {assign(r("_t"), dec(tw, 0)), assign(r("_base"), add(r("_base"), dec(iw, l.G)))},
           {assign(r("_t"), add(r("_t"), dec(tw, 1)))})},
      {assign(r("_j"), add(r("_j"), dec(gw, 1)))});
  const Stmt step = if_(r("_active"), {if_(r("_last"), {assign(r("_active"), bit(false))}), next_slot});
  Section s;
  s.push_back(comment("loop counter " + c));
  s.push_back(reg(c + "_active"));
  s.push_back(reg(c + "_j", bits(gw)));
  s.push_back(reg(c + "_t", bits(tw)));
  s.push_back(reg(c + "_base", bits(iw)));
  if (with_valid) {
    s.push_back(wire(c + "_i", bits(iw), add(r("_base"), zero_extended(r("_j"), gw, iw))));
    s.push_back(valid_wire(c + "_valid", land(r("_active"), paren(lt(r("_i"), dec(iw, l.per_lane))))));
  }
  s.push_back(wire(c + "_last_j", std::nullopt, eq(r("_j"), dec(gw, l.G - 1))));
  s.push_back(wire(c + "_last_t", std::nullopt, eq(r("_t"), dec(tw, l.N - 1))));
  s.push_back(wire(c + "_last", std::nullopt,
                   land(land(land(r("_active"), r("_last_j")), r("_last_t")),
                        eq(r("_base"), dec(iw, static_cast<long long>(l.groups - 1) * l.G)))));
  s.push_back(always_ff("ap_clk", {block({if_(ref("ap_rst"), restart(false),
                                                {if_(r("_start"), restart(true), {step})})})}));
  for (Item& i : s) i.stage = stage;
  return s;
}

Section delay_line(const std::string& name, int width, int depth, Expr in, const std::string& out) {
  if (depth == 0) return {continuous(ref(out), std::move(in))};
  std::vector<Stmt> shift = {assign(index(ref(name), 0), std::move(in))};
  if (depth > 1)
    shift.push_back(for_("s", number(1), lt(ref("s"), number(depth)), add(ref("s"), number(1)),
                         {assign(index(ref(name), ref("s")), index(ref(name), binary(ref("s"), "-", number(1))))}));
  return {reg(name, bits(width), {depth}).with_mark(mark("delay line", name)), always_ff("ap_clk", {block(std::move(shift))}),
          continuous(ref(out), index(ref(name), number(depth - 1).with_mark(mark("tap", name))))};
}

Item instance_of(const Module& module, const std::string& name, std::map<std::string, Expr> by_port,
                 const std::set<std::string>& breaks) {
  std::vector<Connection> c;
  for (const Port& p : module.ports) {
    auto it = by_port.find(p.name);
    if (it == by_port.end()) throw std::logic_error("accelerator: " + name + " leaves port " + p.name + " of " + module.name + " open");
    c.push_back(Connection{p.name, std::move(it->second), breaks.count(p.name) > 0});
    by_port.erase(it);
  }
  if (!by_port.empty()) throw std::logic_error("accelerator: " + module.name + " has no port " + by_port.begin()->first);
  return instance(module.name, name, std::move(c));
}

const Module& module_named(const Modules& modules, const std::string& name) {
  const auto it = modules.find(name);
  if (it == modules.end() || !it->second) throw std::logic_error("accelerator: no module " + name);
  return *it->second;
}

}  // namespace mppi::rtl::accel
