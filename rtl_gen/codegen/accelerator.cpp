#include "rtl_gen/codegen/accelerator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "hls/update_datapath.hpp"
#include "rtl_gen/codegen/verilator_ports.hpp"
#include "rtl_gen/trace/datapaths.hpp"

namespace mppi::rtl {
namespace {

// Bits for an unsigned counter holding 0 .. max (at least 1).
int bits_for(long long max) {
  int b = 1;
  while ((1LL << b) <= max) ++b;
  return b;
}

std::string lit(int width, long long raw) {
  const unsigned long long mask = width >= 64 ? ~0ULL : (1ULL << width) - 1;
  std::ostringstream s;
  s << width << "'h" << std::hex << (static_cast<unsigned long long>(raw) & mask);
  return s.str();
}
std::string dec(int width, long long v) { return std::to_string(width) + "'d" + std::to_string(v); }
std::string range(int w) {
  std::string s = "[";  // appended, not "[" + ...: GCC 12 gives a false -Wrestrict for that
  s += std::to_string(w - 1);
  s += ":0]";
  return s;
}
// e (width from) zero-extended to width to (to >= from).
std::string zext(const std::string& e, int from, int to) {
  if (to == from) return e;
  return "{" + std::to_string(to - from) + "'d0, " + e + "}";
}

// The per-loop counters of ACCELERATOR.md ("three loop counters, one schedule"): slot j wraps
// at G, step t at N, the group base advances by G, so trajectory i = base + j needs no divider;
// valid only for i < K/P (the last group may be partial). Started by `<c>_start`.
std::string loop_counter(const std::string& c, int G, int N, int groups, int per_lane, int GW, int TW, int IW) {
  std::ostringstream v;
  v << "  // loop counter " << c << "\n"
    << "  reg " << c << "_active;\n"
    << "  reg " << range(GW) << " " << c << "_j;\n"
    << "  reg " << range(TW) << " " << c << "_t;\n"
    << "  reg " << range(IW) << " " << c << "_base;\n"
    << "  wire " << range(IW) << " " << c << "_i = " << c << "_base + " << zext(c + "_j", GW, IW) << ";\n"
    << "  wire " << c << "_valid = " << c << "_active && (" << c << "_i < " << dec(IW, per_lane) << ");\n"
    << "  wire " << c << "_last_j = " << c << "_j == " << dec(GW, G - 1) << ";\n"
    << "  wire " << c << "_last_t = " << c << "_t == " << dec(TW, N - 1) << ";\n"
    << "  wire " << c << "_last = " << c << "_active && " << c << "_last_j && " << c << "_last_t && " << c
    << "_base == " << dec(IW, static_cast<long long>(groups - 1) * G) << ";\n"
    << "  always @(posedge ap_clk) begin\n"
    << "    if (ap_rst) begin\n"
    << "      " << c << "_active <= 1'b0; " << c << "_j <= " << dec(GW, 0) << "; " << c << "_t <= " << dec(TW, 0)
    << "; " << c << "_base <= " << dec(IW, 0) << ";\n"
    << "    end else if (" << c << "_start) begin\n"
    << "      " << c << "_active <= 1'b1; " << c << "_j <= " << dec(GW, 0) << "; " << c << "_t <= " << dec(TW, 0)
    << "; " << c << "_base <= " << dec(IW, 0) << ";\n"
    << "    end else if (" << c << "_active) begin\n"
    << "      if (" << c << "_last) " << c << "_active <= 1'b0;\n"
    << "      if (" << c << "_last_j) begin\n"
    << "        " << c << "_j <= " << dec(GW, 0) << ";\n"
    << "        if (" << c << "_last_t) begin\n"
    << "          " << c << "_t <= " << dec(TW, 0) << ";\n"
    << "          " << c << "_base <= " << c << "_base + " << dec(IW, G) << ";\n"
    << "        end else " << c << "_t <= " << c << "_t + " << dec(TW, 1) << ";\n"
    << "      end else " << c << "_j <= " << c << "_j + " << dec(GW, 1) << ";\n"
    << "    end\n"
    << "  end\n";
  return v.str();
}

// A delay line of d stages (d >= 0) from `in` to `out`, both declared by the caller as wires.
std::string delay_line(const std::string& name, int width, int d, const std::string& in, const std::string& out) {
  std::ostringstream v;
  if (d == 0) {
    v << "  assign " << out << " = " << in << ";\n";
    return v.str();
  }
  v << "  reg " << range(width) << " " << name << " [0:" << d - 1 << "];\n"
    << "  always @(posedge ap_clk) begin\n"
    << "    " << name << "[0] <= " << in << ";\n";
  if (d > 1) v << "    for (int s = 1; s < " << d << "; s = s + 1) " << name << "[s] <= " << name << "[s - 1];\n";
  v << "  end\n"
    << "  assign " << out << " = " << name << "[" << d - 1 << "];\n";
  return v.str();
}

}  // namespace

AcceleratorBuild emit_accelerator(const hls::KernelParams& kp, const std::filesystem::path& out_dir, double period_ns,
                                  const std::string& suffix) {
  kp.validate();
  const hls::KernelFormats& f = kp.fmt;
  AcceleratorBuild b;
  std::filesystem::create_directories(out_dir);
  b.datapaths = emit_datapaths(kp, out_dir, period_ns);
  for (const auto& e : b.datapaths) {
    if (e.build.name == "seed") b.depths.seed = e.build.schedule.latency;
    if (e.build.name == "noise") b.depths.noise = e.build.schedule.latency;
    if (e.build.name == "rollout") b.depths.rollout = e.build.schedule.latency;
    if (e.build.name == "weight") b.depths.weight = e.build.schedule.latency;
  }
  b.tail.build = build_datapath("tail", kp, period_ns);
  b.tail.emitted = emit_verilog(b.tail.build.graph, b.tail.build.schedule,
                                {"tail", "stage 4's tail: 1/S, normalise, moving average, clamp, shift, health"});
  write_if_changed(out_dir / "tail.v", b.tail.emitted.verilog);
  write_if_changed(out_dir / "tail_ports.h", emit_verilator_ports(b.tail.build.graph, b.tail.build.schedule, "tail"));
  b.depths.tail = b.tail.build.schedule.latency;
  b.model = predict_latency(kp.K, kp.N, kp.P, b.depths);

  const int K = kp.K, N = kp.N, P = kp.P, KP = K / P;
  const int G = b.model.G, groups = b.model.groups;
  const int Ls = b.depths.seed, Ln = b.depths.noise, Lr = b.depths.rollout, Lw = b.depths.weight, Lt = b.depths.tail;
  if (G < Ln || G < Lr) throw std::logic_error("accelerator: G below a loop depth");
  const int PW = f.pos.w, YW = f.yaw.w, VW = f.vel.w, CW = f.control.w, NW = f.noise.w, JW = f.cost.w;
  const int EW = f.weight.w, SW = f.weight_sum.w, UW = f.update.w, HW = hls::health_format(f).w;
  const int XW = std::max({PW, YW, VW});
  const int UA = bits_for(2 * N - 1), XA = bits_for(4 * N - 1), LA = bits_for(4 * N);
  const int GW = bits_for(G - 1), TW = bits_for(N - 1), IW = bits_for(static_cast<long long>(groups) * G);
  const int KPW = bits_for(KP - 1), WCW = bits_for(KP + Lw), WIW = bits_for(2 * N);
  // e * w exact (e unsigned, so one zero bit on top), then truncated to the update format as
  // mul(e, w, f.update) does (kT; it cannot saturate: KernelParams::validate).
  const int PRW = EW + 1 + NW, SH = f.weight.f + f.noise.f - f.update.f;
  if (SH < 0 || PRW - SH > UW) throw std::logic_error("accelerator: e * w does not fit the update format");
  const int delay_total = Ls + Ln + Lr;

  // Stage-cost weights: the last step's and the others' (hls::step_weights).
  auto qraw = [&](int t, int i) { return hls::from_double(hls::step_weights(kp, t)[static_cast<std::size_t>(i)], f.cost).raw; };
  const char* qn[4] = {"q_x", "q_y", "q_yaw", "q_v"};

  std::ostringstream v;
  v << "// mppi_accel: one MPPI iteration (rtl_gen/ACCELERATOR.md), generated by rtl_gen (accelerator.hpp).\n"
    << "// K = " << K << ", N = " << N << ", P = " << P << " lanes, G = " << G << " trajectories in flight per lane, "
    << groups << " group(s); clock " << period_ns << " ns.\n"
    << "// Module latencies: seed " << Ls << ", noise " << Ln << ", rollout " << Lr << ", weight " << Lw << ", tail " << Lt
    << ".\n"
    << "// Formats: pos " << f.pos.str() << ", yaw " << f.yaw.str() << " (turns), vel " << f.vel.str() << ", control "
    << f.control.str() << ", noise " << f.noise.str() << ", cost " << f.cost.str() << ", weight " << f.weight.str()
    << ", weight_sum " << f.weight_sum.str() << ", update " << f.update.str() << ", health "
    << hls::health_format(f).str() << ".\n"
    << "// Interface: Vitis ap_ctrl_hs; x0, u_in, xref are ap_memory reads (latency 1), u_out ap_memory writes.\n"
    << "module mppi_accel (\n"
    << "  input wire ap_clk,\n  input wire ap_rst,\n  input wire ap_start,\n  output wire ap_done,\n"
    << "  output wire ap_idle,\n  output wire ap_ready,\n"
    << "  output wire [1:0] x0_address0,\n  output wire x0_ce0,\n  input wire " << range(XW) << " x0_q0,\n"
    << "  output wire " << range(UA) << " u_in_address0,\n  output wire u_in_ce0,\n  input wire " << range(CW)
    << " u_in_q0,\n"
    << "  output wire " << range(XA) << " xref_address0,\n  output wire xref_ce0,\n  input wire " << range(XW)
    << " xref_q0,\n"
    << "  output wire " << range(UA) << " u_out_address0,\n  output wire u_out_ce0,\n  output wire u_out_we0,\n"
    << "  output wire " << range(CW) << " u_out_d0,\n"
    << "  input wire [31:0] seed,\n  input wire [31:0] step,\n"
    << "  output reg " << range(JW) << " j_min,\n  output wire j_min_ap_vld,\n"
    << "  output reg " << range(SW) << " weight_sum,\n  output wire weight_sum_ap_vld,\n"
    << "  output reg " << range(HW) << " health,\n  output wire health_ap_vld,\n"
    << "  output reg " << range(CW) << " u0_steer,\n  output wire u0_steer_ap_vld,\n"
    << "  output reg " << range(CW) << " u0_accel,\n  output wire u0_accel_ap_vld\n"
    << ");\n\n";

  // ---- control -------------------------------------------------------------------------------
  v << "  localparam [2:0] S_IDLE = 3'd0, S_LOAD = 3'd1, S_ROLL = 3'd2, S_WEIGHT = 3'd3, S_TREE = 3'd4,\n"
    << "                   S_TAIL = 3'd5, S_WRITE = 3'd6, S_DONE = 3'd7;\n"
    << "  reg [2:0] state;\n"
    << "  reg tail_sent;\n"
    << "  wire tail_out_valid;\n"
    << "  assign ap_idle = state == S_IDLE;\n"
    << "  assign ap_done = state == S_DONE;\n"
    << "  assign ap_ready = ap_done;  // a block-level kernel takes new inputs when it is done\n"
    << "  assign j_min_ap_vld = ap_done;\n  assign weight_sum_ap_vld = ap_done;\n  assign health_ap_vld = ap_done;\n"
    << "  assign u0_steer_ap_vld = ap_done;\n  assign u0_accel_ap_vld = ap_done;\n"
    << "  reg [31:0] seed_r, step_r;  // sampled at ap_start\n\n";

  // ---- load phase ----------------------------------------------------------------------------
  v << "  // Load: all three arrays read in parallel, address la, data one cycle later (lc).\n"
    << "  reg " << range(LA) << " la;\n"
    << "  reg " << range(LA) << " lc;\n"
    << "  reg lc_valid;\n"
    << "  wire loading = state == S_LOAD && la < " << dec(LA, 4 * N) << ";\n"
    << "  assign x0_ce0 = loading && la < " << dec(LA, 4) << ";\n"
    << "  assign x0_address0 = la[1:0];\n"
    << "  assign u_in_ce0 = loading && la < " << dec(LA, 2 * N) << ";\n"
    << "  assign u_in_address0 = la" << (LA > UA ? "[" + std::to_string(UA - 1) + ":0]" : "") << ";\n"
    << "  assign xref_ce0 = loading;\n"
    << "  assign xref_address0 = la" << (LA > XA ? "[" + std::to_string(XA - 1) + ":0]" : "") << ";\n"
    << "  wire roll_start = state == S_LOAD && la == " << dec(LA, 4 * N) << ";\n"
    << "  reg " << range(PW) << " x0_x, x0_y;\n  reg " << range(YW) << " x0_yaw;\n  reg " << range(VW) << " x0_v;\n"
    << "  reg " << range(CW) << " u_rf [0:" << 2 * N - 1 << "];\n"
    << "  reg " << range(PW) << " ref_x_rf [0:" << N - 1 << "];\n"
    << "  reg " << range(PW) << " ref_y_rf [0:" << N - 1 << "];\n"
    << "  reg " << range(YW) << " ref_yaw_rf [0:" << N - 1 << "];\n"
    << "  reg " << range(VW) << " ref_v_rf [0:" << N - 1 << "];\n"
    << "  wire " << range(TW) << " lc_t = lc[" << TW + 1 << ":2];\n"
    << "  always @(posedge ap_clk) begin\n"
    << "    lc <= la;\n"
    << "    lc_valid <= loading;\n"
    << "    if (lc_valid) begin\n"
    << "      if (lc == " << dec(LA, 0) << ") x0_x <= x0_q0[" << PW - 1 << ":0];\n"
    << "      if (lc == " << dec(LA, 1) << ") x0_y <= x0_q0[" << PW - 1 << ":0];\n"
    << "      if (lc == " << dec(LA, 2) << ") x0_yaw <= x0_q0[" << YW - 1 << ":0];\n"
    << "      if (lc == " << dec(LA, 3) << ") x0_v <= x0_q0[" << VW - 1 << ":0];\n"
    << "      if (lc < " << dec(LA, 2 * N) << ") u_rf[lc" << (LA > UA ? "[" + std::to_string(UA - 1) + ":0]" : "")
    << "] <= u_in_q0;\n"
    << "      case (lc[1:0])\n"
    << "        2'd0: ref_x_rf[lc_t] <= xref_q0[" << PW - 1 << ":0];\n"
    << "        2'd1: ref_y_rf[lc_t] <= xref_q0[" << PW - 1 << ":0];\n"
    << "        2'd2: ref_yaw_rf[lc_t] <= xref_q0[" << YW - 1 << ":0];\n"
    << "        default: ref_v_rf[lc_t] <= xref_q0[" << VW - 1 << ":0];\n"
    << "      endcase\n"
    << "    end\n"
    << "  end\n\n";

  // ---- rollout phase: counters ---------------------------------------------------------------
  v << "  // Rollout: the seed loop starts with the phase, the noise loop L_seed later, the rollout loop\n"
    << "  // L_seed + L_noise later, and the rollout outputs (ro) L_rollout after that.\n"
    << "  reg [" << delay_total << ":1] start_d;\n"
    << "  always @(posedge ap_clk) start_d <= ap_rst ? " << dec(delay_total, 0) << " : {start_d["
    << delay_total - 1 << ":1], roll_start}"
    << ";\n";
  if (delay_total < 2) throw std::logic_error("accelerator: datapath latencies too short");
  v << "  wire sl_start = roll_start;\n"
    << "  wire nl_start = start_d[" << Ls << "];\n"
    << "  wire rl_start = start_d[" << Ls + Ln << "];\n"
    << "  wire ro_start = start_d[" << delay_total << "];\n";
  for (const char* c : {"sl", "nl", "rl", "ro"}) v << loop_counter(c, G, N, groups, KP, GW, TW, IW);
  v << "  wire rl_t0 = rl_t == " << dec(TW, 0) << ";\n"
    << "  wire " << range(TW + 1) << " rl_u_steer = {rl_t, 1'b0};\n"
    << "  wire " << range(TW + 1) << " rl_u_accel = {rl_t, 1'b1};\n"
    << "  wire rl_final = rl_t == " << dec(TW, N - 1) << ";\n";
  for (int i = 0; i < 4; ++i)
    v << "  wire " << range(JW) << " rl_" << qn[i] << " = rl_final ? " << lit(JW, qraw(N - 1, i)) << " : "
      << lit(JW, qraw(0, i)) << ";\n";
  v << "  wire cost_write = ro_valid && ro_t == " << dec(TW, N - 1) << ";\n\n";

  // ---- lanes ---------------------------------------------------------------------------------
  for (int p = 0; p < P; ++p) {
    const std::string l = "l" + std::to_string(p) + "_";
    v << "  // ---- lane " << p << ": trajectories k = " << P << " i + " << p << "\n";
    v << "  wire " << l << "seed_valid;\n  wire [31:0] " << l << "seed_state;\n"
      << "  wire [31:0] " << l << "k = " << zext("sl_i", IW, 32) << " * 32'd" << P << " + 32'd" << p << ";\n"
      << "  seed " << l << "seed (.clk(ap_clk), .rst(ap_rst), .in_valid(sl_valid && sl_t == " << dec(TW, 0)
      << "), .seed_in(seed_r), .step(step_r), .k(" << l << "k), .out_valid(" << l << "seed_valid), .state(" << l
      << "seed_state));\n";
    // Noise loop: t = 0 takes the seed module's state, later steps the fed-back state_next.
    v << "  wire [31:0] " << l << "state_next, " << l << "state_fb;\n"
      << "  wire " << l << "noise_valid;\n"
      << "  wire " << range(NW) << " " << l << "w_steer, " << l << "w_accel;\n"
      << "  wire nl_t0_" << p << " = nl_t == " << dec(TW, 0) << ";\n"
      << "  noise " << l << "noise (.clk(ap_clk), .rst(ap_rst), .in_valid(nl_t0_" << p << " ? " << l
      << "seed_valid : nl_valid), .state(nl_t0_" << p << " ? " << l << "seed_state : " << l << "state_fb), .out_valid("
      << l << "noise_valid), .state_next(" << l << "state_next), .w_steer(" << l << "w_steer), .w_accel(" << l
      << "w_accel));\n"
      << delay_line(l + "state_dl", 32, G - Ln, l + "state_next", l + "state_fb");
    // Rollout loop: t = 0 takes x0 and cost 0, later steps the fed-back state.
    const int RW = 2 * PW + YW + VW + JW;
    v << "  wire " << range(PW) << " " << l << "x_next, " << l << "y_next, " << l << "x_fb, " << l << "y_fb;\n"
      << "  wire " << range(YW) << " " << l << "yaw_next, " << l << "yaw_fb;\n"
      << "  wire " << range(VW) << " " << l << "v_next, " << l << "v_fb;\n"
      << "  wire " << range(JW) << " " << l << "cost_next, " << l << "cost_fb;\n"
      << "  wire " << l << "roll_valid;\n"
      << "  rollout " << l << "rollout (.clk(ap_clk), .rst(ap_rst), .in_valid(rl_valid),\n"
      << "    .x(rl_t0 ? x0_x : " << l << "x_fb), .y(rl_t0 ? x0_y : " << l << "y_fb), .yaw(rl_t0 ? x0_yaw : " << l
      << "yaw_fb), .v(rl_t0 ? x0_v : " << l << "v_fb),\n"
      << "    .cost(rl_t0 ? " << dec(JW, 0) << " : " << l << "cost_fb), .u_steer(u_rf[rl_u_steer]), .u_accel(u_rf[rl_u_accel]),\n"
      << "    .ref_x(ref_x_rf[rl_t]), .ref_y(ref_y_rf[rl_t]), .ref_yaw(ref_yaw_rf[rl_t]), .ref_v(ref_v_rf[rl_t]),\n"
      << "    .q_x(rl_q_x), .q_y(rl_q_y), .q_yaw(rl_q_yaw), .q_v(rl_q_v), .w_steer(" << l << "w_steer), .w_accel(" << l
      << "w_accel),\n"
      << "    .out_valid(" << l << "roll_valid), .x_next(" << l << "x_next), .y_next(" << l << "y_next), .yaw_next(" << l
      << "yaw_next), .v_next(" << l << "v_next), .cost_next(" << l << "cost_next));\n"
      << "  wire " << range(RW) << " " << l << "roll_fb;\n"
      << delay_line(l + "roll_dl", RW, G - Lr,
                    "{" + l + "x_next, " + l + "y_next, " + l + "yaw_next, " + l + "v_next, " + l + "cost_next}",
                    l + "roll_fb")
      << "  assign {" << l << "x_fb, " << l << "y_fb, " << l << "yaw_fb, " << l << "v_fb, " << l << "cost_fb} = " << l
      << "roll_fb;\n";
    // Memories: noise banks (bank 2t steer, 2t + 1 accel) and costs, one trajectory per address.
    v << "  reg " << range(NW) << " " << l << "nmem [0:" << 2 * N - 1 << "][0:" << KP - 1 << "];\n"
      << "  reg " << range(JW) << " " << l << "cmem [0:" << KP - 1 << "];\n"
      << "  always @(posedge ap_clk) begin\n"
      << "    if (rl_valid && " << l << "noise_valid) begin\n"
      << "      " << l << "nmem[rl_u_steer][rl_i" << (IW > KPW ? "[" + std::to_string(KPW - 1) + ":0]" : "") << "] <= "
      << l << "w_steer;\n"
      << "      " << l << "nmem[rl_u_accel][rl_i" << (IW > KPW ? "[" + std::to_string(KPW - 1) + ":0]" : "") << "] <= "
      << l << "w_accel;\n"
      << "    end\n"
      << "    if (cost_write && " << l << "roll_valid) " << l << "cmem[ro_i"
      << (IW > KPW ? "[" + std::to_string(KPW - 1) + ":0]" : "") << "] <= " << l << "cost_next;\n"
      << "  end\n\n";
  }

  // ---- running minimum ------------------------------------------------------------------------
  v << "  // Running minimum over the costs as they leave the lanes (all lanes write together).\n";
  v << "  wire " << range(JW) << " cmin_0 = l0_cost_next;\n";
  for (int p = 1; p < P; ++p)
    v << "  wire " << range(JW) << " cmin_" << p << " = $signed(l" << p << "_cost_next) < $signed(cmin_" << p - 1
      << ") ? l" << p << "_cost_next : cmin_" << p - 1 << ";\n";
  v << "  reg jmin_any;\n"
    << "  always @(posedge ap_clk) begin\n"
    << "    if (state == S_LOAD) jmin_any <= 1'b0;\n"
    << "    else if (cost_write) begin\n"
    << "      jmin_any <= 1'b1;\n"
    << "      if (!jmin_any || $signed(cmin_" << P - 1 << ") < $signed(j_min)) j_min <= cmin_" << P - 1 << ";\n"
    << "    end\n"
    << "  end\n\n";

  // ---- weighting pass ------------------------------------------------------------------------
  v << "  // Weighting: costs read at wc, the noise row L_weight cycles later (nr), so that both meet\n"
    << "  // the weight module's e; exact MACs per lane, then the lanes' sums added (S_TREE).\n"
    << "  reg " << range(WCW) << " wc;\n"
    << "  reg " << range(KPW) << " nr;\n"
    << "  reg rd_valid;\n"
    << "  wire wc_issue = state == S_WEIGHT && wc < " << dec(WCW, KP) << ";\n"
    << "  always @(posedge ap_clk) begin\n"
    << "    rd_valid <= wc_issue;\n"
    << "    if (state != S_WEIGHT) nr <= " << dec(KPW, 0) << ";\n"
    << "    else if (wc >= " << dec(WCW, Lw) << ") nr <= nr + " << dec(KPW, 1) << ";\n"
    << "  end\n";
  for (int p = 0; p < P; ++p) {
    const std::string l = "l" + std::to_string(p) + "_";
    v << "  reg " << range(JW) << " " << l << "cq;\n"
      << "  reg " << range(NW) << " " << l << "nq [0:" << 2 * N - 1 << "];\n"
      << "  wire " << l << "e_valid;\n  wire " << range(EW) << " " << l << "e;\n"
      << "  weight " << l << "weight (.clk(ap_clk), .rst(ap_rst), .in_valid(rd_valid), .J(" << l << "cq), .Jmin(j_min), .out_valid("
      << l << "e_valid), .e(" << l << "e));\n"
      << "  reg " << range(SW) << " " << l << "S;\n"
      << "  reg " << range(UW) << " " << l << "acc [0:" << 2 * N - 1 << "];\n"
      << "  always @(posedge ap_clk) begin\n"
      << "    if (wc_issue) " << l << "cq <= " << l << "cmem[wc" << (WCW > KPW ? "[" + std::to_string(KPW - 1) + ":0]" : "")
      << "];\n"
      << "    for (int b = 0; b < " << 2 * N << "; b = b + 1) " << l << "nq[b] <= " << l << "nmem[b][nr];\n"
      << "  end\n";
    for (int bk = 0; bk < 2 * N; ++bk) {
      const std::string pr = l + "p" + std::to_string(bk);
      v << "  /* verilator lint_off UNUSEDSIGNAL */  // the low bits the update format truncates\n"
        << "  wire signed " << range(PRW) << " " << pr << " = $signed({1'b0, " << l << "e}) * $signed(" << l << "nq["
        << bk << "]);\n"
        << "  /* verilator lint_on UNUSEDSIGNAL */\n";
      ++b.lint_waivers;
      const std::string q = pr + "[" + std::to_string(PRW - 1) + ":" + std::to_string(SH) + "]";
      v << "  wire " << range(UW) << " " << pr << "_u = " << (PRW - SH == UW ? q : "{{" + std::to_string(UW - (PRW - SH)) + "{" + pr + "[" + std::to_string(PRW - 1) + "]}}, " + q + "}") << ";\n";
    }
    v << "  always @(posedge ap_clk) begin\n"
      << "    if (state != S_WEIGHT) begin\n"
      << "      " << l << "S <= " << dec(SW, 0) << ";\n"
      << "      for (int b = 0; b < " << 2 * N << "; b = b + 1) " << l << "acc[b] <= " << dec(UW, 0) << ";\n"
      << "    end else if (" << l << "e_valid) begin\n"
      << "      " << l << "S <= " << l << "S + " << zext(l + "e", EW, SW) << ";\n";
    for (int bk = 0; bk < 2 * N; ++bk)
      v << "      " << l << "acc[" << bk << "] <= " << l << "acc[" << bk << "] + " << l << "p" << bk << "_u;\n";
    v << "    end\n"
      << "  end\n";
  }
  // Lane sums: exact, so one registered adder stage of all lanes gives the kernel's bits.
  v << "  reg " << range(SW) << " S_all;\n"
    << "  reg " << range(UW) << " acc_all [0:" << 2 * N - 1 << "];\n"
    << "  always @(posedge ap_clk) begin\n"
    << "    if (state == S_TREE) begin\n"
    << "      S_all <= l0_S";
  for (int p = 1; p < P; ++p) v << " + l" << p << "_S";
  v << ";\n"
    << "      for (int b = 0; b < " << 2 * N << "; b = b + 1) acc_all[b] <= l0_acc[b]";
  for (int p = 1; p < P; ++p) v << " + l" << p << "_acc[b]";
  v << ";\n"
    << "    end\n"
    << "  end\n\n";

  // ---- tail and writes ----------------------------------------------------------------------
  v << "  // Stage 4's tail (one traced module), then 2N writes of the shifted sequence.\n";
  for (int i = 0; i < 2 * N; ++i) v << "  wire " << range(CW) << " u_next_" << i << ";\n";
  v << "  wire " << range(CW) << " tail_u0_steer, tail_u0_accel;\n  wire " << range(HW) << " tail_health;\n"
    << "  tail u_tail (.clk(ap_clk), .rst(ap_rst), .in_valid(state == S_TAIL && !tail_sent)";
  for (int i = 0; i < 2 * N; ++i) v << ", .acc_" << i << "(acc_all[" << i << "])";
  v << ", .S(S_all)";
  for (int i = 0; i < 2 * N; ++i) v << ", .u_" << i << "(u_rf[" << i << "])";
  v << ",\n    .out_valid(tail_out_valid)";
  for (int i = 0; i < 2 * N; ++i) v << ", .u_next_" << i << "(u_next_" << i << ")";
  v << ", .u0_steer(tail_u0_steer), .u0_accel(tail_u0_accel), .health(tail_health));\n"
    << "  reg " << range(CW) << " un_rf [0:" << 2 * N - 1 << "];\n"
    << "  reg " << range(WIW) << " wi;\n"
    << "  assign u_out_ce0 = state == S_WRITE;\n"
    << "  assign u_out_we0 = state == S_WRITE;\n"
    << "  assign u_out_address0 = wi" << (WIW > UA ? "[" + std::to_string(UA - 1) + ":0]" : "") << ";\n"
    << "  assign u_out_d0 = un_rf[wi" << (WIW > UA ? "[" + std::to_string(UA - 1) + ":0]" : "") << "];\n\n";

  // ---- the FSM ------------------------------------------------------------------------------
  v << "  always @(posedge ap_clk) begin\n"
    << "    if (ap_rst) begin\n"
    << "      state <= S_IDLE;\n"
    << "      la <= " << dec(LA, 0) << ";\n"
    << "      wc <= " << dec(WCW, 0) << ";\n"
    << "      wi <= " << dec(WIW, 0) << ";\n"
    << "      tail_sent <= 1'b0;\n"
    << "    end else begin\n"
    << "      case (state)\n"
    << "        S_IDLE: if (ap_start) begin\n"
    << "          seed_r <= seed;\n          step_r <= step;\n          la <= " << dec(LA, 0) << ";\n"
    << "          state <= S_LOAD;\n"
    << "        end\n"
    << "        S_LOAD: begin\n"
    << "          la <= la + " << dec(LA, 1) << ";\n"
    << "          if (roll_start) state <= S_ROLL;\n"
    << "        end\n"
    << "        S_ROLL: if (ro_last) begin\n"
    << "          wc <= " << dec(WCW, 0) << ";\n          state <= S_WEIGHT;\n"
    << "        end\n"
    << "        S_WEIGHT: begin\n"
    << "          wc <= wc + " << dec(WCW, 1) << ";\n"
    << "          if (wc == " << dec(WCW, KP + Lw) << ") state <= S_TREE;\n"
    << "        end\n"
    << "        S_TREE: begin\n          tail_sent <= 1'b0;\n          state <= S_TAIL;\n        end\n"
    << "        S_TAIL: begin\n"
    << "          tail_sent <= 1'b1;\n"
    << "          if (tail_out_valid) begin\n";
  for (int i = 0; i < 2 * N; ++i) v << "            un_rf[" << i << "] <= u_next_" << i << ";\n";
  v << "            u0_steer <= tail_u0_steer;\n            u0_accel <= tail_u0_accel;\n"
    << "            health <= tail_health;\n            weight_sum <= S_all;\n"
    << "            wi <= " << dec(WIW, 0) << ";\n            state <= S_WRITE;\n"
    << "          end\n"
    << "        end\n"
    << "        S_WRITE: begin\n"
    << "          wi <= wi + " << dec(WIW, 1) << ";\n"
    << "          if (wi == " << dec(WIW, 2 * N - 1) << ") state <= S_DONE;\n"
    << "        end\n"
    << "        default: state <= S_IDLE;  // S_DONE: ap_done for one cycle\n"
    << "      endcase\n"
    << "    end\n"
    << "  end\n\n";
  // ---- waveform view -------------------------------------------------------------------------
  v << "  // For waveforms only (nothing reads them; synthesis drops them): the FSM phase by name (show\n"
    << "  // phase_name as ASCII in GTKWave) and which of the four MPPI stages is working, lane 0 for the\n"
    << "  // per-lane ones: 1 noise, 2 rollout and cost, 3 weights and weighted sums, 4 update.\n"
    << "  /* verilator lint_off UNUSEDSIGNAL */\n"
    << "  wire [47:0] phase_name = state == S_IDLE ? \"IDLE\" : state == S_LOAD ? \"LOAD\" : state == S_ROLL ? \"ROLL\" :\n"
    << "                          state == S_WEIGHT ? \"WEIGHT\" : state == S_TREE ? \"TREE\" : state == S_TAIL ? \"TAIL\" :\n"
    << "                          state == S_WRITE ? \"WRITE\" : \"DONE\";\n"
    << "  wire stage1_noise = l0_noise_valid;\n"
    << "  wire stage2_rollout = rl_valid;\n"
    << "  wire stage3_weight = l0_e_valid;\n"
    << "  wire stage4_update = state == S_TREE || state == S_TAIL || state == S_WRITE;\n"
    << "  /* verilator lint_on UNUSEDSIGNAL */\n\n"
    << "endmodule\n";
  b.lint_waivers += 5;
  b.verilog = v.str();
  write_if_changed(out_dir / "mppi_accel.v", b.verilog);

  // Cycles from the edge that samples ap_start to the first cycle with ap_done, phase by phase
  // (filled in from the emitted FSM above; the testbench measures it).
  const long long roll = static_cast<long long>(groups) * G * N;
  // Idle -> load (1), load (4N + 1: the last word arrives one cycle after its address), the
  // loops (the rollout outputs' counter ends the phase), weighting (the last e's MAC), the lane
  // sum (1), the tail (its latency + the capture), the writes.
  b.cycles = 1 + (4LL * N + 1) + (delay_total + roll) + (KP + Lw + 1) + 1 + (Lt + 1) + 2LL * N;
  b.cycles_formula =
      "1 + (4N + 1) + (L_seed + L_noise + L_rollout + ceil(K/(P G)) G N) + (K/P + L_weight + 1) + 1 + (L_tail + 1) + 2N";
  std::ostringstream h;
  h << "// Generated by rtl_gen (accelerator.hpp): the configuration of mppi_accel.v beside it.\n"
    << "#pragma once\n"
    << "struct mppi_accel" << suffix << "_info {\n"
    << "  static constexpr int kK = " << K << ", kN = " << N << ", kP = " << P << ", kG = " << G << ";\n"
    << "  static constexpr long long kCycles = " << b.cycles << ";       // the emitted FSM's ap_start -> ap_done\n"
    << "  static constexpr long long kModelCycles = " << b.model.total << ";  // predict_latency (latency_model.hpp)\n"
    << "  static constexpr double kClockMhz = " << 1000.0 / period_ns << ";  // the clock it was scheduled for\n"
    << "};\n";
  write_if_changed(out_dir / ("mppi_accel" + suffix + "_info.h"), h.str());
  return b;
}

}  // namespace mppi::rtl
