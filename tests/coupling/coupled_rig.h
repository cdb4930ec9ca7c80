// The reference rig (rig::PlatformRig, no cargo) with a coarse 2-D slice of the water,
// co-simulated: shared by the rig tests.
#pragma once

#include <seiche/base/physical_constants.h>
#include <seiche/coupling/co_simulation_driver.h>
#include <seiche/rig/platform_rig.h>
#include <seiche/sph/tank_fluid.h>

#include <memory>

namespace seiche::testing
{
  struct CoupledRig
  {
    static constexpr double length = 0.874, breadth = 0.07, height = 0.535, depth = 0.40125;

    CoupledRig(const double amplitude, const double period, const double rest,
               const double particle_spacing, const coupling::CouplingScheme scheme,
               const bool with_cargo = false)
    {
      rig::RigParameters p;
      // The platform of doc/validation.md §6.
      p.platform.geometry = mbd::StewartGeometry::from_circles(
        0.5, {-10, 10, 110, 130, 230, 250}, 0.3, {-50, 50, 70, 170, 190, 290}, 0.6);
      p.with_cargo = with_cargo;
      p.fill_depth = depth;
      motion       = std::make_shared<mbd::HarmonicMotion>(
        std::vector<mbd::HarmonicMotion::Term>{{0, amplitude, period, 0.0}}, rest, period);
      rig = std::make_unique<rig::PlatformRig>(system, p, motion);
      mbd::IntegratorSettings is;
      is.time_step = 1e-3;
      integrator   = std::make_unique<mbd::GeneralizedAlphaIntegrator>(system, is);
      body         = std::make_unique<coupling::CoupledBody>(
        rig->tank().marker_at_world(Eigen::Vector3d::Zero()), rig->tank_load());

      sph::FluidParameters fp = sph::FluidParameters::dbc_set();
      fp.particle_spacing = particle_spacing;
      fp.speed_of_sound   = 10 * std::sqrt(physical_constants::gravity * depth);
      fp.breadth          = breadth;
      tank.length = length, tank.breadth = breadth, tank.height = height;
      fluid = std::make_unique<sph::WeaklyCompressibleSPH<2>>(fp);
      wall  = sph::add_tank_fluid<2>(
        *fluid, tank, depth, body->state(),
        Eigen::AlignedBox3d(Eigen::Vector3d(-0.7, -1, -0.2), Eigen::Vector3d(0.7, 1, 0.8)));

      coupling::CouplingSettings cs;
      cs.scheme           = scheme;
      cs.settling_time    = 0.5;
      cs.settling_average = 0.2;
      cs.moment_length    = length;
      driver = std::make_unique<coupling::CoSimulationDriver<2>>(*fluid, wall, system, *integrator,
                                                                 *body, cs);
    }

    /// Mass of jig and tank (the rig without the cells and the water).
    double jig_and_tank_mass() { return rig->jig().total_mass() + rig->tank().total_mass(); }

    mbd::MultibodySystem                              system;
    std::shared_ptr<mbd::HarmonicMotion>              motion;
    std::unique_ptr<rig::PlatformRig>                 rig;
    std::unique_ptr<mbd::GeneralizedAlphaIntegrator>  integrator;
    std::unique_ptr<coupling::CoupledBody>            body;
    sph::RectangularTank                              tank;
    std::unique_ptr<sph::WeaklyCompressibleSPH<2>>    fluid;
    unsigned                                          wall = 0;
    std::unique_ptr<coupling::CoSimulationDriver<2>>  driver;
  };
} // namespace seiche::testing
