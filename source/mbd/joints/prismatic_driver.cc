#include <seiche/mbd/joints/kinematic_primitives.h>
#include <seiche/mbd/joints/prismatic_driver.h>

#include <stdexcept>

namespace seiche::mbd
{
  PrismaticDriver::PrismaticDriver(std::string name, const Marker &marker_i,
                                   const Marker &marker_j, TimeFunction offset)
    : MarkerPairConstraint(std::move(name), marker_i, marker_j)
    , offset_function(std::move(offset))
  {
    if (!offset_function)
      throw std::invalid_argument("prismatic driver '" + this->name() + "' has no function");
  }

  void PrismaticDriver::evaluate(const double time, const unsigned row,
                                 ConstraintAssembly &assembly) const
  {
    primitives::offset_along_axis(primitives::MarkerPair(mi, mj), 2, offset_function(time), row,
                                  assembly);
  }
} // namespace seiche::mbd
