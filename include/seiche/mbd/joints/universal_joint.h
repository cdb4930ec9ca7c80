// A universal (Hooke) joint: coincident origins and the z axis of marker i perpendicular to
// the z axis of marker j (4 equations). The cross axes are z_i and z_j; rotation about z_i × z_j
// (the shaft axis) is locked.
#pragma once

#include <seiche/mbd/constraint.h>

namespace seiche::mbd
{
  class UniversalJoint : public MarkerPairConstraint
  {
  public:
    using MarkerPairConstraint::MarkerPairConstraint;

    unsigned n_equations() const override { return 4; }
    void     evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const override;
  };
} // namespace seiche::mbd
