// 2-D dam break (Martin and Moyce 1952; doc/validation.md §3): a water column a wide and H high
// (their n² = 2 case by default, H = 2a) against the left wall of a closed tank collapses. The
// surge front x(t) on the bed, from that wall (sph::surge_front_position, the kernel fluid
// fraction one h above the bed), goes to front.csv; for H = 2a its signed distance to the
// experiment's table, point by point, to front_vs_martin_moyce.csv and summary.json. Wall
// pressure sensors, each averaged over its patch, go to probes.csv.
#include <seiche/app/parameter_error.h>
#include <seiche/app/parameter_parsing.h>
#include <seiche/app/scenes.h>
#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/io/summary_json.h>
#include <seiche/sph/dam_break_reference.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/tank_particles.h>

#include "sph_scene_common.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace seiche::app
{
  namespace
  {
    class SphDamBreakScene : public Scene
    {
    public:
      void declare_parameters(dealii::ParameterHandler &prm) const override
      {
        prm.enter_subsection("Dam break");
        prm.declare_entry("Column width", "0.05715", dealii::Patterns::Double(),
                          "a (m), the water column's width (Martin and Moyce: 2.25 in).");
        prm.declare_entry("Column height", "0.1143", dealii::Patterns::Double(),
                          "Height of the water column (m); Martin and Moyce's table is their "
                          "n^2 = 2 case, height 2a, and is compared only for that ratio.");
        prm.declare_entry("Tank length", "0.3429", dealii::Patterns::Double(),
                          "Inner length of the closed tank (m); the table reaches x = 4.1 a.");
        prm.declare_entry("Tank height", "0.2286", dealii::Patterns::Double(),
                          "Inner height of the tank (m), at least the column's.");
        prm.declare_entry("End time", "0.2", dealii::Patterns::Double(), "Simulated time (s).");
        prm.declare_entry("Pressure sensors", "", named_values_pattern(3, 3, false),
                          "Wall pressure sensors, written to probes.csv as NAME_Pa: "
                          "'NAME: wall, position, size; ...' with wall left (the column's), "
                          "right, bottom or top, position the height above the bed (left, "
                          "right) or the distance from the left wall (bottom, top) of the "
                          "sensor's centre (m), size the length of its face (m), over which "
                          "the pressure is averaged (0: a point).");
        prm.declare_entry("Sensor inset", "1.5", dealii::Patterns::Double(),
                          "Distance of the sensors' faces inside the fluid from their wall, in "
                          "smoothing lengths h (the DBC gap, doc/validation.md §2; kept with "
                          "mDBC, whose gap is about dx/2, so that both walls are read at the "
                          "same points).");
        prm.leave_subsection();
        sph_scene::declare_fluid_parameters(prm, sph::FluidParameters());
        sph_scene::declare_output_parameters(prm);
      }

      void parse_parameters(dealii::ParameterHandler &prm, const RunContext &) override
      {
        prm.enter_subsection("Dam break");
        a             = prm.get_double("Column width");
        column_height = prm.get_double("Column height");
        tank.length   = prm.get_double("Tank length");
        tank.height   = prm.get_double("Tank height");
        end_time      = prm.get_double("End time");
        const auto sensor_items =
          get_named_values(prm, "Dam break/Pressure sensors", 3, 3);
        inset = prm.get_double("Sensor inset");
        prm.leave_subsection();
        require(a > 0 && a <= tank.length, "Dam break/Column width",
                "a positive width no larger than the tank's length");
        require(column_height > 0 && column_height <= tank.height, "Dam break/Column height",
                "a positive height no larger than the tank's");
        require(end_time > 0, "Dam break/End time", "a positive time in s");
        require(inset >= 0, "Dam break/Sensor inset", "an inset >= 0 smoothing lengths");
        // The front's speed on a dry bed, 2 √(g H) for a column of depth H (Ritter 1892),
        // bounds the flow's; the depth of `Speed of sound = auto` is the column's height.
        fluid = sph_scene::parse_fluid_parameters(
          prm, column_height, 2. * std::sqrt(physical_constants::gravity * column_height));
        try
          {
            tank.validate(fluid.particle_spacing, 2);
          }
        catch (const std::invalid_argument &e)
          {
            throw ParameterError::problem("Fluid/Particle spacing",
                                          std::string("Fluid/Particle spacing: ") + e.what());
          }
        require(std::round(a / fluid.particle_spacing) >= 4, "Fluid/Particle spacing",
                "a spacing of at most a/4 of the column width");
        output = sph_scene::parse_output_parameters(prm);

        const double h = fluid.smoothing_length<2>();
        for (const auto &[name, values] : sensor_items)
          {
            const std::string path = "Dam break/Pressure sensors";
            Sensor            sensor;
            sensor.name           = name;
            sensor.wall           = values[0];
            const double position = to_number(values[1], path);
            sensor.size           = to_number(values[2], path);
            const bool side       = sensor.wall == "left" || sensor.wall == "right";
            require(side || sensor.wall == "bottom" || sensor.wall == "top", path,
                    "wall left, right, bottom or top for sensor '" + name + "', not '" +
                      sensor.wall + "'");
            const double extent = side ? tank.height : tank.length;
            require(sensor.size >= 0 && position - 0.5 * sensor.size >= 0 &&
                      position + 0.5 * sensor.size <= extent,
                    path,
                    "sensor '" + name + "' with its face (size >= 0) on its wall: position +- "
                    "size/2 within [0, " + std::to_string(extent) + "] m");
            const double x0 = -0.5 * tank.length;
            if (side)
              {
                sensor.centre  = Eigen::Vector2d(sensor.wall == "left" ? x0 + inset * h :
                                                                         -x0 - inset * h,
                                                position);
                sensor.tangent = Eigen::Vector2d(0., 1.);
              }
            else
              {
                sensor.centre =
                  Eigen::Vector2d(x0 + position,
                                  sensor.wall == "bottom" ? inset * h : tank.height - inset * h);
                sensor.tangent = Eigen::Vector2d(1., 0.);
              }
            for (const Sensor &other : sensors)
              require(other.name != name, path, "distinct sensor names ('" + name + "' twice)");
            sensors.push_back(sensor);
          }
      }

      void run(const RunContext &context) override
      {
        const double wall = -0.5 * tank.length;
        const auto   particles = sph::generate_tank_particles<2>(
          tank, fluid,
          [&](const Eigen::Vector2d &p) { return p[0] < wall + a && p[1] < column_height; });
        sph::WeaklyCompressibleSPH<2> sph(fluid);
        sph.add_fluid(particles.fluid_positions, particles.fluid_densities,
                      particles.particle_mass);
        sph::DynamicBoundaryWall<2> tank_body("tank", particles.wall_positions,
                                              sph::RigidBodyState());
        tank_body.set_containment(particles.inner_box);
        tank_body.set_ghost_nodes(particles.wall_ghost_nodes);
        sph.add_wall_body(std::move(tank_body), particles.wall_densities,
                          particles.particle_mass);
        const double margin = 0.1 * tank.length;
        sph.set_domain(particles.inner_box.min().array() - margin,
                       particles.inner_box.max().array() + margin);
        sph.initialize(0.);

        std::vector<sph::PatchPressureProbe<2>> probes;
        std::vector<std::string>                probe_columns = {"time_s"};
        for (const Sensor &sensor : sensors)
          {
            probes.emplace_back(sensor.centre, sensor.tangent, Eigen::Vector2d::Zero(),
                                sensor.size, 0.5 * fluid.particle_spacing);
            probe_columns.push_back(sensor.name + "_Pa");
          }
        std::vector<double> peaks(sensors.size(), 0.);

        io::CsvWriter       front_csv(context.output_directory / "front.csv",
                                      {"time_s", "front_m"});
        io::CsvWriter       probes_csv(context.output_directory / "probes.csv", probe_columns);
        std::vector<double> times, fronts;
        const auto          loop = sph_scene::run_time_loop<2>(
          sph, end_time, output, context, "dam break", [&](const double t) {
            const double x = sph::surge_front_position(sph, 0, wall);
            front_csv.add_row({t, x});
            times.push_back(t);
            fronts.push_back(x);
            std::vector<double> row = {t};
            for (std::size_t k = 0; k < probes.size(); ++k)
              {
                row.push_back(probes[k].measure(sph));
                peaks[k] = std::max(peaks[k], row.back());
              }
            probes_csv.add_row(row);
          });
        front_csv.flush();
        probes_csv.flush();

        nlohmann::json summary    = sph_scene::common_summary(sph, loop);
        summary["column_width_m"]  = a;
        summary["column_height_m"] = column_height;
        summary["tank_length_m"]   = tank.length;
        summary["tank_height_m"]   = tank.height;
        // Martin and Moyce's table is their n² = 2 column; another height is another
        // experiment, so nothing is compared.
        const bool matches_table = std::abs(column_height / a - 2.) < 1e-6;
        summary["martin_moyce"]  = nullptr;
        if (matches_table)
          {
            const sph::MartinMoyceComparison mm =
              sph::compare_with_martin_moyce(times, fronts, a, physical_constants::gravity);
            summary["martin_moyce"] = {{"points_compared", mm.points_compared},
                                       {"mean_abs_front_error", mm.mean_abs_front_error},
                                       {"mean_front_error", mm.mean_front_error},
                                       {"max_abs_front_error", mm.max_abs_front_error},
                                       {"T", mm.T},
                                       {"front_Z", mm.Z},
                                       {"table_Z", mm.Z_table},
                                       {"front_error_Z", mm.dZ}};
            io::CsvWriter table(context.output_directory / "front_vs_martin_moyce.csv",
                                {"T", "time_s", "Z_table", "Z", "dZ"});
            for (std::size_t k = 0; k < mm.T.size(); ++k)
              table.add_row({mm.T[k], mm.t[k], mm.Z_table[k], mm.Z[k], mm.dZ[k]});
            table.flush();
          }
        nlohmann::json sensor_list = nlohmann::json::array();
        for (std::size_t k = 0; k < sensors.size(); ++k)
          sensor_list.push_back({{"name", sensors[k].name},
                                 {"wall", sensors[k].wall},
                                 {"position_m", {sensors[k].centre[0], 0., sensors[k].centre[1]}},
                                 {"size_m", sensors[k].size},
                                 {"peak_Pa", peaks[k]}});
        summary["pressure_sensors"] = sensor_list;
        io::write_json(context.output_directory / "summary.json", summary);
        sph_scene::write_report(
          context, "SPH dam break (2-D)",
          "Martin and Moyce (1952): column a = " + std::to_string(a) + " m wide and " +
            std::to_string(column_height) + " m high" +
            (matches_table ? " (their n^2 = 2 case; front_vs_martin_moyce.csv: the front "
                             "against their table, Z - Z_table > 0 ahead of the experiment)" :
                             " (not their n^2 = 2 column: not compared with their table)") +
            "; front.csv holds the surge front on the bed from the left wall, probes.csv the "
            "wall pressure sensors, particles.pvd the particles.",
          summary);
        if (!loop.completed)
          throw std::runtime_error("dam break stopped at t = " + std::to_string(loop.stop_time_s) +
                                   " s: " + loop.stop_reason);
      }

    private:
      struct Sensor
      {
        std::string     name, wall;
        Eigen::Vector2d centre, tangent; ///< tank frame (x, z), inset into the fluid
        double          size = 0;
      };
      double                a = 0, column_height = 0, end_time = 0, inset = 0;
      std::vector<Sensor>   sensors;
      sph::RectangularTank  tank;
      sph::FluidParameters  fluid;
      sph_scene::OutputSettings output;
    };
  } // namespace

  std::unique_ptr<Scene> create_sph_dam_break_scene()
  {
    return std::make_unique<SphDamBreakScene>();
  }
} // namespace seiche::app
