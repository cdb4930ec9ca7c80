#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/prismatic_joint.h>

namespace seiche::mbd
{
  void PrismaticJoint::evaluate(double, const unsigned row, ConstraintAssembly &assembly) const
  {
    using namespace primitives;
    const Body            &bi = *mi.body;
    const Body            &bj = *mj.body;
    const MarkerKinematics ki = bi.marker_kinematics(mi);
    const MarkerKinematics kj = bj.marker_kinematics(mj);
    perpendicular_axes(ki, bi, 0, kj, bj, 1, row, assembly);
    perpendicular_axes(ki, bi, 1, kj, bj, 2, row + 1, assembly);
    perpendicular_axes(ki, bi, 2, kj, bj, 0, row + 2, assembly);
    offset_along_axis(ki, bi, 0, kj, bj, 0.0, row + 3, assembly);
    offset_along_axis(ki, bi, 1, kj, bj, 0.0, row + 4, assembly);
  }
} // namespace seiche::mbd
