#include "plugins/laws/fluid_power.h"

namespace finwing::laws {

double FluidPower(const FoilLoad& load, const Vec3& v_qc_W, const Vec3& v_mid_W,
                  const Vec3& omega_W) {
  return -(load.f_qc_W.dot(v_qc_W) + load.f_mid_W.dot(v_mid_W) +
           load.couple_W.dot(omega_W));
}

}  // namespace finwing::laws
