#include "render/draw.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>

#include "plugins/foil/foil_plugin.h"
#include "render/error.h"

namespace finwing::render {
namespace {

// Trail points drawn at most per image (each is one scene geom).
constexpr size_t kTrailPoints = 200;

void DrawCaptions(Renderer& renderer, const std::vector<Caption>& captions) {
  for (const Caption& c : captions) {
    renderer.Overlay(c.gridpos, c.left, c.right, c.big);
  }
}

void AddOverlays(Renderer& renderer, const Recorder& recorder,
                 const Instant& instant, const Style& style) {
  bool ok = AddArrows(renderer, instant.vectors, style.scales,
                      style.arrow_width, style.overlay_offset);
  if (style.overlays.trail) {
    ok = ok && AddTrail(renderer,
                        recorder.TrailAt(instant, style.overlays.trail_seconds,
                                         kTrailPoints),
                        style.trail_width, style.overlay_offset);
  }
  if (!ok) {
    throw RenderError("the scene ran out of geoms for the overlays (" +
                      std::to_string(renderer.scene().maxgeom) + ")");
  }
}

using Matrix3r = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// Moves scene geoms [first, end) rigidly by (R, t): p -> R p + t.
void MoveGeoms(mjvScene& scn, int first, const Matrix3r& R,
               const Eigen::Vector3d& t) {
  for (int i = first; i < scn.ngeom; ++i) {
    mjvGeom& g = scn.geoms[i];
    Eigen::Map<Eigen::Matrix<float, 3, 1>> pos(g.pos);
    Eigen::Map<Eigen::Matrix<float, 3, 3, Eigen::RowMajor>> mat(g.mat);
    pos = (R * pos.cast<double>() + t).cast<float>();
    mat = (R * mat.cast<double>()).cast<float>();
  }
}

// Removes the geoms of `body` from scene geoms [first, end).
void DropBodyGeoms(const mjModel* m, mjvScene& scn, int first, int body) {
  int kept = first;
  for (int i = first; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 &&
        m->geom_bodyid[g.objid] == body) {
      continue;
    }
    scn.geoms[kept++] = g;
  }
  scn.ngeom = kept;
}

}  // namespace

double ArrowLength(const mjModel* m, const PluginSet& plugins) {
  double chord = 0;
  for (const FoilPlugin* foil : plugins.All<FoilPlugin>()) {
    chord = std::max(chord, foil->section().chord);
  }
  return 0.5 * std::max(m->stat.extent, chord);
}

Style DefaultStyle(const mjModel* m, const OverlayOptions& overlays) {
  Style style;
  style.overlays = overlays;
  style.arrow_width = 0.01 * m->stat.extent;
  style.trail_width = 0.004 * m->stat.extent;
  return style;
}

Eigen::Vector3d OverlayOffset(const Camera& camera, const Bounds& bounds,
                              const std::vector<Instant>& instants,
                              double width) {
  if (bounds.empty() || camera.base().elevation > -60 ||
      camera.spec().kind == CameraSpec::Kind::kFixed) {
    return Eigen::Vector3d::Zero();
  }
  double z = 1e300;
  for (const Instant& in : instants) {
    for (const VectorSample& s : in.vectors) z = std::min(z, s.origin.z());
  }
  if (z > 1e299) z = 0.5 * (bounds.lo.z() + bounds.hi.z());
  return Eigen::Vector3d(0, 0, bounds.hi.z() + 2 * width - z);
}

Bounds InstantsBounds(const mjModel* m, const Recorder& recorder,
                      const std::vector<Instant>& instants, mjData* scratch) {
  Bounds bounds;
  for (const Instant& in : instants) {
    recorder.Restore(in, scratch);
    AddGeomBounds(m, scratch, bounds);
  }
  return bounds;
}

Image DrawInstant(Renderer& renderer, const Camera& camera,
                  const Recorder& recorder, const Instant& instant,
                  mjData* scratch, const Style& style,
                  const std::vector<Caption>& captions) {
  recorder.Restore(instant, scratch);
  renderer.BeginScene(scratch, camera.For(scratch), camera.zoom());
  AddOverlays(renderer, recorder, instant, style);
  renderer.Draw();
  DrawCaptions(renderer, captions);
  return renderer.Read();
}

StrobeFrame DefaultStrobeFrame(const mjModel* m) {
  if (m->nbody < 2) return StrobeFrame::kWorld;
  const int first = m->body_jntadr[1];
  for (int j = first; j >= 0 && j < first + m->body_jntnum[1]; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE || m->jnt_type[j] == mjJNT_SLIDE) {
      return StrobeFrame::kBody;
    }
  }
  return StrobeFrame::kWorld;
}

Image DrawStrobe(Renderer& renderer, const Camera& camera,
                 const Recorder& recorder, const std::vector<Instant>& instants,
                 mjData* scratch, const Style& style, StrobeFrame frame,
                 const std::vector<Caption>& captions) {
  if (instants.empty()) throw RenderError("--strobe: no instants to draw");
  const mjModel* m = renderer.model();
  const int n = static_cast<int>(instants.size());
  // The newest instant sets the scene (static geoms, lights, camera); the
  // older ones add their moving geoms.
  recorder.Restore(instants.back(), scratch);
  const Matrix3r R_last = Eigen::Map<const Matrix3r>(scratch->xmat + 9);
  const Eigen::Vector3d p_last = Eigen::Map<Eigen::Vector3d>(scratch->xpos + 3);
  renderer.BeginScene(scratch, camera.For(scratch), camera.zoom());
  mjvScene& scn = renderer.scene();
  // Numbers sit beyond each tip, farther for later instants, so that two
  // instants with the tail at one angle (on the up and the down stroke)
  // keep their numbers apart.
  std::vector<Eigen::Vector3d> tips(n);
  const double spacing = 0.01 * m->stat.extent;
  for (int k = 0; k < n; ++k) {
    int first = 0;
    if (k == n - 1) {
      recorder.Restore(instants.back(), scratch);
      first = scn.ngeom;
    } else {
      recorder.Restore(instants[k], scratch);
      first = renderer.AddGeomsOf(scratch);
    }
    tips[k] = instants[k].tip + (1 + k) * spacing * instants[k].beyond_tip;
    if (frame == StrobeFrame::kBody && m->nbody > 1) {
      const Matrix3r R_k = Eigen::Map<const Matrix3r>(scratch->xmat + 9);
      const Eigen::Vector3d p_k =
          Eigen::Map<Eigen::Vector3d>(scratch->xpos + 3);
      const Matrix3r R = R_last * R_k.transpose();
      const Eigen::Vector3d t = p_last - R * p_k;
      if (k < n - 1) {
        MoveGeoms(scn, first, R, t);
        // The root body of every instant now lies on the newest one's:
        // older copies would only dim it.
        DropBodyGeoms(m, scn, first, 1);
      }
      tips[k] = R * tips[k] + t;
    }
    // Older instants fade, darker and more transparent, rising linearly to
    // the newest one's full colour.
    const float fade = 0.2f + 0.8f * static_cast<float>(k + 1) / n;
    const int end = k == n - 1 ? first : scn.ngeom;
    for (int i = first; i < end; ++i) {
      for (int c = 0; c < 4; ++c) scn.geoms[i].rgba[c] *= fade;
    }
  }
  for (int k = 0; k < n; ++k) {
    mjvGeom* g = renderer.AddDecor();
    if (!g) throw RenderError("--strobe: the scene ran out of geoms");
    g->type = mjGEOM_LABEL;
    for (int i = 0; i < 3; ++i) g->pos[i] = static_cast<float>(tips[k][i]);
    std::snprintf(g->label, sizeof(g->label), "%d", k + 1);
  }
  // The nose's path is a world-frame curve; in the body frame the bodies
  // have been moved off it.
  if (style.overlays.trail && frame == StrobeFrame::kWorld) {
    if (!AddTrail(renderer,
                  recorder.TrailAt(instants.back(),
                                   style.overlays.trail_seconds, kTrailPoints),
                  style.trail_width, style.overlay_offset)) {
      throw RenderError("--strobe: the scene ran out of geoms for the trail");
    }
  }
  renderer.Draw();
  DrawCaptions(renderer, captions);
  return renderer.Read();
}

}  // namespace finwing::render
