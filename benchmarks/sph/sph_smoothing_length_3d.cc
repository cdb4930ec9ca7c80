// The accuracy cost of fewer neighbours in 3-D: the smoothing length h = coefh √3 Δx
// (FluidParameters::smoothing_length_coefficient) against two analytic references, in the
// whole reference tank (0.874 × 0.07 × 0.535 m inner, 75 % fill d = 0.40125 m, c0 = 10 √(g d),
// the DBC set FluidParameters::dbc_set() otherwise: Wendland, CFL 0.2, Fourtakas δ 0.1,
// α 0.01, DBC walls of ⌈2h/Δx⌉ layers):
//  - still water from the hydrostatic start: the pressure 50 mm above the bottom, the mean of
//    point probes along x (|x| ≤ 40 mm, one per Δx, y = 0) over the samples every 10 ms from
//    the settle time to 50 ms after it, against ρ0 g (d − z) (doc/validation.md §2);
//  - the small forced sway (A = 10 mm, T = 3 s, C² ramp over one period after 1 s at rest):
//    the forcing harmonic of Fx over two periods after the ramp, the free mode-1 oscillation
//    fitted beside it, against linear theory (Faltinsen and Timokha 2009, doc/validation.md §2),
//    the tank's whole breadth in the mass ρ0 L B d.
// With the cost: fluid particles, steps, wall time, particle-steps/s (fluid and wall particles,
// as in the summary.json contract) and the neighbours (ordered fluid–fluid and fluid–wall
// pairs within the support, WeaklyCompressibleSPH::n_interactions) per particle, and the same
// count per fluid particle (most wall particles are far from the fluid).
//   sph_smoothing_length_3d [output.csv] [still_water|forced_sway] [dx (m); 0: 8 mm still
//                           water, 16 mm forced sway] [still-water settle time (s), default 0.5]
//                           [coefh[:DBC|mDBC[:alpha]] ...]   (default 1 0.8165 0.7506: h/Δx
//                           1.73, 1.41, 1.30, DBC walls, α 0.01; e.g. 0.98:mDBC:0 for the 2-D
//                           accurate set's h/Δx 1.70 with the mDBC walls and no viscosity)
// CSV: case_index 0 still water (error: p/p_exact − 1), 1 forced sway (error: F/F_linear − 1).
#include <seiche/io/csv_writer.h>
#include <seiche/sph/openmp_environment.h>
#include <seiche/sph/probes.h>

#include "benchmark_clock.h"
#include "forced_sway_setup.h"
#include "tank_setup.h"

#include <chrono>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

using namespace seiche::sph;
using benchmark_support::load_average;
using benchmark_support::seconds_since;

namespace
{
  constexpr double d = test_support::reference_depth, rho0 = 1000.;
  constexpr double g = seiche::physical_constants::gravity;

  struct Measured
  {
    double        error = 0;
    std::size_t   n_particles = 0, n_fluid = 0;
    unsigned long n_steps = 0;
    double        simulated = 0, wall = 0;
    double        neighbours = 0; ///< n_interactions / n_particles after the last step
    double        neighbours_fluid = 0; ///< n_interactions / n_fluid_particles, the same step
    double        h_over_dx = 0;
    unsigned int  wall_layers = 0;
  };

  /// One variant of the command line: the coefficient, and optionally the walls and α.
  struct Variant
  {
    double       coefh = 1.;
    WallBoundary wall  = WallBoundary::dbc;
    double       alpha = FluidParameters::dbc_set().alpha;
  };

  /// "coefh[:DBC|mDBC[:alpha]]"; false for a malformed one.
  bool parse_variant(const std::string &text, Variant &v)
  {
    try
      {
        const auto first = text.find(':');
        v.coefh          = std::stod(text.substr(0, first));
        if (first == std::string::npos)
          return v.coefh > 0.;
        const auto        second = text.find(':', first + 1);
        const std::string wall   = text.substr(first + 1, second - first - 1);
        if (wall != "DBC" && wall != "mDBC")
          return false;
        v.wall = wall == "mDBC" ? WallBoundary::mdbc : WallBoundary::dbc;
        if (second != std::string::npos)
          v.alpha = std::stod(text.substr(second + 1));
        return v.coefh > 0. && v.alpha >= 0.;
      }
    catch (const std::exception &)
      {
        return false;
      }
  }

  FluidParameters fluid(const double dx, const Variant &v)
  {
    FluidParameters prm              = test_support::reference_tank_fluid(dx);
    prm.smoothing_length_coefficient = v.coefh;
    prm.wall_boundary                = v.wall;
    prm.alpha                        = v.alpha;
    return prm;
  }

  /// The reference tank filled to d, at rest.
  std::unique_ptr<WeaklyCompressibleSPH<3>> still_tank(const FluidParameters &prm)
  {
    return test_support::make_tank_simulation<3>(prm, test_support::reference_tank(),
                                                 [](const Eigen::Vector3d &p) { return p[2] < d; });
  }

  template <typename Simulation>
  void record_cost(Measured &m, const Simulation &sph, const FluidParameters &prm)
  {
    m.n_particles = sph.n_particles();
    m.n_fluid     = sph.n_fluid_particles();
    m.n_steps     = sph.n_steps();
    m.simulated   = sph.time();
    m.neighbours  = double(sph.n_interactions()) / sph.n_particles();
    m.neighbours_fluid = double(sph.n_interactions()) / sph.n_fluid_particles();
    m.h_over_dx   = sph.smoothing_length() / prm.particle_spacing;
    m.wall_layers = wall_layer_count<3>(test_support::reference_tank(), prm);
  }

  Measured still_water(const double dx, const Variant &v, const double settle)
  {
    const FluidParameters prm = fluid(dx, v);
    const auto start = std::chrono::steady_clock::now();
    auto sph = still_tank(prm);
    sph->initialize(0.);
    const double                  z = 0.05;
    std::vector<PressureProbe<3>> probes;
    for (double x = -0.04; x <= 0.04 + 1e-9; x += std::min(dx, 0.04))
      probes.emplace_back(Eigen::Vector3d(x, 0., z));
    double mean = 0;
    int    n    = 0;
    for (double t = settle; t <= settle + 0.05 + 1e-9; t += 0.01)
      {
        sph->advance_to(t);
        for (const auto &probe : probes)
          {
            mean += probe.measure(*sph);
            ++n;
          }
      }
    mean /= n;
    Measured m;
    m.error = mean / (rho0 * g * (d - z)) - 1.;
    m.wall  = seconds_since(start);
    record_cost(m, *sph, prm);
    return m;
  }

  Measured forced_sway(const double dx, const Variant &v)
  {
    const FluidParameters prm = fluid(dx, v);
    const auto            start = std::chrono::steady_clock::now();
    const auto f = test_support::forced_sway_force<3>(prm, 0.01, 3., 1.);
    Measured   m;
    m.error = f.amplitude / f.linear - 1.;
    m.wall  = seconds_since(start);
    // The neighbour count of the swayed tank at rest: one step of the same set-up.
    auto sph = still_tank(prm);
    sph->initialize(0.);
    sph->step();
    record_cost(m, *sph, prm);
    m.n_steps   = f.n_steps;
    m.simulated = f.simulated_time;
    return m;
  }

} // namespace

int main(int argc, char **argv)
{
  // The OpenMP settings of the `seiche` executable, so that the rates are those users get.
  ensure_openmp_environment(argv);
  const std::string out    = argc > 1 ? argv[1] : "sph_smoothing_length_3d.csv";
  const std::string which  = argc > 2 ? argv[2] : "still_water";
  double            dx     = argc > 3 ? std::stod(argv[3]) : 0.;
  const double      settle = argc > 4 ? std::stod(argv[4]) : 0.5;
  bool valid = (which == "still_water" || which == "forced_sway") && dx >= 0. && settle > 0.;
  std::vector<Variant> variants;
  for (int k = 5; k < argc; ++k)
    {
      Variant v;
      valid = valid && parse_variant(argv[k], v);
      variants.push_back(v);
    }
  if (variants.empty())
    variants = {{1.}, {0.8165}, {0.7506}};
  if (!valid)
    {
      std::cerr << "usage: sph_smoothing_length_3d [output.csv] [still_water|forced_sway] "
                   "[dx (m) >= 0, 0: the case's default] [settle time (s) > 0] "
                   "[coefh > 0[:DBC|mDBC[:alpha >= 0]] ...]\n";
      return 1;
    }
  const bool still = which == "still_water";
  if (dx == 0.)
    dx = still ? 0.008 : 0.016;
  const double load = load_average();
  std::cout << "sph_smoothing_length_3d " << which << ", dx " << dx << " m: 1-minute load "
            << load << std::endl;
  seiche::io::CsvWriter csv(out, {"coefh", "h_over_dx", "wall_layers", "case_index", "dx",
                                  "error", "n_particles", "n_fluid_particles", "n_steps",
                                  "simulated_time_s", "wall_time_s", "particle_steps_per_s",
                                  "neighbours_per_particle", "interactions_per_fluid_particle",
                                  "load_at_start", "mdbc", "alpha"});
  for (const Variant &v : variants)
    {
      const double load_now = load_average();
      const double coefh    = v.coefh;
      const bool   mdbc     = v.wall == WallBoundary::mdbc;
      Measured     m;
      try
        {
          m = still ? still_water(dx, v, settle) : forced_sway(dx, v);
        }
      catch (const std::exception &e)
        {
          // A run the stability guards stop is reported, and the other variants still run.
          std::cerr << which << " coefh " << coefh << ": " << e.what() << std::endl;
          continue;
        }
      const double   rate     = m.n_particles * double(m.n_steps) / m.wall;
      csv.add_row({coefh, m.h_over_dx, double(m.wall_layers), still ? 0. : 1., dx, m.error,
                   double(m.n_particles), double(m.n_fluid), double(m.n_steps), m.simulated,
                   m.wall, rate, m.neighbours, m.neighbours_fluid, load_now, mdbc ? 1. : 0.,
                   v.alpha});
      csv.flush();
      std::cout << which << " coefh " << coefh << (mdbc ? ", mDBC" : ", DBC") << ", alpha "
                << v.alpha << " (h/dx " << m.h_over_dx << ", "
                << m.wall_layers << " wall layers): error " << m.error << ", " << m.n_particles
                << " particles (" << m.n_fluid << " fluid), " << m.n_steps << " steps to "
                << m.simulated << " s in " << m.wall << " s, " << rate / 1e6
                << " M particle-steps/s, " << m.neighbours << " neighbours per particle, " << m.neighbours_fluid
                << " per fluid particle (load "
                << load_now << ")" << std::endl;
    }
}
