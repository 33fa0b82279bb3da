#include "runner/averaging/waveform_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <numbers>
#include <random>
#include <stdexcept>

#include "runner/averaging/period_quadrature.h"

namespace finwing::averaging {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One family's parameterisation of m inputs, the mu_ij it gives (closed
// forms (2.2), (2.4), (2.7)) and the chosen cost in closed form or, for
// Fourier series, by quadrature (impulse) or through an epigraph (amplitude:
// minimise sum (hi_i - lo_i)/2 subject to lo_i <= v_i(t_k) <= hi_i on a fine
// grid t_k). Variables:
//   sine    [B~_0..B~_m-1, phi_1..phi_m-1]  (B = Omega B~, phi_0 = 0)
//   square  [B_0..B_m-1,  phi_1..phi_m-1]   (B >= 0, phi a time, phi_0 = 0)
//   fourier [a_0,1..l, b_0,1..l, a_1,1..l, ...] (A = Omega a, B = Omega b)
//           + [hi_0, lo_0, hi_1, lo_1, ...] for the amplitude cost.
// Fixing phi_0 = 0 removes the common phase shift that leaves mu unchanged
// (Remark 1.9) and no cost depends on.
class FamilyModel {
 public:
  FamilyModel(const Family& family, Cost cost, int m, double period)
      : family_(family),
        cost_(cost),
        m_(m),
        period_(period),
        omega_(2 * kPi / period) {
    if (fourier()) {
      l_ = family.terms;
      if (epigraph()) {
        grid_ = std::max(512, 256 * l_);
        cos_.resize(grid_, l_);
        sin_.resize(grid_, l_);
        for (int k = 0; k < grid_; ++k) {
          const double t = period_ * k / grid_;
          for (int n = 0; n < l_; ++n) {
            cos_(k, n) = std::cos((n + 1) * omega_ * t);
            sin_(k, n) = std::sin((n + 1) * omega_ * t);
          }
        }
      }
    }
  }

  bool fourier() const { return family_.kind == Family::Kind::kFourier; }
  bool epigraph() const { return fourier() && cost_ == Cost::kAmplitude; }
  int shape_dim() const { return fourier() ? 2 * m_ * l_ : 2 * m_ - 1; }
  int dim() const { return shape_dim() + (epigraph() ? 2 * m_ : 0); }
  int epigraph_constraints() const { return epigraph() ? 2 * m_ * grid_ : 0; }

  void Bounds(std::vector<double>& lb, std::vector<double>& ub) const {
    lb.assign(dim(), -kInf);
    ub.assign(dim(), kInf);
    if (!fourier()) {
      for (int i = 0; i < m_; ++i) lb[i] = 0;  // amplitudes B~, B >= 0
    }
  }

  // mu as a pair vector and its Jacobian (pairs x dim).
  void Mu(const double* x, Eigen::VectorXd& mu, Eigen::MatrixXd* jac) const {
    const int p = PairCount(m_);
    mu.setZero(p);
    if (jac) jac->setZero(p, dim());
    for (int i = 0; i < m_; ++i) {
      for (int j = i; j < m_; ++j) {
        const int r = PairIndex(i, j, m_);
        if (fourier()) {
          for (int n = 0; n < l_; ++n) {
            const double w = 0.25 / ((n + 1.0) * (n + 1.0));
            const int ai = A(i, n), aj = A(j, n), bi = B(i, n), bj = B(j, n);
            mu[r] += w * (x[ai] * x[aj] + x[bi] * x[bj]);
            if (jac) {
              (*jac)(r, ai) += w * x[aj];
              (*jac)(r, aj) += w * x[ai];
              (*jac)(r, bi) += w * x[bj];
              (*jac)(r, bj) += w * x[bi];
            }
          }
          continue;
        }
        const double xi = x[i], xj = x[j];
        const double dphi = Phase(x, i) - Phase(x, j);
        double shape, slope, k;
        if (family_.kind == Family::Kind::kSine) {
          k = 0.25;
          shape = std::cos(dphi);
          slope = -std::sin(dphi);
        } else {
          k = period_ * period_ / 96.0;
          shape = SquareCorrelation(dphi / period_);
          slope = SquareCorrelationSlope(dphi / period_) / period_;
        }
        mu[r] = k * xi * xj * shape;
        if (!jac) continue;
        (*jac)(r, i) += k * xj * shape;
        (*jac)(r, j) += k * xi * shape;
        if (i > 0) (*jac)(r, m_ + i - 1) += k * xi * xj * slope;
        if (j > 0) (*jac)(r, m_ + j - 1) -= k * xi * xj * slope;
      }
    }
  }

  double Objective(const double* x, double* grad) const {
    if (grad) std::fill(grad, grad + dim(), 0.0);
    double f = 0;
    if (epigraph()) {
      for (int i = 0; i < m_; ++i) {
        f += 0.5 * (x[Hi(i)] - x[Lo(i)]);
        if (grad) grad[Hi(i)] = 0.5, grad[Lo(i)] = -0.5;
      }
      return f;
    }
    if (fourier() && cost_ == Cost::kImpulse) return FourierImpulse(x, grad);
    if (fourier()) {  // energy, Remark 2.5: (Omega^2 / 2) sum (a^2 + b^2)
      for (int k = 0; k < shape_dim(); ++k) {
        f += 0.5 * omega_ * omega_ * x[k] * x[k];
        if (grad) grad[k] = omega_ * omega_ * x[k];
      }
      return f;
    }
    // Sine: amp = Omega B~, ||v||^2 = (Omega B~)^2 / 2, int |v| = 4 B~.
    // Square: amp = B, ||v||^2 = B^2, int |v| = B T.
    const bool sine = family_.kind == Family::Kind::kSine;
    for (int i = 0; i < m_; ++i) {
      const double b = x[i];
      switch (cost_) {
        case Cost::kAmplitude:
          f += (sine ? omega_ : 1.0) * b;
          if (grad) grad[i] = sine ? omega_ : 1.0;
          break;
        case Cost::kEnergy:
          f += (sine ? 0.5 * omega_ * omega_ : 1.0) * b * b;
          if (grad) grad[i] = (sine ? omega_ * omega_ : 2.0) * b;
          break;
        case Cost::kImpulse:
          f += (sine ? 4.0 : period_) * b;
          if (grad) grad[i] = sine ? 4.0 : period_;
          break;
      }
    }
    return f;
  }

  // lo_i <= v_i(t_k) <= hi_i as result <= 0 (2 m grid rows).
  void EpigraphConstraints(const double* x, double* result,
                           double* grad) const {
    const int n = dim();
    if (grad) std::fill(grad, grad + epigraph_constraints() * n, 0.0);
    for (int i = 0; i < m_; ++i) {
      for (int k = 0; k < grid_; ++k) {
        double v = 0;
        for (int q = 0; q < l_; ++q) {
          v += omega_ * (x[A(i, q)] * cos_(k, q) + x[B(i, q)] * sin_(k, q));
        }
        const int up = 2 * (i * grid_ + k), down = up + 1;
        result[up] = v - x[Hi(i)];
        result[down] = x[Lo(i)] - v;
        if (!grad) continue;
        for (int q = 0; q < l_; ++q) {
          grad[up * n + A(i, q)] = omega_ * cos_(k, q);
          grad[up * n + B(i, q)] = omega_ * sin_(k, q);
          grad[down * n + A(i, q)] = -omega_ * cos_(k, q);
          grad[down * n + B(i, q)] = -omega_ * sin_(k, q);
        }
        grad[up * n + Hi(i)] = -1;
        grad[down * n + Lo(i)] = 1;
      }
    }
  }

  // The epigraph variables at the grid extrema of the current shape.
  void FitEpigraph(std::vector<double>& x) const {
    if (!epigraph()) return;
    std::vector<double> c(epigraph_constraints());
    for (int i = 0; i < m_; ++i) x[Hi(i)] = x[Lo(i)] = 0;
    EpigraphConstraints(x.data(), c.data(), nullptr);
    for (int i = 0; i < m_; ++i) {
      double hi = -kInf, lo = kInf;
      for (int k = 0; k < grid_; ++k) {
        hi = std::max(hi, c[2 * (i * grid_ + k)]);       // v - 0
        lo = std::min(lo, -c[2 * (i * grid_ + k) + 1]);  // -(0 - v)
      }
      x[Hi(i)] = hi;
      x[Lo(i)] = lo;
    }
  }

  // mu is homogeneous of degree 2 in the amplitude variables.
  void ScaleAmplitudes(double s, std::vector<double>& x) const {
    const int n = fourier() ? shape_dim() : m_;
    for (int k = 0; k < n; ++k) x[k] *= s;
  }

  // Starting points: for Fourier series the first harmonic alone, the series
  // of a square wave and of a train of alternating pulses (the optima of
  // Fig. 2.1-2.3 are near these), then random ones.
  std::vector<std::vector<double>> Starts(std::mt19937& rng, int random) const {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<std::vector<double>> out;
    auto shifted = [&](const std::vector<double>& ca,
                       const std::vector<double>& cb) {
      std::vector<double> x(dim(), 0.0);
      for (int i = 0; i < m_; ++i) {
        const double delta = i == 0 ? 0.0 : period_ * unit(rng);
        for (int n = 0; n < l_; ++n) {
          const double th = (n + 1) * omega_ * delta;
          x[A(i, n)] = ca[n] * std::cos(th) + cb[n] * std::sin(th);
          x[B(i, n)] = cb[n] * std::cos(th) - ca[n] * std::sin(th);
        }
      }
      return x;
    };
    if (fourier()) {
      std::vector<double> zero(l_, 0.0), first(l_, 0.0), sq(l_, 0.0),
          pulse(l_, 0.0);
      first[0] = 1;
      for (int n = 0; n < l_; n += 2) {
        sq[n] = 1.0 / (n + 1);
        pulse[n] = 1.0;
      }
      out.push_back(shifted(first, zero));
      out.push_back(shifted(zero, sq));
      out.push_back(shifted(pulse, zero));
      for (int s = 0; s < random; ++s) {
        std::vector<double> ca(l_), cb(l_);
        for (int n = 0; n < l_; ++n) {
          ca[n] = normal(rng) / (n + 1);
          cb[n] = normal(rng) / (n + 1);
        }
        out.push_back(shifted(ca, cb));
      }
      return out;
    }
    for (int s = 0; s < random + 2; ++s) {
      std::vector<double> x(dim());
      for (int i = 0; i < m_; ++i) x[i] = 0.5 + unit(rng);
      const double span =
          family_.kind == Family::Kind::kSine ? 2 * kPi : period_;
      for (int i = 1; i < m_; ++i) x[m_ + i - 1] = span * unit(rng);
      out.push_back(x);
    }
    return out;
  }

  gait::InputWaveforms Describe(const double* x) const {
    gait::InputWaveforms w;
    w.period = period_;
    if (fourier()) {
      w.shape = gait::InputWaveforms::Shape::kFourier;
      // The common time shift is free (Remark 1.9): shift every input so
      // that the first harmonic of v_1 is b sin(Omega t), b > 0, as for the
      // square waves (phi_1 = 0) and the sinusoids below. (a, b) of v_1 is
      // turned by -theta, theta = Omega delta, onto (0, |(a, b)|).
      const double a1 = x[A(0, 0)], b1 = x[B(0, 0)];
      const double delta =
          std::hypot(a1, b1) > 0 ? (std::atan2(b1, a1) - kPi / 2) / omega_ : 0;
      for (int i = 0; i < m_; ++i) {
        std::vector<double> a(l_), b(l_);
        for (int n = 0; n < l_; ++n) {
          // v(t + delta): A' = A cos(n W delta) + B sin(n W delta),
          // B' = B cos(n W delta) - A sin(n W delta).
          const double th = (n + 1) * omega_ * delta;
          const double ai = omega_ * x[A(i, n)], bi = omega_ * x[B(i, n)];
          a[n] = ai * std::cos(th) + bi * std::sin(th);
          b[n] = bi * std::cos(th) - ai * std::sin(th);
        }
        w.fourier_a.push_back(a);
        w.fourier_b.push_back(b);
      }
      return w;
    }
    const bool sine = family_.kind == Family::Kind::kSine;
    w.shape = sine ? gait::InputWaveforms::Shape::kSine
                   : gait::InputWaveforms::Shape::kSquare;
    const double span = sine ? 2 * kPi : period_;
    for (int i = 0; i < m_; ++i) {
      w.b.push_back(sine ? omega_ * x[i] : x[i]);
      // Sinusoids: the common shift making v_1 = B_1 sin(Omega t) (above).
      double p = std::fmod(Phase(x, i) - (sine ? kPi / 2 : 0.0), span);
      if (p < 0) p += span;
      if (p >= span) p = 0;
      w.phi.push_back(p);
    }
    return w;
  }

 private:
  int A(int i, int n) const { return 2 * l_ * i + n; }
  int B(int i, int n) const { return 2 * l_ * i + l_ + n; }
  int Hi(int i) const { return shape_dim() + 2 * i; }
  int Lo(int i) const { return shape_dim() + 2 * i + 1; }
  double Phase(const double* x, int i) const {
    return i == 0 ? 0.0 : x[m_ + i - 1];
  }

  // (2.11) for Fourier series: int |v_i| over the pieces between the sign
  // changes, and its gradient int sign(v_i) dv_i/dc (v_i is linear in c).
  double FourierImpulse(const double* x, double* grad) const {
    double f = 0;
    for (int i = 0; i < m_; ++i) {
      std::vector<double> ca(l_), cb(l_);
      for (int n = 0; n < l_; ++n) {
        ca[n] = omega_ * x[A(i, n)];
        cb[n] = omega_ * x[B(i, n)];
      }
      const gait::FourierWaveform v(0.0, omega_, ca, cb);
      // Panels short against the highest harmonic: 20-point rules are then
      // exact to rounding on every smooth piece.
      const auto edges = PanelEdges(period_, SignChanges(v, 64 * l_ + 256), 1);
      for (size_t p = 0; p + 1 < edges.size(); ++p) {
        const double a = edges[p], b = edges[p + 1];
        const int sub =
            1 + static_cast<int>(std::ceil(4 * l_ * (b - a) / period_));
        for (int s = 0; s < sub; ++s) {
          const GaussRule r =
              GaussOn(a + (b - a) * s / sub, a + (b - a) * (s + 1) / sub);
          for (int k = 0; k < kGaussNodes; ++k) {
            const double vk = v.At(r.x[k]).accel;
            const double sign = vk >= 0 ? 1.0 : -1.0;
            f += r.w[k] * std::fabs(vk);
            if (!grad) continue;
            for (int n = 0; n < l_; ++n) {
              const double th = (n + 1) * omega_ * r.x[k];
              grad[A(i, n)] += r.w[k] * sign * omega_ * std::cos(th);
              grad[B(i, n)] += r.w[k] * sign * omega_ * std::sin(th);
            }
          }
        }
      }
    }
    return f;
  }

  Family family_;
  Cost cost_;
  int m_, l_ = 0;
  double period_, omega_;
  int grid_ = 0;
  Eigen::MatrixXd cos_, sin_;
};

struct Problem {
  const FamilyModel* model = nullptr;
  const ReducedConditions* reduced = nullptr;
  int evaluations = 0;
};

double ObjectiveThunk(unsigned, const double* x, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  return p->model->Objective(x, grad);
}

void EqualityThunk(unsigned rows, double* result, unsigned n, const double* x,
                   double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  Eigen::VectorXd mu;
  Eigen::MatrixXd jac;
  p->model->Mu(x, mu, grad ? &jac : nullptr);
  const Eigen::VectorXd r = p->reduced->coef * mu - p->reduced->rhs;
  for (unsigned k = 0; k < rows; ++k) result[k] = r[k];
  if (grad) {
    const Eigen::MatrixXd g = p->reduced->coef * jac;
    for (unsigned k = 0; k < rows; ++k) {
      for (unsigned j = 0; j < n; ++j) grad[k * n + j] = g(k, j);
    }
  }
}

void EpigraphThunk(unsigned, double* result, unsigned, const double* x,
                   double* grad, void* data) {
  static_cast<Problem*>(data)->model->EpigraphConstraints(x, result, grad);
}

// Largest violation of the conditions relative to the largest term in them
// (|coef_kp mu_p| or |rhs_k|), so rows with a zero right-hand side are
// judged on the scale of the system.
double Residual(const MuConditions& c, const Eigen::VectorXd& mu) {
  double scale = 1e-300, worst = 0;
  for (int k = 0; k < c.coef.rows(); ++k) {
    scale = std::max({scale, std::fabs(c.rhs[k]),
                      c.coef.row(k)
                          .cwiseAbs()
                          .cwiseProduct(mu.cwiseAbs().transpose())
                          .maxCoeff()});
    worst = std::max(worst, std::fabs(c.coef.row(k).dot(mu) - c.rhs[k]));
  }
  return worst / scale;
}

}  // namespace

std::string Family::Name() const {
  switch (kind) {
    case Kind::kSquare:
      return "square";
    case Kind::kSine:
      return "sine";
    case Kind::kFourier:
      return "fourier" + std::to_string(terms);
  }
  return "";
}

std::optional<Family> ParseFamily(const std::string& name) {
  if (name == "square") return Family{Family::Kind::kSquare, 0};
  if (name == "sine") return Family{Family::Kind::kSine, 0};
  const std::string prefix = "fourier";
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() ||
      name.size() > prefix.size() + 2) {
    return std::nullopt;
  }
  int l = 0;
  for (size_t k = prefix.size(); k < name.size(); ++k) {
    if (name[k] < '0' || name[k] > '9') return std::nullopt;
    l = 10 * l + (name[k] - '0');
  }
  if (l < 1 || l > 50) return std::nullopt;
  return Family{Family::Kind::kFourier, l};
}

int PairCount(int m) { return m * (m + 1) / 2; }

int PairIndex(int i, int j, int m) {
  if (i > j) std::swap(i, j);
  return i * m - i * (i - 1) / 2 + (j - i);
}

Eigen::VectorXd PairVector(const Eigen::MatrixXd& mu) {
  const int m = static_cast<int>(mu.rows());
  Eigen::VectorXd v(PairCount(m));
  for (int i = 0; i < m; ++i) {
    for (int j = i; j < m; ++j) v[PairIndex(i, j, m)] = mu(i, j);
  }
  return v;
}

MuConditions MuConditions::Target(const Eigen::MatrixXd& target) {
  MuConditions c;
  c.inputs = static_cast<int>(target.rows());
  const int p = PairCount(c.inputs);
  c.coef = Eigen::MatrixXd::Identity(p, p);
  c.rhs = PairVector(target);
  return c;
}

ReducedConditions Reduce(const MuConditions& c, double rank_tol,
                         double consistency_tol) {
  const int p = PairCount(c.inputs);
  if (c.inputs < 1 || c.coef.cols() != p || c.coef.rows() != c.rhs.size() ||
      c.coef.rows() == 0) {
    throw std::invalid_argument(
        "the mu conditions need one coefficient per pair mu_ij (i <= j) in "
        "every row and one right-hand side per row");
  }
  if (!c.coef.allFinite() || !c.rhs.allFinite()) {
    throw std::invalid_argument("the mu conditions are not finite");
  }
  Eigen::MatrixXd a = c.coef;
  Eigen::VectorXd d = c.rhs;
  for (int k = 0; k < a.rows(); ++k) {
    const double n = std::hypot(a.row(k).norm(), d[k]);
    if (n > 0) a.row(k) /= n, d[k] /= n;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(
      a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  ReducedConditions r;
  r.singular_values = svd.singularValues();
  const double top = r.singular_values.size() ? r.singular_values[0] : 0;
  while (r.rank < r.singular_values.size() &&
         r.singular_values[r.rank] > rank_tol * top) {
    ++r.rank;
  }
  if (r.rank == 0) {
    throw std::invalid_argument(
        "the mu conditions have no nonzero coefficient");
  }
  const Eigen::MatrixXd u = svd.matrixU().leftCols(r.rank);
  const Eigen::VectorXd outside = d - u * (u.transpose() * d);
  if (outside.norm() > consistency_tol * std::max(d.norm(), 1e-300)) {
    throw std::invalid_argument(
        "the mu conditions are inconsistent: the right-hand side is off the "
        "range of the coefficients by " +
        std::to_string(outside.norm()) + " (relative)");
  }
  r.coef = u.transpose() * a;
  r.rhs = u.transpose() * d;
  return r;
}

OptimalWaveforms OptimizeWaveforms(const MuConditions& conditions,
                                   const Family& family, Cost cost,
                                   const OptimizerOptions& options) {
  if (!(options.period > 0) || !std::isfinite(options.period)) {
    throw std::invalid_argument("the period T must be > 0");
  }
  if (family.kind == Family::Kind::kFourier && family.terms < 1) {
    throw std::invalid_argument("a Fourier family needs l >= 1 terms");
  }
  const ReducedConditions reduced = Reduce(conditions);
  const int m = conditions.inputs;
  const FamilyModel model(family, cost, m, options.period);
  Problem problem{&model, &reduced, 0};
  std::mt19937 rng(options.seed);
  const auto starts = model.Starts(rng, options.starts);
  std::vector<double> lb, ub;
  model.Bounds(lb, ub);

  std::vector<double> best;
  double best_f = kInf;
  int feasible = 0;
  for (auto x : starts) {
    // Scale the start onto the conditions in the least-squares sense (mu is
    // quadratic in the amplitudes), so SLSQP starts near feasibility.
    Eigen::VectorXd mu;
    model.Mu(x.data(), mu, nullptr);
    const Eigen::VectorXd cm = reduced.coef * mu;
    const double s2 =
        cm.squaredNorm() > 0 ? cm.dot(reduced.rhs) / cm.squaredNorm() : 0.0;
    if (s2 > 0 && std::isfinite(s2)) model.ScaleAmplitudes(std::sqrt(s2), x);
    model.FitEpigraph(x);
    nlopt::opt opt(nlopt::LD_SLSQP, model.dim());
    opt.set_lower_bounds(lb);
    opt.set_upper_bounds(ub);
    opt.set_min_objective(ObjectiveThunk, &problem);
    opt.add_equality_mconstraint(EqualityThunk, &problem,
                                 std::vector<double>(reduced.rank, 1e-13));
    if (model.epigraph()) {
      opt.add_inequality_mconstraint(
          EpigraphThunk, &problem,
          std::vector<double>(model.epigraph_constraints(), 1e-13));
    }
    opt.set_xtol_rel(1e-12);
    opt.set_ftol_rel(1e-15);
    opt.set_maxeval(options.max_evaluations);
    double f = kInf;
    try {
      opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      // x holds the last iterate; judged by feasibility below.
    } catch (const std::runtime_error&) {
      continue;  // a failed start
    }
    if (!std::all_of(x.begin(), x.end(),
                     [](double v) { return std::isfinite(v); })) {
      continue;
    }
    model.Mu(x.data(), mu, nullptr);
    if (Residual(conditions, mu) > options.feasibility_tol) continue;
    ++feasible;
    f = model.Objective(x.data(), nullptr);
    if (f < best_f) best_f = f, best = x;
  }
  if (best.empty()) {
    throw std::runtime_error("no " + family.Name() +
                             " waveforms satisfy the mu conditions (" +
                             std::to_string(starts.size()) +
                             " starts); by Theorem 1.10 they need "
                             "mu_ii >= 0 and mu_ij^2 <= mu_ii mu_jj");
  }
  OptimalWaveforms out;
  out.family = family;
  out.cost = cost;
  out.inputs = model.Describe(best.data());
  const auto waves = out.inputs.Make();
  std::vector<const gait::Waveform*> ptrs;
  for (const auto& w : waves) ptrs.push_back(w.get());
  out.amplitude = CostValue(Cost::kAmplitude, ptrs);
  out.energy = CostValue(Cost::kEnergy, ptrs);
  out.impulse = CostValue(Cost::kImpulse, ptrs);
  out.cost_value = cost == Cost::kAmplitude ? out.amplitude
                   : cost == Cost::kEnergy  ? out.energy
                                            : out.impulse;
  out.shape = QuadratureShapeParameters(ptrs);
  out.residual = Residual(conditions, PairVector(out.shape.mu));
  out.evaluations = problem.evaluations;
  out.feasible_starts = feasible;
  out.total_starts = static_cast<int>(starts.size());
  return out;
}

}  // namespace finwing::averaging
