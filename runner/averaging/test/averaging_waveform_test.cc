// Shape parameters of Definition 1.7 (closed forms (2.2), (2.4), (2.7)
// against quadrature, Remark 1.9, Theorem 1.10), the costs of Sec. 2.2 and
// the input-waveform keys.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "plugins/gait/input_waveforms.h"
#include "runner/averaging/input_costs.h"
#include "runner/averaging/shape_parameters.h"

namespace finwing::averaging {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<const gait::Waveform*> Ptrs(
    const std::vector<std::unique_ptr<gait::Waveform>>& w) {
  std::vector<const gait::Waveform*> out;
  for (const auto& p : w) out.push_back(p.get());
  return out;
}

// |a - b| <= tol (1 + |b|), entry by entry.
void ExpectClose(const ShapeParameters& a, const ShapeParameters& b, double tol,
                 const std::string& what) {
  ASSERT_EQ(a.kappa.size(), b.kappa.size());
  for (int i = 0; i < a.kappa.size(); ++i) {
    EXPECT_NEAR(a.kappa[i], b.kappa[i], tol * (1 + std::fabs(b.kappa[i])))
        << what << " kappa_" << i;
    for (int j = 0; j < a.kappa.size(); ++j) {
      EXPECT_NEAR(a.lambda(i, j), b.lambda(i, j),
                  tol * (1 + std::fabs(b.lambda(i, j))))
          << what << " lambda_" << i << j;
      EXPECT_NEAR(a.mu(i, j), b.mu(i, j), tol * (1 + std::fabs(b.mu(i, j))))
          << what << " mu_" << i << j;
    }
  }
}

TEST(ShapeParameters, SineClosedFormMatchesQuadrature) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const double period = 0.5 + 5 * u(rng), omega = 2 * kPi / period;
    std::vector<double> b(3), phi(3);
    std::vector<std::unique_ptr<gait::Waveform>> w;
    for (int i = 0; i < 3; ++i) {
      b[i] = 3 * u(rng);
      phi[i] = 2 * kPi * u(rng);
      w.push_back(gait::MakeSineInput(b[i], omega, phi[i]));
    }
    ExpectClose(QuadratureShapeParameters(Ptrs(w)),
                SineShapeParameters(b, phi, omega), 1e-10, "sine");
  }
}

TEST(ShapeParameters, SquareClosedFormMatchesQuadrature) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const double period = 0.5 + 5 * u(rng);
    std::vector<double> b(3), phi(3);
    std::vector<std::unique_ptr<gait::Waveform>> w;
    for (int i = 0; i < 3; ++i) {
      b[i] = 4 * u(rng) - 2;
      // The text's range [0, T/2] and beyond it (reduced in (2.4)).
      phi[i] = (trial % 2 ? 0.5 : 1.0) * period * u(rng);
      w.push_back(gait::MakeSquareInput(b[i], period, phi[i]));
    }
    ExpectClose(QuadratureShapeParameters(Ptrs(w)),
                SquareShapeParameters(b, phi, period), 1e-10, "square");
  }
}

TEST(ShapeParameters, FourierClosedFormMatchesQuadrature) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const double period = 0.5 + 5 * u(rng), omega = 2 * kPi / period;
    const int l = 1 + trial % 7;
    std::vector<std::vector<double>> a(3), b(3);
    std::vector<std::unique_ptr<gait::Waveform>> w;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < l; ++k) {
        a[i].push_back(n(rng));
        b[i].push_back(n(rng));
      }
      w.push_back(
          std::make_unique<gait::FourierWaveform>(0.0, omega, a[i], b[i]));
    }
    ExpectClose(QuadratureShapeParameters(Ptrs(w)),
                FourierShapeParameters(a, b, omega), 1e-10, "fourier");
  }
}

TEST(ShapeParameters, SquareCorrelationIsTheTextsCubicOnItsRange) {
  for (double x : {0.0, 0.1, 0.25, 0.4, 0.5}) {
    EXPECT_NEAR(SquareCorrelation(x), 32 * x * x * x - 24 * x * x + 1, 1e-15);
    EXPECT_NEAR(SquareCorrelation(-x), SquareCorrelation(x), 1e-15);
    EXPECT_NEAR(SquareCorrelation(x + 3), SquareCorrelation(x), 1e-12);
  }
  for (double x : {-0.7, -0.2, 0.05, 0.3, 0.6, 0.95}) {
    const double h = 1e-6;
    EXPECT_NEAR(SquareCorrelationSlope(x),
                (SquareCorrelation(x + h) - SquareCorrelation(x - h)) / (2 * h),
                1e-6);
  }
}

// Three inputs of mixed families with one period.
std::vector<std::unique_ptr<gait::Waveform>> RandomInputs(std::mt19937& rng,
                                                          double period) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n(0, 1);
  const double omega = 2 * kPi / period;
  std::vector<std::unique_ptr<gait::Waveform>> w;
  w.push_back(gait::MakeSineInput(2 * u(rng), omega, 2 * kPi * u(rng)));
  w.push_back(gait::MakeSquareInput(2 * u(rng) - 1, period, period * u(rng)));
  std::vector<double> a, b;
  for (int k = 0; k < 4; ++k) a.push_back(n(rng)), b.push_back(n(rng));
  w.push_back(std::make_unique<gait::FourierWaveform>(0.0, omega, a, b));
  return w;
}

TEST(ShapeParameters, CommonPhaseShiftLeavesMuUnchanged) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const double period = 1 + 3 * u(rng);
    const auto w = RandomInputs(rng, period);
    const double shift = period * u(rng);
    std::vector<std::unique_ptr<gait::Waveform>> shifted;
    for (const auto& v : w) {
      shifted.push_back(std::make_unique<gait::ShiftedWaveform>(*v, shift));
    }
    const ShapeParameters a = QuadratureShapeParameters(Ptrs(w));
    const ShapeParameters b = QuadratureShapeParameters(Ptrs(shifted));
    EXPECT_LT((a.mu - b.mu).cwiseAbs().maxCoeff(),
              1e-10 * (1 + a.mu.cwiseAbs().maxCoeff()));
    // kappa and lambda do depend on the individual phases (Remark 1.9).
    EXPECT_GT((a.kappa - b.kappa).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_GT((a.lambda - b.lambda).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(ShapeParameters, Theorem110HoldsOnRandomWaveforms) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const auto w = RandomInputs(rng, 0.5 + 4 * u(rng));
    const Eigen::MatrixXd mu = QuadratureShapeParameters(Ptrs(w)).mu;
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(mu(i, i), 0.0);
      for (int j = 0; j < 3; ++j) {
        EXPECT_LE(mu(i, j) * mu(i, j),
                  mu(i, i) * mu(j, j) * (1 + 1e-12) + 1e-300)
            << "trial " << trial << " pair " << i << j;
      }
    }
  }
}

TEST(InputCosts, MatchClosedForms) {
  const double period = 2.5, omega = 2 * kPi / period;
  const auto sine = gait::MakeSineInput(1.7, omega, 0.4);
  EXPECT_NEAR(Amplitude(*sine), 1.7, 1e-12);
  EXPECT_NEAR(MeanSquare(*sine), 1.7 * 1.7 / 2, 1e-12);
  EXPECT_NEAR(Impulse(*sine), 4 * 1.7 / omega, 1e-11);
  const auto square = gait::MakeSquareInput(-1.3, period, 0.77);
  EXPECT_NEAR(Amplitude(*square), 1.3, 1e-12);
  EXPECT_NEAR(MeanSquare(*square), 1.3 * 1.3, 1e-12);
  EXPECT_NEAR(Impulse(*square), 1.3 * period, 1e-11);
  // Remark 2.5: ||v||^2_{T,2} = (1/2) sum (A_n^2 + B_n^2).
  const gait::FourierWaveform f(0.0, omega, {0.3, -1.1, 0.2}, {0.9, 0.0, 0.5});
  EXPECT_NEAR(MeanSquare(f), 0.5 * (0.09 + 1.21 + 0.04 + 0.81 + 0.25), 1e-12);
  // v = cos(Omega t) + cos(3 Omega t) = 2 cos x cos 2x (x = Omega t) changes
  // sign at x = pi/4 + k pi/2 and pi/2 + k pi; with the antiderivative
  // sin x + sin(3x)/3, int_0^2pi |v| dx = (16 sqrt 2 - 8) / 3.
  const gait::FourierWaveform g(0.0, omega, {1, 0, 1}, {});
  EXPECT_NEAR(Impulse(g), period / (2 * kPi) * (16 * std::sqrt(2.0) - 8) / 3,
              1e-11);
}

TEST(InputWaveforms, KeysRoundTrip) {
  Config c("test", "shape=square b=1.5,-0.5 phi=0,1.2 v_period=3");
  const gait::InputWaveforms w = gait::ParseInputWaveforms(c, 2);
  c.Finish(gait::InputWaveformKeys(2));
  EXPECT_EQ(w.shape, gait::InputWaveforms::Shape::kSquare);
  EXPECT_DOUBLE_EQ(w.period, 3);
  Config again("again", w.ToKeys());
  const gait::InputWaveforms v = gait::ParseInputWaveforms(again, 2);
  EXPECT_EQ(v.b, w.b);
  EXPECT_EQ(v.phi, w.phi);
  Config f("test", "shape=fourier fourier_a1=1,2 fourier_b2=0.5");
  const gait::InputWaveforms fw = gait::ParseInputWaveforms(f, 0);
  ASSERT_EQ(fw.size(), 2u);
  EXPECT_EQ(fw.fourier_a[1], (std::vector<double>{0, 0}));
  EXPECT_EQ(fw.fourier_b[1], (std::vector<double>{0.5, 0}));
}

TEST(InputWaveforms, BadKeysNameTheKeyAndRange) {
  auto message = [](const std::string& data, size_t m) {
    try {
      Config c("model.xml: finwing.vibration instance 'v'", data);
      gait::ParseInputWaveforms(c, m);
      c.Finish(gait::InputWaveformKeys(m));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("shape=sine b=-1", 1).find("key 'b'"), std::string::npos);
  EXPECT_NE(message("shape=sine b=-1", 1).find("[0, inf)"), std::string::npos);
  EXPECT_NE(message("shape=square b=1 phi=7 v_period=6", 1).find("key 'phi'"),
            std::string::npos);
  EXPECT_NE(message("shape=square b=1 phi_deg=7", 1).find("phi_deg"),
            std::string::npos);
  EXPECT_NE(message("shape=triangle b=1", 1).find("key 'shape'"),
            std::string::npos);
  EXPECT_NE(message("shape=sine b=1,2,3", 2).find("expected 1 or 2"),
            std::string::npos);
  EXPECT_NE(message("shape=fourier fourier_a1=1", 2).find("fourier_a2"),
            std::string::npos);
  EXPECT_NE(message("shape=sine b=1 fourier_a1=1", 1).find("fourier_a1"),
            std::string::npos);
}

}  // namespace
}  // namespace finwing::averaging
