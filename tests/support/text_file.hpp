#pragma once
// A whole file as text, byte for byte (empty where it cannot be read): the tests' plans, reports,
// tables and JSON.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ptdoe::testing {

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ptdoe::testing
