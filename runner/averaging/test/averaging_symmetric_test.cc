// The numerical symmetric product <g_i : g_j> (Definition 1.5, Remark 1.6):
// against a closed form on a cart-pendulum, as a vector field under a
// nonlinear change of coordinates, and between the relative link angles of
// MuJoCo and the absolute angles of the two-link cart of Sec. 2.5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "plugins/host/simulation.h"
#include "runner/averaging/mujoco_system.h"
#include "runner/averaging/symmetric_product.h"

namespace finwing::averaging {
namespace {

// A cart (mass mc, slide x) carrying a pendulum (mass m, centre of mass at
// distance len along the pendulum, inertia izz about it) on a hinge about z,
// in a horizontal plane. Inputs: a force on the cart, a torque on the hinge.
constexpr double kMc = 2.0, kM = 0.7, kLen = 0.6, kIzz = 0.03;

std::string CartPendulumXml() {
  return R"(<mujoco model="cart_pendulum">
  <option gravity="0 0 0" timestep="0.001" integrator="RK4"/>
  <worldbody>
    <body name="cart">
      <joint name="x" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass=")" +
         std::to_string(kMc) +
         R"(" diaginertia="0.1 0.1 0.1"/>
      <body name="pole">
        <joint name="theta" type="hinge" axis="0 0 1"/>
        <inertial pos=")" +
         std::to_string(kLen) + R"( 0 0" mass=")" + std::to_string(kM) +
         R"(" diaginertia="1e-6 )" + std::to_string(kIzz) + " " +
         std::to_string(kIzz) + R"("/>
      </body>
    </body>
  </worldbody>
</mujoco>)";
}

// Closed form. The centre of mass is at (x + L cos th, L sin th), so
//   M = [[a, -c sin th], [-c sin th, d]],  a = mc + m, c = m L, d = m L^2 + I,
// and Lagrange's equations give the quadratic force c(qd, qd) =
// (-c cos th thd^2, 0). With g_1 = (d, c s)/D, g_2 = (c s, a)/D,
// D = a d - c^2 s^2 (s = sin th), Gamma(v, w) = M^-1 (-c cos th v_th w_th, 0)
// = -c cos th v_th w_th g_1, and every field depends on th only:
//   <g_i : g_j> = g_i' (g_j)_th + g_j' (g_i)_th - 2 c cos th (g_i)_th (g_j)_th
//   g_1, g_1' = (d, c s) 2 c^2 s cos th / D^2 + (0, c cos th) / D, g_2' = (c s,
//   a) 2 c^2 s cos th / D^2 + (c cos th, 0) / D.
Eigen::Vector2d ClosedForm(double th, int i, int j) {
  const double a = kMc + kM, c = kM * kLen, d = kM * kLen * kLen + kIzz;
  const double s = std::sin(th), co = std::cos(th);
  const double den = a * d - c * c * s * s;
  const Eigen::Vector2d g1 = Eigen::Vector2d(d, c * s) / den;
  const Eigen::Vector2d g2 = Eigen::Vector2d(c * s, a) / den;
  const double k = 2 * c * c * s * co / (den * den);
  const Eigen::Vector2d dg1 =
      Eigen::Vector2d(d, c * s) * k + Eigen::Vector2d(0, c * co) / den;
  const Eigen::Vector2d dg2 =
      Eigen::Vector2d(c * s, a) * k + Eigen::Vector2d(c * co, 0) / den;
  const Eigen::Vector2d gi = i == 0 ? g1 : g2, gj = j == 0 ? g1 : g2;
  const Eigen::Vector2d dgi = i == 0 ? dg1 : dg2, dgj = j == 0 ? dg1 : dg2;
  return dgi * gj[1] + dgj * gi[1] - 2 * c * co * gi[1] * gj[1] * g1;
}

TEST(SymmetricProduct, MatchesTheCartPendulumClosedForm) {
  auto sim = Simulation::FromXml(CartPendulumXml(), "cart_pendulum.xml");
  const MujocoSystem system(*sim, {"x", "theta"});
  for (double th : {-2.5, -0.7, 0.0, 0.4, 1.3, 2.9}) {
    const Eigen::VectorXd q = Eigen::Vector2d(0.37, th);
    const SymmetricProducts s = ComputeSymmetricProducts(system, q);
    for (int i = 0; i < 2; ++i) {
      for (int j = i; j < 2; ++j) {
        const Eigen::Vector2d expected = ClosedForm(th, i, j);
        const double scale = 1 + expected.norm();
        EXPECT_LT((s.At(i, j) - expected).norm(), 1e-8 * scale)
            << "th = " << th << " pair " << i << j << "\n"
            << s.At(i, j).transpose() << " vs " << expected.transpose();
        // The reported error estimate bounds the actual error.
        EXPECT_LT((s.At(i, j) - expected).norm(),
                  10 * s.error[PairIndex(i, j, 2)].norm() + 1e-10 * scale);
      }
    }
  }
}

TEST(SymmetricProduct, WithoutTheChristoffelTermItWouldFail) {
  // The closed form is not met by Dg_i g_j + Dg_j g_i alone: the test above
  // checks the connection, not only the derivatives.
  auto sim = Simulation::FromXml(CartPendulumXml(), "cart_pendulum.xml");
  const MujocoSystem system(*sim, {"x", "theta"});
  const Eigen::VectorXd q = Eigen::Vector2d(0, 0.4);
  const SymmetricProducts s = ComputeSymmetricProducts(system, q);
  const Eigen::MatrixXd g = s.g;
  const Eigen::VectorXd gamma = Christoffel(system, q, g.col(1), g.col(1));
  EXPECT_GT(gamma.norm(), 1e-2 * s.At(1, 1).norm());
}

// The system of `base` seen in other coordinates p, q = phi(p):
//   M_p = J^T M J,  c_p(pd, pd) = J^T (c(J pd, J pd) + M h(pd, pd)),
//   F_p = J^T F,   h = d2 phi / dp2 (pd, pd).
// Here p = (x_c, th) with x_c = x + L cos th the x of the pendulum's centre
// of mass: x = x_c - L cos th, J = [[1, L sin th], [0, 1]],
// h = (L cos th thd^2, 0).
class CentreOfMassCoordinates : public MechanicalSystem {
 public:
  explicit CentreOfMassCoordinates(const MechanicalSystem& base)
      : base_(base) {}
  static Eigen::VectorXd ToQ(const Eigen::VectorXd& p) {
    return Eigen::Vector2d(p[0] - kLen * std::cos(p[1]), p[1]);
  }
  static Eigen::Matrix2d Jac(const Eigen::VectorXd& p) {
    Eigen::Matrix2d j;
    j << 1, kLen * std::sin(p[1]), 0, 1;
    return j;
  }
  int dof() const override { return 2; }
  int inputs() const override { return 2; }
  std::vector<std::string> coordinate_names() const override {
    return {"x_c", "theta"};
  }
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& p) const override {
    const Eigen::Matrix2d j = Jac(p);
    return j.transpose() * base_.MassMatrix(ToQ(p)) * j;
  }
  Eigen::VectorXd QuadraticForce(const Eigen::VectorXd& p,
                                 const Eigen::VectorXd& v) const override {
    const Eigen::Matrix2d j = Jac(p);
    const Eigen::Vector2d h(kLen * std::cos(p[1]) * v[1] * v[1], 0);
    const Eigen::VectorXd qd = j * v;
    return j.transpose() *
           (base_.QuadraticForce(ToQ(p), qd) + base_.MassMatrix(ToQ(p)) * h);
  }
  Eigen::VectorXd InputForce(int i, const Eigen::VectorXd& p) const override {
    return Jac(p).transpose() * base_.InputForce(i, ToQ(p));
  }
  Eigen::VectorXd DriftAcceleration(const Eigen::VectorXd&,
                                    const Eigen::VectorXd&) const override {
    return Eigen::Vector2d::Zero();
  }

 private:
  const MechanicalSystem& base_;
};

TEST(SymmetricProduct, TransformsAsAVectorFieldUnderANonlinearChange) {
  auto sim = Simulation::FromXml(CartPendulumXml(), "cart_pendulum.xml");
  const MujocoSystem base(*sim, {"x", "theta"});
  const CentreOfMassCoordinates other(base);
  for (double th : {-1.1, 0.3, 2.2}) {
    const Eigen::VectorXd p = Eigen::Vector2d(0.2, th);
    const SymmetricProducts sp = ComputeSymmetricProducts(other, p);
    const SymmetricProducts sq =
        ComputeSymmetricProducts(base, CentreOfMassCoordinates::ToQ(p));
    const Eigen::Matrix2d j = CentreOfMassCoordinates::Jac(p);
    // A vector field: v_q = J v_p.
    EXPECT_LT((j * sp.g - sq.g).norm(), 1e-12 * sq.g.norm());
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((j * sp.product[k] - sq.product[k]).norm(),
                1e-8 * (1 + sq.product[k].norm()))
          << "th = " << th << " pair " << k;
    }
  }
}

// The two-link cart in the text's absolute angles q = (x, th1, th2): the
// mass matrix of Sec. 2.5 and the quadratic force of Lagrange's equations,
//   c = (-P cos th1 thd1^2 - R cos th2 thd2^2,
//         S sin(th1 - th2) thd2^2,
//        -S sin(th1 - th2) thd1^2),
// P = (m1 + 2 m2) l1 / 2, R = m2 l2 / 2, S = m2 l1 l2 / 2. Inputs: F on x,
// tau on th1 ((2.16): F_c = (F, tau, 0)).
class TextTwoLinkCart : public MechanicalSystem {
 public:
  static constexpr double mc = 1, m1 = 0.8, m2 = 1, l1 = 0.8, l2 = 1;
  static constexpr double i1 = m1 * l1 * l1 / 12, i2 = m2 * l2 * l2 / 12;
  static constexpr double P = (m1 + 2 * m2) * l1 / 2, R = m2 * l2 / 2,
                          S = m2 * l1 * l2 / 2;
  int dof() const override { return 3; }
  int inputs() const override { return 2; }
  std::vector<std::string> coordinate_names() const override {
    return {"x", "theta1", "theta2"};
  }
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q) const override {
    Eigen::Matrix3d mm;
    const double m12 = -P * std::sin(q[1]), m13 = -R * std::sin(q[2]);
    const double m23 = S * std::cos(q[1] - q[2]);
    mm << mc + m1 + m2, m12, m13, m12, i1 + (m1 + 4 * m2) * l1 * l1 / 4, m23,
        m13, m23, i2 + m2 * l2 * l2 / 4;
    return mm;
  }
  Eigen::VectorXd QuadraticForce(const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v) const override {
    const double s12 = std::sin(q[1] - q[2]);
    return Eigen::Vector3d(
        -P * std::cos(q[1]) * v[1] * v[1] - R * std::cos(q[2]) * v[2] * v[2],
        S * s12 * v[2] * v[2], -S * s12 * v[1] * v[1]);
  }
  Eigen::VectorXd InputForce(int i, const Eigen::VectorXd&) const override {
    return Eigen::Vector3d::Unit(i);
  }
  Eigen::VectorXd DriftAcceleration(const Eigen::VectorXd&,
                                    const Eigen::VectorXd&) const override {
    return Eigen::Vector3d::Zero();
  }
};

std::string ModelPath(const std::string& file) {
  const char* dir = std::getenv("FINWING_MODELS");
  return std::string(dir ? dir : "models") + "/" + file;
}

TEST(SymmetricProduct, RelativeAndAbsoluteLinkAnglesAgree) {
  auto sim = Simulation::Load(ModelPath("two_link_cart.xml"));
  const MujocoSystem relative(*sim, {"cart", "link1"});
  const TextTwoLinkCart absolute;
  for (const Eigen::Vector3d& qa :
       {Eigen::Vector3d(0, -M_PI / 9, M_PI / 9),
        Eigen::Vector3d(0.3, 0.5, -1.2), Eigen::Vector3d(-1, 2.0, 2.5)}) {
    // q_rel = (x, th1, th2 - th1); vectors map by A = d q_abs / d q_rel.
    const Eigen::Vector3d qr(qa[0], qa[1], qa[2] - qa[1]);
    Eigen::Matrix3d a;
    a << 1, 0, 0, 0, 1, 0, 0, 1, 1;
    // The MuJoCo model has the text's mass matrix: M_rel = A^T M_abs A.
    const Eigen::MatrixXd m_rel = relative.MassMatrix(qr);
    const Eigen::MatrixXd m_abs = absolute.MassMatrix(qa);
    EXPECT_LT((a.transpose() * m_abs * a - m_rel).norm(), 1e-9);
    const SymmetricProducts sr = ComputeSymmetricProducts(relative, qr);
    const SymmetricProducts sa = ComputeSymmetricProducts(absolute, qa);
    EXPECT_LT((a * sr.g - sa.g).norm(), 1e-9 * sa.g.norm());
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((a * sr.product[k] - sa.product[k]).norm(),
                1e-7 * (1 + sa.product[k].norm()))
          << "pair " << k << ": " << (a * sr.product[k]).transpose() << " vs "
          << sa.product[k].transpose();
    }
    // AbsoluteAngleMap finds A from the model.
    std::memcpy(sim->data()->qpos, qr.data(), 3 * sizeof(double));
    sim->Forward();
    EXPECT_LT((AbsoluteAngleMap(sim->model(), sim->data(), nullptr) - a).norm(),
              1e-15);
  }
}

TEST(SymmetricProduct, CyclicCartRowVanishesInMomentumForm) {
  // x is cyclic and its input is the force on x, so e_x^T M <g_i : g_j> = 0
  // (d/dt of the x momentum averages to the feedback alone): one of the three
  // acceleration rows of (2.18) depends on the other two (Sec. 2.5).
  auto sim = Simulation::Load(ModelPath("two_link_cart.xml"));
  const MujocoSystem system(*sim, {"cart", "link1"});
  const Eigen::Vector3d q(0, -M_PI / 9, 2 * M_PI / 9);
  const SymmetricProducts s = ComputeSymmetricProducts(system, q);
  const Eigen::MatrixXd m = system.MassMatrix(q);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::fabs((m * s.product[k])[0]), 1e-9 * s.product[k].norm());
  }
}

}  // namespace
}  // namespace finwing::averaging
