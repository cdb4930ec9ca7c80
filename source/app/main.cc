// seiche: run a scene described by a .prm file (doc/design.md). See `seiche --help`.
#include <seiche/app/parameter_file.h>
#include <seiche/app/scene.h>
#include <seiche/io/atomic_file.h>
#include <seiche/io/output_directory.h>
#include <seiche/sph/openmp_environment.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{
  void print_help(std::ostream &out)
  {
    out << "Seiche: structural safety of sloshing-test rigs.\n\n"
           "Usage:\n"
           "  seiche FILE.prm [--output DIR] [--overwrite]   run the scene FILE.prm describes\n"
           "  seiche --print-parameters SCENE                 print a documented default .prm\n"
           "  seiche --help                                   this text\n\n"
           "Options:\n"
           "  --output DIR   write results to DIR instead of the .prm's `Output directory`\n"
           "  --overwrite    allow writing into a folder that holds an earlier run's results\n\n"
           "Scenes:\n";
    for (const auto &info : seiche::app::registered_scenes())
      out << "  '" << info.name << "': " << info.description << "\n";
  }

  int run_scene(const std::filesystem::path &prm_file, const std::string &output_override,
                bool overwrite)
  {
    using namespace seiche::app;
    const dealii::Timer timer; // wall and process CPU time of the whole run

    // Every parameter problem stops the run here, before any output is written.
    const SceneInfo    &info       = find_scene_of(prm_file);
    const std::string  &scene_name = info.name;
    auto                scene      = info.create();
    dealii::ParameterHandler prm;
    parse_parameter_file(prm_file, info, *scene, prm);

    RunContext context;
    context.prm_file      = std::filesystem::absolute(prm_file);
    context.prm_directory = context.prm_file.parent_path();
    context.output_directory =
      output_override.empty() ? context.resolve(prm.get("Output directory"))
                              : std::filesystem::absolute(output_override);
    context.overwrite = overwrite;

    parse_scene_parameters(prm_file, *scene, prm, context);

    seiche::io::prepare_output_directory(context.output_directory, overwrite);
    {
      std::ostringstream used;
      prm.print_parameters(used, dealii::ParameterHandler::PRM);
      seiche::io::write_file_atomically(context.output_directory / "parameters_used.prm",
                                        used.str());
    }
    std::cout << "Seiche: scene '" << scene_name << "' from " << context.prm_file.string()
              << "\n        output in " << context.output_directory.string() << std::endl;

    scene->run(context);

    std::cout << "Seiche: scene '" << scene_name << "' finished in " << timer.wall_time()
              << " s (CPU time " << timer.cpu_time() << " s)" << std::endl;
    return 0;
  }
} // namespace

int main(int argc, char **argv)
{
  // OpenMP defaults that share a busy machine (a short spin at barriers, one thread per
  // available core), by a fresh start of this program where the user has not set them.
  seiche::sph::ensure_openmp_environment(argv);
  // deal.II's task threads (FE assembly, output) on every available core; DEAL_II_NUM_THREADS
  // still limits them.
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  try
    {
      std::string prm_file, output_override;
      bool        overwrite = false;
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--help" || arg == "-h")
            {
              print_help(std::cout);
              return 0;
            }
          else if (arg == "--print-parameters")
            {
              if (i + 1 >= argc)
                throw std::invalid_argument("--print-parameters needs a scene name");
              seiche::app::print_default_parameters(seiche::app::find_scene(argv[i + 1]),
                                                    std::cout);
              return 0;
            }
          else if (arg == "--output")
            {
              if (i + 1 >= argc)
                throw std::invalid_argument("--output needs a folder");
              output_override = argv[++i];
            }
          else if (arg == "--overwrite")
            overwrite = true;
          else if (!arg.empty() && arg[0] == '-')
            throw std::invalid_argument("unknown option '" + arg + "' (see seiche --help)");
          else if (prm_file.empty())
            prm_file = arg;
          else
            throw std::invalid_argument("more than one parameter file given ('" + prm_file +
                                        "' and '" + arg + "')");
        }
      if (prm_file.empty())
        {
          print_help(std::cerr);
          return 2;
        }
      return run_scene(prm_file, output_override, overwrite);
    }
  catch (const seiche::app::ParameterError &e)
    {
      std::cerr << "seiche: error: " << e.what() << std::endl;
      if (!e.file().empty())
        std::cerr << "seiche: `seiche --print-parameters 'SCENE'` lists every entry of a scene "
                     "with its default"
                  << std::endl;
      return 1;
    }
  catch (const dealii::ExceptionBase &e)
    {
      std::cerr << "\nseiche: error: " << std::string(e.what()) << std::endl;
      return 1;
    }
  catch (const std::exception &e)
    {
      std::cerr << "\nseiche: error: " << e.what() << std::endl;
      return 1;
    }
}
