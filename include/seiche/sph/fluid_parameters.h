// The physical and numerical constants of a WCSPH run (paper §3.1; DualSPHysics defaults in
// doc/field_notes.md). Plain data; validate() throws std::invalid_argument naming the
// offending entry before any work is done.
#pragma once

#include <seiche/base/physical_constants.h>
#include <seiche/sph/kernels.h>

#include <Eigen/Dense>

#include <string>

namespace seiche::sph
{
  enum class DensityDiffusion
  {
    none,
    molteni,  ///< Molteni and Colagrossi (2009), paper eq. 5 (with the 2δh factor restored)
    fourtakas ///< Fourtakas et al. (2019): the hydrostatic density difference removed
  };

  /// How the wall particles get their density.
  enum class WallBoundary
  {
    /// Dynamic boundary conditions (Crespo et al. 2007): the continuity equation, as fluid,
    /// clamped at ρ0; the fluid keeps a gap of about 1.5h from the wall.
    dbc,
    /// Modified DBC (English et al. 2022): each wall particle takes the pressure of its ghost
    /// node inside the fluid (first-order kernel-corrected SPH sum over the fluid), continued
    /// into the wall by the body force; the gap closes to about Δx/2. A fluid particle that
    /// approaches a first-layer wall particle within 0.75 Δx (it rests at Δx) has its
    /// approach reflected (penetration control).
    mdbc
  };

  enum class ParticleShifting
  {
    none,
    /// Fickian shifting (Lind et al. 2012, J. Comput. Phys. 231), δr = −A h |v| dt ∇C, in the
    /// form of Skillen et al. (2013) with the free-surface treatment of DualSPHysics (Mokos et
    /// al. 2017): none at the surface (∇·r below a threshold), ramped in below it.
    fickian
  };

  /// Weak compressibility holds while the flow's Mach number max|v|/c0 stays below this: the
  /// density errors go as Ma², 1 % at 0.1 (Monaghan 1994, J. Comput. Phys. 110).
  constexpr double max_mach_number = 0.1;

  /// A note for a run whose Mach number exceeds max_mach_number, or empty.
  std::string mach_number_warning(double max_fluid_speed, double speed_of_sound);

  /// The defaults are the accurate 2-D set: mDBC walls, h = 1.2 √2 Δx = 1.70 Δx and no
  /// artificial viscosity. With them the free-sloshing period is within 1 % of linear theory
  /// at a0/Δx ≥ 2, and a small forced sway's free mode within 1.5 % and forcing harmonic
  /// within 5 % at Δx = 8 mm (benchmarks/sph/README.md, "The defaults"). dbc_set() gives
  /// the classic set, which the coupled and 3-D scenes keep.
  struct FluidParameters
  {
    double particle_spacing = 0.004; ///< Δx (m)
    /// h = coefh √dim Δx (DualSPHysics convention); kernel support 2h.
    double smoothing_length_coefficient = 1.2;
    KernelType kernel = KernelType::wendland;

    double reference_density = 1000.; ///< ρ0 (kg/m³)
    double speed_of_sound    = 20.;   ///< c0 (m/s)
    double gamma             = 7.;

    WallBoundary wall_boundary = WallBoundary::mdbc;

    DensityDiffusion density_diffusion = DensityDiffusion::fourtakas;
    double           delta             = 0.1;  ///< δ of the density diffusion term
    double           alpha             = 0.;   ///< Monaghan artificial viscosity α

    Eigen::Vector3d gravity = Eigen::Vector3d(0., 0., -physical_constants::gravity); ///< world, z up (m/s²)

    /// Particle shifting after each corrector (ParticleShifting); none by default.
    ParticleShifting particle_shifting = ParticleShifting::none;
    /// A of the Fickian shifting δr = −A h |v| dt ∇C (DualSPHysics ShiftCoef = −A).
    double shifting_coefficient = 2.;
    /// ∇·r below which a particle is at the free surface and is not shifted (DualSPHysics
    /// ShiftTFS); 0: 1.5 in 2-D, 2.75 in 3-D, the values its documentation recommends.
    double shifting_surface_threshold = 0.;

    /// dt = CFL · min(√(h/|a|max), h/(c_max + h ν_max)) (Monaghan and Kos 1999).
    double cfl = 0.2;

    /// 2-D runs are slices of this breadth (m): wall forces are multiplied by it.
    double breadth = 1.;

    /// Neighbour cells per kernel support: 1 (3^dim block of 2h cells) or 2 (5^dim of h).
    unsigned int cells_per_support = 1;

    /// Stability guards: a fluid density outside [min_density_ratio, max_density_ratio] ρ0,
    /// or a fluid particle further than penetration_tolerance × Δx beyond a wall's inner face,
    /// excludes the particle (see max_excluded_fraction); the run stops when dt falls below
    /// min_time_step_fraction × CFL h / c0.
    double min_density_ratio      = 0.7;
    double max_density_ratio      = 1.3;
    double min_time_step_fraction = 1e-3;
    double penetration_tolerance  = 0.5;

    /// Exclusion (DualSPHysics "particles excluded", RhopOut and PosOut): a fluid particle whose
    /// density leaves the band above, that penetrates a wall or that leaves the domain box, is
    /// removed from the run and counted; the run stops once the excluded mass exceeds this
    /// fraction of the initial fluid mass. 0 stops at the first such particle.
    double max_excluded_fraction = 0.;

    template <int dim>
    double smoothing_length() const
    {
      return smoothing_length_coefficient * std::sqrt(double(dim)) * particle_spacing;
    }

    template <int dim>
    double shifting_threshold() const
    {
      return shifting_surface_threshold > 0 ? shifting_surface_threshold : dim == 2 ? 1.5 : 2.75;
    }

    void validate() const;

    /// The classic set, DualSPHysics' defaults: DBC walls (Crespo et al. 2007), h = √dim Δx,
    /// α = 0.01. The accurate set takes about 1.5× its run time (2-D forced sway, Δx = 8 mm);
    /// in the coupled 2-D scene at 8 mm its judged impact stress is the nearer to the 4 mm
    /// runs'; its free-sloshing period is short by 1.6–7 % (benchmarks/sph/README.md;
    /// benchmarks/coupling/README.md).
    static FluidParameters dbc_set()
    {
      FluidParameters p;
      p.wall_boundary                = WallBoundary::dbc;
      p.smoothing_length_coefficient = 1.0;
      p.alpha                        = 0.01;
      return p;
    }
  };
} // namespace seiche::sph
