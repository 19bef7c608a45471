// The golden MPPI solver: double precision, matched noise (vectors/NOISE.md), Eigen + OpenMP.
#pragma once

#include <vector>

#include "golden/controller.hpp"
#include "golden/params.hpp"

namespace mppi {

class MppiSolver final : public Controller {
 public:
  // kSoaOpenMp: structure-of-arrays workspace, trajectories split across OpenMP threads.
  // kScalar: one trajectory at a time, one thread: the plain loop the benchmark compares against.
  // Both compute every value with the same operations in the same order: bit-identical outputs.
  enum class Path { kSoaOpenMp, kScalar };

  explicit MppiSolver(const Params& p, Path path = Path::kSoaOpenMp);

  std::string name() const override { return "golden"; }
  // Throws std::invalid_argument on wrong sizes or non-finite inputs.
  StepOutput solve(const StepInput& in) override;

  const Params& params() const { return p_; }
  // Costs and weights of the last iteration of the last solve (for tests and coverage).
  const std::vector<double>& costs() const { return cost_; }

 private:
  void sample_noise(uint32_t seed, uint32_t noise_step);
  void rollout_soa(const StepInput& in, const ControlSeq& u);
  void rollout_scalar(const StepInput& in, const ControlSeq& u, uint32_t noise_step);
  // Min-shifted softmax weights and the weighted noise sum per t.
  ControlSeq weighted_update(double& j_min, double& weight_sum);

  Params p_;
  Path path_;
  // Noise, t-major: w_steer_[t * K + k]. The contiguous k axis is what the SoA rollout streams.
  std::vector<double> w_steer_, w_accel_;
  std::vector<double> cost_, weight_;
};

void check_step_input(const StepInput& in, const Params& p);

}  // namespace mppi
