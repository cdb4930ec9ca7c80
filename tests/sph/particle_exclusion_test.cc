// Particle exclusion (DualSPHysics "particles excluded", RhopOut/PosOut): a fluid particle that
// leaves the domain box, or that penetrates a wall, is removed from the run and counted, and
// its mass stays in the books (mass in the run + excluded mass = initial mass, exactly); with a
// zero limit the first such particle stops the run with the time and the reason.
#include <seiche/base/physical_constants.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <gtest/gtest.h>

using namespace seiche::sph;

namespace
{
  // Coarse water, Δx = 2 cm, with the given exclusion limit.
  FluidParameters coarse_parameters(const double limit)
  {
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing      = 0.02;
    prm.speed_of_sound        = 10.;
    prm.max_excluded_fraction = limit;
    return prm;
  }

  RectangularTank tank_of_height(const double height)
  {
    RectangularTank tank;
    tank.length = 0.2;
    tank.height = height;
    return tank;
  }

  // Still water in a small tank plus one lone fluid particle below it (the tank has no
  // containment box, so only the domain guard sees it), 4 cm above the domain's floor.
  std::unique_ptr<WeaklyCompressibleSPH<2>> tank_with_a_falling_particle(const double limit)
  {
    const FluidParameters prm       = coarse_parameters(limit);
    auto                  particles = generate_tank_particles<2>(tank_of_height(0.2), prm, 0.1);
    particles.fluid_positions.emplace_back(0., -0.16);
    particles.fluid_densities.push_back(prm.reference_density);
    auto sph = std::make_unique<WeaklyCompressibleSPH<2>>(prm);
    sph->add_fluid(particles.fluid_positions, particles.fluid_densities, particles.particle_mass);
    sph->add_wall_body(DynamicBoundaryWall<2>("tank", particles.wall_positions, RigidBodyState()),
                       particles.wall_densities, particles.particle_mass);
    sph->set_domain(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.4));
    sph->initialize(0.);
    return sph;
  }

  // Two lone fluid particles falling freely from y = 0.18 and 0.35 m in an empty 0.4 m tank
  // whose containment box (the walls' inner faces as the guard sees them) starts at y = 0.1 m,
  // far above the real bottom: free fall takes the first past 0.1 − 0.5 Δx = 0.09 m at
  // √(2 · 0.09 / g) = 0.135 s, the second at 0.23 s, with no wall particle within reach, so the
  // penetration guard alone sees them.
  std::unique_ptr<WeaklyCompressibleSPH<2>> particles_falling_through_a_face(const double limit)
  {
    const FluidParameters prm       = coarse_parameters(limit);
    const auto            particles = generate_tank_particles<2>(tank_of_height(0.4), prm, 0.1);
    auto       sph       = std::make_unique<WeaklyCompressibleSPH<2>>(prm);
    sph->add_fluid({Eigen::Vector2d(0., 0.18), Eigen::Vector2d(0., 0.35)},
                   {prm.reference_density, prm.reference_density}, particles.particle_mass);
    DynamicBoundaryWall<2> wall("tank", particles.wall_positions, RigidBodyState());
    wall.set_containment(Eigen::AlignedBox2d(Eigen::Vector2d(-0.1, 0.1), Eigen::Vector2d(0.1, 0.5)));
    sph->add_wall_body(std::move(wall), particles.wall_densities, particles.particle_mass);
    sph->set_domain(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.6));
    sph->initialize(0.);
    return sph;
  }
} // namespace

TEST(ParticleExclusion, PenetratingAWallIsCountedAndMassAccountedFor)
{
  auto         sph   = particles_falling_through_a_face(0.6); // one of the two may go
  const double mass0 = sph->total_fluid_mass();
  sph->advance_to(0.2);
  const ExcludedParticles &ex = sph->excluded_particles();
  EXPECT_EQ(ex.penetration, 1u);
  EXPECT_EQ(ex.domain + ex.density, 0u);
  EXPECT_EQ(sph->n_fluid_particles(), 1u);
  EXPECT_DOUBLE_EQ(sph->total_fluid_mass() + ex.mass, mass0);
  EXPECT_NE(ex.last_reason.find("penetrated a wall of 'tank'"), std::string::npos) << ex.last_reason;
  EXPECT_NEAR(ex.last_time, std::sqrt(2. * 0.09 / seiche::physical_constants::gravity), 0.01);
}

TEST(ParticleExclusion, ZeroLimitStopsAtTheFirstPenetration)
{
  auto sph = particles_falling_through_a_face(0.);
  try
    {
      sph->advance_to(0.2);
      FAIL() << "the run should have stopped";
    }
  catch (const SimulationStopped &stop)
    {
      EXPECT_NEAR(stop.time, std::sqrt(2. * 0.09 / seiche::physical_constants::gravity), 0.01);
      EXPECT_NE(stop.reason.find("1 for penetrating a wall"), std::string::npos) << stop.reason;
    }
}

TEST(ParticleExclusion, LeavingTheDomainIsCountedAndMassAccountedFor)
{
  auto              sph   = tank_with_a_falling_particle(0.05);
  const double      mass0 = sph->total_fluid_mass();
  const std::size_t n0    = sph->n_fluid_particles();
  sph->advance_to(0.2); // the particle falls 4 cm in 0.09 s
  const ExcludedParticles &ex = sph->excluded_particles();
  EXPECT_EQ(ex.domain, 1u);
  EXPECT_EQ(ex.density, 0u);
  EXPECT_EQ(sph->n_fluid_particles(), n0 - 1);
  EXPECT_DOUBLE_EQ(sph->total_fluid_mass() + ex.mass, mass0);
  EXPECT_NE(ex.last_reason.find("left the domain"), std::string::npos) << ex.last_reason;
  EXPECT_GT(ex.last_time, 0.05);
}

TEST(ParticleExclusion, ZeroLimitStopsAtTheFirstExcludedParticle)
{
  auto sph = tank_with_a_falling_particle(0.);
  try
    {
      sph->advance_to(0.2);
      FAIL() << "the run should have stopped";
    }
  catch (const SimulationStopped &stop)
    {
      EXPECT_GT(stop.time, 0.05);
      EXPECT_LT(stop.time, 0.2);
      EXPECT_NE(stop.reason.find("excluded"), std::string::npos) << stop.reason;
      EXPECT_NE(stop.reason.find("leaving the domain"), std::string::npos) << stop.reason;
    }
}
