#include <seiche/app/parameter_parsing.h>

#include <stdexcept>

namespace seiche::app
{
  std::string trim(const std::string &s)
  {
    const auto b = s.find_first_not_of(" \t\n\r");
    if (b == std::string::npos)
      return "";
    const auto e = s.find_last_not_of(" \t\n\r");
    return s.substr(b, e - b + 1);
  }

  std::vector<std::string> split(const std::string &s, char separator)
  {
    std::vector<std::string> parts;
    std::string              current;
    for (const char c : s)
      if (c == separator)
        {
          parts.push_back(trim(current));
          current.clear();
        }
      else
        current += c;
    parts.push_back(trim(current));
    return parts;
  }

  std::vector<double> parse_numbers(const std::string &text, const std::string &entry,
                                    unsigned int min_count, unsigned int max_count)
  {
    std::vector<double> values;
    if (!trim(text).empty())
      for (const auto &part : split(text, ','))
        {
          std::size_t used = 0;
          double      v    = 0;
          try
            {
              v = std::stod(part, &used);
            }
          catch (...)
            {
              used = 0;
            }
          if (used == 0 || used != part.size())
            throw std::invalid_argument("parameter '" + entry + "': '" + part +
                                        "' is not a number (in '" + text + "')");
          values.push_back(v);
        }
    if (values.size() < min_count || values.size() > max_count)
      throw std::invalid_argument(
        "parameter '" + entry + "': expected " +
        (min_count == max_count ? std::to_string(min_count)
                                : std::to_string(min_count) + " to " + std::to_string(max_count)) +
        " comma-separated numbers, got '" + text + "'");
    return values;
  }

  std::array<double, 3> parse_vector3(const std::string &text, const std::string &entry,
                                      bool allow_2d)
  {
    const auto            v = parse_numbers(text, entry, allow_2d ? 2 : 3, 3);
    std::array<double, 3> out{{0, 0, 0}};
    for (std::size_t i = 0; i < v.size(); ++i)
      out[i] = v[i];
    return out;
  }

  std::vector<std::pair<std::string, std::vector<std::string>>>
  parse_named_lists(const std::string &text, const std::string &entry)
  {
    std::vector<std::pair<std::string, std::vector<std::string>>> out;
    if (trim(text).empty())
      return out;
    for (const auto &item : split(text, ';'))
      {
        if (item.empty())
          continue;
        const auto colon = item.find(':');
        if (colon == std::string::npos || trim(item.substr(0, colon)).empty())
          throw std::invalid_argument("parameter '" + entry + "': expected 'surface: values' "
                                      "items separated by ';', got '" + item + "'");
        out.emplace_back(trim(item.substr(0, colon)), split(item.substr(colon + 1), ','));
      }
    return out;
  }
} // namespace seiche::app
