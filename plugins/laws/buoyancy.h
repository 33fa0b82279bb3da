// Buoyancy of a submerged body (Archimedes' principle). Pure function: no
// MuJoCo types. World frame, SI units.
#pragma once

#include <Eigen/Dense>

namespace finwing::laws {

// The fluid's force on a body of submerged volume V in a fluid of density
// rho under gravity g: F = -rho V g, the weight of the displaced fluid,
// opposite to gravity. It acts at the centre of buoyancy (the centroid of
// the displaced volume), so it has no moment about that point.
Eigen::Vector3d BuoyancyForce(double rho, double volume,
                              const Eigen::Vector3d& gravity);

}  // namespace finwing::laws
