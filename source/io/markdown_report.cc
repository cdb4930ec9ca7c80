#include <seiche/io/atomic_file.h>
#include <seiche/io/markdown_report.h>

#include <cstdio>

namespace seiche::io
{
  void MarkdownReport::heading(unsigned int level, const std::string &text)
  {
    out << std::string(level, '#') << ' ' << text << "\n\n";
  }

  void MarkdownReport::paragraph(const std::string &text) { out << text << "\n\n"; }

  void MarkdownReport::bullet(const std::string &text) { out << "- " << text << "\n"; }

  void MarkdownReport::table(const std::vector<std::string>              &header,
                             const std::vector<std::vector<std::string>> &rows)
  {
    out << '\n';
    auto row = [this](const std::vector<std::string> &cells) {
      out << '|';
      for (const auto &c : cells)
        out << ' ' << c << " |";
      out << '\n';
    };
    row(header);
    out << '|';
    for (std::size_t i = 0; i < header.size(); ++i)
      out << "---|";
    out << '\n';
    for (const auto &r : rows)
      row(r);
    out << '\n';
  }

  void MarkdownReport::write(const std::filesystem::path &path) const
  {
    write_file_atomically(path, out.str());
  }

  std::string format_number(double value, int significant)
  {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*g", significant, value);
    return buffer;
  }
} // namespace seiche::io
