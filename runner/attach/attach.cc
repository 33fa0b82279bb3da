#include "runner/attach/attach.h"

#include <memory>

#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "plugins/host/simulation.h"
#include "runner/attach/model_measure.h"
#include "runner/attach/spec_edit.h"

namespace finwing::attach {
namespace {

using Config = std::map<std::string, std::string>;

struct SpecDeleter {
  void operator()(mjSpec* s) const { mj_deleteSpec(s); }
};
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using SpecPtr = std::unique_ptr<mjSpec, SpecDeleter>;

SpecPtr Parse(const std::string& path) {
  char error[1024] = "";
  SpecPtr s(mj_parseXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!s) throw ConfigError(path + ": " + error);
  for (mjsElement* e = mjs_firstElement(s.get(), mjOBJ_PLUGIN); e;
       e = mjs_nextElement(s.get(), e)) {
    const std::string plugin = mjs_getString(mjs_asPlugin(e)->plugin_name);
    if (plugin.rfind("finwing.", 0) == 0) {
      throw ConfigError(path + ": the model has finwing's plugins already (" +
                        plugin + "); attach adds them to a model without");
    }
  }
  return s;
}

std::unique_ptr<mjModel, ModelDeleter> Compile(mjSpec* s,
                                               const std::string& where) {
  std::unique_ptr<mjModel, ModelDeleter> m(mj_compile(s, nullptr));
  if (!m) throw ConfigError(where + ": " + mjs_getError(s));
  return m;
}

std::string Join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

void AddMedium(mjSpec* s, const AttachSpec& spec,
               std::vector<PluginInstance>* instances) {
  Config medium = {{"density", FormatNumber(spec.density)},
                   {"velocity", FormatNumber(spec.velocity.x()) + "," +
                                    FormatNumber(spec.velocity.y()) + "," +
                                    FormatNumber(spec.velocity.z())}};
  if (spec.viscosity) medium["viscosity"] = FormatNumber(*spec.viscosity);
  if (spec.keep_mujoco_fluid) medium["allow_mujoco_fluid"] = "true";
  instances->push_back({"finwing.medium", "medium", std::move(medium)});
  if (!spec.keep_mujoco_fluid) {
    s->option.density = 0;
    s->option.viscosity = 0;
  }
}

void AddFoils(const AttachSpec& spec, std::vector<AttachedFoil>& foils,
              std::vector<PluginInstance>* instances) {
  std::vector<std::string> names;
  for (AttachedFoil& f : foils) {
    f.site = f.body + "_foil_qc";
    f.instance = f.body + "_foil";
    const FoilSpec* own = &spec.foil_defaults;
    for (const FoilSpec& listed : spec.foils) {
      if (listed.body == f.body) own = &listed;
    }
    const auto over = spec.foil_overrides.find(f.body);
    if (over != spec.foil_overrides.end()) own = &over->second;
    Config config(own->coefficients.begin(), own->coefficients.end());
    config["site"] = f.site;
    config["chord"] = FormatNumber(f.frame.chord);
    config["span"] = FormatNumber(f.frame.span);
    instances->push_back({"finwing.foil", f.instance, std::move(config)});
    names.push_back(f.instance);
  }
  if (spec.downwash && !names.empty()) {
    Config config(spec.downwash_keys.begin(), spec.downwash_keys.end());
    config["foils"] = Join(names);
    instances->push_back({"finwing.downwash", "downwash", std::move(config)});
  }
  if (spec.added_mass && !names.empty()) {
    Config config = {{"foils", Join(names)}};
    if (!spec.added_mass_form.empty()) config["form"] = spec.added_mass_form;
    instances->push_back(
        {"finwing.added_mass", "added_mass", std::move(config)});
  }
  // After the downwash and the added mass, as in the generated models.
  for (AttachedFoil& f : foils) {
    if (!spec.foil_sensors) break;
    f.sensor = f.instance + "_forces";
    instances->push_back(
        {"finwing.foil_sensor", f.sensor, {{"foil", f.instance}}});
  }
}

void AddBuoyancy(std::vector<AttachedBuoyancy>& buoyancy,
                 std::vector<PluginInstance>* instances) {
  for (AttachedBuoyancy& b : buoyancy) {
    b.instance = b.body + "_buoyancy";
    instances->push_back(
        {"finwing.buoyancy",
         b.instance,
         {{"body", b.body},
          {"volume", FormatNumber(b.volume)},
          {"cob", FormatNumber(b.cob_B.x()) + "," + FormatNumber(b.cob_B.y()) +
                      "," + FormatNumber(b.cob_B.z())}}});
  }
}

std::string SaveXml(mjSpec* s, const std::string& where) {
  char error[1024] = "";
  std::string xml(1 << 16, '\0');
  int need = mj_saveXMLString(s, xml.data(), xml.size(), error, sizeof(error));
  if (need > 0) {
    xml.assign(need + 1, '\0');
    need = mj_saveXMLString(s, xml.data(), xml.size(), error, sizeof(error));
  }
  if (need != 0) throw ConfigError(where + ": cannot write the MJCF: " + error);
  xml.resize(xml.find('\0'));
  return xml;
}

}  // namespace

AttachResult Attach(const std::string& model_path, const AttachSpec& spec) {
  SpecPtr s = Parse(model_path);
  AttachResult result;
  result.mujoco_density = s->option.density;
  result.mujoco_viscosity = s->option.viscosity;
  {
    // Measure on the model as it is, at qpos0.
    auto m = Compile(s.get(), model_path);
    std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
    mj_kinematics(m.get(), d.get());
    result.foils = MeasureFoils(m.get(), d.get(), spec, model_path);
    result.buoyancy = MeasureBuoyancy(m.get(), spec, model_path);
  }
  std::vector<PluginInstance> instances;
  AddMedium(s.get(), spec, &instances);
  AddFoils(spec, result.foils, &instances);
  if (spec.gait) {
    result.removed_actuators =
        PrepareGaitServo(s.get(), *spec.gait, model_path, &instances);
  }
  AddBuoyancy(result.buoyancy, &instances);
  AbsoluteAssetDirs(s.get(), model_path);
  const std::string where = model_path + " with " + spec.label;
  Compile(s.get(), where);
  result.xml = AddPlugins(
      SaveXml(s.get(), where), instances, result.foils,
      spec.gait ? spec.gait->joints : std::vector<std::string>{}, where);
  // finwing's own checks of every instance (ranges, gait keys, links).
  Simulation::FromXml(result.xml, where);
  return result;
}

void PrintReport(const AttachResult& r, std::ostream& os) {
  if (r.mujoco_density > 0 || r.mujoco_viscosity > 0) {
    os << "MuJoCo's fluid model: density " << FormatNumber(r.mujoco_density)
       << " kg/m^3, viscosity " << FormatNumber(r.mujoco_viscosity)
       << " Pa s in the input\n";
  }
  for (const AttachedFoil& f : r.foils) {
    const Eigen::Vector3d& p = f.frame.p_BQ;
    const Eigen::Vector3d b1 = f.frame.R_BF.col(0), e3 = f.frame.R_BF.col(2);
    os << "foil " << f.instance << ": body " << f.body << ", geom " << f.geom
       << ", chord " << FormatNumber(f.frame.chord) << " m, span "
       << FormatNumber(f.frame.span) << " m, quarter chord (" << p.x() << ", "
       << p.y() << ", " << p.z() << ") m, b1 (" << b1.x() << ", " << b1.y()
       << ", " << b1.z() << "), e3 (" << e3.x() << ", " << e3.y() << ", "
       << e3.z() << ")";
    if (!f.sensor.empty()) os << ", sensor " << f.sensor;
    os << "\n";
  }
  for (const AttachedBuoyancy& b : r.buoyancy) {
    os << "buoyancy " << b.instance << ": volume " << FormatNumber(b.volume)
       << " m^3, centre (" << b.cob_B.x() << ", " << b.cob_B.y() << ", "
       << b.cob_B.z() << ") m\n";
  }
  for (const std::string& a : r.removed_actuators) {
    os << "removed actuator " << a << " (the gait servo drives its joint)\n";
  }
}

}  // namespace finwing::attach
