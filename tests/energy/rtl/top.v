// The energy estimate's fixture (energy_check.py): a register, a product of two signals, a
// constant, an ap_memory-style enable and a child instance with a register of its own.
module top (
  input wire ap_clk,
  input wire [1:0] a,
  output reg [1:0] q,
  output wire mem_ce0
);
  localparam [1:0] K = 2'd1;
  wire [3:0] p = a * q;
  wire [1:0] s = a ^ K;
  wire o2;
  assign mem_ce0 = a[0];
  leaf u_leaf (.clk(ap_clk), .i(s), .o(o2));
  always @(posedge ap_clk) q <= s;
endmodule
