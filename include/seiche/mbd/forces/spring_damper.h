// A point-to-point spring-damper between two marker origins: axial force
// k (l − l₀) + c l̇, positive in tension, acting along the line between them.
#pragma once

#include <seiche/mbd/forces/force_element.h>

namespace seiche::mbd
{
  class SpringDamper : public ForceElement
  {
  public:
    SpringDamper(std::string name, const Marker &marker_i, const Marker &marker_j,
                 double stiffness, double damping, double free_length);

    std::vector<const Body *> bodies() const override { return {mi.body, mj.body}; }
    void   add_forces(double time, ForceAssembly &assembly) const override;
    double potential_energy() const override;

  private:
    Marker mi;
    Marker mj;
    double k;
    double c;
    double l0;
  };
} // namespace seiche::mbd
