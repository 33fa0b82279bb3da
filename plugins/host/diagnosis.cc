#include "plugins/host/diagnosis.h"

#include <sstream>

namespace finwing {
namespace {

std::string Named(const mjModel* m, mjtObj type, int id, const char* what) {
  const char* name = mj_id2name(m, type, id);
  if (name && name[0]) return std::string(what) + " '" + name + "'";
  return std::string(what) + " " + std::to_string(id);
}

std::string DescribeJoint(const mjModel* m, int joint) {
  return Named(m, mjOBJ_JOINT, joint, "joint") + " (" +
         Named(m, mjOBJ_BODY, m->jnt_bodyid[joint], "body") + ")";
}

}  // namespace

std::string DescribeDof(const mjModel* m, int dof) {
  if (dof < 0 || dof >= m->nv) return "dof " + std::to_string(dof);
  return DescribeJoint(m, m->dof_jntid[dof]);
}

std::string DescribeQpos(const mjModel* m, int index) {
  for (int j = m->njnt - 1; j >= 0; --j) {
    if (m->jnt_qposadr[j] <= index) return DescribeJoint(m, j);
  }
  return "qpos[" + std::to_string(index) + "]";
}

std::string DescribeWarning(const mjModel* m, int warning, int info) {
  std::ostringstream os;
  switch (warning) {
    case mjWARN_INERTIA:
      os << "the mass matrix is singular at " << DescribeDof(m, info)
         << ". Likely cause: a body moved by that joint has (near) zero mass "
            "or inertia";
      break;
    case mjWARN_CONTACTFULL:
      os << "the contacts (" << info
         << ") outgrew the arena of <size memory>; contacts were dropped. "
            "Likely cause: <size memory> too small, or geoms that should not "
            "collide (set contype=\"0\" conaffinity=\"0\")";
      break;
    case mjWARN_CNSTRFULL:
      os << "more constraint rows than <size njmax=\"" << info
         << "\">; constraints were dropped. Likely cause: njmax too small for "
            "the contacts, limits and equalities of the model";
      break;
    case mjWARN_BADQPOS:
      os << "the position of " << DescribeQpos(m, info)
         << " is not finite or too large";
      break;
    case mjWARN_BADQVEL:
      os << "the velocity of " << DescribeDof(m, info)
         << " is not finite or too large";
      break;
    case mjWARN_BADQACC:
      os << "the acceleration of " << DescribeDof(m, info)
         << " is not finite or too large";
      break;
    case mjWARN_BADCTRL:
      os << "the control of " << Named(m, mjOBJ_ACTUATOR, info, "actuator")
         << " is not finite; MuJoCo set every control to zero. Likely cause: "
            "the gait servo or a controller divided by zero or diverged";
      break;
    default:
      os << "warning " << warning << " (info " << info << ")";
  }
  return os.str();
}

}  // namespace finwing
