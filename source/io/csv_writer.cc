#include <seiche/io/csv_writer.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace seiche::io
{
  CsvWriter::CsvWriter(const std::filesystem::path &path, const std::vector<std::string> &columns_)
    : file_path(path)
    , columns(columns_)
    , out(path, std::ios::trunc)
    , last_flush(std::chrono::steady_clock::now())
  {
    if (!out)
      throw std::runtime_error("cannot open '" + path.string() + "' for writing");
    for (std::size_t c = 0; c < columns.size(); ++c)
      out << (c ? "," : "") << columns[c];
    out << '\n';
    out.flush();
  }

  CsvWriter::~CsvWriter() { out.flush(); }

  void CsvWriter::add_row(const std::vector<double> &values)
  {
    if (values.size() != columns.size())
      throw std::logic_error("CSV row for '" + file_path.string() + "' has " +
                             std::to_string(values.size()) + " values, header has " +
                             std::to_string(columns.size()));
    char buffer[32];
    for (std::size_t c = 0; c < values.size(); ++c)
      {
        std::snprintf(buffer, sizeof(buffer), "%.10g", values[c]);
        out << (c ? "," : "") << buffer;
      }
    out << '\n';
    const auto now = std::chrono::steady_clock::now();
    if (now - last_flush > std::chrono::seconds(1))
      flush();
  }

  void CsvWriter::flush()
  {
    out.flush();
    last_flush = std::chrono::steady_clock::now();
  }

  std::size_t CsvTable::column(const std::string &name) const
  {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name)
        return c;
    std::string list;
    for (const auto &c : columns)
      list += (list.empty() ? "" : ", ") + c;
    throw std::runtime_error("CSV has no column '" + name + "' (columns: " + list + ")");
  }

  CsvTable read_csv(const std::filesystem::path &path)
  {
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("cannot open CSV file '" + path.string() + "'");
    CsvTable    table;
    std::string line;
    if (!std::getline(in, line))
      throw std::runtime_error("CSV file '" + path.string() + "' is empty");
    {
      std::stringstream ss(line);
      std::string       name;
      while (std::getline(ss, name, ','))
        table.columns.push_back(name);
    }
    std::size_t line_number = 1;
    while (std::getline(in, line))
      {
        ++line_number;
        if (line.empty())
          continue;
        std::vector<double> row;
        std::stringstream   ss(line);
        std::string         cell;
        while (std::getline(ss, cell, ','))
          row.push_back(std::stod(cell));
        if (row.size() != table.columns.size())
          throw std::runtime_error("CSV file '" + path.string() + "', line " +
                                   std::to_string(line_number) + ": expected " +
                                   std::to_string(table.columns.size()) + " values");
        table.rows.push_back(std::move(row));
      }
    return table;
  }
} // namespace seiche::io
