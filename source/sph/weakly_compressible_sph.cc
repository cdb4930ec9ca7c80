#include <seiche/sph/weakly_compressible_sph.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#if defined(__AVX512F__)
#  include <immintrin.h>
#endif

namespace seiche::sph
{
  namespace
  {
    // Below this many particles a step is too short to share between threads: the fork and
    // the barriers would cost more than they save.
    constexpr std::size_t parallel_threshold = 4000;

    std::string describe_stop(const double time, const std::string &reason)
    {
      std::ostringstream s;
      s << "SPH run stopped at t = " << time << " s: " << reason;
      return s.str();
    }

    constexpr std::size_t simd_width = 16;

    /// The sum (or maximum) of the 16 lanes of a, by halving: four vector operations, not a
    /// chain of scalar ones.
    template <class Real, class Op>
    inline Real reduce_lanes(Real *a, const Op &op)
    {
      static_assert(simd_width == 16);
#pragma omp simd
      for (std::size_t l = 0; l < 8; ++l)
        a[l] = op(a[l], a[l + 8]);
#pragma omp simd
      for (std::size_t l = 0; l < 4; ++l)
        a[l] = op(a[l], a[l + 4]);
      a[0] = op(a[0], a[2]);
      a[1] = op(a[1], a[3]);
      return op(a[0], a[1]);
    }

    template <class Real>
    inline Real sum_lanes(Real *a)
    {
      return reduce_lanes(a, [](const Real x, const Real y) { return x + y; });
    }

    template <class Real>
    inline Real max_lanes(Real *a)
    {
      return reduce_lanes(a, [](const Real x, const Real y) { return std::max(x, y); });
    }

    /// Appends to the arrays `to`, from index `kept` on, the candidates j in [begin, end) of
    /// the arrays `from` that lie within √limit2 of the box [lo, hi] (and are fluid, where
    /// fluid_only), in index order; returns the new count. Only the arrays listed in `used`
    /// are read and written. `from` must hold simd_width entries past `end`, and `to`
    /// simd_width past the final count: the AVX-512 path loads and stores whole vectors.
    ///
    /// The box is the bounding box of a cell's particles i, so no i is nearer to a dropped
    /// candidate than √limit2: along each axis the distance to the box, max(lo − x, x − hi,
    /// 0), is at most |x_i − x|, and rounding is monotone, so a limit2 a little above (2h)²
    /// keeps every candidate that the pair test r² < (2h)² accepts. Both paths keep the
    /// same candidates in the same order.
    template <int dim, class Real, std::size_t n_used>
    std::size_t filter_candidates(const std::array<const Real *, 12> &from,
                                  const std::uint32_t begin, const std::uint32_t end,
                                  const std::array<Real *, 12> &to, std::size_t kept,
                                  const std::array<int, n_used> &used, const Real *lo,
                                  const Real *hi, const Real limit2, const bool fluid_only)
    {
#if defined(__AVX512F__)
      if constexpr (std::is_same_v<Real, float>)
        {
          // The register form of vcompressps, then a plain store of the whole vector (its
          // tail is overwritten by the next one): the form that compresses into memory is
          // microcoded and much slower on AMD Zen 4.
          static_assert(simd_width == 16);
          const __m512    zero = _mm512_setzero_ps(), limit = _mm512_set1_ps(limit2);
          const __mmask16 all  = 0xffff;
          __m512          l[dim], u[dim];
          for (int d = 0; d < dim; ++d)
            {
              l[d] = _mm512_set1_ps(lo[d]);
              u[d] = _mm512_set1_ps(hi[d]);
            }
          for (std::uint32_t j = begin; j < end; j += simd_width)
            {
              __m512 r2 = zero;
              for (int d = 0; d < dim; ++d)
                {
                  const __m512 x = _mm512_loadu_ps(from[d] + j);
                  // max through the zero-masking form with every lane set: the plain
                  // _mm512_max_ps trips GCC 12's -Wmaybe-uninitialized (its undefined source).
                  const __m512 e = _mm512_maskz_max_ps(
                    all, _mm512_maskz_max_ps(all, _mm512_sub_ps(l[d], x), _mm512_sub_ps(x, u[d])),
                    zero);
                  r2 = _mm512_add_ps(r2, _mm512_mul_ps(e, e));
                }
              __mmask16 keep = _mm512_cmp_ps_mask(r2, limit, _CMP_LT_OQ);
              if (end - j < simd_width)
                keep &= __mmask16((1u << (end - j)) - 1u);
              if (fluid_only)
                keep &= _mm512_cmp_ps_mask(_mm512_loadu_ps(from[10] + j), zero, _CMP_GT_OQ);
              if (keep == 0)
                continue;
              for (const int a : used)
                _mm512_storeu_ps(to[a] + kept,
                                 _mm512_maskz_compress_ps(keep, _mm512_loadu_ps(from[a] + j)));
              kept += std::size_t(_mm_popcnt_u32(unsigned(keep)));
            }
          return kept;
        }
#endif
      for (std::uint32_t j = begin; j < end; ++j)
        {
          Real r2 = 0;
          for (int d = 0; d < dim; ++d)
            {
              const Real x = from[d][j];
              const Real e = std::max(std::max(lo[d] - x, x - hi[d]), Real(0));
              r2           = r2 + e * e;
            }
          if (r2 < limit2 && (!fluid_only || from[10][j] > Real(0)))
            {
              for (const int a : used)
                to[a][kept] = from[a][j];
              ++kept;
            }
        }
      return kept;
    }

    /// Particles per chunk of the loops that each thread runs over its own contiguous range
    /// (CellLinkedList::thread_range): the wrench is summed per chunk, then over the chunks
    /// in order, so that it does not depend on the thread count.
    constexpr std::size_t chunk_size = 256;
  } // namespace

  SimulationStopped::SimulationStopped(const double time, const std::string &reason)
    : std::runtime_error(describe_stop(time, reason))
    , time(time)
    , reason(reason)
  {}

  template <int dim>
  WeaklyCompressibleSPH<dim>::WeaklyCompressibleSPH(const FluidParameters &parameters)
    : prm(parameters)
    , eos(parameters.reference_density, parameters.speed_of_sound, parameters.gamma)
    , h(parameters.smoothing_length<dim>())
  {
    prm.validate();
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::add_fluid(const std::vector<Point>  &positions,
                                             const std::vector<double> &densities,
                                             const double               mass)
  {
    if (positions.size() != densities.size())
      throw std::invalid_argument("add_fluid: as many densities as positions are needed");
    if (initialized)
      throw std::logic_error("add_fluid: particles must be added before initialize()");
    for (std::size_t i = 0; i < positions.size(); ++i)
      {
        for (int d = 0; d < dim; ++d)
          {
            pos[d].push_back(positions[i][d]);
            vel[d].push_back(0.);
          }
        rho.push_back(densities[i]);
        m.push_back(float(mass));
        body_of.push_back(-1);
        wall_slot.push_back(-1);
      }
    n_fluid += positions.size();
  }

  template <int dim>
  unsigned int WeaklyCompressibleSPH<dim>::add_wall_body(DynamicBoundaryWall<dim>    wall,
                                                         const std::vector<double> &densities,
                                                         const double               mass)
  {
    if (wall.reference_positions().size() != densities.size())
      throw std::invalid_argument("add_wall_body: as many densities as wall particles are needed");
    if (initialized)
      throw std::logic_error("add_wall_body: bodies must be added before initialize()");
    if (prm.wall_boundary == WallBoundary::mdbc &&
        wall.ghost_nodes().size() != wall.reference_positions().size())
      throw std::invalid_argument("add_wall_body: mDBC needs a ghost node per wall particle of '" +
                                  wall.name() + "' (DynamicBoundaryWall::set_ghost_nodes)");
    const int b = int(bodies.size());
    for (std::size_t k = 0; k < densities.size(); ++k)
      {
        for (int d = 0; d < dim; ++d)
          {
            pos[d].push_back(0.);
            vel[d].push_back(0.);
          }
        rho.push_back(std::max(densities[k], prm.reference_density));
        m.push_back(float(mass));
        body_of.push_back(b);
        wall_slot.push_back(std::int32_t(k));
      }
    bodies.push_back(std::move(wall));
    return unsigned(b);
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::set_domain(const Point &lower, const Point &upper)
  {
    for (int d = 0; d < dim; ++d)
      {
        if (!(upper[d] > lower[d]))
          throw std::invalid_argument("set_domain: the upper corner must exceed the lower one");
        domain_lower[d] = lower[d];
        domain_upper[d] = upper[d];
      }
    has_domain = true;
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::initialize(const double t0)
  {
    if (n_fluid == 0)
      throw std::invalid_argument("WeaklyCompressibleSPH: no fluid particles");
    t = t0;
    place_walls(t);
    if (!has_domain)
      {
        // The bounding box of the particles, grown by a quarter of its size.
        for (int d = 0; d < dim; ++d)
          {
            const auto [lo, hi] = std::minmax_element(pos[d].begin(), pos[d].end());
            const double margin = 0.25 * (*hi - *lo) + 4. * h;
            domain_lower[d]     = *lo - margin;
            domain_upper[d]     = *hi + margin;
          }
        has_domain = true;
      }
    cells.reinit(domain_lower, domain_upper, 2. * h, prm.cells_per_support);
    dt_floor    = prm.min_time_step_fraction * prm.cfl * h / prm.speed_of_sound;
    initialized = true;
    initial_fluid_mass = total_fluid_mass();
    check_finite();
    check_initial_state();
    sort_particles();
    compute_rates();
    // The wrench at t0, with no weight in the eq. 15 average.
    const std::vector<RigidBodyState> states = body_states(t);
    for (std::size_t k = 0; k * chunk_size < rho.size(); ++k)
      wrench_chunk(k, states);
    record_wrenches(0.);
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::sort_particles()
  {
    std::array<const double *, dim> coords;
    for (int d = 0; d < dim; ++d)
      coords[d] = pos[d].data();
    const std::size_t outside = cells.build(coords, rho.size());
    if (outside > 0)
      throw SimulationStopped(t, std::to_string(outside) +
                                   " particle(s) left the domain box (particles excluded)");
    const auto       &order = cells.order();
    const std::size_t n     = order.size();
    size_arrays(1);
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
      copy_particle(order[i], i);
    swap_sorted_arrays();
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::copy_particle(const std::size_t from, const std::size_t to)
  {
    for (int d = 0; d < dim; ++d)
      {
        pos0[d][to] = pos[d][from];
        vel0[d][to] = vel[d][from];
      }
    rho0[to]       = rho[from];
    m0[to]         = m[from];
    body_of0[to]   = body_of[from];
    wall_slot0[to] = wall_slot[from];
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::swap_sorted_arrays()
  {
    for (int d = 0; d < dim; ++d)
      {
        pos[d].swap(pos0[d]);
        vel[d].swap(vel0[d]);
      }
    rho.swap(rho0);
    m.swap(m0);
    body_of.swap(body_of0);
    wall_slot.swap(wall_slot0);
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::size_arrays(const unsigned int team)
  {
    // The copies the pair loop gathers from have simd_width elements more than particles,
    // so that it copies whole SIMD widths.
    const std::size_t n = rho.size(), n_padded = n + simd_width;
    for (int d = 0; d < dim; ++d)
      {
        pos0[d].resize(n);
        vel0[d].resize(n);
        fpos[d].resize(n_padded);
        fvel[d].resize(n_padded);
        acc[d].resize(n);
        if (prm.particle_shifting != ParticleShifting::none)
          shift[d].resize(n);
        if (prm.wall_boundary == WallBoundary::mdbc)
          approach_normal[d].resize(n);
      }
    if (prm.wall_boundary == WallBoundary::mdbc)
      {
        approach_speed.resize(n);
        approaching.resize(n);
        approach_body.resize(n);
        fluid_index.resize(n);
        fluid_volume.resize(n);
        wall_index.resize(n);
        fluid_before.resize(n + 1);
        if (kind_counts.size() < team)
          kind_counts.resize(team);
      }
    rho0.resize(n);
    m0.resize(n);
    body_of0.resize(n);
    wall_slot0.resize(n);
    frho.resize(n_padded);
    finv_rho.resize(n_padded);
    fpress.resize(n_padded);
    fsound.resize(n_padded);
    ffluid.resize(n_padded);
    fmass.resize(n_padded);
    drho.resize(n);
    visc_rate.resize(n);
    if (totals.size() < team)
      {
        totals.resize(team);
        pair_buffers.resize(team);
      }
    wrench_partials.resize((n + chunk_size - 1) / chunk_size * bodies.size());
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::mirror(const std::array<std::vector<double>, dim> &x,
                                          const std::array<std::vector<double>, dim> &v,
                                          const std::vector<double>                  &r,
                                          const std::vector<float>                   &mass,
                                          const std::vector<std::int32_t>            &body)
  {
    // Tait (eq. 7), p = B (x^γ − 1) and c = c0 x^((γ−1)/2) with x = ρ/ρ0: for the usual γ = 7
    // by multiplications (p from x⁷, c = c0 x³), so that the loop vectorises; else by pow.
    const std::size_t n       = r.size();
    const double      rho_ref = prm.reference_density, b = eos.b, c0 = prm.speed_of_sound;
    // Loops without barriers between them; every array is reached through a local pointer,
    // so that the loops vectorise.
    const auto loops = [&](const auto tait) {
      for (int d = 0; d < dim; ++d)
        {
          const double *xd = x[d].data(), *vd = v[d].data(), lower = domain_lower[d];
          PairReal     *fx = fpos[d].data(), *fv = fvel[d].data();
#pragma omp for simd schedule(static) nowait
          for (std::size_t i = 0; i < n; ++i)
            {
              fx[i] = PairReal(xd[i] - lower);
              fv[i] = PairReal(vd[i]);
            }
        }
      const double       *ri = r.data();
      const float        *mi = mass.data();
      const std::int32_t *bi = body.data();
      PairReal *rho_f = frho.data(), *inv_rho_f = finv_rho.data(), *p_f = fpress.data(),
               *c_f = fsound.data(), *fluid_f = ffluid.data(), *mass_f = fmass.data();
#pragma omp for simd schedule(static) nowait
      for (std::size_t i = 0; i < n; ++i)
        {
          double x_gamma, x_sound;
          tait(ri[i] / rho_ref, x_gamma, x_sound);
          rho_f[i]     = PairReal(ri[i]);
          inv_rho_f[i] = PairReal(1. / ri[i]);
          p_f[i]       = PairReal(b * (x_gamma - 1.));
          c_f[i]       = PairReal(c0 * x_sound);
          fluid_f[i]   = bi[i] < 0 ? PairReal(1) : PairReal(0);
          mass_f[i]    = PairReal(mi[i]);
        }
    };
    if (prm.gamma == 7.)
      loops([](const double x_rho, double &x_gamma, double &x_sound) {
        x_sound = x_rho * x_rho * x_rho;
        x_gamma = x_sound * x_sound * x_rho;
      });
    else
      loops([gamma = prm.gamma](const double x_rho, double &x_gamma, double &x_sound) {
        x_gamma = std::pow(x_rho, gamma);
        x_sound = std::pow(x_rho, 0.5 * (gamma - 1.));
      });
#pragma omp barrier
  }

  template <int dim>
  inline void WeaklyCompressibleSPH<dim>::place_wall_particle(
    const std::size_t i, const std::vector<RigidBodyState> &states)
  {
    const RigidBodyState &s = states[body_of[i]];
    const Point           x = DynamicBoundaryWall<dim>::world_point(
      s, bodies[body_of[i]].reference_positions()[wall_slot[i]]);
    const Point v = DynamicBoundaryWall<dim>::world_velocity(s, x);
    for (int d = 0; d < dim; ++d)
      {
        pos[d][i] = x[d];
        vel[d][i] = v[d];
      }
  }

  namespace
  {
    bool same_state(const RigidBodyState &a, const RigidBodyState &b)
    {
      return a.position == b.position && a.rotation == b.rotation && a.velocity == b.velocity &&
             a.angular_velocity == b.angular_velocity;
    }
  } // namespace

  template <int dim>
  void WeaklyCompressibleSPH<dim>::place_walls(const double time)
  {
    const std::vector<RigidBodyState> states = body_states(time);
    placed_states                            = states;
    placed_accelerations                     = body_accelerations(time);
    const std::size_t n                      = rho.size();
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
      if (body_of[i] >= 0)
        place_wall_particle(i, states);
  }

  template <int dim>
  Eigen::Vector3d WeaklyCompressibleSPH<dim>::tank_acceleration_of(
    const std::vector<RigidBodyAcceleration> &accelerations)
  {
    // The fluid's frame for the hydrostatic part of the density diffusion: the tank.
    return accelerations.empty() ? Eigen::Vector3d::Zero() : accelerations[0].linear;
  }

  // ---- Modified dynamic boundary conditions (mDBC; English et al. 2022, §2.2) ----
  //
  // Each wall particle w has a ghost node g mirrored into the fluid across the boundary
  // interface (DynamicBoundaryWall::ghost_nodes). At g the density is interpolated from the
  // fluid particles j by the first-order kernel-corrected sum (Liu and Liu 2006): from
  // ρ_j ≈ ρ_g + (x_j − x_g)·∇ρ_g tested with V_j W_gj and V_j ∇_g W_gj,
  //   Σ_j V_j [W; ∇W] [1, (x_j − x_g)ᵀ] [ρ_g; ∇ρ_g] = Σ_j m_j [W; ∇W],
  // a (dim+1)² system of which ρ_g is the first unknown. The wall particle takes the pressure
  // at g continued into the wall by the momentum balance of the fluid at rest in its body's
  // frame, and the density of that pressure by the Tait equation:
  //   p_w = p(ρ_g) + ρ0 (g − a_b)·(x_w − x_g),        ρ_w = p⁻¹(p_w),
  // with a_b the acceleration of the wall's body at the segment's midpoint (the pressure
  // cloning of DualSPHysics 5.4's mDBC, with the body's rotation: a_b = a_o + α × r +
  // ω × (ω × r) is linear along the segment, so the midpoint rule integrates it exactly).
  // English et al. continue ρ_g with the fitted gradient ∇ρ_g instead; in the impacts
  // of a resonant sway that gradient is noise, and the walls let the fluid through
  // (benchmarks/sph/README.md, "mDBC through the impacts"). Where the fluid around g is sparse
  // (Σ_j V_j W_gj < 0.1) or the system is ill-conditioned, ρ_g is the Shepard value
  // Σ m_j W / Σ V_j W (not below ρ0 where sparse); a ghost that sees no fluid gives
  // ρ_g = ρ0. The body-force term still makes p_w slightly negative on a dry roof (about
  // −ρ0 g Δx on the first layer), as in DualSPHysics. The wall's velocity stays the body's
  // (no-slip through the viscosity, as DBC).
  namespace
  {
    /// |det| below this falls back to the Shepard value; the matrix is dimensionless (its
    /// entries scale as 1, h and 1/h in a pattern whose determinant is h-free). DualSPHysics'
    /// first-order limit is the same 1e-3.
    constexpr double mdbc_determinant_threshold = 1e-3;
    /// A kernel sum Σ V_j W_gj below this is a sparse support (DualSPHysics 5.4: 0.1).
    constexpr double mdbc_sparse_kernel_sum = 0.1;
  } // namespace

  template <int dim>
  void WeaklyCompressibleSPH<dim>::mdbc_wall_densities(
    const std::array<std::vector<double>, dim> &x, std::vector<double> &r,
    const std::vector<float> &mass, const std::vector<std::int32_t> &body,
    const std::vector<std::int32_t> &slot, const std::vector<RigidBodyState> &states,
    const std::vector<RigidBodyAcceleration> &accelerations)
  {
    if (prm.wall_boundary != WallBoundary::mdbc)
      return;
    kind_lists(body, mass, r);
    if (prm.kernel == KernelType::wendland)
      mdbc_wall_densities_with(WendlandKernel<dim>(h), x, r, mass, body, slot, states, accelerations);
    else
      mdbc_wall_densities_with(CubicSplineKernel<dim>(h), x, r, mass, body, slot, states,
                               accelerations);
  }

  template <int dim>
  std::vector<RigidBodyAcceleration> WeaklyCompressibleSPH<dim>::body_accelerations(
    const double time) const
  {
    std::vector<RigidBodyAcceleration> a;
    for (const auto &b : bodies)
      a.push_back(b.acceleration_at(time));
    return a;
  }

  // A stable partition by kind, in parallel: thread t of T counts the fluid of the t-th of T
  // contiguous index ranges, then places its range's particles after the fluid of the
  // ranges before it (as a serial pass would).
  template <int dim>
  void WeaklyCompressibleSPH<dim>::kind_lists(const std::vector<std::int32_t> &body,
                                              const std::vector<float>        &mass,
                                              const std::vector<double>       &r)
  {
    const std::size_t  n         = body.size();
    const unsigned int thread    = unsigned(omp_get_thread_num());
    const unsigned int n_threads = unsigned(omp_get_num_threads());
    const std::size_t  first = n * thread / n_threads, last = n * (thread + 1) / n_threads;
    std::size_t        count = 0;
    for (std::size_t i = first; i < last; ++i)
      count += body[i] < 0;
    kind_counts[thread] = count;
#pragma omp barrier
    std::size_t fluid = 0;
    for (unsigned int p = 0; p < thread; ++p)
      fluid += kind_counts[p];
    for (std::size_t i = first; i < last; ++i)
      {
        fluid_before[i] = std::uint32_t(fluid);
        if (body[i] < 0)
          {
            fluid_volume[fluid]  = double(mass[i]) / r[i];
            fluid_index[fluid++] = std::uint32_t(i);
          }
        else
          wall_index[i - fluid_before[i]] = std::uint32_t(i);
      }
    if (thread + 1 == n_threads)
      fluid_before[n] = std::uint32_t(fluid);
#pragma omp barrier
  }

  // Every wall particle's sums run over its ghost's neighbour block in cell order, on any
  // thread: the result does not depend on the thread count. Only wall densities are written
  // and only fluid ones read, so the threads share nothing; the barrier at the end lets the
  // mirrors read them.
  template <int dim>
  template <class Kernel>
  void WeaklyCompressibleSPH<dim>::mdbc_wall_densities_with(
    const Kernel &kernel, const std::array<std::vector<double>, dim> &x, std::vector<double> &r,
    const std::vector<float> &mass, const std::vector<std::int32_t> &body,
    const std::vector<std::int32_t> &slot, const std::vector<RigidBodyState> &states,
    const std::vector<RigidBodyAcceleration> &accelerations)
  {
    using Matrix = Eigen::Matrix<double, dim + 1, dim + 1>;
    using Vector = Eigen::Matrix<double, dim + 1, 1>;
    const std::size_t n        = r.size();
    const double      support2 = 4. * h * h, inv_h = 1. / h, rho_ref = prm.reference_density;
    // First ρ_g into r[i], then p_w and ρ_w in a second loop: the second's pow calls kept out
    // of the first's loop over the candidates, whose registers they would spill (3× slower
    // in 3-D). Both loops are static over the same range: each thread finds its own ρ_g.
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i)
      {
        if (body[i] < 0)
          continue;
        const Point g = DynamicBoundaryWall<dim>::world_point(
          states[body[i]], bodies[body[i]].ghost_nodes()[slot[i]]);
        Matrix a = Matrix::Zero();
        Vector b = Vector::Zero();
        cells.for_each_neighbour_range(
          cells.cell_containing(g.data()), [&](const std::uint32_t first, const std::uint32_t last) {
            for (std::uint32_t f = fluid_before[first]; f < fluid_before[last]; ++f)
              {
                const std::uint32_t j = fluid_index[f];
                Point d; // x_j − x_g
                for (int k = 0; k < dim; ++k)
                  d[k] = x[k][j] - g[k];
                const double r2 = d.squaredNorm();
                if (!(r2 < support2))
                  continue;
                const double q = std::sqrt(r2) * inv_h;
                // Test functions W and ∇_g W = F(q) (x_g − x_j).
                Vector test, row;
                test[0] = kernel.value(q);
                test.template tail<dim>() = -kernel.gradient_factor(q) * d;
                row[0]                    = 1.;
                row.template tail<dim>()  = d;
                a.noalias() += fluid_volume[f] * test * row.transpose();
                b += double(mass[j]) * test;
              }
          });
        const double kernel_sum = a(0, 0);
        double       rho_g      = rho_ref;
        if (kernel_sum > 0 && kernel_sum < mdbc_sparse_kernel_sum)
          rho_g = std::max(rho_ref, b[0] / kernel_sum);
        else if (kernel_sum > 0 && std::abs(a.determinant()) >= mdbc_determinant_threshold)
          rho_g = (a.inverse() * b)[0];
        else if (kernel_sum > 0)
          rho_g = b[0] / kernel_sum;
        r[i] = rho_g;
      }
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        if (body[i] < 0)
          continue;
        const Point g = DynamicBoundaryWall<dim>::world_point(
          states[body[i]], bodies[body[i]].ghost_nodes()[slot[i]]);
        Point x_w;
        for (int k = 0; k < dim; ++k)
          x_w[k] = x[k][i];
        const Point body_force = from_3d<dim>(Eigen::Vector3d(
          prm.gravity - accelerations[body[i]].at(states[body[i]], to_3d<dim>(0.5 * (x_w + g)))));
        double p_w = eos.pressure(r[i]);
        for (int k = 0; k < dim; ++k)
          p_w += rho_ref * body_force[k] * (x[k][i] - g[k]);
        r[i] = eos.density(std::max(p_w, -0.999 * eos.b));
      }
  }

  // Penetration control of the mDBC walls (in the manner of DualSPHysics 5.4's for its mDBC,
  // where a fluid particle's approach to the first wall layer is reflected): a fluid particle
  // i within 1.25 Δx of a wall particle w of the first layer (|n_w| < 1.75 Δx, n_w = x_g − x_w
  // its ghost offset, normal n̂ = n_w/|n_w|), nearer to it along n̂ than 0.75 |n_w| (the fluid
  // rests at |n_w| = Δx), and moving towards it, (u_i − v_w)·n̂ < 0, leaves the corrector with
  // at least the reflected normal velocity v_w·n̂ − (u_i − v_w)·n̂, averaged over those walls,
  // along their mean normal. The pressure alone cannot stop such a particle within a step in
  // a roof impact: without this the resonant sway loses particles through the roof. The
  // velocity change m_i Δu_i is an impulse of the wall on the particle: its reaction,
  // −m_i Δu_i / Δt, joins the step's wrench of the body of the nearest of those walls, so
  // that the fluid and the bodies exchange momentum exactly. The 1.75 Δx takes the first
  // layer's ghost offsets, Δx on faces and up to √3 Δx at corners. The search covers only the
  // cells within 1.5 Δx of the particle (its motion since the sort is far below the margin),
  // a few cells instead of the 3^dim block.
  template <int dim>
  void WeaklyCompressibleSPH<dim>::approach_limits(const std::vector<RigidBodyState> &states)
  {
    const std::size_t n  = rho.size();
    const double      dx = prm.particle_spacing;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        approaching[i] = 0;
        if (body_of[i] >= 0)
          continue;
        Point xi, ui;
        for (int k = 0; k < dim; ++k)
          {
            xi[k] = pos[k][i];
            ui[k] = vel[k][i];
          }
        Point         normal_sum = Point::Zero();
        double        speed_sum  = 0, nearest2 = 0;
        unsigned int  count      = 0;
        std::int32_t  body       = -1;
        cells.for_each_range_near(
          xi.data(), 1.5 * dx, [&](const std::uint32_t first, const std::uint32_t last) {
            for (std::uint32_t w = first - fluid_before[first]; w < last - fluid_before[last]; ++w)
              {
                const std::uint32_t j = wall_index[w];
                Point xj, vj;
                for (int k = 0; k < dim; ++k)
                  {
                    xj[k] = pos[k][j];
                    vj[k] = vel[k][j];
                  }
                const Point d = xi - xj;
                if (!(d.squaredNorm() < 1.5625 * dx * dx))
                  continue;
                const Point nj = DynamicBoundaryWall<dim>::world_point(
                                   states[body_of[j]], bodies[body_of[j]].ghost_nodes()[wall_slot[j]]) -
                                 xj;
                const double ln = nj.norm();
                if (!(ln > 0 && ln < 1.75 * dx))
                  continue;
                const Point  n_hat = nj / ln;
                const double un    = (ui - vj).dot(n_hat);
                if (!(n_hat.dot(d) < 0.75 * ln && un < 0))
                  continue;
                normal_sum += n_hat;
                speed_sum += vj.dot(n_hat) - un;
                ++count;
                if (body < 0 || d.squaredNorm() < nearest2)
                  {
                    body     = body_of[j];
                    nearest2 = d.squaredNorm();
                  }
              }
          });
        const double norm = normal_sum.norm();
        if (count > 0 && norm > 0)
          {
            approaching[i] = 1;
            for (int k = 0; k < dim; ++k)
              approach_normal[k][i] = normal_sum[k] / norm;
            approach_speed[i] = speed_sum / count;
            approach_body[i]  = body;
          }
      }
  }
  // ---- end of mDBC ----

  template <int dim>
  unsigned int WeaklyCompressibleSPH<dim>::team_size() const
  {
    return rho.size() >= parallel_threshold ? unsigned(std::max(omp_get_max_threads(), 1)) : 1u;
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::reset_totals(const unsigned int team)
  {
    for (unsigned int p = 0; p < team; ++p)
      {
        totals[p]            = ThreadTotals();
        totals[p].speed2_max = max_speed * max_speed;
      }
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::collect_rates(const unsigned int team)
  {
    interactions = 0;
    a_max2 = c_max = visc_max = 0;
    for (unsigned int p = 0; p < team; ++p)
      {
        interactions += totals[p].interactions;
        a_max2   = std::max(a_max2, totals[p].a_max2);
        c_max    = std::max(c_max, totals[p].c_max);
        visc_max = std::max(visc_max, totals[p].visc_max);
      }
  }

  template <int dim>
  double WeaklyCompressibleSPH<dim>::kernel_value(const double r) const
  {
    const float q = float(r / h);
    return prm.kernel == KernelType::wendland ? WendlandKernel<dim>(h).value(q)
                                              : CubicSplineKernel<dim>(h).value(q);
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::compute_rates()
  {
    const unsigned int team = team_size();
    size_arrays(team);
    reset_totals(team);
#pragma omp parallel num_threads(team)
    {
      mdbc_wall_densities(pos, rho, m, body_of, wall_slot, placed_states, placed_accelerations);
      mirror(pos, vel, rho, m, body_of);
      pair_loop(tank_acceleration_of(placed_accelerations), false);
    }
    collect_rates(team);
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::pair_loop(const Eigen::Vector3d &tank_acc,
                                             const bool             end_with_barrier)
  {
    if (prm.kernel == KernelType::wendland)
      pair_loop_with(WendlandKernel<dim>(h), tank_acc);
    else
      pair_loop_with(CubicSplineKernel<dim>(h), tank_acc);
    if (end_with_barrier)
      {
#pragma omp barrier
      }
  }

  // The rates of particle i gathered over its neighbours j (no pair is shared between
  // threads, so no atomics). Fluid i: continuity (eq. 5) with δ-SPH diffusion from fluid j,
  // momentum (eq. 6) with Monaghan's artificial viscosity from all j. Wall i (DBC): continuity
  // and the momentum sum from fluid j only; m_i a_i is then the force of the fluid on that
  // wall particle, exactly opposite to the wall's force on the fluid (eq. 12). Run by every
  // thread of the enclosing parallel region (the occupied cells on a guided schedule, so that
  // each thread works mostly on one contiguous block of cells; no barrier at the end); each thread's interaction count and the maxima of the stable time step go to its
  // ThreadTotals.
  template <int dim>
  template <class Kernel>
  void WeaklyCompressibleSPH<dim>::pair_loop_with(const Kernel &kernel,
                                                  const Eigen::Vector3d &tank_acc)
  {
    using Real                 = PairReal;
    const Real       support2 = Real(4. * h * h);
    const Real       self_r2  = Real(1e-12 * h * h);
    const Real       eta2     = Real(0.01 * h * h);
    const Real       inv_h    = Real(1. / h);
    const Real c0 = Real(prm.speed_of_sound);
    // Diffusion term −2δh c (m_j/ρ_j) ψ_ij (r_ij·∇W)/(r² + η²), ψ_ij = ρ_j − ρ_i (Molteni and
    // Colagrossi 2009, c = c̄_ij) or ψ_ij = ρ_j − ρ_i − ρ^H_ji (Fourtakas et al. 2019, eq. 12–13,
    // c = c0), with the hydrostatic difference linearised, ρ^H_ji = −ρ0 g'·r_ij / c0² (its error
    // is O((ρ0 g' 2h / B)²)). Fluid at rest in an accelerating tank is hydrostatic under the
    // apparent gravity g' = g − a_tank (the tank's rotation rates are neglected here).
    const Real diffusion = prm.density_diffusion == DensityDiffusion::none ?
                              Real(0) :
                              Real(-2. * prm.delta * h);
    const bool mean_sound        = prm.density_diffusion == DensityDiffusion::molteni;
    const Real sound_constant    = mean_sound ? Real(0) : c0;
    const Real sound_mean_weight = mean_sound ? Real(0.5) : Real(0);
    const Real minus_alpha_h     = Real(-prm.alpha * h);
    std::array<Real, 3> hydro{Real(0), Real(0), Real(0)}, gravity{Real(0), Real(0), Real(0)};
    for (int d = 0; d < dim; ++d)
      gravity[d] = Real(from_3d<dim>(prm.gravity)[d]);
    if (prm.density_diffusion == DensityDiffusion::fourtakas)
      {
        const Point g = from_3d<dim>(Eigen::Vector3d(prm.gravity - tank_acc));
        for (int d = 0; d < dim; ++d)
          hydro[d] =
            Real(-prm.reference_density * g[d] / (prm.speed_of_sound * prm.speed_of_sound));
      }

    // Per cell: the candidates of its neighbour block that can interact with the cell's
    // particles are copied into a dense buffer padded to a multiple of the SIMD width
    // (padding far away, so it never interacts), then every particle of the cell runs one
    // branch-free loop over the whole buffer. A candidate is kept if it lies within 2h of the
    // bounding box of the cell's particles, and, in a cell of wall particles only, if it is
    // fluid (walls interact with fluid only; a wall cell has no fluid particle in most of its
    // block). In 3-D a particle's support, the sphere of radius 2h, fills only 4π/3 (2h)³ /
    // (6h)³ = 16 % of the 3 × 3 × 3 block of 2h cells (35 % of the 3 × 3 block in 2-D); the
    // box test keeps (8 + 48 + 24π + 32π/3) h³ / 216 h³ = 76 % of a full block, and with the
    // wall cells' fluid-only buffers the tank's pair loop evaluates 2.5 times fewer
    // candidates per particle. (Splitting a cell's particles into the octants of their box,
    // each with its own buffer, halves the candidates again, but its eight filter passes cost
    // as much as that saves: benchmarks/sph/README.md.) The candidates keep their block
    // order, so each particle's sums run in an order that does not depend on the thread count.
    constexpr std::size_t width = simd_width;
    constexpr Real        far   = Real(1e6);
    // Rows of the neighbour block: (2k+1)^(dim−1), k ≤ 2 cells per support.
    constexpr std::size_t max_ranges = dim == 2 ? 5 : 25;
    // The arrays of a buffer: positions and velocities (0..dim−1, 3..3+dim−1), then ρ, p, c,
    // m, the fluid flag and 1/ρ (6..11); `used` lists those of this dimension.
    constexpr std::array<int, 2 * dim + 6> used = [] {
      std::array<int, 2 * dim + 6> a{};
      for (int d = 0; d < dim; ++d)
        {
          a[d]       = d;
          a[dim + d] = 3 + d;
        }
      for (int k = 0; k < 6; ++k)
        a[2 * dim + k] = 6 + k;
      return a;
    }();
    // The padding of each array: far away, at rest, ρ = 1, nothing else.
    constexpr std::array<Real, 12> pad{far, far, far, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    std::array<const Real *, 12> source{};
    for (int d = 0; d < dim; ++d)
      {
        source[d]     = fpos[d].data();
        source[3 + d] = fvel[d].data();
      }
    source[6]  = frho.data();
    source[7]  = fpress.data();
    source[8]  = fsound.data();
    source[9]  = fmass.data();
    source[10] = ffluid.data();
    source[11] = finv_rho.data();
    // (2h)² and a little, for the box test (filter_candidates).
    const Real         filter2 = support2 * Real(1.0001);
    std::uint64_t      count   = 0;
    double             a_max2 = 0, c_max = 0, visc_max = 0;
    const unsigned int thread = unsigned(omp_get_thread_num());
    {
      auto                  &buffer = pair_buffers[thread];
      std::array<Real *, 12> D{};
#pragma omp for schedule(guided, 4) nowait
      for (std::size_t k = 0; k < cells.n_occupied_cells(); ++k)
        {
          const std::uint32_t cell  = cells.occupied_cell(k);
          const std::uint32_t first = cells.cell_begin(cell), last = cells.cell_end(cell);
          // The block's contiguous index ranges.
          std::array<std::pair<std::uint32_t, std::uint32_t>, max_ranges> ranges;
          std::size_t n_ranges = 0, len = 0;
          cells.for_each_neighbour_range(cell, [&](const std::uint32_t b, const std::uint32_t e) {
            ranges[n_ranges++] = {b, e};
            len += e - b;
          });
          for (const int a : used)
            {
              if (buffer[a].size() < len + width)
                buffer[a].resize(len + width);
              D[a] = buffer[a].data();
            }
          // The bounding box of the cell's particles, and whether any is fluid.
          std::array<Real, dim> lo, hi;
          lo.fill(std::numeric_limits<Real>::max());
          hi.fill(std::numeric_limits<Real>::lowest());
          bool cell_fluid = false;
          for (std::uint32_t i = first; i < last; ++i)
            {
              for (int d = 0; d < dim; ++d)
                {
                  lo[d] = std::min(lo[d], fpos[d][i]);
                  hi[d] = std::max(hi[d], fpos[d][i]);
                }
              cell_fluid = cell_fluid || ffluid[i] > Real(0);
            }
          std::size_t kept = 0;
          for (std::size_t r = 0; r < n_ranges; ++r)
            kept = filter_candidates<dim>(source, ranges[r].first, ranges[r].second, D, kept,
                                          used, lo.data(), hi.data(), filter2, !cell_fluid);
          // A dry wall cell has an empty buffer: its particles' sums are zero.
          const std::size_t padded = (kept + width - 1) / width * width;
          for (const int a : used)
            std::fill(D[a] + kept, D[a] + padded, pad[a]);
          const Real *X0 = D[0], *X1 = D[1], *X2 = D[dim - 1], *V0 = D[3], *V1 = D[4],
                     *V2 = D[3 + dim - 1], *R = D[6], *P = D[7], *C = D[8], *M = D[9],
                     *FL = D[10], *IR = D[11];

          // The neighbour count of the cell's particles, per lane.
          alignas(64) Real an[width] = {};
          for (std::uint32_t i = first; i < last; ++i)
            {
              const Real xi0 = fpos[0][i], xi1 = fpos[1][i], xi2 = fpos[dim - 1][i];
              const Real vi0 = fvel[0][i], vi1 = fvel[1][i], vi2 = fvel[dim - 1][i];
              const Real ri = frho[i], pi = fpress[i], ci = fsound[i], fi = ffluid[i];
              const Real inv_ri      = Real(1) / ri;
              const Real diffusion_i = fi * diffusion;
              // One accumulator per SIMD lane for each sum (a0..a2 the acceleration, ad the
              // density rate, av the viscous rate), reduced across the lanes once per particle.
              alignas(64) Real a0[width] = {}, a1[width] = {}, a2[width] = {}, ad[width] = {},
                                av[width] = {};
              for (std::size_t block = 0; block < padded; block += width)
                {
                  // No branches and no short-circuit logic: masks are 0/1 floats.
#pragma omp simd aligned(a0, a1, a2, ad, av, an : 64)
                  for (std::size_t l = 0; l < width; ++l)
                    {
                      const std::size_t j  = block + l;
                      const Real       d0 = xi0 - X0[j], d1 = xi1 - X1[j];
                      const Real       d2 = dim == 3 ? xi2 - X2[j] : Real(0);
                      const Real       r2 = d0 * d0 + d1 * d1 + d2 * d2;
                      const Real       fj = FL[j];
                      // 1 inside the support (not self), times 0 for wall–wall pairs.
                      const Real in =
                        Real(r2 < support2) * Real(r2 > self_r2) * std::max(fi, fj);
                      const Real fac = kernel.gradient_factor(std::sqrt(r2) * inv_h) * in;
                      const Real e0 = vi0 - V0[j], e1 = vi1 - V1[j];
                      const Real e2  = dim == 3 ? vi2 - V2[j] : Real(0);
                      const Real dot = e0 * d0 + e1 * d1 + e2 * d2;
                      const Real rj = R[j], mj = M[j], inv_rj = IR[j];
                      // q = 1/((r² + η²)(ρi + ρj)): 1/(r² + η²) = q (ρi + ρj), and the
                      // viscous factor c̄ / ((r² + η²) ρ̄) = (ci + cj) q.
                      const Real rho_sum = ri + rj;
                      const Real q       = Real(1) / ((r2 + eta2) * rho_sum);
                      const Real inv_r2  = q * rho_sum;
                      const Real c_sum   = ci + C[j];
                      // Monaghan's Π_ij = −α c̄ h (v·r)/((r² + η²) ρ̄), acting only while the
                      // particles approach (v·r < 0).
                      const Real visc = minus_alpha_h * c_sum * std::min(dot, Real(0)) * q;
                      const Real mass_fac = mj * fac;
                      const Real g = -mass_fac * ((pi + P[j]) * inv_ri * inv_rj + visc);
                      a0[l] += g * d0;
                      a1[l] += g * d1;
                      if constexpr (dim == 3)
                        a2[l] += g * d2;
                      Real hydro_dot = hydro[0] * d0 + hydro[1] * d1;
                      if constexpr (dim == 3)
                        hydro_dot += hydro[2] * d2;
                      const Real psi = rj - ri - hydro_dot;
                      // c = c̄ (Molteni) or c0 (Fourtakas).
                      const Real c = sound_constant + sound_mean_weight * c_sum;
                      ad[l] += mass_fac * (dot + diffusion_i * fj * c * inv_rj * psi * r2 * inv_r2);
                      av[l] = std::max(av[l], in * dot * inv_r2);
                      an[l] += in;
                    }
                }
              // Gravity on fluid particles only (fi = 1 fluid, 0 wall).
              acc[0][i] = sum_lanes(a0) + fi * gravity[0];
              acc[1][i] = sum_lanes(a1) + fi * gravity[1];
              if constexpr (dim == 3)
                acc[2][i] = sum_lanes(a2) + fi * gravity[2];
              drho[i]      = sum_lanes(ad);
              visc_rate[i] = max_lanes(av);
              // The maxima of the stable time step (fluid accelerations only).
              if (fi > Real(0))
                {
                  double a2 = 0;
                  for (int d = 0; d < dim; ++d)
                    a2 += double(acc[d][i]) * acc[d][i];
                  a_max2 = std::max(a_max2, a2);
                }
              c_max    = std::max(c_max, double(fsound[i]));
              visc_max = std::max(visc_max, double(visc_rate[i]));
            }
          count += std::uint64_t(sum_lanes(an) + Real(0.5));
        }
    }
    ThreadTotals &mine = totals[thread];
    mine.interactions  = count;
    mine.a_max2        = a_max2;
    mine.c_max         = c_max;
    mine.visc_max      = visc_max;
  }

  // Fickian particle shifting (Lind et al. 2012, J. Comput. Phys. 231, 1499), with the
  // diffusion coefficient of Skillen et al. (2013, Comput. Methods Appl. Mech. Engrg. 265):
  // δr_i = −A h |v_i| dt ∇C_i, ∇C_i = Σ_j (m_j/ρ_j) ∇_i W_ij over fluid and wall neighbours,
  // from the mid-step mirrors, applied in the corrector (as DualSPHysics does). Free surface
  // (Mokos et al. 2017, DualSPHysics's ShiftTFS): with ∇·r_i = −Σ_j (m_j/ρ_j) r_ij·∇_i W_ij
  // (= dim inside the fluid, about half of it at the surface), a particle below the threshold
  // τ is not shifted and one between τ and dim by the fraction (∇·r − τ)/(dim − τ), so the
  // surface is not pushed outwards where its kernel is truncated. |δr| is capped at 0.1 Δx
  // (DualSPHysics's recommended limit). The values at the shifted position are not corrected
  // by a Taylor expansion (as in DualSPHysics). Each particle's sums run over its neighbour
  // block in one order on any thread: the result does not depend on the thread count.
  template <int dim>
  void WeaklyCompressibleSPH<dim>::shifting_displacements(const double dt)
  {
    const double support2 = 4. * h * h, self_r2 = 1e-12 * h * h;
    const double threshold = prm.template shifting_threshold<dim>();
    const double ramp      = double(dim) - threshold;
    const double max_shift = 0.1 * prm.particle_spacing;
    const double factor    = -prm.shifting_coefficient * h * dt;
    const auto   gradient_factor = [&](const double q) {
      return prm.kernel == KernelType::wendland ? WendlandKernel<dim>(h).gradient_factor(q) :
                                                  CubicSplineKernel<dim>(h).gradient_factor(q);
    };
#pragma omp for schedule(guided, 4)
    for (std::size_t k = 0; k < cells.n_occupied_cells(); ++k)
      {
        const std::uint32_t cell = cells.occupied_cell(k);
        for (std::uint32_t i = cells.cell_begin(cell); i < cells.cell_end(cell); ++i)
          {
            for (int d = 0; d < dim; ++d)
              shift[d][i] = 0.;
            if (ffluid[i] == PairReal(0))
              continue;
            std::array<double, dim> grad_c{};
            double                  div_r = 0;
            cells.for_each_neighbour_range(cell, [&](const std::uint32_t b, const std::uint32_t e) {
              for (std::uint32_t j = b; j < e; ++j)
                {
                  std::array<double, dim> r;
                  double                  r2 = 0;
                  for (int d = 0; d < dim; ++d)
                    {
                      r[d] = double(fpos[d][i]) - double(fpos[d][j]);
                      r2 += r[d] * r[d];
                    }
                  if (!(r2 < support2 && r2 > self_r2))
                    continue;
                  const double f = double(fmass[j]) * double(finv_rho[j]) *
                                   gradient_factor(std::sqrt(r2) / h);
                  for (int d = 0; d < dim; ++d)
                    grad_c[d] += f * r[d];
                  div_r -= f * r2;
                }
            });
            const double surface = std::clamp((div_r - threshold) / ramp, 0., 1.);
            double       speed2  = 0;
            for (int d = 0; d < dim; ++d)
              speed2 += double(fvel[d][i]) * double(fvel[d][i]);
            const double scale = factor * std::sqrt(speed2) * surface;
            double       norm2 = 0;
            for (int d = 0; d < dim; ++d)
              {
                shift[d][i] = scale * grad_c[d];
                norm2 += shift[d][i] * shift[d][i];
              }
            if (norm2 > max_shift * max_shift)
              for (int d = 0; d < dim; ++d)
                shift[d][i] *= max_shift / std::sqrt(norm2);
          }
      }
  }

  template <int dim>
  double WeaklyCompressibleSPH<dim>::stable_time_step() const
  {
    const double dt_force = a_max2 > 0 ? std::sqrt(h / std::sqrt(a_max2)) : 1e30;
    const double dt_cv    = h / (c_max + h * visc_max);
    return prm.cfl * std::min(dt_force, dt_cv);
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::wrench_chunk(const std::size_t                  k,
                                                const std::vector<RigidBodyState> &states)
  {
    const double      breadth = dim == 2 ? prm.breadth : 1.;
    Wrench           *w       = wrench_partials.data() + k * bodies.size();
    const std::size_t last    = std::min(rho.size(), (k + 1) * chunk_size);
    for (std::size_t b = 0; b < bodies.size(); ++b)
      w[b] = Wrench();
    for (std::size_t i = k * chunk_size; i < last; ++i)
      if (body_of[i] >= 0)
        {
          Point f, x;
          for (int d = 0; d < dim; ++d)
            {
              f[d] = double(m[i]) * acc[d][i] * breadth;
              x[d] = pos[d][i];
            }
          const Eigen::Vector3d f3 = to_3d<dim>(f);
          w[body_of[i]].force += f3;
          w[body_of[i]].moment += (to_3d<dim>(x) - states[body_of[i]].position).cross(f3);
        }
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::add_penetration_reaction(const std::size_t k, const std::size_t i,
                                                            const double dvn, const double dt,
                                                            const std::vector<RigidBodyState> &states)
  {
    const double breadth = dim == 2 ? prm.breadth : 1.;
    Point        f, x;
    for (int d = 0; d < dim; ++d)
      {
        f[d] = -double(m[i]) * breadth * dvn / dt * approach_normal[d][i];
        x[d] = pos[d][i];
      }
    const Eigen::Vector3d f3 = to_3d<dim>(f);
    Wrench               &w  = wrench_partials[k * bodies.size() + approach_body[i]];
    w.force += f3;
    w.moment += (to_3d<dim>(x) - states[approach_body[i]].position).cross(f3);
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::record_wrenches(const double dt)
  {
    const std::size_t   n_chunks = (rho.size() + chunk_size - 1) / chunk_size;
    std::vector<Wrench> w(bodies.size());
    for (std::size_t k = 0; k < n_chunks; ++k)
      for (std::size_t b = 0; b < bodies.size(); ++b)
        {
          w[b].force += wrench_partials[k * bodies.size() + b].force;
          w[b].moment += wrench_partials[k * bodies.size() + b].moment;
        }
    for (std::size_t b = 0; b < bodies.size(); ++b)
      bodies[b].record_wrench(w[b], dt);
  }

  // One step in one parallel region with eight barriers (twelve with mDBC), when no guard
  // fires (else the step ends with the serial exclusion, the sort and the evaluation):
  //   predictor, walls at t + dt/2 (mDBC walls keep their densities) (static)      | barrier
  //   mirrors                                                        (static)      | barrier
  //   rates at t + dt/2                                              (guided)      | barrier
  //   mDBC only: penetration control                                 (static)      | barrier
  //   per chunk: wrench, corrector, walls at t + dt, guards, binning (own range)   | barrier
  //   prefix sums of the cell counts, occupied cells                               | 2 barriers
  //   sorted copies                                                  (own range)   | barrier
  //   mDBC only: fluid and wall index lists                          (own range)   | 2 barriers
  //   mDBC only: wall densities from the ghost nodes                 (static)      | barrier
  //   mirrors                                                        (static)      | barrier
  //   rates at t + dt                                                (guided)      | end
  // Every result is that of the serial code: the sort is stable, each particle's sums run in
  // the same order on any thread, the maxima are exact, and the wrench is summed per chunk.
  template <int dim>
  double WeaklyCompressibleSPH<dim>::step(const double max_dt)
  {
    if (!initialized)
      throw std::logic_error("WeaklyCompressibleSPH::step: call initialize() first");
    const double dt_stable = stable_time_step();
    if (!(dt_stable >= dt_floor))
      throw SimulationStopped(t, "time step collapsed to " + std::to_string(dt_stable) +
                                   " s (below " + std::to_string(dt_floor) + " s)");
    const double      dt           = std::min(dt_stable, max_dt);
    const double      rho_wall_min = prm.reference_density;
    const std::size_t n            = rho.size();
    const double      t_half = t + 0.5 * dt, t_end = t + dt;
    const std::vector<RigidBodyState> half = body_states(t_half), end = body_states(t_end);
    // A body whose state is that of its particles' latest placement (a fixed tank) is not
    // placed again: the same state gives the same positions and velocities.
    std::vector<char> moved_half(bodies.size()), moved_end(bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b)
      {
        moved_half[b] = !same_state(half[b], placed_states[b]);
        moved_end[b]  = !same_state(end[b], half[b]);
      }
    placed_states = end;
    const std::vector<RigidBodyAcceleration> body_acc_half = body_accelerations(t_half),
                                             body_acc_end  = body_accelerations(t_end);
    placed_accelerations                                   = body_acc_end;
    const Eigen::Vector3d acc_half = tank_acceleration_of(body_acc_half),
                          acc_end  = tank_acceleration_of(body_acc_end);
    const unsigned int    max_team = team_size();
    const unsigned int team = adaptive_threads && max_team > 1 ? tuner.next(max_team) : max_team;
    const auto         start = std::chrono::steady_clock::now();
    size_arrays(team);
    reset_totals(team);
    cells.prepare(n, team);
    bool sorted = false;

#pragma omp parallel num_threads(team)
    {
      const unsigned int thread    = unsigned(omp_get_thread_num());
      const unsigned int n_threads = unsigned(omp_get_num_threads());

      // Predictor: half a step with the rates at t; the state at t kept for the corrector.
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        {
          for (int d = 0; d < dim; ++d)
            {
              pos0[d][i] = pos[d][i];
              vel0[d][i] = vel[d][i];
            }
          rho0[i]        = rho[i];
          const double r = rho0[i] + 0.5 * dt * drho[i];
          if (body_of[i] < 0)
            {
              rho[i] = r;
              for (int d = 0; d < dim; ++d)
                {
                  pos[d][i] = pos0[d][i] + 0.5 * dt * vel0[d][i];
                  vel[d][i] = vel0[d][i] + 0.5 * dt * acc[d][i];
                }
            }
          else
            {
              // mDBC walls keep through the half step the pressure their ghosts gave at t: the
              // correction is made once per step, for the predictor's rates, as DualSPHysics
              // does unless told otherwise (its MdbcCorrector, off by default); it costs two
              // thirds of the pair loop in 2-D (benchmarks/sph/README.md, "mDBC once per step"
              // and "mDBC: fluid and wall lists").
              rho[i] = prm.wall_boundary == WallBoundary::mdbc ? rho0[i] : std::max(r, rho_wall_min);
              if (moved_half[body_of[i]])
                place_wall_particle(i, half);
            }
        }
      mirror(pos, vel, rho, m, body_of);
      pair_loop(acc_half, true);
      if (prm.wall_boundary == WallBoundary::mdbc)
        approach_limits(half);
      if (prm.particle_shifting != ParticleShifting::none)
        shifting_displacements(dt);

      // Corrector with the rates at t + dt/2 (Monaghan 2005; density as in DualSPHysics), and
      // the largest fluid speed of the step for the run's Mach number; then the guards and
      // the cells of the new positions, over this thread's own range of chunks.
      const auto [first, last] = CellLinkedList<dim>::thread_range(n, chunk_size, thread, n_threads);
      double      speed2_max = totals[thread].speed2_max;
      std::size_t flagged = 0, not_finite = 0, outside = 0;
      for (std::size_t k = first / chunk_size; k * chunk_size < last; ++k)
        {
          wrench_chunk(k, half);
          const std::size_t chunk_end = std::min(last, (k + 1) * chunk_size);
          for (std::size_t i = k * chunk_size; i < chunk_end; ++i)
            {
              const double eps = -drho[i] / rho[i] * dt;
              const double r   = rho0[i] * (2. - eps) / (2. + eps);
              if (body_of[i] < 0)
                {
                  rho[i]    = r;
                  double v2 = 0;
                  for (int d = 0; d < dim; ++d)
                    vel[d][i] = vel0[d][i] + dt * acc[d][i];
                  if (prm.wall_boundary == WallBoundary::mdbc && approaching[i])
                    {
                      double vn = 0;
                      for (int d = 0; d < dim; ++d)
                        vn += vel[d][i] * approach_normal[d][i];
                      if (vn < approach_speed[i])
                        {
                          const double dvn = approach_speed[i] - vn;
                          for (int d = 0; d < dim; ++d)
                            vel[d][i] += dvn * approach_normal[d][i];
                          add_penetration_reaction(k, i, dvn, dt, half);
                        }
                    }
                  for (int d = 0; d < dim; ++d)
                    {
                      pos[d][i] = pos0[d][i] + 0.5 * dt * (vel[d][i] + vel0[d][i]);
                      v2 += vel[d][i] * vel[d][i];
                    }
                  if (prm.particle_shifting != ParticleShifting::none)
                    for (int d = 0; d < dim; ++d)
                      pos[d][i] += shift[d][i];
                  speed2_max = std::max(speed2_max, v2);
                }
              else
                {
                  rho[i] = std::max(r, rho_wall_min);
                  if (moved_end[body_of[i]])
                    place_wall_particle(i, end);
                }
              flagged += guard_violation(i, end) != guard_kept;
              bool finite = std::isfinite(rho[i]);
              std::array<double, dim> x;
              for (int d = 0; d < dim; ++d)
                {
                  finite = finite && std::isfinite(pos[d][i]) && std::isfinite(vel[d][i]);
                  x[d]   = pos[d][i];
                }
              not_finite += !finite;
              outside += !cells.bin(thread, i, x);
            }
        }
      totals[thread].speed2_max = speed2_max;
      totals[thread].flagged    = flagged;
      totals[thread].not_finite = not_finite;
      totals[thread].outside    = outside;
#pragma omp barrier
      // The same decision on every thread: sort here only if no guard fired.
      bool clean = true;
      for (unsigned int p = 0; p < n_threads; ++p)
        clean = clean && totals[p].flagged == 0 && totals[p].not_finite == 0 &&
                totals[p].outside == 0;
      if (clean)
        {
          cells.prefix_sums(thread, n_threads);
          for (std::size_t i = first; i < last; ++i)
            copy_particle(i, cells.place(thread, i));
          // The sorted state is in pos0 …, swapped in once the region ends.
#pragma omp barrier
          mdbc_wall_densities(pos0, rho0, m0, body_of0, wall_slot0, end, body_acc_end);
          mirror(pos0, vel0, rho0, m0, body_of0);
          pair_loop(acc_end, false);
          if (thread == 0)
            sorted = true;
        }
    }

    record_wrenches(dt);
    double speed2_max = 0;
    for (unsigned int p = 0; p < team; ++p)
      speed2_max = std::max(speed2_max, totals[p].speed2_max);
    max_speed         = std::sqrt(speed2_max);
    t                 = t_end;
    dt_last           = dt;
    ++steps;
    if (sorted)
      {
        swap_sorted_arrays();
        collect_rates(team);
      }
    else
      {
        cells.reset_counts();
        exclude_particles();
        check_finite();
        sort_particles();
        compute_rates();
      }
    check_excluded_fraction();
    if (adaptive_threads && max_team > 1)
      tuner.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    last_team = team;
    return dt;
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::advance_to(const double t_end,
                                              const std::function<void()> &after_step)
  {
    // Steps shorter than this are merged into the previous one rather than taken alone.
    const double tiny = 1e-9 * std::max(1., std::abs(t_end));
    while (t < t_end - tiny)
      {
        const double remaining = t_end - t;
        const double dt        = stable_time_step();
        // Avoid a sliver of a step at the end: split the last two evenly.
        const double limit = remaining <= dt ? remaining : (remaining < 2. * dt ? 0.5 * remaining : dt);
        step(limit);
        if (after_step)
          after_step();
      }
  }

  // Why fluid particle i breaks a guard, from its state at time t and the bodies' states then:
  // its density left the band; it left the domain box; it went further than the penetration
  // tolerance beyond the inner face of body b (penetrated_wall + b). Wall particles: guard_kept.
  template <int dim>
  std::int8_t
  WeaklyCompressibleSPH<dim>::guard_violation(const std::size_t                  i,
                                              const std::vector<RigidBodyState> &states) const
  {
    if (body_of[i] >= 0)
      return guard_kept;
    if (rho[i] < prm.min_density_ratio * prm.reference_density ||
        rho[i] > prm.max_density_ratio * prm.reference_density)
      return bad_density;
    const Point x = position(i);
    for (int d = 0; d < dim; ++d)
      if (x[d] < domain_lower[d] || x[d] > domain_upper[d])
        return left_domain;
    const double tol = prm.penetration_tolerance * prm.particle_spacing;
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (const auto &box = bodies[b].containment_box())
        {
          const Point y = DynamicBoundaryWall<dim>::body_point(states[b], x);
          if ((y.array() < box->min().array() - tol).any() ||
              (y.array() > box->max().array() + tol).any())
            return std::int8_t(penetrated_wall + b);
        }
    return guard_kept;
  }

  template <int dim>
  std::string WeaklyCompressibleSPH<dim>::guard_message(const std::size_t i,
                                                        const std::int8_t reason) const
  {
    std::ostringstream s;
    if (reason == bad_density)
      s << "fluid density " << rho[i] << " kg/m^3 outside the band ["
        << prm.min_density_ratio * prm.reference_density << ", "
        << prm.max_density_ratio * prm.reference_density << "]";
    else if (reason == left_domain)
      s << "fluid particle left the domain box";
    else
      s << "fluid particle penetrated a wall of '" << bodies[reason - penetrated_wall].name()
        << "' (more than " << prm.penetration_tolerance * prm.particle_spacing
        << " m beyond its inner face)";
    s << ", particle at (";
    for (int d = 0; d < dim; ++d)
      s << (d ? ", " : "") << pos[d][i];
    s << ") m";
    return s.str();
  }

  template <int dim>
  std::vector<RigidBodyState> WeaklyCompressibleSPH<dim>::body_states(const double time) const
  {
    std::vector<RigidBodyState> states;
    for (const auto &b : bodies)
      states.push_back(b.state_at(time));
    return states;
  }

  // Exclusion as DualSPHysics does it (RhopOut, PosOut): a fluid particle that breaks a guard
  // (guard_violation: density band, domain box, or a wall penetration, a jet through a DBC
  // wall corner in a violent impact; DualSPHysics lets such a particle run on until it leaves
  // the domain, here it goes at once, before it disturbs the wall's density) is taken out of
  // the run and counted, its mass kept in the books. The run stops once the excluded mass
  // passes max_excluded_fraction of the initial fluid mass (with 0: at the first such
  // particle), checked once the step is complete so that the stopped state is consistent.
  // NaN states are left to check_finite().
  template <int dim>
  void WeaklyCompressibleSPH<dim>::exclude_particles()
  {
    const std::size_t                 n      = rho.size();
    const std::vector<RigidBodyState> states = body_states(t);
    // The tests in parallel (the containment test is a rigid transform per particle and body);
    // the rare removal below is serial.
    exclusion_reason.resize(n);
    std::size_t flagged = 0;
#pragma omp parallel for schedule(static) reduction(+ : flagged) if (n >= parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
      {
        exclusion_reason[i] = guard_violation(i, states);
        flagged += exclusion_reason[i] != guard_kept;
      }
    if (flagged == 0)
      return;

    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        if (const std::int8_t reason = exclusion_reason[i]; reason != guard_kept)
          {
            ++(reason == bad_density ? excluded.density :
               reason == left_domain ? excluded.domain : excluded.penetration);
            excluded.mass += m[i];
            excluded.last_time   = t;
            excluded.last_reason = guard_message(i, reason);
            continue;
          }
        if (kept != i)
          {
            for (int d = 0; d < dim; ++d)
              {
                pos[d][kept] = pos[d][i];
                vel[d][kept] = vel[d][i];
              }
            rho[kept]       = rho[i];
            m[kept]         = m[i];
            body_of[kept]   = body_of[i];
            wall_slot[kept] = wall_slot[i];
          }
        ++kept;
      }
    for (int d = 0; d < dim; ++d)
      {
        pos[d].resize(kept);
        vel[d].resize(kept);
      }
    rho.resize(kept);
    m.resize(kept);
    body_of.resize(kept);
    wall_slot.resize(kept);
    n_fluid -= n - kept;
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::check_excluded_fraction() const
  {
    if (excluded.mass > prm.max_excluded_fraction * initial_fluid_mass)
      {
        std::ostringstream s;
        s << excluded.count() << " fluid particle(s) excluded (" << excluded.density
          << " for density, " << excluded.penetration << " for penetrating a wall, "
          << excluded.domain << " for leaving the domain), "
          << 100. * excluded.mass / initial_fluid_mass << " % of the fluid mass, above the limit "
          << 100. * prm.max_excluded_fraction << " %; latest: " << excluded.last_reason;
        throw SimulationStopped(t, s.str());
      }
  }

  // The start must be sound: a fluid particle that breaks a guard stops the run before its
  // first step (a set-up error, not spray to exclude).
  template <int dim>
  void WeaklyCompressibleSPH<dim>::check_initial_state() const
  {
    const std::vector<RigidBodyState> states = body_states(t);
    for (std::size_t i = 0; i < rho.size(); ++i)
      if (const std::int8_t reason = guard_violation(i, states); reason != guard_kept)
        throw SimulationStopped(t, guard_message(i, reason));
  }

  template <int dim>
  void WeaklyCompressibleSPH<dim>::check_finite() const
  {
    const std::size_t n         = rho.size();
    std::size_t       bad_value = n;
#pragma omp parallel for reduction(min : bad_value) if (n >= parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
      {
        bool finite = std::isfinite(rho[i]);
        for (int d = 0; d < dim; ++d)
          finite = finite && std::isfinite(pos[d][i]) && std::isfinite(vel[d][i]);
        if (!finite)
          bad_value = std::min(bad_value, i);
      }
    if (bad_value < n)
      {
        std::ostringstream s;
        s << "NaN or infinite state, particle at (";
        for (int d = 0; d < dim; ++d)
          s << (d ? ", " : "") << pos[d][bad_value];
        s << ") m";
        throw SimulationStopped(t, s.str());
      }
  }

  template <int dim>
  auto WeaklyCompressibleSPH<dim>::position(const std::size_t i) const -> Point
  {
    Point x;
    for (int d = 0; d < dim; ++d)
      x[d] = pos[d][i];
    return x;
  }

  template <int dim>
  auto WeaklyCompressibleSPH<dim>::velocity(const std::size_t i) const -> Point
  {
    Point v;
    for (int d = 0; d < dim; ++d)
      v[d] = vel[d][i];
    return v;
  }

  template <int dim>
  double WeaklyCompressibleSPH<dim>::total_fluid_mass() const
  {
    double s = 0;
    for (std::size_t i = 0; i < rho.size(); ++i)
      if (body_of[i] < 0)
        s += m[i];
    return s;
  }

  template <int dim>
  auto WeaklyCompressibleSPH<dim>::fluid_momentum() const -> Point
  {
    Point p = Point::Zero();
    for (std::size_t i = 0; i < rho.size(); ++i)
      if (body_of[i] < 0)
        for (int d = 0; d < dim; ++d)
          p[d] += m[i] * vel[d][i];
    return p;
  }

  template <int dim>
  auto WeaklyCompressibleSPH<dim>::fluid_momentum_rate() const -> Point
  {
    Point p = Point::Zero();
    for (std::size_t i = 0; i < rho.size(); ++i)
      if (body_of[i] < 0)
        for (int d = 0; d < dim; ++d)
          p[d] += double(m[i]) * acc[d][i];
    return p;
  }

  template class WeaklyCompressibleSPH<2>;
  template class WeaklyCompressibleSPH<3>;
} // namespace seiche::sph
