// BodyWrenches (plugins/host/body_wrenches.h): the wrenches summed per body
// and mapped to joint space once equal MuJoCo's mj_applyFT, one per wrench,
// on trees with free, ball, hinge and slide joints.
#include "plugins/host/body_wrenches.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>
#include <vector>

namespace finwing {
namespace {

// Two trees: a free body with a ball-jointed child and a hinged grandchild,
// and a slide-then-hinge arm; one body welded to its parent (no dofs).
constexpr const char* kTrees = R"(
<mujoco>
  <option gravity="0 0 0"/>
  <worldbody>
    <body name="base" pos="0.1 0.2 0.3">
      <freejoint/>
      <geom type="box" size="0.2 0.1 0.05" mass="2"/>
      <body name="shoulder" pos="0.3 0 0">
        <joint type="ball"/>
        <geom type="capsule" fromto="0 0 0 0.2 0.05 0" size="0.03" mass="0.5"/>
        <body name="hand" pos="0.2 0.05 0">
          <joint type="hinge" axis="0 1 1"/>
          <geom type="sphere" size="0.04" pos="0.05 0 0" mass="0.2"/>
          <body name="welded" pos="0.1 0 0">
            <geom type="sphere" size="0.02" mass="0.1"/>
          </body>
        </body>
      </body>
    </body>
    <body name="rail" pos="0 -1 0">
      <joint type="slide" axis="1 0 0"/>
      <geom type="box" size="0.1 0.1 0.1" mass="1"/>
      <body name="arm" pos="0 0 0.2">
        <joint type="hinge" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="0.3"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

TEST(BodyWrenches, EqualMujocosApplyFtOnEveryJointType) {
  char error[512] = "";
  mjSpec* spec = mj_parseXMLString(kTrees, nullptr, error, sizeof(error));
  ASSERT_NE(spec, nullptr) << error;
  mjModel* m = mj_compile(spec, nullptr);
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  BodyWrenches wrenches;
  wrenches.Reset(m);
  for (int trial = 0; trial < 20; ++trial) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] += 0.5 * u(rng);
    mj_normalizeQuat(m, d->qpos);
    mj_forward(m, d);
    std::vector<mjtNum> expected(m->nv, 0.0), got(m->nv, 0.0);
    for (int k = 0; k < 12; ++k) {
      const int body = 1 + static_cast<int>(rng() % (m->nbody - 1));
      const Eigen::Vector3d force(u(rng), u(rng), u(rng));
      const Eigen::Vector3d torque(u(rng), u(rng), u(rng));
      const Eigen::Vector3d point(u(rng), u(rng), u(rng));
      mj_applyFT(m, d, force.data(), torque.data(), point.data(), body,
                 expected.data());
      wrenches.Add(m, d, body, force, torque, point);
    }
    wrenches.ApplyTo(m, d, got.data());
    for (int i = 0; i < m->nv; ++i) {
      EXPECT_NEAR(got[i], expected[i], 1e-12 * (1 + std::fabs(expected[i])))
          << "trial " << trial << ", dof " << i;
    }
  }
  // ApplyTo clears: nothing is applied twice.
  std::vector<mjtNum> again(m->nv, 0.0);
  wrenches.ApplyTo(m, d, again.data());
  for (mjtNum v : again) EXPECT_EQ(v, 0.0);
  mj_deleteData(d);
  mj_deleteModel(m);
  mj_deleteSpec(spec);
}

}  // namespace
}  // namespace finwing
