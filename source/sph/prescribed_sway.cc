#include <seiche/base/roll_pitch_yaw.h>
#include <seiche/sph/kernels.h>
#include <seiche/sph/prescribed_sway.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seiche::sph
{
  PrescribedSway::PrescribedSway(const double amplitude, const double period,
                                 const double start_time, const double ramp_time,
                                 const double phase)
    : amplitude(amplitude)
    , omega(2. * pi / period)
    , start_time(start_time)
    , ramp_time(ramp_time)
    , phase(phase)
  {
    if (!(period > 0) || !(ramp_time >= 0) || !(start_time >= 0) || !std::isfinite(phase))
      throw std::invalid_argument("PrescribedSway: period must be positive, the start and "
                                  "ramp times non-negative and the phase finite");
  }

  void PrescribedSway::ramp(const double t, double &s, double &ds, double &dds) const
  {
    const double tau = t - start_time;
    if (tau <= 0)
      {
        // Without a ramp the sway holds its start value A sin φ while at rest.
        s   = ramp_time == 0 ? 1. : 0.;
        ds  = dds = 0;
        return;
      }
    if (ramp_time == 0 || tau >= ramp_time)
      {
        s   = 1;
        ds  = dds = 0;
        return;
      }
    const double x = tau / ramp_time;
    s              = x * x * x * (10. - 15. * x + 6. * x * x);
    ds             = 30. * x * x * (1. - x) * (1. - x) / ramp_time;
    dds            = 60. * x * (1. - x) * (1. - 2. * x) / (ramp_time * ramp_time);
  }

  double PrescribedSway::displacement(const double t) const
  {
    double s, ds, dds;
    ramp(t, s, ds, dds);
    return s * amplitude * std::sin(omega * std::max(t - start_time, 0.) + phase);
  }

  double PrescribedSway::velocity(const double t) const
  {
    if (t <= start_time)
      return 0.;
    double s, ds, dds;
    ramp(t, s, ds, dds);
    const double arg = omega * (t - start_time) + phase;
    return amplitude * (ds * std::sin(arg) + s * omega * std::cos(arg));
  }

  double PrescribedSway::acceleration(const double t) const
  {
    if (t <= start_time)
      return 0.;
    double s, ds, dds;
    ramp(t, s, ds, dds);
    const double arg = omega * (t - start_time) + phase;
    return amplitude * (dds * std::sin(arg) + 2. * ds * omega * std::cos(arg) -
                        s * omega * omega * std::sin(arg));
  }

  RigidBodyState PrescribedSway::state(const double t) const
  {
    RigidBodyState s;
    s.position    = rest_position + Eigen::Vector3d(displacement(t), 0., 0.);
    s.velocity    = Eigen::Vector3d(velocity(t), 0., 0.);
    return s;
  }

  TabulatedTankMotion::TabulatedTankMotion(std::shared_ptr<const MotionTable> motion_table)
    : table(std::move(motion_table))
  {}

  RigidBodyState TabulatedTankMotion::state(const double t) const
  {
    MotionTable::Vector6 p, v, a;
    table->evaluate(t, p, v, a);
    const Eigen::Vector3d rpy = p.tail<3>(), rate = v.tail<3>();
    RigidBodyState        s;
    s.position = rest_position + p.head<3>();
    s.rotation = rotation_from_roll_pitch_yaw(rpy);
    s.velocity = v.head<3>();
    // ω of R = Rz(ψ) Ry(θ) Rx(φ), world axes: ψ̇ e_z + θ̇ Rz e_y + φ̇ Rz Ry e_x.
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
    s.angular_velocity = rate.z() * Eigen::Vector3d::UnitZ() + rate.y() * (Rz * Eigen::Vector3d::UnitY()) +
                         rate.x() * (Rz * Ry * Eigen::Vector3d::UnitX());
    return s;
  }
} // namespace seiche::sph
