// Time series as CSV with a header row. Rows are flushed at least once per second of wall
// time, so a run that stops early leaves a readable file with every complete row.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace seiche::io
{
  class CsvWriter
  {
  public:
    CsvWriter(const std::filesystem::path &path, const std::vector<std::string> &columns);
    ~CsvWriter();

    /// Append one row; its length must equal the number of columns.
    void add_row(const std::vector<double> &values);

    void flush();

    std::size_t n_columns() const { return columns.size(); }
    const std::filesystem::path &path() const { return file_path; }

  private:
    std::filesystem::path                 file_path;
    std::vector<std::string>              columns;
    std::ofstream                         out;
    std::chrono::steady_clock::time_point last_flush;
  };

  /// A CSV table read back: header names and rows of numbers.
  struct CsvTable
  {
    std::vector<std::string>         columns;
    std::vector<std::vector<double>> rows;

    /// Index of a named column; throws naming the file's columns when absent.
    std::size_t column(const std::string &name) const;
  };

  CsvTable read_csv(const std::filesystem::path &path);
} // namespace seiche::io
