// Fluid-only sloshing in the reference tank (doc/validation.md §1) moved by a prescribed motion
// (a sway with phase, with or without the C² ramp, or a motion table): pressures at P1, P2 and
// any listed probes, the free surface near both end walls and at any listed wave gauges, and
// the fluid's force and moment on the tank. One template for the 2-D slice and the 3-D tank;
// 2-D forces are whole-tank values (per unit breadth × breadth).
#include <seiche/app/parameter_parsing.h>
#include <seiche/app/scenes.h>
#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/io/summary_json.h>
#include <seiche/sph/prescribed_sway.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/tank_particles.h>

#include "sph_scene_common.h"

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace seiche::app
{
  namespace
  {
    template <int dim>
    class SphSloshingPrescribedScene : public Scene
    {
    public:
      using Point = Eigen::Matrix<double, dim, 1>;

      void declare_parameters(dealii::ParameterHandler &prm) const override
      {
        using dealii::Patterns::Double;
        using dealii::Patterns::Integer;
        prm.enter_subsection("Tank");
        prm.declare_entry("Length", "0.874", Double(), "Inner length along x (m).");
        prm.declare_entry("Breadth", "0.07", Double(),
                          "Inner breadth along y (m); a 2-D run is a slice of this breadth.");
        prm.declare_entry("Height", "0.535", Double(), "Inner height (m).");
        prm.declare_entry("Fill ratio", "0.75", Double(), "Water depth / height, in (0, 1].");
        prm.declare_entry("Wall layers", "0", Integer(0, 10),
                          "Layers of DBC wall particles; 0: enough for the kernel support.");
        prm.leave_subsection();
        prm.enter_subsection("Motion");
        prm.declare_entry("Amplitude", "0.087", Double(), "Sway amplitude A (m).");
        prm.declare_entry("Period", "1.12", Double(), "Sway period T (s).");
        prm.declare_entry("Rest time", "1.0", Double(), "Time at rest before the motion, t0 (s).");
        prm.declare_entry("Ramp time", "1.12", Double(),
                          "Length of the C2 amplitude ramp (s); 0 is the paper's abrupt start.");
        prm.declare_entry("Type", "sine", dealii::Patterns::Selection("sine|table"),
                          "sine: x = s A sin(2 pi (t - t0)/T + phase) with the ramp s; table: "
                          "the tank's pose from Table file.");
        prm.declare_entry("Phase", "0", Double(),
                          "Type = sine: phase (rad); without a ramp x holds A sin(phase) until "
                          "t0 (pi/2: a cosine, starting at rest at its crest).");
        prm.declare_entry("Table file", "", dealii::Patterns::Anything(),
                          "Type = table: rows 'time x y z roll pitch yaw' (s, m, rad; README.md, "
                          "Motion tables), relative to this file's folder; a 2-D slice moves in "
                          "x, z and pitch only.");
        prm.leave_subsection();
        prm.enter_subsection("Probes");
        prm.declare_entry("P1 height", "0.5", Double(),
                          "P1: on the +x wall at this height above the bottom (m).");
        prm.declare_entry("P2 distance from wall", "0.05", Double(),
                          "P2: on the top wall at this distance from the +x wall (m).");
        prm.declare_entry("Inset", "1.5", Double(),
                          "Distance of the pressure probes inside the fluid from their wall, "
                          "in smoothing lengths h (the DBC gap; kept with mDBC, whose gap is "
                          "about dx/2, so that both walls are read at the same points, as in "
                          "the P1 tables of benchmarks/sph/README.md).");
        sph_scene::declare_probe_lists(prm);
        prm.leave_subsection();
        prm.declare_entry("End time", "6.6", Double(), "Simulated time (s).");
        // The accurate set in 2-D; in 3-D its walls cost 4.4× DBC's time at the same h
        // (benchmarks/sph/README.md, "The defaults"), so DBC stays.
        sph_scene::declare_fluid_parameters(prm, dim == 2 ? sph::FluidParameters() :
                                                            sph::FluidParameters::dbc_set());
        sph_scene::declare_output_parameters(prm);
      }

      void parse_parameters(dealii::ParameterHandler &prm, const RunContext &context) override
      {
        prm.enter_subsection("Tank");
        tank.length       = prm.get_double("Length");
        tank.breadth      = prm.get_double("Breadth");
        tank.height       = prm.get_double("Height");
        fill_ratio        = prm.get_double("Fill ratio");
        tank.wall_layers  = unsigned(prm.get_integer("Wall layers"));
        prm.leave_subsection();
        require(fill_ratio > 0 && fill_ratio <= 1, "Tank/Fill ratio", "a fill ratio in (0, 1]");
        require(tank.breadth > 0, "Tank/Breadth", "a positive breadth in m");
        prm.enter_subsection("Motion");
        amplitude = prm.get_double("Amplitude");
        period    = prm.get_double("Period");
        rest_time = prm.get_double("Rest time");
        ramp_time = prm.get_double("Ramp time");
        phase     = prm.get_double("Phase");
        if (prm.get("Type") == "table")
          {
            require(!prm.get("Table file").empty(), "Motion/Table file",
                    "a file for Type = table");
            table_file = context.resolve(prm.get("Table file"));
            try
              {
                table = std::make_shared<const MotionTable>(table_file);
              }
            catch (const std::invalid_argument &e)
              {
                throw ParameterError::problem("Motion/Table file",
                                              std::string("Motion/Table file: ") + e.what());
              }
          }
        prm.leave_subsection();
        require(period > 0, "Motion/Period", "a positive period in s");
        require(rest_time >= 0, "Motion/Rest time", "a time ≥ 0 s");
        require(ramp_time >= 0, "Motion/Ramp time", "a time ≥ 0 s");
        prm.enter_subsection("Probes");
        p1_height = prm.get_double("P1 height");
        p2_offset = prm.get_double("P2 distance from wall");
        inset     = prm.get_double("Inset");
        const sph_scene::ProbeLists lists =
          sph_scene::parse_probe_lists(prm, dim, {"P1", "P2"}, {"eta_minus_x", "eta_plus_x"});
        probes = lists.pressure_probes;
        gauges = lists.wave_gauges;
        prm.leave_subsection();
        end_time = prm.get_double("End time");
        require(end_time > 0, "End time", "a positive time in s");
        if (table)
          {
            require(table->end_time() >= end_time, "Motion/Table file",
                    "a table reaching End time = " + std::to_string(end_time) + " s (" +
                      table_file.string() + " ends at " + std::to_string(table->end_time()) +
                      " s)");
            const MotionTable::Vector6 m = table->max_abs_value();
            require(dim == 3 || (m[1] == 0 && m[3] == 0 && m[5] == 0), "Motion/Table file",
                    "a table moving the 2-D slice in x, z and pitch only (y, roll, yaw 0)");
            amplitude = std::max(m[0], m[2]);
          }
        const double depth = fill_ratio * tank.height;
        // A table's fastest translation plus the long-wave celerity, as for the sway.
        const double expected_speed =
          table ? table->max_abs_rate().head<3>().norm() +
                    std::sqrt(physical_constants::gravity * depth) :
                  sph_scene::sway_fluid_speed(amplitude, period, depth);
        fluid = sph_scene::parse_fluid_parameters(prm, depth, expected_speed);
        if (dim == 2)
          fluid.breadth = tank.breadth;
        try
          {
            tank.validate(fluid.particle_spacing, dim);
          }
        catch (const std::invalid_argument &e)
          {
            throw ParameterError::problem("Fluid/Particle spacing",
                                          std::string("Fluid/Particle spacing: ") + e.what());
          }
        require(inset >= 0, "Probes/Inset", "an inset ≥ 0 smoothing lengths");
        const double h = fluid.smoothing_length<dim>();
        p1 = Eigen::Vector3d(0.5 * tank.length - inset * h, 0., p1_height);
        p2 = Eigen::Vector3d(0.5 * tank.length - p2_offset, 0., tank.height - inset * h);
        tank.require_inside(p1, "probe P1 (Probes/P1 height, Probes/Inset)", dim);
        tank.require_inside(p2, "probe P2 (Probes/P2 distance from wall, Probes/Inset)", dim);
        for (const sph::TankPoint &p : probes)
          tank.require_inside(p.point, "probe " + p.name + " (Probes/Pressure probes)", dim);
        for (const sph::TankPoint &g : gauges)
          tank.require_inside(g.point + Eigen::Vector3d(0., 0., 0.5 * tank.height),
                              "wave gauge " + g.name + " (Probes/Wave gauges)", dim);
        output = sph_scene::parse_output_parameters(prm);
      }

      void run(const RunContext &context) override
      {
        const double depth     = fill_ratio * tank.height;
        const auto   particles = sph::generate_tank_particles<dim>(tank, fluid, depth);
        std::function<sph::RigidBodyState(double)> motion;
        if (table)
          motion = [m = sph::TabulatedTankMotion(table)](const double t) { return m.state(t); };
        else
          motion = [m = sph::PrescribedSway(amplitude, period, rest_time, ramp_time, phase)](
                     const double t) { return m.state(t); };

        // The fluid starts at rest in the tank at its pose at t = 0 (a phase without a ramp,
        // or a table's first row, may displace it).
        const sph::RigidBodyState start = motion(0.);
        std::vector<Point>        fluid_world;
        for (const Point &p : particles.fluid_positions)
          fluid_world.push_back(sph::DynamicBoundaryWall<dim>::world_point(start, p));
        sph::WeaklyCompressibleSPH<dim> sph(fluid);
        sph.add_fluid(fluid_world, particles.fluid_densities, particles.particle_mass);
        sph::DynamicBoundaryWall<dim> tank_body("tank", particles.wall_positions, start);
        tank_body.set_containment(particles.inner_box);
        tank_body.set_ghost_nodes(particles.wall_ghost_nodes);
        tank_body.set_prescribed_motion(motion);
        sph.add_wall_body(std::move(tank_body), particles.wall_densities,
                          particles.particle_mass);
        Point margin = Point::Constant(0.1 * tank.length);
        margin[0] += std::abs(amplitude);
        if (table)
          {
            // Every translation, and a rotation's sweep of the tank's half-diagonal.
            const MotionTable::Vector6 m = table->max_abs_value();
            const double reach = std::min(1., m.tail<3>().maxCoeff()) *
                                 std::hypot(0.5 * tank.length, tank.height);
            for (int d = 0; d < dim; ++d)
              margin[d] += (d == 0 ? 0. : (dim == 2 ? m[2] : m[d])) + reach;
          }
        sph.set_domain(particles.inner_box.min() - margin, particles.inner_box.max() + margin);
        sph.initialize(0.);

        const sph::PressureProbe<dim> probe1(sph::from_3d<dim>(p1)), probe2(sph::from_3d<dim>(p2));
        const double                  h     = sph.smoothing_length();
        Point                         left  = Point::Zero(), right = Point::Zero();
        left[0]                             = -0.5 * tank.length + inset * h;
        right[0]                            = 0.5 * tank.length - inset * h;
        const sph::ElevationProbe<dim> eta_left(left, tank.height), eta_right(right, tank.height);
        std::vector<sph::PressureProbe<dim>>  more_probes;
        std::vector<sph::ElevationProbe<dim>> more_gauges;
        std::vector<std::string> probe_columns = {"time_s", "P1_Pa", "P2_Pa"},
                                 gauge_columns = {"time_s", "eta_minus_x_m", "eta_plus_x_m"};
        for (const sph::TankPoint &p : probes)
          {
            more_probes.emplace_back(sph::from_3d<dim>(p.point));
            probe_columns.push_back(p.name + "_Pa");
          }
        for (const sph::TankPoint &g : gauges)
          {
            more_gauges.emplace_back(sph::from_3d<dim>(g.point), tank.height);
            gauge_columns.push_back(g.name + "_m");
          }
        std::vector<double> probe_peaks(probes.size(), 0.);

        io::CsvWriter probes_csv(context.output_directory / "probes.csv", probe_columns);
        io::CsvWriter force_csv(context.output_directory / "tank_force.csv",
                                {"time_s", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"});
        io::CsvWriter elevation_csv(context.output_directory / "elevation.csv", gauge_columns);
        double p1_peak = 0, p2_peak = 0, fx_peak = 0;
        const auto loop = sph_scene::run_time_loop<dim>(
          sph, end_time, output, context, "sloshing", [&](const double t) {
            const double a = probe1.measure(sph), b = probe2.measure(sph);
            std::vector<double> row = {t, a, b};
            for (std::size_t k = 0; k < more_probes.size(); ++k)
              {
                row.push_back(more_probes[k].measure(sph));
                probe_peaks[k] = std::max(probe_peaks[k], row.back());
              }
            probes_csv.add_row(row);
            // Eq. 15 over the probe interval (the instantaneous wrench at t = 0).
            const sph::Wrench w = sph.body(0).window().window_length() > 0 ?
                                    sph.averaged_wrench(0) :
                                    sph.body(0).wrench();
            sph.reset_wrench_average(0);
            force_csv.add_row({t, w.force[0], w.force[1], w.force[2], w.moment[0], w.moment[1],
                               w.moment[2]});
            std::vector<double> eta = {t, eta_left.measure(sph), eta_right.measure(sph)};
            for (const auto &gauge : more_gauges)
              eta.push_back(gauge.measure(sph));
            elevation_csv.add_row(eta);
            p1_peak = std::max(p1_peak, a);
            p2_peak = std::max(p2_peak, b);
            if (t >= rest_time)
              fx_peak = std::max(fx_peak, std::abs(w.force[0]));
          });

        nlohmann::json summary         = sph_scene::common_summary(sph, loop);
        const double   breadth         = dim == 2 ? tank.breadth : 1.;
        summary["fluid_mass_kg"]       = sph.total_fluid_mass() * breadth;
        summary["fill_depth_m"]        = depth;
        summary["tank_length_m"]       = tank.length;
        summary["tank_height_m"]       = tank.height;
        summary["tank_breadth_m"]      = tank.breadth;
        summary["motion_amplitude_m"]  = amplitude;
        summary["motion_period_s"]     = period;
        summary["motion_start_time_s"] = rest_time;
        summary["ramp_time_s"]         = ramp_time;
        summary["P1_position_m"]       = {p1[0], p1[1], p1[2]};
        summary["P2_position_m"]       = {p2[0], p2[1], p2[2]};
        summary["P1_peak_Pa"]          = p1_peak;
        summary["P2_peak_Pa"]          = p2_peak;
        summary["Fx_peak_abs_N"]       = fx_peak;
        summary["motion_type"]         = table ? "table" : "sine";
        summary["motion_phase_rad"]    = table ? 0. : phase;
        summary["motion_table_file"]   = table ? table_file.string() : "";
        nlohmann::json probe_list = nlohmann::json::array(), gauge_list = nlohmann::json::array();
        for (std::size_t k = 0; k < probes.size(); ++k)
          probe_list.push_back({{"name", probes[k].name},
                                {"position_m", {probes[k].point[0], probes[k].point[1], probes[k].point[2]}},
                                {"peak_Pa", probe_peaks[k]}});
        for (const sph::TankPoint &g : gauges)
          gauge_list.push_back({{"name", g.name}, {"position_m", {g.point[0], g.point[1], 0.}}});
        summary["pressure_probes"] = probe_list;
        summary["wave_gauges"]     = gauge_list;
        io::write_json(context.output_directory / "summary.json", summary);
        sph_scene::write_report(
          context, "SPH sloshing under a prescribed sway (" + std::to_string(dim) + "-D)",
          "Tank " + std::to_string(tank.length) + " x " + std::to_string(tank.breadth) + " x " +
            std::to_string(tank.height) + " m, depth " + std::to_string(depth) +
            (table ? " m, moved by the table " + table_file.string() :
                     " m, sway A = " + std::to_string(amplitude) + " m, T = " + std::to_string(period) +
                       " s, phase " + std::to_string(phase) + " rad from t0 = " +
                       std::to_string(rest_time)) +
            " s. probes.csv: P1, P2; tank_force.csv: fluid on tank (eq. 15 averages over each "
            "probe interval); elevation.csv: free surface near both end walls.",
          summary);
        if (!loop.completed)
          throw std::runtime_error("sloshing run stopped at t = " +
                                   std::to_string(loop.stop_time_s) + " s: " + loop.stop_reason);
      }

    private:
      sph::RectangularTank      tank;
      double                    fill_ratio = 0, amplitude = 0, period = 0, rest_time = 0,
                             ramp_time = 0, phase = 0, p1_height = 0, p2_offset = 0, inset = 0,
                             end_time = 0;
      std::shared_ptr<const MotionTable> table;
      std::filesystem::path              table_file;
      std::vector<sph::TankPoint>        probes, gauges;
      Eigen::Vector3d           p1, p2;
      sph::FluidParameters      fluid;
      sph_scene::OutputSettings output;
    };
  } // namespace

  std::unique_ptr<Scene> create_sph_sloshing_prescribed_2d_scene()
  {
    return std::make_unique<SphSloshingPrescribedScene<2>>();
  }

  std::unique_ptr<Scene> create_sph_sloshing_prescribed_3d_scene()
  {
    return std::make_unique<SphSloshingPrescribedScene<3>>();
  }
} // namespace seiche::app
