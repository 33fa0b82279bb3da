// The closed forms of App. B.1.1 for the rigid-body mass matrix blocks M_r,
// M_rs and M_s of the multi-link fish, in the sequential link numbering of
// the appendix (phi_1 = phi_p,1, phi_2 = phi_f,1, ...). Kept apart from the
// Jacobian form of dynamics.h so the two check each other (and MuJoCo).
#pragma once

#include "runner/analytic/chain.h"

namespace finwing::analytic {

// M_rigid(q) assembled from the App. B.1.1 element formulas.
MatX AppendixB1MassMatrix(const Chain& chain, const VecX& q);

}  // namespace finwing::analytic
