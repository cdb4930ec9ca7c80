// The SPH scenes through the `seiche` executable: bad input is refused before any work with
// a message naming the parameter; tiny runs write the contracted files and summary keys; each
// fluid scene declares the wall set README.md gives it.
#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/io/summary_json.h>
#include <seiche/sph/fluid_parameters.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
  struct Result
  {
    int         status;
    std::string output;
  };

  /// The `seiche` binary run with `arguments`, its output (stdout and stderr) kept in `log`.
  Result run_binary(const std::string &arguments, const fs::path &log)
  {
    const std::string command = std::string(std::getenv("SEICHE_BINARY")) + " " + arguments +
                                " > " + log.string() + " 2>&1";
    const int         status  = std::system(command.c_str());
    std::ifstream     in(log);
    std::stringstream text;
    text << in.rdbuf();
    return {status, text.str()};
  }

  Result run_seiche(const std::string &prm_text, const fs::path &dir)
  {
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    const fs::path prm = dir.string() + ".prm";
    std::ofstream(prm) << prm_text;
    return run_binary(prm.string() + " --output " + dir.string(), dir.string() + ".log");
  }

  std::string first_line(const fs::path &file)
  {
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    return line;
  }

  const std::string sloshing_2d = "set Scene = sph sloshing prescribed 2d\n"
                                  "set End time = 0.03\n"
                                  "subsection Fluid\n set Particle spacing = 0.02\nend\n"
                                  "subsection Output\n set Particle output interval = 0.01\nend\n";
} // namespace

class SphScenes : public ::testing::Test
{
protected:
  void SetUp() override
  {
    if (!std::getenv("SEICHE_BINARY"))
      GTEST_SKIP() << "SEICHE_BINARY not set (configure with SEICHE_BUILD_APP=ON)";
  }
};

TEST_F(SphScenes, BadInputIsRefusedBeforeAnyWork)
{
  const std::pair<std::string, std::string> cases[] = {
    {"subsection Tank\n set Fill ratio = 1.2\nend\n", "Fill ratio"},
    {"subsection Fluid\n set Particle spacing = 0.5\nend\n", "Particle spacing"},
    {"subsection Fluid\n set Speed of sound = -1\nend\n", "Speed of sound"},
    {"subsection Fluid\n set CFL = 0\nend\n", "CFL"},
    {"subsection Probes\n set P1 height = 0.6\nend\n", "P1"},
  };
  int k = 0;
  for (const auto &[entry, name] : cases)
    {
      const fs::path dir = fs::path("sph_scene_runs") / ("bad_" + std::to_string(k++));
      const Result   r   = run_seiche("set Scene = sph sloshing prescribed 2d\n" + entry, dir);
      EXPECT_NE(r.status, 0) << entry;
      EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
      EXPECT_FALSE(fs::exists(dir / "summary.json")) << entry;
    }
}

TEST_F(SphScenes, SloshingWritesTheContractedFiles)
{
  const fs::path dir = fs::path("sph_scene_runs") / "sloshing_2d";
  const Result   r   = run_seiche(sloshing_2d, dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(first_line(dir / "probes.csv"), "time_s,P1_Pa,P2_Pa");
  EXPECT_EQ(first_line(dir / "tank_force.csv"), "time_s,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm");
  const auto summary = seiche::io::read_json(dir / "summary.json");
  for (const char *key : {"n_particles", "n_fluid_particles", "n_steps", "simulated_time_s",
                          "wall_time_s", "particle_steps_per_s", "threads", "breadth_m"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_DOUBLE_EQ(summary["breadth_m"].get<double>(), 0.07);
  // At rest the tank carries the water's weight: 1000 · 0.874 · 0.07 · d · g (d on the lattice).
  const auto force = seiche::io::read_csv(dir / "tank_force.csv");
  const double fz  = force.rows.front()[force.column("Fz_N")];
  EXPECT_NEAR(fz, -1000. * 0.874 * 0.07 * 0.40125 * seiche::physical_constants::gravity, 0.05 * 240.8);
  EXPECT_TRUE(fs::exists(dir / "particles.pvd"));
  EXPECT_TRUE(fs::exists(dir / "report.md"));
}

// The sloshing scene moved by a motion table (README.md, Motion tables) with more probes and
// gauges: their columns follow P1, P2 and the end-wall gauges; a table with a missing column,
// unsorted times, a NaN, a jump or too few rows is refused by name, file and line.
TEST_F(SphScenes, SloshingTableProbesAndGauges)
{
  const fs::path table = fs::absolute("sph_scene_runs/sway_table.csv");
  fs::create_directories(table.parent_path());
  {
    std::ofstream out(table);
    out << "time x y z roll pitch yaw\n";
    for (int i = 0; i <= 10; ++i)
      out << 0.01 * i << ' ' << 0.001 * i * i << " 0 0 0 0 0\n";
  }
  const fs::path dir = fs::path("sph_scene_runs") / "sloshing_table";
  const Result   r   = run_seiche("set Scene = sph sloshing prescribed 2d\nset End time = 0.03\n"
                                  "subsection Motion\n set Type = table\n set Table file = " +
                                    table.string() +
                                    "\nend\n"
                                    "subsection Probes\n set Pressure probes = bottom: 0, 0, 0.03\n"
                                    " set Wave gauges = middle: 0; quarter: 0.2\nend\n"
                                    "subsection Fluid\n set Particle spacing = 0.02\nend\n"
                                    "subsection Output\n set Particle output interval = 0\nend\n",
                                  dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(first_line(dir / "probes.csv"), "time_s,P1_Pa,P2_Pa,bottom_Pa");
  EXPECT_EQ(first_line(dir / "elevation.csv"),
            "time_s,eta_minus_x_m,eta_plus_x_m,middle_m,quarter_m");
  const auto summary = seiche::io::read_json(dir / "summary.json");
  EXPECT_EQ(summary["motion_type"], "table");
  // Near the bottom the pressure is about hydrostatic, ρ g (d − z), d = 0.40125 m.
  const auto probes = seiche::io::read_csv(dir / "probes.csv");
  EXPECT_NEAR(probes.rows.front()[probes.column("bottom_Pa")],
              1000. * seiche::physical_constants::gravity * (0.40125 - 0.03), 400.);
  // The gauge in the middle sees the free surface near the fill depth.
  const auto eta = seiche::io::read_csv(dir / "elevation.csv");
  EXPECT_NEAR(eta.rows.front()[eta.column("middle_m")], 0.40125, 0.03);

  const std::pair<std::string, std::string> bad[] = {
    {"0 0 0 0 0 0\n0.1 0 0 0 0 0 0\n0.2 0 0 0 0 0 0\n", "line 1: expected 7 numbers"},
    {"0 0 0 0 0 0 0\n0.2 0 0 0 0 0 0\n0.1 0 0 0 0 0 0\n", "line 3: times must increase"},
    {"0 0 0 0 0 0 0\n0.1 nan 0 0 0 0 0\n0.2 0 0 0 0 0 0\n", "column 'x' is 'nan'"},
    {"0 0 0 0 0 0 0\n0.1 0 0 0 0 0 0\n0.1 0.01 0 0 0 0 0\n", "a jump"},
    {"0 0 0 0 0 0 0\n0.1 0 0 0 0 0 0\n", "too short"},
    {"0 0 0 0 0 0 0\n0.01 0 0 0 0 0 0\n0.02 0 0 0 0 0 0\n", "a table reaching End time"},
  };
  int k = 0;
  for (const auto &[rows, message] : bad)
    {
      const fs::path file = fs::absolute("sph_scene_runs/bad_table_" + std::to_string(k) + ".csv");
      std::ofstream(file) << rows;
      const fs::path bad_dir = fs::path("sph_scene_runs") / ("bad_table_" + std::to_string(k++));
      const Result   rb      = run_seiche("set Scene = sph sloshing prescribed 2d\nset End time = 0.03\n"
                                          "subsection Motion\n set Type = table\n set Table file = " +
                                            file.string() + "\nend\n",
                                          bad_dir);
      EXPECT_NE(rb.status, 0) << rows;
      EXPECT_NE(rb.output.find(message), std::string::npos) << rb.output;
      EXPECT_NE(rb.output.find("Motion/Table file"), std::string::npos) << rb.output;
      EXPECT_FALSE(fs::exists(bad_dir / "summary.json")) << rows;
    }
}

TEST_F(SphScenes, DamBreakAnd3DSloshingRun)
{
  const fs::path dam = fs::path("sph_scene_runs") / "dam_break";
  const Result   r   = run_seiche("set Scene = sph dam break 2d\n"
                                  "subsection Dam break\n set End time = 0.025\nend\n"
                                  "subsection Fluid\n set Particle spacing = 0.005\nend\n",
                                  dam);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(first_line(dam / "front.csv"), "time_s,front_m");
  const auto summary = seiche::io::read_json(dam / "summary.json");
  EXPECT_DOUBLE_EQ(summary["column_width_m"].get<double>(), 0.05715);
  EXPECT_DOUBLE_EQ(summary["column_height_m"].get<double>(), 2. * 0.05715);
  // At t = 0 the front is the column's width: the fluid fraction of the lattice falls to 1/2
  // at its edge, within a quarter of the kernel support 2h (the scene's default
  // h = 1.2 √2 Δx).
  const auto front = seiche::io::read_csv(dam / "front.csv");
  EXPECT_NEAR(front.rows.front()[1], 0.05715, 0.5 * 1.2 * std::sqrt(2.) * 0.005);
  // The table's first time T = 0.41 is t = 0.41 √(a/2g) = 0.0221 s, inside the 0.025 s run:
  // one point compared.
  EXPECT_EQ(summary["martin_moyce"]["points_compared"].get<int>(), 1);
  EXPECT_EQ(first_line(dam / "front_vs_martin_moyce.csv"), "T,time_s,Z_table,Z,dZ");

  const fs::path tank3 = fs::path("sph_scene_runs") / "sloshing_3d";
  const Result   r3    = run_seiche("set Scene = sph sloshing prescribed 3d\n"
                                    "set End time = 0.005\n"
                                    "subsection Fluid\n set Particle spacing = 0.0175\nend\n",
                                    tank3);
  ASSERT_EQ(r3.status, 0) << r3.output;
  EXPECT_EQ(first_line(tank3 / "probes.csv"), "time_s,P1_Pa,P2_Pa");
  EXPECT_FALSE(seiche::io::read_json(tank3 / "summary.json").contains("breadth_m"));
}

// Wall pressure sensors of the dam break: at t = 0 the column is hydrostatic (its lattice is
// initialised so), p = ρ g (H − z) with H = 2a, so a sensor on the column's wall reads the
// pressure at its centre's height (the mean of a linear field over the face), one on the bed
// under the column ρ g (H − 1.5 h) at its inset, one on the dry right wall 0 Pa. Bad sensors
// are refused by name.
TEST_F(SphScenes, DamBreakWallPressureSensors)
{
  const double   a = 0.05715, H = 2. * a, rho_g = 1000. * seiche::physical_constants::gravity;
  const double   dx = 0.005, h = 1.2 * std::sqrt(2.) * dx; // the scene's default h
  const fs::path dam = fs::path("sph_scene_runs") / "dam_break_sensors";
  const Result   r   = run_seiche(
    "set Scene = sph dam break 2d\n"
    "subsection Dam break\n set End time = 0.002\n"
    " set Pressure sensors = wall: left, 0.04, 0.02; bed: bottom, 0.025, 0.01; dry: right, 0.05, 0.01\n"
    "end\n"
    "subsection Fluid\n set Particle spacing = 0.005\nend\n"
    "subsection Output\n set Particle output interval = 0\nend\n",
    dam);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(first_line(dam / "probes.csv"), "time_s,wall_Pa,bed_Pa,dry_Pa");
  const auto probes = seiche::io::read_csv(dam / "probes.csv");
  const auto &start = probes.rows.front();
  EXPECT_NEAR(start[probes.column("wall_Pa")], rho_g * (H - 0.04), 0.05 * rho_g * H);
  EXPECT_NEAR(start[probes.column("bed_Pa")], rho_g * (H - 1.5 * h), 0.05 * rho_g * H);
  EXPECT_EQ(start[probes.column("dry_Pa")], 0.);
  const auto summary = seiche::io::read_json(dam / "summary.json");
  ASSERT_EQ(summary["pressure_sensors"].size(), 3u);
  EXPECT_EQ(summary["pressure_sensors"][1]["wall"], "bottom");

  const std::pair<std::string, std::string> bad[] = {
    {"a: side, 0.01, 0.01", "wall left, right, bottom or top"},
    {"a: right, 0.25, 0.01", "sensor 'a' with its face"},
    {"a: right, 0.01, 0.01; a: left, 0.01, 0.01", "distinct sensor names"},
  };
  int k = 0;
  for (const auto &[sensors, message] : bad)
    {
      const fs::path dir = fs::path("sph_scene_runs") / ("dam_break_bad_" + std::to_string(k++));
      const Result   rb  = run_seiche("set Scene = sph dam break 2d\nsubsection Dam break\n"
                                      " set Pressure sensors = " + sensors + "\nend\n",
                                      dir);
      EXPECT_NE(rb.status, 0) << sensors;
      EXPECT_NE(rb.output.find(message), std::string::npos) << rb.output;
      EXPECT_NE(rb.output.find("Pressure sensors"), std::string::npos) << rb.output;
      EXPECT_FALSE(fs::exists(dir / "summary.json")) << sensors;
    }
}

// The run's Mach number max|v|/c0 in summary.json, with a warning above 0.1 (a dam break with
// a low c0 = 3 m/s: the front reaches ~1 m/s in 0.05 s); `auto flow` sizes c0 to 10 × the
// dam-break front speed 2 √(g H) (Ritter) of the column of height H, twice the `auto`
// c0 = 10 √(g H).
TEST_F(SphScenes, MachNumberAndAutoFlowSpeedOfSound)
{
  const fs::path dam = fs::path("sph_scene_runs") / "dam_break_low_c0";
  const Result   r   = run_seiche("set Scene = sph dam break 2d\n"
                                  "subsection Dam break\n set End time = 0.05\nend\n"
                                  "subsection Fluid\n set Particle spacing = 0.005\n"
                                  " set Speed of sound = 3\nend\n"
                                  "subsection Output\n set Particle output interval = 0\nend\n",
                                  dam);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto summary = seiche::io::read_json(dam / "summary.json");
  const double v_max = summary["max_fluid_speed_m_s"].get<double>();
  EXPECT_GT(v_max, 0.3);
  EXPECT_DOUBLE_EQ(summary["mach_number"].get<double>(), v_max / 3.);
  EXPECT_NE(r.output.find("Warning: Mach number"), std::string::npos) << r.output;
  std::ifstream     report(dam / "report.md");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("Mach number"), std::string::npos);

  const fs::path flow = fs::path("sph_scene_runs") / "dam_break_auto_flow";
  const Result   rf   = run_seiche("set Scene = sph dam break 2d\n"
                                   "subsection Dam break\n set End time = 0.005\nend\n"
                                   "subsection Fluid\n set Particle spacing = 0.005\n"
                                   " set Speed of sound = auto flow\nend\n"
                                   "subsection Output\n set Particle output interval = 0\nend\n",
                                   flow);
  ASSERT_EQ(rf.status, 0) << rf.output;
  const auto   flow_summary = seiche::io::read_json(flow / "summary.json");
  const double a            = 0.05715, g = seiche::physical_constants::gravity;
  // Ritter's front speed 2 √(g H) of the default column, H = 2a.
  EXPECT_NEAR(flow_summary["speed_of_sound_m_s"].get<double>(), 10. * 2. * std::sqrt(g * 2. * a),
              1e-9);
  EXPECT_LT(flow_summary["mach_number"].get<double>(), 0.1);
  EXPECT_EQ(rf.output.find("Warning: Mach number"), std::string::npos);
}

// The accurate set (sph::FluidParameters' defaults) in the 2-D fluid scenes; the DBC set in the
// platform scenes and the 3-D sloshing scene (README.md, Wall boundary).
TEST_F(SphScenes, FluidScenesDeclareTheirWallSets)
{
  fs::create_directories("sph_scene_runs");
  const auto printed = [](const std::string &scene) {
    const fs::path log = fs::path("sph_scene_runs") /
                         ("print_parameters_" +
                          std::regex_replace(scene, std::regex("[^a-z0-9]+"), "_") + ".log");
    const Result r = run_binary("--print-parameters '" + scene + "'", log);
    EXPECT_EQ(r.status, 0) << scene;
    return r.output;
  };
  const auto declared = [](const std::string &text, const std::string &entry) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(text, m, std::regex("set " + entry + " *= *(\\S+)"))) << entry;
    return m.size() > 1 ? m[1].str() : std::string("(not declared)");
  };
  const auto number = [](const std::string &text) {
    return !text.empty() && text.find_first_not_of("0123456789.-+e") == std::string::npos ?
             std::stod(text) :
             std::nan("");
  };
  const auto expect_set = [&](const std::string &scene, const seiche::sph::FluidParameters &set) {
    const std::string text = printed(scene);
    EXPECT_EQ(declared(text, "Wall boundary"),
              set.wall_boundary == seiche::sph::WallBoundary::mdbc ? "mDBC" : "DBC")
      << scene;
    EXPECT_DOUBLE_EQ(number(declared(text, "Smoothing length coefficient")),
                     set.smoothing_length_coefficient)
      << scene;
    EXPECT_DOUBLE_EQ(number(declared(text, "Artificial viscosity")), set.alpha) << scene;
  };
  for (const char *scene : {"sph dam break 2d", "sph sloshing prescribed 2d"})
    expect_set(scene, seiche::sph::FluidParameters());
  for (const char *scene : {"sph sloshing prescribed 3d", "platform, fluid", "platform, fluid 3d"})
    expect_set(scene, seiche::sph::FluidParameters::dbc_set());
}
