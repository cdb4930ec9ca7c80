// Parsing the structured values of .prm entries (vectors, "name: values" lists) with errors
// that name the entry and say what was expected.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace seiche::app
{
  /// "x, y, z" (or "x, y" when n = 2) → values; `entry` names the parameter in errors.
  std::vector<double> parse_numbers(const std::string &text, const std::string &entry,
                                    unsigned int min_count, unsigned int max_count);

  /// "x, y, z" → a 3-vector (a missing z is 0 when allow_2d).
  std::array<double, 3> parse_vector3(const std::string &text, const std::string &entry,
                                      bool allow_2d = true);

  /// "name: v1, v2, ...; name2: ..." → pairs; empty text gives an empty list.
  std::vector<std::pair<std::string, std::vector<std::string>>>
  parse_named_lists(const std::string &text, const std::string &entry);

  std::string trim(const std::string &s);
  std::vector<std::string> split(const std::string &s, char separator);
} // namespace seiche::app
