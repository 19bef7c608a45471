#include "rtl_gen/codegen/verilog_emitter.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "rtl_gen/ir/bit_demand.hpp"
#include "rtl_gen/ir/node_plan.hpp"
#include "rtl_gen/codegen/verilog_text.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {
namespace {

using verilog::Ref;

// Per value: the low bits it and each of its registers carry. widths[0] is the wire, widths[d]
// the d-th register: the most any user reading at distance >= d needs, so every register bit is
// read (by a user or by the next register).
struct DelayLine {
  std::vector<int> widths;
  int length() const { return static_cast<int>(widths.size()) - 1; }
};

// Comment items from text lines "// ..." or "//".
void comment_lines(std::vector<vast::Item>& items, const std::string& text) {
  std::size_t start = 0;
  for (std::size_t p = text.find('\n'); p != std::string::npos; p = text.find('\n', start)) {
    const std::string line = text.substr(start, p - start);
    items.push_back(vast::comment(line.size() > 3 ? line.substr(3) : ""));
    start = p + 1;
  }
}

class ModuleWriter {
 public:
  ModuleWriter(const Graph& g, const Schedule& s, const EmitOptions& opt)
      : g_(g), s_(s), opt_(opt), demand_(demanded_bits(g)), users_(user_lists(g)), lines_(g.size()) {
    for (const Node& n : g.nodes()) {
      if (n.stage < 0) throw std::invalid_argument("emit_verilog: node " + std::to_string(n.id) + " is not scheduled");
      if ((n.op == Op::kInput || n.op == Op::kOutput) && !verilog::valid_port_name(n.port)) {
        throw std::invalid_argument("emit_verilog: '" + n.port + "' cannot be a port name");
      }
    }
    for (const Node& n : g.nodes()) plan_line(n);
  }

  EmitResult write() {
    EmitResult r;
    r.module.name = opt_.module_name;
    header(r.module);
    ports(r.module);
    valid_pipeline();
    for (int st = 0; st < s_.latency; ++st) {
      items_.push_back(vast::blank());
      items_.push_back(vast::comment("---- stage " + std::to_string(st) + " ----"));
      for (const Node& n : g_.nodes())
        if (n.stage == st && n.op != Op::kOutput) node_line(n, r);
      registers_after(st, r);
    }
    items_.push_back(vast::blank());
    items_.push_back(vast::comment("---- outputs (registered) ----"));
    for (int id : g_.outputs()) {
      const Node& n = g_.node(id);
      items_.push_back(vast::continuous(vast::ref(port_name(n, opt_.module_name)), verilog::cast(operand_ref(n, 0), n.fmt.w))
                           .with_comment("output, " + n.fmt.str()));
    }
    r.module.items = std::move(items_);
    r.module.postamble = {vast::blank(), vast::directive("`default_nettype wire")};
    r.verilog = vast::print(r.module);
    r.lint_waivers = waivers_;
    return r;
  }

 private:
  // The low bits of its operand j that `user` reads.
  int read_bits(int user, std::size_t j) const {
    const Node& u = g_.node(user);
    return operand_demand(g_, user, j, u.op == Op::kOutput ? u.fmt.w : demand_[static_cast<std::size_t>(user)]);
  }

  void plan_line(const Node& n) {
    DelayLine& line = lines_[static_cast<std::size_t>(n.id)];
    const int wire = n.op == Op::kInput ? n.fmt.w : demand_[static_cast<std::size_t>(n.id)];
    line.widths = {wire};
    if (n.op == Op::kConst) return;  // read directly at any distance
    for (int u : users_[static_cast<std::size_t>(n.id)]) {
      const Node& un = g_.node(u);
      for (std::size_t j = 0; j < un.operands.size(); ++j) {
        if (un.operands[j] != n.id) continue;
        const int bits = read_bits(u, j);
        if (bits == 0) continue;
        const int d = read_distance(g_, u, n.id, s_.latency);
        if (static_cast<int>(line.widths.size()) <= d) line.widths.resize(static_cast<std::size_t>(d) + 1, 0);
        for (int k = 1; k <= d; ++k) line.widths[static_cast<std::size_t>(k)] = std::max(line.widths[static_cast<std::size_t>(k)], bits);
      }
    }
  }

  Ref ref(int id, int distance) const {
    const Node& n = g_.node(id);
    const DelayLine& line = lines_[static_cast<std::size_t>(id)];
    const int d = n.op == Op::kConst ? 0 : distance;
    const int w = line.widths.at(static_cast<std::size_t>(d));
    const std::string name = g_.wire_name(id) + (d == 0 ? "" : "_d" + std::to_string(d));
    return Ref{name, w, n.fmt.is_signed && w == n.fmt.w};
  }

  Ref operand_ref(const Node& user, std::size_t j) const {
    const int o = user.operands[j];
    return ref(o, read_distance(g_, user.id, o, s_.latency));
  }

  // A sign test reads `id`'s top bit and its other users fewer than the bits below it.
  bool sign_bit_skips_bits(int id, int width) const {
    bool sign_test = false;
    int others = 0;
    for (int u : users_[static_cast<std::size_t>(id)]) {
      const Node& un = g_.node(u);
      for (std::size_t j = 0; j < un.operands.size(); ++j) {
        if (un.operands[j] != id) continue;
        if (is_sign_test(g_, u)) sign_test = true;
        else others = std::max(others, operand_demand(g_, u, j, demand_[static_cast<std::size_t>(u)]));
      }
    }
    return sign_test && others < width - 1;
  }

  static std::string comment(const Node& n, int width) {
    std::string c = "stage " + std::to_string(n.stage) + ", " + to_string(n.op) + ", " + n.fmt.str();
    if (width != n.fmt.w) c += ", low " + std::to_string(width) + " bits";
    return c;
  }

  void node_line(const Node& n, EmitResult& r) {
    const std::string wire = g_.wire_name(n.id);
    const int width = lines_[static_cast<std::size_t>(n.id)].widths[0];
    if (width == 0) {
      items_.push_back(vast::comment(wire + ": not emitted, no output reads it (" + comment(n, n.fmt.w) + ")"));
      ++r.not_emitted;
      return;
    }
    std::vector<Ref> ops;
    for (std::size_t j = 0; j < n.operands.size(); ++j) {
      // An operand none of whose bits are read is not declared: give its expression a dummy.
      ops.push_back(read_bits(n.id, j) > 0 ? operand_ref(n, j) : Ref{"", 1, false, true});
    }
    const std::string port = port_name(n, opt_.module_name);
    verilog::NodeCode code = n.op == Op::kInput
                                 ? verilog::NodeCode{std::nullopt, n.fmt.is_signed ? vast::signed_(vast::ref(port)) : vast::ref(port)}
                                 : verilog::node_code(g_, n.id, width, ops, wire);
    // An input port whose high bits nothing reads: the port is read whole here, so only this
    // wire's unread bits need the waiver; so do the middle bits of a value whose top bit only a
    // sign test reads (bit demand counts low bits).
    const bool waiver = (n.op == Op::kInput && demand_[static_cast<std::size_t>(n.id)] < n.fmt.w) ||
                        sign_bit_skips_bits(n.id, width);
    if (waiver) {
      items_.push_back(vast::pragma("verilator lint_off UNUSEDSIGNAL"));
      ++waivers_;
    }
    if (code.helper) {
      items_.push_back(std::move(*code.helper)
                           .with_comment("stage " + std::to_string(n.stage) + ", rounded value")
                           .with_mark({"rounded", wire + "_v", "", n.stage}));
    }
    items_.push_back(verilog::declaration(vast::NetKind::kWire, wire, width, n.fmt.is_signed && width == n.fmt.w, std::move(code.expr))
                         .with_comment(comment(n, width))
                         .with_mark({"node", wire, to_string(n.op), n.stage}));
    if (waiver) items_.push_back(vast::pragma("verilator lint_on UNUSEDSIGNAL"));
    ++r.wires;
  }

  // The registers at the end of stage st: register d of a value from stage p when p + d - 1 == st.
  void registers_after(int st, EmitResult& r) {
    std::vector<vast::Item> decls;
    std::vector<vast::Stmt> body;
    for (const Node& n : g_.nodes()) {
      const DelayLine& line = lines_[static_cast<std::size_t>(n.id)];
      const int d = st - n.stage + 1;
      if (n.op == Op::kConst || d < 1 || d > line.length()) continue;
      const Ref reg = ref(n.id, d), prev = ref(n.id, d - 1);
      decls.push_back(verilog::declaration(vast::NetKind::kReg, reg.name, reg.width, reg.is_signed));
      body.push_back(vast::assign(vast::ref(reg.name), verilog::cast(prev, reg.width)).with_mark({"register", g_.wire_name(n.id), "", d}));
      r.register_bits += reg.width;
    }
    if (decls.empty()) return;
    items_.push_back(vast::comment("registers: stage " + std::to_string(st) + " -> " + std::to_string(st + 1)));
    for (auto& d : decls) items_.push_back(std::move(d));
    items_.push_back(vast::always_ff("clk", {vast::block(std::move(body))}));
  }

  void header(vast::Module& m) const {
    char buf[512];
    const std::string& name = opt_.module_name;
    std::string text = "// " + name + ": " + opt_.description + "\n";
    text += "// Generated by rtl_gen (mppi-rtl-gen-datapaths); do not edit.\n//\n";
    std::snprintf(buf, sizeof buf,
                  "// %zu IR nodes in %d stages: latency %d cycles, II = 1, clock period %.3f ns\n"
                  "// (longest chained path %.3f ns by the delay model fitted to Yosys sta of 7-series cells,\n"
                  "// rtl_gen/schedule/delay_model.hpp: an open estimate without routing).\n",
                  g_.size(), s_.stages, s_.latency, s_.period_ns, s_.critical_ns);
    text += buf;
    text += "// out_valid and the outputs follow in_valid and its inputs by " + std::to_string(s_.latency) +
            " cycles. rst (synchronous,\n// active high) clears the valid pipeline only; the data registers have no "
            "reset and no enable.\n//\n// Ports: raw bits of hls fixed-point formats, sW.F (two's complement) or uW.F "
            "(unsigned),\n// W bits with F fraction bits.\n";
    for (const std::vector<int>* side : {&g_.inputs(), &g_.outputs()}) {
      for (int id : *side) {
        const Node& n = g_.node(id);
        const std::string port = port_name(n, name);
        std::snprintf(buf, sizeof buf, "//   %s %-12s %s%s\n", n.op == Op::kInput ? "in " : "out", port.c_str(), n.fmt.str().c_str(),
                      port == n.port ? "" : (" (the datapath's '" + n.port + "': a port may not share the module's name)").c_str());
        text += buf;
      }
    }
    comment_lines(m.preamble, text);
    m.preamble.push_back(vast::blank());
    m.preamble.push_back(vast::directive("`default_nettype none"));
    m.preamble.push_back(vast::blank());
  }

  void ports(vast::Module& m) const {
    const auto port = [](vast::Direction dir, int width, std::string name) {
      return vast::Port{dir, vast::NetKind::kWire, verilog::port_range(width), std::move(name), {}};
    };
    m.ports = {port(vast::Direction::kInput, 1, "clk"), port(vast::Direction::kInput, 1, "rst"),
               port(vast::Direction::kInput, 1, "in_valid")};
    for (int id : g_.inputs()) m.ports.push_back(port(vast::Direction::kInput, g_.node(id).fmt.w, port_name(g_.node(id), m.name)));
    m.ports.push_back(port(vast::Direction::kOutput, 1, "out_valid"));
    for (int id : g_.outputs()) m.ports.push_back(port(vast::Direction::kOutput, g_.node(id).fmt.w, port_name(g_.node(id), m.name)));
  }

  void valid_pipeline() {
    const int l = s_.latency;
    items_.push_back(vast::blank());
    items_.push_back(vast::comment("The valid bit of the values in register stage k is valid_d[k]."));
    items_.push_back(vast::reg("valid_d", vast::Range{l, 1}));
    const vast::Expr shifted = l == 1 ? vast::ref("in_valid") : vast::concat({vast::slice(vast::ref("valid_d"), l - 1, 1), vast::ref("in_valid")});
    items_.push_back(vast::always_ff(
        "clk", {vast::block({vast::if_(vast::ref("rst"), {vast::assign(vast::ref("valid_d"), verilog::literal(0, l, false))},
                                      {vast::assign(vast::ref("valid_d"), shifted)})})}));
    items_.push_back(vast::continuous(vast::ref("out_valid"), vast::index(vast::ref("valid_d"), l)).with_mark({"valid", "out_valid", "", l}));
  }

  const Graph& g_;
  const Schedule& s_;
  const EmitOptions& opt_;
  std::vector<int> demand_;
  std::vector<std::vector<int>> users_;
  std::vector<DelayLine> lines_;
  std::vector<vast::Item> items_;
  std::size_t waivers_ = 0;
};

}  // namespace

std::string port_name(const Node& n, const std::string& module) {
  if (n.port != module) return n.port;
  return n.port + (n.op == Op::kInput ? "_in" : "_out");
}

EmitResult emit_verilog(const Graph& g, const Schedule& s, const EmitOptions& opt) {
  if (s.latency < 1 || scheduled_latency(g) != s.latency) throw std::invalid_argument("emit_verilog: the graph is not scheduled with this schedule");
  return ModuleWriter(g, s, opt).write();
}

}  // namespace mppi::rtl
