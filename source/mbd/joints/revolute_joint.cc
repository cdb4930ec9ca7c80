#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/revolute_joint.h>

namespace seiche::mbd
{
  void RevoluteJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const MarkerPair pair(mi, mj);
    coincident_points(pair, row, assembly);
    perpendicular_axes(pair, 2, 0, row + 3, assembly);
    perpendicular_axes(pair, 2, 1, row + 4, assembly);
  }
} // namespace seiche::mbd
