#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/fixed_joint.h>

namespace seiche::mbd
{
  void FixedJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const Body            &bi = *mi.body;
    const Body            &bj = *mj.body;
    const MarkerKinematics ki = bi.marker_kinematics(mi);
    const MarkerKinematics kj = bj.marker_kinematics(mj);
    coincident_points(ki, bi, kj, bj, row, assembly);
    perpendicular_axes(ki, bi, 0, kj, bj, 1, row + 3, assembly);
    perpendicular_axes(ki, bi, 1, kj, bj, 2, row + 4, assembly);
    perpendicular_axes(ki, bi, 2, kj, bj, 0, row + 5, assembly);
  }
} // namespace seiche::mbd
