#include "models/generator/morphology.h"

#include <toml++/toml.h>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "plugins/config/number_text.h"

namespace finwing::fish {
namespace {

constexpr const char* kLinks = "links";
constexpr const char* kL0 = "l0";
constexpr const char* kBetaB = "beta_b";
constexpr const char* kBeta = "beta";
constexpr const char* kBetaF = "beta_f";
constexpr const char* kMassBody = "mass_body";
constexpr const char* kMassPeduncle = "mass_peduncle";
constexpr const char* kMassFin = "mass_fin";
constexpr const char* kInertiaBody = "inertia_body";
constexpr const char* kInertiaPeduncle = "inertia_peduncle";
constexpr const char* kInertiaFin = "inertia_fin";
constexpr const char* kCl = "cl";
constexpr const char* kCd = "cd";
constexpr const char* kCdLinear = "cd_linear";
constexpr const char* kCGamma = "c_gamma";
constexpr const char* kSpan = "span";
constexpr const char* kVortexSpan = "vortex_span";
constexpr const char* kBdBody = "bd_body";
constexpr const char* kBdPeduncle = "bd_peduncle";
constexpr const char* kBdFin = "bd_fin";
constexpr const char* kDensity = "density";
constexpr const char* kVelocity = "velocity";
constexpr const char* kViscosity = "viscosity";
constexpr const char* kAddedMass = "added_mass";
constexpr const char* kDownwash = "downwash";
constexpr const char* kDownwashForm = "downwash_form";
constexpr const char* kAddedMassForm = "added_mass_form";

std::string List(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? "," : "") + FormatNumber(v[i]);
  return s;
}

double Rod(double m, double l) { return m * l * l / 12.0; }

// Lower bounds of a physical fish, below which MuJoCo would refuse the
// bodies (mass and inertia under mjMINVAL = 1e-15): a link of 1 mm and
// 1 mg has a rod inertia of 8e-14 kg m^2.
constexpr double kMinLengthM = 1e-3;
constexpr double kMinMassKg = 1e-6;
constexpr double kMinInertiaKgM2 = 1e-12;
const Range kLengthRange{kMinLengthM, Range::kInf, false, false};
const Range kMassRange{kMinMassKg, Range::kInf, false, false};
const Range kInertiaRange{kMinInertiaKgM2, Range::kInf, false, false};

// Every link at least kMinLengthM long; names the fraction that makes it
// shorter.
void CheckLinkLengths(const Config& c, const Morphology& m) {
  const auto check = [&](double length, const char* key,
                         const std::string& link) {
    if (length >= kMinLengthM) return;
    std::ostringstream os;  // six digits: the length is a product
    os << link << " would be " << length
       << " m long; every link must be at least " << kMinLengthM << " m";
    throw ConfigError(c.KeyMessage(key, os.str()));
  };
  check(m.body_length(), kBetaB, "the body (l0 beta_b)");
  for (int i = 0; i < m.links; ++i) {
    const std::string n = std::to_string(i + 1);
    check(m.peduncle_length(i), kBeta,
          "peduncle " + n + " (l0 beta_" + n + " (1 - beta_f," + n + "))");
    check(m.fin_length(i), kBetaF,
          "fin " + n + " (l0 beta_" + n + " beta_f," + n + ")");
  }
}

}  // namespace

double Morphology::peduncle_length(int i) const {
  return l0 * beta[i] * (1.0 - beta_f[i]);
}
double Morphology::fin_length(int i) const { return l0 * beta[i] * beta_f[i]; }
double Morphology::body_inertia() const {
  return inertia_body ? *inertia_body : Rod(mass_body, body_length());
}
double Morphology::peduncle_inertia(int i) const {
  return inertia_peduncle ? (*inertia_peduncle)[i]
                          : Rod(mass_peduncle[i], peduncle_length(i));
}
double Morphology::fin_inertia(int i) const {
  return inertia_fin ? (*inertia_fin)[i] : Rod(mass_fin[i], fin_length(i));
}
double Morphology::total_mass() const {
  double m = mass_body;
  for (int i = 0; i < links; ++i) m += mass_peduncle[i] + mass_fin[i];
  return m;
}

std::vector<std::string> Morphology::Keys() {
  return {
      kLinks,        kL0,           kBetaB,     kBeta,        kBetaF,
      kMassBody,     kMassPeduncle, kMassFin,   kInertiaBody, kInertiaPeduncle,
      kInertiaFin,   kCl,           kCd,        kCdLinear,    kCGamma,
      kSpan,         kVortexSpan,   kBdBody,    kBdPeduncle,  kBdFin,
      kDensity,      kVelocity,     kViscosity, kAddedMass,   kDownwash,
      kDownwashForm, kAddedMassForm};
}

namespace {

// L, a whole number of peduncle/fin pairs.
int ReadLinks(Config& c) {
  const double links = c.RequiredNumber(kLinks, Range::Closed(1, 32), "");
  if (links != std::floor(links)) {
    throw ConfigError(c.KeyMessage(kLinks, "expected an integer in [1, 32]"));
  }
  return static_cast<int>(links);
}

// The length l0 and its fractions; beta_b + sum(beta) = 1 (3.66).
void ReadLengths(Config& c, Morphology& m) {
  const size_t L = m.links;
  const Range unit_open{0.0, 1.0, true, true};
  m.l0 = c.RequiredNumber(kL0, kLengthRange, "m");
  m.beta_b = c.RequiredNumber(kBetaB, unit_open, "");
  m.beta = c.NumberList(kBeta, std::vector<double>(L, (1 - m.beta_b) / L), L,
                        unit_open, "");
  m.beta_f = c.NumberList(kBetaF, {}, L, unit_open, "");
  if (m.beta_f.empty()) {
    throw ConfigError(
        c.KeyMessage(kBetaF, "missing; expected L values in (0, 1)"));
  }
  double sum = m.beta_b;
  for (double b : m.beta) sum += b;
  if (std::fabs(sum - 1.0) > 1e-9) {
    throw ConfigError(c.KeyMessage(
        kBeta,
        "beta_b + sum(beta) must be 1 (3.66), got " + FormatNumber(sum)));
  }
  CheckLinkLengths(c, m);
}

// The masses, and the inertias that replace the slender rods (Sec. 4.2.1).
void ReadMasses(Config& c, Morphology& m) {
  const size_t L = m.links;
  const Range& mass = kMassRange;
  const Range& inertia = kInertiaRange;
  m.mass_body = c.RequiredNumber(kMassBody, mass, "kg");
  m.mass_peduncle = c.NumberList(kMassPeduncle, {}, L, mass, "kg");
  m.mass_fin = c.NumberList(kMassFin, {}, L, mass, "kg");
  if (m.mass_peduncle.empty() || m.mass_fin.empty()) {
    throw ConfigError(c.KeyMessage(
        m.mass_fin.empty() ? kMassFin : kMassPeduncle,
        "missing; expected L masses in " + mass.ToString() + " kg"));
  }
  if (c.Has(kInertiaBody)) {
    m.inertia_body = c.Number(kInertiaBody, 0, inertia, "kg m^2");
  }
  if (c.Has(kInertiaPeduncle)) {
    m.inertia_peduncle =
        c.NumberList(kInertiaPeduncle, {}, L, inertia, "kg m^2");
  }
  if (c.Has(kInertiaFin)) {
    m.inertia_fin = c.NumberList(kInertiaFin, {}, L, inertia, "kg m^2");
  }
}

// The coefficients of the L+1 foils (body, fins), with the vortex spans of
// (3.20) (inf: 2-D, (3.21)).
void ReadFoils(Config& c, Morphology& m) {
  const size_t F = m.links + 1;
  const Range pos = Range::Positive();
  const Range coef = Range::Closed(0, 100);
  const Range nonneg = Range::NonNegative();
  m.cl = c.NumberList(kCl, {}, F, coef, "");
  m.cd = c.NumberList(kCd, {}, F, coef, "");
  if (m.cl.empty() || m.cd.empty()) {
    throw ConfigError(c.KeyMessage(
        m.cl.empty() ? kCl : kCd, "missing; expected L+1 values (body, fins)"));
  }
  m.cd_linear =
      c.NumberList(kCdLinear, std::vector<double>(F, 0.0), F, nonneg, "m/s");
  m.c_gamma = c.NumberList(kCGamma, std::vector<double>(F, 1.0), F, nonneg, "");
  m.span = c.NumberList(kSpan, std::vector<double>(F, 1.0), F, pos, "m");
  m.vortex_span = c.NumberList(kVortexSpan, std::vector<double>(F, Range::kInf),
                               F, pos, "m", /*allow_inf=*/true);
}

// The rotational damping b_d of every link (3.49).
void ReadDamping(Config& c, Morphology& m) {
  const size_t L = m.links;
  const Range nonneg = Range::NonNegative();
  m.bd_body = c.Number(kBdBody, 0.0, nonneg, "N m s/rad");
  m.bd_peduncle = c.NumberList(kBdPeduncle, std::vector<double>(L, 0.0), L,
                               nonneg, "N m s/rad");
  m.bd_fin =
      c.NumberList(kBdFin, std::vector<double>(L, 0.0), L, nonneg, "N m s/rad");
}

// The fluid: density, the planar stream and the optional viscosity.
void ReadFluid(Config& c, Morphology& m) {
  const Range pos = Range::Positive();
  m.density = c.RequiredNumber(kDensity, pos, "kg/m^3");
  const auto v = c.NumberList(kVelocity, {0, 0, 0}, 3, Range::Any(), "m/s");
  m.velocity = Eigen::Vector3d(v[0], v[1], v[2]);
  if (v[2] != 0) {
    throw ConfigError(
        c.KeyMessage(kVelocity, "the fish is planar: z must be 0"));
  }
  m.viscosity = c.Number(kViscosity, m.viscosity, pos, "m^2/s");
}

// The AM/DW switches (App. D.1) and the forms of docs/physics.md.
void ReadSwitches(Config& c, Morphology& m) {
  m.added_mass = c.Bool(kAddedMass, true);
  m.downwash = c.Bool(kDownwash, true);
  m.downwash_form = c.Choice(kDownwashForm, "kutta", {"kutta", "eq331"});
  m.added_mass_form =
      c.Choice(kAddedMassForm, "ellipse", {"ellipse", "flat_plate"});
}

}  // namespace

Morphology Morphology::FromConfig(Config& c) {
  Morphology m;
  m.links = ReadLinks(c);
  ReadLengths(c, m);
  ReadMasses(c, m);
  ReadFoils(c, m);
  ReadDamping(c, m);
  ReadFluid(c, m);
  ReadSwitches(c, m);
  c.Finish(Keys());
  m.Check(c.where());
  return m;
}

void Morphology::Check(const std::string& where) const {
  for (int i = 0; i < links; ++i) {
    if (!(peduncle_length(i) > 0) || !(fin_length(i) > 0)) {
      throw ConfigError(where + ": link " + std::to_string(i + 1) +
                        " has a non-positive length");
    }
  }
}

std::string Morphology::ToConfigString() const {
  std::ostringstream os;
  os << kLinks << "=" << links << " " << kL0 << "=" << FormatNumber(l0) << " "
     << kBetaB << "=" << FormatNumber(beta_b) << " " << kBeta << "="
     << List(beta) << " " << kBetaF << "=" << List(beta_f) << " " << kMassBody
     << "=" << FormatNumber(mass_body) << " " << kMassPeduncle << "="
     << List(mass_peduncle) << " " << kMassFin << "=" << List(mass_fin);
  if (inertia_body)
    os << " " << kInertiaBody << "=" << FormatNumber(*inertia_body);
  if (inertia_peduncle) {
    os << " " << kInertiaPeduncle << "=" << List(*inertia_peduncle);
  }
  if (inertia_fin) os << " " << kInertiaFin << "=" << List(*inertia_fin);
  os << " " << kCl << "=" << List(cl) << " " << kCd << "=" << List(cd) << " "
     << kCdLinear << "=" << List(cd_linear) << " " << kCGamma << "="
     << List(c_gamma) << " " << kSpan << "=" << List(span) << " " << kVortexSpan
     << "=" << List(vortex_span) << " " << kBdBody << "="
     << FormatNumber(bd_body) << " " << kBdPeduncle << "=" << List(bd_peduncle)
     << " " << kBdFin << "=" << List(bd_fin) << " " << kDensity << "="
     << FormatNumber(density) << " " << kVelocity << "="
     << FormatNumber(velocity[0]) << "," << FormatNumber(velocity[1]) << ","
     << FormatNumber(velocity[2]);
  if (!std::isnan(viscosity))
    os << " " << kViscosity << "=" << FormatNumber(viscosity);
  os << " " << kAddedMass << "=" << (added_mass ? "true" : "false") << " "
     << kDownwash << "=" << (downwash ? "true" : "false") << " "
     << kDownwashForm << "=" << downwash_form << " " << kAddedMassForm << "="
     << added_mass_form;
  return os.str();
}

namespace {

std::map<std::string, std::string> ToMap(const std::string& config_string) {
  std::map<std::string, std::string> out;
  std::istringstream is(config_string);
  std::string token;
  while (is >> token) {
    const auto eq = token.find('=');
    out[token.substr(0, eq)] = token.substr(eq + 1);
  }
  return out;
}

std::string TomlScalar(const toml::node& node, const std::string& where,
                       const std::string& key) {
  if (auto v = node.as_floating_point()) return FormatNumber(v->get());
  if (auto v = node.as_integer()) return std::to_string(v->get());
  if (auto v = node.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = node.as_string()) return v->get();
  throw ConfigError(where + ": key '" + key +
                    "': expected a number, boolean, string or array of them");
}

}  // namespace

Morphology WithOverrides(const Morphology& base,
                         const std::map<std::string, std::string>& overrides,
                         const std::string& where) {
  auto values = ToMap(base.ToConfigString());
  for (const auto& [k, v] : overrides) values[k] = v;
  Config config(where, values);
  return Morphology::FromConfig(config);
}

Morphology LoadMorphologyFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError(path + ": cannot read the morphology file");
  }
  toml::table table;
  try {
    table = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": " << e.description();
    throw ConfigError(os.str());
  }
  std::map<std::string, std::string> values;
  Morphology base = Morphology::TextSet();
  for (const auto& [key_view, node] : table) {
    const std::string key(key_view.str());
    if (key == "preset") {
      const auto name = node.value<std::string>();
      base = PresetNamed(name.value_or(""), path + ": key 'preset'");
      continue;
    }
    if (const auto* array = node.as_array()) {
      std::string joined;
      for (const auto& item : *array) {
        joined += (joined.empty() ? "" : ",") + TomlScalar(item, path, key);
      }
      values[key] = joined;
    } else {
      values[key] = TomlScalar(node, path, key);
    }
  }
  return WithOverrides(base, values, path);
}

}  // namespace finwing::fish
