#include <seiche/mbd/joints/distance_driver.h>

#include <stdexcept>

namespace seiche::mbd
{
  DistanceDriver::DistanceDriver(std::string name, const Marker &marker_i,
                                 const Marker &marker_j, TimeFunction length)
    : MarkerPairConstraint(std::move(name), marker_i, marker_j)
    , length_function(std::move(length))
  {
    if (!length_function)
      throw std::invalid_argument("distance driver '" + this->name() + "' has no length function");
  }

  void DistanceDriver::evaluate(const double time, const unsigned row,
                                ConstraintAssembly &assembly) const
  {
    const MarkerKinematics ki = mi.body->marker_kinematics(mi);
    const MarkerKinematics kj = mj.body->marker_kinematics(mj);
    const Eigen::Vector3d  d  = kj.position - ki.position;
    const double           l  = d.norm();
    if (!(l > 0))
      throw std::runtime_error("distance driver '" + name() + "': the two points coincide");
    const Eigen::RowVector3d e = d.transpose() / l;
    assembly.residual(row)     = l - length_function(time);
    assembly.add_jacobian(row, *mi.body, -e * ki.jacobian.topRows<3>());
    assembly.add_jacobian(row, *mj.body, e * kj.jacobian.topRows<3>());
  }
} // namespace seiche::mbd
