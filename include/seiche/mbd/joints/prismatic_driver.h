// A driving constraint on the joint coordinate of a prismatic pair: the offset of marker j's
// origin along the z axis of marker i is prescribed, z_i·(x_j − x_i) = s(t).
#pragma once

#include <seiche/mbd/constraint.h>

namespace seiche::mbd
{
  class PrismaticDriver : public MarkerPairConstraint
  {
  public:
    PrismaticDriver(std::string name, const Marker &marker_i, const Marker &marker_j,
                    TimeFunction offset);

    unsigned n_equations() const override { return 1; }
    void     evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const override;

  private:
    TimeFunction offset_function;
  };
} // namespace seiche::mbd
