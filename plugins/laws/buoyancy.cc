#include "plugins/laws/buoyancy.h"

namespace finwing::laws {

Eigen::Vector3d BuoyancyForce(double rho, double volume,
                              const Eigen::Vector3d& gravity) {
  return -rho * volume * gravity;
}

}  // namespace finwing::laws
