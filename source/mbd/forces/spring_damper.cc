#include <seiche/mbd/forces/spring_damper.h>

#include <stdexcept>

namespace seiche::mbd
{
  SpringDamper::SpringDamper(std::string name, const Marker &marker_i, const Marker &marker_j,
                             const double stiffness, const double damping,
                             const double free_length)
    : ForceElement(std::move(name))
    , mi(marker_i)
    , mj(marker_j)
    , k(stiffness)
    , c(damping)
    , l0(free_length)
  {
    if (mi.body == nullptr || mj.body == nullptr || mi.body == mj.body)
      throw std::invalid_argument("spring-damper '" + this->name() +
                                  "' must connect two different bodies");
  }

  void SpringDamper::add_forces(double, ForceAssembly &assembly) const
  {
    const MarkerKinematics ki = mi.body->marker_kinematics(mi);
    const MarkerKinematics kj = mj.body->marker_kinematics(mj);
    const Eigen::Vector3d  d  = kj.position - ki.position;
    const double           l  = d.norm();
    if (!(l > 0))
      throw std::runtime_error("spring-damper '" + name() + "': its end points coincide");
    const Eigen::Vector3d e = d / l;
    const Eigen::MatrixXd Jt_i = ki.jacobian.topRows<3>();
    const Eigen::MatrixXd Jt_j = kj.jacobian.topRows<3>();
    const double ldot = e.dot(Jt_j * mj.body->velocity - Jt_i * mi.body->velocity);
    const double tension = k * (l - l0) + c * ldot;

    assembly.add_force(*mj.body, -Jt_j.transpose() * (tension * e));
    assembly.add_force(*mi.body, Jt_i.transpose() * (tension * e));

    if (assembly.with_tangent())
      {
        const Eigen::Matrix3d P  = e * e.transpose();
        const Eigen::Matrix3d Kw = k * P + tension / l * (Eigen::Matrix3d::Identity() - P);
        const Eigen::Matrix3d Cw = c * P;
        const Body           &bi = *mi.body;
        const Body           &bj = *mj.body;
        assembly.add_tangent(bj, bj, Jt_j.transpose() * Kw * Jt_j, Jt_j.transpose() * Cw * Jt_j);
        assembly.add_tangent(bj, bi, -Jt_j.transpose() * Kw * Jt_i, -Jt_j.transpose() * Cw * Jt_i);
        assembly.add_tangent(bi, bj, -Jt_i.transpose() * Kw * Jt_j, -Jt_i.transpose() * Cw * Jt_j);
        assembly.add_tangent(bi, bi, Jt_i.transpose() * Kw * Jt_i, Jt_i.transpose() * Cw * Jt_i);
      }
  }

  double SpringDamper::potential_energy() const
  {
    const double l = (mj.body->marker_kinematics(mj).position -
                      mi.body->marker_kinematics(mi).position).norm();
    return 0.5 * k * (l - l0) * (l - l0);
  }
} // namespace seiche::mbd
