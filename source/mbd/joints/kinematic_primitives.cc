#include <seiche/mbd/constraint.h>
#include <seiche/mbd/joints/kinematic_primitives.h>

#include <stdexcept>

namespace seiche::mbd
{
  MarkerPairConstraint::MarkerPairConstraint(std::string name, const Marker &marker_i,
                                             const Marker &marker_j)
    : Constraint(std::move(name))
    , mi(marker_i)
    , mj(marker_j)
  {
    if (mi.body == nullptr || mj.body == nullptr)
      throw std::invalid_argument("joint '" + this->name() + "': a marker has no body");
    if (mi.body == mj.body)
      throw std::invalid_argument("joint '" + this->name() + "': both markers are on body '" +
                                  mi.body->name() + "'");
  }
} // namespace seiche::mbd

namespace seiche::mbd::primitives
{
  MarkerPair::MarkerPair(const Marker &marker_i, const Marker &marker_j)
    : bi(*marker_i.body)
    , bj(*marker_j.body)
    , ki(bi.marker_kinematics(marker_i))
    , kj(bj.marker_kinematics(marker_j))
  {}

  void coincident_points(const MarkerPair &pair, const unsigned row, ConstraintAssembly &assembly)
  {
    const auto &[bi, bj, ki, kj] = pair;
    assembly.residual.segment<3>(row) = ki.position - kj.position;
    assembly.add_jacobian(row, bi, ki.jacobian.topRows<3>());
    assembly.add_jacobian(row, bj, -kj.jacobian.topRows<3>());
  }

  void perpendicular_axes(const MarkerPair &pair, const int axis_i, const int axis_j,
                          const unsigned row, ConstraintAssembly &assembly)
  {
    const auto &[bi, bj, ki, kj] = pair;
    const Eigen::Vector3d a = ki.orientation.col(axis_i);
    const Eigen::Vector3d b = kj.orientation.col(axis_j);
    // δ(a·b) = (a × b)·(δθ_i − δθ_j)
    const Eigen::RowVector3d axb = a.cross(b).transpose();
    assembly.residual(row)       = a.dot(b);
    assembly.add_jacobian(row, bi, axb * ki.jacobian.bottomRows<3>());
    assembly.add_jacobian(row, bj, -axb * kj.jacobian.bottomRows<3>());
  }

  void offset_along_axis(const MarkerPair &pair, const int axis_i, const double value,
                         const unsigned row, ConstraintAssembly &assembly)
  {
    const auto &[bi, bj, ki, kj] = pair;
    const Eigen::Vector3d a = ki.orientation.col(axis_i);
    const Eigen::Vector3d d = kj.position - ki.position;
    // δ(a·d) = a·(δx_j − δx_i) + (a × d)·δθ_i
    assembly.residual(row) = a.dot(d) - value;
    assembly.add_jacobian(row, bi,
                          -a.transpose() * ki.jacobian.topRows<3>() +
                            a.cross(d).transpose() * ki.jacobian.bottomRows<3>());
    assembly.add_jacobian(row, bj, a.transpose() * kj.jacobian.topRows<3>());
  }
} // namespace seiche::mbd::primitives
