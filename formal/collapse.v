// techmap -map formal/collapse.v: every $dff becomes a plain connection Q = D (formal/equiv.py,
// environment 'held'). With the inputs held from in_valid until the result leaves LAT cycles
// later, a feed-forward pipeline whose every input-to-output path has at most LAT registers
// (checked separately: fv.register_depth) outputs at that time exactly what its collapsed,
// combinational version computes from the held inputs.
(* techmap_celltype = "$dff" *)
module _formal_collapse_dff (CLK, D, Q);
  parameter WIDTH = 1;
  parameter CLK_POLARITY = 1'b1;
  input CLK;
  input [WIDTH-1:0] D;
  output [WIDTH-1:0] Q;
  assign Q = D;
endmodule
