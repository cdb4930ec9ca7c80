#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/spherical_joint.h>

namespace seiche::mbd
{
  void SphericalJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const MarkerPair pair(mi, mj);
    coincident_points(pair, row, assembly);
  }
} // namespace seiche::mbd
