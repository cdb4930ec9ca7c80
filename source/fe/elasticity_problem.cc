#include <seiche/fe/elasticity_problem.h>
#include <seiche/fe/sparse_cholesky.h>
#include <seiche/fe/von_mises.h>
#include <seiche/io/atomic_file.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/work_stream.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace seiche::fe
{
  using namespace dealii;
  using TrilinosVector = TrilinosWrappers::MPI::Vector;

  namespace
  {
    template <int dim>
    Vector3 to_vector3(const Point<dim> &p)
    {
      Vector3 v{{0, 0, 0}};
      for (unsigned d = 0; d < dim; ++d)
        v[d] = p[d];
      return v;
    }

    Vector3 cross(const Vector3 &a, const Vector3 &b)
    {
      return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
    }

    /// The moment of a remote load about point c: M + (p − c) × F, p its reference point
    /// (the moment is given about p; without one, p is the centroid c itself).
    Vector3 moment_about(const RemoteLoad &load, const Vector3 &c)
    {
      Vector3 m = load.moment;
      if (load.reference_point)
        {
          Vector3 arm;
          for (unsigned d = 0; d < 3; ++d)
            arm[d] = (*load.reference_point)[d] - c[d];
          const Vector3 extra = cross(arm, load.force);
          for (unsigned d = 0; d < 3; ++d)
            m[d] += extra[d];
        }
      return m;
    }

    /// Index into a wrench (F_x, F_y, F_z, M_x, M_y, M_z) of rigid mode `mode`.
    template <int dim>
    unsigned int wrench_component(const unsigned int mode)
    {
      return dim == 3 ? mode : (mode < 2 ? mode : 5);
    }

    double wrench_value(const SurfaceWrench &w, const unsigned int c)
    {
      return c < 3 ? w.force[c] : w.moment[c - 3];
    }

    template <int dim>
    Quadrature<dim> vertex_quadrature(const ReferenceCell &reference_cell)
    {
      std::vector<Point<dim>> points;
      for (const unsigned int v : reference_cell.vertex_indices())
        points.push_back(reference_cell.template vertex<dim>(v));
      return Quadrature<dim>(points, std::vector<double>(points.size(), 1.0));
    }

    TrilinosVector make_vector(const types::global_dof_index n)
    {
      return TrilinosVector(complete_index_set(n), MPI_COMM_SELF);
    }

    /// Per-thread scratch of the cell stiffness: values, symmetric gradients and divergences.
    template <int dim>
    struct StiffnessScratch
    {
      StiffnessScratch(const Mapping<dim> &m, const FiniteElement<dim> &f, const Quadrature<dim> &q)
        : fe_values(m, f, q, update_gradients | update_JxW_values)
        , sym_grad(f.n_dofs_per_cell())
        , div(f.n_dofs_per_cell())
      {}
      StiffnessScratch(const StiffnessScratch &s)
        : fe_values(s.fe_values.get_mapping(), s.fe_values.get_fe(), s.fe_values.get_quadrature(),
                    s.fe_values.get_update_flags())
        , sym_grad(s.sym_grad.size())
        , div(s.div.size())
      {}
      FEValues<dim>                        fe_values;
      std::vector<SymmetricTensor<2, dim>> sym_grad;
      std::vector<double>                  div;
    };

    /// K_e = Σ_q (λ div φ_i div φ_j + 2 μ ε(φ_i) : ε(φ_j)) JxW on the cell `scratch` was
    /// reinitialised on; the lower triangle is computed and mirrored.
    template <int dim>
    void cell_stiffness(StiffnessScratch<dim> &scratch, const double lambda, const double mu,
                        FullMatrix<double> &K_e)
    {
      const FEValuesExtractors::Vector displacement(0);
      const unsigned                   n = scratch.fe_values.dofs_per_cell;
      K_e.reinit(n, n);
      for (const unsigned q : scratch.fe_values.quadrature_point_indices())
        {
          const double JxW = scratch.fe_values.JxW(q);
          for (unsigned i = 0; i < n; ++i)
            {
              scratch.sym_grad[i] = scratch.fe_values[displacement].symmetric_gradient(i, q);
              scratch.div[i]      = trace(scratch.sym_grad[i]);
            }
          for (unsigned i = 0; i < n; ++i)
            {
              const double                   ldiv = lambda * scratch.div[i] * JxW;
              const SymmetricTensor<2, dim> &ei   = scratch.sym_grad[i];
              for (unsigned j = 0; j <= i; ++j)
                K_e(i, j) += ldiv * scratch.div[j] + 2 * mu * JxW * (ei * scratch.sym_grad[j]);
            }
        }
      for (unsigned i = 0; i < n; ++i)
        for (unsigned j = i + 1; j < n; ++j)
          K_e(i, j) = K_e(j, i);
    }

    /// Output of σ_vm and σ from the displacement gradient (step-8/step-18 pattern).
    template <int dim>
    class StressPostprocessor : public DataPostprocessor<dim>
    {
    public:
      StressPostprocessor(double lambda, double mu, bool plane_stress)
        : lambda(lambda), mu(mu), plane_stress(plane_stress)
      {}

      void evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &inputs,
                                 std::vector<Vector<double>> &computed) const override
      {
        for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q)
          {
            SymmetricTensor<2, dim> strain;
            for (unsigned i = 0; i < dim; ++i)
              for (unsigned j = i; j < dim; ++j)
                strain[i][j] = 0.5 * (inputs.solution_gradients[q][i][j] +
                                      inputs.solution_gradients[q][j][i]);
            const auto s = cauchy_stress<dim>(strain, lambda, mu, plane_stress);
            computed[q](0) = von_mises(s);
            const unsigned order[6] = {0, 1, 2, 3, 4, 5};
            for (unsigned k = 0; k < 6; ++k)
              computed[q](1 + k) = s[order[k]];
          }
      }

      std::vector<std::string> get_names() const override
      {
        return {"von_mises", "stress_xx", "stress_yy", "stress_zz",
                "stress_yz", "stress_xz", "stress_xy"};
      }

      std::vector<DataComponentInterpretation::DataComponentInterpretation>
      get_data_component_interpretation() const override
      {
        return std::vector<DataComponentInterpretation::DataComponentInterpretation>(
          7, DataComponentInterpretation::component_is_scalar);
      }

      UpdateFlags get_needed_update_flags() const override { return update_gradients; }

    private:
      double lambda, mu;
      bool   plane_stress;
    };
  } // namespace

  template <int dim>
  ElasticityProblem<dim>::ElasticityProblem(const Triangulation<dim>       &triangulation,
                                            const PhysicalGroups           &groups,
                                            const IsotropicElasticMaterial &material,
                                            const Settings                 &settings)
    : triangulation(triangulation)
    , groups(groups)
    , material(material)
    , settings(settings)
    , simplex(triangulation.all_reference_cells_are_simplex())
    , dof_handler(triangulation)
    , timer(std::cout, TimerOutput::never, TimerOutput::cpu_and_wall_times)
  {
    material.check();
    if (settings.degree < 1 || settings.degree > 3)
      throw std::invalid_argument("finite element degree must be 1, 2 or 3 (got " +
                                  std::to_string(settings.degree) + ")");
    if (!(settings.aggregation_threshold >= 0) || settings.smoother_sweeps == 0)
      throw std::invalid_argument("AMG: the aggregation threshold must be non-negative and the "
                                  "smoother sweeps at least 1");
    if (!simplex && !triangulation.all_reference_cells_are_hyper_cube())
      throw std::invalid_argument("mixed meshes (simplices and hexahedra) are not supported");
    if (simplex)
      {
        fe = std::make_unique<FESystem<dim>>(FE_SimplexP<dim>(settings.degree), dim);
        mapping = std::make_unique<MappingFE<dim>>(FE_SimplexP<dim>(1));
        // Degree 2p − 2 integrands (stiffness) are exact with p points per direction.
        quadrature      = std::make_unique<QGaussSimplex<dim>>(settings.degree + 1);
        face_quadrature = std::make_unique<QGaussSimplex<dim - 1>>(settings.degree + 1);
      }
    else
      {
        fe      = std::make_unique<FESystem<dim>>(FE_Q<dim>(settings.degree), dim);
        mapping = std::make_unique<MappingQ<dim>>(settings.degree);
        quadrature      = std::make_unique<QGauss<dim>>(settings.degree + 1);
        face_quadrature = std::make_unique<QGauss<dim - 1>>(settings.degree + 1);
      }
  }

  template <int dim>
  ElasticityProblem<dim>::~ElasticityProblem()
  {
    dof_handler.clear();
  }

  template <int dim>
  unsigned int ElasticityProblem<dim>::masters_per_coupling() const
  {
    // ML aggregates nodal blocks of dim consecutive rows: 2-D couplings (3 rigid modes) get
    // a fourth, constrained master so that the masters form whole blocks.
    return dim == 3 ? 6 : 4;
  }

  template <int dim>
  double ElasticityProblem<dim>::effective_lambda() const
  {
    const double l = material.lambda(), m = material.mu();
    return (dim == 2 && settings.plane_stress) ? 2 * l * m / (l + 2 * m) : l;
  }

  template <int dim>
  types::boundary_id ElasticityProblem<dim>::boundary_id(const std::string &surface) const
  {
    return static_cast<types::boundary_id>(groups.boundary_id(surface));
  }

  template <int dim>
  void ElasticityProblem<dim>::check_surface(const std::string &surface) const
  {
    const types::boundary_id id = boundary_id(surface);
    for (const auto &face : triangulation.active_face_iterators())
      if (face->at_boundary() && face->boundary_id() == id)
        return;
    throw std::invalid_argument("physical group '" + surface +
                                "' holds no boundary face of the mesh: a load or support on it "
                                "would act on nothing");
  }

  template <int dim>
  const IndexSet &ElasticityProblem<dim>::surface_dofs(const std::string &surface) const
  {
    const auto it = dofs_of_surface.find(surface);
    if (it == dofs_of_surface.end())
      throw std::logic_error("surface '" + surface + "' is neither supported nor coupled");
    return it->second;
  }

  template <int dim>
  void ElasticityProblem<dim>::setup_system(const std::vector<Support>     &supports_,
                                            const std::vector<std::string> &rigid_surfaces_)
  {
    TimerOutput::Scope t(timer, "setup");
    supports       = supports_;
    rigid_surfaces = rigid_surfaces_;
    for (const auto &s : supports)
      check_surface(s.surface);
    for (const auto &s : rigid_surfaces)
      {
        check_surface(s);
        for (const auto &support : supports)
          if (support.surface == s)
            throw std::invalid_argument("surface '" + s +
                                        "' is both supported and rigidly coupled to a load");
      }

    dof_handler.distribute_dofs(*fe);
    support_points.resize(dof_handler.n_dofs());
    DoFTools::map_dofs_to_support_points(*mapping, dof_handler, support_points);

    // DoFs of each named surface, and the constraints: supports by component, rigid couplings
    // on all components. The constraints are homogeneous; prescribed values enter through the
    // `dirichlet` vector of solve_linear_system().
    constraints.clear();
    dofs_of_surface.clear();
    load_introduction_boxes.clear();
    auto add_box = [this](const std::string &surface) {
      Point<dim>               lo, hi;
      bool                     first = true;
      const types::boundary_id id    = boundary_id(surface);
      for (const auto &face : triangulation.active_face_iterators())
        if (face->at_boundary() && face->boundary_id() == id)
          for (const unsigned v : face->vertex_indices())
            {
              const Point<dim> &p = face->vertex(v);
              for (unsigned d = 0; d < dim; ++d)
                {
                  lo[d] = first ? p[d] : std::min(lo[d], p[d]);
                  hi[d] = first ? p[d] : std::max(hi[d], p[d]);
                }
              first = false;
            }
      for (unsigned d = 0; d < dim; ++d)
        {
          lo[d] -= settings.load_introduction_distance;
          hi[d] += settings.load_introduction_distance;
        }
      load_introduction_boxes.emplace_back(lo, hi);
    };

    const FEValuesExtractors::Vector displacement(0);
    for (const auto &support : supports)
      {
        IndexSet all(dof_handler.n_dofs());
        for (unsigned c = 0; c < dim; ++c)
          if (support.components[c])
            {
              ComponentMask mask(dim, false);
              mask.set(c, true);
              const IndexSet dofs =
                DoFTools::extract_boundary_dofs(dof_handler, mask, {boundary_id(support.surface)});
              all.add_indices(dofs);
              for (const auto i : dofs)
                if (!constraints.is_constrained(i))
                  constraints.add_line(i);
            }
        dofs_of_surface[support.surface].add_indices(all);
        bool full = true;
        for (unsigned c = 0; c < dim; ++c)
          full = full && support.components[c];
        if (full)
          add_box(support.surface);
      }
    for (auto &[name, set] : dofs_of_surface)
      set.set_size(dof_handler.n_dofs());
    dof_component.assign(dof_handler.n_dofs(), 0);
    {
      std::vector<types::global_dof_index> idx(fe->n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(idx);
          for (unsigned i = 0; i < idx.size(); ++i)
            dof_component[idx[i]] = fe->system_to_component_index(i).first;
        }
    }
    // Rigid couplings. Master–slave: coupling s owns the masters n_dofs + s m + (t_x, t_y[,
    // t_z], θ...) and every DoF of its surface follows them, u_i = t_c + (θ × (x_i − c))_c,
    // the RBE2 kinematics. Unit motions: the surface is held (homogeneous lines) and moved
    // by the superposed unit motions.
    const bool master_slave = settings.rigid_coupling == RigidCouplingMethod::master_slave;
    n_masters = master_slave ? masters_per_coupling() * rigid_surfaces.size() : 0;
    for (unsigned s = 0; s < rigid_surfaces.size(); ++s)
      {
        const std::string &surface = rigid_surfaces[s];
        const IndexSet     dofs =
          DoFTools::extract_boundary_dofs(dof_handler, ComponentMask(), {boundary_id(surface)});
        dofs_of_surface[surface]        = dofs;
        const Vector3 c                 = surface_centroid(surface);
        rigid_reference_points[surface] = c;
        const types::global_dof_index m0 = dof_handler.n_dofs() + s * masters_per_coupling();
        for (const auto i : dofs)
          if (!constraints.is_constrained(i))
            {
              constraints.add_line(i);
              if (!master_slave)
                continue;
              const unsigned comp = dof_component[i];
              Vector3        r    = to_vector3<dim>(support_points[i]);
              for (unsigned d = 0; d < 3; ++d)
                r[d] -= c[d];
              constraints.add_entry(i, m0 + comp, 1.0);
              // Rotation θ_k about axis k moves x by (e_k × r); in 2-D only about z.
              for (unsigned k = (dim == 3 ? 0 : 2); k < 3; ++k)
                {
                  Vector3 axis{{0, 0, 0}};
                  axis[k]         = 1.0;
                  const double v = cross(axis, r)[comp];
                  if (v != 0)
                    constraints.add_entry(i, m0 + (dim == 3 ? 3 + k : 2), v);
                }
            }
        if (master_slave && dim == 2)
          constraints.add_line(m0 + 3);
        add_box(surface);
      }
    constraints.close();
    if (constraints.n_constraints() == 0)
      throw std::invalid_argument("the model has no support and no rigid coupling: it is free "
                                  "to move and a static solution does not exist");

    stiffness_matrix.clear();
    condensed_matrix.clear();
    if (settings.stiffness_forms != StiffnessForms::condensed)
      {
        DynamicSparsityPattern dsp(dof_handler.n_dofs());
        DoFTools::make_sparsity_pattern(dof_handler, dsp);
        stiffness_matrix.reinit(dsp);
      }
    if (settings.stiffness_forms != StiffnessForms::unconstrained)
      {
        // The condensed pattern on the masters too: what distribute_local_to_global() writes.
        const types::global_dof_index        n_system = dof_handler.n_dofs() + n_masters;
        DynamicSparsityPattern               dsp(n_system);
        std::vector<types::global_dof_index> idx(fe->n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            cell->get_dof_indices(idx);
            constraints.add_entries_local_to_global(idx, dsp, false);
          }
        for (types::global_dof_index m = dof_handler.n_dofs(); m < n_system; ++m)
          dsp.add(m, m);
        condensed_matrix.reinit(dsp);
      }
    cholesky.reset();
    unit_motions = UnitMotions();
  }

  template <int dim>
  void ElasticityProblem<dim>::assemble_system()
  {
    {
      TimerOutput::Scope t(timer, "assembly");
      const bool         unconstrained = stiffness_matrix.m() > 0;
      const bool         condensed     = condensed_matrix.m() > 0;
      if (unconstrained)
        stiffness_matrix = 0;
      if (condensed)
        condensed_matrix = 0;

      struct Copy
      {
        FullMatrix<double>                   cell_matrix;
        std::vector<types::global_dof_index> dof_indices;
      };
      const double lambda = effective_lambda();
      const double mu     = material.mu();
      auto worker = [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
                        StiffnessScratch<dim> &scratch, Copy &copy) {
        scratch.fe_values.reinit(cell);
        cell_stiffness(scratch, lambda, mu, copy.cell_matrix);
        copy.dof_indices.resize(fe->n_dofs_per_cell());
        cell->get_dof_indices(copy.dof_indices);
      };
      auto copier = [&](const Copy &copy) {
        if (unconstrained)
          stiffness_matrix.add(copy.dof_indices, copy.cell_matrix);
        if (condensed)
          constraints.distribute_local_to_global(copy.cell_matrix, copy.dof_indices,
                                                 condensed_matrix);
      };
      WorkStream::run(dof_handler.begin_active(), dof_handler.end(), worker, copier,
                      StiffnessScratch<dim>(*mapping, *fe, *quadrature), Copy());
      if (unconstrained)
        stiffness_matrix.compress(VectorOperation::add);
      if (condensed)
        {
          condensed_matrix.compress(VectorOperation::add);
          // Constrained masters (2-D padding) appear in no cell: a unit-scaled diagonal keeps
          // the condensed matrix regular.
          double scale = 0;
          for (types::global_dof_index i = 0; i < dof_handler.n_dofs() && scale == 0; ++i)
            if (!constraints.is_constrained(i))
              scale = condensed_matrix.diag_element(i);
          for (types::global_dof_index m = dof_handler.n_dofs(); m < condensed_matrix.m(); ++m)
            if (constraints.is_constrained(m))
              condensed_matrix.set(m, m, scale);
          condensed_matrix.compress(VectorOperation::insert);
        }
    }

    preconditioner_ready = false;
    cholesky.reset();
  }

  template <int dim>
  void ElasticityProblem<dim>::setup_preconditioner()
  {
    TimerOutput::Scope t(timer, "preconditioner setup");
    // Near-null space for the aggregation: the rigid-body modes evaluated at the support
    // points (ML's "pre-computed" null space).
    // The masters of a rigid coupling take the rigid motion of their reference point c:
    // translation e_k is t = e_k, rotation e_k × x is t = e_k × c with θ = e_k.
    const unsigned n_modes = n_rigid_modes(dim);
    const auto     n_dofs  = dof_handler.n_dofs();
    const auto     n_rows  = condensed_matrix.m();
    null_space.assign(n_modes * n_rows, 0.0);
    TrilinosWrappers::PreconditionAMG::AdditionalData amg;
    amg.constant_modes.assign(dim, std::vector<bool>(n_rows, false));
    for (types::global_dof_index i = 0; i < n_dofs; ++i)
      {
        const unsigned    c = dof_component[i];
        const Point<dim> &x = support_points[i];
        null_space[c * n_rows + i] = 1.0;
        amg.constant_modes[c][i]   = true;
        if constexpr (dim == 2)
          null_space[2 * n_rows + i] = (c == 0 ? -x[1] : x[0]);
        else
          {
            // Rotations about x, y, z: u = e_k × x.
            null_space[3 * n_rows + i] = (c == 1 ? -x[2] : (c == 2 ? x[1] : 0.0));
            null_space[4 * n_rows + i] = (c == 0 ? x[2] : (c == 2 ? -x[0] : 0.0));
            null_space[5 * n_rows + i] = (c == 0 ? -x[1] : (c == 1 ? x[0] : 0.0));
          }
      }
    for (unsigned s = 0; s < n_masters / masters_per_coupling(); ++s)
      {
        const auto     m0 = n_dofs + s * masters_per_coupling();
        const Vector3 &c  = rigid_reference_points[rigid_surfaces[s]];
        for (unsigned k = 0; k < dim; ++k)
          {
            null_space[k * n_rows + m0 + k] = 1.0;
            amg.constant_modes[k][m0 + k]   = true;
          }
        for (unsigned k = (dim == 3 ? 0 : 2); k < 3; ++k)
          {
            const unsigned mode = dim == 3 ? 3 + k : 2;
            Vector3        axis{{0, 0, 0}};
            axis[k]             = 1.0;
            const Vector3 t     = cross(axis, c);
            for (unsigned d = 0; d < dim; ++d)
              null_space[mode * n_rows + m0 + d] = t[d];
            null_space[mode * n_rows + m0 + (dim == 3 ? 3 + k : 2)] = 1.0;
          }
      }

    amg.elliptic              = true;
    amg.higher_order_elements = settings.degree > 1 && settings.higher_order_elements;
    amg.aggregation_threshold = settings.aggregation_threshold;
    amg.smoother_sweeps       = settings.smoother_sweeps;
    amg.smoother_type         = settings.smoother_type.c_str();
    Teuchos::ParameterList              ml;
    std::unique_ptr<Epetra_MultiVector> constant_modes;
    amg.set_parameters(ml, constant_modes, condensed_matrix);
    ml.set("null space: type", "pre-computed");
    ml.set("null space: dimension", static_cast<int>(n_modes));
    ml.set("null space: vectors", null_space.data());
    ml.set("null space: add default vectors", false);
    if (!settings.smoothed_aggregation)
      ml.set("aggregation: damping factor", 0.0);
    // ML amalgamates dim consecutive rows into one node when the numbering is nodal, which
    // FESystem's is (the masters come in blocks of dim too).
    bool nodal = n_rows % dim == 0;
    for (types::global_dof_index i = 0; i < n_dofs && nodal; ++i)
      nodal = dof_component[i] == i % dim;
    ml.set("PDE equations", nodal ? dim : 1);
    preconditioner.initialize(condensed_matrix, ml);
    preconditioner_ready = true;
  }

  template <int dim>
  void ElasticityProblem<dim>::assemble_mass_matrix()
  {
    TimerOutput::Scope t(timer, "mass matrix assembly");
    if (mass_matrix.m() != dof_handler.n_dofs())
      {
        DynamicSparsityPattern dsp(dof_handler.n_dofs());
        DoFTools::make_sparsity_pattern(dof_handler, dsp);
        mass_matrix.reinit(dsp);
      }
    mass_matrix = 0;
    // M_e = Σ_q ρ φ_i · φ_j JxW, exact for degree-2p integrands with p + 1 points.
    std::unique_ptr<Quadrature<dim>> q_mass;
    if (simplex)
      q_mass = std::make_unique<QGaussSimplex<dim>>(settings.degree + 1);
    else
      q_mass = std::make_unique<QGauss<dim>>(settings.degree + 1);
    FEValues<dim>      fe_values(*mapping, *fe, *q_mass, update_values | update_JxW_values);
    const unsigned     n = fe->n_dofs_per_cell();
    FullMatrix<double> cell_matrix(n, n);
    std::vector<types::global_dof_index> idx(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        cell_matrix = 0;
        for (const unsigned q : fe_values.quadrature_point_indices())
          for (unsigned i = 0; i < n; ++i)
            {
              const unsigned ci = fe->system_to_component_index(i).first;
              for (unsigned j = 0; j < n; ++j)
                if (fe->system_to_component_index(j).first == ci)
                  cell_matrix(i, j) += material.density * fe_values.shape_value(i, q) *
                                       fe_values.shape_value(j, q) * fe_values.JxW(q);
            }
        cell->get_dof_indices(idx);
        mass_matrix.add(idx, cell_matrix);
      }
    mass_matrix.compress(VectorOperation::add);
  }

  template <int dim>
  std::pair<double, Point<dim>>
  ElasticityProblem<dim>::surface_area_and_moment(const std::string &surface) const
  {
    const types::boundary_id id = boundary_id(surface);
    FEFaceValues<dim> fv(*mapping, *fe, *face_quadrature, update_JxW_values | update_quadrature_points);
    double            area = 0;
    Point<dim>        moment;
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const unsigned f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == id)
          {
            fv.reinit(cell, f);
            for (const unsigned q : fv.quadrature_point_indices())
              {
                area += fv.JxW(q);
                moment += fv.JxW(q) * fv.quadrature_point(q);
              }
          }
    return {area, moment};
  }

  template <int dim>
  double ElasticityProblem<dim>::surface_area(const std::string &surface) const
  {
    return surface_area_and_moment(surface).first;
  }

  template <int dim>
  Vector3 ElasticityProblem<dim>::surface_centroid(const std::string &surface) const
  {
    const auto [area, moment] = surface_area_and_moment(surface);
    return to_vector3<dim>(Point<dim>(moment / area));
  }

  template <int dim>
  TrilinosVector ElasticityProblem<dim>::assemble_load_vector(const LoadCase &load_case)
  {
    TimerOutput::Scope t(timer, "load vector");
    TrilinosVector     f_out = make_vector(dof_handler.n_dofs());
    Vector<double>     f(dof_handler.n_dofs());
    const unsigned     n = fe->n_dofs_per_cell();
    Vector<double>     cell_rhs(n);
    std::vector<types::global_dof_index> idx(n);

    // Body force ρ g.
    bool has_gravity = false;
    for (unsigned d = 0; d < dim; ++d)
      has_gravity = has_gravity || load_case.gravity[d] != 0;
    if (has_gravity)
      {
        FEValues<dim> fv(*mapping, *fe, *quadrature, update_values | update_JxW_values);
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            fv.reinit(cell);
            cell_rhs = 0;
            for (const unsigned q : fv.quadrature_point_indices())
              for (unsigned i = 0; i < n; ++i)
                {
                  const unsigned c = fe->system_to_component_index(i).first;
                  cell_rhs(i) += material.density * load_case.gravity[c] *
                                 fv.shape_value(i, q) * fv.JxW(q);
                }
            cell->get_dof_indices(idx);
            for (unsigned i = 0; i < n; ++i)
              f(idx[i]) += cell_rhs(i);
          }
      }

    // Surface loads: a traction function per surface, summed over the load's kinds.
    using TractionOf = std::function<Vector3(const Point<dim> &, const Tensor<1, dim> &)>;
    std::vector<std::pair<types::boundary_id, TractionOf>> surface_loads;
    for (const auto &[surface, t] : load_case.tractions)
      {
        check_surface(surface);
        surface_loads.emplace_back(boundary_id(surface),
                                   [t](const Point<dim> &, const Tensor<1, dim> &) { return t; });
      }
    for (const auto &[surface, fn] : load_case.traction_functions)
      {
        check_surface(surface);
        surface_loads.emplace_back(boundary_id(surface),
                                   [fn](const Point<dim> &x, const Tensor<1, dim> &) {
                                     return fn(to_vector3<dim>(x));
                                   });
      }
    for (const auto &[surface, p] : load_case.pressures)
      {
        check_surface(surface);
        surface_loads.emplace_back(boundary_id(surface),
                                   [p](const Point<dim> &, const Tensor<1, dim> &normal) {
                                     Vector3 t{{0, 0, 0}};
                                     for (unsigned d = 0; d < dim; ++d)
                                       t[d] = -p * normal[d];
                                     return t;
                                   });
      }
    for (const auto &load : load_case.remote_loads)
      {
        check_surface(load.surface);
        if (load.coupling != Coupling::averaging)
          continue;
        // Averaging coupling: t = F/A + ω × r with J ω = M_c (moment about the centroid c).
        const Vector3 c    = surface_centroid(load.surface);
        const double  area = surface_area(load.surface);
        const Vector3 m_c  = moment_about(load, c);
        FullMatrix<double>       J(3, 3);
        const types::boundary_id id = boundary_id(load.surface);
        FEFaceValues<dim> fvq(*mapping, *fe, *face_quadrature, update_JxW_values | update_quadrature_points);
        for (const auto &cell : dof_handler.active_cell_iterators())
          for (const unsigned fi : cell->face_indices())
            if (cell->face(fi)->at_boundary() && cell->face(fi)->boundary_id() == id)
              {
                fvq.reinit(cell, fi);
                for (const unsigned q : fvq.quadrature_point_indices())
                  {
                    Vector3 r = to_vector3<dim>(fvq.quadrature_point(q));
                    for (unsigned d = 0; d < 3; ++d)
                      r[d] -= c[d];
                    const double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                    for (unsigned a = 0; a < 3; ++a)
                      for (unsigned b = 0; b < 3; ++b)
                        J(a, b) += ((a == b ? rr : 0.0) - r[a] * r[b]) * fvq.JxW(q);
                  }
              }
        Vector3 omega{{0, 0, 0}};
        if constexpr (dim == 2)
          omega[2] = m_c[2] / J(2, 2);
        else
          {
            FullMatrix<double> J_inv(3, 3);
            J_inv.invert(J);
            for (unsigned a = 0; a < 3; ++a)
              for (unsigned b = 0; b < 3; ++b)
                omega[a] += J_inv(a, b) * m_c[b];
          }
        const Vector3 force = load.force;
        surface_loads.emplace_back(id, [=](const Point<dim> &x, const Tensor<1, dim> &) {
          Vector3 r = to_vector3<dim>(x);
          for (unsigned d = 0; d < 3; ++d)
            r[d] -= c[d];
          const Vector3 w = cross(omega, r);
          Vector3       t;
          for (unsigned d = 0; d < 3; ++d)
            t[d] = force[d] / area + w[d];
          return t;
        });
      }

    if (!surface_loads.empty())
      {
        FEFaceValues<dim> fv(*mapping, *fe, *face_quadrature,
                             update_values | update_JxW_values | update_quadrature_points |
                               update_normal_vectors);
        for (const auto &cell : dof_handler.active_cell_iterators())
          for (const unsigned fi : cell->face_indices())
            if (cell->face(fi)->at_boundary())
              {
                const types::boundary_id id = cell->face(fi)->boundary_id();
                bool                     hit = false;
                for (const auto &[sid, fn] : surface_loads)
                  hit = hit || sid == id;
                if (!hit)
                  continue;
                fv.reinit(cell, fi);
                cell_rhs = 0;
                for (const auto &[sid, fn] : surface_loads)
                  if (sid == id)
                    for (const unsigned q : fv.quadrature_point_indices())
                      {
                        const Vector3 t = fn(fv.quadrature_point(q), fv.normal_vector(q));
                        for (unsigned i = 0; i < n; ++i)
                          {
                            const unsigned c = fe->system_to_component_index(i).first;
                            cell_rhs(i) += t[c] * fv.shape_value(i, q) * fv.JxW(q);
                          }
                      }
                cell->get_dof_indices(idx);
                for (unsigned i = 0; i < n; ++i)
                  f(idx[i]) += cell_rhs(i);
              }
      }
    for (types::global_dof_index i = 0; i < f.size(); ++i)
      f_out(i) = f(i);
    f_out.compress(VectorOperation::insert);
    return f_out;
  }

  template <int dim>
  TrilinosVector ElasticityProblem<dim>::rigid_motion(const unsigned int mode,
                                                      const Vector3     &reference) const
  {
    TrilinosVector u = make_vector(dof_handler.n_dofs());
    std::vector<types::global_dof_index> idx(fe->n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(idx);
        for (unsigned i = 0; i < idx.size(); ++i)
          {
            const unsigned c = fe->system_to_component_index(i).first;
            Vector3        r = to_vector3<dim>(support_points[idx[i]]);
            for (unsigned d = 0; d < 3; ++d)
              r[d] -= reference[d];
            const unsigned w = wrench_component<dim>(mode);
            double         value;
            if (w < 3)
              value = (c == w) ? 1.0 : 0.0;
            else
              {
                Vector3 axis{{0, 0, 0}};
                axis[w - 3] = 1.0;
                value       = cross(axis, r)[c];
              }
            u(idx[i]) = value;
          }
      }
    u.compress(VectorOperation::insert);
    return u;
  }

  template <int dim>
  unsigned int ElasticityProblem<dim>::solve_linear_system(const TrilinosVector &f,
                                                           const TrilinosVector &dirichlet,
                                                           TrilinosVector       &u,
                                                           const Vector<double> &master_load,
                                                           Vector<double>       *masters)
  {
    // u = C x + u_g with u_g the prescribed values on the held DoFs (homogeneous lines) and C
    // the constraints' map from the free DoFs and masters; x solves the condensed system
    // Cᵀ K C x = Cᵀ (f − K u_g) + w, w the wrench on the masters.
    const types::global_dof_index n_dofs = dof_handler.n_dofs();
    TrilinosVector                u_g    = make_vector(n_dofs);
    std::vector<bool>             prescribed(n_dofs, false);
    bool                          any_prescribed = false;
    for (const auto &line : constraints.get_lines())
      if (line.index < n_dofs && line.entries.empty())
        {
          const double value = dirichlet(line.index);
          u_g(line.index)    = value;
          if (value != 0)
            prescribed[line.index] = any_prescribed = true;
        }
    u_g.compress(VectorOperation::insert);

    TrilinosVector b = f;
    if (any_prescribed)
      b -= stiffness_product_near(prescribed, u_g);

    Vector<double> rhs(n_dofs + n_masters);
    for (types::global_dof_index i = 0; i < n_dofs; ++i)
      rhs(i) = b(i);
    if (master_load.size() != 0)
      {
        AssertDimension(master_load.size(), n_masters);
        for (unsigned m = 0; m < n_masters; ++m)
          rhs(n_dofs + m) += master_load(m);
      }
    for (const auto &line : constraints.get_lines())
      {
        for (const auto &[j, a] : line.entries)
          rhs(j) += a * rhs(line.index);
        rhs(line.index) = 0;
      }

    Vector<double> x(rhs.size());
    const unsigned iterations = rhs.l2_norm() > 0 ? solve_condensed(rhs, x) : 0;
    solve_iterations.push_back(iterations);
    constraints.distribute(x);
    u = u_g;
    for (types::global_dof_index i = 0; i < n_dofs; ++i)
      u(i) += x(i);
    u.compress(VectorOperation::insert);
    if (masters)
      {
        masters->reinit(n_masters);
        for (unsigned m = 0; m < n_masters; ++m)
          (*masters)(m) = x(n_dofs + m);
      }
    return iterations;
  }

  template <int dim>
  unsigned int ElasticityProblem<dim>::solve_condensed(const Vector<double> &b, Vector<double> &x)
  {
    if (condensed_matrix.m() == 0)
      throw std::logic_error("a solve needs the condensed stiffness matrix (Settings::"
                             "stiffness_forms condensed or both, then assemble_system())");
    if (settings.solver == LinearSolver::cholesky)
      {
        if (!cholesky)
          {
            TimerOutput::Scope t(timer, "Cholesky factorisation");
            cholesky = std::make_unique<SparseCholesky>(
              to_eigen(condensed_matrix, true),
              "the stiffness matrix with its supports and couplings (a rigid-body motion may be "
              "left free)");
          }
        TimerOutput::Scope t(timer, "Cholesky solve");
        const Eigen::Map<const Eigen::VectorXd> rhs(b.begin(), b.size());
        Eigen::Map<Eigen::VectorXd>(x.begin(), x.size()) = cholesky->solve(rhs);
        return 0;
      }

    if (!preconditioner_ready)
      setup_preconditioner();
    TimerOutput::Scope t(timer, "CG solve");
    TrilinosVector     rhs = make_vector(b.size()), solution = make_vector(b.size());
    for (types::global_dof_index i = 0; i < b.size(); ++i)
      rhs(i) = b(i);
    rhs.compress(VectorOperation::insert);
    SolverControl            control(settings.max_iterations, settings.relative_tolerance * b.l2_norm());
    SolverCG<TrilinosVector> cg(control);
    try
      {
        cg.solve(condensed_matrix, solution, rhs, preconditioner);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        throw std::runtime_error("CG did not converge in " + std::to_string(e.last_step) +
                                 " iterations (residual " + std::to_string(e.last_residual) +
                                 "): the supports may leave a rigid-body motion free");
      }
    for (types::global_dof_index i = 0; i < b.size(); ++i)
      x(i) = solution(i);
    return control.last_step();
  }

  template <int dim>
  SurfaceWrench ElasticityProblem<dim>::surface_wrench(const std::string    &surface,
                                                       const TrilinosVector &u,
                                                       const TrilinosVector &f,
                                                       const Vector3        &reference) const
  {
    const IndexSet   &dofs = surface_dofs(surface);
    std::vector<bool> on_surface(dof_handler.n_dofs(), false);
    for (const auto i : dofs)
      on_surface[i] = true;
    TrilinosVector r = stiffness_product_near(on_surface, u);
    r -= f;
    SurfaceWrench w;
    w.reference_point = reference;
    for (const auto i : dofs)
      {
        const unsigned c = dof_component[i];
        Vector3        force{{0, 0, 0}};
        force[c]    = r(i);
        Vector3 arm = to_vector3<dim>(support_points[i]);
        for (unsigned d = 0; d < 3; ++d)
          arm[d] -= reference[d];
        const Vector3 m = cross(arm, force);
        w.force[c] += force[c];
        for (unsigned d = 0; d < 3; ++d)
          w.moment[d] += m[d];
      }
    return w;
  }

  template <int dim>
  TrilinosVector ElasticityProblem<dim>::stiffness_product_near(const std::vector<bool> &marked,
                                                                const TrilinosVector    &u) const
  {
    TrilinosVector                       out = make_vector(dof_handler.n_dofs());
    StiffnessScratch<dim>                scratch(*mapping, *fe, *quadrature);
    FullMatrix<double>                   K_e;
    const unsigned                       n = fe->n_dofs_per_cell();
    std::vector<types::global_dof_index> idx(n);
    Vector<double>                       u_e(n), r_e(n);
    const double                         lambda = effective_lambda();
    const double                         mu     = material.mu();
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(idx);
        if (std::none_of(idx.begin(), idx.end(), [&](const auto i) { return marked[i]; }))
          continue;
        scratch.fe_values.reinit(cell);
        cell_stiffness(scratch, lambda, mu, K_e);
        for (unsigned i = 0; i < n; ++i)
          u_e(i) = u(idx[i]);
        K_e.vmult(r_e, u_e);
        for (unsigned i = 0; i < n; ++i)
          out(idx[i]) += r_e(i);
      }
    out.compress(VectorOperation::add);
    return out;
  }

  template <int dim>
  const TrilinosWrappers::SparseMatrix &ElasticityProblem<dim>::get_stiffness_matrix() const
  {
    if (settings.stiffness_forms == StiffnessForms::condensed)
      throw std::logic_error("the unconstrained stiffness matrix is assembled only with "
                             "Settings::stiffness_forms unconstrained or both");
    return stiffness_matrix;
  }

  template <int dim>
  void ElasticityProblem<dim>::compute_unit_motions()
  {
    if (unit_motions.ready)
      return;
    const unsigned n_modes = n_rigid_modes(dim);
    const unsigned n_total = n_modes * rigid_surfaces.size();
    unit_motions.fields.clear();
    unit_motions.wrench_matrix.reinit(n_total, n_total);
    const TrilinosVector zero = make_vector(dof_handler.n_dofs());
    for (unsigned s = 0; s < rigid_surfaces.size(); ++s)
      {
        const IndexSet &dofs = surface_dofs(rigid_surfaces[s]);
        for (unsigned m = 0; m < n_modes; ++m)
          {
            const TrilinosVector motion =
              rigid_motion(m, rigid_reference_points[rigid_surfaces[s]]);
            TrilinosVector dirichlet = make_vector(dof_handler.n_dofs());
            for (const auto i : dofs)
              dirichlet(i) = motion(i);
            dirichlet.compress(VectorOperation::insert);
            TrilinosVector u = make_vector(dof_handler.n_dofs());
            solve_linear_system(zero, dirichlet, u);
            for (unsigned t = 0; t < rigid_surfaces.size(); ++t)
              {
                const SurfaceWrench w = surface_wrench(rigid_surfaces[t], u, zero,
                                                       rigid_reference_points[rigid_surfaces[t]]);
                for (unsigned k = 0; k < n_modes; ++k)
                  unit_motions.wrench_matrix(t * n_modes + k, s * n_modes + m) =
                    wrench_value(w, wrench_component<dim>(k));
              }
            unit_motions.fields.push_back(std::move(u));
          }
      }
    unit_motions.ready = true;
  }

  template <int dim>
  bool ElasticityProblem<dim>::in_load_introduction_zone(const Point<dim> &p) const
  {
    for (const auto &[lo, hi] : load_introduction_boxes)
      {
        bool inside = true;
        for (unsigned d = 0; d < dim; ++d)
          inside = inside && p[d] >= lo[d] && p[d] <= hi[d];
        if (inside)
          return true;
      }
    return false;
  }

  template <int dim>
  std::pair<StressPeak, StressPeak>
  ElasticityProblem<dim>::stress_peaks(const TrilinosVector &u) const
  {
    return stress_peaks(u, nullptr);
  }

  template <int dim>
  std::pair<StressPeak, StressPeak>
  ElasticityProblem<dim>::stress_peaks(const TrilinosVector &u, StressPeak *nodal_average) const
  {
    TimerOutput::Scope t(timer, "stress evaluation");
    const Quadrature<dim> q = vertex_quadrature<dim>(triangulation.begin_active()->reference_cell());
    FEValues<dim> fv(*mapping, *fe, q, update_gradients | update_quadrature_points);
    const FEValuesExtractors::Vector     displacement(0);
    std::vector<SymmetricTensor<2, dim>> strain(q.size());
    StressPeak                           body, zone;
    const double lambda = material.lambda(), mu = material.mu();
    // Vertex sums of the stress tensor (Voigt) and the number of cells adding to each.
    std::vector<std::array<double, 6>> vertex_stress;
    std::vector<unsigned int>          vertex_cells;
    std::vector<Point<dim>>            vertex_position;
    if (nodal_average)
      {
        vertex_stress.assign(triangulation.n_vertices(), std::array<double, 6>{});
        vertex_cells.assign(triangulation.n_vertices(), 0);
        vertex_position.resize(triangulation.n_vertices());
      }
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fv.reinit(cell);
        fv[displacement].get_function_symmetric_gradients(u, strain);
        for (unsigned k = 0; k < q.size(); ++k)
          {
            const auto   sigma = cauchy_stress<dim>(strain[k], lambda, mu, settings.plane_stress);
            const double vm    = von_mises(sigma);
            StressPeak &peak = in_load_introduction_zone(fv.quadrature_point(k)) ? zone : body;
            if (vm > peak.von_mises)
              {
                peak.von_mises = vm;
                peak.location  = to_vector3<dim>(fv.quadrature_point(k));
              }
            if (nodal_average)
              {
                // The vertex quadrature lists the cell's vertices in order.
                const auto v = cell->vertex_index(k);
                for (unsigned c = 0; c < 6; ++c)
                  vertex_stress[v][c] += sigma[c];
                ++vertex_cells[v];
                vertex_position[v] = fv.quadrature_point(k);
              }
          }
      }
    if (nodal_average)
      {
        *nodal_average = StressPeak();
        for (unsigned v = 0; v < vertex_cells.size(); ++v)
          if (vertex_cells[v] > 0 && !in_load_introduction_zone(vertex_position[v]))
            {
              std::array<double, 6> mean = vertex_stress[v];
              for (double &c : mean)
                c /= vertex_cells[v];
              const double vm = von_mises(mean);
              if (vm > nodal_average->von_mises)
                {
                  nodal_average->von_mises = vm;
                  nodal_average->location  = to_vector3<dim>(vertex_position[v]);
                }
            }
      }
    return {body, zone};
  }

  template <int dim>
  std::array<double, 6>
  ElasticityProblem<dim>::stress_at(const typename DoFHandler<dim>::active_cell_iterator &cell,
                                    const Point<dim> &reference_point,
                                    const TrilinosVector &u) const
  {
    const Quadrature<dim> q(std::vector<Point<dim>>{reference_point}, std::vector<double>{1.0});
    FEValues<dim>         fv(*mapping, *fe, q, update_gradients);
    fv.reinit(cell);
    std::vector<SymmetricTensor<2, dim>> strain(1);
    fv[FEValuesExtractors::Vector(0)].get_function_symmetric_gradients(u, strain);
    return cauchy_stress<dim>(strain[0], material.lambda(), material.mu(), settings.plane_stress);
  }

  template <int dim>
  StaticSolution ElasticityProblem<dim>::solve(const LoadCase &load_case)
  {
    StaticSolution solution;
    solution.load_case = load_case.name;

    const TrilinosVector f = assemble_load_vector(load_case);

    // Prescribed support displacements; rigid couplings held at zero in the base solution.
    TrilinosVector dirichlet = make_vector(dof_handler.n_dofs());
    {
      std::vector<types::global_dof_index> idx(fe->n_dofs_per_cell());
      for (const auto &support : supports)
        {
          const IndexSet &dofs = surface_dofs(support.surface);
          for (const auto &cell : dof_handler.active_cell_iterators())
            {
              cell->get_dof_indices(idx);
              for (unsigned i = 0; i < idx.size(); ++i)
                if (dofs.is_element(idx[i]))
                  dirichlet(idx[i]) = support.displacement[fe->system_to_component_index(i).first];
            }
        }
      dirichlet.compress(VectorOperation::insert);
    }
    for (const auto &load : load_case.remote_loads)
      if (load.coupling == Coupling::rigid &&
          std::find(rigid_surfaces.begin(), rigid_surfaces.end(), load.surface) == rigid_surfaces.end())
        throw std::logic_error("rigid remote load on '" + load.surface +
                               "', which setup_system() was not told to couple");
    // The applied wrench of every rigid coupling about its reference point.
    std::vector<SurfaceWrench> applied(rigid_surfaces.size());
    for (unsigned s = 0; s < rigid_surfaces.size(); ++s)
      {
        const Vector3 &c = rigid_reference_points[rigid_surfaces[s]];
        for (const auto &load : load_case.remote_loads)
          if (load.coupling == Coupling::rigid && load.surface == rigid_surfaces[s])
            {
              const Vector3 m = moment_about(load, c);
              for (unsigned d = 0; d < 3; ++d)
                {
                  applied[s].force[d] += load.force[d];
                  applied[s].moment[d] += m[d];
                }
            }
      }
    const unsigned n_modes = n_rigid_modes(dim);

    solution.displacement = make_vector(dof_handler.n_dofs());
    if (n_masters > 0)
      {
        // Master–slave: the wrenches act on the masters, whose solution is the rigid motion.
        Vector<double> master_load(n_masters), masters;
        for (unsigned s = 0; s < rigid_surfaces.size(); ++s)
          for (unsigned k = 0; k < n_modes; ++k)
            master_load(s * masters_per_coupling() + k) =
              wrench_value(applied[s], wrench_component<dim>(k));
        solution.cg_iterations =
          solve_linear_system(f, dirichlet, solution.displacement, master_load, &masters);
        for (unsigned s = 0; s < rigid_surfaces.size(); ++s)
          {
            std::array<double, 6> motion{};
            for (unsigned k = 0; k < n_modes; ++k)
              motion[wrench_component<dim>(k)] = masters(s * masters_per_coupling() + k);
            solution.coupling_motions[rigid_surfaces[s]] = motion;
          }
      }
    else
      solution.cg_iterations = solve_linear_system(f, dirichlet, solution.displacement);

    // Unit motions: superpose them with amplitudes a such that every coupled surface
    // receives exactly its applied wrench, Σ_m W_m a_m = W_applied − W_0.
    if (n_masters == 0 && !rigid_surfaces.empty())
      {
        compute_unit_motions();
        Vector<double> residual(n_modes * rigid_surfaces.size());
        for (unsigned s = 0; s < rigid_surfaces.size(); ++s)
          {
            const Vector3      &c  = rigid_reference_points[rigid_surfaces[s]];
            const SurfaceWrench w0 = surface_wrench(rigid_surfaces[s], solution.displacement, f, c);
            for (unsigned k = 0; k < n_modes; ++k)
              residual(s * n_modes + k) = wrench_value(applied[s], wrench_component<dim>(k)) -
                                          wrench_value(w0, wrench_component<dim>(k));
          }
        FullMatrix<double> inverse(unit_motions.wrench_matrix.m());
        try
          {
            inverse.invert(unit_motions.wrench_matrix);
          }
        catch (...)
          {
            throw std::runtime_error("the rigid couplings can move without resistance: support "
                                     "the model so that no rigid-body motion is left free");
          }
        Vector<double> amplitudes(residual.size());
        inverse.vmult(amplitudes, residual);
        for (unsigned j = 0; j < amplitudes.size(); ++j)
          solution.displacement.add(amplitudes(j), unit_motions.fields[j]);
        for (unsigned s = 0; s < rigid_surfaces.size(); ++s)
          {
            std::array<double, 6> motion{};
            for (unsigned k = 0; k < n_modes; ++k)
              motion[wrench_component<dim>(k)] = amplitudes(s * n_modes + k);
            solution.coupling_motions[rigid_surfaces[s]] = motion;
          }
      }

    for (const auto &support : supports)
      solution.surface_wrenches[support.surface] =
        surface_wrench(support.surface, solution.displacement, f, surface_centroid(support.surface));
    for (const auto &surface : rigid_surfaces)
      solution.surface_wrenches[surface] =
        surface_wrench(surface, solution.displacement, f, rigid_reference_points[surface]);

    solution.equilibrium_error = equilibrium_error(load_case, solution);

    std::tie(solution.peak_body, solution.peak_load_introduction) =
      stress_peaks(solution.displacement, &solution.peak_body_nodal_average);
    return solution;
  }

  template <int dim>
  double ElasticityProblem<dim>::equilibrium_error(const LoadCase       &load_case,
                                                   const StaticSolution &solution) const
  {
    // Static equilibrium of the whole body: the support reactions balance every applied
    // force. Only resultants known without integration are summed; a case with any other
    // load is not checked.
    const bool other_loads = !load_case.pressures.empty() ||
                             !load_case.traction_functions.empty() ||
                             std::abs(load_case.gravity[0]) + std::abs(load_case.gravity[1]) +
                                 std::abs(load_case.gravity[2]) > 0;
    if (other_loads)
      return std::numeric_limits<double>::quiet_NaN();
    Vector3 applied{{0, 0, 0}}, reaction{{0, 0, 0}};
    for (const auto &load : load_case.remote_loads)
      for (unsigned d = 0; d < 3; ++d)
        applied[d] += load.force[d];
    for (const auto &[surface, t] : load_case.tractions)
      {
        const double area = surface_area(surface);
        for (unsigned d = 0; d < 3; ++d)
          applied[d] += t[d] * area;
      }
    for (const auto &support : supports)
      for (unsigned d = 0; d < 3; ++d)
        reaction[d] += solution.surface_wrenches.at(support.surface).force[d];
    double residual = 0, applied_norm = 0;
    for (unsigned d = 0; d < dim; ++d)
      {
        residual += std::pow(reaction[d] + applied[d], 2);
        applied_norm += std::pow(applied[d], 2);
      }
    return applied_norm > 0 ? std::sqrt(residual / applied_norm)
                            : std::numeric_limits<double>::quiet_NaN();
  }

  template <int dim>
  void ElasticityProblem<dim>::output_results(const StaticSolution        &solution,
                                              const std::filesystem::path &vtu) const
  {
    TimerOutput::Scope t(timer, "output");
    DataOut<dim>       data_out;
    data_out.attach_dof_handler(dof_handler);
    const std::vector<std::string> names(dim, "displacement");
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(solution.displacement, names, DataOut<dim>::type_dof_data, kinds);
    StressPostprocessor<dim> stress(material.lambda(), material.mu(), settings.plane_stress);
    data_out.add_data_vector(solution.displacement, stress);
    data_out.build_patches(*mapping, simplex ? 1 : settings.degree);
    DataOutBase::VtkFlags flags;
    flags.compression_level = DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(flags);
    io::AtomicOutputFile out(vtu);
    data_out.write_vtu(out.stream());
    out.commit();
  }

  template class ElasticityProblem<2>;
  template class ElasticityProblem<3>;
} // namespace seiche::fe
