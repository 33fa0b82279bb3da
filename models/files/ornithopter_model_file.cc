#include "models/files/ornithopter_model_file.h"

#include <numbers>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/gait/gait.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"

namespace finwing::ornithopter {
namespace {

// The line about the file written, with the flapping range of the model's
// gait servo.
std::string Report(const std::string& out, const OrnithopterDesign& d,
                   const gait::Gait& gait) {
  const double amp = gait.amplitude.front();
  const double mean = gait.mean.front();
  const auto p = d.planform();
  constexpr double kDeg = 180 / std::numbers::pi;
  std::ostringstream text;
  text << "wrote " << out << " (S = " << p.Area()
       << " m^2, MAC = " << p.MeanAerodynamicChord() << " m, " << d.elements
       << " elements per wing, " << (d.rigid ? "rigid" : "twisting") << ", law "
       << d.law << ", drive " << d.drive << ": flapping " << (mean - amp) * kDeg
       << " .. " << (mean + amp) * kDeg << " deg)\n";
  return text.str();
}

}  // namespace

const RequestKeys<OrnithopterModelRequest>& OrnithopterModelKeys() {
  using R = OrnithopterModelRequest;
  static const RequestKeys<R> keys = [] {
    RequestKeys<R> k("ornithopter");
    k.Include(OrnithopterDesignKeys(),
              [](R& r) -> OrnithopterDesign& { return r.design; })
        .Text(
            "out", [](R& r) -> std::string& { return r.out; },
            "Output file; none or '-': stdout");
    return k;
  }();
  return keys;
}

mjcf::WrittenModel WriteOrnithopterModel(
    const OrnithopterModelRequest& request) {
  OrnithopterModelKeys().Check(request);
  const OrnithopterDesign& d = request.design;
  const std::string xml = OrnithopterMjcf(d);
  // The model must load, plugins included, before it is written.
  auto sim = Simulation::FromXml(
      xml, request.out.empty() ? "<generated>" : request.out);
  const auto* servo = sim->plugins().Find<GaitServoPlugin>(kServo);
  if (request.out.empty() || request.out == "-") return {xml, ""};
  assets::WriteFileAtomically(request.out, xml);
  return {"", Report(request.out, d, servo->gait())};
}

}  // namespace finwing::ornithopter
