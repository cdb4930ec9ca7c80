// The files of the platform scenes, written from what the rig module's runs report through
// their observers: loadcells.csv, hotspots.csv, platform.csv and rig.pvd for both runs;
// probes.csv, tank_force.csv, coupling.csv and particles.pvd for the coupled run; and the
// most-stressed flexible cell at its peak (peak_cell.vtu).
#pragma once

#include <seiche/io/csv_writer.h>
#include <seiche/io/point_cloud_vtu.h>
#include <seiche/io/superelement_data.h>
#include <seiche/rig/fluid_run.h>

#include <filesystem>
#include <memory>
#include <optional>

namespace seiche::app::platform_scene
{
  struct RigOutputSettings
  {
    double series_interval = 5e-3; ///< CSV rows every ... s (a row at t = 0 first)
    double rig_vtu_interval = 0.05; ///< rig snapshots every ... s; 0: none
  };

  /// The rig's series and snapshots in folder `out`.
  class RigFilesWriter : public rig::RigObserver
  {
  public:
    RigFilesWriter(const std::filesystem::path &out, const RigOutputSettings &settings,
                   bool with_stress);
    void sample(const rig::RigSample &s) override;
    void state(double t, const mbd::MultibodySystem &system) override;
    void finish() override;

  private:
    std::filesystem::path          out;
    RigOutputSettings              settings;
    io::CsvWriter                  cells_csv, platform_csv;
    std::optional<io::CsvWriter>   hotspots_csv;
    std::unique_ptr<io::PvdCollection> rig_pvd;
    double                         next_row = 0, next_vtu = 0;
    unsigned                       vtu_count = 0;
  };

  /// The coupled run's files: the rig's, the probes and the fluid's.
  template <int dim>
  class FluidFilesWriter : public rig::FluidObserver<dim>
  {
  public:
    /// `particle_interval`: particle VTU files every ... s (0: none). The user's probes of
    /// `probes` get their columns in probes.csv (NAME_Pa after P1 and P2) and, where there are
    /// wave gauges, elevation.csv (NAME_m).
    FluidFilesWriter(const std::filesystem::path &out, const RigOutputSettings &settings,
                     bool with_stress, double particle_interval, const rig::ProbeLayout &probes);
    void sample(const rig::RigSample &s) override;
    void state(double t, const mbd::MultibodySystem &system) override;
    void window(const coupling::WindowReport &w, const sph::WeaklyCompressibleSPH<dim> &fluid) override;
    void finish() override;

  private:
    std::filesystem::path              out;
    RigFilesWriter                     rig_files;
    double                             probe_interval, particle_interval;
    io::CsvWriter                      probes_csv, force_csv, coupling_csv;
    std::unique_ptr<io::CsvWriter>     elevation_csv;
    std::unique_ptr<io::PvdCollection> particles_pvd;
    double                             next_probe = 0, next_particles = 0;
    unsigned                           particle_count = 0;
  };

  /// The most-stressed flexible cell at its peak instant, from the superelement's field modes:
  /// its tetrahedra in world coordinates, point data displacement (world frame), the
  /// vertex-averaged von Mises and the load-introduction flags, and cell data the exact von
  /// Mises at each cell's four vertices (the hot spots' convention) and their maximum.
  /// Nothing for rigid cells.
  void write_peak_cell(const io::SuperelementData &se, const rig::RunResult &r,
                       const std::filesystem::path &file);
} // namespace seiche::app::platform_scene
