// Free sloshing of the reference tank (doc/validation.md §2) from a linear mode-1 surface tilt
// η = a0 cos(k1 (x + L/2)), 2-D, tank at rest: the period against the particle spacing Δx, the
// initial amplitude a0 and the numerical parameters, with the wall time of each run. Linear
// theory: T1 = 2π/√(g k1 tanh(k1 d)) = 1.1190 s; its weakly nonlinear correction (Tadjbakhsh
// and Keller 1960) is below 0.2 % for k1 a0 ≤ 0.14, so any amplitude dependence seen here is
// the discretisation's. A case may name its wall boundary, DBC (the default) or mDBC.
//
// Periods, each from the whole record:
//  - period_s: the elevation 0.05 m from the +x wall, a least-squares sinusoid plus linear trend
//    (the measurement of the first tables);
//  - period_elevation_modes_s: the same elevation, modes 1 and 3 (ω3/ω1 of linear theory), the
//    first decaying, plus trend (seiche/sph/oscillation_fit.h);
//  - period_momentum_s: the fluid's horizontal momentum Σ m v_x, which only the odd modes carry
//    (the even ones are antisymmetric in u), fitted the same way, and
//    period_momentum_crossings_s from its zero crossings; decay_rate_momentum_1_s is the first
//    mode's decay rate λ (damping ratio λ/ω).
//
//   sph_free_sloshing_period [output.csv] [end time s] [dx:a0[:DBC|mDBC] ...] [--option value ...]
// (dx, a0 in m, e.g. 0.01:0.012 or 0.007:0.04:mDBC). Options: --alpha (artificial viscosity, 0.01), --delta
// (density diffusion δ, 0.1), --diffusion none|molteni|fourtakas (fourtakas), --coefh
// (smoothing-length coefficient, h = coefh √2 Δx, 1), --shifting none|fickian (none),
// --shifting-coefficient (A, 2), --kernel wendland|cubic (wendland), --cells-per-support 1|2
// (1), --cfl (0.2), --c0-factor (c0 = factor √(g d), 10), --series PREFIX (writes
// PREFIX_dx_a0.csv: time, elevation, momentum).
#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/sph/oscillation_fit.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>


#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

using namespace seiche::sph;

namespace
{
  constexpr double L = 0.874, H = 0.535, d = 0.75 * 0.535, g = seiche::physical_constants::gravity;

  struct Options
  {
    FluidParameters prm = FluidParameters::dbc_set();
    double          c0_factor = 10.;
    std::string     series;
  };

  /// Splits the command line into positional arguments and --name value options.
  Options parse_options(int argc, char **argv, std::vector<std::string> &positional)
  {
    Options o;
    for (int k = 1; k < argc; ++k)
      {
        const std::string a = argv[k];
        if (a.rfind("--", 0) != 0)
          {
            positional.push_back(a);
            continue;
          }
        if (k + 1 >= argc)
          throw std::invalid_argument("option " + a + " needs a value");
        const std::string v = argv[++k];
        if (a == "--alpha")
          o.prm.alpha = std::stod(v);
        else if (a == "--delta")
          o.prm.delta = std::stod(v);
        else if (a == "--diffusion")
          o.prm.density_diffusion = v == "none"    ? DensityDiffusion::none :
                                    v == "molteni" ? DensityDiffusion::molteni :
                                    v == "fourtakas" ?
                                                     DensityDiffusion::fourtakas :
                                                     throw std::invalid_argument("--diffusion " + v);
        else if (a == "--coefh")
          o.prm.smoothing_length_coefficient = std::stod(v);
        else if (a == "--shifting")
          o.prm.particle_shifting = v == "none"    ? ParticleShifting::none :
                                    v == "fickian" ? ParticleShifting::fickian :
                                                     throw std::invalid_argument("--shifting " + v);
        else if (a == "--shifting-coefficient")
          o.prm.shifting_coefficient = std::stod(v);
        else if (a == "--kernel")
          o.prm.kernel = v == "wendland" ? KernelType::wendland :
                         v == "cubic"    ? KernelType::cubic_spline :
                                           throw std::invalid_argument("--kernel " + v);
        else if (a == "--cells-per-support")
          o.prm.cells_per_support = unsigned(std::stoul(v));
        else if (a == "--cfl")
          o.prm.cfl = std::stod(v);
        else if (a == "--c0-factor")
          o.c0_factor = std::stod(v);
        else if (a == "--series")
          o.series = v;
        else
          throw std::invalid_argument("unknown option " + a);
      }
    return o;
  }
} // namespace

int main(int argc, char **argv)
{
  std::vector<std::string> args;
  const Options            options = parse_options(argc, argv, args);
  seiche::io::CsvWriter    csv(args.size() > 0 ? args[0] : "sph_free_sloshing_period.csv",
                            {"dx_m", "a0_m", "a0_over_dx", "n_particles", "n_steps",
                             "wall_time_s", "period_s", "period_error", "alpha", "delta",
                             "smoothing_length_coefficient", "h_over_dx", "cells_per_support",
                             "c0_m_s", "period_elevation_modes_s", "period_elevation_modes_error",
                             "period_momentum_s", "period_momentum_error",
                             "period_momentum_crossings_s", "period_momentum_crossings_error",
                             "decay_rate_momentum_1_s", "momentum_mode3_ratio", "shifting",
                             "shifting_coefficient", "mdbc"});
  const double t_end = args.size() > 1 ? std::stod(args[1]) : 3.5;
  struct Case
  {
    double       dx, a0;
    WallBoundary wall = WallBoundary::dbc;
  };
  std::vector<Case> cases;
  for (std::size_t k = 2; k < args.size(); ++k)
    {
      const std::string &s = args[k];
      const auto         c = s.find(':'), c2 = s.find(':', c + 1);
      Case               one{std::stod(s.substr(0, c)), std::stod(s.substr(c + 1, c2 - c - 1))};
      if (c2 != std::string::npos)
        {
          const std::string wall = s.substr(c2 + 1);
          if (wall != "DBC" && wall != "mDBC")
            {
              std::cerr << "case '" << s << "': wall boundary '" << wall
                        << "', expected DBC or mDBC" << std::endl;
              return 1;
            }
          one.wall = wall == "mDBC" ? WallBoundary::mdbc : WallBoundary::dbc;
        }
      cases.push_back(one);
    }
  if (cases.empty())
    cases = {{0.014, 0.012}, {0.01, 0.006}, {0.01, 0.012}, {0.01, 0.024}, {0.007, 0.012},
             {0.007, 0.024}, {0.005, 0.024}};
  const double k1 = pi / L, w1 = std::sqrt(g * k1 * std::tanh(k1 * d)), T1 = 2. * pi / w1;
  const double k3 = 3. * k1, w3 = std::sqrt(g * k3 * std::tanh(k3 * d));
  OscillationFitOptions modes;
  modes.frequency_ratios = {w3 / w1};
  modes.decay            = true;
  for (const auto &[dx, a0, wall_boundary] : cases)
    {
      FluidParameters prm  = options.prm;
      prm.particle_spacing = dx;
      prm.wall_boundary    = wall_boundary;
      prm.speed_of_sound   = options.c0_factor * std::sqrt(g * d);
      RectangularTank tank;
      tank.length          = L;
      tank.height          = H;
      const auto particles = generate_tank_particles<2>(tank, prm, [&](const Eigen::Vector2d &p) {
        return p[1] < d + a0 * std::cos(k1 * (p[0] + 0.5 * L));
      });
      WeaklyCompressibleSPH<2> sph(prm);
      sph.add_fluid(particles.fluid_positions, particles.fluid_densities, particles.particle_mass);
      DynamicBoundaryWall<2> wall("tank", particles.wall_positions, RigidBodyState());
      wall.set_containment(particles.inner_box);
      wall.set_ghost_nodes(particles.wall_ghost_nodes);
      sph.add_wall_body(std::move(wall), particles.wall_densities, particles.particle_mass);
      sph.initialize(0.);
      const ElevationProbe<2> probe(Eigen::Vector2d(0.5 * L - 0.05, 0.), H);
      std::vector<double>     t, eta, momentum;
      const auto              start = std::chrono::steady_clock::now();
      for (int k = 0; k * 0.01 <= t_end + 1e-9; ++k)
        {
          sph.advance_to(k * 0.01);
          t.push_back(k * 0.01);
          eta.push_back(probe.measure(sph));
          momentum.push_back(sph.fluid_momentum()[0]);
        }
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double lo = 0.8 * w1, hi = 1.25 * w1;
      const double period = fit_oscillation(t, eta, lo, hi).period;
      const OscillationFit elevation_fit = fit_oscillation(t, eta, lo, hi, modes);
      const OscillationFit momentum_fit  = fit_oscillation(t, momentum, lo, hi, modes);
      const double         crossings     = zero_crossing_period(t, momentum);
      const double         h_over_dx     = prm.smoothing_length<2>() / dx;
      csv.add_row({dx, a0, a0 / dx, double(sph.n_particles()), double(sph.n_steps()), seconds,
                   period, period / T1 - 1., prm.alpha, prm.delta,
                   prm.smoothing_length_coefficient, h_over_dx, double(prm.cells_per_support),
                   prm.speed_of_sound, elevation_fit.period, elevation_fit.period / T1 - 1.,
                   momentum_fit.period, momentum_fit.period / T1 - 1., crossings,
                   crossings / T1 - 1., momentum_fit.decay_rate,
                   momentum_fit.mode_amplitudes[0] / momentum_fit.amplitude,
                   prm.particle_shifting == ParticleShifting::none ? 0. : 1.,
                   prm.shifting_coefficient, wall_boundary == WallBoundary::mdbc ? 1. : 0.});
      std::cout << (wall_boundary == WallBoundary::mdbc ? "mDBC" : "DBC") << ", dx = " << dx << " m, a0 = " << a0 << " m, h/dx = " << h_over_dx
                << ", alpha = " << prm.alpha
                << (prm.particle_shifting == ParticleShifting::none ? "" : ", shifting") << ": period " << period << " s ("
                << 100. * (period / T1 - 1.) << " % from T1 = " << T1 << " s); modes "
                << 100. * (elevation_fit.period / T1 - 1.) << " %, momentum "
                << 100. * (momentum_fit.period / T1 - 1.) << " %, crossings "
                << 100. * (crossings / T1 - 1.) << " %, damping ratio "
                << momentum_fit.decay_rate / momentum_fit.omega << "; " << seconds << " s"
                << std::endl;
      if (!options.series.empty())
        {
          std::ofstream series(options.series + "_" + std::to_string(dx) + "_" +
                               std::to_string(a0) + ".csv");
          series << "time_s,eta_m,momentum_x_kg_m_s\n";
          for (std::size_t i = 0; i < t.size(); ++i)
            series << t[i] << "," << eta[i] << "," << momentum[i] << "\n";
        }
    }
}
