// Sloshing in the reference tank, 2-D slice (doc/validation.md §2, linear theory):
//  - free sloshing from a linear mode-1 surface tilt, the library's defaults (mDBC walls,
//    h/Δx = 1.70, no artificial viscosity), Δx = 10 mm: period within 1 % of
//    T1 = 2π/√(g k1 tanh(k1 d)) = 1.1190 s. The tilt a0 = 40 mm is still linear (k1 a0 = 0.14:
//    the weakly nonlinear correction of Tadjbakhsh and Keller 1960 lengthens the period by
//    0.2 %) but spans several particles;
//  - the same with the DBC set (FluidParameters::dbc_set()) at Δx = 7 mm: within 3 %. With
//    a0 ≈ Δx its period comes out 5–6 % short at any affordable Δx (10 mm, a0 = 12 mm: −5.4 %;
//    24 mm: −4.1 %; 40 mm: −2.6 %; at 7 mm, 12 mm: −5.1 %, 24 mm: −3.6 %, 40 mm: −1.6 %;
//    benchmarks/sph/README.md): an error of the discretisation that falls with a0/Δx; c0, the
//    density diffusion and a linear-theory initial pressure do not move it; about half of it
//    is the DBC walls';
//  - prescribed small sway (A = 10 mm, T = 3 s, C² ramp over one period after 1 s at rest),
//    the defaults: the first harmonic of the horizontal fluid force within 5 % of
//    1.082 m A ω² (Faltinsen and Timokha 2009).
#include <seiche/base/physical_constants.h>
#include <seiche/sph/kernels.h>
#include <seiche/sph/linear_sloshing.h>
#include <seiche/sph/oscillation_fit.h>
#include <seiche/sph/probes.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "forced_sway_setup.h"
#include "tank_setup.h"

using namespace seiche::sph;

namespace
{
  constexpr double L = 0.874, H = 0.535, d = 0.75 * 0.535, B = 0.07, g = seiche::physical_constants::gravity;

  using test_support::reference_tank;
  const auto reference_fluid = test_support::reference_tank_fluid;

  /// The mode-1 period of the water released from the linear mode-1 tilt of amplitude a0 at
  /// Δx = prm.particle_spacing: the best-fitting sinusoid with a linear trend (the surface
  /// still settles at first) to the elevation 0.05 m from the +x wall over `duration`.
  double free_period(const FluidParameters &prm, const double a0, const double duration,
                     const std::string &series_file)
  {
    const double k1  = pi / L;
    auto         sph = test_support::make_tank_simulation<2>(
      prm, reference_tank(), [&](const Eigen::Vector2d &p) {
        return p[1] < d + a0 * std::cos(k1 * (p[0] + 0.5 * L));
      });
    sph->initialize(0.);
    const ElevationProbe<2> probe(Eigen::Vector2d(0.5 * L - 0.05, 0.), H);
    std::vector<double>     t, eta;
    for (int k = 0; 0.01 * k <= duration + 1e-9; ++k)
      {
        const double time = 0.01 * k;
        sph->advance_to(time);
        t.push_back(time);
        eta.push_back(probe.measure(*sph));
      }
    std::ofstream series(series_file);
    series << "time_s,eta_m\n";
    for (std::size_t i = 0; i < t.size(); ++i)
      series << t[i] << "," << eta[i] << "\n";
    return fit_oscillation(t, eta, 0.8 * 2. * pi / 1.119, 1.25 * 2. * pi / 1.119).period;
  }
} // namespace

// The defaults: within 1 % of T1 at a0/Δx ≥ 2 (here 4, over 6 s, 5.4 periods).
TEST(Sloshing, FreePeriodOfModeOne)
{
  const double period =
    free_period(reference_fluid(0.01, FluidParameters()), 0.04, 6., "sloshing_free_elevation.csv");
  const double T1 = 2. * pi / linear_sloshing_frequency(1, L, d);
  std::cout << "free sloshing period, defaults " << period << " s, linear theory " << T1 << " s\n";
  EXPECT_NEAR(T1, 1.1190, 1e-3);
  EXPECT_NEAR(period, T1, 0.01 * T1);
}

TEST(Sloshing, FreePeriodOfModeOneWithDbcSet)
{
  const double period = free_period(reference_fluid(0.007, FluidParameters::dbc_set()), 0.04, 3.5,
                                    "sloshing_free_elevation_dbc.csv");
  const double T1     = 2. * pi / linear_sloshing_frequency(1, L, d);
  std::cout << "free sloshing period, DBC set " << period << " s, linear theory " << T1 << " s\n";
  EXPECT_NEAR(period, T1, 0.03 * T1);
}

TEST(Sloshing, SmallForcedSwayForceAmplitude)
{
  const double A = 0.01, T = 3., t0 = 1., w = 2. * pi / T;
  EXPECT_NEAR(sway_force_amplification(L, d, w), 1.082, 2e-3);
  const auto   force     = test_support::forced_sway_force(reference_fluid(0.01, FluidParameters()), A, T, t0);
  const double amplitude = force.amplitude, reference = force.linear;
  std::cout << "forced sway: first-harmonic Fx amplitude " << amplitude << " N, linear theory "
            << reference << " N\n";
  EXPECT_NEAR(amplitude, reference, 0.05 * reference);
}
