// Running the `seiche` executable from a test, as a user would; its output folders come from
// fresh_directory() (test_directory.h).
#pragma once

#include "test_directory.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace seiche::testing
{
  struct RunResult
  {
    int         exit_code = -1;
    std::string output; ///< stdout and stderr together
  };

  inline std::string seiche_binary()
  {
    const char *b = std::getenv("SEICHE_BINARY");
    return b ? b : "seiche";
  }

  inline std::filesystem::path source_dir()
  {
    const char *s = std::getenv("SEICHE_SOURCE_DIR");
    return s ? s : ".";
  }

  /// Runs the binary with `arguments`; `environment` is a shell prefix (e.g. "env A=1 ").
  inline RunResult run_seiche(const std::string &arguments, const std::string &environment = "")
  {
    RunResult   result;
    const auto  command = environment + seiche_binary() + " " + arguments + " 2>&1";
    FILE       *pipe    = popen(command.c_str(), "r");
    std::array<char, 4096> buffer;
    while (pipe && std::fgets(buffer.data(), buffer.size(), pipe))
      result.output += buffer.data();
    const int status = pipe ? pclose(pipe) : -1;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
  }

  inline void write_text(const std::filesystem::path &path, const std::string &text)
  {
    std::ofstream out(path);
    out << text;
  }

  inline std::string read_text(const std::filesystem::path &path)
  {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  /// The .prm text with each `set <name> = ...` line (any indentation) given a new value.
  inline std::string
  with_settings(std::string prm, const std::vector<std::pair<std::string, std::string>> &settings)
  {
    for (const auto &[name, value] : settings)
      prm = std::regex_replace(prm, std::regex("set " + name + " *=.*"),
                               "set " + name + " = " + value);
    return prm;
  }
} // namespace seiche::testing
