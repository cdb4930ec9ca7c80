#include <seiche/mbd/forces/external_wrench.h>

#include <stdexcept>

namespace seiche::mbd
{
  ExternalWrench::ExternalWrench(std::string name, const Marker &marker)
    : ForceElement(std::move(name))
    , m(marker)
  {
    if (m.body == nullptr)
      throw std::invalid_argument("external wrench '" + this->name() + "' has no body");
  }

  void ExternalWrench::set(const Eigen::Vector3d &force, const Eigen::Vector3d &torque)
  {
    if (!force.allFinite() || !torque.allFinite())
      throw std::invalid_argument("external wrench '" + name() + "': non-finite force or torque");
    f   = force;
    tau = torque;
  }

  void ExternalWrench::add_forces(double, ForceAssembly &assembly) const
  {
    const MarkerKinematics k = m.body->marker_kinematics(m);
    assembly.add_force(*m.body, k.jacobian.topRows<3>().transpose() * f +
                                  k.jacobian.bottomRows<3>().transpose() * tau);
  }
} // namespace seiche::mbd
