#include <seiche/mbd/forces/bushing_force.h>

#include <stdexcept>

namespace seiche::mbd
{
  BushingProperties BushingProperties::isotropic(const double k_translation,
                                                 const double k_rotation,
                                                 const double c_translation,
                                                 const double c_rotation)
  {
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    return {k_translation * I, k_rotation * I, c_translation * I, c_rotation * I};
  }

  BushingForce::BushingForce(std::string name, const Marker &marker_i, const Marker &marker_j,
                             const BushingProperties &properties)
    : ForceElement(std::move(name))
    , mi(marker_i)
    , mj(marker_j)
    , props(properties)
  {
    if (mi.body == nullptr || mj.body == nullptr || mi.body == mj.body)
      throw std::invalid_argument("bushing '" + this->name() +
                                  "' must connect two different bodies");
  }

  struct BushingForce::State
  {
    Eigen::MatrixXd Pi, Pj; ///< maps of w_i, w_j to the world variation of (u, θ)
    Matrix6d        G;      ///< diag(G, G), frame of marker i
    Vector6d        delta;  ///< (u, θ) in frame i
    Vector6d        rate;   ///< their rates
    Matrix6d        K, C;
    Eigen::Vector3d xj;
  };

  BushingForce::State BushingForce::state() const
  {
    const MarkerKinematics ki = mi.body->marker_kinematics(mi);
    const MarkerKinematics kj = mj.body->marker_kinematics(mj);
    const Eigen::Vector3d  d  = kj.position - ki.position;

    State s;
    s.xj = kj.position;
    s.G.setZero();
    s.G.topLeftCorner<3, 3>()     = ki.orientation;
    s.G.bottomRightCorner<3, 3>() = ki.orientation;
    // δu = Gᵀ(δx_j − δx_i + d × δθ_i), δθ = Gᵀ(δθ_j − δθ_i) (small relative rotation).
    s.Pj = kj.jacobian;
    s.Pi = ki.jacobian;
    s.Pi.topRows<3>() -= skew(d) * ki.jacobian.bottomRows<3>();

    s.delta.head<3>() = ki.orientation.transpose() * d;
    s.delta.tail<3>() = log_rotation(ki.orientation.transpose() * kj.orientation);
    s.rate = s.G.transpose() * (s.Pj * mj.body->velocity - s.Pi * mi.body->velocity);

    s.K.setZero();
    s.K.topLeftCorner<3, 3>()     = props.translational_stiffness;
    s.K.bottomRightCorner<3, 3>() = props.rotational_stiffness;
    s.C.setZero();
    s.C.topLeftCorner<3, 3>()     = props.translational_damping;
    s.C.bottomRightCorner<3, 3>() = props.rotational_damping;
    return s;
  }

  void BushingForce::add_forces(double, ForceAssembly &assembly) const
  {
    const State    s = state();
    const Vector6d W = s.G * (s.K * s.delta + s.C * s.rate); // world frame
    assembly.add_force(*mj.body, -s.Pj.transpose() * W);
    assembly.add_force(*mi.body, s.Pi.transpose() * W);

    if (assembly.with_tangent())
      {
        const Matrix6d Kw = s.G * s.K * s.G.transpose();
        const Matrix6d Cw = s.G * s.C * s.G.transpose();
        const Body    &bi = *mi.body;
        const Body    &bj = *mj.body;
        assembly.add_tangent(bj, bj, s.Pj.transpose() * Kw * s.Pj, s.Pj.transpose() * Cw * s.Pj);
        assembly.add_tangent(bj, bi, -s.Pj.transpose() * Kw * s.Pi, -s.Pj.transpose() * Cw * s.Pi);
        assembly.add_tangent(bi, bj, -s.Pi.transpose() * Kw * s.Pj, -s.Pi.transpose() * Cw * s.Pj);
        assembly.add_tangent(bi, bi, s.Pi.transpose() * Kw * s.Pi, s.Pi.transpose() * Cw * s.Pi);
      }
  }

  double BushingForce::potential_energy() const
  {
    const State s = state();
    return 0.5 * s.delta.dot(s.K * s.delta);
  }

  Wrench BushingForce::wrench_on_j() const
  {
    const State    s = state();
    const Vector6d W = s.G * (s.K * s.delta + s.C * s.rate);
    return Wrench{-W.head<3>(), -W.tail<3>(), s.xj};
  }
} // namespace seiche::mbd
