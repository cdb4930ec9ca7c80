#include <seiche/fe/von_mises.h>
#include <seiche/reduction/craig_bampton_basis.h>
#include <seiche/reduction/reduced_model.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

namespace seiche::reduction
{
  using namespace dealii;

  namespace
  {
    using Clock = std::chrono::steady_clock;
    double seconds_since(const Clock::time_point start)
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }

    /// Value of the unit rigid motion `mode` (0–2 translations, 3–5 rotations about `node`)
    /// of displacement component c at x.
    double rigid_value(const unsigned int mode, const unsigned int c, const Eigen::Vector3d &x,
                       const Eigen::Vector3d &node)
    {
      if (mode < 3)
        return c == mode ? 1.0 : 0.0;
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(mode - 3);
      return axis.cross(x - node)[c];
    }

    SparseMatrix to_eigen(const TrilinosWrappers::SparseMatrix &A)
    {
      std::vector<Eigen::Triplet<double>> entries;
      entries.reserve(A.n_nonzero_elements());
      for (auto it = A.begin(); it != A.end(); ++it)
        if (it->value() != 0)
          entries.emplace_back(it->row(), it->column(), it->value());
      SparseMatrix B(A.m(), A.n());
      B.setFromTriplets(entries.begin(), entries.end());
      return B;
    }

    /// deal.II → VTK vertex order (hexahedra are lexicographic in deal.II).
    unsigned int vtk_vertex(const unsigned int v, const unsigned int n_vertices)
    {
      static const unsigned int hex[8] = {0, 1, 3, 2, 4, 5, 7, 6};
      return n_vertices == 8 ? hex[v] : v;
    }
  } // namespace

  void CraigBamptonParameters::check() const
  {
    if (bottom_interface.empty() || top_interface.empty() || bottom_interface == top_interface)
      throw std::invalid_argument("Craig-Bampton: 'Bottom interface' and 'Top interface' must "
                                  "name two different surfaces (got '" + bottom_interface +
                                  "' and '" + top_interface + "')");
    if (coupling != fe::Coupling::rigid)
      throw std::invalid_argument("Craig-Bampton: 'Coupling' = averaging is not implemented; "
                                  "use rigid");
    if (!(shift_frequency_Hz > 0))
      throw std::invalid_argument("Craig-Bampton: 'Shift frequency' must be positive (the shift "
                                  "is σ = −(2π f)²)");
    if (hotspots_per_load == 0)
      throw std::invalid_argument("Craig-Bampton: 'Hot spots per load' must be at least 1");
  }

  CraigBamptonBasis::CraigBamptonBasis(const Triangulation<3>                   &triangulation,
                                       const fe::PhysicalGroups                 &groups,
                                       const fe::IsotropicElasticMaterial       &material,
                                       const fe::ElasticityProblem<3>::Settings &fe_settings,
                                       const CraigBamptonParameters             &parameters)
    : triangulation(triangulation)
    , groups(groups)
    , material(material)
    , fe_settings(fe_settings)
    , parameters(parameters)
    , shift(-std::pow(2 * M_PI * parameters.shift_frequency_Hz, 2))
    , surfaces{{parameters.bottom_interface, parameters.top_interface}}
  {
    parameters.check();
  }

  void CraigBamptonBasis::setup_system()
  {
    const auto start = Clock::now();
    elasticity = std::make_unique<fe::ElasticityProblem<3>>(triangulation, groups, material,
                                                            fe_settings);
    // Both interface surfaces rigidly coupled: their DOFs are constrained, i.e. boundary DOFs
    // of the reduction; the 12 node DOFs enter through the unit rigid motions.
    elasticity->setup_system({}, {surfaces[0], surfaces[1]});

    const DoFHandler<3> &dof_handler = elasticity->get_dof_handler();
    const unsigned int   n_dofs      = dof_handler.n_dofs();
    std::vector<Point<3>> points(n_dofs);
    DoFTools::map_dofs_to_support_points(elasticity->get_mapping(), dof_handler, points);
    support_points.resize(n_dofs);
    for (unsigned int i = 0; i < n_dofs; ++i)
      support_points[i] = {points[i][0], points[i][1], points[i][2]};
    component.assign(n_dofs, 0);
    std::vector<types::global_dof_index> idx(elasticity->get_fe().n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(idx);
        for (unsigned int i = 0; i < idx.size(); ++i)
          component[idx[i]] = elasticity->get_fe().system_to_component_index(i).first;
      }

    interface_of.assign(n_dofs, -1);
    for (unsigned int s = 0; s < 2; ++s)
      {
        for (const auto d : elasticity->surface_dofs(surfaces[s]))
          if (interface_of[d] == -1)
            interface_of[d] = static_cast<int>(s);
        const fe::Vector3 c = elasticity->surface_centroid(surfaces[s]);
        nodes[s]            = {c[0], c[1], c[2]};
      }
    interior.clear();
    for (unsigned int d = 0; d < n_dofs; ++d)
      if (interface_of[d] == -1)
        interior.push_back(d);
    // ARPACK needs n_modes < interior DOFs; the Lanczos space is larger still but the solver
    // falls back to a dense eigensolver on problems that small.
    if (parameters.n_modes + 1 >= interior.size())
      throw std::invalid_argument("Craig-Bampton: 'Number of modes' k = " +
                                  std::to_string(parameters.n_modes) +
                                  " is not below the number of interior DOFs (" +
                                  std::to_string(interior.size()) +
                                  "): refine the mesh or ask for fewer modes");
    wall_times["setup"] = seconds_since(start);
  }

  void CraigBamptonBasis::assemble()
  {
    auto start = Clock::now();
    elasticity->assemble_system();
    elasticity->assemble_mass_matrix();
    K                      = to_eigen(elasticity->get_stiffness_matrix());
    M                      = to_eigen(elasticity->get_mass_matrix());
    K_ii                   = project(K, {});
    M_ii                   = project(M, {});
    wall_times["assembly"] = seconds_since(start);

    start           = Clock::now();
    interior_solver = std::make_unique<ShiftInvertEigensolver>(K_ii, M_ii, shift);
    wall_times["factorisation"] = seconds_since(start);
  }

  SparseMatrix CraigBamptonBasis::project(const SparseMatrix              &A,
                                          const std::vector<unsigned int> &masters) const
  {
    const auto n_dofs = static_cast<unsigned int>(interface_of.size());
    std::vector<int> interior_index(n_dofs, -1);
    for (unsigned int j = 0; j < interior.size(); ++j)
      interior_index[interior[j]] = static_cast<int>(j);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(n_dofs);
    for (unsigned int d = 0; d < n_dofs; ++d)
      if (interface_of[d] == -1)
        entries.emplace_back(d, interior_index[d], 1.0);
      else
        for (unsigned int p = 0; p < masters.size(); ++p)
          if (static_cast<unsigned int>(interface_of[d]) == masters[p])
            for (unsigned int r = 0; r < 6; ++r)
              {
                const double v = rigid_value(r, component[d], support_points[d], nodes[masters[p]]);
                if (v != 0)
                  entries.emplace_back(d, interior.size() + 6 * p + r, v);
              }
    SparseMatrix P(n_dofs, interior.size() + 6 * masters.size());
    P.setFromTriplets(entries.begin(), entries.end());
    const SparseMatrix Pt = P.transpose();
    return SparseMatrix(Pt * A * P);
  }

  Eigen::VectorXd CraigBamptonBasis::rigid_field(const unsigned int s, const unsigned int mode) const
  {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(interface_of.size());
    for (unsigned int d = 0; d < interface_of.size(); ++d)
      if (interface_of[d] == static_cast<int>(s))
        u[d] = rigid_value(mode, component[d], support_points[d], nodes[s]);
    return u;
  }

  void CraigBamptonBasis::compute_constraint_modes()
  {
    const auto start = Clock::now();
    // Ψ_j = R_j on its surface, −K_ii⁻¹ K_ib R_j inside, zero on the other surface.
    basis = Eigen::MatrixXd::Zero(interface_of.size(), n_basis_vectors());
    Eigen::MatrixXd rhs(interior.size(), 12);
    for (unsigned int s = 0; s < 2; ++s)
      for (unsigned int r = 0; r < 6; ++r)
        {
          const unsigned int    j  = 6 * s + r;
          const Eigen::VectorXd ub = rigid_field(s, r);
          const Eigen::VectorXd f  = K * ub;
          for (unsigned int i = 0; i < interior.size(); ++i)
            rhs(i, j) = -f[interior[i]];
          basis.col(j) = ub;
        }
    const Eigen::MatrixXd inner = interior_solver->solve_stiffness(rhs);
    for (unsigned int i = 0; i < interior.size(); ++i)
      basis.block(interior[i], 0, 1, 12) = inner.row(i);
    wall_times["constraint modes"] = seconds_since(start);
  }

  void CraigBamptonBasis::compute_normal_modes()
  {
    const auto       start = Clock::now();
    const EigenPairs modes = interior_solver->solve(parameters.n_modes);
    frequencies_Hz.resize(parameters.n_modes);
    for (unsigned int m = 0; m < parameters.n_modes; ++m)
      {
        frequencies_Hz[m] = frequency_Hz(modes.eigenvalues[m]);
        for (unsigned int i = 0; i < interior.size(); ++i)
          basis(interior[i], 12 + m) = modes.eigenvectors(i, m);
      }
    wall_times["eigen-solve"] = seconds_since(start);
  }

  void CraigBamptonBasis::compute_reduced_matrices()
  {
    const auto      start = Clock::now();
    const Eigen::MatrixXd KT = K * basis, MT = M * basis;
    K_hat = basis.transpose() * KT;
    M_hat = basis.transpose() * MT;
    K_hat = 0.5 * (K_hat + K_hat.transpose()).eval();
    M_hat = 0.5 * (M_hat + M_hat.transpose()).eval();

    // Floating frame on the bottom node: inertia from M̂ and the analytic rigid vectors.
    const RigidBodyInertia inertia = rigid_body_inertia(M_hat, nodes, nodes[0]);
    total_mass                     = inertia.mass;
    center_of_mass                 = inertia.center_of_mass;
    inertia_about_center_of_mass   = inertia.inertia_about_center_of_mass;
    rigid_mass_matrix              = inertia.rigid_mass_matrix;
    const Eigen::MatrixXd R        = rigid_vectors(nodes, nodes[0], parameters.n_modes);
    rigid_flexible_coupling = R.transpose() * M_hat.rightCols(n_basis_vectors() - 6);

    std::tie(orthonormal_basis, orthonormal_frequencies_Hz) = orthonormalised_basis(K_hat, M_hat);
    wall_times["reduced matrices"] = seconds_since(start);
  }

  Eigen::VectorXd CraigBamptonBasis::unit_load_coordinates(const unsigned int s,
                                                           const unsigned int component_) const
  {
    // The other interface held; modal coordinates carry no static load (K̂ is block-diagonal).
    const Eigen::Matrix<double, 6, 6> K_ss = K_hat.block<6, 6>(6 * s, 6 * s);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n_basis_vectors());
    q.segment<6>(6 * s) = K_ss.ldlt().solve(Eigen::Matrix<double, 6, 1>::Unit(component_));
    return q;
  }

  void CraigBamptonBasis::compute_stress_modes()
  {
    const auto         start = Clock::now();
    const unsigned int nb    = n_basis_vectors();

    // Load-introduction zones of the two couplings, as ElasticityProblem draws them: the
    // bounding boxes of the surfaces, widened by the load-introduction distance.
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> zones;
    for (const auto &surface : surfaces)
      {
        const auto id = static_cast<types::boundary_id>(groups.boundary_id(surface));
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
        for (const auto &face : triangulation.active_face_iterators())
          if (face->at_boundary() && face->boundary_id() == id)
            for (const unsigned int v : face->vertex_indices())
              for (unsigned int d = 0; d < 3; ++d)
                {
                  lo[d] = std::min(lo[d], face->vertex(v)[d]);
                  hi[d] = std::max(hi[d], face->vertex(v)[d]);
                }
        const double w = fe_settings.load_introduction_distance;
        zones.emplace_back((lo.array() - w).matrix(), (hi.array() + w).matrix());
      }
    auto in_zone = [&](const Eigen::Vector3d &x) {
      for (const auto &[lo, hi] : zones)
        if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all())
          return true;
      return false;
    };

    std::array<Eigen::VectorXd, 12> unit_loads;
    for (unsigned int l = 0; l < 12; ++l)
      unit_loads[l] = unit_load_coordinates(l / 6, l % 6);
    struct Candidate
    {
      double          von_mises = -1;
      unsigned int    cell = 0, vertex = 0;
      Eigen::Vector3d position;
      Eigen::MatrixXd stress_modes;
    };
    std::array<std::vector<Candidate>, 12> best;

    const auto &fe      = elasticity->get_fe();
    const auto &mapping = elasticity->get_mapping();
    const ReferenceCell reference_cell = triangulation.begin_active()->reference_cell();
    std::vector<Point<3>> vertices_ref;
    for (const unsigned int v : reference_cell.vertex_indices())
      vertices_ref.push_back(reference_cell.template vertex<3>(v));
    const Quadrature<3> at_vertices(vertices_ref, std::vector<double>(vertices_ref.size(), 1.0));
    FEValues<3> fe_values(mapping, fe, at_vertices, update_gradients);
    const FEValuesExtractors::Vector displacement(0);

    const unsigned int n_vertices = triangulation.n_vertices();
    const unsigned int per_cell   = reference_cell.n_vertices();
    vertex_points.resize(n_vertices, 3);
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int d = 0; d < 3; ++d)
        vertex_points(v, d) = triangulation.get_vertices()[v][d];
    cells.resize(triangulation.n_active_cells(), per_cell);
    vertex_displacement_modes = Eigen::MatrixXd::Zero(3 * n_vertices, nb);
    vertex_stress_modes       = Eigen::MatrixXd::Zero(6 * n_vertices, nb);
    std::vector<unsigned int> cells_at_vertex(n_vertices, 0);

    const unsigned int n = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> idx(n);
    Eigen::MatrixXd T_cell(n, nb), B(6, n);
    const double    lambda = material.lambda(), mu = material.mu();
    for (const auto &cell : elasticity->get_dof_handler().active_cell_iterators())
      {
        fe_values.reinit(cell);
        cell->get_dof_indices(idx);
        for (unsigned int i = 0; i < n; ++i)
          T_cell.row(i) = basis.row(idx[i]);
        const unsigned int c = cell->active_cell_index();
        for (unsigned int q = 0; q < per_cell; ++q)
          {
            const unsigned int v = cell->vertex_index(q);
            cells(c, vtk_vertex(q, per_cell)) = static_cast<int>(v);
            // Stress of every shape function at the vertex, then of every basis vector.
            for (unsigned int i = 0; i < n; ++i)
              {
                const auto s = fe::cauchy_stress<3>(
                  fe_values[displacement].symmetric_gradient(i, q), lambda, mu, false);
                for (unsigned int k = 0; k < 6; ++k)
                  B(k, i) = s[k];
              }
            const Eigen::MatrixXd S = B * T_cell;
            vertex_stress_modes.block(6 * v, 0, 6, nb) += S;
            ++cells_at_vertex[v];
            for (unsigned int d = 0; d < 3; ++d)
              vertex_displacement_modes.row(3 * v + d) = basis.row(cell->vertex_dof_index(q, d));

            const Eigen::Vector3d x = vertex_points.row(v).transpose();
            if (in_zone(x))
              continue;
            for (unsigned int l = 0; l < 12; ++l)
              {
                const Eigen::VectorXd sigma = S * unit_loads[l];
                const double vm = fe::von_mises({{sigma[0], sigma[1], sigma[2], sigma[3], sigma[4], sigma[5]}});
                auto &list = best[l];
                auto  same = std::find_if(list.begin(), list.end(), [&](const Candidate &a) {
                  return a.vertex == v;
                });
                if (same == list.end() && list.size() < parameters.hotspots_per_load)
                  same = list.insert(list.end(), Candidate());
                else if (same == list.end())
                  same = std::min_element(list.begin(), list.end(),
                                          [](const Candidate &a, const Candidate &b) {
                                            return a.von_mises < b.von_mises;
                                          });
                if (vm > same->von_mises)
                  *same = Candidate{vm, c, v, x, S};
              }
          }
      }
    for (unsigned int v = 0; v < n_vertices; ++v)
      if (cells_at_vertex[v] > 0)
        vertex_stress_modes.middleRows(6 * v, 6) /= cells_at_vertex[v];

    // Union of the candidates of the 12 loads; one cell vertex appears once.
    hotspots.clear();
    std::set<std::pair<unsigned int, unsigned int>> seen;
    for (const auto &list : best)
      for (const auto &candidate : list)
        if (seen.insert({candidate.cell, candidate.vertex}).second)
          hotspots.push_back({candidate.position, candidate.vertex, candidate.stress_modes});
    if (hotspots.empty())
      throw std::runtime_error("Craig-Bampton: every vertex lies in a load-introduction zone; "
                               "reduce the load-introduction distance");
    wall_times["stress modes"] = seconds_since(start);
  }

  void CraigBamptonBasis::compute_reference_frequencies()
  {
    const auto         start = Clock::now();
    const unsigned int n     = parameters.n_reference_frequencies;
    references               = ReferenceFrequencies();
    if (n == 0)
      return;
    // Full model with the bottom surface held and the top surface moving rigidly with its
    // free node; and with both surfaces rigid and nothing held (six rigid modes dropped).
    for (const bool bottom_held : {true, false})
      {
        const std::vector<unsigned int> masters =
          bottom_held ? std::vector<unsigned int>{1} : std::vector<unsigned int>{0, 1};
        const SparseMatrix           A = project(K, masters), B = project(M, masters);
        const ShiftInvertEigensolver solver(A, B, shift);
        const unsigned int           skip  = bottom_held ? 0 : 6;
        const EigenPairs             pairs = solver.solve(n + skip);
        auto &full = bottom_held ? references.full_fixed_free : references.full_free;
        for (unsigned int j = skip; j < n + skip; ++j)
          full.push_back(frequency_Hz(pairs.eigenvalues[j]));
        (bottom_held ? references.reduced_fixed_free : references.reduced_free) =
          reduced_frequencies_Hz(K_hat, M_hat, bottom_held, n);
      }
    wall_times["reference frequencies"] = seconds_since(start);
  }

  void CraigBamptonBasis::run()
  {
    setup_system();
    assemble();
    compute_constraint_modes();
    compute_normal_modes();
    compute_reduced_matrices();
    compute_stress_modes();
    compute_reference_frequencies();
  }

  TrilinosWrappers::MPI::Vector CraigBamptonBasis::expand(const Eigen::VectorXd &q) const
  {
    const Eigen::VectorXd         u = basis * q;
    TrilinosWrappers::MPI::Vector v(complete_index_set(u.size()), MPI_COMM_SELF);
    for (Eigen::Index i = 0; i < u.size(); ++i)
      v(i) = u[i];
    v.compress(VectorOperation::insert);
    return v;
  }

  io::SuperelementData CraigBamptonBasis::superelement() const
  {
    io::SuperelementData data;
    data.mass      = M_hat;
    data.stiffness = K_hat;
    for (unsigned int s = 0; s < 2; ++s)
      data.interface_positions.row(s) = nodes[s].transpose();
    data.modal_frequencies_Hz = frequencies_Hz;
    data.hotspot_positions.resize(hotspots.size(), 3);
    data.hotspot_stress_modes.resize(6 * hotspots.size(), n_basis_vectors());
    for (unsigned int h = 0; h < hotspots.size(); ++h)
      {
        data.hotspot_positions.row(h)                = hotspots[h].position.transpose();
        data.hotspot_stress_modes.middleRows(6 * h, 6) = hotspots[h].stress_modes;
      }
    data.total_mass                   = total_mass;
    data.center_of_mass               = center_of_mass;
    data.inertia_about_center_of_mass = inertia_about_center_of_mass;
    data.coupling                     = "rigid";
    data.rigid_mass_matrix            = rigid_mass_matrix;
    data.rigid_flexible_coupling      = rigid_flexible_coupling;
    data.orthonormal_basis            = orthonormal_basis;
    data.orthonormal_frequencies_Hz   = orthonormal_frequencies_Hz;
    data.field_points                 = vertex_points;
    data.field_cells                  = cells;
    data.field_displacement_modes     = vertex_displacement_modes;
    data.field_stress_modes           = vertex_stress_modes;
    return data;
  }
} // namespace seiche::reduction
