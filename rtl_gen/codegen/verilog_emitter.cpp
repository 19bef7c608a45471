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
    header();
    ports();
    valid_pipeline();
    for (int st = 0; st < s_.latency; ++st) {
      out_ += "\n  // ---- stage " + std::to_string(st) + " ----\n";
      for (const Node& n : g_.nodes())
        if (n.stage == st && n.op != Op::kOutput) node_line(n, r);
      registers_after(st, r);
    }
    out_ += "\n  // ---- outputs (registered) ----\n";
    for (int id : g_.outputs()) {
      const Node& n = g_.node(id);
      out_ += "  assign " + port_name(n, opt_.module_name) + " = " + verilog::cast(operand_ref(n, 0), n.fmt.w) + ";  // output, " + n.fmt.str() + "\n";
    }
    out_ += "endmodule\n\n`default_nettype wire\n";
    r.verilog = std::move(out_);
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
    std::string c = "// stage " + std::to_string(n.stage) + ", " + to_string(n.op) + ", " + n.fmt.str();
    if (width != n.fmt.w) c += ", low " + std::to_string(width) + " bits";
    return c;
  }

  void node_line(const Node& n, EmitResult& r) {
    const std::string wire = g_.wire_name(n.id);
    const int width = lines_[static_cast<std::size_t>(n.id)].widths[0];
    if (width == 0) {
      out_ += "  // " + wire + ": not emitted, no output reads it (" + comment(n, n.fmt.w).substr(3) + ")\n";
      ++r.not_emitted;
      return;
    }
    std::vector<Ref> ops;
    for (std::size_t j = 0; j < n.operands.size(); ++j) {
      // An operand none of whose bits are read is not declared: give its expression a dummy.
      ops.push_back(read_bits(n.id, j) > 0 ? operand_ref(n, j) : Ref{"1'b0", 1, false});
    }
    const std::string port = port_name(n, opt_.module_name);
    const verilog::NodeCode code = n.op == Op::kInput ? verilog::NodeCode{"", n.fmt.is_signed ? "$signed(" + port + ")" : port}
                                                      : verilog::node_code(g_, n.id, width, ops, wire);
    // An input port whose high bits nothing reads: the port is read whole here, so only this
    // wire's unread bits need the waiver; so do the middle bits of a value whose top bit only a
    // sign test reads (bit demand counts low bits).
    const bool waiver = (n.op == Op::kInput && demand_[static_cast<std::size_t>(n.id)] < n.fmt.w) ||
                        sign_bit_skips_bits(n.id, width);
    if (waiver) {
      out_ += "  /* verilator lint_off UNUSEDSIGNAL */\n";
      ++waivers_;
    }
    if (!code.helper.empty()) out_ += "  " + code.helper + "  // stage " + std::to_string(n.stage) + ", rounded value\n";
    out_ += "  wire " + verilog::range(width, n.fmt.is_signed && width == n.fmt.w) + wire + " = " + code.expr + ";  " +
            comment(n, width) + "\n";
    if (waiver) out_ += "  /* verilator lint_on UNUSEDSIGNAL */\n";
    ++r.wires;
  }

  // The registers at the end of stage st: register d of a value from stage p when p + d - 1 == st.
  void registers_after(int st, EmitResult& r) {
    std::string decls, body;
    for (const Node& n : g_.nodes()) {
      const DelayLine& line = lines_[static_cast<std::size_t>(n.id)];
      const int d = st - n.stage + 1;
      if (n.op == Op::kConst || d < 1 || d > line.length()) continue;
      const Ref reg = ref(n.id, d), prev = ref(n.id, d - 1);
      decls += "  reg " + verilog::range(reg.width, reg.is_signed) + reg.name + ";\n";
      body += "    " + reg.name + " <= " + verilog::cast(prev, reg.width) + ";\n";
      r.register_bits += reg.width;
    }
    if (decls.empty()) return;
    out_ += "  // registers: stage " + std::to_string(st) + " -> " + std::to_string(st + 1) + "\n" + decls;
    out_ += "  always @(posedge clk) begin\n" + body + "  end\n";
  }

  void header() {
    char buf[512];
    const std::string& m = opt_.module_name;
    out_ += "// " + m + ": " + opt_.description + "\n";
    out_ += "// Generated by rtl_gen (mppi-rtl-gen-datapaths); do not edit.\n//\n";
    std::snprintf(buf, sizeof buf,
                  "// %zu IR nodes in %d stages: latency %d cycles, II = 1, clock period %.3f ns\n"
                  "// (longest chained path %.3f ns by the delay model fitted to Yosys sta of 7-series cells,\n"
                  "// rtl_gen/schedule/delay_model.hpp: an open estimate without routing).\n",
                  g_.size(), s_.stages, s_.latency, s_.period_ns, s_.critical_ns);
    out_ += buf;
    out_ += "// out_valid and the outputs follow in_valid and its inputs by " + std::to_string(s_.latency) +
            " cycles. rst (synchronous,\n// active high) clears the valid pipeline only; the data registers have no "
            "reset and no enable.\n//\n// Ports: raw bits of hls fixed-point formats, sW.F (two's complement) or uW.F "
            "(unsigned),\n// W bits with F fraction bits.\n";
    for (const std::vector<int>* side : {&g_.inputs(), &g_.outputs()}) {
      for (int id : *side) {
        const Node& n = g_.node(id);
        const std::string port = port_name(n, opt_.module_name);
        std::snprintf(buf, sizeof buf, "//   %s %-12s %s%s\n", n.op == Op::kInput ? "in " : "out", port.c_str(), n.fmt.str().c_str(),
                      port == n.port ? "" : (" (the datapath's '" + n.port + "': a port may not share the module's name)").c_str());
        out_ += buf;
      }
    }
    out_ += "\n`default_nettype none\n\n";
  }

  void ports() {
    std::vector<std::string> p = {"input wire clk", "input wire rst", "input wire in_valid"};
    const std::string& m = opt_.module_name;
    for (int id : g_.inputs()) p.push_back("input wire " + verilog::range(g_.node(id).fmt.w, false) + port_name(g_.node(id), m));
    p.push_back("output wire out_valid");
    for (int id : g_.outputs()) p.push_back("output wire " + verilog::range(g_.node(id).fmt.w, false) + port_name(g_.node(id), m));
    out_ += "module " + opt_.module_name + " (\n";
    for (std::size_t i = 0; i < p.size(); ++i) out_ += "  " + p[i] + (i + 1 < p.size() ? ",\n" : "\n");
    out_ += ");\n";
  }

  void valid_pipeline() {
    const int l = s_.latency;
    const std::string ls = std::to_string(l);
    out_ += "\n  // The valid bit of the values in register stage k is valid_d[k].\n";
    out_ += "  reg [" + ls + ":1] valid_d;\n";
    out_ += "  always @(posedge clk) begin\n";
    out_ += "    if (rst) valid_d <= " + verilog::literal(0, l, false) + ";\n";
    out_ += l == 1 ? "    else valid_d <= in_valid;\n" : "    else valid_d <= {valid_d[" + std::to_string(l - 1) + ":1], in_valid};\n";
    out_ += "  end\n  assign out_valid = valid_d[" + ls + "];\n";
  }

  const Graph& g_;
  const Schedule& s_;
  const EmitOptions& opt_;
  std::vector<int> demand_;
  std::vector<std::vector<int>> users_;
  std::vector<DelayLine> lines_;
  std::string out_;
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
