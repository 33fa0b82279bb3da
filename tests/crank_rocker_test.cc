// The crank-rocker drive (plugins/gait/crank_rocker.h) and shape=rocker.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plugins/config/config.h"
#include "plugins/gait/crank_rocker.h"
#include "plugins/gait/gait.h"

namespace finwing::gait {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
// The generator's default linkage (models/generator/ornithopter_generator.h).
const CrankRockerLengths kDefault = {0.003, 0.020, 0.006568, 0.020};

TEST(CrankRocker, LoopClosesAtEveryCrankAngle) {
  const auto& l = kDefault;
  for (int k = 0; k < 36; ++k) {
    const double q2 = 2 * std::numbers::pi * k / 36;
    const double q4 = RockerAt(l, q2, 1.0).angle;
    const double ax = l.crank * std::cos(q2), ay = l.crank * std::sin(q2);
    const double bx = l.ground + l.rocker * std::cos(q4);
    const double by = l.rocker * std::sin(q4);
    EXPECT_NEAR(std::hypot(bx - ax, by - ay), l.coupler, 1e-12) << q2;
  }
}

TEST(CrankRocker, RateAndAccelerationMatchFiniteDifferences) {
  const double w = 2 * std::numbers::pi * 12;  // 12 Hz crank
  const double h = 1e-6;
  for (int k = 0; k < 12; ++k) {
    const double q2 = 0.3 + 2 * std::numbers::pi * k / 12;
    const RockerState s = RockerAt(kDefault, q2, w);
    const double a_plus = RockerAt(kDefault, q2 + w * h, w).angle;
    const double a_minus = RockerAt(kDefault, q2 - w * h, w).angle;
    EXPECT_NEAR(s.rate, (a_plus - a_minus) / (2 * h), 1e-5 * w) << q2;
    const double r_plus = RockerAt(kDefault, q2 + w * h, w).rate;
    const double r_minus = RockerAt(kDefault, q2 - w * h, w).rate;
    EXPECT_NEAR(s.accel, (r_plus - r_minus) / (2 * h), 1e-5 * w * w) << q2;
  }
}

TEST(CrankRocker, DefaultLinkageGivesTable51Stroke) {
  const RockerStroke s = FindStroke(kDefault);
  // 35 deg up + 20 deg down (Table 5.1).
  EXPECT_NEAR((s.max - s.min) / kDeg, 55.0, 0.01);
  // Extremes where crank and coupler are collinear: zero rocker rate.
  EXPECT_NEAR(RockerAt(kDefault, s.crank_at_min, 1.0).rate, 0, 1e-12);
  EXPECT_NEAR(RockerAt(kDefault, s.crank_at_max, 1.0).rate, 0, 1e-12);
  // Not a sinusoid: a mild quick return.
  EXPECT_GT(s.time_ratio, 1.01);
  EXPECT_LT(s.time_ratio, 1.05);
}

TEST(CrankRocker, WaveformStartsAtBottomAndSpansTheStroke) {
  const double mean = 7.5 * kDeg;
  const double omega = 2 * std::numbers::pi * 10;
  const CrankRockerWaveform w(kDefault, mean, omega, 0.0);
  const RockerStroke& s = w.stroke();
  EXPECT_NEAR(w.At(0).value, mean - 0.5 * (s.max - s.min), 1e-12);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 2000; ++k) {
    const double v = w.At(w.Period() * k / 2000).value;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_NEAR(lo / kDeg, -20.0, 0.02);
  EXPECT_NEAR(hi / kDeg, 35.0, 0.02);
  EXPECT_NEAR(w.At(0.37).value, w.At(0.37 + w.Period()).value, 1e-12);
}

TEST(CrankRocker, RejectsLinkagesThatAreNotCrankRockers) {
  EXPECT_TRUE(CrankRockerProblem(kDefault).empty());
  // The crank is not the shortest link: a double rocker or drag link.
  EXPECT_NE(CrankRockerProblem({0.03, 0.02, 0.01, 0.02}), "");
  // The loop cannot close when the crank points away from the rocker.
  EXPECT_NE(CrankRockerProblem({0.005, 0.01, 0.004, 0.02}), "");
  EXPECT_NE(CrankRockerProblem({0.0, 0.02, 0.006, 0.02}), "");
}

GaitLayout TwoHinges() {
  GaitLayout l;
  l.angular = {true, true};
  return l;
}

TEST(RockerShape, ParsesAndRoundTrips) {
  Config c("test",
           "shape=rocker omega_hz=12 crank_m=0.003 coupler_m=0.02 "
           "rocker_m=0.006568 ground_m=0.02 mean_deg=7.5");
  const Gait g = ParseGait(c, TwoHinges());
  ASSERT_EQ(g.shape, Gait::Shape::kRocker);
  EXPECT_NEAR(g.amplitude[0] / kDeg, 27.5, 0.01);
  Config again("round trip", g.ToString(TwoHinges()));
  const Gait h = ParseGait(again, TwoHinges());
  EXPECT_EQ(h.shape, Gait::Shape::kRocker);
  EXPECT_DOUBLE_EQ(h.rocker.rocker, 0.006568);
  const auto w = h.Waveforms();
  EXPECT_NEAR(w[1]->At(0.01).value, g.Waveforms()[1]->At(0.01).value, 1e-12);
}

TEST(RockerShape, BadKeysNameTheKey) {
  const std::string lengths =
      " crank_m=0.003 coupler_m=0.02 rocker_m=0.006568 ground_m=0.02";
  auto message = [](const std::string& data) {
    Config c("test", data);
    try {
      ParseGait(c, TwoHinges());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(
      message("shape=rocker omega_hz=12 amp_deg=20" + lengths).find("amp_deg"),
      std::string::npos);
  EXPECT_NE(message("shape=sine omega_hz=12 amp_deg=20 crank_m=0.003")
                .find("crank_m"),
            std::string::npos);
  EXPECT_NE(message("shape=rocker omega_hz=12 crank_m=0.003 coupler_m=0.02 "
                    "rocker_m=0.006568")
                .find("ground_m"),
            std::string::npos);
  EXPECT_NE(message("shape=rocker omega_hz=12 crank_m=0.03 coupler_m=0.02 "
                    "rocker_m=0.006568 ground_m=0.02")
                .find("not a crank-rocker"),
            std::string::npos);
}

}  // namespace
}  // namespace finwing::gait
