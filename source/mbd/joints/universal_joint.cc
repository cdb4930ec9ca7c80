#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/universal_joint.h>

namespace seiche::mbd
{
  void UniversalJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const Body            &bi = *mi.body;
    const Body            &bj = *mj.body;
    const MarkerKinematics ki = bi.marker_kinematics(mi);
    const MarkerKinematics kj = bj.marker_kinematics(mj);
    coincident_points(ki, bi, kj, bj, row, assembly);
    perpendicular_axes(ki, bi, 2, kj, bj, 2, row + 3, assembly);
  }
} // namespace seiche::mbd
