#include <seiche/base/roll_pitch_yaw.h>
#include <seiche/mbd/platform_motion.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seiche::mbd
{
  PlatformPose apply_offset(const PlatformPose &home, const PoseOffset &offset)
  {
    const Eigen::Quaterniond R = quaternion_from_roll_pitch_yaw(offset.rotation);
    return PlatformPose{home.position + offset.translation, (R * home.orientation).normalized()};
  }

  std::vector<PoseOffset> check_motion_reachable(const StewartGeometry &geometry,
                                                 const PlatformMotion &motion, const double t_end,
                                                 const double sample_step)
  {
    std::vector<PoseOffset> offsets;
    for (double t = 0; t <= t_end + 0.5 * sample_step; t += sample_step)
      {
        offsets.push_back(motion.offset(t));
        check_stroke(geometry, inverse_kinematics(geometry, apply_offset(geometry.home(), offsets.back())), t);
      }
    return offsets;
  }

  double smooth_ramp(const double tau)
  {
    const double s = std::clamp(tau, 0.0, 1.0);
    return s * s * s * (10 - 15 * s + 6 * s * s);
  }

  HarmonicMotion::HarmonicMotion(std::vector<Term> motion_terms, const double start_time,
                                 const double ramp_duration)
    : terms(std::move(motion_terms))
    , t0(start_time)
    , ramp(ramp_duration)
  {
    if (!(start_time >= 0))
      throw std::invalid_argument("harmonic motion: the start time must be >= 0");
    if (!(ramp_duration >= 0))
      throw std::invalid_argument("harmonic motion: the ramp duration must be >= 0");
    for (const Term &t : terms)
      {
        if (t.dof > 5)
          throw std::invalid_argument("harmonic motion: a term's dof must be 0–5 (x y z roll "
                                      "pitch yaw)");
        if (!(t.period > 0))
          throw std::invalid_argument("harmonic motion: a term's period must be > 0");
      }
  }

  PoseOffset HarmonicMotion::offset(const double time) const
  {
    PoseOffset o;
    // With the ramp the motion starts from zero; without it each term holds its start value
    // A sin φ before t₀, so that the pose is continuous (a cosine, φ = π/2, starts at rest).
    if (time <= t0 && ramp > 0)
      return o;
    const double tau = std::max(time - t0, 0.0);
    const double s   = ramp > 0 ? smooth_ramp(tau / ramp) : 1.0;
    for (const Term &term : terms)
      {
        const double value =
          s * term.amplitude * std::sin(2 * M_PI * tau / term.period + term.phase);
        if (term.dof < 3)
          o.translation(term.dof) += value;
        else
          o.rotation(term.dof - 3) += value;
      }
    return o;
  }

  TabulatedMotion::TabulatedMotion(const std::filesystem::path &file)
    : motion(file)
  {}

  PoseOffset TabulatedMotion::offset(const double time) const
  {
    const MotionTable::Vector6 v = motion.value(time);
    return PoseOffset{v.head<3>(), v.tail<3>()};
  }
} // namespace seiche::mbd
