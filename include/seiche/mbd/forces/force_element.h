// A force element adds generalised forces to the bodies it connects, and their tangents
// K = −∂f/∂q, C = −∂f/∂w for the Newton iteration of the implicit integrator.
#pragma once

#include <seiche/mbd/assembly.h>
#include <seiche/mbd/body.h>

#include <string>
#include <vector>

namespace seiche::mbd
{
  /// A force and a moment in the world frame, the moment taken about `point`.
  struct Wrench
  {
    Eigen::Vector3d force  = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    Eigen::Vector3d point  = Eigen::Vector3d::Zero();
  };

  class ForceElement
  {
  public:
    explicit ForceElement(std::string name) : element_name(std::move(name)) {}
    virtual ~ForceElement() = default;

    const std::string &name() const { return element_name; }

    virtual std::vector<const Body *> bodies() const = 0;
    virtual void   add_forces(double time, ForceAssembly &assembly) const = 0;
    virtual double potential_energy() const { return 0; }

  private:
    std::string element_name;
  };
} // namespace seiche::mbd
