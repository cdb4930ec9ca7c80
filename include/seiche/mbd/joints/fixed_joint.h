// A fixed (weld) joint: coincident origins and aligned axes, x_i ⟂ y_j, y_i ⟂ z_j, z_i ⟂ x_j
// (6 equations, independent at alignment).
#pragma once

#include <seiche/mbd/constraint.h>

namespace seiche::mbd
{
  class FixedJoint : public MarkerPairConstraint
  {
  public:
    using MarkerPairConstraint::MarkerPairConstraint;

    unsigned n_equations() const override { return 6; }
    void     evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const override;
  };
} // namespace seiche::mbd
