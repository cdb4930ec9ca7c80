#include "rig_output.h"

#include "sph_scene_common.h"

#include <seiche/base/von_mises.h>
#include <seiche/io/unstructured_vtu.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace seiche::app::platform_scene
{
  namespace
  {
    std::vector<std::string> loadcell_columns()
    {
      std::vector<std::string> columns = {"time_s", "F1_N", "F2_N", "F3_N", "F4_N"};
      for (unsigned i = 1; i <= 4; ++i)
        for (const char *q : {"F%ux_N", "F%uy_N", "F%uz_N", "M%ux_Nm", "M%uy_Nm", "M%uz_Nm"})
          {
            char name[16];
            std::snprintf(name, sizeof(name), q, i);
            columns.emplace_back(name);
          }
      for (const char *q : {"sum_Fx_N", "sum_Fy_N", "sum_Fz_N"})
        columns.emplace_back(q);
      return columns;
    }

    std::vector<std::string> probe_columns(const rig::ProbeLayout &probes)
    {
      std::vector<std::string> columns = {"time_s", "P1_Pa", "P2_Pa"};
      for (const sph::TankPoint &p : probes.pressure_probes)
        columns.push_back(p.name + "_Pa");
      return columns;
    }

    /// The wrench applied to the rig in each window, world frame; the 2-D slice has no side
    /// force, roll or yaw.
    template <int dim>
    std::vector<std::string> coupling_columns()
    {
      std::vector<std::string> columns = {"time_s",       "iterations",   "residual",
                                          "applied_Fx_N", "applied_Fz_N", "applied_My_Nm"};
      if (dim == 3)
        columns.insert(columns.end(), {"applied_Fy_N", "applied_Mx_Nm", "applied_Mz_Nm"});
      return columns;
    }

    std::vector<std::string> platform_columns()
    {
      std::vector<std::string> columns = {"time_s", "x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};
      for (unsigned i = 1; i <= 6; ++i)
        columns.push_back("L" + std::to_string(i) + "_m");
      for (unsigned i = 1; i <= 6; ++i)
        columns.push_back("P" + std::to_string(i) + "_N");
      for (const char *q : {"energy_J", "constraint_violation", "newton_iterations"})
        columns.emplace_back(q);
      return columns;
    }

    /// The bodies as points (frame origins) with their axes, for ParaView glyphs.
    io::PointCloud rig_cloud(const mbd::MultibodySystem &system)
    {
      io::PointCloud              cloud;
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

    std::string numbered(const std::string &stem, const unsigned i)
    {
      std::ostringstream name;
      name << stem << std::setw(5) << std::setfill('0') << i << ".vtu";
      return name.str();
    }
  } // namespace

  RigFilesWriter::RigFilesWriter(const std::filesystem::path &out, const RigOutputSettings &settings,
                                 const bool with_stress)
    : out(out)
    , settings(settings)
    , cells_csv(out / "loadcells.csv", loadcell_columns())
    , platform_csv(out / "platform.csv", platform_columns())
  {
    if (with_stress)
      hotspots_csv.emplace(out / "hotspots.csv",
                           std::vector<std::string>{"time_s", "vm1_Pa", "vm2_Pa", "vm3_Pa", "vm4_Pa"});
    if (settings.rig_vtu_interval > 0)
      {
        std::filesystem::create_directories(out / "rig");
        rig_pvd = std::make_unique<io::PvdCollection>(out / "rig.pvd");
      }
  }

  void RigFilesWriter::sample(const rig::RigSample &s)
  {
    if (s.t < next_row - 1e-9)
      return;
    next_row += settings.series_interval;
    std::vector<double> row = {s.t, s.axial[0], s.axial[1], s.axial[2], s.axial[3]};
    Eigen::Vector3d     sum = Eigen::Vector3d::Zero();
    for (const auto &w : s.wrench)
      {
        row.insert(row.end(), {w.force.x(), w.force.y(), w.force.z(), w.moment.x(), w.moment.y(),
                               w.moment.z()});
        sum += w.force;
      }
    row.insert(row.end(), {sum.x(), sum.y(), sum.z()});
    cells_csv.add_row(row);

    const Eigen::Vector3d &p = s.plate_position, &a = s.plate_roll_pitch_yaw;
    std::vector<double>    prow = {s.t, p.x(), p.y(), p.z(), a.x(), a.y(), a.z()};
    prow.insert(prow.end(), s.leg_lengths.begin(), s.leg_lengths.end());
    prow.insert(prow.end(), s.actuator_forces.begin(), s.actuator_forces.end());
    prow.insert(prow.end(), {s.energy, s.constraint_violation, double(s.newton_iterations)});
    platform_csv.add_row(prow);

    if (hotspots_csv)
      hotspots_csv->add_row({s.t, s.von_mises[0], s.von_mises[1], s.von_mises[2], s.von_mises[3]});
  }

  void RigFilesWriter::state(const double t, const mbd::MultibodySystem &system)
  {
    if (!rig_pvd || t < next_vtu - 1e-9)
      return;
    next_vtu += settings.rig_vtu_interval;
    const std::filesystem::path file = out / "rig" / numbered("rig_", vtu_count++);
    io::write_point_cloud_vtu(file, rig_cloud(system));
    rig_pvd->add(t, file);
  }

  void RigFilesWriter::finish()
  {
    cells_csv.flush();
    platform_csv.flush();
    if (hotspots_csv)
      hotspots_csv->flush();
  }

  template <int dim>
  FluidFilesWriter<dim>::FluidFilesWriter(const std::filesystem::path &out,
                                          const RigOutputSettings &settings, const bool with_stress,
                                          const double particle_interval, const rig::ProbeLayout &probes)
    : out(out)
    , rig_files(out, settings, with_stress)
    , probe_interval(settings.series_interval)
    , particle_interval(particle_interval)
    , probes_csv(out / "probes.csv", probe_columns(probes))
    , force_csv(out / "tank_force.csv", {"time_s", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"})
    , coupling_csv(out / "coupling.csv", coupling_columns<dim>())
    , next_particles(particle_interval)
  {
    if (!probes.wave_gauges.empty())
      {
        std::vector<std::string> columns = {"time_s"};
        for (const sph::TankPoint &g : probes.wave_gauges)
          columns.push_back(g.name + "_m");
        elevation_csv = std::make_unique<io::CsvWriter>(out / "elevation.csv", columns);
      }
    if (particle_interval > 0)
      {
        std::filesystem::create_directories(out / "particles");
        particles_pvd = std::make_unique<io::PvdCollection>(out / "particles.pvd");
      }
  }

  template <int dim>
  void FluidFilesWriter<dim>::sample(const rig::RigSample &s)
  {
    rig_files.sample(s);
    if (s.t < next_probe - 1e-9)
      return;
    next_probe += probe_interval;
    std::vector<double> row = {s.t, s.p1, s.p2};
    row.insert(row.end(), s.pressures.begin(), s.pressures.end());
    probes_csv.add_row(row);
    if (elevation_csv)
      {
        std::vector<double> eta = {s.t};
        eta.insert(eta.end(), s.elevations.begin(), s.elevations.end());
        elevation_csv->add_row(eta);
      }
  }

  template <int dim>
  void FluidFilesWriter<dim>::state(const double t, const mbd::MultibodySystem &system)
  {
    rig_files.state(t, system);
  }

  template <int dim>
  void FluidFilesWriter<dim>::window(const coupling::WindowReport          &w,
                                     const sph::WeaklyCompressibleSPH<dim> &fluid)
  {
    const sph::Wrench &f = w.returned;
    force_csv.add_row({w.end, f.force.x(), f.force.y(), f.force.z(), f.moment.x(), f.moment.y(),
                       f.moment.z()});
    std::vector<double> row = {w.end, double(w.iterations), w.residual, w.applied.force.x(),
                               w.applied.force.z(), w.applied.moment.y()};
    if constexpr (dim == 3)
      row.insert(row.end(), {w.applied.force.y(), w.applied.moment.x(), w.applied.moment.z()});
    coupling_csv.add_row(row);
    if (particles_pvd && w.end >= next_particles - 1e-9)
      {
        const std::filesystem::path file = out / "particles" / numbered("particles_", particle_count++);
        sph_scene::write_particles(fluid, file);
        particles_pvd->add(w.end, file);
        next_particles += particle_interval;
      }
  }

  template <int dim>
  void FluidFilesWriter<dim>::finish()
  {
    rig_files.finish();
    probes_csv.flush();
    if (elevation_csv)
      elevation_csv->flush();
    force_csv.flush();
    coupling_csv.flush();
  }

  namespace
  {
    /// Von Mises stress at the four vertices of every cell under coordinates q, exact (not
    /// averaged over the cells at a vertex), as the hot spots take it: the quadratic
    /// tetrahedron's displacement u = Σ N_n u_n on straight cells, whose shape-function
    /// gradients at vertex i are 3 ∇λ_i (vertex i), −∇λ_j (vertex j ≠ i), 4 ∇λ_b (edge i–b)
    /// and 0 (edges away from i), with λ the barycentric coordinates; then Hooke's law.
    std::vector<double> cell_vertex_von_mises(const io::SuperelementData &se,
                                              const Eigen::VectorXd      &q)
    {
      static const int      edges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};
      const Eigen::VectorXd u  = se.field_displacement_modes * q;
      const Eigen::VectorXd ue = se.field_edge_displacement_modes * q;
      std::vector<double>   vm;
      vm.reserve(4 * se.field_cells.rows());
      for (Eigen::Index c = 0; c < se.field_cells.rows(); ++c)
        {
          const auto      vertex = [&](int j) { return se.field_cells(c, j); };
          Eigen::Matrix3d J;
          for (int k = 1; k < 4; ++k)
            J.col(k - 1) = (se.field_points.row(vertex(k)) - se.field_points.row(vertex(0))).transpose();
          const Eigen::Matrix3d           J_inv = J.inverse();
          std::array<Eigen::Vector3d, 4> grad;
          for (int k = 1; k < 4; ++k)
            grad[k] = J_inv.row(k - 1).transpose();
          grad[0] = -(grad[1] + grad[2] + grad[3]);
          for (int i = 0; i < 4; ++i)
            {
              Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
              for (int j = 0; j < 4; ++j)
                G += u.segment<3>(3 * vertex(j)) * ((i == j ? 3.0 : -1.0) * grad[j]).transpose();
              for (int e = 0; e < 6; ++e)
                if (edges[e][0] == i || edges[e][1] == i)
                  G += 4 * ue.segment<3>(3 * se.field_cell_edges(c, e)) *
                       grad[edges[e][0] == i ? edges[e][1] : edges[e][0]].transpose();
              const Eigen::Matrix3d eps = 0.5 * (G + G.transpose());
              const double          l = se.field_lame_lambda * eps.trace(), m2 = 2 * se.field_lame_mu;
              const std::array<double, 6> sigma{{l + m2 * eps(0, 0), l + m2 * eps(1, 1),
                                                 l + m2 * eps(2, 2), m2 * eps(1, 2),
                                                 m2 * eps(0, 2), m2 * eps(0, 1)}};
              vm.push_back(base::von_mises(sigma));
            }
        }
      return vm;
    }
  } // namespace

  void write_peak_cell(const io::SuperelementData &se, const rig::RunResult &r,
                       const std::filesystem::path &file)
  {
    if (r.peak_q.size() == 0 || se.field_points.rows() == 0)
      return;
    const Eigen::Index    n     = se.field_points.rows();
    const Eigen::VectorXd u     = se.field_displacement_modes * r.peak_q;
    const Eigen::VectorXd sigma = se.field_stress_modes * r.peak_q;
    const Eigen::Vector3d origin = se.interface_positions.row(0).transpose();
    io::UnstructuredGrid  grid;
    grid.points.resize(n, 3);
    grid.cells = se.field_cells;
    io::UnstructuredGrid::Field disp{"displacement_m", 3, {}}, vm{"von_mises_Pa", 1, {}};
    for (Eigen::Index v = 0; v < n; ++v)
      {
        grid.points.row(v) =
          (r.peak_position + r.peak_rotation * (se.field_points.row(v).transpose() - origin)).transpose();
        const Eigen::Vector3d d = r.peak_rotation * u.segment<3>(3 * v);
        disp.values.insert(disp.values.end(), d.data(), d.data() + 3);
        vm.values.push_back(base::von_mises(sigma.segment<6>(6 * v)));
      }
    grid.point_data = {disp, vm};
    if (se.field_in_load_introduction.rows() == n)
      grid.point_data.push_back(
        {"in_load_introduction", 1,
         std::vector<double>(se.field_in_load_introduction.data(),
                             se.field_in_load_introduction.data() + n)});
    if (se.field_cell_edges.rows() == se.field_cells.rows())
      {
        io::UnstructuredGrid::Field at_vertices{"von_mises_at_vertices_Pa", 4,
                                                cell_vertex_von_mises(se, r.peak_q)},
          largest{"von_mises_max_Pa", 1, {}};
        for (std::size_t c = 0; c < at_vertices.values.size(); c += 4)
          largest.values.push_back(*std::max_element(at_vertices.values.begin() + c,
                                                     at_vertices.values.begin() + c + 4));
        grid.cell_data = {at_vertices, largest};
      }
    io::write_unstructured_vtu(file, grid);
  }

  template class FluidFilesWriter<2>;
  template class FluidFilesWriter<3>;
} // namespace seiche::app::platform_scene
