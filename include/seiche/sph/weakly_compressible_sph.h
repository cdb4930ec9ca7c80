// Weakly compressible SPH (paper §3.1, eq. 3–7) of a fluid bounded by rigid wall bodies of DBC
// particles, advanced by the symplectic scheme with a variable time step. Storage is a
// structure of arrays re-sorted by cell every step; the pair loop works in float on positions
// relative to the domain corner (pair distances in float, as DualSPHysics does): per cell, the
// candidates of the neighbour block are gathered into a padded buffer and every particle of the
// cell runs one branch-free loop over it, so that it vectorises (doc/field_notes.md).
//
// Coupling seam (doc/design.md): set_body_state(b, pose and velocity) at the current time,
// advance_to(t), then averaged_wrench(b) (eq. 15 over the steps since reset_wrench_average(b)).
#pragma once

#include <seiche/sph/cell_linked_list.h>
#include <seiche/sph/dynamic_boundary_wall.h>
#include <seiche/sph/fluid_parameters.h>
#include <seiche/sph/tait_equation_of_state.h>
#include <seiche/sph/thread_count_tuner.h>

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace seiche::sph
{
  /// Thrown by a stability guard: the simulated time and the reason. The state of the last
  /// completed step is kept, so what was written stays valid.
  class SimulationStopped : public std::runtime_error
  {
  public:
    SimulationStopped(double time, const std::string &reason);
    double time;
    std::string reason;
  };

  /// Fluid particles removed from a run by the exclusion guard, by reason, and their mass
  /// (per unit breadth in 2-D, as the particle masses).
  struct ExcludedParticles
  {
    std::size_t density     = 0; ///< density left the band [min, max density ratio] ρ0
    std::size_t domain      = 0; ///< position left the domain box
    std::size_t penetration = 0; ///< further than the tolerance beyond a wall's inner face
    double      mass        = 0;
    double      last_time   = 0; ///< time of the latest exclusion (s)
    std::string last_reason;     ///< its reason and place
    std::size_t count() const { return density + domain + penetration; }
  };

  template <int dim>
  class WeaklyCompressibleSPH
  {
  public:
    using Point = Eigen::Matrix<double, dim, 1>;

    /// The floating-point type of the pair arithmetic and of the particle copies it reads:
    /// float, or double where the library is compiled with SEICHE_SPH_DOUBLE_PAIRS (only the
    /// accuracy comparison in benchmarks/sph does that).
#ifdef SEICHE_SPH_DOUBLE_PAIRS
    using PairReal = double;
#else
    using PairReal = float;
#endif

    explicit WeaklyCompressibleSPH(const FluidParameters &parameters);

    /// Fluid particles with their densities; every particle of mass `mass`.
    void add_fluid(const std::vector<Point> &positions, const std::vector<double> &densities,
                   double mass);

    /// A wall body; returns its index. Densities are those of its particles at the start.
    /// The first body added is the tank: its acceleration enters the hydrostatic correction
    /// of the Fourtakas diffusion (DensityDiffusion::fourtakas).
    /// With FluidParameters::WallBoundary::mdbc the body needs its ghost nodes
    /// (DynamicBoundaryWall::set_ghost_nodes).
    unsigned int add_wall_body(DynamicBoundaryWall<dim> body, const std::vector<double> &densities,
                               double mass);

    /// The fixed box (world frame) the particles must stay in: a fluid particle leaving it is
    /// excluded (FluidParameters::max_excluded_fraction), a wall particle stops the run.
    void set_domain(const Point &lower, const Point &upper);

    /// Start at time t0: places the walls, sorts, evaluates the rates once.
    void initialize(double t0 = 0.);

    /// One symplectic step of at most max_dt; returns the step taken.
    double step(double max_dt = 1e30);

    /// Step until time t exactly (the last step shortened), calling after_step (if set) after
    /// each step, e.g. for a progress display.
    void advance_to(double t, const std::function<void()> &after_step = {});

    /// Whether each step chooses its thread count (up to OpenMP's, omp_get_max_threads) by
    /// measuring (ThreadCountTuner; the default), or runs on OpenMP's count. The results are
    /// the same either way.
    void set_adaptive_threads(bool adaptive) { adaptive_threads = adaptive; }
    /// The thread count of the latest step.
    unsigned int last_thread_count() const { return last_team; }

    DynamicBoundaryWall<dim>       &body(unsigned int b) { return bodies[b]; }
    const DynamicBoundaryWall<dim> &body(unsigned int b) const { return bodies[b]; }
    unsigned int                    n_bodies() const { return bodies.size(); }

    /// The coupling seam: the body's pose and velocity at the current time, held (constant
    /// velocities) until the next call; the time-weighted wrench since the last reset (eq. 15).
    void   set_body_state(unsigned int b, const RigidBodyState &s) { bodies[b].set_state(t, s); }
    Wrench averaged_wrench(unsigned int b) const { return bodies[b].window().average(); }
    void   reset_wrench_average(unsigned int b) { bodies[b].window().reset(); }

    /// The largest fluid particle speed |v| (world frame) at the end of any step so far; over
    /// c0 it is the run's Mach number, which weak compressibility needs below 0.1 (density
    /// errors ~ Ma², Monaghan 1994).
    double max_fluid_speed() const { return max_speed; }
    double        time() const { return t; }
    double        last_time_step() const { return dt_last; }
    unsigned long n_steps() const { return steps; }
    std::size_t   n_particles() const { return rho.size(); }
    std::size_t   n_fluid_particles() const { return n_fluid; }
    /// Fluid–fluid and fluid–wall pairs within the support found by the last evaluation.
    std::uint64_t n_interactions() const { return interactions; }

    const FluidParameters     &parameters() const { return prm; }
    const TaitEquationOfState &equation_of_state() const { return eos; }
    double                     smoothing_length() const { return h; }
    double                     kernel_value(double r) const;

    // Particle i (current, cell-sorted order).
    bool   is_fluid(std::size_t i) const { return body_of[i] < 0; }
    int    body_index(std::size_t i) const { return body_of[i]; }
    Point  position(std::size_t i) const;
    Point  velocity(std::size_t i) const;
    double density(std::size_t i) const { return rho[i]; }
    double pressure(std::size_t i) const { return eos.pressure(rho[i]); }
    double mass(std::size_t i) const { return m[i]; }
    /// Mass of the fluid particles still in the run; with excluded_particles().mass it is the
    /// initial fluid mass.
    double total_fluid_mass() const;
    const ExcludedParticles &excluded_particles() const { return excluded; }
    /// Σ m v of the fluid and Σ m a (a with gravity) at the latest evaluation.
    Point fluid_momentum() const;
    Point fluid_momentum_rate() const;

    /// Call f(j, r) for every fluid particle j within the kernel support of world point x.
    template <class F>
    void for_each_fluid_particle_near(const Point &x, F &&f) const
    {
      const double r_max2 = 4. * h * h;
      cells.for_each_neighbour_range(cells.cell_containing(x.data()),
                                     [&](const std::uint32_t b, const std::uint32_t e) {
                                       for (std::uint32_t j = b; j < e; ++j)
                                         if (body_of[j] < 0)
                                           {
                                             double r2 = 0;
                                             for (int d = 0; d < dim; ++d)
                                               r2 += (pos[d][j] - x[d]) * (pos[d][j] - x[d]);
                                             if (r2 < r_max2)
                                               f(j, std::sqrt(r2));
                                           }
                                     });
    }

  private:
    void sort_particles();
    void place_walls(double time);
    void compute_rates();
    double stable_time_step() const;

    // The parts of a step. Those marked "in a region" are run by every thread of the
    // enclosing parallel region (or by one thread outside any).
    /// Sizes the work arrays for the particle count and `team` threads. Not in a region.
    void         size_arrays(unsigned int team);
    unsigned int team_size() const;
    void         reset_totals(unsigned int team);
    /// The interaction count and the stable time step's maxima of the latest evaluation.
    void         collect_rates(unsigned int team);
    /// Particle `from` of pos, vel, … to index `to` of pos0, vel0, … (the sort's targets).
    void copy_particle(std::size_t from, std::size_t to);
    void swap_sorted_arrays();
    /// The pair loop's PairReal copies of the given arrays, in a region (ends with a barrier).
    void mirror(const std::array<std::vector<double>, dim> &x,
                const std::array<std::vector<double>, dim> &v, const std::vector<double> &r,
                const std::vector<float> &mass, const std::vector<std::int32_t> &body);
    void place_wall_particle(std::size_t i, const std::vector<RigidBodyState> &states);
    /// The linear acceleration of body 0, the tank, among the bodies' `accelerations` (zero
    /// without bodies).
    static Eigen::Vector3d tank_acceleration_of(const std::vector<RigidBodyAcceleration> &accelerations);
    /// The rates from the mirrors, in a region; the tank's acceleration enters the Fourtakas
    /// diffusion.
    void pair_loop(const Eigen::Vector3d &tank_acc, bool end_with_barrier);
    template <class Kernel>
    void pair_loop_with(const Kernel &kernel, const Eigen::Vector3d &tank_acc);
    /// mDBC (FluidParameters::WallBoundary::mdbc; nothing with DBC): the densities of the
    /// wall particles of the given arrays, from their ghost nodes at the bodies' `states`
    /// and `accelerations`,
    /// interpolated over the fluid particles of the same arrays (the cells must be those of
    /// these arrays). In a region; ends with a barrier (under mDBC).
    void mdbc_wall_densities(const std::array<std::vector<double>, dim> &x, std::vector<double> &r,
                             const std::vector<float> &mass, const std::vector<std::int32_t> &body,
                             const std::vector<std::int32_t>    &slot,
                             const std::vector<RigidBodyState>        &states,
                             const std::vector<RigidBodyAcceleration> &accelerations);
    template <class Kernel>
    void mdbc_wall_densities_with(const Kernel &kernel, const std::array<std::vector<double>, dim> &x,
                                  std::vector<double> &r, const std::vector<float> &mass,
                                  const std::vector<std::int32_t>    &body,
                                  const std::vector<std::int32_t>    &slot,
                                  const std::vector<RigidBodyState>        &states,
                                  const std::vector<RigidBodyAcceleration> &accelerations);
    /// fluid_index, wall_index, fluid_before and fluid_volume of the sorted particles whose
    /// bodies, masses and densities are `body`, `mass` and `r` (in a region; two barriers).
    void kind_lists(const std::vector<std::int32_t> &body, const std::vector<float> &mass,
                    const std::vector<double> &r);
    /// The bodies' accelerations at `time` (world axes).
    std::vector<RigidBodyAcceleration> body_accelerations(double time) const;
    /// mDBC's penetration control: per fluid particle approaching a first wall layer, the
    /// wall normal, the outward normal speed its corrector keeps at least and the body of the
    /// nearest of those walls (in a region, ends with a barrier).
    void approach_limits(const std::vector<RigidBodyState> &states);
    /// The reaction of the penetration control on the walls, −m_i Δu_i / dt (× the breadth in
    /// 2-D), Δu_i = dvn n̂_i the change of fluid particle i's velocity in the step dt, into
    /// chunk k's wrench of approach_body[i]; its moment is taken at the particle (at t + dt/2,
    /// in `states`).
    void add_penetration_reaction(std::size_t k, std::size_t i, double dvn, double dt,
                                  const std::vector<RigidBodyState> &states);
    /// Particle shifting (FluidParameters::particle_shifting): each fluid particle's
    /// displacement for a step dt into `shift`, from the mirrors, in a region (ends with a
    /// barrier).
    void shifting_displacements(double dt);
    /// The wrench of the wall particles of chunk k on each body, about the bodies' origins
    /// (the corrector adds the penetration control's reactions to it).
    void wrench_chunk(std::size_t k, const std::vector<RigidBodyState> &states);
    /// The sum of the chunks' wrenches, recorded with weight dt (eq. 15).
    void record_wrenches(double dt);

    /// Guards: why a fluid particle breaks one (guard_kept: none; penetrated_wall + b: body b's wall).
    enum GuardViolation : std::int8_t { guard_kept = 0, bad_density, left_domain, penetrated_wall };
    std::int8_t guard_violation(std::size_t i, const std::vector<RigidBodyState> &states) const;
    std::string guard_message(std::size_t i, std::int8_t reason) const;
    std::vector<RigidBodyState> body_states(double time) const;
    void check_initial_state() const;
    void check_finite() const;
    void exclude_particles();
    void check_excluded_fraction() const;

    FluidParameters     prm;
    TaitEquationOfState eos;
    double              h;

    std::vector<DynamicBoundaryWall<dim>> bodies;
    CellLinkedList<dim>                   cells;
    std::array<double, dim>               domain_lower{}, domain_upper{};
    bool                                  has_domain = false;

    // Structure of arrays, cell-sorted. body_of: −1 fluid, else the wall body; wall_slot: the
    // particle's index in its body's reference positions.
    std::array<std::vector<double>, dim> pos, vel;
    std::vector<double>                  rho;
    std::vector<float>                   m;
    std::vector<std::int32_t>            body_of, wall_slot;
    std::size_t                          n_fluid = 0;

    // State at the start of a step (symplectic predictor–corrector); also the sort's targets.
    std::array<std::vector<double>, dim> pos0, vel0;
    std::vector<double>                  rho0;

    // Copies for the pair loop (positions relative to the domain's lower corner) and its
    // results, in PairReal.
    std::array<std::vector<PairReal>, dim> fpos, fvel, acc;
    std::vector<PairReal> frho, finv_rho, fpress, fsound, ffluid, fmass, drho, visc_rate;

    // Per fluid particle, the penetration control of the current step (mDBC only): the mean
    // normal of the first-layer walls it approaches, the least outward normal speed, a flag,
    // and the body that takes the reaction.
    std::array<std::vector<double>, dim> approach_normal;
    std::vector<double>                  approach_speed;
    std::vector<char>                    approaching;
    std::vector<std::int32_t>            approach_body;

    // mDBC only, rebuilt after each sort (kind_lists): the sorted indices of the fluid and of
    // the wall particles, each list in sorted order, and per sorted index i the number of
    // fluid particles before it. An index range [a, b) of the cells then holds the fluid
    // particles fluid_index[fluid_before[a], fluid_before[b]) and the wall particles
    // wall_index[a − fluid_before[a], b − fluid_before[b]), so that the ghost sums scan only
    // fluid and the penetration control only walls. fluid_volume: m/ρ of fluid_index's
    // particles, so that the ghost sums divide once per fluid particle, not once per pair.
    // kind_counts: per thread, its range's fluid.
    std::vector<std::uint32_t> fluid_index, wall_index, fluid_before;
    std::vector<double>        fluid_volume;
    std::vector<std::size_t>   kind_counts;

    // Per particle, the shifting displacement of the current step (fluid; with shifting only).
    std::array<std::vector<double>, dim> shift;

    // The sort's targets for m, body_of, wall_slot (pos0, vel0, rho0 for the others).
    std::vector<float>        m0;
    std::vector<std::int32_t> body_of0, wall_slot0;

    /// What one thread found in a parallel step, a cache line of its own.
    struct alignas(64) ThreadTotals
    {
      double        a_max2 = 0, c_max = 0, visc_max = 0, speed2_max = 0;
      std::uint64_t interactions = 0;
      std::size_t   flagged = 0, not_finite = 0, outside = 0;
    };
    std::vector<ThreadTotals> totals;
    /// Per thread, the pair loop's candidates of a cell, filtered from its neighbour block
    /// (12 arrays).
    std::vector<std::array<std::vector<PairReal>, 12>> pair_buffers;
    /// Per chunk of particles and body, the wall particles' wrench and the penetration
    /// control's reactions.
    std::vector<Wrench> wrench_partials;
    /// Of the latest evaluation: the largest fluid |a|², sound speed and viscous rate.
    double a_max2 = 0, c_max = 0, visc_max = 0;
    /// Per particle, why exclude_particles() removes it this step (GuardViolation).
    std::vector<std::int8_t> exclusion_reason;

    double        t = 0, dt_last = 0, dt_floor = 0, max_speed = 0;
    unsigned long steps        = 0;
    std::uint64_t interactions = 0;
    bool          initialized  = false;

    bool             adaptive_threads = true;
    ThreadCountTuner tuner;
    unsigned int     last_team = 1;

    /// The bodies' states at the latest placement of their wall particles.
    std::vector<RigidBodyState> placed_states;
    /// The bodies' accelerations at that time (body 0's is the tank's, the fluid's frame).
    std::vector<RigidBodyAcceleration> placed_accelerations;

    ExcludedParticles excluded;
    double            initial_fluid_mass = 0;
  };
} // namespace seiche::sph
