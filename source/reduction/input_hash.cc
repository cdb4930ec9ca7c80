#include <seiche/reduction/input_hash.h>

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace seiche::reduction
{
  namespace
  {
    std::uint64_t fnv1a(const std::string &bytes)
    {
      std::uint64_t h = 14695981039346656037ull;
      for (const unsigned char c : bytes)
        {
          h ^= c;
          h *= 1099511628211ull;
        }
      return h;
    }

    std::string to_hex(const std::uint64_t h)
    {
      std::ostringstream s;
      s << std::hex << std::setw(16) << std::setfill('0') << h;
      return s.str();
    }
  } // namespace

  void InputHash::add(const std::string &name, const std::string &value)
  {
    values[name] = value;
  }

  void InputHash::add(const std::string &name, const double value)
  {
    std::ostringstream s;
    s << std::setprecision(17) << value;
    values[name] = s.str();
  }

  void InputHash::add_file(const std::string &name, const std::filesystem::path &file)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw std::invalid_argument("cannot read '" + file.string() + "' (input '" + name + "')");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    values[name] = file.filename().string() + " fnv1a " + to_hex(fnv1a(bytes));
  }

  std::string InputHash::hex() const
  {
    std::string canonical;
    for (const auto &[name, value] : values)
      canonical += name + "=" + value + "\n";
    return to_hex(fnv1a(canonical));
  }
} // namespace seiche::reduction
