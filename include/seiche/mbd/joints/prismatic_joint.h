// A prismatic (translational) joint along the z axis of marker i: the axes stay aligned and the
// origin of j moves only along z_i (5 equations; the markers start on the common axis).
#pragma once

#include <seiche/mbd/constraint.h>

namespace seiche::mbd
{
  class PrismaticJoint : public MarkerPairConstraint
  {
  public:
    using MarkerPairConstraint::MarkerPairConstraint;

    unsigned n_equations() const override { return 5; }
    void     evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const override;
  };
} // namespace seiche::mbd
