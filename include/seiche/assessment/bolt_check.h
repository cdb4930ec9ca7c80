// A simplified VDI 2230 Part 1 (2015) check of one preloaded bolt or threaded stud at a
// load-cell interface under a peak working wrench. Assumptions (stated in the report too):
//  - one bolt per interface, centric, the working axial load F_A and transverse load F_Q of
//    the cell's wrench; a bending moment M_b adds an axial load 2 M_b / D_A (D_A the narrow
//    width of the clamped face: the joint opens on that lever);
//  - load factor Φ_n (the share of F_A entering the bolt) from the .prm, not from the joint
//    stiffnesses (VDI 2230 R3: Φ_n = n δ_P / (δ_S + δ_P));
//  - assembly stress: preload F_V plus the thread torsion of tightening, σ_red =
//    √(σ² + 3 (k_τ τ)²), k_τ = 0.5 in service (VDI 2230 R8), against R_p0.2 (ν ≤ 1);
//  - slip: residual clamp F_KR = F_V − (1 − Φ_n) F_A carries F_Q by friction, S_G = μ_T F_KR / F_Q
//    ≥ 1.2 (VDI 2230 R10: 1.2 static, 1.8 under alternating transverse load); if it slips the
//    bolt's stress area carries F_Q in shear against 0.6 R_m;
//  - stripping of the internal thread (the cell's tapped hole): shear area A_SG ≈ ½ π d m_eff at
//    the nominal diameter, strength τ_B of the tapped material, against the bolt's largest force;
//  - ISO 724 / ISO 898-1 geometry: d2 = d − 0.649519 P, d3 = d − 1.226869 P,
//    A_s = π/4 ((d2 + d3)/2)². Plain C++, no Eigen.
#pragma once

#include <string>

namespace seiche::assessment
{
  struct BoltProperties
  {
    std::string size  = "M12";  ///< for the report
    double      diameter = 0.012;  ///< d (m)
    double      pitch    = 0.00175; ///< P (m)
    std::string grade = "A2-70";
    double      yield_strength   = 450e6; ///< R_p0.2 (Pa)
    double      tensile_strength = 700e6; ///< R_m (Pa)
    double      preload          = 20e3;  ///< F_V (N)
    double      thread_friction  = 0.15;  ///< μ_G
    double      interface_friction = 0.15; ///< μ_T of the clamped faces
    double      load_factor      = 0.1;   ///< Φ_n
    double      engaged_length   = 0.012; ///< m_eff of the tapped hole (m)
    double      internal_thread_shear_strength = 300e6; ///< τ_B of the tapped material (Pa)
    double      face_width = 0.0127; ///< D_A, narrow width of the clamped face (m)
    double      required_slip_safety = 1.2;

    void   validate() const; ///< throws std::invalid_argument naming the entry (`Bolts/...`)
    double pitch_diameter() const;
    double minor_diameter() const;
    double stress_area() const;
  };

  struct BoltLoad
  {
    double axial      = 0; ///< F_A, tension positive (N); compression only unloads the bolt
    double transverse = 0; ///< F_Q (N)
    double bending    = 0; ///< M_b (N m)
  };

  struct BoltResult
  {
    double max_bolt_force      = 0; ///< F_S = F_V + Φ_n F_A,eq (N)
    double reduced_stress      = 0; ///< σ_red (Pa)
    double tension_utilization = 0; ///< σ_red / R_p0.2
    double residual_clamp      = 0; ///< F_KR (N)
    double slip_safety         = 0; ///< S_G (infinite without transverse load)
    double shear_utilization   = 0; ///< if slipping: F_Q/A_s / (0.6 R_m), else 0
    double stripping_force     = 0; ///< τ_B A_SG (N)
    double stripping_safety    = 0; ///< stripping force / F_S
    bool   ok = false;              ///< ν ≤ 1, S_G ≥ required, stripping safety ≥ 1, no gap
  };

  BoltResult check_bolt(const BoltProperties &bolt, const BoltLoad &load);
} // namespace seiche::assessment
