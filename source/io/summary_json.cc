#include <seiche/io/atomic_file.h>
#include <seiche/io/summary_json.h>

#include <fstream>
#include <stdexcept>

namespace seiche::io
{
  void write_json(const std::filesystem::path &path, const nlohmann::json &summary)
  {
    write_file_atomically(path, summary.dump(2) + "\n");
  }

  nlohmann::json read_json(const std::filesystem::path &path)
  {
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("cannot open JSON file '" + path.string() + "'");
    try
      {
        return nlohmann::json::parse(in);
      }
    catch (const nlohmann::json::exception &e)
      {
        throw std::runtime_error("malformed JSON in '" + path.string() + "': " + e.what());
      }
  }
} // namespace seiche::io
