#include "runner/attach/attach_spec.h"

#include <cmath>
#include <set>
#include <sstream>

#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::attach {
namespace {

// Reads the keys of one table, each once, with its unit and range; names
// the label, the line and the key in messages.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string label, std::string section)
      : t_(t), label_(std::move(label)), section_(std::move(section)) {}

  std::string Where(const std::string& key) const {
    std::ostringstream os;
    os << label_;
    const toml::node* node = t_.get(key);
    if (node && node->source().begin.line > 0) {
      os << ":" << node->source().begin.line;
    }
    os << ": key '" << section_ << key << "'";
    return os.str();
  }
  bool Has(const std::string& key) const { return t_.contains(key); }

  std::optional<double> Number(const std::string& key, const Range& range,
                               const std::string& unit) const {
    const toml::node* node = t_.get(key);
    if (!node) return std::nullopt;
    std::optional<double> v;
    if (auto f = node->as_floating_point()) v = f->get();
    if (auto i = node->as_integer()) v = static_cast<double>(i->get());
    if (!v || !std::isfinite(*v) || !range.Contains(*v)) {
      throw ConfigError(Where(key) + ": expected a number in " +
                        range.ToString() + " " + unit +
                        (v ? ", got " + FormatNumber(*v) : ""));
    }
    return v;
  }
  std::optional<std::string> String(const std::string& key) const {
    const toml::node* node = t_.get(key);
    if (!node) return std::nullopt;
    if (!node->is_string()) throw ConfigError(Where(key) + ": expected text");
    return node->as_string()->get();
  }
  std::optional<bool> Bool(const std::string& key) const {
    const toml::node* node = t_.get(key);
    if (!node) return std::nullopt;
    if (!node->is_boolean()) {
      throw ConfigError(Where(key) + ": expected true or false");
    }
    return node->as_boolean()->get();
  }
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::set<std::string>& choices) const {
    std::string v = String(key).value_or(fallback);
    if (!choices.count(v)) {
      throw ConfigError(Where(key) + ": expected one of " + Join(choices) +
                        ", got '" + v + "'");
    }
    return v;
  }
  // A list of names, or "all" (returned as nullopt).
  std::optional<std::vector<std::string>> NamesOrAll(
      const std::string& key) const {
    const toml::node* node = t_.get(key);
    if (node && node->is_string() && node->as_string()->get() == "all") {
      return std::nullopt;
    }
    const toml::array* a = node ? node->as_array() : nullptr;
    std::vector<std::string> names;
    for (size_t i = 0; a && i < a->size(); ++i) {
      if (!(*a)[i].is_string()) a = nullptr;
      if (a) names.push_back((*a)[i].as_string()->get());
    }
    if (!a) throw ConfigError(Where(key) + ": expected \"all\" or names");
    return names;
  }
  std::vector<double> Numbers(const std::string& key, const Range& range,
                              const std::string& unit) const {
    const toml::node* node = t_.get(key);
    if (node && !node->is_array()) return {*Number(key, range, unit)};
    std::vector<double> out;
    const toml::array* a = node ? node->as_array() : nullptr;
    for (size_t i = 0; a && i < a->size(); ++i) {
      std::optional<double> v;
      if (auto f = (*a)[i].as_floating_point()) v = f->get();
      if (auto n = (*a)[i].as_integer()) v = static_cast<double>(n->get());
      if (!v || !std::isfinite(*v) || !range.Contains(*v)) {
        throw ConfigError(Where(key) + ": expected numbers in " +
                          range.ToString() + " " + unit);
      }
      out.push_back(*v);
    }
    if (out.empty()) {
      throw ConfigError(Where(key) + ": expected a number or numbers in " +
                        range.ToString() + " " + unit);
    }
    return out;
  }
  std::optional<Eigen::Vector3d> Vector(const std::string& key,
                                        bool nonzero) const {
    if (!Has(key)) return std::nullopt;
    const std::vector<double> v = Numbers(key, Range::Any(), "m");
    const Eigen::Vector3d x = v.size() == 3 ? Eigen::Vector3d(v[0], v[1], v[2])
                                            : Eigen::Vector3d::Zero();
    if (v.size() != 3 || (nonzero && x.norm() == 0)) {
      throw ConfigError(Where(key) + ": expected [x, y, z]" +
                        (nonzero ? ", not all zero" : ""));
    }
    return x;
  }
  void CheckKeys(const std::set<std::string>& allowed,
                 bool allow_tables) const {
    for (const auto& [k, node] : t_) {
      const std::string key(k.str());
      if (allowed.count(key) || (allow_tables && node.is_table())) continue;
      throw ConfigError(Where(key) + ": unknown key; expected one of " +
                        Join(allowed));
    }
  }
  const toml::table* Table(const std::string& key) const {
    const toml::node* node = t_.get(key);
    if (node && !node->is_table()) {
      throw ConfigError(Where(key) + ": expected a table [" + section_ + key +
                        "]");
    }
    return node ? node->as_table() : nullptr;
  }
  TableReader Sub(const toml::table& t, const std::string& key) const {
    return TableReader(t, label_, section_ + key + ".");
  }
  const toml::table& table() const { return t_; }

  static std::string Join(const std::set<std::string>& keys) {
    std::string s;
    for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
    return s;
  }

 private:
  const toml::table& t_;
  std::string label_;
  std::string section_;
};

const std::set<std::string> kFoilKeys = {
    "geom", "chord", "span", "chord_axis", "span_axis", "law",
    "cl",   "cd",    "cd0",  "cd_linear",  "bd"};

// Reads the keys of kFoilKeys over `base` (the [foils] defaults).
FoilSpec ReadFoil(const TableReader& r, FoilSpec base) {
  if (auto g = r.String("geom")) base.geom = *g;
  if (auto v = r.Number("chord", Range::Positive(), "m")) base.chord = v;
  if (auto v = r.Number("span", Range::Positive(), "m")) base.span = v;
  if (auto v = r.Vector("chord_axis", true)) base.chord_axis_B = v;
  if (auto v = r.Vector("span_axis", true)) base.span_axis_B = v;
  if (r.Has("law")) {
    base.coefficients["law"] =
        r.Choice("law", "allen", {"allen", "flat_plate", "dickinson"});
  }
  for (const char* key : {"cl", "cd", "cd0"}) {
    if (auto v = r.Number(key, Range::Closed(0, 100), "")) {
      base.coefficients[key] = FormatNumber(*v);
    }
  }
  if (auto v = r.Number("cd_linear", Range::NonNegative(), "m/s")) {
    base.coefficients["cd_linear"] = FormatNumber(*v);
  }
  if (auto v = r.Number("bd", Range::NonNegative(), "N m s/rad")) {
    base.coefficients["bd"] = FormatNumber(*v);
  }
  return base;
}

void ReadMedium(const TableReader& root, AttachSpec& spec) {
  const toml::table* t = root.Table("medium");
  if (!t) return;
  const TableReader r = root.Sub(*t, "medium");
  r.CheckKeys({"preset", "density", "velocity", "viscosity", "mujoco_fluid"},
              false);
  if (r.Has("preset"))
    SetMedium(spec, r.Choice("preset", "", {"water", "air"}));
  if (auto v = r.Number("density", Range::Positive(), "kg/m^3")) {
    spec.density = *v;
  }
  if (auto v = r.Vector("velocity", false)) spec.velocity = *v;
  if (auto v = r.Number("viscosity", Range::Positive(), "m^2/s")) {
    spec.viscosity = v;
  }
  spec.keep_mujoco_fluid =
      r.Choice("mujoco_fluid", "off", {"off", "keep"}) == "keep";
}

void ReadFoils(const TableReader& root, AttachSpec& spec) {
  const toml::table* t = root.Table("foils");
  if (!t) return;
  const TableReader r = root.Sub(*t, "foils");
  std::set<std::string> keys = kFoilKeys;
  keys.insert({"bodies", "sensors"});
  r.CheckKeys(keys, true);
  spec.foil_defaults = ReadFoil(r, FoilSpec{});
  spec.foil_sensors = r.Bool("sensors").value_or(true);
  const auto bodies = r.NamesOrAll("bodies");
  spec.all_foils = !bodies;
  for (const std::string& body : bodies.value_or(std::vector<std::string>{})) {
    FoilSpec foil = spec.foil_defaults;
    foil.body = body;
    spec.foils.push_back(foil);
  }
  for (const auto& [k, node] : *t) {
    if (!node.is_table()) continue;
    const std::string body(k.str());
    const TableReader b = r.Sub(*node.as_table(), body);
    b.CheckKeys(kFoilKeys, false);
    FoilSpec foil = ReadFoil(b, spec.foil_defaults);
    foil.body = body;
    bool listed = spec.all_foils;
    for (FoilSpec& f : spec.foils) {
      if (f.body != body) continue;
      f = foil;
      listed = true;
    }
    if (!listed) {
      throw ConfigError(r.Where(body) + ": body '" + body +
                        "' is not in [foils] bodies");
    }
    spec.foil_overrides[body] = foil;
  }
}

void ReadGait(const TableReader& root, AttachSpec& spec) {
  const toml::table* t = root.Table("gait");
  if (!t) return;
  const TableReader r = root.Sub(*t, "gait");
  r.CheckKeys({"joints", "actuators", "shape", "omega_hz", "amp_deg",
               "phase_deg", "wave_deg", "mean_deg"},
              false);
  GaitSpec gait;
  const auto joints = r.NamesOrAll("joints");
  if (!joints || joints->empty()) {
    throw ConfigError(r.Where("joints") + ": expected joint names");
  }
  gait.joints = *joints;
  gait.replace_actuators =
      r.Choice("actuators", "replace", {"replace", "refuse"}) == "replace";
  if (r.Has("shape")) gait.keys["shape"] = *r.String("shape");
  const auto omega = r.Number("omega_hz", Range{0, 1000, true, false}, "Hz");
  if (!omega)
    throw ConfigError(r.Where("omega_hz") + ": missing; (0, 1000] Hz");
  gait.keys["omega_hz"] = FormatNumber(*omega);
  const std::pair<const char*, Range> lists[] = {
      {"amp_deg", Range::Closed(0, 180)},
      {"phase_deg", Range::Any()},
      {"mean_deg", Range::Closed(-180, 180)}};
  for (const auto& [key, range] : lists) {
    if (!r.Has(key)) continue;
    std::string text;
    for (double v : r.Numbers(key, range, "deg")) {
      text += (text.empty() ? "" : ",") + FormatNumber(v);
    }
    gait.keys[key] = text;
  }
  gait.wave_deg = r.Number("wave_deg", Range::Any(), "deg");
  if (gait.wave_deg && r.Has("phase_deg")) {
    throw ConfigError(r.Where("wave_deg") + ": give wave_deg or phase_deg");
  }
  spec.gait = gait;
}

void ReadFlow(const TableReader& root, AttachSpec& spec) {
  if (const toml::table* t = root.Table("downwash")) {
    const TableReader r = root.Sub(*t, "downwash");
    r.CheckKeys({"c_gamma", "form", "vortex_span"}, false);
    spec.downwash = true;
    if (auto v = r.Number("c_gamma", Range::NonNegative(), "")) {
      spec.downwash_keys["c_gamma"] = FormatNumber(*v);
    }
    if (r.Has("form")) {
      spec.downwash_keys["form"] = r.Choice("form", "", {"kutta", "eq331"});
    }
    if (auto v = r.Number("vortex_span", Range::Positive(), "m")) {
      spec.downwash_keys["vortex_span"] = FormatNumber(*v);
    }
  }
  if (const toml::table* t = root.Table("added_mass")) {
    const TableReader r = root.Sub(*t, "added_mass");
    r.CheckKeys({"form"}, false);
    spec.added_mass = true;
    if (r.Has("form")) {
      spec.added_mass_form = r.Choice("form", "", {"ellipse", "flat_plate"});
    }
  }
}

BuoyancySpec ReadBuoyancyBody(const TableReader& r, const std::string& body) {
  r.CheckKeys({"geoms", "volume", "cob"}, false);
  BuoyancySpec b;
  b.body = body;
  b.volume = r.Number("volume", Range::Positive(), "m^3");
  b.cob_B = r.Vector("cob", false);
  if (r.Has("geoms")) {
    const auto geoms = r.NamesOrAll("geoms");
    if (geoms) b.geoms = *geoms;
  }
  return b;
}

void ReadBuoyancy(const TableReader& root, AttachSpec& spec) {
  const toml::table* t = root.Table("buoyancy");
  if (!t) return;
  const TableReader r = root.Sub(*t, "buoyancy");
  r.CheckKeys({"bodies"}, true);
  const auto bodies = r.NamesOrAll("bodies");
  spec.all_buoyancy = !bodies;
  for (const std::string& body : bodies.value_or(std::vector<std::string>{})) {
    const toml::table* own = r.Table(body);
    spec.buoyancy.push_back(own ? ReadBuoyancyBody(r.Sub(*own, body), body)
                                : BuoyancySpec{body, {}, {}, {}});
  }
  for (const auto& [k, node] : *t) {
    const std::string body(k.str());
    bool listed = spec.all_buoyancy;
    for (const BuoyancySpec& b : spec.buoyancy) listed |= b.body == body;
    if (node.is_table() && !listed) {
      throw ConfigError(r.Where(body) + ": body '" + body +
                        "' is not in [buoyancy] bodies");
    }
    if (node.is_table() && spec.all_buoyancy) {
      spec.buoyancy.push_back(
          ReadBuoyancyBody(r.Sub(*node.as_table(), body), body));
    }
  }
}

}  // namespace

void SetMedium(AttachSpec& spec, const std::string& name) {
  if (name == "water") {
    spec.density = 1000, spec.viscosity = 1e-6;
  } else if (name == "air") {
    spec.density = 1.204, spec.viscosity = 1.5e-5;
  } else {
    throw ConfigError("medium '" + name + "': expected water or air");
  }
}

void SetFoilBodies(AttachSpec& spec, const std::string& bodies) {
  spec.all_foils = bodies == "all";
  spec.foils.clear();
  for (const std::string& body :
       spec.all_foils ? std::vector<std::string>{} : SplitList(bodies)) {
    const auto own = spec.foil_overrides.find(body);
    spec.foils.push_back(own != spec.foil_overrides.end() ? own->second
                                                          : spec.foil_defaults);
    spec.foils.back().body = body;
  }
}

AttachSpec ParseAttachSpec(const toml::table& table, const std::string& label) {
  const TableReader root(table, label, "");
  root.CheckKeys({"forward", "medium", "foils", "gait", "downwash",
                  "added_mass", "buoyancy"},
                 false);
  AttachSpec spec;
  spec.label = label;
  spec.forward_W = root.Vector("forward", true);
  ReadMedium(root, spec);
  ReadFoils(root, spec);
  ReadGait(root, spec);
  ReadFlow(root, spec);
  ReadBuoyancy(root, spec);
  if ((spec.downwash || spec.added_mass) && !spec.all_foils &&
      spec.foils.empty()) {
    throw ConfigError(label +
                      ": [downwash] and [added_mass] need foils ([foils] "
                      "bodies)");
  }
  return spec;
}

AttachSpec ReadAttachSpec(const std::string& path) {
  try {
    return ParseAttachSpec(toml::parse_file(path), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ": " << e.description();
    throw ConfigError(os.str());
  }
}

}  // namespace finwing::attach
