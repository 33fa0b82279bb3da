#include "plugins/host/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <sstream>

#include "plugins/host/accelerations.h"
#include "plugins/host/diagnosis.h"
#include "plugins/host/registry.h"
#include "plugins/host/stages.h"

namespace finwing {
namespace {

// RK4 tableau (classical): stage weights A, final weights B, nodes C.
constexpr mjtNum kRkA[3][3] = {{0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 1}};
constexpr mjtNum kRkB[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
constexpr mjtNum kRkC[3] = {0.5, 0.5, 1.0};

void AddScaled(mjtNum* res, const mjtNum* vec, mjtNum scale, int n) {
  for (int i = 0; i < n; ++i) res[i] += vec[i] * scale;
}

struct HookedScope {
  explicit HookedScope(PluginSet* p) : plugins(p) { plugins->set_hooked(true); }
  ~HookedScope() { plugins->set_hooked(false); }
  HookedScope(const HookedScope&) = delete;
  HookedScope& operator=(const HookedScope&) = delete;
  PluginSet* plugins;
};

// The message of a model that did not load: finwing's own when one of its
// plugin instances refused its configuration, a hint to the plugin library
// when the model names a finwing plugin that is not registered (MuJoCo's
// message names the plugin in other errors too, e.g. an unknown key).
std::string LoadMessage(const std::string& label, const std::string& error) {
  std::string finwing = TakeLastInitError();
  if (!finwing.empty()) return finwing;
  const std::string marker = "plugin finwing.";
  const auto at = error.find(marker);
  if (at != std::string::npos) {
    const auto start = at + std::strlen("plugin ");
    const auto end = error.find_first_not_of(
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.",
        start);
    const std::string name = error.substr(start, end - start);
    if (FindPluginClass(name)) return label + ": " + error;
    return label + ": " + error + "\n'" + name +
           "' is not one of finwing's plugins (" + PluginClassNames() +
           "). The plugin library is " + PluginLibraryPath() + ".";
  }
  return label + ": " + error;
}

mjModel* LoadModel(const std::string& path, const mjVFS* vfs,
                   const std::string& label) {
  InstallMujocoHandlers();
  ScopedModelSource source(label);
  TakeLastInitError();
  char error[2048] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(path.c_str(), vfs, error, sizeof(error));
  } catch (const MujocoError& e) {
    throw ConfigError(LoadMessage(label, e.what()));
  }
  if (!m) throw ConfigError(LoadMessage(label, error));
  return m;
}

}  // namespace

std::string DofName(const mjModel* m, int dof) {
  const int joint = m->dof_jntid[dof];
  const char* name = m->names + m->name_jntadr[joint];
  if (name[0]) return name;
  return "dof " + std::to_string(dof);
}

std::unique_ptr<Simulation> Simulation::Load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw ConfigError(path + ": cannot read the file: no such file");
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError(path + ": cannot read the file: not a regular file");
  }
  return std::make_unique<Simulation>(LoadModel(path, nullptr, path), path);
}

std::unique_ptr<Simulation> Simulation::FromXml(const std::string& xml,
                                                const std::string& label,
                                                const std::string& base_dir) {
  InstallMujocoHandlers();
  if (xml.empty()) throw ConfigError(label + ": the model text is empty");
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* kName = "finwing_model.xml";
  if (mj_addBufferVFS(&vfs, kName, xml.data(), static_cast<int>(xml.size()))) {
    mj_deleteVFS(&vfs);
    throw ConfigError(label + ": cannot create the in-memory file");
  }
  // MuJoCo finds the text in the VFS by its base name and reads the files it
  // references from the directory of the name it was given.
  const std::string path = base_dir.empty() ? kName : base_dir + "/" + kName;
  mjModel* m = nullptr;
  try {
    m = LoadModel(path, &vfs, label);
  } catch (...) {
    mj_deleteVFS(&vfs);
    throw;
  }
  mj_deleteVFS(&vfs);
  return std::make_unique<Simulation>(m, label);
}

std::unique_ptr<Simulation> Simulation::FromModel(const mjModel* m,
                                                  const std::string& source) {
  InstallMujocoHandlers();
  return std::make_unique<Simulation>(mj_copyModel(nullptr, m), source);
}

Simulation::Simulation(mjModel* owned_model, const std::string& source)
    : m_(owned_model),
      source_(source),
      model_timestep_(owned_model->opt.timestep) {
  InstallMujocoHandlers();
  if (m_->opt.integrator != mjINT_EULER && m_->opt.integrator != mjINT_RK4) {
    mj_deleteModel(m_);
    throw ConfigError(source +
                      ": <option integrator=\"implicit\"> is not supported "
                      "by finwing's plugins; use Euler or RK4");
  }
  m_->opt.disableflags |= UnneededStages(m_);
  {
    ScopedModelSource scope(source);
    TakeLastInitError();
    try {
      d_ = mj_makeData(m_);
    } catch (const MujocoError& e) {
      mj_deleteModel(m_);
      const std::string finwing = TakeLastInitError();
      throw ConfigError(finwing.empty() ? source + ": " + e.what() : finwing);
    }
  }
  plugins_ = PluginSet::Of(m_, d_);
  for (int i = 0; i < m_->nplugin; ++i) {
    if (m_->plugin_statenum[i] > 0 && !FindPluginClass(m_->plugin[i])) {
      plugin_state_advances_ = true;
    }
  }
  if (!plugins_) {
    ScopedModelSource scope(source);
    no_plugins_ = PluginSet::Build(m_);
    plugins_ = no_plugins_.get();
  }
  const int n = static_cast<int>(m_->nq + m_->nv + m_->na);
  for (int i = 0; i < 4; ++i) {
    rk_x_[i].resize(n);
    rk_f_[i].resize(m_->nv + m_->na);
  }
  rk_dx_.resize(2 * m_->nv + m_->na);
}

Simulation::~Simulation() {
  if (d_) mj_deleteData(d_);
  no_plugins_.reset();
  if (m_) mj_deleteModel(m_);
}

Integrator Simulation::integrator() const {
  return m_->opt.integrator == mjINT_EULER ? Integrator::kEuler
                                           : Integrator::kRK4;
}

void Simulation::set_integrator(Integrator integrator) {
  m_->opt.integrator =
      integrator == Integrator::kEuler ? mjINT_EULER : mjINT_RK4;
}

void Simulation::set_stepper(Stepper stepper) {
  if (stepper == Stepper::kHooked && plugins_->solver().has_added_mass()) {
    // MuJoCo stores the mass matrix of "simple" bodies (inertial frame at
    // the joints, axis-aligned) as diagonal: no entry exists for the
    // coupling that added mass at an offset point brings.
    for (int b = 1; b < m_->nbody; ++b) {
      if (m_->body_simple[b] && m_->body_dofnum[b] > 1) {
        throw ConfigError(
            source_ + ": body '" +
            std::string(m_->names + m_->name_bodyadr[b]) +
            "' has its centre of mass and principal axes on its joints, so "
            "MuJoCo stores its mass matrix as diagonal and the hooked stepper "
            "cannot add the added mass's coupling; use the default stepper");
      }
    }
  }
  stepper_ = stepper;
}

void Simulation::Forward(bool sensors) {
  if (stepper_ == Stepper::kHooked) {
    HookedForward(sensors);
  } else {
    mj_forwardSkip(m_, d_, mjSTAGE_NONE, sensors ? 0 : 1);
  }
}

Eigen::MatrixXd Simulation::MassMatrix() {
  const auto nv = static_cast<Eigen::Index>(m_->nv);
  Eigen::MatrixXd full(nv, nv);
  mj_fullM(m_, d_, full.data());  // symmetric: row or column major alike
  // The hooked forward pass has put the added mass into MuJoCo's matrix.
  if (stepper_ == Stepper::kMuJoCo && plugins_->solver().has_added_mass()) {
    full += plugins_->solver().AddedMassMatrix(m_, d_);
  }
  return full;
}

void Simulation::HookedForward(bool sensors) {
  HookedScope scope(plugins_);
  const mjModel* m = m_;
  mjData* d = d_;
  // Position stage, with the added mass in the mass matrix before MuJoCo
  // factors it.
  mj_fwdPosition(m, d);
  AccelerationSolver& solver = plugins_->solver();
  if (solver.has_added_mass()) {
    const Eigen::MatrixXd& a = solver.AddedMassMatrix(m, d);
    for (int i = 0; i < m->nv; ++i) {
      const int adr = m->M_rowadr[i];
      for (int k = adr; k < adr + m->M_rownnz[i]; ++k) {
        d->M[k] += a(i, m->M_colind[k]);
      }
    }
    mj_factorM(m, d);
    if (d->nefc) mj_projectConstraint(m, d);
  }
  if (sensors) mj_sensorPos(m, d);
  if (mjENABLED(mjENBL_ENERGY)) mj_energyPos(m, d);
  // Velocity stage: the plugins' passive forces hold no -A a term.
  mj_fwdVelocity(m, d);
  if (sensors) mj_sensorVel(m, d);
  if (mjENABLED(mjENBL_ENERGY)) mj_energyVel(m, d);
  if (mjcb_control) mjcb_control(m, d);
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  if (sensors) mj_sensorAcc(m, d);
}

void Simulation::Step() {
  try {
    Forward(step_sensors_);
    CheckWarnings("forward");
    CheckFinite("forward");
    if (observer_) observer_();
    if (integrator() == Integrator::kEuler) {
      mj_Euler(m_, d_);
    } else if (locate_kinks_) {
      StepLocatingKinks();
    } else {
      StepRK4();
    }
  } catch (const MujocoError& e) {
    throw SimulationError(source() + ": t = " + std::to_string(d_->time) +
                              " s: MuJoCo error: " + e.what(),
                          d_->time);
  }
  CheckWarnings("step");
  CheckFinite("step");
}

void Simulation::StepRK4() {
  if (stepper_ == Stepper::kHooked) {
    StepHookedRK4();
  } else {
    mj_RungeKutta(m_, d_, 4);
  }
}

void Simulation::StepHookedRK4() {
  const mjModel* m = m_;
  mjData* d = d_;
  const int nq = m->nq, nv = m->nv, na = m->na;
  const mjtNum h = m->opt.timestep;
  const mjtNum t0 = d->time;
  auto store_state = [&](std::vector<mjtNum>& x) {
    std::memcpy(x.data(), d->qpos, sizeof(mjtNum) * nq);
    std::memcpy(x.data() + nq, d->qvel, sizeof(mjtNum) * nv);
    if (na) std::memcpy(x.data() + nq + nv, d->act, sizeof(mjtNum) * na);
  };
  auto load_state = [&](const std::vector<mjtNum>& x) {
    std::memcpy(d->qpos, x.data(), sizeof(mjtNum) * nq);
    std::memcpy(d->qvel, x.data() + nq, sizeof(mjtNum) * nv);
    if (na) std::memcpy(d->act, x.data() + nq + nv, sizeof(mjtNum) * na);
  };
  auto store_rate = [&](std::vector<mjtNum>& f) {
    std::memcpy(f.data(), d->qacc, sizeof(mjtNum) * nv);
    if (na) std::memcpy(f.data() + nv, d->act_dot, sizeof(mjtNum) * na);
  };
  store_state(rk_x_[0]);
  store_rate(rk_f_[0]);
  mjtNum* dx = rk_dx_.data();
  for (int i = 1; i < 4; ++i) {
    std::fill(rk_dx_.begin(), rk_dx_.end(), 0.0);
    for (int j = 0; j < i; ++j) {
      AddScaled(dx, rk_x_[j].data() + nq, kRkA[i - 1][j], nv);
      AddScaled(dx + nv, rk_f_[j].data(), kRkA[i - 1][j], nv + na);
    }
    rk_x_[i] = rk_x_[0];
    mj_integratePos(m, rk_x_[i].data(), dx, h);
    AddScaled(rk_x_[i].data() + nq, dx + nv, h, nv + na);
    load_state(rk_x_[i]);
    d->time = t0 + kRkC[i - 1] * h;
    HookedForward(false);
    store_rate(rk_f_[i]);
  }
  std::fill(rk_dx_.begin(), rk_dx_.end(), 0.0);
  for (int j = 0; j < 4; ++j) {
    AddScaled(dx, rk_x_[j].data() + nq, kRkB[j], nv);
    AddScaled(dx + nv, rk_f_[j].data(), kRkB[j], nv + na);
  }
  d->time = t0;
  load_state(rk_x_[0]);
  // Advance as MuJoCo's mj_advance: activations (clamped), velocities,
  // positions with the averaged velocity, time.
  if (na) {
    AddScaled(d->act, dx + 2 * nv, h, na);
    for (int i = 0; i < na; ++i) {
      const int u = static_cast<int>(i + m->nu - na);
      if (m->actuator_actlimited[u]) {
        const mjtNum* range = m->actuator_actrange + 2 * u;
        d->act[i] = mju_clip(d->act[i], range[0], range[1]);
      }
    }
  }
  AddScaled(d->qvel, dx + nv, h, nv);
  mj_integratePos(m, d->qpos, dx, h);
  d->time = t0 + h;
}

namespace {

// NaN, infinite or beyond 1e12 in magnitude.
bool Bad(mjtNum v) { return !(std::fabs(v) <= 1e12); }

// Whether any of v is Bad: one pass without branches, for the common case
// where none is.
bool AnyBad(const mjtNum* v, int n) {
  bool bad = false;
  for (int i = 0; i < n; ++i) bad |= Bad(v[i]);
  return bad;
}

}  // namespace

void Simulation::CheckFinite(const char* stage) const {
  if (!AnyBad(d_->actuator_force, m_->nu) && !AnyBad(d_->qpos, m_->nq) &&
      !AnyBad(d_->qvel, m_->nv) && !AnyBad(d_->qacc, m_->nv)) {
    return;
  }
  // A servo's force first: it is where a gait that cannot be followed shows.
  for (int a = 0; a < m_->nu; ++a) {
    if (!Bad(d_->actuator_force[a])) continue;
    std::ostringstream os;
    os << source() << ": t = " << d_->time << " s (" << stage
       << "): the force of actuator '" << m_->names + m_->name_actuatoradr[a]
       << "' is not finite or exceeds 1e12. Likely cause: "
       << (m_->actuator_plugin[a] >= 0
               ? "the gait servo cannot follow its gait at this rate and "
                 "amplitude with the time step "
               : "a control signal out of range, or the time step ")
       << m_->opt.timestep << " s; lower them.";
    throw SimulationError(os.str(), d_->time);
  }
  // In the order a bad value spreads: position -> velocity -> acceleration,
  // so that the message names where it started.
  const char* what = nullptr;
  int index = -1;
  for (int i = 0; i < m_->nq && !what; ++i) {
    if (Bad(d_->qpos[i])) what = "position", index = -1 - i;
  }
  for (int i = 0; i < m_->nv && !what; ++i) {
    if (Bad(d_->qvel[i])) what = "velocity", index = i;
  }
  for (int i = 0; i < m_->nv && !what; ++i) {
    if (Bad(d_->qacc[i])) what = "acceleration", index = i;
  }
  if (!what) return;
  std::ostringstream os;
  os << source() << ": t = " << d_->time << " s (" << stage << "): the " << what
     << " of "
     << (index >= 0 ? DescribeDof(m_, index) : DescribeQpos(m_, -1 - index));
  os << " is not finite or exceeds 1e12. Likely cause: the time step "
     << m_->opt.timestep << " s is too large for the fastest motion ";
  if (plugins_->solver().has_added_mass()) {
    os << "(added mass makes light links stiff)";
  } else {
    os << "(a large force or gait rate)";
  }
  os << "; reduce <option timestep> or the gait rate.";
  throw SimulationError(os.str(), d_->time);
}

void Simulation::CheckWarnings(const char* stage) {
  for (int i = 0; i < mjNWARNING; ++i) {
    const mjWarningStat& w = d_->warning[i];
    if (w.number == warnings_seen_[i]) continue;
    warnings_seen_[i] = w.number;
    std::ostringstream os;
    os << source() << ": t = " << d_->time << " s (" << stage
       << "): MuJoCo warning: " << DescribeWarning(m_, i, w.lastinfo)
       << " (time step " << m_->opt.timestep << " s).";
    throw SimulationError(os.str(), d_->time);
  }
}

void Simulation::Reset() {
  // mj_resetData puts finwing's plugin_state (the live gait, the medium's
  // velocity) back to the model's; a run keeps what its settings set.
  std::vector<mjtNum> settings(d_->plugin_state,
                               d_->plugin_state + m_->npluginstate);
  mj_resetData(m_, d_);
  for (int i = 0; i < m_->nplugin; ++i) {
    if (!FindPluginClass(m_->plugin[i])) continue;
    const int adr = m_->plugin_stateadr[i];
    std::copy_n(settings.begin() + adr, m_->plugin_statenum[i],
                d_->plugin_state + adr);
  }
  std::fill(std::begin(warnings_seen_), std::end(warnings_seen_), 0);
}

const std::vector<std::pair<std::string, Integrator>>& IntegratorNames() {
  static const std::vector<std::pair<std::string, Integrator>> names = {
      {"RK4", Integrator::kRK4}, {"Euler", Integrator::kEuler}};
  return names;
}

Integrator ParseIntegrator(const std::string& name, const std::string& where) {
  for (const auto& [text, integrator] : IntegratorNames()) {
    if (text == name) return integrator;
  }
  throw ConfigError(where + ": expected one of {RK4, Euler}, got '" + name +
                    "'");
}

}  // namespace finwing
