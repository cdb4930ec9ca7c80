// Scene "platform, solid filler": the rig on the 6-DOF platform with a rigid cargo block of
// water's density fixed in the tank (the paper's "solid" case), swayed after a rest with the
// C² ramp. The multibody module takes plain structs; this file translates the .prm, validates
// it before any work, runs the integrator from static equilibrium and writes the load-cell
// forces, hot-spot stresses (flexible cells, through the superelement's stress modes),
// ParaView files of the rig and of the most-stressed cell at its peak, summary.json and report.md.
#include "platform_parameters.h"

#include <seiche/app/parameter_parsing.h>
#include <seiche/app/scene.h>
#include <seiche/app/scenes.h>
#include <seiche/io/csv_writer.h>
#include <seiche/io/markdown_report.h>
#include <seiche/io/point_cloud_vtu.h>
#include <seiche/io/progress_display.h>
#include <seiche/io/summary_json.h>
#include <seiche/io/superelement_file.h>
#include <seiche/mbd/generalized_alpha_integrator.h>
#include <seiche/mbd/platform_rig.h>
#include <seiche/mbd/static_equilibrium.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>
#include <stdexcept>

namespace seiche::app
{
  namespace
  {
    using io::format_number;

    struct Config
    {
      std::string                      motion_type;
      std::vector<mbd::HarmonicMotion::Term> terms;
      std::filesystem::path            table_file;
      double                           period = 1.12, rest = 1.0, ramp_periods = 1.0;
      double                           n_periods = 5;
      mbd::RigParameters               rig;
      bool                             flexible = false;
      std::filesystem::path            superelement_file;
      double                           yield = 215e6;
      mbd::IntegratorSettings          integrator;
      double                           output_interval = 5e-3;
      double                           vtu_interval    = 0.05;

      double end_time() const { return rest + (ramp_periods + n_periods) * period; }
    };

    std::shared_ptr<const mbd::PlatformMotion> make_motion(const Config &c)
    {
      if (c.motion_type == "table")
        return std::make_shared<mbd::TabulatedMotion>(c.table_file);
      return std::make_shared<mbd::HarmonicMotion>(c.terms, c.rest, c.ramp_periods * c.period);
    }

    using platform_scene::parse_array;
    using platform_scene::parse_eigen3;
    using platform_scene::require;

    class PlatformSolidScene : public Scene
    {
    public:
      void declare_parameters(dealii::ParameterHandler &prm) const override;
      void parse_parameters(dealii::ParameterHandler &prm, const RunContext &context) override;
      void run(const RunContext &context) override;

    private:
      Config                                      config;
      std::shared_ptr<const io::SuperelementData> superelement;
    };

    void PlatformSolidScene::declare_parameters(dealii::ParameterHandler &prm) const
    {
      using dealii::Patterns::Anything;
      using dealii::Patterns::Double;
      using dealii::Patterns::Selection;
      prm.enter_subsection("Motion");
      prm.declare_entry("Type", "sway", Selection("sway|harmonic|table"),
                        "sway: x = A sin(2π(t − t₀)/T) (the paper's); harmonic: sums of sines "
                        "of any of the six motions; table: a file of poses.");
      prm.declare_entry("Amplitude", "0.087", Double(0), "Sway amplitude A (m).");
      prm.declare_entry("Period", "1.12", Double(0),
                        "Sway period T (s); also the period for ramp, duration and t/T.");
      prm.declare_entry("Rest time", "1.0", Double(0), "t₀: time at rest before the motion (s).");
      prm.declare_entry("Ramp periods", "1", Double(0),
                        "Length of the C² amplitude ramp in periods; 0 reproduces the paper's "
                        "abrupt start (velocity jump, for comparison only).");
      prm.declare_entry("Periods", "5", Double(0), "Full periods simulated after the ramp.");
      prm.declare_entry("Harmonic terms", "", Anything(),
                        "Type = harmonic: 'dof: amplitude, period, phase' items separated by "
                        "';', dof one of x y z (m) roll pitch yaw (rad), phase in rad.");
      prm.declare_entry("Table file", "", Anything(),
                        "Type = table: rows 'time x y z roll pitch yaw' (s, m, rad), relative "
                        "to this file's folder; interpolated linearly.");
      prm.leave_subsection();

      platform_scene::declare_platform_parameters(prm);

      prm.enter_subsection("Rig");
      platform_scene::declare_rig_structure(prm);
      prm.declare_entry("Fill depth", "0.40125", Double(0), "Depth of the solid filler (m).");
      prm.declare_entry("Filler density", "1000", Double(0), "Water's density (kg/m³).");
      prm.leave_subsection();

      prm.enter_subsection("Load cells");
      prm.declare_entry("Model", "rigid", Selection("rigid|superelement"),
                        "rigid: rigid cells on bushings, no stresses (the reduction is skipped); "
                        "superelement: flexible cells from a Craig–Bampton file.");
      prm.declare_entry("Superelement file", "", Anything(),
                        "Model = superelement: the HDF5 file of the load-cell reduction scene.");
      prm.declare_entry("Damping ratio", "0.02", Double(0, 1),
                        "Stiffness-proportional damping of the cell at its first mode.");
      prm.declare_entry("Rigid cell mass", "0.35", Double(0), "kg.");
      prm.declare_entry("Rigid cell size", "0.0508, 0.0127, 0.0762", Anything(),
                        "Outer size, load axis last (m).");
      prm.declare_entry("Yield strength", "215e6", Double(0), "Pa (304 stainless).");
      prm.declare_entry("Bushing stiffness", "1e9, 1e7", Anything(),
                        "Translational (N/m) and rotational (N m/rad): stiff enough to act as "
                        "nearly fixed, as in the paper.");
      prm.declare_entry("Bushing damping", "2e4, 2e2", Anything(),
                        "Translational (N s/m) and rotational (N m s/rad).");
      prm.leave_subsection();

      prm.enter_subsection("Integrator");
      prm.declare_entry("Time step", "2e-3", Double(0), "Fixed step (s); 1e-3 to compare with coupled runs.");
      prm.declare_entry("Rho infinity", "0.8", Double(0, 1),
                        "Generalized-α spectral radius at infinite frequency (1: no damping).");
      prm.declare_entry("Output interval", "0.005", Double(0), "CSV rows every ... s.");
      prm.declare_entry("VTU interval", "0.05", Double(0), "Rig snapshots every ... s (0: none).");
      prm.leave_subsection();
    }

    void PlatformSolidScene::parse_parameters(dealii::ParameterHandler &prm,
                                              const RunContext         &context)
    {
      Config c;
      prm.enter_subsection("Motion");
      c.motion_type  = prm.get("Type");
      c.period       = prm.get_double("Period");
      c.rest         = prm.get_double("Rest time");
      c.ramp_periods = prm.get_double("Ramp periods");
      c.n_periods    = prm.get_double("Periods");
      require(c.period > 0, "Motion/Period", "a period > 0 s");
      require(c.n_periods > 0, "Motion/Periods", "a number of periods > 0");
      if (c.motion_type == "sway")
        c.terms = {{0, prm.get_double("Amplitude"), c.period, 0.0}};
      else if (c.motion_type == "harmonic")
        {
          const std::vector<std::string> dofs = {"x", "y", "z", "roll", "pitch", "yaw"};
          for (const auto &[name, values] :
               parse_named_lists(prm.get("Harmonic terms"), "Motion/Harmonic terms"))
            {
              const auto it = std::find(dofs.begin(), dofs.end(), name);
              require(it != dofs.end(), "Motion/Harmonic terms",
                      "dof names x y z roll pitch yaw, not '" + name + "'");
              require(values.size() == 3, "Motion/Harmonic terms",
                      "'" + name + ": amplitude, period, phase'");
              mbd::HarmonicMotion::Term t;
              t.dof = static_cast<unsigned>(it - dofs.begin());
              const std::vector<double> v =
                parse_numbers(values[0] + "," + values[1] + "," + values[2],
                              "Motion/Harmonic terms", 3, 3);
              t.amplitude = v[0];
              t.period    = v[1];
              t.phase     = v[2];
              require(t.period > 0, "Motion/Harmonic terms", "periods > 0");
              c.terms.push_back(t);
            }
          require(!c.terms.empty(), "Motion/Harmonic terms", "at least one term");
        }
      else
        {
          require(!prm.get("Table file").empty(), "Motion/Table file", "a file for Type = table");
          c.table_file = context.resolve(prm.get("Table file"));
        }
      prm.leave_subsection();

      c.rig.platform = platform_scene::parse_platform_parameters(prm);

      prm.enter_subsection("Rig");
      platform_scene::parse_rig_structure(prm, c.rig);
      c.rig.fill_depth     = prm.get_double("Fill depth");
      c.rig.cargo_density  = prm.get_double("Filler density");
      c.rig.with_cargo     = true;
      require(c.rig.fill_depth > 0 && c.rig.fill_depth <= c.rig.tank_inner.z(), "Rig/Fill depth",
              "a depth in (0, inner tank height]");
      prm.leave_subsection();

      prm.enter_subsection("Load cells");
      c.superelement_file = platform_scene::superelement_file(prm, context);
      c.flexible          = !c.superelement_file.empty();
      c.rig.cell_damping_ratio = prm.get_double("Damping ratio");
      c.rig.cell_mass          = prm.get_double("Rigid cell mass");
      c.rig.cell_size = parse_eigen3(prm.get("Rigid cell size"), "Load cells/Rigid cell size");
      c.yield         = prm.get_double("Yield strength");
      require(c.yield > 0, "Load cells/Yield strength", "a stress > 0 Pa");
      const auto k = parse_array<2>(prm.get("Bushing stiffness"), "Load cells/Bushing stiffness");
      const auto d = parse_array<2>(prm.get("Bushing damping"), "Load cells/Bushing damping");
      require(k[0] > 0 && k[1] > 0, "Load cells/Bushing stiffness", "stiffnesses > 0");
      require(d[0] >= 0 && d[1] >= 0, "Load cells/Bushing damping", "dampings >= 0");
      c.rig.bushing = mbd::BushingProperties::isotropic(k[0], k[1], d[0], d[1]);
      prm.leave_subsection();

      prm.enter_subsection("Integrator");
      c.integrator.time_step    = prm.get_double("Time step");
      c.integrator.rho_infinity = prm.get_double("Rho infinity");
      c.output_interval         = prm.get_double("Output interval");
      c.vtu_interval            = prm.get_double("VTU interval");
      require(c.integrator.time_step > 0 && c.integrator.time_step <= 0.01 * c.period,
              "Integrator/Time step", "a step in (0, T/100]");
      require(c.output_interval >= c.integrator.time_step, "Integrator/Output interval",
              "an interval >= the time step");
      prm.leave_subsection();

      // The motion must be readable and reachable before any work is done.
      const auto motion = make_motion(c);
      const double dt_check = std::min(0.01, 0.01 * c.period);
      for (double t = 0; t <= c.end_time(); t += dt_check)
        mbd::check_stroke(c.rig.platform.geometry,
                          mbd::inverse_kinematics(c.rig.platform.geometry,
                                                  mbd::apply_offset(c.rig.platform.geometry.home(),
                                                                    motion->offset(t))),
                          t);
      if (c.flexible)
        superelement = std::make_shared<io::SuperelementData>(
          io::read_superelement_file(c.superelement_file, io::FullField::read));
      config = c;
    }

    /// The rigid bodies as points (frame origins) with their axes, for ParaView glyphs.
    io::PointCloud rig_cloud(const mbd::MultibodySystem &system)
    {
      io::PointCloud cloud;
      io::PointCloud::ScalarField id{"body", {}}, mass{"mass_kg", {}};
      io::PointCloud::VectorField ax{"axis_x", {}}, ay{"axis_y", {}}, az{"axis_z", {}};
      for (std::size_t b = 0; b < system.bodies().size(); ++b)
        {
          const mbd::Body      &body = *system.bodies()[b];
          const Eigen::Matrix3d R    = body.configuration.orientation.toRotationMatrix();
          const Eigen::Vector3d x    = body.configuration.position;
          cloud.positions.push_back({{x.x(), x.y(), x.z()}});
          id.values.push_back(static_cast<double>(b));
          mass.values.push_back(body.total_mass());
          ax.values.push_back({{R(0, 0), R(1, 0), R(2, 0)}});
          ay.values.push_back({{R(0, 1), R(1, 1), R(2, 1)}});
          az.values.push_back({{R(0, 2), R(1, 2), R(2, 2)}});
        }
      cloud.scalars = {id, mass};
      cloud.vectors = {ax, ay, az};
      return cloud;
    }

    void PlatformSolidScene::run(const RunContext &context)
    {
      const auto    wall_start = std::chrono::steady_clock::now();
      const clock_t cpu_start  = std::clock();
      const auto &c          = config;
      const auto &out        = context.output_directory;

      mbd::MultibodySystem system;
      mbd::RigParameters   rig_parameters = c.rig;
      rig_parameters.superelement         = superelement;
      mbd::PlatformRig rig(system, rig_parameters, make_motion(c));
      mbd::StewartPlatform &platform = rig.platform();
      mbd::solve_static_equilibrium(system, 0.0);
      mbd::GeneralizedAlphaIntegrator integrator(system, c.integrator);
      integrator.initialize(0.0);

      std::vector<std::string> cell_columns = {"time_s", "F1_N", "F2_N", "F3_N", "F4_N"};
      for (unsigned i = 1; i <= 4; ++i)
        for (const char *q : {"F%ux_N", "F%uy_N", "F%uz_N", "M%ux_Nm", "M%uy_Nm", "M%uz_Nm"})
          {
            char name[16];
            std::snprintf(name, sizeof(name), q, i);
            cell_columns.emplace_back(name);
          }
      for (const char *q : {"sum_Fx_N", "sum_Fy_N", "sum_Fz_N"})
        cell_columns.emplace_back(q);
      io::CsvWriter cells_csv(out / "loadcells.csv", cell_columns);

      std::vector<std::string> platform_columns = {"time_s", "x_m", "y_m", "z_m",
                                                   "roll_rad", "pitch_rad", "yaw_rad"};
      for (unsigned i = 1; i <= 6; ++i)
        platform_columns.push_back("L" + std::to_string(i) + "_m");
      for (unsigned i = 1; i <= 6; ++i)
        platform_columns.push_back("P" + std::to_string(i) + "_N");
      for (const char *q : {"energy_J", "constraint_violation", "newton_iterations"})
        platform_columns.emplace_back(q);
      io::CsvWriter platform_csv(out / "platform.csv", platform_columns);

      std::optional<io::CsvWriter> hotspots_csv;
      if (superelement)
        hotspots_csv.emplace(out / "hotspots.csv",
                             std::vector<std::string>{"time_s", "vm1_Pa", "vm2_Pa", "vm3_Pa", "vm4_Pa"});

      io::PvdCollection rig_pvd(out / "rig.pvd");
      unsigned          vtu_index = 0;
      const auto        write_vtu = [&](const double t) {
        char name[32];
        std::snprintf(name, sizeof(name), "rig_%05u.vtu", vtu_index++);
        io::write_point_cloud_vtu(out / name, rig_cloud(system));
        rig_pvd.add(t, out / name);
      };

      double          max_violation = 0;
      double          peak_vm = 0, peak_vm_time = 0;
      unsigned        peak_vm_cell = 0;
      Eigen::VectorXd peak_q;
      Eigen::Vector3d peak_cell_position = Eigen::Vector3d::Zero();
      Eigen::Matrix3d peak_cell_rotation = Eigen::Matrix3d::Identity();
      double          peak_force = 0, peak_force_time = 0;
      unsigned        peak_force_cell = 0;

      const auto write_rows = [&](const double t) {
        std::vector<double> row = {t};
        for (unsigned i = 0; i < 4; ++i)
          row.push_back(rig.cell_axial_force(i));
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (unsigned i = 0; i < 4; ++i)
          {
            const mbd::Wrench w = rig.cell_wrench_on_jig(i);
            row.insert(row.end(), {w.force.x(), w.force.y(), w.force.z(), w.moment.x(),
                                   w.moment.y(), w.moment.z()});
            sum += w.force;
          }
        row.insert(row.end(), {sum.x(), sum.y(), sum.z()});
        cells_csv.add_row(row);

        const mbd::PlatformPose pose = platform.pose();
        const Eigen::Matrix3d   R    = pose.orientation.toRotationMatrix();
        const Eigen::Vector3d   p    = platform.top_plate().configuration.position;
        std::vector<double>     prow = {t, p.x(), p.y(), p.z(), std::atan2(R(2, 1), R(2, 2)),
                                    -std::asin(std::clamp(R(2, 0), -1.0, 1.0)),
                                    std::atan2(R(1, 0), R(0, 0))};
        for (const double l : platform.leg_lengths())
          prow.push_back(l);
        for (const double f : platform.actuator_forces(system, integrator.lagrange_multipliers()))
          prow.push_back(f);
        prow.insert(prow.end(), {system.energy().total(), integrator.last_step().constraint_violation,
                                 static_cast<double>(integrator.last_step().iterations)});
        platform_csv.add_row(prow);

        if (hotspots_csv)
          {
            std::vector<double> hrow = {t};
            for (unsigned i = 0; i < 4; ++i)
              hrow.push_back(rig.flexible_cell(i)->max_hotspot_von_mises());
            hotspots_csv->add_row(hrow);
          }
      };

      const double  h     = c.integrator.time_step;
      const double  t_end = c.end_time();
      double        next_output = c.output_interval, next_vtu = c.vtu_interval;
      unsigned long step = 0;
      write_rows(0.0);
      if (c.vtu_interval > 0)
        write_vtu(0.0);
      io::ProgressDisplay progress("platform, solid filler", 0.0, t_end);
      while (integrator.time() < t_end - 0.5 * h)
        {
          integrator.step();
          ++step;
          const double t = integrator.time();
          max_violation  = std::max(max_violation, integrator.last_step().constraint_violation);
          for (unsigned i = 0; i < 4; ++i)
            {
              const double f = std::abs(rig.cell_axial_force(i));
              if (f > peak_force)
                {
                  peak_force      = f;
                  peak_force_time = t;
                  peak_force_cell = i;
                }
              if (const mbd::FlexibleBody *cell = rig.flexible_cell(i))
                {
                  const double vm = cell->max_hotspot_von_mises();
                  if (vm > peak_vm)
                    {
                      peak_vm            = vm;
                      peak_vm_time       = t;
                      peak_vm_cell       = i;
                      peak_q             = cell->craig_bampton_coordinates();
                      peak_cell_position = cell->configuration.position;
                      peak_cell_rotation = cell->configuration.orientation.toRotationMatrix();
                    }
                }
            }
          if (t >= next_output - 1e-9 * h)
            {
              write_rows(t);
              next_output += c.output_interval;
            }
          if (c.vtu_interval > 0 && t >= next_vtu - 1e-9 * h)
            {
              write_vtu(t);
              next_vtu += c.vtu_interval;
            }
          progress.update(t, step, h);
        }
      progress.finish(integrator.time(), step);
      cells_csv.flush();
      platform_csv.flush();
      if (hotspots_csv)
        hotspots_csv->flush();

      // The most-stressed cell at its peak, full field from the superelement's vertex modes.
      if (superelement && peak_q.size() > 0 && superelement->field_points.rows() > 0)
        {
          const auto     &se = *superelement;
          io::PointCloud  cloud;
          const Eigen::VectorXd u     = se.field_displacement_modes * peak_q;
          const Eigen::VectorXd sigma = se.field_stress_modes * peak_q;
          io::PointCloud::ScalarField vm{"von_mises_Pa", {}};
          io::PointCloud::VectorField disp{"displacement_m", {}};
          const Eigen::Vector3d origin = se.interface_positions.row(0).transpose();
          for (Eigen::Index v = 0; v < se.field_points.rows(); ++v)
            {
              const Eigen::Vector3d local = se.field_points.row(v).transpose() - origin;
              const Eigen::Vector3d x     = peak_cell_position + peak_cell_rotation * local;
              cloud.positions.push_back({{x.x(), x.y(), x.z()}});
              vm.values.push_back(mbd::von_mises(sigma.segment<6>(6 * v)));
              disp.values.push_back({{u(3 * v), u(3 * v + 1), u(3 * v + 2)}});
            }
          cloud.scalars = {vm};
          cloud.vectors = {disp};
          io::write_point_cloud_vtu(out / "peak_cell.vtu", cloud);
        }

      const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const double   t_sim = integrator.time();
      const double   cpu   = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      nlohmann::json j;
      const auto     over_T = [&](const double t) { return (t - c.rest) / c.period; };
      if (superelement)
        {
          j["peak_von_mises_Pa"] = peak_vm;
          j["peak_cell"]         = mbd::PlatformRig::cell_names[peak_vm_cell];
          j["peak_time_s"]       = peak_vm_time;
          j["peak_time_over_T"]  = over_T(peak_vm_time);
          j["utilization"]       = peak_vm / c.yield;
        }
      else
        {
          // Rigid cells carry no stress: the figures are absent, not zero.
          for (const char *key : {"peak_von_mises_Pa", "peak_cell", "peak_time_s",
                                  "peak_time_over_T", "utilization"})
            j[key] = nullptr;
        }
      j["simulated_time_s"]         = t_sim;
      j["wall_time_s"]              = wall;
      j["real_time_factor"]         = t_sim / wall;
      j["cpu_time_s"]               = cpu;
      j["total_mass_kg"]            = rig.supported_mass();
      j["motion_start_s"]           = c.rest;
      j["period_s"]                 = c.period;
      j["ramp_periods"]             = c.ramp_periods;
      j["cell_model"]               = superelement ? "superelement" : "rigid";
      j["peak_axial_force_N"]       = peak_force;
      j["peak_axial_force_cell"]    = mbd::PlatformRig::cell_names[peak_force_cell];
      j["peak_axial_force_time_s"]  = peak_force_time;
      j["static_axial_force_N"]     = -0.25 * rig.supported_mass() * 9.81;
      j["time_step_s"]              = h;
      j["rho_infinity"]             = c.integrator.rho_infinity;
      j["max_constraint_violation"] = max_violation;
      j["yield_strength_Pa"]        = c.yield;
      io::write_json(out / "summary.json", j);

      io::MarkdownReport report;
      report.heading(1, "Platform with solid filler");
      report.paragraph("Rig on the 6-DOF platform, cargo a rigid block of " +
                       format_number(c.rig.cargo_density) + " kg/m³ filling " +
                       format_number(c.rig.fill_depth) + " m of the tank; motion '" + c.motion_type +
                       "' after " + format_number(c.rest) + " s at rest with a " +
                       format_number(c.ramp_periods) + "-period C² ramp, T = " +
                       format_number(c.period) + " s. Load cells: " +
                       (superelement ? "flexible (Craig–Bampton superelement, " +
                                         std::to_string(superelement->n_modes()) + " modes)"
                                     : std::string("rigid on bushings (no stresses)")) + ".");
      std::vector<std::vector<std::string>> rows = {
        {"mass on the cells (jig, tank, cargo)", format_number(rig.supported_mass()) + " kg"},
        {"peak axial force", format_number(peak_force) + " N (" +
                               mbd::PlatformRig::cell_names[peak_force_cell] + ", t/T = " +
                               format_number(over_T(peak_force_time)) + ")"},
        {"static axial force per cell", format_number(0.25 * rig.supported_mass() * 9.81) + " N"},
        {"simulated / wall time", format_number(t_sim) + " s / " + format_number(wall) + " s (" +
                                    format_number(t_sim / wall) + "× real time; CPU " +
                                    format_number(cpu) + " s)"},
        {"time step, ρ∞", format_number(h) + " s, " + format_number(c.integrator.rho_infinity)},
        {"max constraint violation", format_number(max_violation) + " m"}};
      if (superelement)
        {
          rows.insert(rows.begin() + 1,
                      {"peak von Mises", format_number(peak_vm / 1e6) + " MPa (" +
                                           mbd::PlatformRig::cell_names[peak_vm_cell] +
                                           ", t/T = " + format_number(over_T(peak_vm_time)) + ")"});
          rows.insert(rows.begin() + 2,
                      {"utilisation of yield", format_number(peak_vm / c.yield) + " of " +
                                                 format_number(c.yield / 1e6) + " MPa"});
        }
      report.table({"quantity", "value"}, rows);
      report.paragraph("Files: loadcells.csv (axial forces, tension positive, and wrenches on "
                       "the jig), platform.csv (top-plate pose, leg lengths and forces, energy, "
                       "constraint violation), " +
                       std::string(superelement ? "hotspots.csv, peak_cell.vtu, " : "") +
                       "rig.pvd (bodies over time), summary.json.");
      report.write(out / "report.md");
      std::cout << "peak axial force " << peak_force << " N; "
                << (superelement ? "peak von Mises " + format_number(peak_vm / 1e6) + " MPa; "
                                 : std::string())
                << t_sim / wall << "x real time" << std::endl;
    }
  } // namespace

  std::unique_ptr<Scene> create_platform_solid_scene()
  {
    return std::make_unique<PlatformSolidScene>();
  }
} // namespace seiche::app
