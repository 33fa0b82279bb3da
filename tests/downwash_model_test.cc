// The downwash plugin in the tuna model: foil after foil, downstream only.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/simulation.h"

namespace finwing {
namespace {

constexpr double kPi = std::numbers::pi;
// The downwash form of the bundled tuna, and the literal (3.31).
constexpr const char* kKutta = R"(<config key="form" value="kutta"/>)";
constexpr const char* kEq331 = R"(<config key="form" value="eq331"/>)";

std::string Tuna() {
  std::ifstream in(std::string(FINWING_MODELS_DIR) + "/tuna.xml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The tuna's text (edited), its meshes read from the models directory.
std::unique_ptr<Simulation> LoadTuna(const std::string& xml,
                                     const std::string& label) {
  return Simulation::FromXml(xml, label, FINWING_MODELS_DIR);
}

std::string Replace(std::string s, const std::string& from,
                    const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

void SetState(Simulation& sim) {
  mjData* d = sim.data();
  const double q[5] = {0.1, -0.05, 0.2, 0.4, -0.3};
  const double v[5] = {1.2, 0.3, -0.5, 4.0, -6.0};
  for (int i = 0; i < 5; ++i) d->qpos[i] = q[i], d->qvel[i] = v[i];
  sim.Forward();
}

TEST(DownwashModel, FinFeelsTheBodysVortexAsComputedByHand) {
  // Same model with form=eq331 to check (3.31) literally.
  auto sim = LoadTuna(Replace(Tuna(), kKutta, kEq331), "tuna331.xml");
  SetState(*sim);
  const auto* body = sim->plugins().Find<FoilPlugin>("body");
  const auto* fin = sim->plugins().Find<FoilPlugin>("fin1");
  EXPECT_EQ(body->state().downwash_qc.norm(), 0.0);  // nothing upstream
  // (3.31): C_G C_L l / (2 pi |r|^2) [r x (v_rel x b1)], b = inf.
  const Eigen::Vector3d r = fin->state().p_qc - body->state().p_qc;
  const Eigen::Vector3d v = body->state().v_rel, b1 = body->state().b1;
  const Eigen::Vector3d w =
      1.0 * 1.0 * 0.8 / (2 * kPi * r.squaredNorm()) * r.cross(v.cross(b1));
  EXPECT_NEAR((fin->state().downwash_qc - w).norm(), 0.0, 1e-12);
  EXPECT_GT(w.norm(), 1e-3);
  const Eigen::Vector3d r_mid = fin->state().p_mid - body->state().p_qc;
  const Eigen::Vector3d w_mid = 0.8 / (2 * kPi * r_mid.squaredNorm()) *
                                r_mid.cross(v.cross(b1));  // (3.12)-(3.13)
  EXPECT_NEAR((fin->state().downwash_mid - w_mid).norm(), 0.0, 1e-12);
  // The fin's relative flow includes it (3.27)-(3.28).
  EXPECT_NEAR((fin->state().v_rel - (w - fin->state().v_qc)).norm(), 0.0,
              1e-12);
}

TEST(DownwashModel, DefaultFormIsHalfOfEquation331) {
  auto kutta = LoadTuna(Tuna(), "tuna.xml");
  auto eq331 = LoadTuna(Replace(Tuna(), kKutta, kEq331), "tuna331.xml");
  SetState(*kutta);
  SetState(*eq331);
  const auto w_k =
      kutta->plugins().Find<FoilPlugin>("fin1")->state().downwash_qc;
  const auto w_e =
      eq331->plugins().Find<FoilPlugin>("fin1")->state().downwash_qc;
  EXPECT_NEAR((2 * w_k - w_e).norm(), 0.0, 1e-12);
}

TEST(DownwashModel, ZeroCirculationCoefficientEqualsNoDownwash) {
  const std::string xml = Tuna();
  auto off = LoadTuna(Replace(xml, R"(<config key="c_gamma" value="1,1"/>)",
                              R"(<config key="c_gamma" value="0,0"/>)"),
                      "off.xml");
  // The tuna without its downwash instance.
  const auto start = xml.find("<plugin plugin=\"finwing.downwash\">");
  const auto end = xml.find("</plugin>", start) + 9;
  auto none = LoadTuna(xml.substr(0, start) + xml.substr(end), "none.xml");
  auto on = LoadTuna(xml, "on.xml");
  SetState(*off);
  SetState(*none);
  SetState(*on);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(off->data()->qfrc_passive[i], none->data()->qfrc_passive[i]);
  }
  // The body (upstream) is unaffected by the downwash of anything; the fin
  // is.
  const auto* body_on = on->plugins().Find<FoilPlugin>("body");
  const auto* body_none = none->plugins().Find<FoilPlugin>("body");
  EXPECT_EQ((body_on->state().lift - body_none->state().lift).norm(), 0.0);
  EXPECT_GT((on->plugins().Find<FoilPlugin>("fin1")->state().lift -
             none->plugins().Find<FoilPlugin>("fin1")->state().lift)
                .norm(),
            1e-3);
}

}  // namespace
}  // namespace finwing
