module leaf (
  input wire clk,
  input wire [1:0] i,
  output wire o
);
  reg r;
  assign o = r;
  always @(posedge clk) r <= i[0] & i[1];
endmodule
