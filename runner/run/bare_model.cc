#include "runner/run/bare_model.h"

#include <algorithm>
#include <map>
#include <vector>

#include "plugins/config/config.h"
#include "plugins/host/mujoco_errors.h"

namespace finwing::run {
namespace {

// Owns the in-memory file and the spec for the length of one compilation.
struct Compilation {
  mjVFS vfs{};
  mjSpec* spec = nullptr;
  Compilation() { mj_defaultVFS(&vfs); }
  ~Compilation() {
    if (spec) mj_deleteSpec(spec);
    mj_deleteVFS(&vfs);
  }
  Compilation(const Compilation&) = delete;
  Compilation& operator=(const Compilation&) = delete;
};

std::string Text(const mjString* s) { return s ? mjs_getString(s) : ""; }

}  // namespace

mjModel* CompileWithoutPlugins(const std::string& xml, const std::string& label,
                               const std::string& base_dir,
                               const std::vector<std::string>& plugins) {
  InstallMujocoHandlers();
  if (xml.empty()) throw ConfigError(label + ": the model text is empty");
  Compilation c;
  const char* kName = "finwing_bare_model.xml";
  if (mj_addBufferVFS(&c.vfs, kName, xml.data(),
                      static_cast<int>(xml.size()))) {
    throw ConfigError(label + ": cannot create the in-memory file");
  }
  const std::string path = base_dir.empty() ? kName : base_dir + "/" + kName;
  char error[2048] = "";
  try {
    c.spec = mj_parseXML(path.c_str(), &c.vfs, error, sizeof(error));
  } catch (const MujocoError& e) {
    throw ConfigError(label + ": " + e.what());
  }
  if (!c.spec) throw ConfigError(label + ": " + error);
  mjSpec* s = c.spec;
  // Which plugin each instance belongs to; whether a reference goes.
  std::map<std::string, std::string> plugin_of;
  std::vector<mjsElement*> instances;
  for (mjsElement* e = mjs_firstElement(s, mjOBJ_PLUGIN); e;
       e = mjs_nextElement(s, e)) {
    const mjsPlugin* p = mjs_asPlugin(e);
    plugin_of[Text(p->name)] = Text(p->plugin_name);
    if (plugins.empty() ||
        std::count(plugins.begin(), plugins.end(), Text(p->plugin_name))) {
      instances.push_back(e);
    }
  }
  auto removed = [&](const mjsPlugin& ref) {
    if (!ref.active) return false;
    std::string name = Text(ref.plugin_name);
    if (name.empty()) name = plugin_of[Text(ref.name)];
    return plugins.empty() ||
           std::count(plugins.begin(), plugins.end(), name) > 0;
  };
  for (mjsElement* e = mjs_firstElement(s, mjOBJ_ACTUATOR); e;
       e = mjs_nextElement(s, e)) {
    mjsActuator* a = mjs_asActuator(e);
    if (!removed(a->plugin)) continue;
    a->plugin.active = 0;
    const char* problem = mjs_setToMotor(a);
    if (problem && problem[0]) {
      throw ConfigError(label + ": a plugin actuator as a motor: " + problem);
    }
  }
  for (mjsElement* e = mjs_firstElement(s, mjOBJ_BODY); e;
       e = mjs_nextElement(s, e)) {
    mjsBody* b = mjs_asBody(e);
    if (removed(b->plugin)) b->plugin.active = 0;
  }
  // A plugin sensor of a removed plugin (finwing.foil_sensor) becomes a
  // clock, the cheapest sensor: deleting it from the spec crashes MuJoCo's
  // compiler, and a bare step then reads one number instead.
  for (mjsElement* e = mjs_firstElement(s, mjOBJ_SENSOR); e;
       e = mjs_nextElement(s, e)) {
    mjsSensor* sensor = mjs_asSensor(e);
    if (!removed(sensor->plugin)) continue;
    sensor->plugin.active = 0;
    sensor->type = mjSENS_CLOCK;
    sensor->objtype = mjOBJ_UNKNOWN;
    sensor->dim = 1;
  }
  for (mjsElement* e : instances) {
    if (mjs_delete(s, e) != 0) {
      throw ConfigError(
          label + ": cannot remove a plugin instance: " + mjs_getError(s));
    }
  }
  mjModel* m = nullptr;
  try {
    m = mj_compile(s, &c.vfs);
  } catch (const MujocoError& e) {
    throw ConfigError(label + ": " + e.what());
  }
  if (!m) throw ConfigError(label + ": " + mjs_getError(s));
  return m;
}

}  // namespace finwing::run
