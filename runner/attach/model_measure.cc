#include "runner/attach/model_measure.h"

#include <algorithm>

#include "plugins/config/config.h"

namespace finwing::attach {
namespace {

Shape ShapeOf(int type) {
  switch (type) {
    case mjGEOM_SPHERE:
      return Shape::kSphere;
    case mjGEOM_CAPSULE:
      return Shape::kCapsule;
    case mjGEOM_CYLINDER:
      return Shape::kCylinder;
    case mjGEOM_BOX:
      return Shape::kBox;
    case mjGEOM_ELLIPSOID:
      return Shape::kEllipsoid;
    case mjGEOM_MESH:
      return Shape::kMesh;
    default:
      return Shape::kOther;
  }
}

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name ? name : "#" + std::to_string(id);
}

// A moving body's id; refuses unknown names and bodies welded to the world.
int FindMovingBody(const mjModel* m, const std::string& name,
                   const std::string& where) {
  const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (b < 0) throw ConfigError(where + ": no <body name=\"" + name + "\">");
  if (m->body_weldid[b] == 0) {
    throw ConfigError(where + ": body '" + name +
                      "' does not move (no joint between it and the world)");
  }
  return b;
}

// The body's geom named `geom`, or the one of largest volume.
Geom PickGeom(const mjModel* m, int b, const std::string& geom,
              const std::string& where) {
  if (m->body_geomnum[b] == 0) {
    throw ConfigError(where + ": the body has no geom to measure");
  }
  std::optional<Geom> best;
  for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b];
       ++g) {
    Geom candidate = ReadGeom(m, g);
    if (!geom.empty() && candidate.name == geom) return candidate;
    if (geom.empty() && (!best || Volume(candidate) > Volume(*best))) {
      best = std::move(candidate);
    }
  }
  if (!best) {
    throw ConfigError(where + ": key 'geom': the body has no geom '" + geom +
                      "'");
  }
  return *best;
}

// e3: given, or the axis of the body's first hinge (the axis the body
// turns about is the foil's span axis).
Eigen::Vector3d SpanAxis(const mjModel* m, int b, const FoilSpec& foil,
                         const std::string& where) {
  if (foil.span_axis_B) return foil.span_axis_B->normalized();
  for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b];
       ++j) {
    if (m->jnt_type[j] == mjJNT_HINGE) {
      return Eigen::Map<const Eigen::Vector3d>(m->jnt_axis + 3 * j);
    }
  }
  throw ConfigError(where +
                    ": key 'span_axis': the body has no hinge to take the "
                    "span axis from; give span_axis = [x, y, z]");
}

// b1 (TE -> LE): given, or the geom's long axis across the span axis e3,
// pointing forward.
Eigen::Vector3d ChordAxis(const mjData* d, int b, const Geom& g,
                          const Eigen::Vector3d& e3, const FoilSpec& foil,
                          const AttachSpec& spec, const std::string& where) {
  if (foil.chord_axis_B) return foil.chord_axis_B->normalized();
  const auto axis = LongAxisAcross_B(g, e3);
  if (!axis) {
    throw ConfigError(where + ": key 'chord_axis': geom '" + g.name +
                      "' is round about the span axis (a sphere, or a "
                      "capsule or cylinder along it), with no chord "
                      "direction; give chord_axis = [x, y, z]");
  }
  if (!spec.forward_W) {
    throw ConfigError(spec.label +
                      ": key 'forward': missing; give forward = [x, y, z] "
                      "(world) or chord_axis for body " +
                      where.substr(where.rfind(": ") + 2));
  }
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(
      d->xmat + 9 * b);
  const double along = (R_WB * *axis).dot(spec.forward_W->normalized());
  if (std::abs(along) < 1e-3) {
    throw ConfigError(where +
                      ": key 'chord_axis': the chord is perpendicular to "
                      "forward, so neither end leads; give chord_axis");
  }
  return along > 0 ? *axis : Eigen::Vector3d(-*axis);
}

AttachedFoil MeasureOne(const mjModel* m, const mjData* d, const FoilSpec& foil,
                        const AttachSpec& spec, const std::string& model_path) {
  const std::string where = model_path + ": body '" + foil.body + "'";
  const int b = FindMovingBody(m, foil.body, model_path);
  const Geom g = PickGeom(m, b, foil.geom, where);
  const Eigen::Vector3d e3 = SpanAxis(m, b, foil, where);
  const Eigen::Vector3d b1_raw = ChordAxis(d, b, g, e3, foil, spec, where);
  const Eigen::Vector3d b1 = b1_raw - b1_raw.dot(e3) * e3;
  if (b1.norm() < 1e-6) {
    throw ConfigError(where +
                      ": key 'chord_axis': the chord axis lies along the "
                      "span axis; give chord_axis and span_axis apart");
  }
  AttachedFoil out;
  out.body = foil.body;
  out.geom = g.name;
  out.frame =
      MeasureFoilFrame(g, b1.normalized(), e3, foil.chord, foil.span, where);
  return out;
}

std::vector<FoilSpec> FoilsOf(const mjModel* m, const AttachSpec& spec) {
  if (!spec.all_foils) return spec.foils;
  std::vector<FoilSpec> foils;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_weldid[b] == 0 || m->body_geomnum[b] == 0) continue;
    const std::string name = Name(m, mjOBJ_BODY, b);
    const auto own = spec.foil_overrides.find(name);
    foils.push_back(own != spec.foil_overrides.end() ? own->second
                                                     : spec.foil_defaults);
    foils.back().body = name;
  }
  return foils;
}

}  // namespace

Geom ReadGeom(const mjModel* m, int g) {
  Geom out;
  out.name = Name(m, mjOBJ_GEOM, g);
  out.shape = ShapeOf(m->geom_type[g]);
  out.size = Eigen::Map<const Eigen::Vector3d>(m->geom_size + 3 * g);
  out.p_BG = Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g);
  mjtNum R[9];
  mju_quat2Mat(R, m->geom_quat + 4 * g);
  out.R_BG = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(R);
  const int mesh = m->geom_dataid[g];
  if (out.shape == Shape::kMesh && mesh >= 0) {
    const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
    for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
      out.mesh.vertices.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    }
    const int* f = m->mesh_face + 3 * m->mesh_faceadr[mesh];
    for (int i = 0; i < m->mesh_facenum[mesh]; ++i) {
      out.mesh.faces.emplace_back(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
    }
  }
  return out;
}

std::vector<AttachedFoil> MeasureFoils(const mjModel* m, const mjData* d,
                                       const AttachSpec& spec,
                                       const std::string& model_path) {
  std::vector<std::pair<double, AttachedFoil>> foils;
  for (const FoilSpec& foil : FoilsOf(m, spec)) {
    AttachedFoil f = MeasureOne(m, d, foil, spec, model_path);
    const int b = mj_name2id(m, mjOBJ_BODY, f.body.c_str());
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(
        d->xmat + 9 * b);
    const Eigen::Map<const Eigen::Vector3d> p_WB(d->xpos + 3 * b);
    const double ahead =
        spec.forward_W ? (p_WB + R_WB * f.frame.p_BQ).dot(*spec.forward_W) : 0;
    foils.emplace_back(ahead, std::move(f));
  }
  std::stable_sort(
      foils.begin(), foils.end(),
      [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<AttachedFoil> out;
  for (auto& [ahead, f] : foils) out.push_back(std::move(f));
  return out;
}

std::vector<AttachedBuoyancy> MeasureBuoyancy(const mjModel* m,
                                              const AttachSpec& spec,
                                              const std::string& model_path) {
  std::vector<BuoyancySpec> bodies = spec.buoyancy;
  for (int b = 1; spec.all_buoyancy && b < m->nbody; ++b) {
    const std::string name = Name(m, mjOBJ_BODY, b);
    const bool listed =
        std::any_of(bodies.begin(), bodies.end(),
                    [&](const auto& x) { return x.body == name; });
    if (!listed && m->body_weldid[b] != 0 && m->body_geomnum[b] > 0) {
      bodies.push_back(BuoyancySpec{name, {}, {}, {}});
    }
  }
  std::vector<AttachedBuoyancy> out;
  for (const BuoyancySpec& spec_b : bodies) {
    const std::string where = model_path + ": body '" + spec_b.body + "'";
    const int b = FindMovingBody(m, spec_b.body, model_path);
    double volume = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    std::vector<std::string> missing = spec_b.geoms;
    for (int g = m->body_geomadr[b];
         g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      const Geom geom = ReadGeom(m, g);
      const auto it = std::find(missing.begin(), missing.end(), geom.name);
      if (!spec_b.geoms.empty() && it == missing.end()) continue;
      if (it != missing.end()) missing.erase(it);
      volume += Volume(geom);
      moment += Volume(geom) * Centroid_B(geom);
    }
    if (!missing.empty()) {
      throw ConfigError(where + ": key 'geoms': the body has no geom '" +
                        missing.front() + "'");
    }
    if (!spec_b.volume && !(volume > 0)) {
      throw ConfigError(where +
                        ": key 'volume': the body has no geom with a "
                        "volume; give volume in (0, inf) m^3");
    }
    AttachedBuoyancy a;
    a.body = spec_b.body;
    a.volume = spec_b.volume.value_or(Tidy(volume));
    a.cob_B = spec_b.cob_B.value_or(volume > 0
                                        ? Tidy(Eigen::Vector3d(moment / volume))
                                        : Eigen::Vector3d::Zero());
    out.push_back(a);
  }
  return out;
}

}  // namespace finwing::attach
