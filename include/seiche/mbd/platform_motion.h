// Prescribed motion of the platform: an offset from the home pose as a function of time.
// Harmonic motions (the paper's sway, any of the six motions as sums of sines) start after a
// rest and ramp their amplitude with the C² envelope s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (doc/validation.md
// §1), so the actuators start without a velocity jump; a ramp of zero length gives the paper's
// abrupt start (a term's phase then holds its value A sin φ until t₀, so a cosine starts at
// rest at its crest). Tables are read from a file in the one format of seiche/base/motion_table.h
// and interpolated with continuous velocity and acceleration.
#pragma once

#include <seiche/base/motion_table.h>
#include <seiche/mbd/stewart_kinematics.h>

#include <filesystem>
#include <vector>

namespace seiche::mbd
{
  /// Offset of the platform: translation (m) and roll, pitch, yaw (rad), R = Rz Ry Rx
  /// (seiche/base/roll_pitch_yaw.h).
  struct PoseOffset
  {
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::Vector3d rotation    = Eigen::Vector3d::Zero();
  };

  /// The home pose moved by `offset`: translation added, rotation applied on the left.
  PlatformPose apply_offset(const PlatformPose &home, const PoseOffset &offset);

  class PlatformMotion;

  /// Samples `motion` every `sample_step` over [0, t_end] and throws std::invalid_argument,
  /// naming the leg and the time, where a leg length leaves the stroke (checked before any
  /// work); returns the sampled offsets.
  std::vector<PoseOffset> check_motion_reachable(const StewartGeometry &geometry,
                                                 const PlatformMotion &motion, double t_end,
                                                 double sample_step);

  /// The C² ramp s(τ) for τ clipped to [0, 1].
  double smooth_ramp(double tau);

  class PlatformMotion
  {
  public:
    virtual ~PlatformMotion() = default;
    virtual PoseOffset offset(double time) const = 0;
  };

  class HarmonicMotion : public PlatformMotion
  {
  public:
    /// One sine term: dof 0–2 = x, y, z (m), 3–5 = roll, pitch, yaw (rad).
    struct Term
    {
      unsigned dof       = 0;
      double   amplitude = 0;
      double   period    = 1;
      double   phase     = 0; ///< rad
    };

    HarmonicMotion(std::vector<Term> terms, double start_time, double ramp_duration);

    PoseOffset offset(double time) const override;

    double start_time() const { return t0; }

  private:
    std::vector<Term> terms;
    double            t0;
    double            ramp;
  };

  class TabulatedMotion : public PlatformMotion
  {
  public:
    /// Rows `time x y z roll pitch yaw` (s, m, rad): seiche::MotionTable's format and checks
    /// (std::invalid_argument naming the file and line).
    explicit TabulatedMotion(const std::filesystem::path &file);

    PoseOffset offset(double time) const override;

    const MotionTable &table() const { return motion; }

  private:
    MotionTable motion;
  };
} // namespace seiche::mbd
