// A revolute (hinge) joint about the common z axis of the two markers: coincident origins, z_i
// perpendicular to x_j and y_j (5 equations).
#pragma once

#include <seiche/mbd/constraint.h>

namespace seiche::mbd
{
  class RevoluteJoint : public MarkerPairConstraint
  {
  public:
    using MarkerPairConstraint::MarkerPairConstraint;

    unsigned n_equations() const override { return 5; }
    void     evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const override;
  };
} // namespace seiche::mbd
