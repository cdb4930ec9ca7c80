// Craig–Bampton basis of the validation.md §5 cantilever (root and tip as the two interfaces):
// checks that hold by theory, against full FE solutions under other boundary conditions.
#include <seiche/fe/von_mises.h>
#include <seiche/io/superelement_file.h>
#include <seiche/reduction/craig_bampton_basis.h>
#include <seiche/reduction/reduced_model.h>
#include <seiche/reduction/superelement_cache.h>

#include <deal.II/base/hdf5.h>
#include <deal.II/lac/full_matrix.h>

#include <gtest/gtest.h>

#include "cantilever.h"

#include <cmath>
#include <filesystem>
#include <iostream>

using namespace seiche;
using reduction::CraigBamptonBasis;
using reduction::CraigBamptonParameters;

namespace
{
  constexpr unsigned int k_max = 8;

  fe::ElasticityProblem<3>::Settings fe_settings()
  {
    fe::ElasticityProblem<3>::Settings s;
    s.degree                     = 2;
    s.relative_tolerance         = 1e-12;
    s.load_introduction_distance = 0.01; // the stress next to a rigid coupling is singular
    return s;
  }

  class Cantilever : public testing::Test
  {
  protected:
    static void SetUpTestSuite()
    {
      groups = test::make_cantilever(tria);
      CraigBamptonParameters p;
      p.n_modes                 = k_max;
      p.n_reference_frequencies = 6;
      basis = std::make_unique<CraigBamptonBasis>(tria, groups, fe::IsotropicElasticMaterial(),
                                                  fe_settings(), p);
      basis->run();
    }
    static void TearDownTestSuite() { basis.reset(); }

    /// Max von Mises over the hot spots of the stress Σ q_j σ_j.
    static double hotspot_peak(const Eigen::VectorXd &q)
    {
      double peak = 0;
      for (const auto &h : basis->hot_spots())
        {
          const Eigen::VectorXd s = h.stress_modes * q;
          peak = std::max(peak, fe::von_mises({{s[0], s[1], s[2], s[3], s[4], s[5]}}));
        }
      return peak;
    }

    static dealii::Triangulation<3>           tria;
    static fe::PhysicalGroups                 groups;
    static std::unique_ptr<CraigBamptonBasis> basis;
  };
  dealii::Triangulation<3>           Cantilever::tria;
  fe::PhysicalGroups                 Cantilever::groups;
  std::unique_ptr<CraigBamptonBasis> Cantilever::basis;
} // namespace

// Static response to unit interface loads is exact for any k (the Guyan part, validation.md §5):
// compared with a direct FE solve, bottom clamped and the load through a rigid coupling on top.
TEST_F(Cantilever, StaticResponseToInterfaceLoadsIsExact)
{
  fe::ElasticityProblem<3> direct(tria, groups, fe::IsotropicElasticMaterial(), fe_settings());
  fe::Support              clamp;
  clamp.surface = "bottom_load";
  direct.setup_system({clamp}, {"top_load"});
  direct.assemble_system();
  for (unsigned int j = 0; j < 6; ++j)
    {
      fe::LoadCase load;
      load.name = "unit " + std::to_string(j);
      fe::RemoteLoad remote;
      remote.surface = "top_load";
      (j < 3 ? remote.force : remote.moment)[j % 3] = 1.0;
      load.remote_loads = {remote};
      const fe::StaticSolution solution = direct.solve(load);

      const Eigen::VectorXd q = basis->unit_load_coordinates(1, j);
      const auto           &u = solution.coupling_motions.at("top_load");
      Eigen::Matrix<double, 6, 1> u_direct;
      for (unsigned int c = 0; c < 6; ++c)
        u_direct[c] = u[c];
      const double error = (q.segment<6>(6) - u_direct).norm() / u_direct.norm();
      EXPECT_LT(error, 1e-6) << "load " << j;
      EXPECT_LT(std::abs(hotspot_peak(q) - solution.peak_body.von_mises) /
                  solution.peak_body.von_mises,
                1e-4)
        << "load " << j;
    }
}

// A free Craig–Bampton model has exactly six (numerically) zero eigenvalues.
TEST_F(Cantilever, FreeSuperelementHasSixRigidBodyModes)
{
  const Eigen::VectorXd lambda =
    reduction::free_eigenvalues(basis->reduced_stiffness(), basis->reduced_mass());
  const double first_flexible = lambda[6];
  for (unsigned int j = 0; j < 6; ++j)
    EXPECT_LT(std::abs(lambda[j]), 1e-8 * first_flexible) << "eigenvalue " << j;
  EXPECT_GT(first_flexible, 0);
}

// Rigid motion of both interfaces: rigid displacement everywhere and zero stress through the
// stress modes, at the hot spots and over the full field.
TEST_F(Cantilever, RigidInterfaceMotionGivesZeroStress)
{
  const Eigen::MatrixXd R =
    reduction::rigid_vectors(basis->interface_positions(), Eigen::Vector3d(0.03, -0.01, 0.02), k_max);
  const auto data = basis->superelement();
  // Stress scale: a unit interface rotation of one interface with the other held.
  const double scale = (data.field_stress_modes.col(4)).cwiseAbs().maxCoeff();
  for (unsigned int r = 0; r < 6; ++r)
    {
      // Round-off of the constraint modes (K_ii has a condition number near 1e9 here).
      EXPECT_LT((data.field_stress_modes * R.col(r)).cwiseAbs().maxCoeff(), 1e-7 * scale);
      EXPECT_LT((data.hotspot_stress_modes * R.col(r)).cwiseAbs().maxCoeff(), 1e-7 * scale);
      EXPECT_LT((data.stiffness * R.col(r)).norm(), 1e-8 * data.stiffness.norm());
    }
}

// Rigid-body inertia from M̂ and the rigid vectors equals the box's.
TEST_F(Cantilever, InertiaInvariantsAreThoseOfTheBox)
{
  const auto   data = basis->superelement();
  const double rho  = fe::IsotropicElasticMaterial().density;
  const double m    = rho * test::length * test::width * test::thickness;
  // Exact up to the solve accuracy of the constraint modes, which reproduce the rigid motions.
  EXPECT_NEAR(data.total_mass / m, 1.0, 1e-9);
  EXPECT_LT((data.center_of_mass - Eigen::Vector3d(test::length, test::width, test::thickness) / 2)
              .norm(),
            1e-10);
  const double a = test::length, b = test::width, c = test::thickness;
  const Eigen::Vector3d J(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12);
  EXPECT_LT((data.inertia_about_center_of_mass - Eigen::Matrix3d(J.asDiagonal())).norm(), 1e-8 * J.norm());
}

// Interlacing: frequencies of the reduced model under other boundary conditions than the
// basis's converge to the full model's from above as k grows (validation.md §5). With
// T_k the first 12 + k columns of T_8, one basis gives every k. Beam theory puts the error of
// the first fixed–free frequency at ≈ 4.8e-3 for k = 0, 3.5e-4 for k = 1 and 5.4e-6 for k = 4;
// tolerance: a factor 3 around the k = 0 value (the 3-D cell with a rigid tip face is not a
// beam), below 1e-4 from k = 4 on, and 1e-9 relative slack for "from above". Free–free has no
// beam-theory figure here (clamped–clamped modes represent a free–free beam poorly): it must
// converge from above and gain at least a factor 10 from k = 0 to k = 8.
TEST_F(Cantilever, FrequenciesConvergeFromAbove)
{
  const auto &ref = basis->reference_frequencies();
  ASSERT_EQ(ref.full_fixed_free.size(), 6u);
  ASSERT_EQ(ref.full_free.size(), 6u);
  for (const bool bottom_held : {true, false})
    {
      const auto &full = bottom_held ? ref.full_fixed_free : ref.full_free;
      std::vector<double> previous(6, std::numeric_limits<double>::infinity());
      double              error_guyan = 0;
      for (const unsigned int k : {0u, 1u, 2u, 4u, 8u})
        {
          const unsigned int n = 12 + k;
          const auto f = reduction::reduced_frequencies_Hz(basis->reduced_stiffness().topLeftCorner(n, n),
                                                           basis->reduced_mass().topLeftCorner(n, n),
                                                           bottom_held, 6);
          const unsigned int n_check = std::min<std::size_t>(f.size(), 3);
          for (unsigned int j = 0; j < n_check; ++j)
            {
              EXPECT_GE(f[j], full[j] * (1 - 1e-9)) << "k = " << k << ", mode " << j;
              EXPECT_LE(f[j], previous[j] * (1 + 1e-9)) << "k = " << k << ", mode " << j;
              previous[j] = f[j];
            }
          const double error = f[0] / full[0] - 1;
          std::cout << (bottom_held ? "fixed-free" : "free-free") << " k = " << k
                    << ": f1 = " << f[0] << " Hz (full " << full[0] << " Hz), error " << error
                    << std::endl;
          if (bottom_held && k == 0)
            {
              EXPECT_GT(error, 4.8e-3 / 3);
              EXPECT_LT(error, 4.8e-3 * 3);
            }
          if (bottom_held && k >= 4)
            EXPECT_LT(error, 1e-4) << "fixed-free, k = " << k;
          if (k == 0)
            error_guyan = error;
          if (!bottom_held && k == 8)
            EXPECT_LT(error, 0.1 * error_guyan) << "free-free, k = 8";
        }
    }
  // The full model itself: first bending frequency of the Timoshenko cantilever, thin
  // direction, f = (1.8751²/2π) √(EI/(ρ A L⁴)), within 3 % (shear and the 3-D root).
  const fe::IsotropicElasticMaterial steel;
  const double f_beam = 1.8751 * 1.8751 / (2 * M_PI) *
                        std::sqrt(steel.youngs_modulus * test::thickness * test::thickness /
                                  (12 * steel.density * std::pow(test::length, 4)));
  EXPECT_NEAR(ref.full_fixed_free[0] / f_beam, 1.0, 0.03);
}

// The file holds what was computed, in the documented layout: through the io reader
// (HDF5 C API) and through deal.II's HDF5 wrappers (row-major datasets).
TEST_F(Cantilever, SuperelementFileRoundTrip)
{
  const auto dir = std::filesystem::temp_directory_path() / "seiche_reduction_round_trip";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "cantilever.h5";
  reduction::InputHash inputs;
  inputs.add("test", "round trip");
  const auto built = reduction::load_or_build_superelement(path, inputs, [] { return basis->superelement(); });
  EXPECT_FALSE(built.reused);

  const io::SuperelementData read = io::read_superelement_file(path, io::FullField::read);
  EXPECT_EQ(read.mass, basis->reduced_mass());
  EXPECT_EQ(read.stiffness, basis->reduced_stiffness());
  EXPECT_EQ(read.modal_frequencies_Hz, basis->modal_frequencies_Hz());
  EXPECT_EQ(read.hotspot_stress_modes, built.data.hotspot_stress_modes);
  EXPECT_EQ(read.field_stress_modes, built.data.field_stress_modes);
  EXPECT_EQ(read.field_cells, built.data.field_cells);
  EXPECT_EQ(read.rigid_flexible_coupling, built.data.rigid_flexible_coupling);
  EXPECT_EQ(read.input_hash, inputs.hex());
  EXPECT_EQ(read.parameters.at("test"), "round trip");
  EXPECT_EQ(read.n_modes(), k_max);

  dealii::HDF5::File file(path.string(), dealii::HDF5::File::FileAccessMode::open);
  const auto mass = file.open_dataset("/reduced/mass").read<dealii::FullMatrix<double>>();
  const auto positions = file.open_dataset("/interface/positions").read<dealii::FullMatrix<double>>();
  ASSERT_EQ(mass.m(), 12 + k_max);
  for (unsigned int i = 0; i < mass.m(); ++i)
    for (unsigned int j = 0; j < mass.n(); ++j)
      EXPECT_EQ(mass(i, j), basis->reduced_mass()(i, j));
  ASSERT_EQ(positions.m(), 2u);
  ASSERT_EQ(positions.n(), 3u);
  EXPECT_NEAR(positions(1, 0), test::length, 1e-15);
  EXPECT_NEAR(positions(0, 1), test::width / 2, 1e-15);
}

// A file made from other inputs (material changed) is rebuilt, not reused; the same inputs
// reuse it without building.
TEST_F(Cantilever, StaleFileIsRebuilt)
{
  const auto dir = std::filesystem::temp_directory_path() / "seiche_reduction_stale";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "cell.h5";

  auto build_with = [&](const double E) {
    fe::IsotropicElasticMaterial material;
    material.youngs_modulus = E;
    CraigBamptonParameters p;
    p.n_modes                 = 2;
    p.n_reference_frequencies = 0;
    CraigBamptonBasis b(tria, groups, material, fe_settings(), p);
    b.run();
    return b.superelement();
  };
  auto inputs_with = [](const double E) {
    reduction::InputHash h;
    h.add("material/youngs_modulus", E);
    h.add("modes", 2.0);
    return h;
  };
  unsigned int builds = 0;
  auto first = reduction::load_or_build_superelement(path, inputs_with(198.5e9), [&] {
    ++builds;
    return build_with(198.5e9);
  });
  auto again = reduction::load_or_build_superelement(path, inputs_with(198.5e9), [&] {
    ++builds;
    return build_with(198.5e9);
  });
  EXPECT_EQ(builds, 1u);
  EXPECT_TRUE(again.reused);
  EXPECT_EQ(again.data.stiffness, first.data.stiffness);

  auto stiffer = reduction::load_or_build_superelement(path, inputs_with(2 * 198.5e9), [&] {
    ++builds;
    return build_with(2 * 198.5e9);
  });
  EXPECT_EQ(builds, 2u);
  EXPECT_FALSE(stiffer.reused);
  EXPECT_EQ(io::read_superelement_hash(path), inputs_with(2 * 198.5e9).hex());
  // Twice the modulus, twice the stiffness: √2 the frequencies.
  EXPECT_NEAR(stiffer.data.modal_frequencies_Hz[0] / first.data.modal_frequencies_Hz[0],
              std::sqrt(2.0), 1e-8);
}

TEST_F(Cantilever, BadInputIsRefused)
{
  auto build = [&](CraigBamptonParameters p) {
    CraigBamptonBasis b(tria, groups, fe::IsotropicElasticMaterial(), fe_settings(), p);
    b.setup_system();
  };
  CraigBamptonParameters too_many;
  too_many.n_modes = basis->n_interior_dofs();
  try
    {
      build(too_many);
      FAIL() << "k above the interior DOFs accepted";
    }
  catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find("Number of modes"), std::string::npos) << e.what();
    }
  CraigBamptonParameters missing;
  missing.top_interface = "top_lod";
  try
    {
      build(missing);
      FAIL() << "missing interface surface accepted";
    }
  catch (const std::exception &e)
    {
      EXPECT_NE(std::string(e.what()).find("top_lod"), std::string::npos) << e.what();
    }
  CraigBamptonParameters averaging;
  averaging.coupling = fe::Coupling::averaging;
  EXPECT_THROW(build(averaging), std::invalid_argument);
}
