  // j_ge_jmin: J >= Jmin. Jmin is the running minimum of every cost J the weighting then reads
  // (mppi_accel's j_min over the lanes' cost writes, complete before S_WEIGHT), so no J the weight
  // module sees is below it. Both are s32 costs (two's complement).
  // Used by: weight.v:signedness:weight_min_n12:unsigned ("(J - Jmin) / lambda is never negative").
  always @* if (in_valid) assume($signed(J) >= $signed(Jmin));
