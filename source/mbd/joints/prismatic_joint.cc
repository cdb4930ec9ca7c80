#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/prismatic_joint.h>

namespace seiche::mbd
{
  void PrismaticJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const MarkerPair pair(mi, mj);
    perpendicular_axes(pair, 0, 1, row, assembly);
    perpendicular_axes(pair, 1, 2, row + 1, assembly);
    perpendicular_axes(pair, 2, 0, row + 2, assembly);
    offset_along_axis(pair, 0, 0.0, row + 3, assembly);
    offset_along_axis(pair, 1, 0.0, row + 4, assembly);
  }
} // namespace seiche::mbd
