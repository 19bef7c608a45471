  // weight_sum_ge_one: S >= 1.0. S is the sum of the weights e_k = exp(-(J_k - Jmin) / lambda)
  // over all K trajectories: the best trajectory (J_k = Jmin) has e = exp(0) = 1.0 exactly (the
  // weight module at J = Jmin; argued, not proved here) and every other
  // e_k >= 0 (unsigned). S is in the weight_sum format (u28.12 now): raw 2^FMT_WEIGHT_SUM_F.
  // Used by: tail.v:constant:tail_divide_const_n214:bit7 ("S >= e(Jmin) = 1").
  always @* if (in_valid) assume(S >= (64'd1 << FMT_WEIGHT_SUM_F));
