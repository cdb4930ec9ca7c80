#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/fixed_joint.h>

namespace seiche::mbd
{
  void FixedJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const MarkerPair pair(mi, mj);
    coincident_points(pair, row, assembly);
    perpendicular_axes(pair, 0, 1, row + 3, assembly);
    perpendicular_axes(pair, 1, 2, row + 4, assembly);
    perpendicular_axes(pair, 2, 0, row + 5, assembly);
  }
} // namespace seiche::mbd
