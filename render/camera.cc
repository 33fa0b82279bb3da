#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include "render/error.h"

namespace finwing::render {
namespace {

std::string Names(const mjModel* m, int type, int count) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    const char* name = mj_id2name(m, type, i);
    if (!name || !*name) continue;
    out += (out.empty() ? "" : ", ") + std::string(name);
  }
  return out.empty() ? "none" : out;
}

}  // namespace

CameraSpec ParseCameraSpec(const std::string& text) {
  CameraSpec spec;
  if (text == "top") {
    spec.kind = CameraSpec::Kind::kTop;
  } else if (text == "free") {
    spec.kind = CameraSpec::Kind::kFree;
  } else if (text == "track" || text.rfind("track:", 0) == 0) {
    spec.kind = CameraSpec::Kind::kTrack;
    if (text.size() > 6) spec.name = text.substr(6);
  } else if (text.rfind("fixed:", 0) == 0) {
    spec.kind = CameraSpec::Kind::kFixed;
    spec.name = text.substr(6);
  } else if (!text.empty()) {
    spec.kind = CameraSpec::Kind::kFixed;
    spec.name = text;
  } else {
    throw RenderError(
        "--camera: empty; expected top, free, track[:BODY] or a camera name");
  }
  return spec;
}

void Bounds::Add(const Eigen::Vector3d& p, double radius) {
  lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(radius));
  hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(radius));
}

void AddGeomBounds(const mjModel* m, const mjData* d, Bounds& bounds) {
  using Matrix3r = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  for (int g = 0; g < m->ngeom; ++g) {
    const int type = m->geom_type[g];
    // Planes are infinite (they would swallow the fit); height fields are
    // terrain, not the swimmer.
    if (type == mjGEOM_PLANE || type == mjGEOM_HFIELD ||
        m->geom_rgba[4 * g + 3] == 0) {
      continue;
    }
    const Eigen::Map<const Eigen::Vector3d> p(d->geom_xpos + 3 * g);
    const Eigen::Map<const Matrix3r> R(d->geom_xmat + 9 * g);
    const mjtNum* size = m->geom_size + 3 * g;
    Eigen::Vector3d half;
    switch (type) {
      case mjGEOM_SPHERE:
        half.setConstant(size[0]);
        break;
      case mjGEOM_CAPSULE:
      case mjGEOM_CYLINDER:
        half =
            R.col(2).cwiseAbs() * size[1] + Eigen::Vector3d::Constant(size[0]);
        break;
      case mjGEOM_BOX:
      case mjGEOM_ELLIPSOID:
        half = R.cwiseAbs() * Eigen::Vector3d(size[0], size[1], size[2]);
        break;
      case mjGEOM_MESH: {
        const int mesh = m->geom_dataid[g];
        const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
        for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
          bounds.Add(p +
                     R * Eigen::Vector3f(v[3 * i], v[3 * i + 1], v[3 * i + 2])
                             .cast<double>());
        }
        continue;
      }
      default:
        half.setConstant(m->geom_rbound[g]);
    }
    bounds.Add(p - half);
    bounds.Add(p + half);
  }
}

Camera::Camera(const mjModel* m, const CameraSpec& spec) : m_(m), spec_(spec) {
  mjv_defaultFreeCamera(m, &base_);
  switch (spec.kind) {
    case CameraSpec::Kind::kFixed: {
      const int id = mj_name2id(m, mjOBJ_CAMERA, spec.name.c_str());
      if (id < 0) {
        throw RenderError("--camera " + spec.name +
                          ": the model has no such camera (its cameras: " +
                          Names(m, mjOBJ_CAMERA, m->ncam) +
                          "; or use top, free, track[:BODY])");
      }
      base_.type = mjCAMERA_FIXED;
      base_.fixedcamid = id;
      return;
    }
    case CameraSpec::Kind::kTrack:
      if (spec.name.empty()) {
        if (m->nbody < 2) {
          throw RenderError("--camera track: the model has no body to track");
        }
        body_ = 1;
      } else {
        body_ = mj_name2id(m, mjOBJ_BODY, spec.name.c_str());
        if (body_ < 0) {
          throw RenderError("--camera track:" + spec.name +
                            ": the model has no such body (its bodies: " +
                            Names(m, mjOBJ_BODY, m->nbody) + ")");
        }
      }
      [[fallthrough]];
    case CameraSpec::Kind::kTop:
      // Planar swimmers move in x-y: look down -z with x to the right.
      base_.azimuth = 90;
      base_.elevation = -90;
      zoom_ = 10;
      base_.distance *= zoom_;
      break;
    case CameraSpec::Kind::kFree:
      break;
  }
  if (spec.azimuth_deg) base_.azimuth = *spec.azimuth_deg;
  if (spec.elevation_deg) base_.elevation = *spec.elevation_deg;
  if (spec.distance) base_.distance = *spec.distance * zoom_;
}

void Camera::Fit(const Bounds& bounds, double aspect) {
  if (spec_.kind != CameraSpec::Kind::kTop || bounds.empty()) return;
  const Eigen::Vector3d centre = 0.5 * (bounds.lo + bounds.hi);
  const Eigen::Vector3d half = 0.5 * (bounds.hi - bounds.lo);
  for (int i = 0; i < 3; ++i) base_.lookat[i] = centre[i];
  if (spec_.distance) return;
  // Distance at which the box's x-y extent fills 85% of the view, measured
  // from the box's top face.
  const double tan_half = std::tan(0.5 * m_->vis.global.fovy * M_PI / 180.0);
  const double need = std::max(half.y(), half.x() / aspect) / 0.85;
  base_.distance = zoom_ * std::max(need / tan_half + half.z(), 1e-3);
}

mjvCamera Camera::For(const mjData* d) const {
  mjvCamera cam = base_;
  if (body_ >= 0) {
    for (int i = 0; i < 3; ++i) cam.lookat[i] = d->subtree_com[3 * body_ + i];
  }
  return cam;
}

}  // namespace finwing::render
