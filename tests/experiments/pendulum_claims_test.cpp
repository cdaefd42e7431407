// The paper's claims judged from per-seed figures: a policy claim (R3, R4's smoothness) must hold on every
// seed, and R4's smoothness is Fig. 6c's trajectory d_k, measured from steps.csv as the variation of d beyond a
// monotone approach.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/pendulum_claims.hpp"
#include "experiments/run_metrics.hpp"

namespace etank::experiments {
namespace {

namespace fs = std::filesystem;

// Two seeds on which φ_e0 reproduces every claim (returns equal, 50× less energy, lower e*, same error,
// a smoother d). Each test breaks one figure on one seed.
struct Agents {
  AgentFigures inf{{2400, 2400}, {700, 700}, {5000, 5000}, {14, 13}, {0.003, 0.003}, {20, 20}, {0.08, 0.05}};
  AgentFigures e0{{2390, 2395}, {14, 14}, {4000, 4000}, {12, 12}, {0.004, 0.004}, {30, 25}, {0.02, 0.03}};
};

const Claim& claim(const std::vector<Claim>& claims, const std::string& id) {
  for (const Claim& c : claims) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no claim " + id);
}

TEST(PendulumClaims, EveryClaimReproducesWhenEverySeedShowsIt) {
  const Agents a;
  const auto claims = pendulum_claims(a.inf, a.e0, 2500);
  ASSERT_EQ(claims.size(), 4u);
  for (const Claim& c : claims) EXPECT_TRUE(c.reproduced) << c.id << ": " << c.etank_figure;
}

TEST(PendulumClaims, OneSeedWithAHigherTaskEnergyFailsR3) {
  Agents a;
  a.e0.task_energy_j[1] = 13.5;  // above φ∞'s 13 J on seed 1 only, although the mean is still lower
  const auto claims = pendulum_claims(a.inf, a.e0, 2500);
  EXPECT_FALSE(claim(claims, "R3").reproduced);
  EXPECT_TRUE(claim(claims, "R4").reproduced);
}

TEST(PendulumClaims, R4JudgesTheTrajectoryOnEverySeedNotTheTorque) {
  Agents a;
  // A φ_e0 whose torque varies 10× more but whose d is smoother on both seeds still reproduces R4; the torque
  // is reported in the figure text.
  a.e0.torque_total_variation_nm = {300, 250};
  EXPECT_TRUE(claim(pendulum_claims(a.inf, a.e0, 2500), "R4").reproduced);
  EXPECT_NE(claim(pendulum_claims(a.inf, a.e0, 2500), "R4").etank_figure.find("300.0"), std::string::npos);
  // One seed with a rougher d fails it, although the mean over seeds is smoother.
  a.e0.position_error_excess_variation = {0.01, 0.06};
  EXPECT_FALSE(claim(pendulum_claims(a.inf, a.e0, 2500), "R4").reproduced);
  // A final error more than 0.02 apart fails it too.
  a.e0.position_error_excess_variation = {0.01, 0.02};
  a.e0.final_position_error = {0.03, 0.03};
  EXPECT_FALSE(claim(pendulum_claims(a.inf, a.e0, 2500), "R4").reproduced);
}

TEST(PendulumClaims, R2IsThePeakRatio) {
  Agents a;
  a.e0.peak_episode_energy_j = {70, 70};  // 10×: well short of "almost 50×"
  EXPECT_FALSE(claim(pendulum_claims(a.inf, a.e0, 2500), "R2").reproduced);
}

class InferenceFiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("etank_claims_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // One episode per list of angles β_k [rad], τ_k = 0, in etank evaluate's steps.csv columns.
  void write_steps(const std::vector<std::vector<double>>& episodes) const {
    std::ofstream out(dir_ / "steps.csv");
    out.precision(17);
    out << "episode,step,q_0,tau_0,energy_spent\n";
    for (std::size_t e = 0; e < episodes.size(); ++e) {
      for (std::size_t k = 0; k < episodes[e].size(); ++k) out << e << ',' << k << ',' << episodes[e][k] << ",0,0\n";
    }
  }
  fs::path dir_;
};

double angle_for_error(double d) { return std::asin(1.0 - d); }  // d = 1 − sin β

TEST_F(InferenceFiguresTest, AMonotoneApproachHasNoExcessVariationAndAnOvershootCountsTwice) {
  // Episode 0 closes in on d = 0 monotonically; episode 1 passes the goal by 0.1 in d's terms: d dips and rises
  // back, which is 2 × 0.1 of variation beyond the monotone 1 → 0.1 (d ≥ 0 on a pendulum, so the "overshoot"
  // here is a detour away from the final value and back).
  write_steps({{angle_for_error(1.0), angle_for_error(0.5), angle_for_error(0.2), angle_for_error(0.0)},
               {angle_for_error(1.0), angle_for_error(0.0), angle_for_error(0.1), angle_for_error(0.1)}});
  const InferenceCurves curves = read_inference(dir_);
  EXPECT_NEAR(curves.error_variation, (1.0 + 1.1) / 2.0, 1e-9);       // TV(d) per episode
  EXPECT_NEAR(curves.error_excess_variation, (0.0 + 0.2) / 2.0, 1e-9);  // beyond d₀ − d_N
}

}  // namespace
}  // namespace etank::experiments
