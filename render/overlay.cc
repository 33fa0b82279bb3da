#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plugins/foil/foil_plugin.h"

namespace finwing::render {
namespace {

constexpr float kLiftRgba[4] = {0.15f, 0.35f, 1.0f, 1.0f};
constexpr float kDragRgba[4] = {1.0f, 0.15f, 0.1f, 1.0f};
constexpr float kFlowRgba[4] = {0.6f, 0.6f, 0.6f, 1.0f};
constexpr float kDownwashRgba[4] = {1.0f, 0.6f, 0.0f, 1.0f};
constexpr float kTrailRgba[4] = {0.2f, 0.8f, 0.3f, 1.0f};

bool IsForce(Quantity kind) {
  return kind == Quantity::kLift || kind == Quantity::kDrag;
}

std::string Number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// Decor geoms glow a little so that their colours survive a dim headlight.
void Style(mjvGeom* g, const float* rgba) {
  std::copy(rgba, rgba + 4, g->rgba);
  g->emission = 0.4f;
  g->specular = 0.2f;
}

}  // namespace

const float* ColourOf(Quantity kind) {
  switch (kind) {
    case Quantity::kLift:
      return kLiftRgba;
    case Quantity::kDrag:
      return kDragRgba;
    case Quantity::kFlow:
      return kFlowRgba;
    case Quantity::kDownwash:
      return kDownwashRgba;
  }
  return kFlowRgba;
}

std::vector<VectorSample> SampleFoils(const PluginSet& plugins,
                                      const OverlayOptions& options) {
  std::vector<VectorSample> out;
  for (const FoilPlugin* foil : plugins.All<FoilPlugin>()) {
    const FoilPlugin::State& s = foil->state();
    if (options.flow) out.push_back({Quantity::kFlow, s.p_qc, s.flow_qc});
    if (options.downwash) {
      out.push_back({Quantity::kDownwash, s.p_qc, s.downwash_qc});
    }
    if (options.forces) {
      out.push_back({Quantity::kDrag, s.p_qc, s.drag});
      out.push_back({Quantity::kLift, s.p_qc, s.lift});
    }
  }
  return out;
}

double NiceCeil(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    // The tolerance keeps 2.0000000001 from becoming 5.
    if (x <= m * p * (1 + 1e-9)) return m * p;
  }
  return 10 * p;
}

double RelativeSpeed(const PluginSet& plugins) {
  double speed = 0;
  for (const FoilPlugin* foil : plugins.All<FoilPlugin>()) {
    speed = std::max(speed, foil->state().v_rel.norm());
  }
  return speed;
}

Scales ChooseScales(const std::vector<const std::vector<VectorSample>*>& all,
                    double relative_speed, double length,
                    const OverlayOptions& options) {
  double max_force = 0, max_flow = relative_speed;
  for (const auto* samples : all) {
    for (const VectorSample& s : *samples) {
      double& max = IsForce(s.kind) ? max_force : max_flow;
      max = std::max(max, s.value.norm());
    }
  }
  Scales scales;
  scales.force = options.force_scale > 0 ? options.force_scale
                 : max_force > 0         ? NiceCeil(max_force / length)
                                         : 1.0;
  scales.flow = options.flow_scale > 0 ? options.flow_scale
                : max_flow > 0         ? NiceCeil(max_flow / length)
                                       : 1.0;
  return scales;
}

bool AddArrows(Renderer& renderer, const std::vector<VectorSample>& samples,
               const Scales& scales, double width,
               const Eigen::Vector3d& offset) {
  for (const VectorSample& s : samples) {
    const double scale = IsForce(s.kind) ? scales.force : scales.flow;
    const Eigen::Vector3d arrow = s.value / scale;
    // An arrow shorter than its own head says nothing.
    if (arrow.norm() < 2 * width) continue;
    const Eigen::Vector3d from =
        offset + (s.kind == Quantity::kFlow ? Eigen::Vector3d(s.origin - arrow)
                                            : s.origin);
    const Eigen::Vector3d to = from + arrow;
    mjvGeom* g = renderer.AddDecor();
    if (!g) return false;
    Style(g, ColourOf(s.kind));
    const mjtNum from_xyz[3] = {from.x(), from.y(), from.z()};
    const mjtNum to_xyz[3] = {to.x(), to.y(), to.z()};
    mjv_connector(g, mjGEOM_ARROW, width, from_xyz, to_xyz);
    // MuJoCo's classic renderer draws an arrow of size[2] = L as a shaft to
    // L/3 and a head to L/2 (render_gl3.c); double it so the tip lands at
    // `to`.
    g->size[2] *= 2;
  }
  return true;
}

bool AddTrail(Renderer& renderer, const std::vector<Eigen::Vector3d>& points,
              double width, const Eigen::Vector3d& offset) {
  for (size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector3d a = points[i - 1] + offset;
    const Eigen::Vector3d b = points[i] + offset;
    if ((b - a).norm() < 1e-9) continue;
    mjvGeom* g = renderer.AddDecor();
    if (!g) return false;
    Style(g, kTrailRgba);
    const mjtNum a_xyz[3] = {a.x(), a.y(), a.z()};
    const mjtNum b_xyz[3] = {b.x(), b.y(), b.z()};
    mjv_connector(g, mjGEOM_CAPSULE, width, a_xyz, b_xyz);
  }
  return true;
}

std::string Legend(const OverlayOptions& options, const Scales& scales,
                   const std::vector<VectorSample>& shown, bool trail) {
  bool has[4] = {false, false, false, false};
  for (const VectorSample& s : shown) has[static_cast<int>(s.kind)] = true;
  std::vector<std::string> lines;
  if (options.forces && (has[0] || has[1])) {
    lines.push_back("lift (blue), drag (red): " + Number(scales.force) +
                    " N/m");
  }
  std::string flows;
  if (options.flow && has[2]) flows = "flow (grey)";
  if (options.downwash && has[3]) {
    flows += (flows.empty() ? "" : ", ") + std::string("downwash (orange)");
  }
  if (!flows.empty()) {
    lines.push_back(flows + ": " + Number(scales.flow) + " (m/s)/m");
  }
  if (options.trail && trail) lines.push_back("nose path (green)");
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

}  // namespace finwing::render
