// The law of prescribed motion (plugins/laws/prescribed_motion.h): the
// solution satisfies the equations it solves, for any SPD mass matrix.
#include "plugins/laws/prescribed_motion.h"

#include <gtest/gtest.h>

namespace finwing::laws {
namespace {

Eigen::MatrixXd RandomSpd(int n, unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd r = Eigen::MatrixXd::Random(n, n);
  return r * r.transpose() + n * Eigen::MatrixXd::Identity(n, n);
}

PrescribedMotion Solve(const Eigen::MatrixXd& m, const Eigen::VectorXd& f,
                       const std::vector<int>& dofs,
                       const Eigen::VectorXd& a_cmd) {
  PrescribedMotion p;
  SolvePrescribedMotion(m, f, dofs, OtherDofs(static_cast<int>(m.rows()), dofs),
                        a_cmd, &p);
  return p;
}

TEST(PrescribedMotion, SatisfiesTheEquationsAndThePrescription) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const int n = 7;
    const Eigen::MatrixXd m = RandomSpd(n, seed);
    const Eigen::VectorXd f = Eigen::VectorXd::Random(n);
    const std::vector<int> dofs = {2, 5, 6};
    const Eigen::VectorXd a_cmd = Eigen::VectorXd::Random(3);
    const PrescribedMotion p = Solve(m, f, dofs, a_cmd);
    Eigen::VectorXd applied = f;
    for (int k = 0; k < 3; ++k) applied[dofs[k]] += p.tau[k];
    EXPECT_LT((m * p.qacc - applied).norm(), 1e-10 * applied.norm());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.qacc[dofs[k]], a_cmd[k], 1e-12);
  }
}

TEST(PrescribedMotion, EveryFreeBlockSizeAgreesWithADenseSolve) {
  // Free blocks of 3 (a planar body) and 6 (a free body) have their own
  // unrolled factorization; the others share the general one.
  for (int nf = 1; nf <= 8; ++nf) {
    const int n = nf + 2;
    const Eigen::MatrixXd m = RandomSpd(n, static_cast<unsigned>(nf));
    const Eigen::VectorXd f = Eigen::VectorXd::Random(n);
    const std::vector<int> dofs = {0, n - 1};
    const Eigen::VectorXd a_cmd = Eigen::VectorXd::Random(2);
    const PrescribedMotion p = Solve(m, f, dofs, a_cmd);
    // Eliminate the prescribed columns and solve the free rows densely.
    const Eigen::MatrixXd h_ff = m.block(1, 1, nf, nf);
    const Eigen::VectorXd rhs = f.segment(1, nf) -
                                m.block(1, 0, nf, 1) * a_cmd[0] -
                                m.block(1, n - 1, nf, 1) * a_cmd[1];
    const Eigen::VectorXd a_f = h_ff.llt().solve(rhs);
    EXPECT_LT((p.qacc.segment(1, nf) - a_f).norm(), 1e-12 * a_f.norm())
        << "free block of " << nf;
  }
}

TEST(PrescribedMotion, ReusedWorkspaceGivesTheSameAnswer) {
  // The solver calls it at every evaluation with one workspace.
  const Eigen::MatrixXd m = RandomSpd(6, 4);
  const std::vector<int> dofs = {0, 3};
  PrescribedMotion reused;
  for (unsigned k = 0; k < 3; ++k) {
    const Eigen::VectorXd f = Eigen::VectorXd::Random(6);
    const Eigen::VectorXd a_cmd = Eigen::VectorXd::Random(2);
    SolvePrescribedMotion(m, f, dofs, OtherDofs(6, dofs), a_cmd, &reused);
    const PrescribedMotion fresh = Solve(m, f, dofs, a_cmd);
    EXPECT_EQ(reused.qacc, fresh.qacc);
    EXPECT_EQ(reused.tau, fresh.tau);
  }
}

TEST(PrescribedMotion, OtherDofsIsTheComplement) {
  EXPECT_EQ(OtherDofs(5, {3, 1}), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(OtherDofs(2, {0, 1}), std::vector<int>{});
}

TEST(PrescribedMotion, NoPrescribedDofIsTheFreeMotion) {
  const Eigen::MatrixXd m = RandomSpd(5, 3);
  const Eigen::VectorXd f = Eigen::VectorXd::Random(5);
  const PrescribedMotion p = Solve(m, f, {}, Eigen::VectorXd());
  EXPECT_LT((p.qacc - m.ldlt().solve(f)).norm(), 1e-12);
  EXPECT_EQ(p.tau.size(), 0);
}

TEST(PrescribedMotion, AllDofsPrescribedIsInverseDynamics) {
  // tau = M a_cmd - f when every dof is prescribed.
  const Eigen::MatrixXd m = RandomSpd(4, 9);
  const Eigen::VectorXd f = Eigen::VectorXd::Random(4);
  const Eigen::VectorXd a_cmd = Eigen::VectorXd::Random(4);
  const PrescribedMotion p = Solve(m, f, {0, 1, 2, 3}, a_cmd);
  EXPECT_LT((p.tau - (m * a_cmd - f)).norm(), 1e-10);
}

TEST(PrescribedMotion, ForcesDoNoWorkAgainstAFreeDof) {
  // A prescribed dof decoupled from the rest: the free dof moves as if alone.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 2);
  m(0, 0) = 2.0;
  m(1, 1) = 3.0;
  const Eigen::VectorXd f = Eigen::Vector2d(4.0, 1.0);
  const PrescribedMotion p =
      Solve(m, f, {1}, Eigen::VectorXd::Constant(1, 5.0));
  EXPECT_NEAR(p.qacc[0], 2.0, 1e-14);
  EXPECT_NEAR(p.tau[0], 3.0 * 5.0 - 1.0, 1e-13);
}

}  // namespace
}  // namespace finwing::laws
