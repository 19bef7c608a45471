  // acc_weighted_mean: acc_t = sum_k e_k w_t^(k) and S = sum_k e_k, e_k >= 0, each product
  // truncated once (floor) from FMT_WEIGHT_F + FMT_NOISE_F fraction bits to FMT_UPDATE_F, and
  // -2^(FMT_NOISE_W-1) <= w_raw < 2^(FMT_NOISE_W-1) (the noise format's range, +-16.0 for s19.14).
  // So in raw units, with SH = FMT_NOISE_W - 1 - (FMT_WEIGHT_F + FMT_NOISE_F - FMT_UPDATE_F):
  //   -(S << SH) - K  <=  acc_t  <=  S << SH
  // (K products, each truncated by less than one LSB). S itself: 1.0 <= S (weight_sum_ge_one)
  // and S <= K * e_max (every e_k is at most the weight format's largest value).
  // Used by: tail.v:saturation:tail_resize_n266 ("du_t = acc_t x (1/S) is a weighted mean of the
  // noise samples w_t^(k)": |du_t| <= max |w| + rounding, far below the update format's bound).
  localparam integer ACC_SH = FMT_NOISE_W - 1 - (FMT_WEIGHT_F + FMT_NOISE_F - FMT_UPDATE_F);
  wire signed [71:0] acc_hi = $signed({8'd0, 64'(S)}) <<< ACC_SH;
  wire signed [71:0] acc_lo = -acc_hi - K;
  always @* if (in_valid) begin
    assume(S >= (64'd1 << FMT_WEIGHT_SUM_F));
    assume(S <= K * ((64'd1 << FMT_WEIGHT_W) - 1));
    //@foreach acc_\d+
    assume($signed($P) <= acc_hi && $signed($P) >= acc_lo);
  end
