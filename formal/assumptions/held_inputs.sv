  // held_inputs: the environment of a module that runs once per transaction (stage 4's tail,
  // 1/S and health): after an in_valid, no new in_valid and every data input unchanged until the
  // result leaves, LAT cycles later. mppi_accel feeds the tail this way: in_valid is the one
  // cycle of S_TAIL with !tail_sent; its one data input S_all is registered in S_TREE (the cycle
  // before), and nothing writes it again before the next transaction (ap_done).
  // Used by: tail.v:pipeline:*:early, tail.v:pipeline:*:dropped ("inputs held constant from its
  // in_valid to its out_valid").
  // Built into the window miter rather than assumed (formal/equiv.py, environment 'held'): every
  // data input is one free constant for the whole window, in_valid only in its first cycle. The
  // same constraint as assumptions, e.g. for another engine, would read
  //   assume(!in_valid && DIN == $past(DIN)) in the LAT cycles after an in_valid.
  //@environment held
