#include <seiche/fe/sparse_cholesky.h>
#include <seiche/fe/von_mises.h>
#include <seiche/io/atomic_file.h>
#include <seiche/reduction/craig_bampton_basis.h>
#include <seiche/reduction/reduced_model.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <stdexcept>

namespace seiche::reduction
{
  using namespace dealii;

  namespace
  {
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
    , timer(std::cout, TimerOutput::never, TimerOutput::cpu_and_wall_times)
  {
    parameters.check();
  }

  void CraigBamptonBasis::setup_system()
  {
    TimerOutput::Scope t(timer, "setup");
    // The basis projects K itself (interior and interface blocks): the condensed static
    // system is not needed.
    auto settings            = fe_settings;
    settings.stiffness_forms = fe::StiffnessForms::unconstrained;
    elasticity = std::make_unique<fe::ElasticityProblem<3>>(triangulation, groups, material,
                                                            settings);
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

    // The DoFs of rigidly coupled surfaces are boundary DoFs; those of averaging surfaces stay
    // interior and carry the six constraints W_s u = q_s.
    interface_of.assign(n_dofs, -1);
    for (unsigned int s = 0; s < 2; ++s)
      {
        if (is_rigid(s))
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
    const unsigned int n_constraints = 6 * (!is_rigid(0) + !is_rigid(1));
    if (parameters.n_modes + n_constraints + 1 >= interior.size())
      throw std::invalid_argument("Craig-Bampton: 'Number of modes' k = " +
                                  std::to_string(parameters.n_modes) +
                                  " is not below the number of interior DOFs (" +
                                  std::to_string(interior.size() - n_constraints) +
                                  "): refine the mesh or ask for fewer modes");
    compute_averaging_matrices();
  }

  void CraigBamptonBasis::compute_averaging_matrices()
  {
    // W_s of the averaging coupling (RBE3, unit weight per area), by the face quadrature of
    // fe's averaging remote load, whose load vector is W_sᵀ (F, M) (fe/load_case.h):
    // translation rows (1/A) ∫ φ_i dA, rotation rows J⁻¹ ∫ r × φ_i dA.
    const auto &fe      = elasticity->get_fe();
    const unsigned int degree = fe_settings.degree;
    std::unique_ptr<Quadrature<2>> quadrature;
    if (elasticity->is_simplex_mesh())
      quadrature = std::make_unique<QGaussSimplex<2>>(degree + 1);
    else
      quadrature = std::make_unique<QGauss<2>>(degree + 1);
    FEFaceValues<3> fv(elasticity->get_mapping(), fe, *quadrature,
                       update_values | update_JxW_values | update_quadrature_points);
    const unsigned int                   n = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> idx(n);
    for (unsigned int s = 0; s < 2; ++s)
      {
        averaging[s].resize(0, 0);
        if (is_rigid(s))
          continue;
        const auto id = static_cast<types::boundary_id>(groups.boundary_id(surfaces[s]));
        double          area = 0;
        Eigen::Matrix3d J    = Eigen::Matrix3d::Zero();
        Eigen::MatrixXd W    = Eigen::MatrixXd::Zero(6, interface_of.size());
        for (const auto &cell : elasticity->get_dof_handler().active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == id)
              {
                fv.reinit(cell, f);
                cell->get_dof_indices(idx);
                for (const unsigned int q : fv.quadrature_point_indices())
                  {
                    const Eigen::Vector3d r =
                      Eigen::Vector3d(fv.quadrature_point(q)[0], fv.quadrature_point(q)[1],
                                      fv.quadrature_point(q)[2]) - nodes[s];
                    const double dA = fv.JxW(q);
                    area += dA;
                    J += (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()) * dA;
                    for (unsigned int i = 0; i < n; ++i)
                      {
                        const double phi = fv.shape_value(i, q) * dA;
                        if (phi == 0)
                          continue;
                        const unsigned int c = fe.system_to_component_index(i).first;
                        W(c, idx[i]) += phi;
                        W.block<3, 1>(3, idx[i]) += phi * r.cross(Eigen::Vector3d::Unit(c));
                      }
                  }
              }
        W.topRows(3) /= area;
        W.bottomRows(3) = J.inverse() * W.bottomRows(3);
        averaging[s] = std::move(W);
      }
  }

  Eigen::MatrixXd
  CraigBamptonBasis::interior_constraints(const std::vector<unsigned int> &surfaces_) const
  {
    std::vector<unsigned int> held;
    for (const unsigned int s : surfaces_)
      if (!is_rigid(s))
        held.push_back(s);
    Eigen::MatrixXd G(6 * held.size(), interior.size());
    for (unsigned int h = 0; h < held.size(); ++h)
      for (unsigned int j = 0; j < interior.size(); ++j)
        G.block<6, 1>(6 * h, j) = averaging[held[h]].col(interior[j]);
    return G;
  }

  void CraigBamptonBasis::assemble()
  {
    {
      TimerOutput::Scope t(timer, "assembly");
      elasticity->assemble_system();
      elasticity->assemble_mass_matrix();
      K    = fe::to_eigen(elasticity->get_stiffness_matrix());
      M    = fe::to_eigen(elasticity->get_mass_matrix());
      K_ii = project(K, {});
      M_ii = project(M, {});
    }
    TimerOutput::Scope t(timer, "factorisation");
    interior_solver = std::make_unique<ShiftInvertEigensolver>(K_ii, M_ii, shift);
  }

  SparseMatrix CraigBamptonBasis::prolongation(const std::vector<unsigned int> &masters) const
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
    return P;
  }

  SparseMatrix CraigBamptonBasis::project(const SparseMatrix              &A,
                                          const std::vector<unsigned int> &masters) const
  {
    const SparseMatrix P = prolongation(masters), Pt = P.transpose();
    return SparseMatrix(Pt * A * P);
  }

  double CraigBamptonBasis::peak_von_mises(const Eigen::VectorXd &u) const
  {
    TrilinosWrappers::MPI::Vector v(complete_index_set(u.size()), MPI_COMM_SELF);
    for (Eigen::Index i = 0; i < u.size(); ++i)
      v(i) = u[i];
    v.compress(VectorOperation::insert);
    return elasticity->stress_peaks(v).first.von_mises;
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
    TimerOutput::Scope t(timer, "constraint modes");
    // Rigid interface s: Ψ_j = R_j on its surface, the interior from K_ii u = −K_ib R_j.
    // Averaging interface s: the interior from [K_ii Wᵀ; W 0] [u; μ] = [0; e_j]. In both, the
    // other interface is held (its surface at rest, or W u = 0).
    basis = Eigen::MatrixXd::Zero(interface_of.size(), n_basis_vectors());
    const Eigen::MatrixXd G = interior_constraints({0, 1});
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(interior.size(), 12);
    Eigen::MatrixXd g   = Eigen::MatrixXd::Zero(G.rows(), 12);
    for (unsigned int s = 0; s < 2; ++s)
      for (unsigned int r = 0; r < 6; ++r)
        {
          const unsigned int j = 6 * s + r;
          if (!is_rigid(s))
            {
              g(is_rigid(0) ? r : j, j) = 1; // rows of W_s in G: bottom first
              continue;
            }
          const Eigen::VectorXd ub = rigid_field(s, r);
          const Eigen::VectorXd f  = K * ub;
          for (unsigned int i = 0; i < interior.size(); ++i)
            rhs(i, j) = -f[interior[i]];
          basis.col(j) = ub;
        }
    const Eigen::MatrixXd inner =
      BorderedModel(*interior_solver, {}, {}, G).solve_stiffness(rhs, g);
    for (unsigned int i = 0; i < interior.size(); ++i)
      basis.block(interior[i], 0, 1, 12) = inner.row(i);
  }

  void CraigBamptonBasis::compute_normal_modes()
  {
    TimerOutput::Scope t(timer, "eigen-solve");
    const EigenPairs modes =
      BorderedModel(*interior_solver, {}, {}, interior_constraints({0, 1})).solve(parameters.n_modes);
    frequencies_Hz.resize(parameters.n_modes);
    for (unsigned int m = 0; m < parameters.n_modes; ++m)
      {
        frequencies_Hz[m] = frequency_Hz(modes.eigenvalues[m]);
        for (unsigned int i = 0; i < interior.size(); ++i)
          basis(interior[i], 12 + m) = modes.eigenvectors(i, m);
      }
  }

  void CraigBamptonBasis::compute_reduced_matrices()
  {
    TimerOutput::Scope t(timer, "reduced matrices");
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
    TimerOutput::Scope t(timer, "stress modes");
    const unsigned int nb    = n_basis_vectors();

    // Load-introduction zones of the rigid couplings, as ElasticityProblem draws them: the
    // bounding boxes of the surfaces, widened by the load-introduction distance.
    // Averaging couplings spread their forces as tractions and need no such zone (fe draws
    // none for them either).
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> zones;
    for (unsigned int s = 0; s < 2; ++s)
      {
        if (!is_rigid(s))
          continue;
        const auto id = static_cast<types::boundary_id>(groups.boundary_id(surfaces[s]));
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
      Eigen::Vector3d position = Eigen::Vector3d::Zero();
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
    in_zone_flags.resize(n_vertices, 1);
    for (unsigned int v = 0; v < n_vertices; ++v)
      in_zone_flags(v, 0) = in_zone(vertex_points.row(v).transpose()) ? 1 : 0;

    // Quadratic tetrahedra: the edge-midpoint displacements as well, so that a reader can
    // recover the exact stress at every cell vertex from the file (io::SuperelementData).
    const bool quadratic_tetrahedra = reference_cell == ReferenceCells::Tetrahedron && fe.degree == 2;
    // VTK edge number (01, 12, 02, 03, 13, 23) of the edge between cell vertices a and b.
    static const unsigned int vtk_edge[4][4] = {{6, 0, 2, 3}, {0, 6, 1, 4}, {2, 1, 6, 5}, {3, 4, 5, 6}};
    std::vector<int>          edge_of_line(triangulation.n_raw_lines(), -1);
    int                       n_edges = 0;
    if (quadratic_tetrahedra)
      {
        cell_edges.resize(triangulation.n_active_cells(), 6);
        edge_displacement_modes = Eigen::MatrixXd::Zero(3 * triangulation.n_raw_lines(), nb);
      }
    else
      {
        cell_edges.resize(0, 6);
        edge_displacement_modes.resize(0, nb);
      }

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
        if (quadratic_tetrahedra)
          for (unsigned int l = 0; l < 6; ++l)
            {
              const auto   line = cell->line(l);
              unsigned int ends[2] = {0, 0};
              for (unsigned int k = 0; k < 2; ++k)
                while (cell->vertex_index(ends[k]) != line->vertex_index(k))
                  ++ends[k];
              int &e = edge_of_line[line->index()];
              if (e < 0)
                {
                  e = n_edges++;
                  for (unsigned int i = 0; i < 3; ++i)
                    {
                      const unsigned int local = fe.get_first_line_index() + l * fe.n_dofs_per_line() + i;
                      edge_displacement_modes.row(3 * e + fe.system_to_component_index(local).first) =
                        basis.row(idx[local]);
                    }
                }
              cell_edges(c, vtk_edge[ends[0]][ends[1]]) = e;
            }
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
            if (in_zone_flags(v, 0) == 1)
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
    edge_displacement_modes.conservativeResize(3 * n_edges, nb);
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
  }

  void CraigBamptonBasis::compute_reference_frequencies()
  {
    const unsigned int n     = parameters.n_reference_frequencies;
    references               = ReferenceFrequencies();
    if (n == 0)
      {
        interior_solver.reset();
        return;
      }
    TimerOutput::Scope t(timer, parameters.full_model_references ? "reference frequencies"
                                                                 : "reduced references");
    for (const bool bottom_held : {true, false})
      (bottom_held ? references.reduced_fixed_free : references.reduced_free) =
        reduced_frequencies_Hz(K_hat, M_hat, bottom_held, n);
    // Modal stress recovery: the first reduced fixed–free modes (bottom coordinates zero),
    // mass-normalised, expanded through T.
    const Eigen::Index n_free = n_basis_vectors() - 6;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> reduced(
      K_hat.bottomRightCorner(n_free, n_free), M_hat.bottomRightCorner(n_free, n_free));
    const unsigned int n_stress = std::min<unsigned int>({3, n, static_cast<unsigned int>(n_free)});
    for (unsigned int j = 0; j < n_stress; ++j)
      references.reduced_fixed_free_peak_stress.push_back(
        peak_von_mises(basis.rightCols(n_free) * reduced.eigenvectors().col(j)));
    if (!parameters.full_model_references)
      {
        interior_solver.reset();
        return;
      }
    // Full model with the bottom interface held and the top free, and with nothing held (six
    // rigid modes dropped), on the interior factorisation: the nodes of free rigid interfaces
    // are extension DOFs, a held averaging interface is a constraint; a held rigid interface
    // is held already (its DOFs are not interior), a free averaging one is simply free.
    for (const bool bottom_held : {true, false})
      {
        std::vector<unsigned int> masters;
        for (unsigned int s = bottom_held ? 1 : 0; s < 2; ++s)
          if (is_rigid(s))
            masters.push_back(s);
        const SparseMatrix  P = prolongation(masters);
        const BorderedModel model(*interior_solver,
                                  masters.empty() ? SparseMatrix() : project(K, masters),
                                  masters.empty() ? SparseMatrix() : project(M, masters),
                                  interior_constraints(bottom_held ? std::vector<unsigned int>{0}
                                                                   : std::vector<unsigned int>{}));
        const unsigned int skip  = bottom_held ? 0 : 6;
        const EigenPairs   pairs = model.solve(n + skip);
        auto &full = bottom_held ? references.full_fixed_free : references.full_free;
        for (unsigned int j = skip; j < n + skip; ++j)
          full.push_back(frequency_Hz(pairs.eigenvalues[j]));
        if (bottom_held)
          for (unsigned int j = 0; j < n_stress; ++j)
            references.full_fixed_free_peak_stress.push_back(
              peak_von_mises(P * pairs.eigenvectors.col(j)));
      }
    interior_solver.reset();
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

  void CraigBamptonBasis::output_results(const std::filesystem::path &vtu) const
  {
    // Every basis vector as a displacement field: the 12 constraint modes, then the modes.
    static const char *dof_names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    DataOut<3>         data_out;
    data_out.attach_dof_handler(elasticity->get_dof_handler());
    std::vector<Vector<double>> fields(n_basis_vectors(), Vector<double>(basis.rows()));
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector_field(
      3, DataComponentInterpretation::component_is_part_of_vector);
    for (unsigned int j = 0; j < n_basis_vectors(); ++j)
      {
        Eigen::Map<Eigen::VectorXd>(fields[j].begin(), basis.rows()) = basis.col(j);
        const std::string name = j < 12 ? std::string(j < 6 ? "bottom_" : "top_") + dof_names[j % 6]
                                        : "mode_" + std::to_string(j - 11);
        data_out.add_data_vector(fields[j], std::vector<std::string>(3, name),
                                 DataOut<3>::type_dof_data, vector_field);
      }
    data_out.build_patches(elasticity->get_mapping(),
                           elasticity->is_simplex_mesh() ? 1 : fe_settings.degree);
    DataOutBase::VtkFlags flags;
    flags.compression_level = DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(flags);
    io::AtomicOutputFile out(vtu);
    data_out.write_vtu(out.stream());
    out.commit();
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
    const auto name = [](const fe::Coupling c) { return c == fe::Coupling::rigid ? "rigid" : "averaging"; };
    data.coupling = parameters.couplings[0] == parameters.couplings[1]
                      ? std::string(name(parameters.couplings[0]))
                      : std::string("bottom ") + name(parameters.couplings[0]) + ", top " +
                          name(parameters.couplings[1]);
    data.rigid_mass_matrix            = rigid_mass_matrix;
    data.rigid_flexible_coupling      = rigid_flexible_coupling;
    data.orthonormal_basis            = orthonormal_basis;
    data.orthonormal_frequencies_Hz   = orthonormal_frequencies_Hz;
    data.full_fixed_free_frequencies_Hz =
      Eigen::Map<const Eigen::VectorXd>(references.full_fixed_free.data(), references.full_fixed_free.size());
    data.full_free_frequencies_Hz =
      Eigen::Map<const Eigen::VectorXd>(references.full_free.data(), references.full_free.size());
    data.field_points                 = vertex_points;
    data.field_cells                  = cells;
    data.field_displacement_modes     = vertex_displacement_modes;
    data.field_stress_modes           = vertex_stress_modes;
    data.field_in_load_introduction   = in_zone_flags;
    data.field_cell_edges             = cell_edges;
    data.field_edge_displacement_modes = edge_displacement_modes;
    if (cell_edges.rows() > 0)
      {
        data.field_lame_lambda = material.lambda();
        data.field_lame_mu     = material.mu();
      }
    return data;
  }

  std::map<std::string, double> CraigBamptonBasis::phase_wall_times() const
  {
    return timer.get_summary_data(TimerOutput::total_wall_time);
  }

  std::map<std::string, double> CraigBamptonBasis::phase_cpu_times() const
  {
    return timer.get_summary_data(TimerOutput::total_cpu_time);
  }
} // namespace seiche::reduction
