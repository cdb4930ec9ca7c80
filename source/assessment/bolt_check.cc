#include <seiche/assessment/bolt_check.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace seiche::assessment
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;
  }

  void BoltProperties::validate() const
  {
    const auto bad = [](const std::string &entry, const std::string &expected) {
      throw std::invalid_argument("parameter 'Bolts/" + entry + "' must be " + expected);
    };
    if (!(diameter > 0))
      bad("Diameter", "positive");
    if (!(pitch > 0 && pitch < 0.25 * diameter))
      bad("Pitch", "positive and below a quarter of the diameter");
    if (!(yield_strength > 0 && tensile_strength >= yield_strength))
      bad("Yield strength", "positive and at most the tensile strength");
    if (!(preload > 0))
      bad("Preload", "positive");
    if (!(thread_friction >= 0 && interface_friction > 0))
      bad("Thread friction", "non-negative, the interface friction positive");
    if (!(load_factor >= 0 && load_factor < 1))
      bad("Load factor", "in [0, 1)");
    if (!(engaged_length > 0))
      bad("Engaged length", "positive");
    if (!(internal_thread_shear_strength > 0))
      bad("Internal thread shear strength", "positive");
    if (!(face_width > 0))
      bad("Face width", "positive");
    if (!(required_slip_safety > 0))
      bad("Required slip safety", "positive");
  }

  double BoltProperties::pitch_diameter() const { return diameter - 0.649519 * pitch; }
  double BoltProperties::minor_diameter() const { return diameter - 1.226869 * pitch; }

  double BoltProperties::stress_area() const
  {
    const double d = 0.5 * (pitch_diameter() + minor_diameter());
    return 0.25 * pi * d * d;
  }

  BoltResult check_bolt(const BoltProperties &bolt, const BoltLoad &load)
  {
    bolt.validate();
    BoltResult   r;
    const double As   = bolt.stress_area();
    const double d2   = bolt.pitch_diameter();
    const double d_s  = std::sqrt(4 * As / pi);
    const double F_A  = std::max(0., load.axial) + 2 * std::abs(load.bending) / bolt.face_width;
    r.max_bolt_force  = bolt.preload + bolt.load_factor * F_A;
    // Thread torque of tightening, M_G = F_V d2/2 (P/(π d2) + 1.155 μ_G) (VDI 2230 R7).
    const double M_G  = 0.5 * bolt.preload * d2 * (bolt.pitch / (pi * d2) + 1.155 * bolt.thread_friction);
    const double tau  = M_G / (pi * d_s * d_s * d_s / 16);
    const double sig  = r.max_bolt_force / As;
    r.reduced_stress  = std::sqrt(sig * sig + 3 * (0.5 * tau) * (0.5 * tau));
    r.tension_utilization = r.reduced_stress / bolt.yield_strength;

    r.residual_clamp = bolt.preload - (1 - bolt.load_factor) * F_A;
    r.slip_safety    = load.transverse > 0 ?
                         bolt.interface_friction * std::max(0., r.residual_clamp) / load.transverse :
                         std::numeric_limits<double>::infinity();
    if (r.slip_safety < 1)
      r.shear_utilization = load.transverse / As / (0.6 * bolt.tensile_strength);

    r.stripping_force  = bolt.internal_thread_shear_strength * 0.5 * pi * bolt.diameter * bolt.engaged_length;
    r.stripping_safety = r.stripping_force / r.max_bolt_force;
    r.ok = r.tension_utilization <= 1 && r.slip_safety >= bolt.required_slip_safety &&
           r.stripping_safety >= 1 && r.residual_clamp > 0;
    return r;
  }
} // namespace seiche::assessment
