// Added mass and coupling stability (doc/validation.md §7): a 2-D tank of water on a vertical
// spring oscillates at ω = √(k / (m_tank + m_water)), the water moving with the tank in heave.
// Explicit staggering has a critical mass ratio (Causin, Gerbeau and Nobile 2005; Förster, Wall
// and Ramm 2007). For an incompressible fluid a one-window lag,
// m_tank ẍ_n = −k x_n − m_water ẍ_{n−1}, amplifies by m_water / m_tank per window; the weakly compressible water instead couples
// through its acoustic column (stiffness ≈ m_water (π c0 / 2d)²), and the lag destabilises that
// interface oscillation, ω_f = (π c0 / 2d) √(m_water / m_tank), once ω_f H is of order one.
// Here c0 = 20 m/s, d = 0.08 m: ω_f H = 393 H √(m_water / m_tank). Measured limits (Δx 10 mm,
// Δt_mbd 1 ms): with H = 1 ms the explicit scheme is stable at m_water/m_tank = 8 and fails at
// 20, where the iterated scheme (tolerance 1e-4) fails too; with H = 5 ms (ω_f H = 5.6 at 8)
// the explicit scheme fails and the iterated one, which has no lag, is stable.
#include <seiche/base/physical_constants.h>
#include <seiche/coupling/co_simulation_driver.h>
#include <seiche/mbd/forces/spring_damper.h>
#include <seiche/mbd/joints/prismatic_joint.h>
#include <seiche/sph/tank_fluid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace seiche;

namespace
{
  constexpr double length = 0.1, height = 0.12, depth = 0.08, breadth = 0.1;
  constexpr double water_mass = 1000 * length * depth * breadth; // 0.8 kg
  constexpr double frequency  = 3.0;                             // Hz, target

  struct HeaveResult
  {
    double measured_frequency = 0, expected_frequency = 0;
    double amplitude_growth   = 0; ///< largest |z − z_eq| late / early
    bool   failed             = false;
    double mean_iterations    = 0, max_residual = 0;
  };

  HeaveResult run_heave(const double tank_mass, const coupling::CouplingScheme scheme,
                        const double duration, const double exchange_interval = 1e-3)
  {
    mbd::MultibodySystem system;
    const double         m_total = tank_mass + water_mass;
    const double         k       = std::pow(2 * M_PI * frequency, 2) * m_total;
    mbd::RigidBody &tank = system.add_rigid_body("tank", tank_mass,
                                                 Eigen::Matrix3d::Identity() * 0.01 * tank_mass,
                                                 Eigen::Vector3d::Zero());
    system.add_constraint<mbd::PrismaticJoint>("heave guide",
                                               system.ground().marker_at_world({0, 0, 0}),
                                               tank.marker_at_world({0, 0, 0}));
    system.add_force<mbd::SpringDamper>("spring", system.ground().marker_at_world({0, 0, -1}),
                                        tank.marker_at_world({0, 0, 0}), k, 0.0,
                                        1 + m_total * physical_constants::gravity / k);
    auto &load  = system.add_force<mbd::ExternalWrench>("fluid", tank.marker_at_world({0, 0, 0}));
    auto &pulse = system.add_force<mbd::ExternalWrench>("pulse", tank.marker_at_world({0, 0, 0}));

    mbd::IntegratorSettings is;
    is.time_step    = 1e-3;
    is.rho_infinity = 0.9;
    mbd::GeneralizedAlphaIntegrator integrator(system, is);
    const coupling::CoupledBody     body(tank.marker_at_world({0, 0, 0}), load);

    sph::FluidParameters fp = sph::FluidParameters::dbc_set();
    fp.particle_spacing = 0.01;
    fp.speed_of_sound   = 20;
    fp.breadth          = breadth;
    sph::RectangularTank rt;
    rt.length = length, rt.breadth = breadth, rt.height = height;
    sph::WeaklyCompressibleSPH<2> fluid(fp);
    const unsigned wall = sph::add_tank_fluid<2>(
      fluid, rt, depth, body.state(),
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.2, -1, -0.2), Eigen::Vector3d(0.2, 1, 0.4)));

    coupling::CouplingSettings cs;
    cs.multibody_time_step = 1e-3;
    cs.exchange_interval   = exchange_interval;
    cs.scheme                                     = scheme;
    cs.settling_time                              = 0.3;
    cs.settling_average                           = 0.1;
    cs.tolerance                                  = 1e-4;
    cs.moment_length                              = length;
    coupling::CoSimulationDriver<2> driver(fluid, wall, system, integrator, body, cs);
    driver.start();
    const double z_eq = tank.configuration.position.z();

    // A half-sine force pulse of 50 ms sets the tank moving by about a millimetre.
    const double tau = 0.05, f0 = 0.6 * m_total;
    const auto   set_pulse = [&](const double t) {
      pulse.set(Eigen::Vector3d(0, 0, t < tau ? f0 * std::sin(M_PI * t / tau) : 0.),
                Eigen::Vector3d::Zero());
    };
    std::vector<double> times, z;
    coupling::CouplingObserver obs;
    obs.begin_pass      = [&]() { set_pulse(driver.time()); };
    obs.multibody_step  = [&](const double t) { set_pulse(t); };
    obs.window_accepted = [&](const coupling::WindowReport &w) {
      times.push_back(w.end);
      z.push_back(tank.configuration.position.z() - z_eq);
    };

    HeaveResult r;
    r.expected_frequency = frequency;
    try
      {
        while (driver.time() < duration)
          {
            driver.advance_window(obs);
            if (std::abs(z.back()) > 0.02)
              throw std::runtime_error("diverged");
          }
      }
    catch (const std::exception &e)
      {
        r.failed = true;
      }
    r.mean_iterations = double(driver.total_iterations()) / std::max(1u, driver.n_windows());
    r.max_residual    = driver.max_residual();

    double early = 0, late = 0;
    for (std::size_t i = 0; i < z.size(); ++i)
      if (times[i] < 0.3)
        early = std::max(early, std::abs(z[i]));
      else
        late = std::max(late, std::abs(z[i]));
    r.amplitude_growth = late / std::max(early, 1e-12);
    if (r.failed)
      r.amplitude_growth = std::max(r.amplitude_growth, 1e3);

    // Mean period from the upward zero crossings after the pulse.
    std::vector<double> crossings;
    for (std::size_t i = 1; i < z.size(); ++i)
      if (times[i] > tau + 0.02 && z[i - 1] < 0 && z[i] >= 0)
        crossings.push_back(times[i - 1] + (times[i] - times[i - 1]) * (-z[i - 1]) / (z[i] - z[i - 1]));
    if (crossings.size() >= 2)
      r.measured_frequency = (crossings.size() - 1) / (crossings.back() - crossings.front());
    return r;
  }
} // namespace

TEST(HeaveSpring, ExplicitStableForAHeavyTank)
{
  // m_water / m_tank = 0.25: explicit staggering is stable.
  const HeaveResult r = run_heave(4 * water_mass, coupling::CouplingScheme::explicit_staggered, 1.3);
  std::cout << "explicit, m_water/m_tank = 0.25: f = " << r.measured_frequency << " Hz (theory "
            << r.expected_frequency << "), growth " << r.amplitude_growth << std::endl;
  ASSERT_FALSE(r.failed);
  EXPECT_LT(r.amplitude_growth, 1.5);
  EXPECT_NEAR(r.measured_frequency, r.expected_frequency, 0.03 * r.expected_frequency);
}

TEST(HeaveSpring, LightTankExplicitDivergesIteratedIsStable)
{
  // m_water / m_tank = 8 with a 5 ms window: ω_f H = 5.6, beyond the explicit scheme's limit.
  const HeaveResult e =
    run_heave(0.125 * water_mass, coupling::CouplingScheme::explicit_staggered, 0.6, 5e-3);
  std::cout << "explicit, m_water/m_tank = 8: growth " << e.amplitude_growth
            << (e.failed ? " (stopped)" : "") << std::endl;
  EXPECT_GT(e.amplitude_growth, 10.);

  const HeaveResult i = run_heave(0.125 * water_mass, coupling::CouplingScheme::iterated, 1.3, 5e-3);
  std::cout << "iterated, m_water/m_tank = 8: f = " << i.measured_frequency << " Hz (theory "
            << i.expected_frequency << "), growth " << i.amplitude_growth << ", "
            << i.mean_iterations << " passes per window, max residual " << i.max_residual
            << std::endl;
  ASSERT_FALSE(i.failed);
  EXPECT_LT(i.amplitude_growth, 1.5);
  EXPECT_NEAR(i.measured_frequency, i.expected_frequency, 0.03 * i.expected_frequency);
}
