#pragma once
// Running normalisation of observations and rewards, as Stable-Baselines3's VecNormalize (which the
// authors' script used): observations → clip((o − mean) / sqrt(var + 1e-8), ±clip); rewards are divided
// by the running std of the discounted return (not centred, so their sign survives) and clipped.
// Torch-free; saved with the checkpoint and folded into the exported TorchScript policy.
#include <cstddef>
#include <span>
#include <vector>

namespace etank::rl {

inline constexpr double kNormalizationEpsilon = 1e-8;

// Welford-style running mean and (population) variance per component, SB3's initial count 1e-4 included.
struct RunningMeanStd {
  std::vector<double> mean, var;
  double count = 1e-4;

  explicit RunningMeanStd(std::size_t size = 0) : mean(size, 0.0), var(size, 1.0) {}
  void update(std::span<const double> sample);  // one sample of size mean.size()
};

class ObservationNormalizer {
 public:
  ObservationNormalizer(std::size_t size, bool enabled, double clip);
  void update(std::span<const double> observation) {
    if (enabled_) stats_.update(observation);
  }
  // Writes the normalised observation (a copy when disabled) as floats.
  void normalize(std::span<const double> observation, std::span<float> out) const;
  void normalize(std::span<const float> observation, std::span<float> out) const;
  bool enabled() const { return enabled_; }
  double clip() const { return clip_; }
  RunningMeanStd& stats() { return stats_; }
  const RunningMeanStd& stats() const { return stats_; }

 private:
  RunningMeanStd stats_;
  bool enabled_;
  double clip_;
};

class RewardScaler {
 public:
  RewardScaler(bool enabled, double gamma, double clip);
  // Feeds one step's raw reward into the discounted-return statistics; episode_over resets the return.
  void update(double reward, bool episode_over);
  double scale(double reward) const;  // r / sqrt(var(return) + 1e-8), clipped (identity when disabled)
  bool enabled() const { return enabled_; }
  RunningMeanStd& stats() { return stats_; }
  const RunningMeanStd& stats() const { return stats_; }
  double running_return() const { return return_; }
  void set_running_return(double value) { return_ = value; }

 private:
  RunningMeanStd stats_{1};
  bool enabled_;
  double gamma_, clip_;
  double return_ = 0.0;
};

}  // namespace etank::rl
