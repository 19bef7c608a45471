// Properties of mppi_accel's control (formal/control.py binds this checker to the ports of
// mppi_accel, whose datapath modules are cut to stubs with free outputs). Each property is one
// `ifdef (read_verilog -formal -DPROP_<name>); several may be defined at once. Environment: the
// first cycle is a reset; after it ap_rst, ap_start and every data input are free every cycle (a
// reset may come in the middle of a transaction).
//
// A transaction: ap_start seen while ap_idle (ap_ctrl_hs: the kernel takes the start when idle)
// is accepted; it is pending from the next cycle until its ap_done (inclusive). `since` counts
// the cycles from the acceptance: 1 in the first cycle after it (saturating: it only has to
// tell CYCLES from more).
module mppi_accel_props #(
  parameter integer CYCLES = 1,       // ap_start -> ap_done, cycles (the info header's kCycles)
  parameter integer U_OUT_WORDS = 1,  // 2N
  parameter integer U_OUT_AW = 1,
  parameter integer N_VLD = 1,
  parameter integer N_CE = 1,
  parameter integer N_IN_CE = 1
) (
  input wire ap_clk,
  input wire ap_rst,
  input wire ap_start,
  input wire ap_done,
  input wire ap_idle,
  input wire [U_OUT_AW-1:0] u_out_address0,
  input wire u_out_ce0,
  input wire u_out_we0,
  input wire [N_VLD-1:0] vld,       // every *_ap_vld output
  input wire [N_CE-1:0] ce,         // every memory port enable (*_ce0): x0, u_in, xref, u_out
  input wire [N_IN_CE-1:0] in_ce    // the input memories' enables: x0, u_in, xref
);
  localparam integer SW = $clog2(CYCLES + 2) + 1;
  reg init = 1'b1;
  always @(posedge ap_clk) init <= 1'b0;
  always @* if (init) assume(ap_rst);

  wire accept = ap_start && ap_idle;
  reg pending = 1'b0;
  reg [SW-1:0] since = {SW{1'b0}};
  always @(posedge ap_clk) begin
    if (ap_rst) begin
      pending <= 1'b0;
      since <= {SW{1'b0}};
    end else if (accept) begin
      pending <= 1'b1;
      since <= 1;
    end else begin
      if (ap_done) pending <= 1'b0;
      if (pending && since <= CYCLES) since <= since + 1'b1;
    end
  end
  wire live = !init && !ap_rst;  // a cycle whose outputs count (not a reset cycle)

`ifdef PROP_done_once
  // Exactly one ap_done per accepted start, CYCLES after it: ap_done is high exactly when a
  // transaction is pending and CYCLES cycles old. So no ap_done without a start, none twice,
  // none early or late, and no start accepted while one is pending (ap_idle low meanwhile).
  always @* if (live) assert(ap_done == (pending && since == CYCLES) && !(pending && ap_idle) &&
                             !(pending && since > CYCLES));
`endif

`ifdef PROP_u_out_once
  // Each u_out address written exactly once per transaction: writes only while pending, to an
  // address below U_OUT_WORDS, never twice; by ap_done every address has been written.
  reg [U_OUT_WORDS-1:0] written = {U_OUT_WORDS{1'b0}};
  wire wr = u_out_ce0 && u_out_we0;
  always @(posedge ap_clk) begin
    if (ap_rst || accept) written <= {U_OUT_WORDS{1'b0}};
    else if (wr && u_out_address0 < U_OUT_WORDS) written[u_out_address0] <= 1'b1;
  end
  always @* if (live) assert((!wr || (pending && u_out_address0 < U_OUT_WORDS && !written[u_out_address0])) &&
                             (!ap_done || &written));
`endif

`ifdef PROP_idle_no_read
  // Nothing read while idle: the input memories' enables (x0, u_in, xref ce0) low while ap_idle
  // and whenever no transaction is pending (u_out's enable: u_out_once).
  always @* if (live) assert(!((ap_idle || !pending) && in_ce != {N_IN_CE{1'b0}}));
`endif

`ifdef PROP_vld_with_done
  // Every scalar output's _ap_vld only with ap_done.
  always @* if (live) assert((vld & {N_VLD{!ap_done}}) == {N_VLD{1'b0}});
`endif
endmodule
