#include "models/generator/ornithopter_generator.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "models/generator/mjcf_common.h"
#include "plugins/config/number_text.h"

namespace finwing::ornithopter {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// `v` > 0 at the 6 significant digits MuJoCo's XML writer keeps, rounded up
// or down: a value it then writes unchanged.
double SixDigits(double v, bool up) {
  int exponent = static_cast<int>(std::floor(std::log10(v))) - 5;
  if (std::lround(v / std::pow(10.0, exponent)) >= 1000000) ++exponent;
  const auto value = [exponent](long digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%lde%d", digits, exponent);
    return std::strtod(text, nullptr);
  };
  long digits = std::lround(v / std::pow(10.0, exponent));
  if (up && value(digits) < v) ++digits;
  if (!up && value(digits) > v) --digits;
  return value(digits);
}

// A thin plate of mass m, chord c (x) and width w (y) about its centre,
// A = m (w^2 + t^2) / 12, B = m (c^2 + t^2) / 12, C = m (c^2 + w^2) / 12.
// A + B exceeds C by only m t^2 / 6, less than MuJoCo's 6-digit XML writer
// rounds away; at 6 digits, A and B rounded up and C down, the saved model
// (mj_saveLastXML, MjSpec.to_xml) reloads with the same inertia.
std::string PlateInertia(double m, double c, double w) {
  const double t = 1e-4;  // membrane thickness, keeps the inertia positive
  return FormatNumber(SixDigits(m * (w * w + t * t) / 12, true)) + " " +
         FormatNumber(SixDigits(m * (c * c + t * t) / 12, true)) + " " +
         FormatNumber(SixDigits(m * (c * c + w * w) / 12, false));
}

mjcf::ConfigPairs FoilData(const OrnithopterDesign& d, const std::string& site,
                           double chord, double span) {
  mjcf::ConfigPairs c = {{"site", site},
                         {"chord", FormatNumber(chord)},
                         {"span", FormatNumber(span)},
                         {"law", d.law}};
  if (d.law != "dickinson") {
    c.emplace_back("cl", FormatNumber(d.cl));
    c.emplace_back("cd", FormatNumber(d.cd));
  }
  if (d.law == "flat_plate") c.emplace_back("cd0", FormatNumber(d.cd0));
  if (d.cd_linear > 0) c.emplace_back("cd_linear", FormatNumber(d.cd_linear));
  return c;
}

// The gait servo's keys; its joints are those of its actuators (flap_l,
// flap_r).
mjcf::ConfigPairs GaitData(const OrnithopterDesign& d) {
  const double mean = 0.5 * (d.flap_up_deg - d.flap_down_deg);
  mjcf::ConfigPairs c = {{"mapping", "joint"},
                         {"shape", d.drive},
                         {"omega_hz", FormatNumber(d.freq_hz)}};
  if (d.drive == "rocker") {
    c.emplace_back("crank_m", FormatNumber(d.rocker.crank));
    c.emplace_back("coupler_m", FormatNumber(d.rocker.coupler));
    c.emplace_back("rocker_m", FormatNumber(d.rocker.rocker));
    c.emplace_back("ground_m", FormatNumber(d.rocker.ground));
  } else {
    c.emplace_back("amp_deg",
                   FormatNumber(0.5 * (d.flap_up_deg + d.flap_down_deg)));
  }
  c.emplace_back("mean_deg", FormatNumber(mean));
  c.emplace_back("phase_deg", "0");
  return c;
}

}  // namespace

double TwistStiffness(double gj, double half_span, const BladeElement& e) {
  const double y = e.mid();
  return gj * e.width() / (half_span * y - 0.5 * y * y);
}

namespace {

// One wing: the flapping body on the spar and its blade elements.
void Wing(std::ostream& os, const OrnithopterDesign& d, char side,
          const std::vector<BladeElement>& elements, double wing_area) {
  const double sy = side == 'l' ? 1.0 : -1.0;  // span direction along y
  const double half = 0.5 * d.span;
  const double spar = d.wing_mass * d.spar_fraction;
  const double membrane = d.wing_mass - spar;
  std::string in = "        ";
  os << in << "<body name=\"wing_" << side << "\">\n";
  in += "  ";
  // The flapping hinge along the fuselage x axis; positive = wing up.
  os << in << "<joint name=\"" << FlapJoint(side) << "\" type=\"hinge\" axis=\""
     << FormatNumber(sy) << " 0 0\"/>\n";
  const double r = 0.001;  // spar radius
  os << in << "<inertial pos=\"0 " << FormatNumber(sy * half / 2)
     << " 0\" mass=\"" << FormatNumber(spar) << "\" diaginertia=\""
     << FormatNumber(spar * half * half / 12) << " "
     << FormatNumber(spar * r * r / 2) << " "
     << FormatNumber(spar * half * half / 12) << "\"/>\n";
  os << in << "<geom type=\"capsule\" fromto=\"0 0 0 0 "
     << FormatNumber(sy * half) << " 0\" size=\"" << FormatNumber(r)
     << "\" rgba=\"0.2 0.2 0.2 1\"/>\n";
  for (size_t i = 0; i < elements.size(); ++i) {
    const BladeElement& e = elements[i];
    const std::string name = ElementName(side, static_cast<int>(i) + 1);
    os << in << "<body name=\"" << name << "\" pos=\"0 "
       << FormatNumber(sy * e.mid()) << " 0\">\n";
    in += "  ";
    if (!d.rigid) {
      // The strip twists about the spar on its own spring and damper;
      // axis -y makes positive twist nose up on both wings.
      const double k = TwistStiffness(d.twist_gj, half, e);
      os << in << "<joint name=\"twist_" << side << i + 1
         << "\" type=\"hinge\" axis=\"0 -1 0\" stiffness=\"" << FormatNumber(k)
         << "\" damping=\"" << FormatNumber(d.twist_beta * k) << "\"/>\n";
    }
    const double m = membrane * e.area() / wing_area;
    os << in << "<inertial pos=\"" << FormatNumber(-e.chord / 2)
       << " 0 0\" mass=\"" << FormatNumber(m) << "\" diaginertia=\""
       << PlateInertia(m, e.chord, e.width()) << "\"/>\n";
    os << in << "<geom type=\"box\" pos=\"" << FormatNumber(-e.chord / 2)
       << " 0 0\" size=\"" << FormatNumber(e.chord / 2) << " "
       << FormatNumber(e.width() / 2)
       << " 0.0003\" rgba=\"0.85 0.55 0.2 0.8\"/>\n";
    // Foil frame: x = chord axis b1 (trailing -> leading edge), z = span
    // axis (root -> tip), y = the normal (plugins/foil/foil_plugin.h).
    os << in << "<site name=\"" << name << "_qc\" pos=\""
       << FormatNumber(-e.chord / 4) << " 0 0\" zaxis=\"0 " << FormatNumber(sy)
       << " 0\"/>\n";
    in.resize(in.size() - 2);
    os << in << "</body>\n";
  }
  in.resize(in.size() - 2);
  os << in << "</body>\n";
}

}  // namespace

std::string ElementName(char side, int i) {
  return std::string("w") + side + std::to_string(i);
}

std::string FlapJoint(char side) { return std::string("flap_") + side; }

Planform OrnithopterDesign::planform() const {
  return ScaledToMac(span, chord_stations, chord_shape, mac);
}

std::array<double, 4> FuselageQuat(double alpha) {
  // R_z(pi) R_y(-alpha): quaternion (0, 0, 0, 1) * (cos a/2, 0, -sin a/2, 0).
  return {0.0, std::sin(alpha / 2), 0.0, std::cos(alpha / 2)};
}

namespace {

// The comment at the top (the design in brief), <mujoco> and its simulation
// options.
void WriteHeader(std::ostream& os, const OrnithopterDesign& d,
                 const Planform& p) {
  os << "<!-- "
     << mjcf::CommentText(d.comment.empty() ? "finwing ornithopter" : d.comment)
     << "\n     Generated by `finwing model ornithopter`; change the options, "
        "not this file.\n"
     << "     Ornithopter of Ch. 5 in a wind tunnel (docs/ornithopter.md). "
        "Span "
     << FormatNumber(d.span) << " m, MAC "
     << FormatNumber(p.MeanAerodynamicChord()) << " m,\n     planform area "
     << FormatNumber(p.Area()) << " m^2 (AR " << FormatNumber(p.AspectRatio())
     << "), chords";
  for (size_t k = 0; k < p.chords.size(); ++k) {
    os << " " << FormatNumber(p.chords[k]) << " m at eta "
       << FormatNumber(p.stations[k]) << (k + 1 < p.chords.size() ? "," : "");
  }
  os << ";\n     " << d.elements << " blade elements per wing ("
     << (d.rigid ? "rigid" : "passive twist") << "), law " << d.law << ", tail "
     << (d.tail ? "on" : "off") << ", drive " << d.drive
     << ". World = tunnel: x downstream, z up. -->\n";
  os << "<mujoco model=\"" << mjcf::AttributeText(d.name) << "\">\n"
     << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
     << "  <!-- Gravity off: the balance is tared with the model in place "
        "(Sec. 5.1.2). -->\n"
     << "  <option timestep=\"" << FormatNumber(d.timestep)
     << "\" integrator=\"RK4\" gravity=\"0 0 0\" density=\"0\" "
        "viscosity=\"0\"/>\n";
}

// One foil per blade element, left wing then right; returns their names.
std::string AddWingFoils(const OrnithopterDesign& d,
                         const std::vector<BladeElement>& elements,
                         std::vector<mjcf::PluginInstance>& plugins) {
  std::string foils;
  for (char side : {'l', 'r'}) {
    for (size_t i = 0; i < elements.size(); ++i) {
      const std::string name = ElementName(side, static_cast<int>(i) + 1);
      plugins.push_back(
          {mjcf::kFoil, name,
           FoilData(d, name + "_qc", elements[i].chord, elements[i].width())});
      foils += (foils.empty() ? "" : ",") + name;
    }
  }
  return foils;
}

// The tail's foils, and the downwash (3.20) that the wings' and the tail's
// foils shed on the tail.
void AddTail(const OrnithopterDesign& d, const std::string& wing_foils,
             std::vector<mjcf::PluginInstance>& plugins) {
  std::string tail_foils;
  const double w = d.tail_span / d.tail_elements;
  for (int k = 0; k < d.tail_elements; ++k) {
    const std::string name = "tail" + std::to_string(k + 1);
    plugins.push_back(
        {mjcf::kFoil, name, FoilData(d, name + "_qc", d.tail_chord, w)});
    tail_foils += (tail_foils.empty() ? "" : ",") + name;
  }
  plugins.push_back(
      {mjcf::kDownwash,
       "wake",
       {{"foils", wing_foils + "," + tail_foils}, {"receivers", tail_foils}}});
}

// The foil instances: the wings' blade elements, left then right, and the
// tail's.
std::vector<std::string> FoilNames(const OrnithopterDesign& d,
                                   size_t elements) {
  std::vector<std::string> names;
  for (char side : {'l', 'r'}) {
    for (size_t i = 0; i < elements; ++i) {
      names.push_back(ElementName(side, static_cast<int>(i) + 1));
    }
  }
  for (int k = 0; d.tail && k < d.tail_elements; ++k) {
    names.push_back("tail" + std::to_string(k + 1));
  }
  return names;
}

// The instances: the tunnel's air, the foils (and the tail's downwash), their
// sensors, the gait servo and the balance at the sting (Sec. 5.1.2).
std::vector<mjcf::PluginInstance> Plugins(
    const OrnithopterDesign& d, const Planform& p,
    const std::vector<BladeElement>& elements) {
  std::vector<mjcf::PluginInstance> plugins;
  plugins.push_back({mjcf::kMedium,
                     "medium",
                     {{"density", FormatNumber(d.density)},
                      {"velocity", FormatNumber(d.speed()) + ",0,0"},
                      {"viscosity", FormatNumber(d.viscosity)}}});
  const std::string wing_foils = AddWingFoils(d, elements, plugins);
  if (d.tail) AddTail(d, wing_foils, plugins);
  if (d.foil_sensors) {
    for (auto& s : mjcf::FoilSensors(FoilNames(d, elements.size()))) {
      plugins.push_back(std::move(s));
    }
  }
  plugins.push_back({mjcf::kGaitServo, kServo, GaitData(d)});
  plugins.push_back(
      {mjcf::kBalance,
       kBalance,
       {{"site", kBalanceSite},
        {"model_body", kFuselageBody},
        {"area", FormatNumber(p.Area())},
        {"chord", FormatNumber(d.mac)},
        {"alpha_range_deg", FormatNumber(d.alpha_range_deg[0]) + "," +
                                FormatNumber(d.alpha_range_deg[1])}}});
  return plugins;
}

// The sting on the balance site and the fuselage on it at the angle of
// attack, left open for the wings and the tail.
void OpenFuselage(std::ostream& os, const OrnithopterDesign& d) {
  const double fuselage_mass =
      d.mass - 2 * d.wing_mass - (d.tail ? d.tail_mass : 0);
  const auto q = FuselageQuat(d.alpha_deg * kDeg);
  const double fl = 0.26;  // fuselage length [m]
  os << "    <!-- The sting, welded to the strut (the world) through the "
        "balance. -->\n"
     << "    <body name=\"" << kStingBody << "\">\n"
     << "      <site name=\"" << kBalanceSite << "\"/>\n"
     << "      <geom type=\"cylinder\" fromto=\"0 0 0 0 0 -0.2\" "
        "size=\"0.003\" rgba=\"0.6 0.6 0.6 1\"/>\n"
     << "      <body name=\"" << kFuselageBody << "\" quat=\""
     << FormatNumber(q[0]) << " " << FormatNumber(q[1]) << " "
     << FormatNumber(q[2]) << " " << FormatNumber(q[3]) << "\">\n"
     << "        <inertial pos=\"-0.03 0 -0.01\" mass=\""
     << FormatNumber(fuselage_mass) << "\" diaginertia=\""
     << FormatNumber(fuselage_mass * 2.5e-5 / 2) << " "
     << FormatNumber(fuselage_mass * fl * fl / 12) << " "
     << FormatNumber(fuselage_mass * fl * fl / 12) << "\"/>\n"
     << "        <geom type=\"capsule\" fromto=\"0.06 0 -0.01 "
     << FormatNumber(0.06 - fl)
     << " 0 -0.01\" size=\"0.004\" rgba=\"0.35 0.45 0.6 "
        "1\"/>\n";
}

// The horizontal tail: one plate, a quarter-chord site per element.
void Tail(std::ostream& os, const OrnithopterDesign& d) {
  const double w = d.tail_span / d.tail_elements;
  os << "        <body name=\"tail\" pos=\"" << FormatNumber(d.tail_le_x)
     << " 0 0\">\n"
     << "          <inertial pos=\"" << FormatNumber(-d.tail_chord / 2)
     << " 0 0\" mass=\"" << FormatNumber(d.tail_mass) << "\" diaginertia=\""
     << PlateInertia(d.tail_mass, d.tail_chord, d.tail_span) << "\"/>\n"
     << "          <geom type=\"box\" pos=\"" << FormatNumber(-d.tail_chord / 2)
     << " 0 0\" size=\"" << FormatNumber(d.tail_chord / 2) << " "
     << FormatNumber(d.tail_span / 2)
     << " 0.0005\" rgba=\"0.85 0.55 0.2 0.8\"/>\n";
  for (int k = 0; k < d.tail_elements; ++k) {
    const double y = -d.tail_span / 2 + (k + 0.5) * w;
    os << "          <site name=\"tail" << k + 1 << "_qc\" pos=\""
       << FormatNumber(-d.tail_chord / 4) << " " << FormatNumber(y)
       << " 0\" zaxis=\"0 1 "
          "0\"/>\n";
  }
  os << "        </body>\n";
}

// The gait servo on both flapping joints; the balance's force and torque,
// the flapping angles and torques, the foil sensors.
void WriteActuatorsAndSensors(std::ostream& os, const OrnithopterDesign& d,
                              size_t elements) {
  os << "  <actuator>\n";
  for (char side : {'l', 'r'}) {
    os << "    "
       << mjcf::PluginActuator(FlapJoint(side), FlapJoint(side),
                               mjcf::kGaitServo, kServo)
       << "\n";
  }
  os << "  </actuator>\n  <sensor>\n"
     << "    <force name=\"balance_force\" site=\"" << kBalanceSite << "\"/>\n"
     << "    <torque name=\"balance_torque\" site=\"" << kBalanceSite
     << "\"/>\n";
  for (char side : {'l', 'r'}) {
    os << "    <jointpos name=\"" << FlapJoint(side) << "_angle\" joint=\""
       << FlapJoint(side) << "\"/>\n"
       << "    <actuatorfrc name=\"" << FlapJoint(side)
       << "_torque\" actuator=\"" << FlapJoint(side) << "\"/>\n";
  }
  if (d.foil_sensors) {
    os << mjcf::FoilSensorLines(FoilNames(d, elements), "    ");
  }
  os << "  </sensor>\n</mujoco>\n";
}

}  // namespace

std::string OrnithopterMjcf(const OrnithopterDesign& d) {
  Validate(d);
  const Planform p = d.planform();
  const std::vector<BladeElement> elements = BladeElements(p, d.elements);
  const double wing_area = p.Area() / 2;
  std::ostringstream os;
  WriteHeader(os, d, p);
  os << mjcf::Extension(Plugins(d, p, elements));
  os << "  <visual>\n    <global offwidth=\"1920\" offheight=\"1080\"/>\n"
     << "  </visual>\n";
  os << "  <default>\n"
     << "    <geom contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n"
     << "    <site size=\"0.002\" group=\"3\"/>\n"
     << "  </default>\n";
  os << "  <worldbody>\n"
     << "    <light pos=\"0 0 2\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  OpenFuselage(os, d);
  Wing(os, d, 'l', elements, wing_area);
  Wing(os, d, 'r', elements, wing_area);
  if (d.tail) Tail(os, d);
  os << "      </body>\n    </body>\n  </worldbody>\n";
  WriteActuatorsAndSensors(os, d, elements.size());
  return os.str();
}

}  // namespace finwing::ornithopter
