// Bad input stops the run before any work, with a message naming the file or the parameter,
// a non-zero exit status, and earlier results left intact (doc/design.md, "Errors").
#include "run_seiche.h"

#include <gtest/gtest.h>

#include <regex>

using namespace seiche::testing;

namespace
{
  /// The load-cell .prm with one line replaced (or appended to a subsection).
  std::string cell_prm(const std::string &pattern, const std::string &replacement)
  {
    std::string prm = read_text(source_dir() / "prm" / "loadcell_static.prm");
    prm = std::regex_replace(prm, std::regex("set Mesh file *=.*"),
                             "set Mesh file = " + (source_dir() / "meshes" / "s_beam_loadcell.geo").string());
    prm = std::regex_replace(prm, std::regex("set Mesh size factors *=.*"), "set Mesh size factors = 1");
    prm = std::regex_replace(prm, std::regex("set Mesh size *=.*"), "set Mesh size = 0.006");
    if (!pattern.empty())
      prm = std::regex_replace(prm, std::regex(pattern), replacement);
    return prm;
  }

  struct BadInputCase
  {
    std::string name, pattern, replacement, expected_message;
  };

  class BadInput : public ::testing::TestWithParam<BadInputCase>
  {};
} // namespace

TEST_P(BadInput, ClearErrorAndEarlierResultsKept)
{
  const auto &c   = GetParam();
  const auto  dir = fresh_directory("bad_input_" + c.name);
  write_text(dir / "case.prm", cell_prm(c.pattern, c.replacement));
  // An earlier run's results in the output folder must survive the failed run.
  std::filesystem::create_directories(dir / "out");
  write_text(dir / "out" / "summary.json", "{\"earlier\": true}\n");

  const auto run = run_seiche((dir / "case.prm").string() + " --output " + (dir / "out").string() +
                              " --overwrite");
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(c.expected_message), std::string::npos)
    << "expected '" << c.expected_message << "' in:\n" << run.output;
  EXPECT_EQ(read_text(dir / "out" / "summary.json"), "{\"earlier\": true}\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "out"),
                          std::filesystem::directory_iterator()), 1);
}

INSTANTIATE_TEST_SUITE_P(
  LoadCellScene, BadInput,
  ::testing::Values(
    BadInputCase{"missing_mesh", "set Mesh file *=.*", "set Mesh file = /nonexistent/cell.geo",
                 "/nonexistent/cell.geo' does not exist"},
    BadInputCase{"unknown_parameter", "set Degree", "set Colour = blue\n  set Degree",
                 "Colour"},
    BadInputCase{"negative_youngs_modulus", "set Young's modulus *=.*", "set Young's modulus = -1e9",
                 "Young's modulus must be positive"},
    BadInputCase{"incompressible", "set Poisson's ratio *=.*", "set Poisson's ratio = 0.5",
                 "Poisson's ratio must lie in (-1, 0.5)"},
    BadInputCase{"missing_group", "set Clamped surfaces *=.*", "set Clamped surfaces = base_plate",
                 "no physical boundary group 'base_plate'"},
    BadInputCase{"load_on_no_surface", "set Remote load surface = top_load", "set Remote load surface =",
                 "applies no load"},
    BadInputCase{"malformed_vector", "set Remote force        = 0, 0, 1961.33", "set Remote force = 0, zero, 1961.33",
                 ":47: Load case 1/Remote force = '0, zero, 1961.33': expected 2 to 3 "
                 "comma-separated numbers ('zero' is not a number)"},
    BadInputCase{"misspelt_entry", "set Degree", "set Degre",
                 ":23: no parameter 'Degre' in subsection Finite elements; did you mean 'Degree'?"},
    BadInputCase{"bad_geometry_parameters", "set Geometry parameters *=.*",
                 "set Geometry parameters = slot_height 0.004",
                 ":10: Mesh/Geometry parameters = 'slot_height 0.004': expected 'name = value' "
                 "items separated by ','"},
    BadInputCase{"zero_peak_tolerance", "set Peak tolerance *=.*", "set Peak tolerance = 0",
                 "Mesh/Peak tolerance"},
    BadInputCase{"minimum_size_above_initial", "set Refinement ratio *=.*",
                 "set Refinement ratio = 0.5\n  set Minimum size factor = 0.9\n  set Initial size factor = 0.5",
                 "Mesh/Minimum size factor"},
    BadInputCase{"unmeshable_geometry", "set Geometry parameters *=.*",
                 "set Geometry parameters = hole_depth = 0.05", "gmsh cannot mesh"}),
  [](const auto &info) { return info.param.name; });

namespace
{
  /// Run a .prm of the 2-D prescribed-sloshing scene (no mesh needed) written from `text`.
  RunResult run_sloshing_prm(const std::string &name, const std::string &text,
                             std::filesystem::path &prm_file)
  {
    const auto dir = fresh_directory("bad_prm_" + name);
    prm_file       = dir / "bad.prm";
    write_text(prm_file, "set Scene = sph sloshing prescribed 2d\n" + text);
    return run_seiche(prm_file.string() + " --output " + (dir / "out").string());
  }

  /// The text after "seiche: error: ", checking that the error is one line (no deal.II
  /// assertion text, no stack trace) and that nothing was written.
  std::string one_line_error(const RunResult &run)
  {
    EXPECT_NE(run.exit_code, 0) << run.output;
    EXPECT_EQ(run.output.find("Stacktrace"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("-----"), std::string::npos) << run.output;
    const std::string prefix = "seiche: error: ";
    const auto        begin  = run.output.find(prefix);
    EXPECT_NE(begin, std::string::npos) << run.output;
    if (begin == std::string::npos)
      return "";
    const auto end = run.output.find('\n', begin);
    return run.output.substr(begin + prefix.size(), end - begin - prefix.size());
  }
} // namespace

// A misspelt entry names the file and line and suggests the declared entry it is closest to.
TEST(ParameterFile, MisspeltEntrySuggestsTheDeclaredName)
{
  std::filesystem::path file;
  const auto run = run_sloshing_prm("misspelt", "\nsubsection Fluid\n  set Partcle spacing = 0.001\nend\n", file);
  EXPECT_EQ(one_line_error(run), file.string() + ":4: no parameter 'Partcle spacing' in "
                                                 "subsection Fluid; did you mean 'Particle spacing'?");

  const auto top = run_sloshing_prm("misplaced", "set CFL = 0.1\n", file);
  EXPECT_EQ(one_line_error(top), file.string() + ":2: no parameter 'CFL' at the top level; did "
                                                 "you mean 'CFL' in subsection Fluid?");

  const auto section = run_sloshing_prm("subsection", "subsection Fluidd\n  set CFL = 0.1\nend\n", file);
  EXPECT_EQ(one_line_error(section),
            file.string() + ":2: no subsection 'Fluidd' at the top level; did you mean 'Fluid'?");
}

// NaN and infinity are refused in a Double entry, naming the entry and the line.
TEST(ParameterFile, NonFiniteNumbersRefused)
{
  for (const std::string value : {"nan", "inf", "-inf", "1e999"})
    {
      std::filesystem::path file;
      const auto run = run_sloshing_prm("nonfinite", "subsection Fluid\n  set CFL = " + value + "\nend\n", file);
      const std::string message = one_line_error(run);
      EXPECT_EQ(message.rfind(file.string() + ":3: Fluid/CFL = '" + value + "': expected a number", 0), 0u)
        << message;
    }
  // An entry that reads a number from free text (a speed or `auto`) refuses infinity too.
  std::filesystem::path file;
  const auto run = run_sloshing_prm("c0", "subsection Fluid\n  set Speed of sound = inf\nend\n", file);
  EXPECT_EQ(one_line_error(run), file.string() + ":3: Fluid/Speed of sound = 'inf': expected a "
                                                 "positive speed in m/s, 'auto' or 'auto flow'");
}

// A value that fails its pattern, a malformed line and a missing `end` name the file and line.
TEST(ParameterFile, PatternAndSyntaxErrorsNameFileAndLine)
{
  std::filesystem::path file;
  const auto kernel = run_sloshing_prm("kernel", "subsection Fluid\n  set Kernel = gauss\nend\n", file);
  EXPECT_EQ(one_line_error(kernel),
            file.string() + ":3: Fluid/Kernel = 'gauss': expected one of 'wendland', 'cubic spline'");

  const auto range = run_sloshing_prm("range", "subsection Fluid\n  set Cells per support = 3\nend\n", file);
  EXPECT_EQ(one_line_error(range),
            file.string() + ":3: Fluid/Cells per support = '3': expected an integer in [1, 2]");

  const auto line = run_sloshing_prm("line", "subsection Fluid\n  set CFL 0.1\nend\n", file);
  EXPECT_EQ(one_line_error(line), file.string() + ":3: cannot read 'set CFL 0.1': expected 'set NAME = VALUE'");

  const auto open = run_sloshing_prm("open", "subsection Fluid\n  set CFL = 0.1\n", file);
  EXPECT_EQ(one_line_error(open), file.string() + ":2: subsection 'Fluid' has no 'end'");

  const auto end = run_sloshing_prm("end", "end\n", file);
  EXPECT_EQ(one_line_error(end), file.string() + ":2: 'end' without a matching 'subsection'");
}

// A value the scene refuses is placed at its line, with the value written there; an entry the
// file leaves out is reported with its default.
TEST(ParameterFile, SceneErrorsNameFileLineAndValue)
{
  std::filesystem::path file;
  const auto period = run_sloshing_prm("period", "subsection Motion\n  set Period = -1\nend\n", file);
  EXPECT_EQ(one_line_error(period),
            file.string() + ":3: Motion/Period = '-1': expected a positive period in s");

  file = fresh_directory("bad_prm_scene") / "bad.prm";
  write_text(file, "set Scene = sph dam brek 2d\n");
  const auto unknown = run_seiche(file.string());
  EXPECT_EQ(one_line_error(unknown),
            file.string() + ":1: unknown scene 'sph dam brek 2d'; did you mean 'sph dam break "
                            "2d'? (seiche --help lists the scenes)");
}

TEST(CommandLine, HelpAndDefaultParameters)
{
  const auto help = run_seiche("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("load-cell static"), std::string::npos);

  const auto prm = run_seiche("--print-parameters 'load-cell static'");
  EXPECT_EQ(prm.exit_code, 0);
  EXPECT_NE(prm.output.find("set Young's modulus"), std::string::npos);

  const auto unknown = run_seiche("--print-parameters 'no such scene'");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("unknown scene"), std::string::npos);

  const auto missing = run_seiche("/nonexistent/file.prm");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("/nonexistent/file.prm' does not exist"), std::string::npos);
}

TEST(CommandLine, RefusesFolderWithEarlierResults)
{
  const auto dir = fresh_directory("refuse_output");
  write_text(dir / "case.prm", cell_prm("", ""));
  std::filesystem::create_directories(dir / "out");
  write_text(dir / "out" / "summary.json", "{}\n");
  const auto run = run_seiche((dir / "case.prm").string() + " --output " + (dir / "out").string());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--overwrite"), std::string::npos) << run.output;
  EXPECT_EQ(read_text(dir / "out" / "summary.json"), "{}\n");
}
