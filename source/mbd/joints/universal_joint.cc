#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/universal_joint.h>

namespace seiche::mbd
{
  void UniversalJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const MarkerPair pair(mi, mj);
    coincident_points(pair, row, assembly);
    perpendicular_axes(pair, 2, 2, row + 3, assembly);
  }
} // namespace seiche::mbd
