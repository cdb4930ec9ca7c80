// A flexible cantilever in the multibody system. The superelement is built here, independently
// of the mbd code: a 3-D Euler–Bernoulli frame-element model of the 304 steel cantilever of
// validation.md §5 (0.1 × 0.02 × 0.005 m), root and tip as the two interfaces, reduced by
// Craig–Bampton (T = [I 0; Ψ Φ], Ψ = −K_ii⁻¹K_ib, Φ mass-normalised fixed-interface modes).
// References: the full model's static tip deflection (= F L³/(3EI), exact for cubic elements),
// its root bending stress F L (h/2)/I, its first clamped frequency, and the rigid-body inertia.
#include <seiche/mbd/forces/external_wrench.h>
#include <seiche/mbd/generalized_alpha_integrator.h>
#include <seiche/mbd/joints/fixed_joint.h>
#include <seiche/mbd/static_equilibrium.h>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace seiche::mbd;

namespace
{
  constexpr double E = 198.5e9, nu = 0.294, rho = 7900;
  constexpr double L = 0.1, b = 0.02, h = 0.005;
  constexpr double A = b * h, Iy = b * h * h * h / 12, Iz = h * b * b * b / 12;
  constexpr unsigned n_elements = 20;

  struct BeamModel
  {
    Eigen::MatrixXd K, M;
  };

  /// Frame element along x, DOFs per node (u, v, w, θx, θy, θz) (Przemieniecki 1968).
  BeamModel assemble_beam()
  {
    const unsigned n = 6 * (n_elements + 1);
    BeamModel      m{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
    const double   l = L / n_elements, G = E / (2 * (1 + nu));
    const double   J = b * h * h * h / 3 * (1 - 0.63 * h / b);
    for (unsigned e = 0; e < n_elements; ++e)
      {
        Eigen::Matrix<double, 12, 12> k = Eigen::Matrix<double, 12, 12>::Zero();
        Eigen::Matrix<double, 12, 12> mm = Eigen::Matrix<double, 12, 12>::Zero();
        const auto add2 = [](auto &mat, int i, int j, const Eigen::Matrix2d &blk) {
          const int idx[2] = {i, j};
          for (int a = 0; a < 2; ++a)
            for (int c = 0; c < 2; ++c)
              mat(idx[a], idx[c]) += blk(a, c);
        };
        const auto add4 = [](auto &mat, const std::array<int, 4> &idx, const Eigen::Matrix4d &blk) {
          for (int a = 0; a < 4; ++a)
            for (int c = 0; c < 4; ++c)
              mat(idx[a], idx[c]) += blk(a, c);
        };
        Eigen::Matrix2d bar;
        bar << 1, -1, -1, 1;
        Eigen::Matrix2d bar_mass;
        bar_mass << 2, 1, 1, 2;
        add2(k, 0, 6, E * A / l * bar);
        add2(k, 3, 9, G * J / l * bar);
        add2(mm, 0, 6, rho * A * l / 6 * bar_mass);
        add2(mm, 3, 9, rho * (Iy + Iz) * l / 6 * bar_mass);
        Eigen::Matrix4d kb, mb;
        kb << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l,
          6 * l, 2 * l * l, -6 * l, 4 * l * l;
        mb << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156,
          -22 * l, -13 * l, -3 * l * l, -22 * l, 4 * l * l;
        // x–y plane: (v, θz); x–z plane: (w, −θy), the sign flip of the rotation.
        add4(k, {1, 5, 7, 11}, E * Iz / (l * l * l) * kb);
        add4(mm, {1, 5, 7, 11}, rho * A * l / 420 * mb);
        const Eigen::Vector4d s(1, -1, 1, -1);
        add4(k, {2, 4, 8, 10}, E * Iy / (l * l * l) * s.asDiagonal() * kb * s.asDiagonal());
        add4(mm, {2, 4, 8, 10}, rho * A * l / 420 * s.asDiagonal() * mb * s.asDiagonal());
        m.K.block<12, 12>(6 * e, 6 * e) += k;
        m.M.block<12, 12>(6 * e, 6 * e) += mm;
      }
    return m;
  }

  /// Bending stress σ_xx at the root's top fibre (z = h/2) for the displacement vector u:
  /// −E z w″(0), w″ from the cubic interpolation of the first element with slope −θy.
  double root_stress(const Eigen::VectorXd &u)
  {
    const double l   = L / n_elements;
    const double wpp = 6 * (u(8) - u(2)) / (l * l) + (4 * u(4) + 2 * u(10)) / l;
    return -E * 0.5 * h * wpp;
  }

  /// Craig–Bampton reduction with root (node 0) and tip (last node) as interfaces.
  seiche::io::SuperelementData reduce(const BeamModel &beam, const unsigned k)
  {
    const unsigned   n = beam.K.rows();
    std::vector<int> boundary, interior;
    for (unsigned i = 0; i < n; ++i)
      (i < 6 || i >= n - 6 ? boundary : interior).push_back(i);
    const auto pick = [](const Eigen::MatrixXd &X, const std::vector<int> &r,
                         const std::vector<int> &c) {
      Eigen::MatrixXd Y(r.size(), c.size());
      for (std::size_t i = 0; i < r.size(); ++i)
        for (std::size_t j = 0; j < c.size(); ++j)
          Y(i, j) = X(r[i], c[j]);
      return Y;
    };
    const Eigen::MatrixXd Kii = pick(beam.K, interior, interior);
    const Eigen::MatrixXd Kib = pick(beam.K, interior, boundary);
    const Eigen::MatrixXd Mii = pick(beam.M, interior, interior);
    const Eigen::MatrixXd Psi = -Kii.ldlt().solve(Kib);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(Kii, Mii);
    const Eigen::MatrixXd Phi = eig.eigenvectors().leftCols(k);

    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, 12 + k);
    for (int j = 0; j < 12; ++j)
      T(boundary[j], j) = 1;
    for (std::size_t i = 0; i < interior.size(); ++i)
      {
        T.row(interior[i]).head(12) = Psi.row(i);
        T.row(interior[i]).tail(k)  = Phi.row(i);
      }
    seiche::io::SuperelementData d;
    d.mass      = T.transpose() * beam.M * T;
    d.stiffness = T.transpose() * beam.K * T;
    d.interface_positions << 0, 0, 0, L, 0, 0;
    d.modal_frequencies_Hz = eig.eigenvalues().head(k).cwiseSqrt() / (2 * M_PI);
    d.hotspot_positions    = Eigen::RowVector3d(0, 0, 0.5 * h);
    d.hotspot_stress_modes = Eigen::MatrixXd::Zero(6, 12 + k);
    for (unsigned j = 0; j < 12 + k; ++j)
      d.hotspot_stress_modes(0, j) = root_stress(T.col(j));
    d.total_mass     = rho * A * L;
    d.center_of_mass = Eigen::Vector3d(0.5 * L, 0, 0);
    d.coupling       = "rigid";
    return d;
  }

  struct Cantilever
  {
    MultibodySystem system;
    FlexibleBody   *beam;
    ExternalWrench *load;

    explicit Cantilever(const seiche::io::SuperelementData &data)
    {
      system.set_gravity(Eigen::Vector3d::Zero());
      beam = &system.add_flexible_body("cantilever", data, 0.0, {0, 0, 0},
                                       Eigen::Quaterniond::Identity());
      system.add_constraint<FixedJoint>("clamp", system.ground().marker({0, 0, 0}),
                                        beam->interface_marker(0));
      load = &system.add_force<ExternalWrench>("tip load", beam->interface_marker(1));
    }

    double tip_deflection() const
    {
      return beam->marker_kinematics(beam->interface_marker(1)).position.z();
    }
  };
} // namespace

TEST(FlexibleBody, RigidInertiaFollowsFromTheReducedMassMatrix)
{
  const auto   data = reduce(assemble_beam(), 4);
  FlexibleBody body("free beam", data, 0.0);
  const double m    = rho * A * L;
  EXPECT_NEAR(body.total_mass(), m, 1e-12 * m);
  EXPECT_NEAR((body.center_of_mass_world() - Eigen::Vector3d(0.5 * L, 0, 0)).norm(), 0, 1e-12);
  // Rotation about z at the root: ∫ρA x² dx = m L²/3 (no rotary inertia in these elements).
  EXPECT_NEAR(body.mass_matrix()(5, 5), m * L * L / 3, 1e-9 * m * L * L);
}

TEST(FlexibleBody, StaticTipLoadReproducesTheFullModel)
{
  const double F = 10.0;
  for (const unsigned k : {0u, 4u})
    {
      Cantilever c(reduce(assemble_beam(), k));
      c.load->set({0, 0, F}, Eigen::Vector3d::Zero());
      solve_static_equilibrium(c.system, 0.0);
      const double delta = F * L * L * L / (3 * E * Iy);
      EXPECT_NEAR(c.tip_deflection(), delta, 1e-8 * delta) << "k = " << k;
      const double sigma = F * L * 0.5 * h / Iy;
      EXPECT_NEAR(c.beam->max_hotspot_von_mises(), sigma, 1e-6 * sigma) << "k = " << k;
      EXPECT_LT(c.beam->hotspot_stress(0)(0), 0.0) << "the top fibre is in compression";
    }
}

TEST(FlexibleBody, FreeVibrationAtTheFirstFrequencyOfTheFullModel)
{
  const BeamModel beam = assemble_beam();
  // Full-model reference: first bending frequency with the root clamped.
  const unsigned  n   = beam.K.rows();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> full(
    beam.K.bottomRightCorner(n - 6, n - 6), beam.M.bottomRightCorner(n - 6, n - 6));
  const double f_full = std::sqrt(full.eigenvalues()(0)) / (2 * M_PI);
  // Euler–Bernoulli: (1.8751²/2π) √(EI/(ρA L⁴)) = 405 Hz, to the discretisation error.
  EXPECT_NEAR(f_full, 1.8751 * 1.8751 / (2 * M_PI) * std::sqrt(E * Iy / (rho * A * L * L * L * L)),
              1e-3 * f_full);

  const auto data = reduce(beam, 4);
  Cantilever c(data);
  // Start from the reduced model's first mode shape (bottom held): a single-frequency swing.
  const Eigen::MatrixXd                                           Mee = c.beam->mass_matrix().bottomRightCorner(10, 10);
  const Eigen::MatrixXd                                           Kee = data.stiffness.bottomRightCorner(10, 10);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> reduced(Kee, Mee);
  c.system.number_unknowns();
  c.beam->configuration.elastic = 1e-5 / reduced.eigenvectors()(2, 0) * reduced.eigenvectors().col(0);

  IntegratorSettings s;
  s.rho_infinity = 1.0;
  s.time_step    = 1.0 / (f_full * 400);
  GeneralizedAlphaIntegrator integrator(c.system, s);
  integrator.initialize(0.0);
  std::vector<double> crossings;
  double              w_prev = c.tip_deflection();
  const double        E0     = c.system.energy().total();
  while (integrator.time() < 6.0 / f_full)
    {
      integrator.step();
      const double w = c.tip_deflection();
      if ((w_prev > 0) != (w > 0))
        crossings.push_back(integrator.time() - s.time_step * w / (w - w_prev));
      w_prev = w;
    }
  ASSERT_GE(crossings.size(), 8u);
  const double f = 0.5 * (crossings.size() - 1) / (crossings.back() - crossings.front());
  EXPECT_NEAR(f, f_full, 1e-3 * f_full);
  EXPECT_NEAR(c.system.energy().total(), E0, 1e-6 * E0);
}
