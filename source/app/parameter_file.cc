#include <seiche/app/parameter_file.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace seiche::app
{
  std::filesystem::path RunContext::resolve(const std::string &path_in_prm) const
  {
    const std::filesystem::path p(path_in_prm);
    return p.is_absolute() ? p : (prm_directory / p).lexically_normal();
  }

  void declare_common_parameters(dealii::ParameterHandler &prm, const std::string &scene_name,
                                 const std::string &default_output)
  {
    prm.declare_entry("Scene", scene_name, dealii::Patterns::Anything(),
                      "Which scene this file describes (see `seiche --help`).");
    prm.declare_entry("Output directory", default_output, dealii::Patterns::Anything(),
                      "Folder for every output of the run; relative to this file's folder. "
                      "Refused when it holds an earlier run's results unless --overwrite.");
  }

  std::string read_scene_name(const std::filesystem::path &prm_file)
  {
    if (!std::filesystem::is_regular_file(prm_file))
      throw std::runtime_error("parameter file '" + prm_file.string() + "' does not exist");
    dealii::ParameterHandler prm;
    declare_common_parameters(prm, "", "");
    try
      {
        prm.parse_input(prm_file.string(), "", /*skip_undefined=*/true);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw std::runtime_error("cannot read parameter file '" + prm_file.string() +
                                 "':\n" + std::string(e.what()));
      }
    const std::string name = prm.get("Scene");
    if (name.empty())
      throw std::runtime_error("parameter file '" + prm_file.string() +
                               "' has no `set Scene = ...` line at its top level");
    return name;
  }

  void parse_parameter_file(const std::filesystem::path &prm_file, const SceneInfo &info,
                            const Scene &scene, dealii::ParameterHandler &prm)
  {
    declare_common_parameters(prm, info.name, "results/" + info.name);
    scene.declare_parameters(prm);
    try
      {
        prm.parse_input(prm_file.string(), "", /*skip_undefined=*/false);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw std::runtime_error("error in parameter file '" + prm_file.string() + "':\n" +
                                 std::string(e.what()));
      }
  }

  void print_default_parameters(const SceneInfo &info, std::ostream &out)
  {
    dealii::ParameterHandler prm;
    declare_common_parameters(prm, info.name, "results/" + info.name);
    info.create()->declare_parameters(prm);
    out << "# Seiche scene '" << info.name << "': " << info.description << "\n"
        << "# Documented defaults; run with `seiche FILE.prm`.\n";
    prm.print_parameters(out, dealii::ParameterHandler::PRM);
  }
} // namespace seiche::app
