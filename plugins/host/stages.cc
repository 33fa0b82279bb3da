#include "plugins/host/stages.h"

#include <cctype>

namespace finwing {
namespace {

bool Disabled(const mjModel* m, int flag) {
  return (m->opt.disableflags & flag) != 0;
}

template <class T>
bool AnyDiffers(const T* v, long n, T value) {
  for (long i = 0; i < n; ++i) {
    if (v[i] != value) return true;
  }
  return false;
}

bool AnyNonzero(const mjtNum* v, long n) { return AnyDiffers(v, n, 0.0); }

// Whether two geoms can ever touch: MuJoCo only collides a pair whose
// contype and conaffinity match (unless a contact filter callback decides),
// besides the explicit <pair>s and flexes.
bool CanContact(const mjModel* m) {
  if (Disabled(m, mjDSBL_CONTACT)) return false;
  if (m->npair > 0 || m->nflex > 0 || mjcb_contactfilter) return true;
  int contypes = 0, conaffinities = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    contypes |= m->geom_contype[g];
    conaffinities |= m->geom_conaffinity[g];
  }
  return (contypes & conaffinities) != 0;
}

// Whether MuJoCo can ever make a constraint row: the four kinds of
// mjtConstraint (equality, friction loss, limit, contact). A flex brings its
// own, so any flex counts; so does sleeping, whose islands the constraint
// stage finds.
bool CanConstrain(const mjModel* m) {
  if (m->nflex > 0 || (m->opt.enableflags & mjENBL_SLEEP)) return true;
  if (!Disabled(m, mjDSBL_EQUALITY) && (m->neq > 0 || m->nemax > 0)) {
    return true;
  }
  if (!Disabled(m, mjDSBL_FRICTIONLOSS) &&
      (AnyNonzero(m->dof_frictionloss, m->nv) ||
       AnyNonzero(m->tendon_frictionloss, m->ntendon))) {
    return true;
  }
  if (!Disabled(m, mjDSBL_LIMIT) &&
      (AnyDiffers<mjtBool>(m->jnt_limited, m->njnt, 0) ||
       AnyDiffers<mjtBool>(m->tendon_limited, m->ntendon, 0))) {
    return true;
  }
  return CanContact(m);
}

bool HasDamping(const mjModel* m) {
  // An actuator with damping or armature makes MuJoCo's Euler integrate the
  // velocities implicitly, unless mjDSBL_EULERDAMP; so does the damper flag
  // switched off, which would change Euler's round-off.
  const bool actuator_terms =
      !Disabled(m, mjDSBL_EULERDAMP) &&
      (AnyNonzero(m->actuator_armature, m->nu) ||
       AnyDiffers(m->jnt_actuatorid, m->njnt, -1) ||
       AnyDiffers(m->tendon_actuatorid, m->ntendon, -1));
  return m->nflex > 0 || AnyNonzero(m->dof_damping, m->nv) ||
         AnyNonzero(m->dof_dampingpoly, long{mjNPOLY} * m->nv) ||
         AnyNonzero(m->tendon_damping, m->ntendon) ||
         AnyNonzero(m->tendon_dampingpoly, long{mjNPOLY} * m->ntendon) ||
         AnyNonzero(m->actuator_damping, m->nu) ||
         AnyNonzero(m->actuator_dampingpoly, long{mjNPOLY} * m->nu) ||
         actuator_terms;
}

bool HasStiffness(const mjModel* m) {
  return m->nflex > 0 || AnyNonzero(m->jnt_stiffness, m->njnt) ||
         AnyNonzero(m->jnt_stiffnesspoly, long{mjNPOLY} * m->njnt) ||
         AnyNonzero(m->tendon_stiffness, m->ntendon) ||
         AnyNonzero(m->tendon_stiffnesspoly, long{mjNPOLY} * m->ntendon);
}

}  // namespace

int UnneededStages(const mjModel* m) {
  int flags = 0;
  if (!Disabled(m, mjDSBL_CONSTRAINT) && !CanConstrain(m)) {
    flags |= mjDSBL_CONSTRAINT;
  }
  // One of the two at most: MuJoCo skips all passive forces without both.
  const bool spring = !Disabled(m, mjDSBL_SPRING);
  const bool damper = !Disabled(m, mjDSBL_DAMPER);
  if (spring && damper && !HasDamping(m)) {
    flags |= mjDSBL_DAMPER;
  } else if (spring && damper && !HasStiffness(m)) {
    flags |= mjDSBL_SPRING;
  }
  return flags;
}

std::string StageNames(int flags) {
  std::string names;
  for (int i = 0; i < mjNDISABLE; ++i) {
    if (!(flags & (1 << i))) continue;
    if (!names.empty()) names += ", ";
    for (const char* c = mjDISABLESTRING[i]; *c; ++c) {
      names += static_cast<char>(std::tolower(static_cast<unsigned char>(*c)));
    }
  }
  return names.empty() ? "none" : names;
}

std::string NoPassiveStageMessage(const std::string& source) {
  return source +
         ": <option><flag spring=\"disable\" damper=\"disable\"/> makes "
         "MuJoCo skip every passive force, and with them finwing's plugins "
         "(their forces and the acceleration solve run in MuJoCo's passive "
         "stage); enable spring or damper (finwing itself switches off the "
         "one a model does not need)";
}

}  // namespace finwing
