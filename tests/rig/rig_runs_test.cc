// The rig module's runs without the executable. The solid run of the rig with rigid cells and
// an influence stress model against statics and the swaying rigid body: at rest each cell
// carries m g / 4, so its hot-spot stress is k_a m g / 4; swaying, the horizontal force of the
// four cells on the jig peaks at m A ω² (jig, tank and cargo move as one rigid body on stiff
// bushings, far below the rig's first mode). Masses from the dimensions (doc/validation.md §1,
// §6). The fluid study's solid comparison is the same run as a solid run set up by hand.
// Bad settings are refused before any work.
#include <seiche/base/physical_constants.h>
#include <seiche/rig/fluid_run.h>
#include <seiche/rig/rig_run.h>
#include <seiche/rig/uncertainty_band.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace seiche;

namespace
{
  constexpr double g = physical_constants::gravity;

  rig::RigParameters reference_rig()
  {
    rig::RigParameters p;
    p.platform.geometry = mbd::StewartGeometry::from_circles(
      0.5, {-10, 10, 110, 130, 230, 250}, 0.3, {-50, 50, 70, 170, 190, 290}, 0.6);
    p.platform.geometry.min_leg_length = 0.55; // the stroke of prm/platform_solid.prm
    p.platform.geometry.max_leg_length = 0.85;
    return p;
  }

  /// Jig 0.95 × 0.30 × 0.02 m steel, closed acrylic tank with 0.02 m walls, water block.
  double supported_mass_from_dimensions()
  {
    const double jig   = 7850 * 0.95 * 0.30 * 0.02;
    const double tank  = 1180 * (0.914 * 0.11 * 0.575 - 0.874 * 0.07 * 0.535);
    const double cargo = 1000 * 0.874 * 0.07 * 0.40125;
    return jig + tank + cargo;
  }

  rig::RigRunSettings sway(const double amplitude, const double periods)
  {
    rig::RigRunSettings s;
    s.rig                   = reference_rig();
    s.schedule              = {0.2, 1.12, 1.0, periods};
    s.motion                = std::make_shared<mbd::HarmonicMotion>(
      std::vector<mbd::HarmonicMotion::Term>{{0, amplitude, s.schedule.period, 0}},
      s.schedule.rest, s.schedule.ramp_periods * s.schedule.period);
    s.stress_model          = {2e4, 5e4};
    s.integrator.time_step  = 2e-3;
    return s;
  }

  /// Keeps the largest horizontal force of the four cells on the jig after the ramp.
  class HorizontalForce : public rig::RigObserver
  {
  public:
    explicit HorizontalForce(const double steady_start)
      : steady_start(steady_start)
    {}
    void sample(const rig::RigSample &s) override
    {
      ++samples;
      double fx = 0;
      for (const auto &w : s.wrench)
        fx += w.force.x();
      if (s.t > steady_start + 0.1)
        peak = std::max(peak, std::abs(fx));
    }
    void finish() override { finished = true; }

    double   steady_start, peak = 0;
    unsigned samples  = 0;
    bool     finished = false;
  };
} // namespace

TEST(RigRuns, StressAtRestIsTheInfluenceOfAQuarterOfTheWeight)
{
  rig::RigRunSettings s = sway(0.0, 0.2);
  const rig::RunResult r = rig::run_solid(s);
  const double         m = supported_mass_from_dimensions();
  EXPECT_TRUE(r.has_stress);
  EXPECT_NEAR(r.supported_mass, m, 1e-9 * m);
  EXPECT_NEAR(r.static_axial, -0.25 * m * g, 1e-9 * m * g);
  // Side forces vanish at rest; the axial quarter of the weight gives the stress.
  EXPECT_NEAR(r.peak_von_mises, s.stress_model.per_axial_force * 0.25 * m * g,
              2e-3 * s.stress_model.per_axial_force * 0.25 * m * g);
  EXPECT_LT(r.peak_side, 1e-3 * m * g);
}

TEST(RigRuns, SwayingForceOnTheJigPeaksAtMassTimesAOmegaSquared)
{
  const double        A = 0.087;
  rig::RigRunSettings s = sway(A, 1.0);
  HorizontalForce     observer(s.schedule.steady_start());
  const rig::RunResult r = rig::run_solid(s, &observer);
  const double m = supported_mass_from_dimensions(), omega = 2 * M_PI / s.schedule.period;
  EXPECT_TRUE(observer.finished);
  EXPECT_EQ(observer.samples, r.multibody_steps + 1); // the start state and every step
  EXPECT_NEAR(observer.peak, m * A * omega * omega, 0.01 * m * A * omega * omega);
  // The judged peak is taken after the ramp, at a time inside the steady part.
  EXPECT_GE(r.peak_time, s.schedule.steady_start());
  EXPECT_LE(r.peak_time, s.schedule.end_time() + 1e-9);
  EXPECT_GE(r.peak_von_mises_with_ramp, r.peak_von_mises);
  EXPECT_NEAR(r.steady_duration, s.schedule.period, 1e-12);
}

TEST(RigRuns, FluidStudysSolidComparisonIsTheSolidRun)
{
  rig::FluidRunSettings f;
  f.rig                          = sway(0.087, 0.5);
  f.tank                         = {0.874, 0.07, 0.535};
  f.fill_ratio                   = 0.75;
  f.coupling.multibody_time_step = 2e-3;
  const rig::RigRunSettings from_study = f.solid_filler();

  rig::RigRunSettings by_hand = sway(0.087, 0.5);
  by_hand.rig.with_cargo      = true;
  by_hand.rig.fill_depth      = 0.75 * 0.535;
  by_hand.rig.cargo_density   = f.fluid.reference_density;
  by_hand.integrator.time_step = 2e-3;
  const double a = rig::run_solid(from_study).peak_von_mises;
  const double b = rig::run_solid(by_hand).peak_von_mises;
  EXPECT_GT(a, 0);
  EXPECT_NEAR(a, b, 1e-12 * b);
}

TEST(RigRuns, UnreachableMotionIsRefusedBeforeAnyWork)
{
  rig::RigRunSettings s = sway(1.5, 1.0); // far beyond the legs' stroke
  EXPECT_THROW(rig::check_motion_reachable(s.rig, *s.motion, s.schedule), std::invalid_argument);
  EXPECT_NO_THROW(rig::check_motion_reachable(s.rig, *sway(0.087, 1).motion, s.schedule));
}

// The reference tank (75 % full) on the swaying rig at Δx = 20 mm, c0 = 20 m/s, with
// Δt_mbd = H = 1 ms.
namespace
{
rig::FluidRunSettings reference_tank_run()
{
  rig::FluidRunSettings f;
  f.rig                          = sway(0.087, 1.0);
  f.tank                         = {0.874, 0.07, 0.535};
  f.fill_ratio                   = 0.75;
  f.fluid.particle_spacing       = 0.02;
  f.fluid.speed_of_sound         = 20;
  f.coupling.multibody_time_step = 1e-3;
  f.coupling.exchange_interval   = 1e-3;
  return f;
}
} // namespace

// The weakly compressible water's standing sound waves: f = c0 / λ with λ = 2L along the
// tank, 2B across it (3-D) and 4d in the depth (closed bottom, open surface). A window longer
// than a tenth of the shortest one's period is refused before any work, in 3-D (the narrow
// breadth: c0 / 2B = 143 Hz at c0 = 20 m/s) but not in the 2-D slice (c0 / 4d = 12.5 Hz).
TEST(RigRuns, ExchangeWindowMustResolveTheWatersAcousticModes)
{
  rig::FluidRunSettings f = reference_tank_run();
  EXPECT_NEAR(rig::water_acoustic_frequency<3>(f.tank, f.depth(), 20.), 20. / 0.14, 1e-9);
  EXPECT_NEAR(rig::water_acoustic_frequency<2>(f.tank, f.depth(), 20.), 20. / (4 * 0.75 * 0.535),
              1e-9);
  const auto poses =
    rig::tank_poses(rig::check_motion_reachable(f.rig.rig, *f.rig.motion, f.rig.schedule));
  rig::BandSettings band;
  f.domain = rig::shared_fluid_domain<3>(f, band, Eigen::Vector3d(0.087, 0, 0));
  try
    {
      rig::validate_fluid_run<3>(f, poses);
      ADD_FAILURE() << "a 1 ms window, 7 per period of c0 / 2B, was accepted in 3-D";
    }
  catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find("Coupling/Exchange interval"), std::string::npos)
        << e.what();
    }
  f.domain = rig::shared_fluid_domain<2>(f, band, Eigen::Vector3d(0.087, 0, 0));
  EXPECT_NO_THROW(rig::validate_fluid_run<2>(f, poses));
  f.coupling.multibody_time_step = f.coupling.exchange_interval = 2.5e-4;
  f.domain = rig::shared_fluid_domain<3>(f, band, Eigen::Vector3d(0.087, 0, 0));
  EXPECT_NO_THROW(rig::validate_fluid_run<3>(f, poses));
}

TEST(RigRuns, TooSmallFluidDomainAndUnitBandRatioAreRefused)
{
  rig::FluidRunSettings f = reference_tank_run();
  const auto poses =
    rig::tank_poses(rig::check_motion_reachable(f.rig.rig, *f.rig.motion, f.rig.schedule));

  // The automatic domain holds the swaying tank; the tank's own inner box does not.
  rig::BandSettings band;
  f.domain = rig::shared_fluid_domain<2>(f, band, Eigen::Vector3d(0.087, 0, 0));
  EXPECT_NO_THROW(rig::validate_fluid_run<2>(f, poses));
  f.domain = Eigen::AlignedBox3d(Eigen::Vector3d(-0.437, -0.035, 0), Eigen::Vector3d(0.437, 0.035, 0.535));
  try
    {
      rig::validate_fluid_run<2>(f, poses);
      ADD_FAILURE() << "a domain smaller than the tank was accepted";
    }
  catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find("Coupling/Fluid domain"), std::string::npos) << e.what();
    }

  band.spacing_ratio = 1.0;
  try
    {
      band.validate();
      ADD_FAILURE() << "a band spacing ratio of 1 was accepted";
    }
  catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find("Band spacing ratio"), std::string::npos) << e.what();
    }
}
