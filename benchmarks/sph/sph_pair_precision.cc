// Accuracy of the float pair arithmetic: the same runs with the library's PairReal = float
// (sph_pair_precision) and = double (sph_pair_precision_double, the library compiled with
// SEICHE_SPH_DOUBLE_PAIRS), compared in benchmarks/sph/README.md.
//  - Dam break (doc/validation.md §3, a/Δx = 40): surge front Z = x/a at the Martin and Moyce times
//    T = t √(2g/a), and the mean |ΔZ| against the experiment.
//  - Water at rest (2-D tank 0.3 m × 0.3 m, depth 0.2 m, Δx = 10 mm, Fourtakas diffusion):
//    after 3 s, the pressure at z = 0.05, 0.10, 0.15 m on the centre line against
//    ρ g (z_s − z) with z_s the measured free surface, and z_s itself.
//   sph_pair_precision [output.csv]
#include <seiche/base/physical_constants.h>
#include <seiche/sph/dam_break_reference.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

using namespace seiche::sph;

namespace
{
  std::unique_ptr<WeaklyCompressibleSPH<2>>
  make_tank(const FluidParameters &prm, const RectangularTank &tank,
            const std::function<bool(const Eigen::Vector2d &)> &is_fluid)
  {
    const auto particles = generate_tank_particles<2>(tank, prm, is_fluid);
    auto       sph       = std::make_unique<WeaklyCompressibleSPH<2>>(prm);
    sph->add_fluid(particles.fluid_positions, particles.fluid_densities, particles.particle_mass);
    DynamicBoundaryWall<2> wall("tank", particles.wall_positions, RigidBodyState());
    wall.set_containment(particles.inner_box);
    sph->add_wall_body(std::move(wall), particles.wall_densities, particles.particle_mass);
    Eigen::Vector2d lo = particles.inner_box.min(), hi = particles.inner_box.max();
    lo.array() -= 0.1;
    hi.array() += 0.1;
    sph->set_domain(lo, hi);
    sph->initialize(0.);
    return sph;
  }
} // namespace

int main(int argc, char **argv)
{
  const std::string out = argc > 1 ? argv[1] : "sph_pair_precision.csv";
  std::ofstream     csv(out);
  if (!csv)
    {
      std::cerr << "sph_pair_precision: cannot write " << out << "\n";
      return 1;
    }
  const std::string real =
    sizeof(WeaklyCompressibleSPH<2>::PairReal) == sizeof(float) ? "float" : "double";
  csv.precision(8);
  csv << "pair_real,quantity,value\n";
  const auto row = [&](const std::string &quantity, const double value) {
    csv << real << ',' << quantity << ',' << value << '\n';
    std::cout << real << "  " << quantity << " = " << value << "\n";
  };

  {
    const double    a = martin_moyce_column_width, g = seiche::physical_constants::gravity;
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing = a / 40.;
    prm.speed_of_sound   = 10. * std::sqrt(g * 2. * a);
    RectangularTank tank;
    tank.length       = 6. * a;
    tank.height       = 4. * a;
    const double wall = -0.5 * tank.length;
    // Martin and Moyce's n² = 2 column, a wide and 2a high (doc/validation.md §3).
    auto sph = make_tank(prm, tank,
                         [&](const Eigen::Vector2d &p) { return p[0] < wall + a && p[1] < 2. * a; });
    double error = 0;
    run_through_martin_moyce(*sph, a, wall, g, [&](double T, double z, double Z) {
      error += std::abs(z - Z) / martin_moyce_T.size();
      row("dam_break_front_Z_at_T=" + std::to_string(T).substr(0, 4), z);
    });
    row("dam_break_mean_abs_dZ", error);
  }
  {
    const double    depth = 0.2, rho0 = 1000., g = seiche::physical_constants::gravity;
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing  = 0.01;
    prm.speed_of_sound    = 10. * std::sqrt(g * depth);
    prm.density_diffusion = DensityDiffusion::fourtakas;
    RectangularTank tank;
    tank.length = 0.3;
    tank.height = 0.3;
    auto sph = make_tank(prm, tank, [&](const Eigen::Vector2d &p) { return p[1] < depth; });
    sph->advance_to(3.);
    const double surface = ElevationProbe<2>(Eigen::Vector2d(0., 0.), 0.3).measure(*sph);
    row("still_water_surface_m", surface);
    for (const double z : {0.05, 0.1, 0.15})
      {
        const double p = PressureProbe<2>(Eigen::Vector2d(0., z)).measure(*sph);
        row("still_water_p_Pa_at_z=" + std::to_string(z).substr(0, 4), p);
        row("still_water_p_error_over_rho_g_d_at_z=" + std::to_string(z).substr(0, 4),
            (p - rho0 * g * (surface - z)) / (rho0 * g * depth));
      }
  }
}
