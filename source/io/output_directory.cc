#include <seiche/io/output_directory.h>

#include <stdexcept>

namespace seiche::io
{
  bool directory_has_results(const std::filesystem::path &directory)
  {
    return std::filesystem::is_directory(directory) &&
           std::filesystem::directory_iterator(directory) != std::filesystem::directory_iterator();
  }

  void prepare_output_directory(const std::filesystem::path &directory, bool overwrite)
  {
    if (std::filesystem::exists(directory) && !std::filesystem::is_directory(directory))
      throw std::runtime_error("output directory '" + directory.string() +
                               "' exists and is not a folder");
    if (directory_has_results(directory) && !overwrite)
      throw std::runtime_error("output directory '" + directory.string() +
                               "' holds an earlier run's results; choose another folder with "
                               "--output DIR or pass --overwrite");
    std::filesystem::create_directories(directory);
  }
} // namespace seiche::io
