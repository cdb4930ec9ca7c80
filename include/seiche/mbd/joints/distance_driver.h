// A driving constraint on the distance between two marker origins, |x_j − x_i| = L(t): the
// actuator of a Stewart platform leg, whose length history comes from inverse kinematics.
#pragma once

#include <seiche/mbd/constraint.h>

namespace seiche::mbd
{
  class DistanceDriver : public MarkerPairConstraint
  {
  public:
    DistanceDriver(std::string name, const Marker &marker_i, const Marker &marker_j,
                   TimeFunction length);

    unsigned n_equations() const override { return 1; }
    void     evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const override;

    double length(double time) const { return length_function(time); }

  private:
    TimeFunction length_function;
  };
} // namespace seiche::mbd
