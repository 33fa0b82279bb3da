#include "runner/averaging/shape_parameters.h"

#include <algorithm>
#include <cmath>

#include "runner/averaging/period_quadrature.h"

namespace finwing::averaging {
namespace {

// lambda from kappa and mu (Definition 1.7 read backwards).
void FillLambda(ShapeParameters& s) {
  s.lambda = 2 * s.mu + s.kappa * s.kappa.transpose();
}

// kappa and lambda with `per_piece` panels per smooth piece.
void Composite(const std::vector<const gait::Waveform*>& inputs, double T,
               const std::vector<double>& breaks, int per_piece,
               Eigen::VectorXd& kappa, Eigen::MatrixXd& lambda) {
  const int m = static_cast<int>(inputs.size());
  const auto edges = PanelEdges(T, breaks, per_piece);
  kappa = Eigen::VectorXd::Zero(m);
  lambda = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd cum = Eigen::VectorXd::Zero(m);  // int_0^a v at panel start
  Eigen::VectorXd big_v(m);
  for (size_t p = 0; p + 1 < edges.size(); ++p) {
    const double a = edges[p], b = edges[p + 1];
    const GaussRule outer = GaussOn(a, b);
    for (int k = 0; k < kGaussNodes; ++k) {
      // V(t) = cum + int_a^t v, the partial panel by its own Gauss rule (v is
      // smooth on the panel, so this is as exact as the outer rule).
      const GaussRule inner = GaussOn(a, outer.x[k]);
      for (int i = 0; i < m; ++i) {
        double s = 0;
        for (int q = 0; q < kGaussNodes; ++q) {
          s += inner.w[q] * inputs[i]->At(inner.x[q]).accel;
        }
        big_v[i] = cum[i] + s;
      }
      kappa += outer.w[k] * big_v;
      lambda += outer.w[k] * big_v * big_v.transpose();
    }
    for (int i = 0; i < m; ++i) {
      double s = 0;
      for (int q = 0; q < kGaussNodes; ++q) {
        s += outer.w[q] * inputs[i]->At(outer.x[q]).accel;
      }
      cum[i] += s;
    }
  }
  kappa /= T;
  lambda /= T;
}

}  // namespace

ShapeParameters QuadratureShapeParameters(
    const std::vector<const gait::Waveform*>& inputs, double rel_tol) {
  const double T = CommonPeriod(inputs);
  const auto breaks = AllBreakpoints(inputs);
  Eigen::VectorXd k0, k1;
  Eigen::MatrixXd l0, l1;
  Composite(inputs, T, breaks, 1, k0, l0);
  ShapeParameters s;
  for (int n = 2;; n *= 2) {
    Composite(inputs, T, breaks, n, k1, l1);
    s.error = std::max((k1 - k0).cwiseAbs().maxCoeff(),
                       (l1 - l0).cwiseAbs().maxCoeff());
    const double scale = std::max(l1.cwiseAbs().maxCoeff(), 1e-300);
    if (s.error <= rel_tol * scale || n >= 1024) break;
    k0 = k1;
    l0 = l1;
  }
  s.kappa = k1;
  s.lambda = l1;
  s.mu = 0.5 * (l1 - k1 * k1.transpose());
  return s;
}

ShapeParameters SineShapeParameters(const std::vector<double>& b,
                                    const std::vector<double>& phi,
                                    double omega) {
  const int m = static_cast<int>(b.size());
  ShapeParameters s;
  s.kappa.resize(m);
  s.mu.resize(m, m);
  for (int i = 0; i < m; ++i) {
    s.kappa[i] = -(b[i] / omega) * std::sin(phi[i]);
    for (int j = 0; j < m; ++j) {
      s.mu(i, j) =
          0.25 * (b[i] / omega) * (b[j] / omega) * std::cos(phi[i] - phi[j]);
    }
  }
  FillLambda(s);
  return s;
}

double SquareCorrelation(double x) {
  x = std::fabs(x - std::floor(x));  // [0, 1)
  if (x > 0.5) x = 1 - x;            // even and 1-periodic
  return 32 * x * x * x - 24 * x * x + 1;
}

double SquareCorrelationSlope(double x) {
  x -= std::floor(x);  // [0, 1)
  // c(y) on [0, 1/2], mirrored: c(x) = c(1 - x) on (1/2, 1).
  if (x <= 0.5) return 96 * x * x - 48 * x;
  const double y = 1 - x;
  return -(96 * y * y - 48 * y);
}

ShapeParameters SquareShapeParameters(const std::vector<double>& b,
                                      const std::vector<double>& phi,
                                      double period) {
  const int m = static_cast<int>(b.size());
  const double T = period;
  ShapeParameters s;
  s.kappa.resize(m);
  s.mu.resize(m, m);
  for (int i = 0; i < m; ++i) {
    // (2.4) holds for phi in [0, T/2]; S_B(t + phi) = S_{-B}(t + phi - T/2).
    double p = std::fmod(phi[i], T), bi = b[i];
    if (p < 0) p += T;
    if (p > T / 2) p -= T / 2, bi = -bi;
    s.kappa[i] = bi * (T / 4 - p);
    for (int j = 0; j < m; ++j) {
      s.mu(i, j) =
          T * T * b[i] * b[j] / 96.0 * SquareCorrelation((phi[i] - phi[j]) / T);
    }
  }
  FillLambda(s);
  return s;
}

ShapeParameters FourierShapeParameters(
    const std::vector<std::vector<double>>& cos_coef,
    const std::vector<std::vector<double>>& sin_coef, double omega) {
  const int m = static_cast<int>(cos_coef.size());
  ShapeParameters s;
  s.kappa = Eigen::VectorXd::Zero(m);
  s.mu = Eigen::MatrixXd::Zero(m, m);
  auto coef = [](const std::vector<double>& c, size_t k) {
    return k < c.size() ? c[k] : 0.0;
  };
  size_t l = 0;
  for (int i = 0; i < m; ++i) {
    l = std::max({l, cos_coef[i].size(), sin_coef[i].size()});
  }
  for (int i = 0; i < m; ++i) {
    for (size_t k = 0; k < l; ++k) {
      const double n = static_cast<double>(k + 1);
      s.kappa[i] += coef(sin_coef[i], k) / omega / n;
      for (int j = 0; j < m; ++j) {
        s.mu(i, j) += 0.25 / (n * n * omega * omega) *
                      (coef(cos_coef[i], k) * coef(cos_coef[j], k) +
                       coef(sin_coef[i], k) * coef(sin_coef[j], k));
      }
    }
  }
  FillLambda(s);
  return s;
}

}  // namespace finwing::averaging
