#include <seiche/sph/kernels.h>
#include <seiche/sph/prescribed_sway.h>

#include <cmath>
#include <stdexcept>

namespace seiche::sph
{
  PrescribedSway::PrescribedSway(const double amplitude, const double period,
                                 const double start_time, const double ramp_time)
    : amplitude(amplitude)
    , omega(2. * pi / period)
    , start_time(start_time)
    , ramp_time(ramp_time)
  {
    if (!(period > 0) || !(ramp_time >= 0) || !(start_time >= 0))
      throw std::invalid_argument("PrescribedSway: period must be positive and the start and "
                                  "ramp times non-negative");
  }

  void PrescribedSway::ramp(const double t, double &s, double &ds, double &dds) const
  {
    const double tau = t - start_time;
    if (tau <= 0)
      {
        s = ds = dds = 0;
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
    return s * amplitude * std::sin(omega * (t - start_time));
  }

  double PrescribedSway::velocity(const double t) const
  {
    double s, ds, dds;
    ramp(t, s, ds, dds);
    const double phase = omega * (t - start_time);
    return amplitude * (ds * std::sin(phase) + s * omega * std::cos(phase));
  }

  double PrescribedSway::acceleration(const double t) const
  {
    double s, ds, dds;
    ramp(t, s, ds, dds);
    const double phase = omega * (t - start_time);
    return amplitude * (dds * std::sin(phase) + 2. * ds * omega * std::cos(phase) -
                        s * omega * omega * std::sin(phase));
  }

  RigidBodyState PrescribedSway::state(const double t) const
  {
    RigidBodyState s;
    s.position    = rest_position + Eigen::Vector3d(displacement(t), 0., 0.);
    s.velocity    = Eigen::Vector3d(velocity(t), 0., 0.);
    return s;
  }
} // namespace seiche::sph
