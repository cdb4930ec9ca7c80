// A human-readable report (report.md): headings, paragraphs, bullet lists and tables,
// written atomically when complete.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace seiche::io
{
  class MarkdownReport
  {
  public:
    void heading(unsigned int level, const std::string &text);
    void paragraph(const std::string &text);
    void bullet(const std::string &text);
    void table(const std::vector<std::string>              &header,
               const std::vector<std::vector<std::string>> &rows);
    void write(const std::filesystem::path &path) const;
    std::string str() const { return out.str(); }

  private:
    std::ostringstream out;
  };

  /// Number formatting for reports: `significant` digits, %g style.
  std::string format_number(double value, int significant = 4);
} // namespace seiche::io
