#include "runner/attach/spec_edit.h"

#include <tinyxml2.h>

#include <filesystem>
#include <initializer_list>

#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::attach {
namespace {

namespace fs = std::filesystem;

std::string PhaseList(const GaitSpec& gait) {
  std::string text;
  for (size_t i = 0; i < gait.joints.size(); ++i) {
    text +=
        (i ? "," : "") + FormatNumber(-static_cast<double>(i) * *gait.wave_deg);
  }
  return text;
}

// Removes the actuators that drive `joint` directly; returns their names.
std::vector<std::string> RemoveActuators(mjSpec* s, const std::string& joint,
                                         bool replace,
                                         const std::string& model_path) {
  std::vector<mjsElement*> doomed;
  std::vector<std::string> names;
  for (mjsElement* e = mjs_firstElement(s, mjOBJ_ACTUATOR); e;
       e = mjs_nextElement(s, e)) {
    const mjsActuator* a = mjs_asActuator(e);
    if (a->trntype != mjTRN_JOINT || mjs_getString(a->target) != joint) {
      continue;
    }
    const std::string name = mjs_getString(mjs_getName(e));
    if (!replace) {
      throw ConfigError(model_path + ": joint '" + joint +
                        "' has an actuator '" + name +
                        "'; the gait servo drives it alone ([gait] actuators "
                        "= \"replace\" removes it)");
    }
    doomed.push_back(e);
    names.push_back(name.empty() ? "(unnamed, on " + joint + ")" : name);
  }
  for (mjsElement* e : doomed) mjs_delete(s, e);
  return names;
}

// <extension> after <compiler> and <option>, where finwing's models have it.
tinyxml2::XMLElement* NewExtension(tinyxml2::XMLDocument& doc) {
  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* ext = doc.NewElement("extension");
  tinyxml2::XMLElement* after = nullptr;
  for (const char* name : {"compiler", "option", "size"}) {
    if (auto* e = root->FirstChildElement(name)) after = e;
  }
  if (after) return root->InsertAfterChild(after, ext)->ToElement();
  return root->InsertFirstChild(ext)->ToElement();
}

void AddServoActuators(tinyxml2::XMLDocument& doc,
                       const std::vector<std::string>& joints) {
  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* actuators = root->FirstChildElement("actuator");
  if (!actuators && !joints.empty()) {
    actuators = root->InsertNewChildElement("actuator");
  }
  for (const std::string& joint : joints) {
    tinyxml2::XMLElement* a = actuators->InsertNewChildElement("plugin");
    a->SetAttribute("name", ("gait_" + joint).c_str());
    a->SetAttribute("joint", joint.c_str());
    a->SetAttribute("plugin", "finwing.gait_servo");
    a->SetAttribute("instance", "gait");
    // The model's default actuator class may scale or limit: undo that.
    a->SetAttribute("gear", "1");
    a->SetAttribute("ctrllimited", "false");
    a->SetAttribute("forcelimited", "false");
  }
}

// "x y z" in FormatNumber's shortest text: MuJoCo's own writer keeps six
// significant digits, too few for a measured site.
std::string Numbers(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : " ") + FormatNumber(v);
  return text;
}

// The <body name="`name`"> anywhere below `parent` (in frames too).
tinyxml2::XMLElement* FindBody(tinyxml2::XMLElement* parent,
                               const std::string& name) {
  for (tinyxml2::XMLElement* e = parent->FirstChildElement(); e;
       e = e->NextSiblingElement()) {
    const char* own = e->Attribute("name");
    if (std::string(e->Name()) == "body" && own && name == own) return e;
    if (tinyxml2::XMLElement* found = FindBody(e, name)) return found;
  }
  return nullptr;
}

void AddFoilSites(tinyxml2::XMLDocument& doc,
                  const std::vector<AttachedFoil>& foils,
                  const std::string& where) {
  tinyxml2::XMLElement* world =
      doc.RootElement()->FirstChildElement("worldbody");
  for (const AttachedFoil& f : foils) {
    tinyxml2::XMLElement* body = world ? FindBody(world, f.body) : nullptr;
    if (!body) {
      throw ConfigError(where + ": MuJoCo wrote no <body name=\"" + f.body +
                        "\">");
    }
    const Eigen::Vector3d& p = f.frame.p_BQ;
    const Eigen::Vector3d b1 = Tidy(f.frame.R_BF.col(0));
    const Eigen::Vector3d b2 = Tidy(f.frame.R_BF.col(1));
    tinyxml2::XMLElement* site = body->InsertNewChildElement("site");
    site->SetAttribute("name", f.site.c_str());
    site->SetAttribute("pos", Numbers({p.x(), p.y(), p.z()}).c_str());
    site->SetAttribute(
        "xyaxes",
        Numbers({b1.x(), b1.y(), b1.z(), b2.x(), b2.y(), b2.z()}).c_str());
    site->SetAttribute("group", 5);  // out of the way of the model's groups
  }
}

// One plugin sensor per foil with a finwing.foil_sensor, in the model's
// <sensor> (a new one after the actuators when it has none).
void AddFoilSensors(tinyxml2::XMLDocument& doc,
                    const std::vector<AttachedFoil>& foils) {
  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* sensors = root->FirstChildElement("sensor");
  for (const AttachedFoil& f : foils) {
    if (f.sensor.empty()) continue;
    if (!sensors) sensors = root->InsertNewChildElement("sensor");
    tinyxml2::XMLElement* s = sensors->InsertNewChildElement("plugin");
    s->SetAttribute("name", f.sensor.c_str());
    s->SetAttribute("plugin", "finwing.foil_sensor");
    s->SetAttribute("instance", f.sensor.c_str());
  }
}

}  // namespace

std::string AddPlugins(const std::string& xml,
                       const std::vector<PluginInstance>& instances,
                       const std::vector<AttachedFoil>& foils,
                       const std::vector<std::string>& servo_joints,
                       const std::string& where) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ConfigError(
        where + ": MuJoCo wrote MJCF that does not parse: " + doc.ErrorStr());
  }
  tinyxml2::XMLElement* ext = NewExtension(doc);
  std::map<std::string, tinyxml2::XMLElement*> plugins;
  for (const PluginInstance& instance : instances) {
    tinyxml2::XMLElement*& plugin = plugins[instance.plugin];
    if (!plugin) {
      plugin = ext->InsertNewChildElement("plugin");
      plugin->SetAttribute("plugin", instance.plugin.c_str());
    }
    tinyxml2::XMLElement* i = plugin->InsertNewChildElement("instance");
    i->SetAttribute("name", instance.name.c_str());
    for (const auto& [key, value] : instance.config) {
      tinyxml2::XMLElement* c = i->InsertNewChildElement("config");
      c->SetAttribute("key", key.c_str());
      c->SetAttribute("value", value.c_str());
    }
  }
  tinyxml2::XMLComment* note = doc.NewComment(
      " This model uses finwing's engine plugins (finwing.*), which live "
      "in finwing's plugin library libfinwing.so: load it first (C: "
      "mj_loadPluginLibrary, Python: mujoco.mj_loadPluginLibrary). The "
      "finwing option plugin-library prints its absolute path. ");
  if (tinyxml2::XMLNode* before = ext->PreviousSibling()) {
    doc.RootElement()->InsertAfterChild(before, note);
  } else {
    doc.RootElement()->InsertFirstChild(note);
  }
  AddFoilSites(doc, foils, where);
  AddServoActuators(doc, servo_joints);
  AddFoilSensors(doc, foils);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::vector<std::string> PrepareGaitServo(
    mjSpec* s, const GaitSpec& gait, const std::string& model_path,
    std::vector<PluginInstance>* instances) {
  PluginInstance servo{"finwing.gait_servo", "gait", gait.keys};
  servo.config["mapping"] = "joint";
  if (gait.wave_deg) servo.config["phase_deg"] = PhaseList(gait);
  instances->push_back(servo);
  std::vector<std::string> removed;
  for (const std::string& joint : gait.joints) {
    if (!mjs_findElement(s, mjOBJ_JOINT, joint.c_str())) {
      throw ConfigError(model_path + ": key 'gait.joints': no <joint name=\"" +
                        joint + "\">");
    }
    for (const std::string& name :
         RemoveActuators(s, joint, gait.replace_actuators, model_path)) {
      removed.push_back(name);
    }
  }
  return removed;
}

void AbsoluteAssetDirs(mjSpec* s, const std::string& model_path) {
  const fs::path base = fs::absolute(model_path).parent_path();
  for (mjString* dir : {s->compiler.meshdir, s->compiler.texturedir}) {
    const fs::path given = mjs_getString(dir);
    const fs::path full = given.is_absolute() ? given : base / given;
    mjs_setString(dir, full.lexically_normal().string().c_str());
  }
}

}  // namespace finwing::attach
