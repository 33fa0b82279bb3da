// Waveform optimization (Sec. 2.2.4, Fig. 2.1-2.3): Theorems 2.6 and 2.7 in
// the optimizer's results, impulse falling with the Fourier length, targets
// for several inputs and linear conditions with a family of solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "runner/averaging/waveform_optimizer.h"

namespace finwing::averaging {
namespace {

constexpr double kPi = std::numbers::pi;

std::map<std::string, OptimalWaveforms> OptimizeAll(Cost cost) {
  const MuConditions one = MuConditions::Target(Eigen::MatrixXd::Ones(1, 1));
  OptimizerOptions options;  // T = 2 pi
  std::map<std::string, OptimalWaveforms> out;
  for (const char* name :
       {"square", "sine", "fourier1", "fourier3", "fourier5"}) {
    const OptimalWaveforms r =
        OptimizeWaveforms(one, *ParseFamily(name), cost, options);
    EXPECT_LT(r.residual, 1e-8) << name;
    EXPECT_NEAR(r.shape.mu(0, 0), 1.0, 1e-8) << name;
    out.emplace(name, r);
  }
  return out;
}

TEST(WaveformOptimizer, SquareWavesHaveTheLeastAmplitude) {
  const auto r = OptimizeAll(Cost::kAmplitude);
  const double T = 2 * kPi;
  // mu = T^2 B^2 / 96 = 1 (2.4) and B~^2 / 4 = 1 (2.2).
  EXPECT_NEAR(r.at("square").amplitude, std::sqrt(96.0) / T, 1e-9);
  EXPECT_NEAR(r.at("sine").amplitude, 2.0, 1e-9);
  EXPECT_NEAR(r.at("fourier1").amplitude, r.at("sine").amplitude, 1e-6);
  EXPECT_LT(r.at("square").amplitude, r.at("fourier5").amplitude);
  EXPECT_LT(r.at("fourier5").amplitude, r.at("fourier3").amplitude - 1e-3);
  EXPECT_LT(r.at("fourier3").amplitude, r.at("fourier1").amplitude - 1e-3);
}

TEST(WaveformOptimizer, SinusoidsHaveTheLeastEnergyAndFourierSeriesTie) {
  const auto r = OptimizeAll(Cost::kEnergy);
  // ||v||^2 = B^2 / 2 = 2 Omega^2 mu for the sinusoid, 96 mu / T^2 for the
  // square wave.
  EXPECT_NEAR(r.at("sine").energy, 2.0, 1e-9);
  EXPECT_NEAR(r.at("square").energy, 96.0 / (4 * kPi * kPi), 1e-9);
  for (const char* f : {"fourier1", "fourier3", "fourier5"}) {
    EXPECT_NEAR(r.at(f).energy, r.at("sine").energy, 1e-8) << f;
  }
  EXPECT_GT(r.at("square").energy, r.at("sine").energy + 0.4);
}

TEST(WaveformOptimizer, ImpulseFallsAsTheFourierSeriesGrows) {
  const auto r = OptimizeAll(Cost::kImpulse);
  EXPECT_NEAR(r.at("sine").impulse, 8.0, 1e-9);                // 4 B~
  EXPECT_NEAR(r.at("square").impulse, std::sqrt(96.0), 1e-9);  // |B| T
  EXPECT_NEAR(r.at("fourier1").impulse, 8.0, 1e-6);
  EXPECT_LT(r.at("fourier3").impulse, r.at("fourier1").impulse - 0.1);
  EXPECT_LT(r.at("fourier5").impulse, r.at("fourier3").impulse - 0.05);
  // The limit, alternating impulses of strength c with c^2 / 8 = mu, costs
  // 2 c = 4 sqrt(2): no truncated series reaches it.
  EXPECT_GT(r.at("fourier5").impulse, 4 * std::sqrt(2.0));
}

TEST(WaveformOptimizer, ReachesATargetForTwoInputs) {
  Eigen::MatrixXd target(2, 2);
  target << 1.0, -0.3, -0.3, 0.5;
  const MuConditions c = MuConditions::Target(target);
  OptimizerOptions options;
  options.period = 1.5;
  const double omega = 2 * kPi / options.period;
  for (const char* name : {"square", "sine", "fourier3"}) {
    const OptimalWaveforms r =
        OptimizeWaveforms(c, *ParseFamily(name), Cost::kEnergy, options);
    EXPECT_LT((r.shape.mu - target).cwiseAbs().maxCoeff(), 1e-8) << name;
  }
  const OptimalWaveforms sine =
      OptimizeWaveforms(c, *ParseFamily("sine"), Cost::kEnergy, options);
  EXPECT_NEAR(sine.energy, 2 * omega * omega * 1.5, 1e-8);
}

TEST(WaveformOptimizer, RefusesMuOutsideTheorem110) {
  Eigen::MatrixXd target(2, 2);
  target << 1.0, 0.9, 0.9, 0.5;  // 0.81 > 0.5
  EXPECT_THROW(OptimizeWaveforms(MuConditions::Target(target),
                                 *ParseFamily("sine"), Cost::kEnergy, {}),
               std::runtime_error);
}

TEST(WaveformOptimizer, PicksTheCheapestMemberOfAFamilyOfSolutions) {
  // mu11 - mu22 = 0.5 and mu12 = 0.1 leave mu22 = s free; Theorem 1.10 needs
  // s (0.5 + s) >= 0.01. The energy of sinusoids, 2 Omega^2 (mu11 + mu22),
  // is least at the smallest such s.
  MuConditions c;
  c.inputs = 2;
  c.coef.resize(2, 3);
  c.coef << 1, 0, -1, 0, 1, 0;
  c.rhs.resize(2);
  c.rhs << 0.5, 0.1;
  const double s = (-0.5 + std::sqrt(0.25 + 0.04)) / 2;
  OptimizerOptions options;
  for (const char* name : {"sine", "square"}) {
    const OptimalWaveforms r =
        OptimizeWaveforms(c, *ParseFamily(name), Cost::kEnergy, options);
    EXPECT_NEAR(r.shape.mu(1, 1), s, 1e-6) << name;
    EXPECT_NEAR(r.shape.mu(0, 0), 0.5 + s, 1e-6) << name;
    EXPECT_NEAR(r.shape.mu(0, 1), 0.1, 1e-8) << name;
  }
}

TEST(WaveformOptimizer, ParsesFamilies) {
  EXPECT_EQ(ParseFamily("fourier12")->terms, 12);
  EXPECT_FALSE(ParseFamily("fourier0"));
  EXPECT_FALSE(ParseFamily("fourier"));
  EXPECT_FALSE(ParseFamily("triangle"));
  EXPECT_EQ(PairIndex(1, 0, 3), 1);
  EXPECT_EQ(PairIndex(1, 1, 3), 3);
  EXPECT_EQ(PairIndex(2, 2, 3), 5);
}

}  // namespace
}  // namespace finwing::averaging
