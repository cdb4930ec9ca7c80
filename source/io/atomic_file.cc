#include <seiche/io/atomic_file.h>

#include <stdexcept>

namespace seiche::io
{
  AtomicOutputFile::AtomicOutputFile(const std::filesystem::path &final_path_)
    : final_path(final_path_)
    , tmp_path(final_path_.parent_path() / ("." + final_path_.filename().string() + ".tmp"))
    , out(tmp_path, std::ios::binary | std::ios::trunc)
  {
    if (!out)
      throw std::runtime_error("cannot open '" + tmp_path.string() + "' for writing");
  }

  AtomicOutputFile::~AtomicOutputFile()
  {
    if (!committed)
      {
        out.close();
        std::error_code ec;
        std::filesystem::remove(tmp_path, ec);
      }
  }

  void AtomicOutputFile::commit()
  {
    out.flush();
    if (!out)
      throw std::runtime_error("error while writing '" + tmp_path.string() + "'");
    out.close();
    std::filesystem::rename(tmp_path, final_path);
    committed = true;
  }

  void write_file_atomically(const std::filesystem::path &path, const std::string &content)
  {
    AtomicOutputFile file(path);
    file.stream() << content;
    file.commit();
  }
} // namespace seiche::io
