#pragma once
// A whole file as text (empty where it cannot be read): the tests' plans, reports and tables.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ptdoe::testing {

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ptdoe::testing
