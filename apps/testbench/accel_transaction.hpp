// AccelTransaction: one control step through mppi_accel, the sequence item of the MPPI
// testbench. Its inputs are the kernel's raw words (hls::quantise_input, the same bits the C
// simulation sees); its outputs are filled from the RTL's ports, or from the C simulation for
// the expected item. fields() puts the outputs in their fixed-point formats for the scoreboard.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "golden/controller.hpp"
#include "hls/kernel.hpp"
#include "uvm_lite/sequence_item.hpp"

namespace mppi::tb {

struct AccelTransaction : uvm::SequenceItem {
  std::string source;  // where it came from: "track1_start00.txt#3"
  std::shared_ptr<const hls::KernelParams> kp;
  hls::KernelInput in;
  std::optional<StepOutput> golden;  // the recorded golden outputs, when there are some
  std::uint64_t csim_saturations = 0;  // saturation events in the C simulation (expected item)

  // Outputs, raw and sign-extended from their port widths.
  std::vector<int64_t> u_out;  // 2N
  std::array<int64_t, 2> u0{};
  int64_t j_min = 0, weight_sum = 0, health = 0;

  std::vector<uvm::Field> fields() const override;
  // The outputs in physical units, laid out as golden's StepOutput.
  StepOutput output_value() const;
};

// A port word of width w as a signed integer (two's complement), and a raw integer as the w-bit
// port word.
int64_t signed_of(std::uint64_t v, int w);
std::uint64_t port_bits(int64_t raw, int w);

// The expected item: `t` with the C simulation's outputs (and its observations in *out).
AccelTransaction expected_by_csim(const AccelTransaction& t, hls::KernelOutput* out = nullptr);

}  // namespace mppi::tb
