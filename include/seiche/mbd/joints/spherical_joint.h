// A ball joint: the two marker origins coincide (3 equations); rotation is free.
#pragma once

#include <seiche/mbd/constraint.h>

namespace seiche::mbd
{
  class SphericalJoint : public MarkerPairConstraint
  {
  public:
    using MarkerPairConstraint::MarkerPairConstraint;

    unsigned n_equations() const override { return 3; }
    void     evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const override;
  };
} // namespace seiche::mbd
