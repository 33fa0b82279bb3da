// The closed forms of App. B.1.1 for the rigid-body mass matrix blocks M_r,
// M_rs and M_s of the multi-link fish, in the sequential link numbering of
// the appendix (phi_1 = phi_p,1, phi_2 = phi_f,1, ...). Kept apart from the
// Jacobian form of dynamics.h so the two check each other (and MuJoCo).
#pragma once

#include "runner/analytic/chain.h"

namespace finwing::analytic {

// M_rigid(q) assembled from the App. B.1.1 element formulas.
MatX AppendixB1MassMatrix(const Chain& chain, const VecX& q);

// App. B.1.2: C(q, qdot) = [-sum_i sum_{j>=i} c^k_ij qdot_i qdot_j]_k of the
// rigid links. As printed, c^(3+i)_(3,3) has three slips (docs/analytic.md);
// kCorrected uses the derived form of that coefficient, the others as
// printed.
enum class B12Variant { kAsPrinted, kCorrected };
VecX AppendixB12Bias(const Chain& chain, const VecX& q, const VecX& qdot,
                     B12Variant variant);

}  // namespace finwing::analytic
